//! The iterative n → n+1 schedule on real training: an agent starts in one component,
//! moves up when the switch rule says, keeps what it learned there frozen, and a saved
//! agent goes on exactly; and the random-projection control.

use mario_pca::experiment::{ExperimentConfig, Job, Space, trial};
use mario_pca::learn::agent::Agent;
use mario_pca::learn::iterative::Schedule;
use mario_pca::learn::pca::Projection;
use mario_pca::learn::train::Trainer;

/// Short episodes (at most 150 ticks) in a PCA space of `k` components.
fn config(schedule: Schedule) -> ExperimentConfig {
    let mut c = ExperimentConfig::default();
    c.episode.time_limit = 150;
    c.learner.schedule = schedule;
    c
}

fn agent(config: &ExperimentConfig, k: usize) -> Agent {
    let job = Job {
        space: Space::Pca(k),
        trial: 0,
        seed: 7,
    };
    trial::new_agent(config, &job).unwrap()
}

#[test]
fn an_iterative_agent_moves_up_a_component_at_the_rule_s_switch_and_freezes_the_table() {
    let mut trainer = Trainer::new(agent(&config(Schedule::Iterative), 2)).unwrap();
    assert_eq!(trainer.agent.dims(), 1);
    let (mut one_component, mut frozen_at_switch) = (None, None);
    let mut dims = Vec::new();
    for _ in 0..300 {
        dims.push(trainer.train_episode().dims);
        match trainer.agent.stages().expect("iterative").frozen.first() {
            None => one_component = Some(trainer.agent.learner().table().len()),
            Some(frozen) if frozen_at_switch.is_none() => frozen_at_switch = Some(frozen.clone()),
            Some(_) => {}
        }
    }
    let stages = trainer.agent.stages().expect("iterative");
    // The rule: more than 50·1 episodes in one component, then five in a row that count.
    let at = stages.switches[0] as usize;
    assert!((55..=255).contains(&at), "switched after {at} episodes");
    assert_eq!(stages.switches.len(), 1, "k = 2 is as far as it goes");
    assert!(dims[..at].iter().all(|&d| d == 1) && dims[at..].iter().all(|&d| d == 2));
    // The one-component table is frozen at the switch and never changes after; a new
    // table learns in two.
    assert_eq!(stages.frozen.len(), 1);
    assert!(stages.frozen[0] == frozen_at_switch.unwrap());
    assert!(stages.frozen[0].len() >= one_component.unwrap());
    assert!(!trainer.agent.learner().table().is_empty());
    assert_eq!(trainer.agent.dims(), 2);

    // Saved and loaded, it goes on as if it had never stopped.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("it.agent");
    trainer.agent.save(&path).unwrap();
    let mut resumed = Trainer::new(Agent::load(&path).unwrap()).unwrap();
    for _ in 0..10 {
        assert_eq!(resumed.train_episode(), trainer.train_episode());
    }
    assert!(resumed.agent.stages() == trainer.agent.stages());
}

#[test]
fn the_fixed_schedule_learns_in_all_k_components_from_the_start() {
    let mut trainer = Trainer::new(agent(&config(Schedule::Fixed), 3)).unwrap();
    assert!(trainer.agent.stages().is_none());
    assert!((0..5).all(|_| trainer.train_episode().dims == 3));
}

#[test]
fn random_directions_are_each_trial_s_own_and_the_same_at_every_k() {
    let mut c = config(Schedule::Fixed);
    c.pca.projection = Projection::Random;
    let directions = |k: usize, seed: u64| {
        let job = Job {
            space: Space::Pca(k),
            trial: 0,
            seed,
        };
        match trial::new_agent(&c, &job).unwrap().space() {
            mario_pca::learn::agent::StateSpace::Pca { pca, .. } => pca.components,
            _ => unreachable!("a PCA space"),
        }
    };
    let pca = match agent(&config(Schedule::Fixed), 2).space() {
        mario_pca::learn::agent::StateSpace::Pca { pca, .. } => pca.components,
        _ => unreachable!("a PCA space"),
    };
    assert_eq!(
        directions(2, 7),
        directions(5, 7),
        "nested: k = 2 is k = 5's first two"
    );
    assert_ne!(
        directions(2, 7),
        directions(2, 8),
        "another trial, other directions"
    );
    assert_ne!(directions(2, 7), pca);
    assert!(
        trial::Fits::default().loadings(&c).unwrap().is_none(),
        "no one basis to draw"
    );
}
