//! Configuration files: every good fixture loads, every bad one fails with a message that
//! names its line; `mario-pca config` prints a configuration that parses back.

use std::path::{Path, PathBuf};
use std::process::Command;

use mario_pca::experiment::jobs::jobs;
use mario_pca::experiment::{ExperimentConfig, Space};
use mario_pca::learn::setup::{DemoSet, DemoSource};

fn fixtures(kind: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/configs")
        .join(kind);
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(!files.is_empty());
    files
}

#[test]
fn every_good_configuration_loads() {
    for path in fixtures("good") {
        if let Err(e) = ExperimentConfig::load(&path) {
            panic!("{e}");
        }
    }
    let paper = ExperimentConfig::load(&fixtures("good")[2]).unwrap();
    assert_eq!(
        paper,
        ExperimentConfig::default(),
        "paper.toml is the default"
    );
}

/// Each bad fixture's first line says where and what: `# error at line N: TEXT`.
#[test]
fn every_bad_configuration_fails_naming_its_line() {
    for path in fixtures("bad") {
        let text = std::fs::read_to_string(&path).unwrap();
        let expect = text
            .lines()
            .next()
            .unwrap()
            .strip_prefix("# error at line ");
        let (line, what) = expect
            .and_then(|e| e.split_once(": "))
            .unwrap_or_else(|| panic!("{}: no `# error at line N: …` line", path.display()));
        let err = match ExperimentConfig::load(&path) {
            Ok(_) => panic!("{} loaded", path.display()),
            Err(e) => e.to_string(),
        };
        let name = path.display().to_string();
        assert!(err.starts_with(&name), "names the file: {err}");
        assert!(
            err.contains(&format!("at line {line},")) || err.contains(&format!("{name}:{line}: ")),
            "{name}: expected line {line} in:\n{err}"
        );
        assert!(err.contains(what), "{name}: expected `{what}` in:\n{err}");
    }
}

fn mario_pca(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn the_printed_default_parses_back() {
    let out = mario_pca(&["config"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(
        ExperimentConfig::from_toml(&text, "printed").unwrap(),
        ExperimentConfig::default()
    );
    assert!(text.contains("# "), "with comments");
    let listing = text
        .lines()
        .find(|l| l.starts_with("# State spaces"))
        .expect("the spaces are described");
    assert!(
        listing.contains("\"identity\"") && listing.contains("\"full\""),
        "{listing}"
    );
}

#[test]
fn command_line_overrides_apply_and_are_checked() {
    let args = [
        "config",
        "--trials",
        "5",
        "--k",
        "1,4,identity,full",
        "--seed",
        "9",
    ];
    let out = mario_pca(&args);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("k = [1, 4, \"identity\", \"full\"]"),
        "{text}"
    );
    let config = ExperimentConfig::from_toml(&text, "printed").unwrap();
    assert_eq!(config.experiment.trials, 5);
    assert_eq!(config.experiment.seed, 9);
    assert_eq!(
        config.experiment.spaces,
        [Space::Pca(1), Space::Pca(4), Space::Identity, Space::Full]
    );

    for bad in [
        &["config", "--k", "1,1"][..],
        &["config", "--k", "0"],
        &["config", "--k", "4,ident"],
        &["config", "--trials", "0"],
        &["experiment", "--shard", "4/4"],
    ] {
        let out = mario_pca(bad);
        assert!(!out.status.success(), "{bad:?}");
    }
    let out = mario_pca(&["config", "--k", "2,2"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("experiment.k: lists 2 twice"));

    let bad =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/configs/bad/alpha_zero.toml");
    let out = mario_pca(&["config", "--config", bad.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("alpha_zero.toml:3: learner.alpha"), "{err}");
}

#[test]
fn the_pca_section_chooses_the_demonstrations_and_the_trials_stay_paired() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/configs/good/random_demos.toml");
    let config = ExperimentConfig::load(&path).unwrap();
    let p = &config.pca;
    assert_eq!(
        (p.source, p.episodes, p.states),
        (DemoSource::Random, 10, 2000)
    );
    let set = DemoSet::choose(&p.demo_choice()).unwrap();
    assert_eq!(set.rows.len(), 2000);
    assert!(
        set.name.contains("random agent, 10 episodes") && set.name.ends_with("first 2000 states"),
        "{}",
        set.name
    );

    // Every choice of source and amount is another result, on the same levels.
    let default = ExperimentConfig::default();
    assert_eq!(default.pca.source, DemoSource::Expert);
    let mut variants = vec![default.clone(), config.clone()];
    for source in [DemoSource::Right, DemoSource::Random, DemoSource::Mix] {
        let mut c = default.clone();
        c.pca.source = source;
        variants.push(c);
    }
    let mut c = default.clone();
    c.pca.episodes = 12;
    variants.push(c.clone());
    c.pca.states = 500;
    variants.push(c);
    let identities: std::collections::BTreeSet<u64> =
        variants.iter().map(|v| v.identity().hash()).collect();
    assert_eq!(identities.len(), variants.len());
    for v in &variants {
        assert_eq!(jobs(v)[0].seed, jobs(&default)[0].seed, "paired trials");
    }

    // `mario-pca config` prints the keys with their comments.
    let text = String::from_utf8(mario_pca(&["config"]).stdout).unwrap();
    for line in [
        "source = \"expert\"",
        "episodes = 0",
        "states = 0",
        "# Demonstrations: ",
    ] {
        assert!(text.contains(line), "{line} in:\n{text}");
    }
}
