//! The loop the app exists for, walked in the real binary in a pseudo-terminal at
//! 80×24, as a person would: play a short generated level and save the
//! demonstration; on PCA choose that demonstration instead of the built-in set and
//! fit k = 2; train k = 2 on that basis for 300 episodes; open the saved agent in
//! Watch and see it play. Every step waits for what the screen shows, with a
//! deadline, and the app runs in a temporary folder, so nothing lands in the project.

mod app_support;

use app_support::pty::{Running, assert_restored, hud_number, hud_x};

/// The kitty keyboard protocol's Esc, which a terminal sends once the app has pushed
/// its flags (a lone ESC byte would be read as the start of a sequence).
const ESC: &[u8] = b"\x1b[27u";
const DOWN: &[u8] = b"\x1b[B";
const LEFT: &[u8] = b"\x1b[D";
const RIGHT_PRESSED: &[u8] = b"\x1b[1;1:1C";
const RIGHT_RELEASED: &[u8] = b"\x1b[1;1:3C";

/// The screen's line holding `what`.
fn line_with(screen: &str, what: &str) -> Option<String> {
    screen
        .lines()
        .find(|l| l.contains(what))
        .map(str::to_string)
}

/// The number right after `before` on the screen.
fn number_after(screen: &str, before: &str) -> Option<u64> {
    let rest = &screen[screen.find(before)? + before.len()..];
    rest.split_whitespace().next()?.parse().ok()
}

#[test]
fn play_a_level_fit_pca_on_it_train_k2_on_that_basis_and_watch_the_agent_play() {
    let mut app = Running::start_sized(
        (80, 24),
        &["play", "--seed", "3", "--length", "40", "--input", "kitty"],
        &[],
    );

    // Play: land, hold right until Mario has walked 48 pixels, let go, stop.
    app.wait_for("REC");
    let start = app.wait_until_still(8);
    app.send(RIGHT_PRESSED);
    app.wait_for_x("Mario walking right", |x| x > start + 48);
    app.send(RIGHT_RELEASED);
    app.wait_until_still(8);
    app.send(b"q");
    app.wait_for("demonstration saved to");
    let screen = app.contents();
    assert!(screen.contains("Stopped"), "{screen}");
    let recorded = number_after(&screen, "states recorded").expect("states recorded");
    let demos: Vec<String> = std::fs::read_dir(app.folder().join("saves/demos"))
        .expect("the demonstrations folder")
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(demos.len(), 1, "{demos:?}");
    let demo = &demos[0];
    assert!(demo.starts_with("gen-s3-d0-overground-fire-"), "{demo}");

    // PCA: the built-in set is chosen at first; the demonstration just saved instead,
    // fitted on exactly the states the summary counted; then k = 2.
    app.send(ESC);
    app.wait_for("next play");
    app.send(b"c");
    app.wait_for("[x] default: A* expert");
    app.wait_for(&format!("[ ] {}", &demo[..20]));
    app.send(DOWN);
    app.send(b" ");
    app.wait_until("the demonstration chosen alone", |s| {
        s.contains("[ ] default: A* expert") && s.contains(&format!("[x] {}", &demo[..20]))
    });
    app.wait_for(&format!("fitted on {recorded} states"));
    app.send(LEFT);
    app.send(LEFT);
    app.wait_for("k = 2 keeps");

    // Train: that basis, k = 2 alone, one trial of 300 episodes.
    app.send(ESC);
    app.wait_for("next play");
    app.send(b"t");
    app.wait_for("Train: set up");
    app.wait_for("fitted on 1 demonstration files");
    app.send(DOWN); // from "train" round to the spaces
    app.send(b"4");
    app.send(b"f");
    app.wait_until("k = 2 the only space", |s| {
        line_with(s, "state spaces")
            .is_some_and(|l| l.contains("[2]") && l.matches('[').count() == 1)
    });
    app.send(DOWN);
    app.send(DOWN);
    app.send(b"1");
    app.send(DOWN);
    app.send(b"300");
    app.wait_for("1 agent · 300 episodes in all");
    app.send(b"\r");
    app.wait_for("finished");
    app.wait_for("saved 1 agent to");
    let agent = "k2-t0-300ep-s2015.agent";
    app.wait_for(agent);
    let screen = app.contents();
    assert!(
        screen.contains("300/300 episodes"),
        "all 300 episodes done: {screen}"
    );
    assert!(app.folder().join("saves/agents").join(agent).is_file());

    // Watch: the agent is listed after the expert; chosen, on a level, it plays.
    app.send(b"w");
    app.wait_until("the agent listed with its summary", |s| {
        s.contains("A* expert (built-in)")
            && line_with(s, "k2-t0-300ep")
                .is_some_and(|l| !l.contains("reading") && l.contains(" 300 "))
    });
    app.send(DOWN);
    app.send(b"\r");
    app.wait_for(&format!("Watch {agent}: choose a level"));
    app.send(b"\r");
    app.wait_for(&format!("{agent} (k 2, 300 episodes)"));
    app.wait_until("the agent's HUD", |s| {
        hud_number::<u32>(s, "time").is_some() && hud_x(s).is_some()
    });
    let screen = app.contents();
    let (time0, x0) = (
        hud_number::<u32>(&screen, "time").unwrap(),
        hud_x(&screen).unwrap(),
    );
    app.wait_until("the agent playing on", |s| {
        hud_number::<u32>(s, "time").is_some_and(|t| t + 2 <= time0)
            && hud_x(s).is_some_and(|x| x > x0)
    });

    let raw = app.quit();
    assert_restored(&raw, true);
}
