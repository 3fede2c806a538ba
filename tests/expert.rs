//! The A* expert: it wins generated levels, plays the same way every time, takes over a
//! game in progress, and tells where it plans to go.

use std::sync::Arc;

use mario_pca::engine::generator::{GenParams, generate};
use mario_pca::engine::{Buttons, Mode, Status, World, WorldConfig};
use mario_pca::learn::demonstrators::RunRight;
use mario_pca::learn::expert::Expert;

fn world(seed: u64, difficulty: u32, mode: Mode) -> World {
    let level = generate(&GenParams {
        seed,
        difficulty,
        ..GenParams::default()
    });
    let config = WorldConfig {
        mode,
        difficulty,
        ..WorldConfig::default()
    };
    World::new(Arc::new(level), &config)
}

/// Let the expert play to the end; the buttons it held.
fn play(expert: &mut Expert, world: &mut World) -> Vec<Buttons> {
    let mut keys = Vec::new();
    while !world.is_over() {
        let b = expert.act(world);
        world.step(b);
        keys.push(b);
    }
    keys
}

#[test]
fn the_expert_wins_fixed_generated_levels_in_every_mode() {
    for (seed, difficulty, mode) in [
        (17, 0, Mode::Small),
        (424_242, 0, Mode::Large),
        (999_001, 0, Mode::Fire),
        (5, 1, Mode::Small),
        (77, 2, Mode::Large),
    ] {
        let mut w = world(seed, difficulty, mode);
        play(&mut Expert::default(), &mut w);
        assert_eq!(
            w.status(),
            Status::Won,
            "level {seed} at difficulty {difficulty}, {mode:?}: stopped at x = {} after {} ticks",
            w.mario().x,
            w.ticks()
        );
    }
}

#[test]
fn the_same_level_gives_the_same_play() {
    let mut a = world(31, 1, Mode::Fire);
    let mut b = a.clone();
    let keys = play(&mut Expert::default(), &mut a);
    assert_eq!(play(&mut Expert::default(), &mut b), keys);
    assert_eq!(a.state_hash(), b.state_hash());
    assert!(keys.iter().any(|k| k.has(Buttons::JUMP)));
}

#[test]
fn the_expert_takes_over_a_game_in_progress_and_shows_its_path() {
    let mut w = world(8, 0, Mode::Large);
    let mut expert = Expert::default();
    assert!(expert.planned_path().is_empty());
    let mut right = RunRight::new();
    // A person plays a while, the expert a while, the person again, then the expert.
    for _ in 0..60 {
        w.step(right.act());
    }
    for _ in 0..30 {
        let b = expert.act(&w);
        w.step(b);
    }
    let path = expert.planned_path();
    assert!(path.len() > 3, "{path:?}");
    let x = w.mario().x;
    assert!(
        (path[0].0 - x).abs() < 40.0,
        "starts near Mario: {path:?} vs {x}"
    );
    assert!(path.last().unwrap().0 > x + 50.0, "goes right: {path:?}");
    for _ in 0..20 {
        w.step(Buttons::LEFT);
    }
    play(&mut expert, &mut w);
    assert_eq!(w.status(), Status::Won, "stopped at x = {}", w.mario().x);
}

#[test]
fn evaluate_and_record_take_the_built_in_players() {
    let run = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_mario-pca"))
            .args(args)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
        (
            out.status.success(),
            String::from_utf8(out.stdout).unwrap(),
            stderr,
        )
    };
    let (ok, json, err) = run(&["evaluate", "--agent", "astar", "--episodes", "2", "--json"]);
    assert!(ok, "{err}");
    let e: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(e["episodes"], 2);
    assert_eq!(e["wins"], 2, "{json}");
    assert_eq!(e["win_rate"], 1.0);
    for key in ["mean_reward", "mean_distance", "ms_per_tick"] {
        assert!(e[key].as_f64().is_some_and(|v| v > 0.0), "{key} in {json}");
    }
    let (ok, _, err) = run(&["evaluate", "--agent", "left"]);
    assert!(!ok && err.contains("not an agent"), "{err}");
    let (ok, _, err) = run(&["evaluate", "some.agent", "--difficulty", "2"]);
    assert!(!ok && err.contains("cannot be used"), "{err}");

    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a.demo");
    let (ok, said, err) = run(&[
        "record",
        "--agent",
        "astar",
        "--episodes",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(said.contains("A* expert"), "{said}");
    let demo = mario_pca::learn::demo::Demo::load(&out).unwrap();
    assert_eq!(demo.source, "A* expert");
}
