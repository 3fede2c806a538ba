//! `run.json` of a folder that several commands play into at once, as the shards of a
//! cluster run sharing a folder do, and of a sitting ended by SIGTERM (`scancel`, a time
//! limit).

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn start(config: &Path, out: &Path, extra: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args(["experiment", "--config", config.to_str().unwrap()])
        .args(["--out", out.to_str().unwrap(), "--threads", "1"])
        .args(extra)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn finish(child: Child) -> (std::process::ExitStatus, String) {
    let out = child.wait_with_output().unwrap();
    (
        out.status,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `trials` trials × 5 short episodes of k = 2 and full.
fn config(dir: &Path, trials: u32) -> PathBuf {
    let path = dir.join("small.toml");
    let toml = format!(
        "[experiment]\ntrials = {trials}\nepisodes = 5\nk = [2, \"full\"]\nwindow = 1\n\n\
         [episode]\ntime_limit = 300\n"
    );
    std::fs::write(&path, toml).unwrap();
    path
}

fn run_json(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("run.json")).unwrap()).unwrap()
}

fn trial_files(dir: &Path) -> usize {
    std::fs::read_dir(dir.join("trials")).map_or(0, |d| {
        d.filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "csv")
        })
        .count()
    })
}

#[test]
fn shards_running_at_once_into_one_folder_each_keep_their_sitting() {
    let dir = tempfile::tempdir().unwrap();
    let config = config(dir.path(), 6);
    let shared = dir.path().join("shared");
    let shards: Vec<Child> = ["0/2", "1/2"]
        .iter()
        .map(|s| start(&config, &shared, &["--shard", s]))
        .collect();
    for shard in shards {
        let (status, stderr) = finish(shard);
        assert!(status.success(), "{stderr}");
    }
    // The plain command finds every trial there, plays none and writes the outputs.
    let (status, stderr) = finish(start(&config, &shared, &[]));
    assert!(status.success(), "{stderr}");
    assert!(stderr.contains("played 0 trials"), "{stderr}");

    let run = run_json(&shared);
    assert_eq!(run["complete"], true, "{run}");
    assert_eq!(run["trials_in_folder"], 12, "{run}");
    assert_eq!(trial_files(&shared), 12);
    let history = run["history"].as_array().unwrap();
    let mut shards: Vec<(String, u64)> = history
        .iter()
        .map(|s| {
            let shard = s["shard"].as_str().unwrap_or("none").to_string();
            (shard, s["trials"].as_u64().unwrap())
        })
        .collect();
    shards.sort();
    // Each shard's sitting, with the trials it played; the plain run played none and is
    // not listed.
    assert_eq!(
        shards,
        [("0/2".to_string(), 6), ("1/2".to_string(), 6)],
        "{run}"
    );
    let total: f64 = history
        .iter()
        .map(|s| s["wall_seconds"].as_f64().unwrap())
        .sum();
    let recorded = run["total_wall_seconds"].as_f64().unwrap();
    assert!((recorded - total).abs() <= 1e-9 * total.max(1.0), "{run}");

    // A merge of the folder keeps the same sittings.
    let merged = dir.path().join("merged");
    let out = Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args(["experiment", "merge", shared.to_str().unwrap()])
        .args(["--out", merged.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(run_json(&merged)["history"], run["history"]);
}

#[test]
fn sigterm_ends_a_sitting_recording_its_trials_and_its_whole_wall_time() {
    let dir = tempfile::tempdir().unwrap();
    let config = config(dir.path(), 400);
    let out = dir.path().join("run");
    let child = start(&config, &out, &[]);
    let pid = child.id() as libc::pid_t;
    let began = Instant::now();
    while trial_files(&out) == 0 {
        assert!(began.elapsed() < Duration::from_secs(60), "no trial saved");
        std::thread::sleep(Duration::from_millis(5));
    }
    // Stopped for a while after its first trials, then terminated: the time stopped is
    // part of the sitting, though no trial ended in it.
    let stopped = Duration::from_millis(1500);
    // SAFETY: signals to the child this test started.
    unsafe { libc::kill(pid, libc::SIGSTOP) };
    std::thread::sleep(stopped);
    unsafe { libc::kill(pid, libc::SIGTERM) };
    unsafe { libc::kill(pid, libc::SIGCONT) };
    let (status, stderr) = finish(child);
    assert_eq!(status.code(), Some(128 + libc::SIGTERM), "{stderr}");
    assert!(stderr.contains("stopped by signal 15"), "{stderr}");
    assert!(
        stderr.contains("run the same command again to resume"),
        "{stderr}"
    );

    let saved = trial_files(&out);
    assert!(saved > 0 && saved < 800, "{saved} trials saved");
    let run = run_json(&out);
    let history = run["history"].as_array().unwrap();
    assert_eq!(history.len(), 1, "{run}");
    assert_eq!(history[0]["trials"].as_u64(), Some(saved as u64), "{run}");
    assert!(
        history[0]["wall_seconds"].as_f64().unwrap() >= stopped.as_secs_f64(),
        "the wall time runs to the signal: {run}"
    );
    assert_eq!(
        run["trials_in_folder"].as_u64(),
        Some(saved as u64),
        "{run}"
    );
    assert_eq!(run["complete"], false);

    // Resumed, it plays only the trials not saved, in a sitting of its own.
    let (status, stderr) = finish(start(&config, &out, &[]));
    assert!(status.success(), "{stderr}");
    let run = run_json(&out);
    let trials: Vec<u64> = run["history"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["trials"].as_u64().unwrap())
        .collect();
    assert_eq!(trials, [saved as u64, 800 - saved as u64], "{run}");
    assert_eq!(run["complete"], true);
}
