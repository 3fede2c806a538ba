//! `[pca] source = "agent"`: PCA fitted on a saved agent's greedy play. The states are
//! those the agent visits when played directly; the fit is the same bits every time, from
//! a configuration and from `mario-pca pca fit`; bad agent files are refused naming the
//! configuration, the key and the file; and a tiny experiment runs, resumes with the file
//! moved and refuses the file changed.

mod cli_support;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use mario_pca::experiment::sweep::Sweep;
use mario_pca::experiment::trial::{Fits, new_agent};
use mario_pca::experiment::{ExperimentConfig, Job, Space};
use mario_pca::learn::agent::{Agent, StateSpace};
use mario_pca::learn::demo::{AgentKind, record_agent};
use mario_pca::learn::discretize::Discretization;
use mario_pca::learn::env::{Env, EpisodeConfig};
use mario_pca::learn::pca::{Pca, Scaling};
use mario_pca::learn::setup::{DemoSet, DemoSource};
use mario_pca::learn::train::Trainer;

/// The demonstrations' episodes: the built-in players' stream.
const DEMO_SEED: u64 = 2015;

/// A small k = 2 agent on a plain grid, trained `episodes` short episodes from seed 1.
fn train(path: &Path, episodes: usize) -> Agent {
    let mut config = ExperimentConfig::default();
    config.episode.time_limit = 300;
    config.learner.discretization = Discretization::Grid { bins: 10 };
    let job = Job {
        space: Space::Pca(2),
        trial: 0,
        seed: 1,
    };
    let mut trainer = Trainer::new(new_agent(&config, &job).unwrap()).unwrap();
    for _ in 0..episodes {
        trainer.train_episode();
    }
    trainer.agent.save(path).unwrap();
    Agent::load(path).unwrap()
}

/// The states an agent visits greedily, played here tick by tick, not through the
/// demonstrations' code: the features after every tick of the stream's first episodes.
fn greedy_states(mut agent: Agent, episodes: usize) -> Vec<[f64; 9]> {
    let mut env = Env::new(EpisodeConfig::default()).unwrap();
    env.reseed(DEMO_SEED);
    let mut rows = Vec::new();
    for _ in 0..episodes {
        let (mut f, _) = env.reset(None);
        loop {
            let step = env.step(agent.greedy(&f));
            rows.push(step.features.as_f64());
            if step.done() {
                break;
            }
            f = step.features;
        }
    }
    rows
}

/// A configuration fitting on `agent`'s greedy play, `episodes` of it, from TOML (so
/// checked as a file is).
fn agent_config(agent: &Path, episodes: u32, extra: &str) -> ExperimentConfig {
    let text = format!(
        "[experiment]\nk = [2]\n{extra}\n[pca]\nsource = \"agent\"\nagent = {:?}\nepisodes = {episodes}\n",
        agent.to_str().unwrap()
    );
    ExperimentConfig::from_toml(&text, "agent.toml").unwrap()
}

fn mario_pca(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mario-pca"))
        .args(args)
        .output()
        .unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The basis without its description.
fn numbers(pca: &Pca) -> Pca {
    Pca {
        source: String::new(),
        ..pca.clone()
    }
}

#[test]
fn the_fit_is_on_exactly_the_states_the_agents_greedy_play_visits() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("a.agent");
    let agent = train(&path, 10);
    let config = agent_config(&path, 3, "");

    let set = DemoSet::choose(&config.pca.demo_choice()).unwrap();
    let direct = greedy_states(agent.clone(), 3);
    assert!(direct.len() > 3, "three episodes of at least a tick");
    assert!(
        set.rows == direct,
        "the same states, in the same order: {} and {} states",
        set.rows.len(),
        direct.len()
    );
    assert!(
        set.name.starts_with(&format!(
            "{} (greedy saved agent, k = 2, 10 episodes trained), 3 episodes from seed 2015",
            path.display()
        )),
        "{}",
        set.name
    );
    // Not the 10 × 300 ticks it trained on: the demonstration's own episodes.
    assert_ne!(direct.len(), 10 * 300);

    // The trials learn in the basis fitted on them, bit for bit.
    let direct_fit = Pca::fit(&direct, Scaling::Standard).unwrap();
    let job = Job {
        space: Space::Pca(2),
        trial: 0,
        seed: 7,
    };
    let trial = Fits::default().new_agent(&config, &job).unwrap();
    let StateSpace::Pca { pca, .. } = trial.space() else {
        panic!("a PCA space");
    };
    assert_eq!(numbers(pca), direct_fit);
    assert_eq!(pca.source, set.name);
    assert_eq!(
        Fits::default().demonstrations(&config).unwrap(),
        Some((set.name.clone(), direct.len()))
    );

    // Another agent is another demonstration.
    let other = dir.path().join("b.agent");
    train(&other, 11);
    let other_set = DemoSet::choose(&agent_config(&other, 3, "").pca.demo_choice()).unwrap();
    assert_ne!(other_set.rows, set.rows);
}

#[test]
fn the_same_configuration_gives_the_same_basis_bit_for_bit_from_a_file_or_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("a.agent");
    train(&path, 5);
    let config = agent_config(&path, 0, "");
    assert_eq!(config.pca.episodes, 0, "0 plays the default 30");
    let fit = |config: &ExperimentConfig| {
        DemoSet::choose(&config.pca.demo_choice())
            .unwrap()
            .fit(config.pca.scaling)
            .unwrap()
    };
    let first = fit(&config);
    assert!(
        first.source.contains("30 episodes from seed 2015"),
        "{}",
        first.source
    );
    assert_eq!(fit(&config), first);

    // `pca fit --agent` writes the same basis, twice the same bytes.
    let (one, two) = (dir.path().join("1.pca"), dir.path().join("2.pca"));
    for out in [&one, &two] {
        cli_support::ok(&["pca", "fit", "--agent", s(&path), "--out", s(out)]);
    }
    assert_eq!(std::fs::read(&one).unwrap(), std::fs::read(&two).unwrap());
    assert_eq!(Pca::load(&one).unwrap(), first);
    // --source agent says the same; --episodes cuts it as the configuration's key does.
    let three = dir.path().join("3.pca");
    let said = cli_support::ok(&[
        "pca",
        "fit",
        "--source",
        "agent",
        "--agent",
        s(&path),
        "--episodes",
        "2",
        "--out",
        s(&three),
    ]);
    assert!(said.contains("2 episodes from seed 2015"), "{said}");
    assert_eq!(Pca::load(&three).unwrap(), fit(&agent_config(&path, 2, "")));
}

#[test]
fn a_bad_agent_file_is_refused_naming_the_configuration_the_key_and_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("c.toml");
    let refused = |agent: &str| {
        let text =
            format!("[experiment]\nk = [2]\n\n[pca]\nsource = \"agent\"\nagent = {agent:?}\n");
        std::fs::write(&config, text).unwrap();
        let run = mario_pca(&[
            "experiment",
            "--config",
            s(&config),
            "--out",
            s(&dir.path().join("run")),
        ]);
        assert!(!run.status.success(), "{agent} was accepted");
        let err = String::from_utf8_lossy(&run.stderr).into_owned();
        assert!(!err.contains("panicked"), "{err}");
        assert!(
            err.contains(&format!("{}:6: pca.agent: {agent}: ", config.display())),
            "names the file, line, key and agent: {err}"
        );
        err
    };

    let missing = dir.path().join("missing.agent");
    assert!(refused(s(&missing)).contains("No such file"));

    let demo = dir.path().join("right.demo");
    record_agent(AgentKind::Right, 1, 3, &EpisodeConfig::default())
        .unwrap()
        .save(&demo)
        .unwrap();
    assert!(refused(s(&demo)).contains("not a saved agent file"));

    let damaged = dir.path().join("damaged.agent");
    train(&damaged, 2);
    let mut bytes = std::fs::read(&damaged).unwrap();
    let last = bytes.len() - 1;
    bytes[last] ^= 0xff;
    std::fs::write(&damaged, &bytes).unwrap();
    assert!(refused(s(&damaged)).contains("corrupted"));
    std::fs::write(&damaged, &bytes[..bytes.len() / 2]).unwrap();
    assert!(refused(s(&damaged)).contains("truncated"));

    // Without a file: the key is named.
    std::fs::write(&config, "[pca]\nsource = \"agent\"\n").unwrap();
    let run = mario_pca(&["config", "--config", s(&config)]);
    assert!(!run.status.success());
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains(":2: pca.source: is \"agent\" but pca.agent names no agent file"),
        "{err}"
    );

    // The command line says which flag.
    let basis = dir.path().join("x.pca");
    cli_support::fails(
        &["pca", "fit", "--agent", s(&missing), "--out", s(&basis)],
        &format!("reading --agent: {}: ", missing.display()),
    );
    cli_support::fails(
        &["pca", "fit", "--source", "agent", "--out", s(&basis)],
        "--source agent needs --agent FILE",
    );
}

/// The configuration, episodes, summary and PCA basis a run wrote.
fn outputs(dir: &Path) -> Vec<Vec<u8>> {
    ["config.toml", "episodes.csv", "summary.csv", "loadings.svg"]
        .iter()
        .map(|n| std::fs::read(dir.join(n)).unwrap_or_else(|e| panic!("{n}: {e}")))
        .collect()
}

fn experiment(config: &Path, out: &Path) -> Output {
    mario_pca(&[
        "experiment",
        "--config",
        s(config),
        "--out",
        s(out),
        "--threads",
        "1",
    ])
}

#[test]
fn a_tiny_experiment_on_an_agents_play_runs_resumes_with_the_file_moved_and_refuses_it_changed() {
    let dir = tempfile::tempdir().unwrap();
    let agent = dir.path().join("a.agent");
    train(&agent, 10);
    let write_config = |agent: &Path| -> PathBuf {
        let path = dir.path().join("tiny.toml");
        std::fs::write(
            &path,
            format!(
                "[experiment]\ntrials = 2\nepisodes = 12\nk = [2]\nwindow = 4\n\n\
                 [episode]\ntime_limit = 300\n\n[pca]\nsource = \"agent\"\nagent = {:?}\nepisodes = 3\n",
                s(agent)
            ),
        )
        .unwrap();
        path
    };
    let config = write_config(&agent);
    let out = dir.path().join("run");
    let run = experiment(&config, &out);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    assert!(
        stderr.contains("greedy saved agent, k = 2, 10 episodes trained"),
        "{stderr}"
    );
    let episodes = std::fs::read_to_string(out.join("episodes.csv")).unwrap();
    assert_eq!(episodes.lines().count(), 1 + 2 * 12);
    let first = outputs(&out);

    // Moved, and the configuration changed to match: the same trials, nothing to redo.
    let moved = dir.path().join("moved.agent");
    std::fs::rename(&agent, &moved).unwrap();
    let config = write_config(&moved);
    std::fs::remove_file(out.join("episodes.csv")).unwrap();
    let run = experiment(&config, &out);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    assert!(stderr.contains("played 0 trials"), "{stderr}");
    let again = outputs(&out);
    assert_eq!(
        again[1..],
        first[1..],
        "the same results from the same trial files"
    );

    // Changed: refused, naming the file.
    train(&moved, 11);
    let run = experiment(&config, &out);
    assert!(!run.status.success());
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains("the contents of the input files changed") && err.contains(s(&moved)),
        "{err}"
    );
}

#[test]
fn the_shipped_sweep_fits_on_a_good_and_a_poor_shipped_learner() {
    // Its paths are from the repository's root, where cargo runs the tests.
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let sweep = Sweep::load(&root.join("configs/sweep.toml")).unwrap();
    let agent_of = |name: &str| {
        let v = sweep.variants.iter().find(|v| v.name == name).unwrap();
        assert_eq!(v.config.pca.source, DemoSource::Agent, "{name}");
        assert_eq!(v.config.experiment.trials, 30, "{name}: an open choice");
        let path = v.config.pca.agent.clone().unwrap();
        (Agent::load(&path).unwrap(), path)
    };
    let (good, good_path) = agent_of("demos-agent-good");
    let (poor, poor_path) = agent_of("demos-agent-poor");
    assert_eq!(good_path, Path::new("saves/agents/k4-5000ep-s1.agent"));
    assert_eq!(poor_path, Path::new("saves/agents/k2-100ep-s1.agent"));
    assert!(good.episodes() > 10 * poor.episodes());
}
