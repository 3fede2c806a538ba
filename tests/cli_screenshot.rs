//! `mario-pca screenshot`, run as a user would: a frame of the app as SVG.

use std::process::{Command, Output};

use mario_pca::app::svg_frame::{CELL_HEIGHT, CELL_WIDTH, hex};
use mario_pca::app::theme::{colors, palette};
use mario_pca::engine::Theme;

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn a_play_frame_is_an_svg_of_the_terminal_grid_with_the_world_in_colour() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("play.svg");
    let run = run(&[
        "screenshot",
        "--screen",
        "play",
        "--seed",
        "4",
        "--ticks",
        "70",
        "--size",
        "120x40",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let svg = std::fs::read_to_string(&out).unwrap();
    let (w, h) = (120 * CELL_WIDTH, 40 * CELL_HEIGHT);
    assert!(
        svg.starts_with(&format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\""
        )),
        "{}",
        &svg[..200]
    );
    assert!(svg.trim_end().ends_with("</svg>"));
    // The world in its colours: sky, grass, Mario's hat and overalls, a coin.
    let pal = palette(Theme::Overground);
    for (what, color) in [
        ("sky", pal.sky),
        ("grass", pal.grass),
        ("hat", colors::MARIO_RED),
        ("overalls", colors::MARIO_BLUE),
        ("coin", colors::COIN),
    ] {
        assert!(
            svg.contains(&format!("fill=\"{}\"", hex(color, ""))),
            "no {what} in the frame"
        );
    }
    // Half-blocks are drawn as rectangles, never as characters; the HUD is text.
    assert!(!svg.contains('▀'));
    assert!(svg.contains(">REC</text>"), "the HUD");
    assert!(svg.contains(">large</text>"), "Mario's mode in the HUD");
}

#[test]
fn every_screen_draws_at_80x24_without_asking_for_a_larger_terminal() {
    let dir = tempfile::tempdir().unwrap();
    for screen in ["menu", "play", "levels", "pca", "train", "watch"] {
        let out = dir.path().join(format!("{screen}.svg"));
        let run = run(&[
            "screenshot",
            "--screen",
            screen,
            "--size",
            "80x24",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(
            run.status.success(),
            "{screen}: {}",
            String::from_utf8_lossy(&run.stderr)
        );
        let svg = std::fs::read_to_string(&out).unwrap();
        assert!(
            !svg.contains("larger"),
            "{screen} asks for a larger terminal"
        );
        // The key bar ends with the way back (or out, on the menu).
        let back = if screen == "menu" { "quit" } else { "Esc" };
        assert!(svg.contains(back), "{screen}: no {back} in the key bar");
    }
}

#[test]
fn an_agent_is_for_watch_only_a_missing_one_and_a_bad_size_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.svg");
    let out = out.to_str().unwrap();
    let refused = run(&[
        "screenshot",
        "--screen",
        "menu",
        "--agent",
        "a.agent",
        "--out",
        out,
    ]);
    assert!(!refused.status.success());
    assert!(
        String::from_utf8_lossy(&refused.stderr)
            .contains("--agent is for --screen watch or watch2")
    );
    let refused = run(&["screenshot", "--size", "120by40", "--out", out]);
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("COLUMNSxROWS"));
    for (screen, flag) in [("watch", "--agent"), ("watch2", "--beside")] {
        let missing = run(&[
            "screenshot",
            "--screen",
            screen,
            flag,
            "no/such.agent",
            "--out",
            out,
        ]);
        assert!(!missing.status.success());
        assert!(String::from_utf8_lossy(&missing.stderr).contains("no/such.agent: no such file"));
    }
}

#[test]
fn watch2_draws_two_players_on_one_level_and_needs_the_second() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("watch2.svg");
    let out = out.to_str().unwrap();
    let drawn = run(&[
        "screenshot",
        "--screen",
        "watch2",
        "--agent",
        "saves/agents/k2-100ep-s1.agent",
        "--beside",
        "expert",
        "--size",
        "80x24",
        "--out",
        out,
    ]);
    assert!(
        drawn.status.success(),
        "{}",
        String::from_utf8_lossy(&drawn.stderr)
    );
    let svg = std::fs::read_to_string(out).unwrap();
    // Words are drawn one by one.
    assert!(svg.contains(">k2-100ep-s1.agent<"), "the agent's HUD");
    assert!(
        svg.contains(">expert<") && svg.contains(">(built-in)<"),
        "the expert's HUD"
    );
    let alone = run(&["screenshot", "--screen", "watch2", "--out", out]);
    assert!(!alone.status.success());
    assert!(String::from_utf8_lossy(&alone.stderr).contains("watch2 needs --beside"));
}
