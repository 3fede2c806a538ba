//! `mario-pca experiment` end to end, with the learner that `experiment::trial` plugs in.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn mario_pca(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args(args)
        .output()
        .unwrap()
}

/// A short configuration: 2 trials × 3 episodes of at most 300 ticks, k = 2, identity
/// and full.
fn tiny_config(dir: &Path) -> PathBuf {
    let path = dir.join("tiny.toml");
    std::fs::write(
        &path,
        "[experiment]\ntrials = 2\nepisodes = 3\nk = [2, \"identity\", \"full\"]\nwindow = 1\n\n[episode]\ntime_limit = 300\n",
    )
    .unwrap();
    path
}

fn run_into(config: &Path, out: &Path, extra: &[&str]) -> String {
    let mut args = vec![
        "experiment",
        "--config",
        config.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let run = mario_pca(&args);
    let stderr = String::from_utf8_lossy(&run.stderr).into_owned();
    assert!(run.status.success(), "{stderr}");
    stderr
}

/// Every output but `run.json` (which holds the wall time).
fn outputs(dir: &Path) -> Vec<(String, Vec<u8>)> {
    [
        "config.toml",
        "episodes.csv",
        "summary.csv",
        "curves.svg",
        "loadings.svg",
    ]
    .iter()
    .map(|n| {
        (
            n.to_string(),
            std::fs::read(dir.join(n)).unwrap_or_else(|e| panic!("{n}: {e}")),
        )
    })
    .collect()
}

#[test]
fn the_real_learner_gives_the_same_results_whatever_the_threads_shards_or_interruptions() {
    let dir = tempfile::tempdir().unwrap();
    let config = tiny_config(dir.path());
    let one = dir.path().join("one");
    run_into(&config, &one, &["--threads", "1"]);
    let episodes = std::fs::read_to_string(one.join("episodes.csv")).unwrap();
    assert_eq!(episodes.lines().count(), 1 + 3 * 2 * 3);
    assert!(
        episodes.starts_with("k,trial,episode,reward,win,distance,kills,coins,ticks,states,dims\n")
    );

    let two = dir.path().join("two");
    run_into(&config, &two, &["--threads", "2"]);
    assert_eq!(outputs(&one), outputs(&two), "threads change nothing");

    // Two shards merged give the unsharded run.
    let (s0, s1) = (dir.path().join("s0"), dir.path().join("s1"));
    run_into(&config, &s0, &["--shard", "0/2"]);
    run_into(&config, &s1, &["--shard", "1/2"]);
    let merged = dir.path().join("merged");
    let run = mario_pca(&[
        "experiment",
        "merge",
        s0.to_str().unwrap(),
        s1.to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert_eq!(
        outputs(&one),
        outputs(&merged),
        "merged shards equal the whole"
    );

    // A run stopped after half its trials, run again, ends where an uninterrupted one does.
    let resumed = dir.path().join("resumed");
    run_into(&config, &resumed, &["--shard", "1/2"]);
    let stderr = run_into(&config, &resumed, &[]);
    assert_eq!(
        outputs(&one),
        outputs(&resumed),
        "resumed equals uninterrupted: {stderr}"
    );
}

#[test]
fn two_runs_started_at_once_on_one_folder_end_with_the_folder_one_run_makes() {
    let dir = tempfile::tempdir().unwrap();
    let config = tiny_config(dir.path());
    let single = dir.path().join("single");
    run_into(&config, &single, &["--threads", "1"]);
    let shared = dir.path().join("shared");
    let start = || {
        Command::new(env!("CARGO_BIN_EXE_mario-pca"))
            .args(["experiment", "--config", config.to_str().unwrap()])
            .args(["--out", shared.to_str().unwrap(), "--threads", "1"])
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap()
    };
    let (a, b) = (start(), start());
    for run in [a, b] {
        let out = run.wait_with_output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    assert_eq!(outputs(&single), outputs(&shared));
    let trials = |d: &Path| -> Vec<(PathBuf, Vec<u8>)> {
        let mut files: Vec<_> = std::fs::read_dir(d.join("trials"))
            .unwrap()
            .map(|e| {
                let path = e.unwrap().path();
                let bytes = std::fs::read(&path).unwrap();
                (PathBuf::from(path.file_name().unwrap()), bytes)
            })
            .collect();
        files.sort();
        files
    };
    // The same trial files, and no temporary file left behind.
    assert_eq!(trials(&single), trials(&shared));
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

#[test]
fn the_report_compares_every_space_with_the_full_state_or_identity_on_paired_trials() {
    let dir = tempfile::tempdir().unwrap();
    let config = tiny_config(dir.path());
    let out = dir.path().join("run");
    let spaces = [
        "--k",
        "4,identity,full",
        "--trials",
        "2",
        "--episodes",
        "20",
    ];
    run_into(&config, &out, &spaces);
    for trial in ["t00000", "t00001"] {
        let file = out.join(format!("trials/kidentity-{trial}.csv"));
        assert!(file.exists(), "{}", file.display());
    }
    let curves = std::fs::read_to_string(out.join("curves.svg")).unwrap();
    assert!(curves.contains(">identity</text>"), "identity has a legend");
    let report = |extra: &[&str]| {
        let args = [&["experiment", "report", out.to_str().unwrap()][..], extra].concat();
        let run = mario_pca(&args);
        let stderr = String::from_utf8_lossy(&run.stderr).into_owned();
        assert!(run.status.success(), "{stderr}");
        String::from_utf8(run.stdout).unwrap()
    };
    let said = report(&[]);
    assert!(said.contains("paired differences from full"), "{said}");
    assert!(said.contains("bootstrap"), "says which interval: {said}");
    let csv = std::fs::read_to_string(out.join("paired.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 4, "{csv}");
    assert!(rows[0].starts_with("k,against,trials,span,first_diff,"));
    assert!(rows[1].starts_with("4,full,2,20,"), "{csv}");
    assert!(rows[2].starts_with("identity,full,2,20,"), "{csv}");
    assert!(rows[3].starts_with("full,full,2,20,0,0,0,"), "{csv}");
    // Against identity, the authors' full-state baseline: full's difference is
    // identity's, negated.
    let said = report(&["--against", "identity"]);
    assert!(said.contains("paired differences from identity"), "{said}");
    let against_identity = std::fs::read_to_string(out.join("paired.csv")).unwrap();
    let rows: Vec<&str> = against_identity.lines().collect();
    assert!(
        rows[1].starts_with("4,identity,2,20,"),
        "{against_identity}"
    );
    assert!(
        rows[2].starts_with("identity,identity,2,20,0,0,0,"),
        "{against_identity}"
    );
    let diff = |csv: &str, row: usize| -> f64 {
        csv.lines()
            .nth(row)
            .unwrap()
            .split(',')
            .nth(4)
            .unwrap()
            .parse()
            .unwrap()
    };
    assert_eq!(diff(&against_identity, 3), -diff(&csv, 2));
    assert_ne!(diff(&csv, 2), 0.0, "identity is not the exact table");
    let run = mario_pca(&[
        "experiment",
        "report",
        out.to_str().unwrap(),
        "--against",
        "5",
    ]);
    assert!(!run.status.success());
    assert!(String::from_utf8_lossy(&run.stderr).contains("no space 5"));
}

#[test]
fn the_report_judges_the_claims_against_each_baseline_and_corrects_them_with_holm() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("claims.toml");
    std::fs::write(
        &config,
        "[experiment]\ntrials = 3\nepisodes = 24\nk = [1, 4, 9, \"full\"]\nwindow = 4\n\n\
         [episode]\ntime_limit = 150\n",
    )
    .unwrap();
    let out = dir.path().join("run");
    run_into(&config, &out, &[]);
    let report = mario_pca(&["experiment", "report", out.to_str().unwrap(), "--holm"]);
    let stderr = String::from_utf8_lossy(&report.stderr).into_owned();
    assert!(report.status.success(), "{stderr}");
    let said = String::from_utf8(report.stdout).unwrap();
    // The convergence table under the paired one, then a claims row per baseline.
    assert!(said.contains("convergence, trial by trial"), "{said}");
    assert!(said.contains("| run | full | 3 | **"), "{said}");
    assert!(said.contains("| run | k = 9 | 3 | **"), "{said}");
    let md = std::fs::read_to_string(out.join("claims.md")).unwrap();
    assert!(said.contains(&md), "claims.md is the table printed");

    // Holm's table: one line per tested row of claims.csv, in its order.
    let csv = std::fs::read_to_string(out.join("claims.csv")).unwrap();
    let tested: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|r| !r[10].is_empty())
        .collect();
    // Claim 1 at k = 1 (2 tests), claim 2 at k = 4 and 9 (2 each; 4 alone against 9),
    // claim 3 at k = 9 (2; none against 9): 2 + 4 + 2 against full, 2 + 2 against 9.
    assert_eq!(tested.len(), 12, "{csv}");
    let holm = said
        .split("Holm's correction over the 12 tests")
        .nth(1)
        .unwrap_or_else(|| panic!("no Holm table: {said}"));
    let (holm, corrected) = holm
        .split_once("The claims after Holm's correction")
        .unwrap_or_else(|| panic!("no corrected claims: {holm}"));
    let lines: Vec<&str> = holm.lines().filter(|l| l.starts_with("run ")).collect();
    assert_eq!(lines.len(), 12, "{holm}");
    let mut raw_and_holm = Vec::new();
    for (line, row) in lines.iter().zip(&tested) {
        let f: Vec<&str> = line.split_whitespace().collect();
        assert_eq!((f[0], f[2], f[3]), ("run", row[2], row[4]), "{line}");
        let n = f.len();
        let (p, adjusted): (f64, f64) = (f[n - 3].parse().unwrap(), f[n - 2].parse().unwrap());
        assert!(adjusted >= p, "{line}");
        assert_eq!(f[n - 1] == "passes", adjusted <= 0.05, "{line}");
        raw_and_holm.push((p, adjusted));
    }
    // The corrected claims: a line per baseline and claim, a space passing where all
    // its corrected tests pass, claim 2 holding at k = 4 (partly above it).
    let verdicts: Vec<Vec<&str>> = corrected
        .lines()
        .filter(|l| l.starts_with("run "))
        .map(|l| l.split_whitespace().collect())
        .collect();
    // Claims 1–3 against full, 1–2 against 9 (claim 3 tests none of k = 6–8 here).
    assert_eq!(verdicts.len(), 5, "{corrected}");
    for v in &verdicts {
        let tests: Vec<Vec<&str>> = lines
            .iter()
            .map(|l| l.split_whitespace().collect::<Vec<_>>())
            .filter(|f| (f[1], f[2]) == (v[1], v[2]))
            .collect();
        let mut ks: Vec<&str> = tests.iter().map(|f| f[3]).collect();
        ks.dedup();
        let at: Vec<&str> = ks
            .iter()
            .copied()
            .filter(|k| {
                tests
                    .iter()
                    .filter(|f| f[3] == *k)
                    .all(|f| f[f.len() - 1] == "passes")
            })
            .collect();
        let expected = match (v[2], at.first()) {
            ("2", Some(&"4")) => "yes",
            ("2", Some(_)) => "partly",
            ("2", None) => "no",
            _ if at.len() == ks.len() => "yes",
            _ if at.is_empty() => "no",
            _ => "partly",
        };
        assert_eq!(v[3], expected, "{corrected}");
        let named = if at.is_empty() {
            "none".to_string()
        } else {
            at.join(", ")
        };
        assert_eq!(v[4..].join(" "), named, "{corrected}");
    }
    // Holm never lowers an order: a smaller raw p has no larger adjusted p.
    for a in &raw_and_holm {
        for b in &raw_and_holm {
            if a.0 < b.0 {
                assert!(a.1 <= b.1, "{raw_and_holm:?}");
            }
        }
    }
}
