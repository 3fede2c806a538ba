//! Every reader of outside input, fed arbitrary and mutated input: level text, key
//! scripts, configuration TOML, agent, PCA basis and demonstration files, command-line
//! numbers. Each must give a clean error or a valid result: no panic, no hang.
//!
//! 48 cases a reader by default (a few seconds); a long campaign:
//! `PROPTEST_CASES=20000 cargo test --release --test fuzz_readers`.

use std::path::Path;
use std::sync::OnceLock;

use clap::Parser;
use mario_pca::cli::Cli;
use mario_pca::engine::buttons::parse_script;
use mario_pca::engine::generator::{GenParams, generate};
use mario_pca::engine::level_text;
use mario_pca::experiment::ExperimentConfig;
use mario_pca::files::content_hash;
use mario_pca::learn::agent::Agent;
use mario_pca::learn::demo::{AgentKind, Demo, record_agent};
use mario_pca::learn::discretize::Discretization;
use mario_pca::learn::env::EpisodeConfig;
use mario_pca::learn::features::Features;
use mario_pca::learn::pca::{Pca, Scaling};
use mario_pca::learn::qlambda::QLambdaParams;
use mario_pca::learn::setup::{DemoSet, SpaceChoice};
use mario_pca::learn::train::Trainer;
use proptest::prelude::*;

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(48);
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A change to some bytes: overwrite, insert or delete at a position (taken modulo the
/// length).
#[derive(Clone, Debug)]
enum Edit {
    Set(usize, u8),
    Insert(usize, u8),
    Delete(usize),
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    let edit = prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Edit::Set(i, b)),
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Edit::Insert(i, b)),
        any::<usize>().prop_map(Edit::Delete),
    ];
    prop::collection::vec(edit, 1..8)
}

fn mutate(bytes: &[u8], edits: &[Edit]) -> Vec<u8> {
    let mut out = bytes.to_vec();
    for e in edits {
        let n = out.len().max(1);
        match *e {
            Edit::Set(i, b) if !out.is_empty() => out[i % n] = b,
            Edit::Insert(i, b) => out.insert(i % (out.len() + 1), b),
            Edit::Delete(i) if !out.is_empty() => {
                out.remove(i % n);
            }
            _ => {}
        }
    }
    out
}

/// A save file's bytes with its body mutated and the header made to match again
/// (length and checksum), so that the body decoder, not the checksum, meets the damage.
fn mutate_body(file: &[u8], edits: &[Edit]) -> Vec<u8> {
    let made_by = u16::from_le_bytes([file[10], file[11]]) as usize;
    let head = 12 + made_by;
    let body = mutate(&file[head + 16..], edits);
    let mut out = file[..head].to_vec();
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    out.extend_from_slice(&content_hash(&body).to_le_bytes());
    out.extend_from_slice(&body);
    out
}

/// `file` with `edits` made to its bytes, or to its body only (`body`).
fn damage(file: &[u8], edits: &[Edit], body: bool) -> Vec<u8> {
    if body {
        mutate_body(file, edits)
    } else {
        mutate(file, edits)
    }
}

fn level_text() -> &'static String {
    static TEXT: OnceLock<String> = OnceLock::new();
    TEXT.get_or_init(|| {
        level_text::print(&generate(&GenParams {
            seed: 3,
            difficulty: 3,
            length: 64,
            ..GenParams::default()
        }))
    })
}

/// Saved files of each kind, made once: an agent in 3 components, a basis, a
/// demonstration.
struct Saved {
    agent: Vec<u8>,
    pca: Vec<u8>,
    demo: Vec<u8>,
}

fn saved() -> &'static Saved {
    static SAVED: OnceLock<Saved> = OnceLock::new();
    SAVED.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let episode = EpisodeConfig {
            time_limit: 200,
            ..EpisodeConfig::default()
        };
        let demo = record_agent(AgentKind::Right, 2, 1, &episode).unwrap();
        let demos = DemoSet::of_file(Path::new("d.demo"), &demo);
        let pca = demos.fit(Scaling::Standard).unwrap();
        let space = SpaceChoice::Pca(3).build(
            &pca,
            &demos,
            Discretization::Tiles {
                tilings: 2,
                bins: 6,
            },
        );
        let mut t = Trainer::new(Agent::new(space, QLambdaParams::default(), episode, 1)).unwrap();
        t.train_episode();
        let read = |name: &str, save: &dyn Fn(&Path)| {
            let path = dir.path().join(name);
            save(&path);
            std::fs::read(&path).unwrap()
        };
        Saved {
            agent: read("a.agent", &|p| t.agent.save(p).unwrap()),
            pca: read("b.pca", &|p| pca.save(p).unwrap()),
            demo: read("c.demo", &|p| demo.save(p).unwrap()),
        }
    })
}

/// Write `bytes` to a file and read it with `load`.
fn load<T, E>(bytes: &[u8], load: impl Fn(&Path) -> Result<T, E>) -> Result<T, E> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("x");
    std::fs::write(&path, bytes).unwrap();
    load(&path)
}

/// A loaded agent can be used: it values a state, explains it, and can be set to train.
fn use_agent(agent: &Agent) {
    let f = Features([1, 0, 1, 2, 3, 1, 4, 5, 6]);
    let _ = agent.values(&f);
    let _ = agent.think(&f);
    let _ = Trainer::new(agent.clone());
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn level_text_arbitrary(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let _ = level_text::parse(&bytes, "fuzz");
    }

    #[test]
    fn level_text_mutated(edits in edits()) {
        if let Ok(level) = level_text::parse(&mutate(level_text().as_bytes(), &edits), "fuzz") {
            // What parses prints and parses back.
            level_text::parse(level_text::print(&level).as_bytes(), "again").unwrap();
        }
    }

    #[test]
    fn key_scripts(script in "([0-9]{0,22}:[LRDJSU-]{0,4},?){0,6}|.{0,40}") {
        if let Ok(ticks) = parse_script(&script) {
            prop_assert!(ticks.len() <= 10_000_000);
        }
    }

    #[test]
    fn configuration_arbitrary(text in ".{0,300}") {
        if let Ok(c) = ExperimentConfig::from_toml(&text, "fuzz") {
            prop_assert!(c.validate().is_ok());
        }
    }

    #[test]
    fn configuration_mutated(edits in edits()) {
        let text = ExperimentConfig::default().to_toml();
        let text = String::from_utf8_lossy(&mutate(text.as_bytes(), &edits)).into_owned();
        if let Ok(c) = ExperimentConfig::from_toml(&text, "fuzz") {
            prop_assert!(c.validate().is_ok());
            let _ = c.to_toml();
        }
    }

    #[test]
    fn agent_files(edits in edits(), body in any::<bool>()) {
        let bytes = damage(&saved().agent, &edits, body);
        if let Ok(agent) = load(&bytes, Agent::load) {
            use_agent(&agent);
        }
    }

    #[test]
    fn pca_files(edits in edits(), body in any::<bool>()) {
        let bytes = damage(&saved().pca, &edits, body);
        if let Ok(pca) = load(&bytes, Pca::load) {
            let _ = pca.ranges(&[[1.0; 9]], 9);
            let _ = pca.explained_ratio();
        }
    }

    #[test]
    fn demonstration_files(edits in edits(), body in any::<bool>()) {
        let bytes = damage(&saved().demo, &edits, body);
        if let Ok(demo) = load(&bytes, Demo::load) {
            let _ = DemoSet::of_file(Path::new("x"), &demo).fit(Scaling::Standard);
        }
    }

    #[test]
    fn command_line_numbers(
        option in prop::sample::select(vec![
            "--k", "--episodes", "--seed", "--bins", "--tilings", "--alpha", "--gamma",
            "--lambda", "--epsilon", "--difficulty",
        ]),
        number in "-?[0-9]{0,25}(\\.[0-9]{0,5})?(e-?[0-9]{1,3})?|NaN|inf|-inf",
    ) {
        let _ = Cli::try_parse_from(["mario-pca", "train", "--headless", "--full", option, &number]);
        let _ = Cli::try_parse_from(["mario-pca", "evaluate", "a.agent", "--episodes", &number]);
        let _ = Cli::try_parse_from(["mario-pca", "bench", "--reps", &number, "--seconds", &number]);
        // A learner parameter is refused exactly when it is out of its range.
        if let Ok(x) = number.parse::<f64>() {
            let p = QLambdaParams { epsilon: x, ..QLambdaParams::default() };
            prop_assert_eq!(p.problems().is_empty(), (0.0..=1.0).contains(&x));
        }
    }
}
