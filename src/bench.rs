//! Workloads timed by `mario-pca bench` and by the criterion benchmarks in `benches/`.
//!
//! Timing reads the clock here, never in the engine. Each figure is the median of
//! several timed repetitions.

use std::hint::black_box;
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::engine::generator::{self, GenParams};
use crate::engine::{Buttons, Mode, Observation, World, WorldConfig};
use crate::learn::demonstrators::{RandomButtons, RunRight};
use crate::learn::expert::Expert;

/// Which scripted player drives the engine.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Player {
    RunRight,
    Random,
}

/// Play one episode on the generated difficulty-0 level of `seed` (generation and reset
/// included), reading the observation every tick if `observe`. Returns the ticks played.
pub fn engine_episode(player: Player, seed: u64, observe: bool, obs: &mut Observation) -> u64 {
    let level = generator::generate(&GenParams {
        seed,
        ..GenParams::default()
    });
    let mut world = World::new(Arc::new(level), &WorldConfig::default());
    let mut run_right = RunRight::new();
    let mut random = RandomButtons::new(seed);
    let mut ticks = 0;
    while !world.is_over() {
        let keys = match player {
            Player::RunRight => run_right.act(),
            Player::Random => random.act(),
        };
        world.step(keys);
        if observe {
            world.observe(obs);
            black_box(&*obs);
        }
        ticks += 1;
    }
    ticks
}

/// The A* expert plays the generated difficulty-0 level of `seed` small. Returns the
/// ticks played and the nodes it simulated.
pub fn expert_episode(seed: u64) -> (u64, u64) {
    let level = generator::generate(&GenParams {
        seed,
        ..GenParams::default()
    });
    let config = WorldConfig {
        mode: Mode::Small,
        ..WorldConfig::default()
    };
    let mut world = World::new(Arc::new(level), &config);
    let mut expert = Expert::default();
    while !world.is_over() {
        let b = expert.act(&world);
        world.step(b);
    }
    (world.ticks() as u64, expert.simulated())
}

/// Median of `reps` timings of `work`, each repeated until it has run for `at_least`;
/// `work` returns how many units it did, and the result is units per second.
pub fn median_rate(reps: usize, at_least: Duration, mut work: impl FnMut(u64) -> u64) -> f64 {
    let mut rates: Vec<f64> = (0..reps.max(1))
        .map(|_| {
            let start = Instant::now();
            let (mut units, mut calls) = (0u64, 0u64);
            while start.elapsed() < at_least || units == 0 {
                units += work(calls);
                calls += 1;
            }
            units as f64 / start.elapsed().as_secs_f64()
        })
        .collect();
    rates.sort_by(f64::total_cmp);
    rates[rates.len() / 2]
}

/// The engine figures of `mario-pca bench`.
#[derive(Clone, Debug, serde::Serialize)]
pub struct EngineFigures {
    /// Run-right agent, observation not read, single thread, resets included.
    pub engine_ticks_per_s: f64,
    /// Run-right agent reading the full observation every tick.
    pub engine_obs_ticks_per_s: f64,
    pub random_ticks_per_s: f64,
    pub random_obs_ticks_per_s: f64,
    /// Generating one 256-tile difficulty-0 level, microseconds.
    pub level_gen_us: f64,
    /// Cloning a world mid-episode, nanoseconds.
    pub world_clone_ns: f64,
    /// Mean episode length of the run-right agent, ticks.
    pub run_right_ticks_per_episode: f64,
    /// The A* expert's thinking and the engine's tick, per tick, milliseconds.
    pub expert_ms_per_tick: f64,
    /// Nodes the expert simulates per tick, on average.
    pub expert_nodes_per_tick: f64,
}

pub fn engine_figures(reps: usize, each: Duration) -> EngineFigures {
    let mut obs = Observation::default();
    let mut rate = |player, observe| {
        median_rate(reps, each, |i| {
            engine_episode(player, 1 + i, observe, &mut obs)
        })
    };
    let engine_ticks_per_s = rate(Player::RunRight, false);
    let engine_obs_ticks_per_s = rate(Player::RunRight, true);
    let random_ticks_per_s = rate(Player::Random, false);
    let random_obs_ticks_per_s = rate(Player::Random, true);
    let levels_per_s = median_rate(reps, each, |i| {
        black_box(generator::generate(&GenParams {
            seed: i,
            ..GenParams::default()
        }));
        1
    });
    let world = mid_episode_world();
    let clones_per_s = median_rate(reps, each, |_| {
        for _ in 0..100 {
            black_box(world.clone());
        }
        100
    });
    let episodes = 200;
    let ticks: u64 = (1..=episodes)
        .map(|s| engine_episode(Player::RunRight, s, false, &mut obs))
        .sum();
    let expert_ticks_per_s = median_rate(reps, each, |i| expert_episode(1 + i).0);
    let (expert_ticks, nodes) = (1..=10)
        .map(expert_episode)
        .fold((0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
    EngineFigures {
        engine_ticks_per_s,
        engine_obs_ticks_per_s,
        random_ticks_per_s,
        random_obs_ticks_per_s,
        level_gen_us: 1e6 / levels_per_s,
        world_clone_ns: 1e9 / clones_per_s,
        run_right_ticks_per_episode: ticks as f64 / episodes as f64,
        expert_ms_per_tick: 1e3 / expert_ticks_per_s,
        expert_nodes_per_tick: nodes as f64 / expert_ticks as f64,
    }
}

/// A world 100 ticks into a run-right episode, with creatures about.
pub fn mid_episode_world() -> World {
    let level = generator::generate(&GenParams::default());
    let mut world = World::new(Arc::new(level), &WorldConfig::default());
    let mut player = RunRight::new();
    for _ in 0..100 {
        world.step(player.act());
    }
    if world.is_over() {
        world.step(Buttons::NONE);
    }
    world
}
