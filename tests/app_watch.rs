//! The Watch screen: saved agents listed (a bad file with its error), one chosen and
//! watched on a level, stepped, rewound and run to its summary; the action taken marked
//! in the Q-value bars; the app opened straight on an agent; and the built-in expert
//! watched running right with its planned path drawn.

mod app_support;

use std::path::PathBuf;
use std::time::{Duration, Instant, UNIX_EPOCH};

use app_support::{Folders, app, buffer, draw, play_for, press, settle, text, write_junk};
use mario_pca::app::App;
use mario_pca::app::choice::PlayChoices;
use mario_pca::app::screens::Screen;
use mario_pca::app::screens::setup::SetupState;
use mario_pca::app::screens::watch::{WatchState, Watched};
use mario_pca::app::theme::colors::PLAN;
use mario_pca::app::widgets::agent_view;
use mario_pca::app::widgets::q_values::{CHOSEN, OTHER};
use mario_pca::experiment::live::{LiveSession, save_agents};
use mario_pca::experiment::{ExperimentConfig, Space};
use ratatui::crossterm::event::KeyCode;

/// A k = 2 agent from a quick session, saved in the agents folder.
fn trained_agent(folders: &Folders) -> PathBuf {
    trained_in(folders, Space::Pca(2))
}

/// An agent of `space` from a quick session, saved in the agents folder.
fn trained_in(folders: &Folders, space: Space) -> PathBuf {
    let mut c = ExperimentConfig::default();
    c.episode.time_limit = 400;
    c.experiment.spaces = vec![space];
    c.experiment.trials = 1;
    c.experiment.episodes = 40;
    c.experiment.seed = 3;
    let trained = LiveSession::start(&c, 1).unwrap().finish();
    save_agents(&trained, &folders.agents(), 3)
        .remove(0)
        .unwrap()
}

/// Give a file a fixed modification time, so that the list reads the same every run.
fn touch(path: &PathBuf) {
    let at = UNIX_EPOCH + Duration::from_secs(1_797_000_000);
    std::fs::File::options()
        .write(true)
        .open(path)
        .unwrap()
        .set_modified(at)
        .unwrap();
}

fn watch_ready(app: &App) -> bool {
    app.shown::<WatchState>().is_some_and(|w| !w.busy())
}

/// The app on the Watch screen's list of the agents folder, read to the end.
fn watch_list(folders: &Folders, t0: Instant) -> App {
    let mut app = app(&folders.options(ExperimentConfig::default()), t0);
    press(&mut app, KeyCode::Char('w'), t0);
    settle(&mut app, t0, watch_ready);
    app
}

/// The app opened on `agent`, paused after `ticks` of play.
fn paused_watching(folders: &Folders, agent: PathBuf, ticks: u32, t0: Instant) -> App {
    let mut options = folders.options(ExperimentConfig::default());
    options.watch = Some((Watched::Saved(agent), PlayChoices::default()));
    let mut app = app(&options, t0);
    settle(&mut app, t0, watch_ready);
    let now = play_for(&mut app, t0, ticks);
    press(&mut app, KeyCode::Char('p'), now);
    app
}

/// The tick and Mario's x, as the HUD shows them.
fn tick_and_x(app: &App) -> (u32, i32) {
    let screen = text(app);
    let hud = screen.lines().next().unwrap().to_string();
    let after = |label: &str| {
        hud.split(label)
            .nth(1)
            .and_then(|s| s.split_whitespace().next())
            .unwrap_or_else(|| panic!("no {label} in the HUD: {hud}"))
            .to_string()
    };
    (
        after(" tick ").parse().unwrap(),
        after(" x ").parse().unwrap(),
    )
}

#[test]
fn watch_an_agent_step_and_rewind_it_and_see_its_episode_summary() {
    let folders = Folders::new();
    let agent = trained_agent(&folders);
    let broken = folders.agents().join("broken.agent");
    write_junk(&broken);
    touch(&agent);
    touch(&broken);
    let t0 = Instant::now();
    let mut app = watch_list(&folders, t0);
    insta::assert_snapshot!(
        "watch_list",
        folders.mask(&draw(&app).backend().to_string())
    );

    // The expert is first, then the broken file, which cannot be watched.
    press(&mut app, KeyCode::Down, t0);
    press(&mut app, KeyCode::Enter, t0);
    assert!(app.screen.is::<WatchState>());
    press(&mut app, KeyCode::Down, t0);
    press(&mut app, KeyCode::Enter, t0);
    let setup = app.shown::<SetupState>().expect("a level is chosen first");
    assert_eq!(setup.watch, Some(Watched::Saved(agent)));
    press(&mut app, KeyCode::Enter, t0);
    settle(&mut app, t0, watch_ready);

    // Two seconds of play, then paused.
    let now = play_for(&mut app, t0, 48);
    press(&mut app, KeyCode::Char('p'), now);
    let (tick, x) = tick_and_x(&app);
    assert_eq!(tick, 48);
    insta::assert_snapshot!("watch_playing", draw(&app).backend());
    // Paused, time passes and nothing moves.
    let later = play_for(&mut app, now, 24);
    assert_eq!(tick_and_x(&app), (tick, x));
    // Back to the start a tick at a time (the agent may stand still for a while, so
    // all the way: it has moved since), then forward again to the same place.
    for _ in 0..tick {
        press(&mut app, KeyCode::Left, later);
    }
    let (back, x_back) = tick_and_x(&app);
    assert_eq!(back, 0);
    assert_ne!(x_back, x, "at the start Mario stood elsewhere");
    for _ in 0..tick {
        press(&mut app, KeyCode::Right, later);
    }
    assert_eq!(tick_and_x(&app), (tick, x));
    press(&mut app, KeyCode::Home, later);
    assert_eq!(tick_and_x(&app).0, 0);

    // On to the end (the agent's 400-tick limit at the latest) at 4×.
    press(&mut app, KeyCode::Char('p'), later);
    press(&mut app, KeyCode::Char('+'), later);
    press(&mut app, KeyCode::Char('+'), later);
    play_for(&mut app, later, 400);
    let screen = text(&app);
    assert!(screen.contains("episode summary"), "{screen}");
    assert!(screen.contains("seen in training"), "{screen}");
}

#[test]
fn the_action_taken_is_marked_and_its_bar_coloured() {
    let folders = Folders::new();
    let agent = trained_agent(&folders);
    let app = paused_watching(&folders, agent, 30, Instant::now());
    let buf = buffer(&app);
    let screen = text(&app);
    let mut chosen_rows = 0;
    // The panel, right of the world.
    let panel = (app_support::W - agent_view::WIDTH) as usize;
    for (y, line) in screen.lines().enumerate() {
        let line: String = line.chars().skip(panel).collect();
        let bars: Vec<_> = line
            .chars()
            .enumerate()
            .map(|(x, c)| (x + panel, c))
            .filter(|&(_, c)| c == '█')
            .map(|(x, _)| buf[(x as u16, y as u16)].fg)
            .collect();
        if line.starts_with("│▶ ") {
            chosen_rows += 1;
            // The action taken has the best value: the longest bar.
            assert!(!bars.is_empty(), "{line}");
            assert!(bars.iter().all(|&c| c == CHOSEN), "{line}");
        } else {
            assert!(bars.iter().all(|&c| c == OTHER), "{line}");
        }
    }
    assert_eq!(chosen_rows, 1, "{screen}");
}

#[test]
fn an_identity_agent_is_listed_and_watched_as_what_it_is() {
    let folders = Folders::new();
    let agent = trained_in(&folders, Space::Identity);
    let t0 = Instant::now();
    // Its space in the k column, which widens to hold the word.
    let list = text(&watch_list(&folders, t0));
    let end = |line: &str, word: &str| line.find(word).map(|i| i + word.len());
    let header = list.lines().find(|l| l.contains("episodes")).unwrap();
    let row = list.lines().find(|l| l.contains("kidentity-t0")).unwrap();
    assert_eq!(end(row, "identity "), end(header, "k "), "{list}");

    let screen = text(&paused_watching(&folders, agent, 10, t0));
    for shown in [
        "(identity, 40 episodes)",
        "identity: the 9 scaled",
        "cell [",
    ] {
        assert!(screen.contains(shown), "{shown}: {screen}");
    }
}

#[test]
fn a_bad_agent_file_shows_its_error_in_the_screen() {
    let folders = Folders::new();
    let broken = folders.agents().join("broken.agent");
    write_junk(&broken);
    let t0 = Instant::now();
    let mut options = folders.options(ExperimentConfig::default());
    options.watch = Some((Watched::Saved(broken), PlayChoices::default()));
    let mut app = app(&options, t0);
    settle(&mut app, t0, watch_ready);
    let screen = text(&app);
    assert!(
        screen.contains("broken.agent cannot be watched"),
        "{screen}"
    );
    assert!(screen.contains("not a saved agent file"), "{screen}");
    // Esc: the list, where it shows the same error once the file is chosen.
    press(&mut app, KeyCode::Esc, t0);
    settle(&mut app, t0, watch_ready);
    press(&mut app, KeyCode::Down, t0);
    assert!(text(&app).contains("not a saved agent file"));
}

#[test]
fn the_expert_is_offered_first_and_runs_right_along_the_path_it_draws() {
    let folders = Folders::new();
    let t0 = Instant::now();
    let mut app = watch_list(&folders, t0);
    let list = text(&app);
    assert!(list.contains("▶ A* expert (built-in)"), "{list}");
    assert!(list.contains("No saved agents yet."), "{list}");

    press(&mut app, KeyCode::Enter, t0);
    let setup = app.shown::<SetupState>().expect("a level is chosen first");
    assert_eq!(setup.watch, Some(Watched::Expert));
    press(&mut app, KeyCode::Enter, t0);
    settle(&mut app, t0, watch_ready);
    let (_, x0) = tick_and_x(&app);
    let now = play_for(&mut app, t0, 48);
    press(&mut app, KeyCode::Char('p'), now);
    let (tick, x) = tick_and_x(&app);
    assert_eq!(tick, 48);
    assert!(x > x0 + 100, "in 2 s Mario went from {x0} to {x}");
    let buf = buffer(&app);
    let dots = buf
        .content()
        .iter()
        .filter(|c| c.symbol() == "•" && c.fg == PLAN)
        .count();
    assert!(dots >= 3, "the planned path is drawn: {dots} dots");
    let screen = text(&app);
    assert!(screen.contains("what the expert plans"), "{screen}");
    insta::assert_snapshot!("watch_expert", draw(&app).backend());

    // A tick back and on again: the same moment, planned the same.
    press(&mut app, KeyCode::Left, now);
    press(&mut app, KeyCode::Right, now);
    assert_eq!(tick_and_x(&app), (tick, x));
    assert_eq!(buffer(&app), buf);
}
