//! `mario-pca record` and `mario-pca pca`, run as a user would.

mod cli_support;

use std::path::Path;

use cli_support::{fails, ok};
use mario_pca::learn::demo::{DEFAULT_DEMOS_NAME, Demo};
use mario_pca::learn::pca::{Pca, Scaling};

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn record_then_fit_then_show() {
    let dir = tempfile::tempdir().unwrap();
    let (right, random) = (
        dir.path().join("right.demo"),
        dir.path().join("random.demo"),
    );
    let basis = dir.path().join("b.pca");
    let said = ok(&[
        "record",
        "--agent",
        "right",
        "--episodes",
        "3",
        "--seed",
        "4",
        "--out",
        s(&right),
    ]);
    let demo = Demo::load(&right).unwrap();
    assert_eq!(demo.episodes.len(), 3);
    assert_eq!(
        said.trim(),
        format!(
            "recorded 3 episodes of the run-right agent ({} states) to {}",
            demo.states(),
            right.display()
        )
    );
    ok(&[
        "record",
        "--agent",
        "random",
        "--episodes",
        "2",
        "--out",
        s(&random),
        "--time-limit",
        "200",
        "--difficulty",
        "3",
    ]);
    let random_demo = Demo::load(&random).unwrap();
    assert!(random_demo.episodes.iter().all(|e| e.features.len() <= 200));

    let fit = ok(&[
        "pca",
        "fit",
        "--demos",
        s(&right),
        s(&random),
        "--scaling",
        "range",
        "--out",
        s(&basis),
    ]);
    let pca = Pca::load(&basis).unwrap();
    assert_eq!(pca.scaling, Scaling::Range);
    assert_eq!(pca.samples, demo.states() + random_demo.states());
    assert!(
        pca.source.contains("right.demo (run-right agent)"),
        "{}",
        pca.source
    );
    assert!(fit.contains("explained") && fit.contains("PC9"), "{fit}");

    let show = ok(&["pca", "show", s(&basis)]);
    assert!(
        show.contains("range scaling") && show.contains("enemies close"),
        "{show}"
    );
    let variance: Vec<&str> = show.lines().filter(|l| l.starts_with("  PC")).collect();
    assert_eq!(variance.len(), 9, "{show}");
    assert!(variance[8].ends_with("100.0%"), "{}", variance[8]);
    for line in show.lines().filter(|l| !l.contains(s(dir.path()))) {
        assert!(line.chars().count() <= 100, "too wide: {line}");
    }
}

#[test]
fn fit_without_demos_uses_the_default_set_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let basis = dir.path().join("default.pca");
    let said = ok(&["pca", "fit", "--out", s(&basis)]);
    assert!(
        said.contains("default set") && said.contains(DEFAULT_DEMOS_NAME),
        "{said}"
    );
    let pca = Pca::load(&basis).unwrap();
    assert_eq!(
        (pca.source.as_str(), pca.scaling),
        (DEFAULT_DEMOS_NAME, Scaling::Standard)
    );
}

#[test]
fn bad_files_and_arguments_are_errors_naming_them() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing.demo");
    let text = dir.path().join("notes.txt");
    std::fs::write(&text, "hello").unwrap();
    let out = dir.path().join("x.pca");
    fails(
        &["pca", "fit", "--demos", s(&missing), "--out", s(&out)],
        "missing.demo",
    );
    fails(
        &["pca", "fit", "--demos", s(&text), "--out", s(&out)],
        "notes.txt: not a demonstration file",
    );
    fails(
        &["pca", "show", s(&text)],
        "notes.txt: not a PCA basis file",
    );
    fails(
        &["pca", "fit", "--scaling", "zscore", "--out", s(&out)],
        "not a scaling",
    );
    fails(
        &[
            "record",
            "--agent",
            "left",
            "--episodes",
            "1",
            "--out",
            s(&out),
        ],
        "not an agent",
    );
    fails(
        &[
            "record",
            "--agent",
            "right",
            "--episodes",
            "1",
            "--out",
            s(&out),
            "--level",
            s(&missing),
        ],
        "missing.demo",
    );
    assert!(!out.exists());
}
