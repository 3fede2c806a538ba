//! The real binary in a pseudo-terminal: open Play, hold right, see Mario move, quit,
//! and find the terminal restored. Once as a legacy terminal (repeated presses), once
//! with the kitty keyboard protocol (a press, then a release a second later). And
//! training in the app, quit mid-session: the workers stop, the agent is saved, and the
//! terminal is restored before the app says where.

mod app_support;

use std::time::{Duration, Instant};

use app_support::pty::{PATIENCE, Running, assert_restored, assert_restored_then_printed, find};

#[test]
fn legacy_terminal_repeated_presses_move_mario_and_quitting_restores_the_terminal() {
    let mut app = Running::start(&["play", "--seed", "1", "--input", "legacy"]);
    app.wait_for("REC");
    app.wait_for("legacy");
    // Let Mario land first.
    let before = app.wait_until_still(8);
    // A held key in a legacy terminal: one press, then auto-repeats at about 30 Hz,
    // for as long as it takes the app to walk him 48 pixels.
    let deadline = Instant::now() + PATIENCE;
    while app.mario_x() <= before + 48 {
        assert!(
            Instant::now() < deadline,
            "Mario never walked right while the key was held"
        );
        app.send(b"\x1b[C");
        std::thread::sleep(Duration::from_millis(33));
    }
    let raw = app.quit();
    assert_restored(&raw, false);
}

#[test]
fn kitty_protocol_press_and_release_hold_right_for_exactly_that_long() {
    let mut app = Running::start(&["play", "--seed", "1", "--input", "kitty"]);
    app.wait_for("REC");
    app.wait_for("key releases");
    let before = app.wait_until_still(8);
    // Right arrow pressed (event type 1), held with no repeats until he has walked
    // 48 pixels, released (3).
    app.send(b"\x1b[1;1:1C");
    app.wait_for_x("Mario walking right while the key is held", |x| {
        x > before + 48
    });
    app.send(b"\x1b[1;1:3C");
    // Released: he slides to a stop (speed × 0.89 a tick, about 20 ticks), and stays.
    let stopped = app.wait_until_still(12);
    app.wait_until_still(12);
    assert_eq!(
        app.mario_x(),
        stopped,
        "Mario stands still once the key is up"
    );
    let raw = app.quit();
    assert_restored(&raw, true);
}

#[test]
fn training_in_the_app_quit_mid_session_saves_the_agent_and_restores_the_terminal() {
    let mut app = Running::start(&[
        "train",
        "--k",
        "2",
        "--episodes",
        "1000000",
        "--input",
        "legacy",
    ]);
    app.wait_for("training");
    app.wait_for("k2 t0");
    app.wait_until("an episode done", |screen| {
        screen
            .split("/1000000 episodes")
            .next()
            .is_some_and(|before| {
                let done = before.rsplit(' ').next().unwrap_or_default();
                done.parse::<u64>().is_ok_and(|n| n > 0)
            })
    });
    let (raw, dir) = app.quit_in_folder();
    let agents = dir.path().join("saves/agents");
    let saved: Vec<String> = std::fs::read_dir(&agents)
        .expect("the agents folder")
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(saved.len(), 1, "{saved:?}");
    assert!(
        saved[0].starts_with("k2-t0-") && saved[0].ends_with("ep-s1.agent"),
        "{saved:?}"
    );
    let episodes: usize = saved[0]["k2-t0-".len()..saved[0].len() - "ep-s1.agent".len()]
        .parse()
        .unwrap();
    assert!((1..1_000_000).contains(&episodes), "{episodes}");
    assert_restored_then_printed(&raw, false, &format!("saved saves/agents/{}\r\n", saved[0]));
}

#[test]
fn a_background_task_that_panics_ends_the_app_and_its_message_follows_the_restored_terminal() {
    let app = Running::start_with(
        &["play", "--seed", "1", "--input", "kitty"],
        &[("MARIO_PCA_TEST_PANIC", "1")],
    );
    let (raw, _dir, status) = app.wait_for_exit();
    assert!(!status.success(), "the app fails: {status:?}");
    let leave = find(&raw, b"\x1b[?1049l").expect("the alternate screen is left");
    assert!(leave > find(&raw, b"\x1b[?1049h").expect("the alternate screen was entered"));
    let pop = find(&raw, b"\x1b[<1u").expect("the keyboard flags are popped");
    assert!(find(&raw, b"\x1b[>").unwrap() < pop && pop < leave);
    let shown = find(&raw, b"\x1b[?25h").expect("the cursor is shown again");
    assert!(shown > find(&raw, b"\x1b[?25l").unwrap_or(0));
    // After the terminal is back: the panic's message (with its thread and place), and
    // the error that ended the app; nothing drawn.
    let tail = String::from_utf8_lossy(&raw[leave..]);
    let message = "a background task panicked, as MARIO_PCA_TEST_PANIC asks";
    let at = tail
        .find(message)
        .unwrap_or_else(|| panic!("{message:?} in {tail:?}"));
    assert!(
        tail[..at].contains("thread 'background' panicked at src/app/background.rs"),
        "{tail:?}"
    );
    let after = tail[at..].replace("\x1b[?25h", "");
    assert!(
        after.contains("error: a background task panicked"),
        "{tail:?}"
    );
    assert!(!after.contains('\x1b'), "drawn after the message: {tail:?}");
}

#[test]
fn without_a_terminal_the_app_says_it_needs_one_and_writes_nothing_to_stdout() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .arg("play")
        .current_dir(dir.path())
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(
        out.stdout.is_empty(),
        "{:?}",
        String::from_utf8_lossy(&out.stdout)
    );
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(said.contains("the app needs a terminal"), "{said}");
}
