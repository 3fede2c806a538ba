//! Learner workloads timed by `mario-pca bench` and by the criterion benchmarks of
//! `benches/training.rs`: one training step is an engine tick, the features, the
//! projection, the discretization and the Q(λ) update.

use std::hint::black_box;
use std::time::Duration;

use crate::bench::median_rate;
use crate::experiment::{ExperimentConfig, Job, Space, trial};
use crate::learn::discretize::Discretization;
use crate::learn::step_timing::{self, StepParts};
use crate::learn::train::Trainer;

/// The training figures of `mario-pca bench`.
#[derive(Clone, Debug, serde::Serialize)]
pub struct TrainingFigures {
    /// Steps per second of a k = 4 agent learning with the paper's settings (32 tilings),
    /// one thread.
    pub train_steps_per_s: f64,
    /// The same with a plain grid (one tiling of 10 bins).
    pub train_grid_steps_per_s: f64,
    /// The same for the full-state agent.
    pub train_full_steps_per_s: f64,
    /// Mean episode length over the timed training, ticks.
    pub train_ticks_per_episode: f64,
    /// Cores the experiment would use here.
    pub cores: usize,
    /// The default experiment (k = 1…9 and full × 100 trials × 5000 episodes) on this
    /// machine, seconds: its episodes at the measured episode length and rate on every
    /// core. Episodes grow or shrink as agents learn, so this is a rough figure.
    pub paper_experiment_estimate_s: f64,
    /// With the `step-timing` feature, where a step's time went in each of the three
    /// training workloads (32 tilings, grid, full state).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step_parts_ns: Option<[StepParts; 3]>,
}

/// A trainer for `space` as the experiment of `config` would start trial 0.
pub fn trainer(config: &ExperimentConfig, space: Space) -> Trainer {
    let job = Job {
        space,
        trial: 0,
        seed: 1,
    };
    let agent = trial::new_agent(config, &job).expect("the default configuration is valid");
    Trainer::new(agent).expect("the default episodes are generated levels")
}

/// Time training episodes of an agent in `space` (the agent keeps learning across
/// repetitions); returns steps per second, the mean episode length, and with the
/// `step-timing` feature where those steps' time went.
fn training_rate(
    config: &ExperimentConfig,
    space: Space,
    reps: usize,
    each: Duration,
) -> (f64, f64, Option<StepParts>) {
    let mut t = trainer(config, space);
    // Clear what making the trainer counted.
    step_timing::take();
    let (mut ticks, mut episodes) = (0u64, 0u64);
    let rate = median_rate(reps, each, |_| {
        let o = black_box(t.train_episode());
        ticks += o.ticks as u64;
        episodes += 1;
        o.ticks as u64
    });
    (
        rate,
        ticks as f64 / episodes.max(1) as f64,
        step_timing::take(),
    )
}

pub fn training_figures(reps: usize, each: Duration) -> TrainingFigures {
    let paper = ExperimentConfig::default();
    let mut grid = paper.clone();
    grid.learner.discretization = Discretization::Grid { bins: 10 };
    let (k4, k4_len, k4_parts) = training_rate(&paper, Space::Pca(4), reps, each);
    let (k4_grid, _, grid_parts) = training_rate(&grid, Space::Pca(4), reps, each);
    let (full, full_len, full_parts) = training_rate(&paper, Space::Full, reps, each);
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let ticks_per_episode = (k4_len + full_len) / 2.0;
    let d = ExperimentConfig::default().experiment;
    let episodes = d.spaces.len() as f64 * d.trials as f64 * d.episodes as f64;
    // Nine of the ten spaces are PCA ones; weigh the two rates accordingly.
    let steps_per_s = (9.0 * k4 + full) / 10.0;
    TrainingFigures {
        train_steps_per_s: k4,
        train_grid_steps_per_s: k4_grid,
        train_full_steps_per_s: full,
        train_ticks_per_episode: ticks_per_episode,
        cores,
        paper_experiment_estimate_s: episodes * ticks_per_episode / (steps_per_s * cores as f64),
        step_parts_ns: k4_parts
            .zip(grid_parts)
            .zip(full_parts)
            .map(|((a, b), c)| [a, b, c]),
    }
}
