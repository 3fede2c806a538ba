//! A save that cannot be written fails with a message naming the file, and leaves what
//! was there as it was; output to a full stream is an error, not a panic.

use std::path::Path;
use std::process::{Command, Output, Stdio};

use mario_pca::learn::agent::{Agent, StateSpace};
use mario_pca::learn::env::EpisodeConfig;
use mario_pca::learn::qlambda::QLambdaParams;

fn agent() -> Agent {
    Agent::new(
        StateSpace::Full,
        QLambdaParams::default(),
        EpisodeConfig::default(),
        1,
    )
}

/// Every file under `dir`, with its contents, sorted.
fn tree(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(tree(&path));
        } else {
            out.push((path.display().to_string(), std::fs::read(&path).unwrap()));
        }
    }
    out.sort();
    out
}

#[test]
fn a_save_onto_a_folder_or_under_a_file_fails_naming_it_and_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    // The target is a folder, with a file in it.
    let folder = dir.path().join("a.agent");
    std::fs::create_dir(&folder).unwrap();
    std::fs::write(folder.join("keep.txt"), "kept").unwrap();
    // The target's folder is a file.
    let file = dir.path().join("saves");
    std::fs::write(&file, "a file, not a folder").unwrap();
    let before = tree(dir.path());
    for target in [folder.clone(), file.join("b.agent")] {
        let e = agent().save(&target).unwrap_err().to_string();
        assert!(e.starts_with(&target.display().to_string()), "{e}");
        // Nothing replaced, nothing half-written, no temporary file left.
        assert_eq!(tree(dir.path()), before, "after saving to {target:?}");
    }
}

fn mario_pca(dir: &Path, args: &[&str], stdout: Stdio) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args(args)
        .current_dir(dir)
        .stdout(stdout)
        .output()
        .unwrap()
}

#[test]
fn commands_whose_output_cannot_be_saved_fail_with_a_message() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir(d.join("taken.agent")).unwrap();
    std::fs::write(d.join("results"), "a file").unwrap();
    for (args, names) in [
        (
            &[
                "train",
                "--headless",
                "--full",
                "--episodes",
                "1",
                "--out",
                "taken.agent",
            ][..],
            "taken.agent",
        ),
        (
            &["experiment", "--out", "results", "--k", "full"][..],
            "results",
        ),
    ] {
        let out = mario_pca(d, args, Stdio::null());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(
            stderr.contains("error: ") && stderr.contains(names),
            "{args:?}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
    assert_eq!(std::fs::read(d.join("results")).unwrap(), b"a file");
    assert!(d.join("taken.agent").is_dir());
}

#[test]
fn printing_to_a_full_stream_is_an_error_not_a_panic() {
    let Ok(full) = std::fs::File::create("/dev/full") else {
        eprintln!("skipped: no /dev/full here");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    for args in [&["config"][..], &["levels", "show", "--seed", "1"][..]] {
        let out = mario_pca(dir.path(), args, Stdio::from(full.try_clone().unwrap()));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(
            stderr.starts_with("error: writing to standard output: ")
                && !stderr.contains("panicked"),
            "{args:?}: {stderr}"
        );
    }
}
