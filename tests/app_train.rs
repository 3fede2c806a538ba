//! The Train screen: its form, a session trained to the end through the app (agents
//! saved under names that say what they are, the screen saying where), pause, resume
//! and stop from the keys, training behind the menu, and quitting mid-session.

mod app_support;

use std::time::{Duration, Instant};

use app_support::{Folders, app, buffer, draw, press, settle, text, type_keys};
use mario_pca::app::App;
use mario_pca::app::screens::train::TrainScreen;
use mario_pca::app::screens::watch::WatchState;
use mario_pca::app::widgets::learning_chart::space_color;
use mario_pca::experiment::{ExperimentConfig, Space};
use mario_pca::learn::agent::Agent;
use mario_pca::learn::iterative::Schedule;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// Short episodes, so that sessions end in moments.
fn quick(episodes: u32) -> ExperimentConfig {
    let mut c = ExperimentConfig::default();
    c.episode.time_limit = 150;
    c.experiment.spaces = vec![Space::Pca(2), Space::Full];
    c.experiment.trials = 2;
    c.experiment.episodes = episodes;
    c.experiment.seed = 7;
    c
}

/// The app on the Train screen, its form set to `config`.
fn train_screen(folders: &Folders, config: ExperimentConfig, t0: Instant) -> App {
    let mut app = app(&folders.options(config), t0);
    press(&mut app, KeyCode::Char('t'), t0);
    app
}

fn saved_names(folders: &Folders) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(folders.agents())
        .map(|d| {
            d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

#[test]
fn a_session_set_up_in_the_form_trains_to_its_end_and_saves_its_agents() {
    let (folders, t0) = (Folders::new(), Instant::now());
    let mut app = train_screen(&folders, quick(1000), t0);
    assert!(app.screen.is::<TrainScreen>());
    // To the spaces: add k = 3 and take it out again; episodes typed as 30.
    for _ in 0..5 {
        press(&mut app, KeyCode::Up, t0);
    }
    type_keys(&mut app, "3", t0);
    assert_eq!(
        app.ctx.training.config.experiment.spaces,
        [Space::Pca(2), Space::Pca(3), Space::Full]
    );
    insta::assert_snapshot!(
        "train_form",
        folders.mask(&draw(&app).backend().to_string())
    );
    type_keys(&mut app, "3", t0);
    for _ in 0..3 {
        press(&mut app, KeyCode::Down, t0);
    }
    // Typed into, the field takes the new value: 30, not 100030.
    type_keys(&mut app, "30", t0);
    assert_eq!(app.ctx.training.config.experiment.episodes, 30);
    press(&mut app, KeyCode::Enter, t0);
    assert!(app.ctx.training.active());
    // Ten seconds of app time later, whenever the workers are done.
    let t1 = t0 + Duration::from_secs(10);
    settle(&mut app, t1, |a| !a.ctx.training.active());
    assert_eq!(
        saved_names(&folders),
        [
            "k2-t0-30ep-s7.agent",
            "k2-t1-30ep-s7.agent",
            "kfull-t0-30ep-s7.agent",
            "kfull-t1-30ep-s7.agent"
        ]
    );
    let agent = Agent::load(&folders.agents().join("k2-t1-30ep-s7.agent")).unwrap();
    assert_eq!(
        (agent.episodes(), agent.space().label()),
        (30, "2".to_string())
    );
    let screen = folders.mask(&draw(&app).backend().to_string());
    assert!(screen.contains("saved 4 agents to [tmp]"), "{screen}");
    insta::assert_snapshot!("train_finished", screen);
    // The same session again (N, Enter): its agents get names of their own, and the
    // first session's stay.
    let first = std::fs::read(folders.agents().join("k2-t0-30ep-s7.agent")).unwrap();
    press(&mut app, KeyCode::Char('n'), t1);
    press(&mut app, KeyCode::Enter, t1);
    settle(&mut app, t1, |a| !a.ctx.training.active());
    let names = saved_names(&folders);
    assert_eq!(names.len(), 8, "{names:?}");
    assert!(
        names.contains(&"k2-t0-30ep-s7-2.agent".to_string()),
        "{names:?}"
    );
    assert_eq!(
        std::fs::read(folders.agents().join("k2-t0-30ep-s7.agent")).unwrap(),
        first
    );
    assert!(
        text(&app).contains("k2-t0-30ep-s7-2.agent"),
        "{}",
        text(&app)
    );
    // W: the saved agents, in the Watch screen.
    press(&mut app, KeyCode::Char('w'), t1);
    assert!(app.screen.is::<WatchState>());
}

#[test]
fn identity_is_chosen_in_the_form_and_trained_as_any_space_is() {
    let (folders, t0) = (Folders::new(), Instant::now());
    let mut app = train_screen(&folders, quick(1000), t0);
    let spaces = |app: &App| app.ctx.training.config.experiment.spaces.clone();
    // I adds it after the k's and before full, and takes it out again.
    press(&mut app, KeyCode::Char('i'), t0);
    assert_eq!(spaces(&app), [Space::Pca(2), Space::Identity, Space::Full]);
    press(&mut app, KeyCode::Char('i'), t0);
    assert_eq!(spaces(&app), [Space::Pca(2), Space::Full]);
    // On the row of spaces it comes after 9: Space there adds it.
    for _ in 0..5 {
        press(&mut app, KeyCode::Up, t0);
    }
    for _ in 0..9 {
        press(&mut app, KeyCode::Right, t0);
    }
    press(&mut app, KeyCode::Char(' '), t0);
    assert!(text(&app).contains(" 9 [identity][full]"), "{}", text(&app));
    // Identity alone, 30 episodes.
    type_keys(&mut app, "2", t0);
    press(&mut app, KeyCode::Char('f'), t0);
    assert_eq!(spaces(&app), [Space::Identity]);
    for _ in 0..3 {
        press(&mut app, KeyCode::Down, t0);
    }
    type_keys(&mut app, "30", t0);
    press(&mut app, KeyCode::Enter, t0);
    settle(&mut app, t0 + Duration::from_secs(10), |a| {
        !a.ctx.training.active()
    });
    assert_eq!(
        saved_names(&folders),
        ["kidentity-t0-30ep-s7.agent", "kidentity-t1-30ep-s7.agent"]
    );
    let agent = Agent::load(&folders.agents().join("kidentity-t1-30ep-s7.agent")).unwrap();
    assert_eq!(
        (agent.episodes(), agent.space().label()),
        (30, "identity".to_string())
    );
}

#[test]
fn an_iterative_session_set_in_the_form_marks_its_switches_on_the_curve() {
    let (folders, t0) = (Folders::new(), Instant::now());
    let mut app = train_screen(&folders, quick(1000), t0);
    // Up from "train" to the schedule; → makes it iterative, → again fixed, ← iterative.
    for _ in 0..4 {
        press(&mut app, KeyCode::Up, t0);
    }
    press(&mut app, KeyCode::Right, t0);
    assert!(text(&app).contains("iterative n → n+1"), "{}", text(&app));
    press(&mut app, KeyCode::Right, t0);
    assert_eq!(app.ctx.training.config.learner.schedule, Schedule::Fixed);
    press(&mut app, KeyCode::Left, t0);
    assert_eq!(
        app.ctx.training.config.learner.schedule,
        Schedule::Iterative
    );
    // Episodes: 70, past the earliest switch (after 55 episodes in one component).
    press(&mut app, KeyCode::Down, t0);
    press(&mut app, KeyCode::Down, t0);
    for _ in 0..4 {
        press(&mut app, KeyCode::Backspace, t0);
    }
    type_keys(&mut app, "70", t0);
    press(&mut app, KeyCode::Enter, t0);
    let t1 = t0 + Duration::from_secs(10);
    settle(&mut app, t1, |a| !a.ctx.training.active());
    // The switches the screen saw are those the saved agents record.
    let stats = &app.ctx.training.run.as_ref().unwrap().stats;
    for (a, name) in stats.agents.iter().zip(saved_names(&folders)) {
        let agent = Agent::load(&folders.agents().join(&name)).unwrap();
        let switches = agent.stages().map(|s| s.switches.clone());
        match a.job.space {
            Space::Pca(2) => assert_eq!(Some(a.switches.clone()), switches, "{name}"),
            _ => assert_eq!(switches, None, "{name}: the full state has no stages"),
        }
    }
    let switched = stats.switches(Space::Pca(2));
    assert!(
        !switched.is_empty(),
        "no k = 2 trial switched in 70 episodes"
    );
    let screen = folders.mask(&draw(&app).backend().to_string());
    assert!(screen.contains("k2, full · iterative"), "{screen}");
    assert!(screen.contains("2/2"), "{screen}");
    // A switch mark, in k = 2's colour, inside the chart (below its title, where the
    // agents' progress bars are not).
    let buf = buffer(&app);
    let chart = text(&app)
        .lines()
        .position(|l| l.contains("█ one component more"))
        .expect("the chart's key") as u16;
    let marks = (chart + 1..buf.area.height)
        .flat_map(|y| (0..buf.area.width).map(move |x| (x, y)))
        .filter(|&xy| buf[xy].symbol() == "█" && buf[xy].fg == space_color(Space::Pca(2)))
        .count();
    assert!(marks >= 1, "{screen}");
    insta::assert_snapshot!("train_iterative", screen);
}

#[test]
fn pause_resume_and_stop_from_the_keys_and_training_goes_on_behind_the_menu() {
    let folders = Folders::new();
    let t0 = Instant::now();
    let mut options = folders.options(quick(1_000_000));
    options.start_training = true;
    let mut app = app(&options, t0);
    assert!(app.screen.is::<TrainScreen>() && app.ctx.training.active());
    let done = |a: &mario_pca::app::App| a.ctx.training.run.as_ref().unwrap().stats.done();
    settle(&mut app, t0, |a| done(a) >= 4);
    press(&mut app, KeyCode::Char('p'), t0);
    assert!(text(&app).contains("PAUSED"), "{}", text(&app));
    // Behind the menu, it says how it goes; back on Train, it resumes.
    press(&mut app, KeyCode::Esc, t0);
    app.update(t0);
    assert!(text(&app).contains("paused k2, full: 0%"), "{}", text(&app));
    // Quitting from the menu asks first while training runs; N stays.
    press(&mut app, KeyCode::Esc, t0);
    assert!(!app.quitting());
    assert!(
        text(&app).contains("quit while training?"),
        "{}",
        text(&app)
    );
    press(&mut app, KeyCode::Char('n'), t0);
    assert!(!app.quitting() && !text(&app).contains("quit while training?"));
    press(&mut app, KeyCode::Char('t'), t0);
    press(&mut app, KeyCode::Char('p'), t0);
    let before = done(&app);
    settle(&mut app, t0, |a| done(a) >= before + 4);
    press(&mut app, KeyCode::Char('s'), t0);
    settle(&mut app, t0, |a| !a.ctx.training.active());
    let names = saved_names(&folders);
    assert_eq!(names.len(), 4, "{names:?}");
    let total: usize = names
        .iter()
        .map(|n| Agent::load(&folders.agents().join(n)).unwrap().episodes())
        .sum();
    assert_eq!(
        total as u64,
        done(&app),
        "every episode seen is in the saved agents"
    );
    let screen = text(&app);
    assert!(
        screen.contains("stopped") && screen.contains("saved 4 agents"),
        "{screen}"
    );
}

#[test]
fn quitting_mid_session_stops_the_workers_and_saves_their_agents() {
    let folders = Folders::new();
    let t0 = Instant::now();
    let mut options = folders.options(quick(1_000_000));
    options.start_training = true;
    let mut app = app(&options, t0);
    settle(&mut app, t0, |a| {
        a.ctx.training.run.as_ref().unwrap().stats.done() >= 2
    });
    app.on_key(KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL), t0);
    assert!(app.quitting());
    let run = app.ctx.training.run.as_ref().unwrap();
    assert!(run.session.ended(), "the workers have stopped");
    assert_eq!(app.farewell().len(), 4, "{:?}", app.farewell());
    assert!(app.farewell().iter().all(|l| l.starts_with("saved ")));
    assert_eq!(saved_names(&folders).len(), 4);
}

#[test]
fn a_session_that_cannot_start_says_why_in_the_form() {
    let (folders, t0) = (Folders::new(), Instant::now());
    let mut app = train_screen(&folders, quick(10), t0);
    // Spaces: take out k = 2 and the full state.
    for _ in 0..5 {
        press(&mut app, KeyCode::Up, t0);
    }
    type_keys(&mut app, "2f", t0);
    press(&mut app, KeyCode::Enter, t0);
    assert!(text(&app).contains("choose at least one state space"));
    type_keys(&mut app, "f", t0);
    // Trials: erased to 0.
    press(&mut app, KeyCode::Down, t0);
    press(&mut app, KeyCode::Down, t0);
    press(&mut app, KeyCode::Backspace, t0);
    press(&mut app, KeyCode::Enter, t0);
    assert!(!app.ctx.training.active());
    assert!(text(&app).contains("experiment.trials"), "{}", text(&app));
}
