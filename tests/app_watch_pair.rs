//! Two players watched on one level: picked on the Watch list (B marks the one beside),
//! drawn one above the other at 80×24 and 120×40 (snapshots of `mario-pca screenshot`'s
//! frame), starting together and taking the same ticks; pause, step, rewind and restart
//! act on both; one whose episode ends waits at its end while the other plays on.

mod app_support;

use std::path::PathBuf;
use std::time::Instant;

use app_support::{Folders, buffer_text, play_for, press, settle, text};
use mario_pca::app::App;
use mario_pca::app::choice::PlayChoices;
use mario_pca::app::greedy_run::GreedyRun;
use mario_pca::app::screens::Screen;
use mario_pca::app::screens::setup::SetupState;
use mario_pca::app::screens::watch::{Viewer, WatchState, Watched};
use mario_pca::app::screenshot::{Shot, ShotOptions, frame};
use mario_pca::app::widgets::world_view::Zoom;
use ratatui::crossterm::event::KeyCode;

/// A shipped agent, trained for 100 episodes: it still loses.
fn novice() -> PathBuf {
    PathBuf::from("saves/agents/k2-100ep-s1.agent")
}

/// A shipped agent trained for 3000.
fn trained() -> PathBuf {
    PathBuf::from("saves/agents/k2-3000ep-s1.agent")
}

fn pair_shot(size: (u16, u16)) -> String {
    let buffer = frame(&ShotOptions {
        shot: Shot::Watch(Watched::Saved(novice()), Some(Watched::Saved(trained()))),
        choices: PlayChoices::default(),
        size,
        ticks: 60,
        zoom: Zoom::Fit,
        levels_dir: PathBuf::from("levels"),
    })
    .unwrap();
    buffer_text(&buffer)
}

/// The tick each HUD shows, top to bottom.
fn hud_ticks(screen: &str) -> Vec<u32> {
    screen
        .lines()
        .filter_map(|l| {
            l.split(" tick ")
                .nth(1)?
                .split_whitespace()
                .next()?
                .parse()
                .ok()
        })
        .collect()
}

#[test]
fn two_agents_at_80x24_and_120x40_one_above_the_other_at_the_same_tick() {
    for (size, name) in [((80, 24), "pair_80x24"), ((120, 40), "pair_120x40")] {
        let screen = pair_shot(size);
        let novice_at = screen.find("k2-100ep-s1.agent (k 2, 100 episodes)");
        let trained_at = screen.find("k2-3000ep-s1.agent (k 2, 3000 episodes)");
        assert!(
            novice_at.is_some_and(|n| trained_at.is_some_and(|t| n < t)),
            "the first chosen above the other:\n{screen}"
        );
        assert_eq!(
            screen.matches(" reward ").count(),
            2,
            "a reward each:\n{screen}"
        );
        if size.0 >= 100 {
            assert_eq!(hud_ticks(&screen), [60, 60], "{screen}");
        }
        let bar = screen.lines().last().unwrap();
        assert!(
            bar.contains("pause") && !bar.contains("panel"),
            "no panel to bring in: {bar}"
        );
        insta::assert_snapshot!(name, screen);
    }
}

fn viewer(app: &App) -> &Viewer {
    app.shown::<WatchState>()
        .and_then(|w| w.viewer.as_ref())
        .expect("watching")
}

fn ticks(app: &App) -> (u32, u32) {
    let v = viewer(app);
    let tick = |r: Option<&GreedyRun>| r.expect("loaded").now().env.info().ticks;
    (tick(v.run()), tick(v.beside_run()))
}

fn ended(run: Option<&GreedyRun>) -> bool {
    run.is_some_and(|r| r.now().ended.is_some())
}

#[test]
fn picked_on_the_list_both_play_the_same_ticks_and_the_keys_act_on_both() {
    let folders = Folders::new();
    std::fs::create_dir_all(folders.agents()).unwrap();
    std::fs::copy(novice(), folders.agents().join("k2-100ep-s1.agent")).unwrap();
    let t0 = Instant::now();
    let mut app = app_support::app(&folders.options(Default::default()), t0);
    press(&mut app, KeyCode::Char('w'), t0);
    settle(&mut app, t0, |a| {
        a.shown::<WatchState>().is_some_and(|w| !w.busy())
    });
    // B on the expert marks it; Enter on the agent sets the two on one level.
    press(&mut app, KeyCode::Char('b'), t0);
    assert!(
        text(&app).contains("beside: A* expert (built-in)"),
        "{}",
        text(&app)
    );
    press(&mut app, KeyCode::Down, t0);
    press(&mut app, KeyCode::Enter, t0);
    let setup = app.shown::<SetupState>().expect("the level set-up");
    assert_eq!(setup.beside, Some(Watched::Expert));
    assert!(
        text(&app).contains("Watch k2-100ep-s1.agent beside A* expert (built-in)"),
        "{}",
        text(&app)
    );
    press(&mut app, KeyCode::Enter, t0);
    settle(&mut app, t0, |a| {
        a.shown::<WatchState>()
            .and_then(|w| w.viewer.as_ref())
            .is_some_and(|v| v.run().is_some() && v.beside_run().is_some())
    });
    assert_eq!(viewer(&app).beside(), Some(&Watched::Expert));

    // Two seconds: both took the same 48 ticks.
    let now = play_for(&mut app, t0, 48);
    assert_eq!(ticks(&app), (48, 48));
    // Paused, neither moves; stepped, both do.
    press(&mut app, KeyCode::Char('p'), now);
    let now = play_for(&mut app, now, 24);
    assert_eq!(ticks(&app), (48, 48));
    press(&mut app, KeyCode::Right, now);
    assert_eq!(ticks(&app), (49, 49));
    press(&mut app, KeyCode::Left, now);
    press(&mut app, KeyCode::Left, now);
    assert_eq!(ticks(&app), (47, 47));
    press(&mut app, KeyCode::Home, now);
    assert_eq!(ticks(&app), (0, 0));
    // Stepped on from the rewind, then played again from the start, the agent makes the
    // same moves (the expert plans afresh from a world it did not expect).
    let x_at = |app: &App| viewer(app).run().unwrap().now().env.world().mario().x;
    for _ in 0..47 {
        press(&mut app, KeyCode::Right, now);
    }
    let replayed = x_at(&app);
    press(&mut app, KeyCode::Char('r'), now);
    assert_eq!(ticks(&app), (0, 0));
    let now = play_for(&mut app, now, 47);
    assert_eq!(ticks(&app), (47, 47));
    assert_eq!(x_at(&app), replayed);

    // To the first end: the one that ended waits there while the other plays on.
    let mut now = now;
    while !ended(viewer(&app).run()) && !ended(viewer(&app).beside_run()) {
        now = play_for(&mut app, now, 24);
        assert!(ticks(&app).0 < 5000, "neither episode ends");
    }
    let first_ended = ended(viewer(&app).run());
    let order = |(a, b): (u32, u32)| if first_ended { (a, b) } else { (b, a) };
    let (waits, plays) = order(ticks(&app));
    play_for(&mut app, now, 24);
    let (waited, played) = order(ticks(&app));
    assert_eq!(waited, waits, "the ended one waits at its end");
    let other = if first_ended {
        viewer(&app).beside_run()
    } else {
        viewer(&app).run()
    };
    assert!(
        played > plays || ended(other),
        "the other plays on: {plays} then {played}"
    );
    let screen = text(&app);
    assert!(
        [
            "Mario was hit",
            "Mario fell into a pit",
            "Time is up",
            "Level complete!"
        ]
        .iter()
        .any(|e| screen.contains(e)),
        "the HUD says how the ended one ended:\n{screen}"
    );
}
