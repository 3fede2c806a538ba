//! `mario-pca train --headless`, run as a user would: resuming a saved agent continues
//! its run exactly, and options that would change the agent are refused; an agent
//! trained under the iterative schedule moves up a component and keeps its schedule; an
//! identity agent is saved under its name and plays.

use std::path::Path;
use std::process::{Command, Output};

use mario_pca::learn::agent::Agent;
use mario_pca::learn::discretize::Discretization;
use mario_pca::learn::pca::Scaling;

fn run(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

fn ok(dir: &Path, args: &[&str]) -> String {
    let out = run(dir, args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{args:?} failed: {stderr}");
    String::from_utf8(out.stdout).unwrap()
}

/// The error output of a command that must fail.
fn fails(dir: &Path, args: &[&str]) -> String {
    let out = run(dir, args);
    assert!(!out.status.success(), "{args:?} succeeded");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Train `episodes` of a new agent, or of `resume`, into `out`.
fn train(dir: &Path, space: &[&str], episodes: &str, resume: Option<&str>, out: &str) {
    let mut args = vec!["train", "--headless", "--episodes", episodes, "--out", out];
    match resume {
        Some(file) => args.extend(["--resume", file]),
        None => args.extend(space.iter().chain(&["--seed", "4"])),
    }
    ok(dir, &args);
}

#[test]
fn n_episodes_then_a_resume_for_m_is_the_n_plus_m_run_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let iterative = ["--k", "2", "--tilings", "2", "--schedule", "iterative"];
    for space in [
        &["--full"][..],
        &["--k", "3", "--tilings", "2"][..],
        &["--k", "identity", "--tilings", "2"][..],
        &iterative,
    ] {
        train(d, space, "4", None, "first.agent");
        train(d, space, "3", Some("first.agent"), "resumed.agent");
        train(d, space, "7", None, "once.agent");
        let resumed = std::fs::read(d.join("resumed.agent")).unwrap();
        let once = std::fs::read(d.join("once.agent")).unwrap();
        assert!(resumed == once, "{space:?}: resumed differs from one run");
    }
}

#[test]
fn a_resume_needs_no_space_and_is_named_after_the_agents_own_seed() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    train(d, &["--full"], "2", None, "a.agent");
    let said = ok(
        d,
        &[
            "train",
            "--headless",
            "--resume",
            "a.agent",
            "--episodes",
            "1",
        ],
    );
    assert!(d.join("saves/agents/kfull-3ep-s4.agent").exists(), "{said}");
    // Options that agree with the agent are no conflict.
    ok(
        d,
        &[
            "train",
            "--headless",
            "--resume",
            "a.agent",
            "--full",
            "--seed",
            "4",
            "--alpha",
            "0.01",
            "--episodes",
            "1",
            "--out",
            "b.agent",
        ],
    );
}

#[test]
fn options_that_would_change_a_resumed_agent_are_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    train(d, &["--full"], "1", None, "a.agent");
    let out = run(
        d,
        &[
            "train",
            "--headless",
            "--resume",
            "a.agent",
            "--k",
            "3",
            "--alpha",
            "0.5",
            "--epsilon",
            "0.05",
            "--difficulty",
            "2",
            "--seed",
            "9",
            "--episodes",
            "1",
        ],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    for named in [
        "--k 3 (the agent's: full)",
        "--alpha 0.5 (the agent's: 0.01)",
        "--difficulty 2 (the agent's: 0)",
        "--seed 9 (the agent's: 4)",
    ] {
        assert!(stderr.contains(named), "{named:?} in {stderr}");
    }
    // ε agrees with the agent's, so it is not named.
    assert!(!stderr.contains("--epsilon"), "{stderr}");
    assert!(stderr.starts_with("error: a.agent: "), "{stderr}");
    assert!(!d.join("saves").exists(), "nothing was trained");
}

#[test]
fn an_iterative_agent_moves_up_a_component_and_a_resume_keeps_its_schedule() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // 70 episodes: the earliest switch is after 55 in one component.
    let k2 = ["--k", "2", "--tilings", "2", "--schedule", "iterative"];
    let said = ok(
        d,
        &[
            &[
                "train",
                "--headless",
                "--episodes",
                "70",
                "--out",
                "it.agent",
            ][..],
            &k2,
        ]
        .concat(),
    );
    assert!(said.contains("iterative, dims 2/2"), "{said}");
    let agent = Agent::load(&d.join("it.agent")).unwrap();
    let stages = agent.stages().expect("an iterative agent has stages");
    assert_eq!(agent.dims(), 2);
    assert!(
        matches!(stages.switches[..], [at] if (55..=70).contains(&at)),
        "{:?}",
        stages.switches
    );
    // The same options without the schedule make a fixed agent.
    ok(
        d,
        &[
            "train",
            "--headless",
            "--episodes",
            "1",
            "--k",
            "2",
            "--out",
            "fixed.agent",
        ],
    );
    assert!(
        Agent::load(&d.join("fixed.agent"))
            .unwrap()
            .stages()
            .is_none()
    );
    // A resume that names another schedule is refused; its own is no conflict.
    let resume = [
        "train",
        "--headless",
        "--resume",
        "it.agent",
        "--episodes",
        "1",
    ];
    let stderr = fails(d, &[&resume[..], &["--schedule", "fixed"]].concat());
    assert!(
        stderr.contains("--schedule fixed (the agent's: iterative)"),
        "{stderr}"
    );
    ok(
        d,
        &[
            &resume[..],
            &["--schedule", "iterative", "--out", "b.agent"],
        ]
        .concat(),
    );
    assert_eq!(Agent::load(&d.join("b.agent")).unwrap().episodes(), 71);
}

#[test]
fn a_schedule_that_is_not_one_or_has_no_components_to_add_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = run(
        dir.path(),
        &["train", "--headless", "--k", "2", "--schedule", "n+1"],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(stderr.contains("use fixed or iterative"), "{stderr}");
    // The full state has no components to bring in, new or resumed.
    let out = run(
        dir.path(),
        &["train", "--headless", "--full", "--schedule", "iterative"],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("use it with --k"), "{stderr}");
    train(dir.path(), &["--full"], "1", None, "full.agent");
    let resume = ["--resume", "full.agent", "--schedule", "iterative"];
    let out = run(
        dir.path(),
        &[&["train", "--headless"][..], &resume].concat(),
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("--schedule iterative (the agent's: fixed)"),
        "{stderr}"
    );
    assert!(!dir.path().join("saves").exists(), "nothing was trained");
}

#[test]
fn an_identity_agent_is_trained_saved_under_its_name_and_plays() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let args = ["train", "--headless", "--k", "identity", "--episodes", "3"];
    let said = ok(d, &[&args[..], &["--seed", "4"]].concat());
    assert!(said.contains("trained k=identity for 3 episodes"), "{said}");
    let path = d.join("saves/agents/kidentity-3ep-s4.agent");
    let agent = Agent::load(&path).unwrap();
    assert_eq!(
        (agent.space().label(), agent.space().dims()),
        ("identity".into(), 9)
    );
    let binned = agent.space().binned().expect("identity is discretized");
    assert_eq!(binned.discretization, Discretization::AUTHORS);
    assert_eq!(
        binned.basis.scaling,
        Scaling::Standard,
        "z-scored by default"
    );
    assert!(!agent.learner().table().is_empty());
    let played = ok(d, &["evaluate", path.to_str().unwrap(), "--episodes", "2"]);
    assert!(
        played.contains("(k=identity, 3 episodes trained), 2 greedy"),
        "{played}"
    );
    // It has no components to bring in one at a time, and a resume keeps it.
    let stderr = fails(d, &[&args[..], &["--schedule", "iterative"]].concat());
    assert!(
        stderr.contains("identity keeps the 9 variables whole"),
        "{stderr}"
    );
    let resume = ["train", "--headless", "--resume", path.to_str().unwrap()];
    let stderr = fails(d, &[&resume[..], &["--k", "9", "--episodes", "1"]].concat());
    assert!(stderr.contains("--k 9 (the agent's: identity)"), "{stderr}");
    let stderr = fails(d, &[&resume[..], &["--full", "--episodes", "1"]].concat());
    assert!(
        stderr.contains("--full (the agent's: identity)"),
        "{stderr}"
    );
    // A word that is not a space is refused, naming the ones there are.
    let stderr = fails(d, &["train", "--headless", "--k", "identy"]);
    assert!(stderr.contains("\"identity\""), "{stderr}");
}

/// The demonstrations shipped with the repository, as a `--config` file names them.
fn shipped_demos() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("saves/demos/expert.demo");
    format!("{:?}", path.display().to_string())
}

#[test]
fn a_config_file_trains_the_agent_its_flags_would_and_flags_given_override_it() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let config = "[episode]\ndifficulty = 1\n[learner]\nalpha = 0.5\nepsilon = 0.2\n";
    std::fs::write(d.join("c.toml"), config).unwrap();
    let trained = |extra: &[&str], out: &str| {
        let base = [
            "train",
            "--headless",
            "--full",
            "--episodes",
            "3",
            "--out",
            out,
        ];
        ok(d, &[&base[..], extra].concat());
        std::fs::read(d.join(out)).unwrap()
    };
    let from_file = trained(&["--config", "c.toml"], "file.agent");
    let flags = ["--difficulty", "1", "--alpha", "0.5", "--epsilon", "0.2"];
    assert!(
        from_file == trained(&flags, "flags.agent"),
        "the file's settings are the flags'"
    );
    let over = trained(&["--config", "c.toml", "--alpha", "0.3"], "over.agent");
    let flags = ["--difficulty", "1", "--alpha", "0.3", "--epsilon", "0.2"];
    assert!(over == trained(&flags, "flags2.agent"), "a flag overrides");
    assert!(over != from_file);
    // A bad file is refused, naming itself and the line.
    std::fs::write(d.join("bad.toml"), "[learner]\nalpha = 2\n").unwrap();
    let out = run(
        d,
        &["train", "--headless", "--full", "--config", "bad.toml"],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains("bad.toml") && stderr.contains("alpha"),
        "{stderr}"
    );
}

#[test]
fn a_config_file_gives_train_what_a_trial_has_random_directions_included() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let pca = format!("[pca]\nsource = \"files\"\ndemos = [{}]\n", shipped_demos());
    std::fs::write(d.join("pca.toml"), &pca).unwrap();
    let random = format!("{pca}projection = \"random\"\n");
    std::fs::write(d.join("random.toml"), random).unwrap();
    let components = |file: &str, out: &str| {
        let args = ["train", "--headless", "--k", "2", "--episodes", "1"];
        ok(d, &[&args[..], &["--config", file, "--out", out]].concat());
        match Agent::load(&d.join(out)).unwrap().space() {
            mario_pca::learn::agent::StateSpace::Pca { pca, .. } => pca.components,
            _ => unreachable!("a PCA space"),
        }
    };
    let principal = components("pca.toml", "pca.agent");
    let random = components("random.toml", "random.agent");
    assert_ne!(principal, random, "random directions, not the components");
    assert_eq!(random, components("random.toml", "again.agent"), "seeded");
}
