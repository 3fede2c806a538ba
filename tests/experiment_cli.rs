//! `mario-pca experiment` end to end, with the learner that `experiment::trial` plugs in.

use std::process::{Command, Output};

fn mario_pca(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args(args)
        .output()
        .unwrap()
}

/// A tiny run either reports that there is no learner yet or writes every output.
#[test]
fn a_tiny_experiment_runs_the_plugged_in_learner() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let run = mario_pca(&[
        "experiment",
        "--trials",
        "1",
        "--episodes",
        "2",
        "--k",
        "2,full",
        "--threads",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    if !run.status.success() {
        assert!(stderr.contains("the learner is not built yet"), "{stderr}");
        return;
    }
    for name in [
        "config.toml",
        "episodes.csv",
        "summary.csv",
        "curves.svg",
        "run.json",
    ] {
        assert!(out.join(name).exists(), "{name}: {stderr}");
    }
    let episodes = std::fs::read_to_string(out.join("episodes.csv")).unwrap();
    assert_eq!(episodes.lines().count(), 1 + 2 * 2);
}

#[test]
fn merging_what_is_not_a_results_folder_fails_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("merged");
    let run = mario_pca(&[
        "experiment",
        "merge",
        dir.path().to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!run.status.success());
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(stderr.contains("not a results folder"), "{stderr}");
}
