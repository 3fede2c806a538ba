//! `mario-pca trace`, run as a user would: on generated levels, against every episode of
//! the original Java engine in the fixtures, and with its reward column.

mod cli_support;
mod java_csv;

use std::collections::BTreeMap;
use std::path::Path;

use cli_support::{fails, ok};
use java_csv::read_csv;

fn fixture(name: &str) -> Vec<BTreeMap<String, String>> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/java-episodes")
        .join(name);
    read_csv(&std::fs::read_to_string(path).unwrap())
}

fn f32_of(s: &str) -> f32 {
    s.parse().unwrap()
}

/// `trace`'s rows for a Java episode's level and script, played from the generator,
/// with `extra` options.
fn trace_episode(
    outcome: &BTreeMap<String, String>,
    script: &str,
    extra: &[&str],
) -> Vec<BTreeMap<String, String>> {
    let args = [
        "trace",
        "--seed",
        &outcome["seed"],
        "--difficulty",
        &outcome["difficulty"],
        "--type",
        &outcome["type"],
        "--length",
        "256",
        "--mode",
        "fire",
        "--keys",
        script,
    ];
    read_csv(&ok(&[&args[..], extra].concat()))
}

#[test]
fn trace_of_a_seed_ends_java_episodes_as_the_original_engine_did() {
    let outcomes = fixture("java_outcomes.csv");
    let scripts = fixture("scripts.csv");
    let traces = fixture("traces.csv");
    let mut checked_ticks = 0;
    for java in &outcomes {
        let (id, agent) = (&java["id"], &java["agent"]);
        let is = |r: &&BTreeMap<String, String>| &r["id"] == id && &r["agent"] == agent;
        let rows = trace_episode(java, &scripts.iter().find(is).unwrap()["script"], &[]);
        let mut total = 0.0;
        let mut running = Vec::new();
        for r in &rows {
            total += r["reward"].parse::<f64>().unwrap();
            running.push(total);
        }
        let end = rows.iter().position(|r| r["status"] != "2").unwrap();
        let (ours, theirs) = (&rows[end], java);
        let what = format!("{id} {agent}");
        assert_eq!(ours["tick"], theirs["ticks"], "{what}: length");
        assert_eq!(ours["status"], theirs["status"], "{what}");
        assert_eq!(f32_of(&ours["x"]), f32_of(&theirs["x"]), "{what}: x");
        assert_eq!(f32_of(&ours["y"]), f32_of(&theirs["y"]), "{what}: y");
        for key in ["mode", "coins", "kills"] {
            assert_eq!(ours[key], theirs[key], "{what}: {key}");
        }
        assert_eq!(
            running[end],
            theirs["reward"].parse::<f64>().unwrap(),
            "{what}: the episode's reward"
        );
        for t in traces.iter().filter(is) {
            let tick: usize = t["tick"].parse().unwrap();
            let what = format!("{what} tick {tick}");
            assert_eq!(f32_of(&rows[tick]["x"]), f32_of(&t["x"]), "{what}: x");
            assert_eq!(f32_of(&rows[tick]["y"]), f32_of(&t["y"]), "{what}: y");
            let reward: f64 = t["reward"].parse().unwrap();
            assert_eq!(running[tick], reward, "{what}: running reward");
            checked_ticks += 1;
        }
    }
    assert_eq!(
        checked_ticks,
        traces.len(),
        "every traced tick was compared"
    );
}

#[test]
fn the_kills_reading_pays_kills_instead_of_stomps() {
    let (id, agent) = ("d2-s174916-castle", "runright");
    let is = |r: &&BTreeMap<String, String>| r["id"] == id && r["agent"] == agent;
    let outcomes = fixture("java_outcomes.csv");
    let java = outcomes.iter().find(is).unwrap();
    let scripts = fixture("scripts.csv");
    let script = &scripts.iter().find(is).unwrap()["script"];
    let total = |reading: &str| -> f64 {
        let rows = trace_episode(java, script, &["--reward", reading]);
        let end = rows.iter().position(|r| r["status"] != "2").unwrap();
        rows[..=end]
            .iter()
            .map(|r| r["reward"].parse::<f64>().unwrap())
            .sum()
    };
    let n = |key: &str| java[key].parse::<f64>().unwrap();
    assert_eq!(total("original"), n("reward"));
    // Seven stomps, four of them kills: three took wings or landed on shells.
    assert_eq!((n("stomps"), n("kills")), (7.0, 4.0));
    assert_eq!(total("kills"), n("reward") - 10.0 * 7.0 + 10.0 * 4.0);
}

#[test]
fn trace_of_a_seed_plays_the_level_that_levels_show_prints() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("level.txt");
    let gen_args = ["--seed", "77", "--difficulty", "2", "--type", "underground"];
    let text = ok(&[&["levels", "show"][..], &gen_args].concat());
    std::fs::write(&path, text).unwrap();
    let keys = [
        "--mode",
        "large",
        "--keys",
        "40:RS,12:RSJ,30:RS,12:RSJ,200:RS",
    ];
    let generated = ok(&[&["trace"][..], &gen_args, &keys].concat());
    let from_file = ok(&[
        &[
            "trace",
            "--level",
            path.to_str().unwrap(),
            "--difficulty",
            "2",
        ][..],
        &keys,
    ]
    .concat());
    assert_eq!(generated, from_file);
    assert!(generated.starts_with("tick,x,y,xa,ya,onGround,mode,status,coins,kills,reward\n"));
    assert_eq!(generated.lines().count(), 1 + 1 + 294);
}

#[test]
fn trace_needs_one_level_and_says_so() {
    fails(&["trace", "--keys", "5:R"], "--level");
    fails(
        &["trace", "--level", "x.txt", "--seed", "3", "--keys", "5:R"],
        "cannot be used with",
    );
    fails(
        &[
            "trace", "--level", "x.txt", "--type", "castle", "--keys", "5:R",
        ],
        "cannot be used with",
    );
    fails(
        &["trace", "--level", "no-such-level.txt", "--keys", "5:R"],
        "no-such-level.txt",
    );
}
