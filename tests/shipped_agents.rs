//! The agents shipped in saves/agents: the smallest is exactly what its command in
//! saves/README.md trains now (else regenerate them as it says), every one loads and
//! plays, and on a fresh clone the app's Watch screen lists them all.

#[cfg(feature = "tui")]
mod app_support;

use std::path::{Path, PathBuf};
use std::process::Command;

use mario_pca::learn::agent::Agent;
use mario_pca::learn::train::evaluate;

/// The shipped agents, with the episodes each was trained for.
const SHIPPED: [(&str, usize); 3] = [
    ("k2-100ep-s1.agent", 100),
    ("k2-3000ep-s1.agent", 3000),
    ("k4-5000ep-s1.agent", 5000),
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn shipped(name: &str) -> PathBuf {
    root().join("saves/agents").join(name)
}

#[test]
fn the_smallest_shipped_agent_is_what_its_command_trains_now() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("k2.agent");
    // saves/README.md's command, run where a user runs it: the repository's root.
    let run = Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args([
            "train",
            "--k",
            "2",
            "--episodes",
            "100",
            "--seed",
            "1",
            "--tilings",
            "1",
        ])
        .args(["--headless", "--out"])
        .arg(&out)
        .current_dir(root())
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let path = shipped("k2-100ep-s1.agent");
    let file = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        std::fs::read(&out).unwrap() == file,
        "{} is stale: regenerate saves/agents as saves/README.md says",
        path.display()
    );
}

#[test]
fn every_shipped_agent_loads_and_plays_and_all_are_small() {
    let mut total = 0;
    for (name, episodes) in SHIPPED {
        let path = shipped(name);
        total += std::fs::metadata(&path).unwrap().len();
        let agent = Agent::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(agent.episodes(), episodes, "{name}");
        let played = evaluate(&agent, 3, 1_000_003).unwrap();
        for o in played {
            assert!(o.ticks > 0 && o.distance > 100.0, "{name}: {o:?}");
        }
    }
    assert!(total < 512 * 1024, "the shipped agents take {total} bytes");
}

#[cfg(feature = "tui")]
#[test]
fn on_a_fresh_clone_watch_lists_the_shipped_agents() {
    use app_support::{app, press, settle, text};
    use mario_pca::app::AppOptions;
    use mario_pca::app::screens::Screen;
    use mario_pca::app::screens::watch::WatchState;
    use ratatui::crossterm::event::KeyCode;
    use std::time::Instant;

    // The app's own folders, relative to where it is started: the repository's root,
    // which is where cargo runs the tests.
    let options = AppOptions::default();
    assert_eq!(
        std::env::current_dir().unwrap().canonicalize().unwrap(),
        root().canonicalize().unwrap()
    );
    let t0 = Instant::now();
    let mut app = app(&options, t0);
    press(&mut app, KeyCode::Char('w'), t0);
    settle(&mut app, t0, |a| {
        a.shown::<WatchState>().is_some_and(|w| !w.busy())
    });
    let screen = text(&app);
    for (name, episodes) in SHIPPED {
        // Listed and read: its row shows the episodes it was trained for.
        let row = screen.lines().find(|l| l.contains(name));
        let read = row.is_some_and(|r| r.split_whitespace().any(|w| w == episodes.to_string()));
        assert!(
            read,
            "{name} not listed with {episodes} episodes:\n{screen}"
        );
    }
}
