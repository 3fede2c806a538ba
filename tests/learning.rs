//! The learner learns, and what it learned is saved and loaded intact.

use std::sync::OnceLock;

use mario_pca::learn::agent::{Agent, StateSpace};
use mario_pca::learn::discretize::Discretization;
use mario_pca::learn::env::EpisodeConfig;
use mario_pca::learn::qlambda::QLambdaParams;
use mario_pca::learn::setup::{DemoSet, SpaceChoice};
use mario_pca::learn::train::{Trainer, evaluate};

fn demos() -> &'static DemoSet {
    static DEMOS: OnceLock<DemoSet> = OnceLock::new();
    DEMOS.get_or_init(DemoSet::builtin)
}

fn agent(choice: SpaceChoice, seed: u64) -> Agent {
    let demos = demos();
    let pca = demos.fit(Default::default()).unwrap();
    let space = choice.build(&pca, demos, Discretization::Grid { bins: 10 });
    let episode = EpisodeConfig {
        time_limit: 1000,
        ..EpisodeConfig::default()
    };
    Agent::new(space, QLambdaParams::default(), episode, seed)
}

fn mean(v: &[f32]) -> f64 {
    v.iter().map(|&r| r as f64).sum::<f64>() / v.len() as f64
}

/// On a short run the last 100 episodes pay better than the first 100, on average over
/// three seeds (one seed's 1000 episodes are too few to tell every time).
fn learns(choice: SpaceChoice, episodes: usize) {
    let (mut first, mut last) = (0.0, 0.0);
    for seed in [11, 12, 13] {
        let mut t = Trainer::new(agent(choice, seed)).unwrap();
        for _ in 0..episodes {
            t.train_episode();
        }
        let curve = &t.agent.curve;
        first += mean(&curve[..100]) / 3.0;
        last += mean(&curve[episodes - 100..]) / 3.0;
    }
    assert!(
        last > first + 50.0,
        "k={}: first 100 episodes {first:.1}, last 100 {last:.1}",
        choice
    );
}

#[test]
fn an_agent_in_four_components_learns() {
    // Under the benchmark's reward and levels, seeds 11–13: −357 over the first 100
    // episodes, −249 over the last 100 of 1000 (300 episodes were too few to tell).
    learns(SpaceChoice::Pca(4), 1000);
}

#[test]
fn an_agent_in_the_full_state_learns() {
    // Seeds 11–13: −466 over the first 100 episodes, −296 over the last 100 of 1000.
    learns(SpaceChoice::Full, 1000);
}

#[test]
fn a_saved_agent_loads_back_and_trains_on_exactly_as_before() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("agents").join("k3.agent");
    let mut a = Trainer::new(agent(SpaceChoice::Pca(3), 5)).unwrap();
    for _ in 0..10 {
        a.train_episode();
    }
    a.agent.save(&path).unwrap();
    let loaded = Agent::load(&path).unwrap();
    assert_eq!(loaded.curve, a.agent.curve);
    assert_eq!(loaded.learner().table(), a.agent.learner().table());
    assert!(matches!(loaded.space(), StateSpace::Pca { k: 3, .. }));
    // Both go on the same way: the file holds the exploration stream too, and the
    // episode stream restarts from the number of episodes done.
    let mut b = Trainer::new(loaded).unwrap();
    let mut a2 = Trainer::new(a.agent.clone()).unwrap();
    for _ in 0..5 {
        assert_eq!(a2.train_episode(), b.train_episode());
    }
    // Evaluation learns nothing and is repeatable.
    let before = b.agent.learner().table().clone();
    let e1 = evaluate(&b.agent, 3, 77).unwrap();
    let e2 = evaluate(&b.agent, 3, 77).unwrap();
    assert_eq!(e1, e2);
    assert_eq!(b.agent.learner().table(), &before);
}

#[test]
fn damaged_or_foreign_agent_files_are_errors_that_name_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("a.agent");
    let mut t = Trainer::new(agent(SpaceChoice::Full, 1)).unwrap();
    t.train_episode();
    t.agent.save(&path).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let name = path.display().to_string();
    for (what, content) in [
        ("truncated", bytes[..bytes.len() / 2].to_vec()),
        ("corrupted", {
            let mut b = bytes.clone();
            let n = b.len();
            b[n - 3] ^= 0x55;
            b
        }),
        ("not a saved agent", b"hello".to_vec()),
    ] {
        std::fs::write(&path, content).unwrap();
        let e = Agent::load(&path).unwrap_err().to_string();
        assert!(e.contains(what) && e.starts_with(&name), "{what}: {e}");
    }
}

#[test]
fn an_agent_file_whose_learner_parameters_are_out_of_range_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("a.agent");
    let name = path.display().to_string();
    let default = QLambdaParams::default();
    for (what, params) in [
        (
            "epsilon is 1.5",
            QLambdaParams {
                epsilon: 1.5,
                ..default
            },
        ),
        (
            "alpha is NaN",
            QLambdaParams {
                alpha: f64::NAN,
                ..default
            },
        ),
        (
            "trace_cutoff is 0",
            QLambdaParams {
                cutoff: 0.0,
                ..default
            },
        ),
    ] {
        Agent::new(StateSpace::Full, params, EpisodeConfig::default(), 1)
            .save(&path)
            .unwrap();
        let e = Agent::load(&path).unwrap_err().to_string();
        assert!(e.contains(what) && e.starts_with(&name), "{what}: {e}");
    }
}

#[test]
fn an_agent_whose_episodes_have_no_time_limit_neither_trains_nor_plays() {
    let episode = EpisodeConfig {
        time_limit: 0,
        ..EpisodeConfig::default()
    };
    let a = Agent::new(StateSpace::Full, QLambdaParams::default(), episode, 1);
    let e = Trainer::new(a.clone()).unwrap_err().to_string();
    assert!(e.contains("no time limit"), "{e}");
    assert!(evaluate(&a, 1, 1).is_err());
}
