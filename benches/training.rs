//! Criterion benchmarks of the learner: training steps of a k = 4 agent tile coded as
//! the paper's experiment does (32 tilings of 10 bins), on a plain grid, and in the full
//! state, as `mario-pca bench` times them. Each sample trains the same few episodes from
//! the same copy of an agent that has already learned for a while, so every sample does
//! the same work and a regression in the learner shows here.

use std::hint::black_box;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use mario_pca::bench_training::trainer;
use mario_pca::experiment::{ExperimentConfig, Space};
use mario_pca::learn::discretize::Discretization;

/// Episodes learned before timing (tables of a realistic size), and per sample.
const WARM_UP: usize = 300;
const TIMED: usize = 5;

fn training(c: &mut Criterion) {
    let paper = ExperimentConfig::default();
    let mut grid = paper.clone();
    grid.learner.discretization = Discretization::Grid { bins: 10 };
    let mut g = c.benchmark_group("train_5_episodes");
    g.sample_size(20);
    for (name, config, space) in [
        ("k4_32_tilings", &paper, Space::Pca(4)),
        ("k4_grid", &grid, Space::Pca(4)),
        ("full", &paper, Space::Full),
    ] {
        let mut warm = trainer(config, space);
        for _ in 0..WARM_UP {
            warm.train_episode();
        }
        let steps: u64 = {
            let mut t = warm.clone();
            (0..TIMED).map(|_| t.train_episode().ticks as u64).sum()
        };
        g.throughput(Throughput::Elements(steps));
        g.bench_function(name, |b| {
            b.iter_batched_ref(
                || warm.clone(),
                |t| {
                    for _ in 0..TIMED {
                        black_box(t.train_episode());
                    }
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

criterion_group!(benches, training);
criterion_main!(benches);
