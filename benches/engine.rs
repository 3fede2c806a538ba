//! Criterion benchmarks of the engine: the same workloads as `mario-pca bench`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mario_pca::bench::{Player, engine_episode, mid_episode_world};
use mario_pca::engine::generator::{GenParams, generate};
use mario_pca::engine::{Buttons, Observation};

fn episodes(c: &mut Criterion) {
    let mut obs = Observation::default();
    // Ticks per episode differ by seed; fix the seeds so each sample does the same work.
    // Enough of them that the mean episode is as long as `mario-pca bench`'s (about 380
    // ticks; seeds 1–20 alone average 713, which halves the share of level generation).
    let seeds: Vec<u64> = (1..=200).collect();
    let ticks: u64 = seeds
        .iter()
        .map(|&s| engine_episode(Player::RunRight, s, false, &mut obs))
        .sum();
    let mut g = c.benchmark_group("run_right_200_episodes");
    g.throughput(Throughput::Elements(ticks));
    g.bench_function("no_observation", |b| {
        b.iter(|| {
            for &s in &seeds {
                black_box(engine_episode(Player::RunRight, s, false, &mut obs));
            }
        })
    });
    g.bench_function("observation_every_tick", |b| {
        b.iter(|| {
            for &s in &seeds {
                black_box(engine_episode(Player::RunRight, s, true, &mut obs));
            }
        })
    });
    g.finish();
}

fn pieces(c: &mut Criterion) {
    c.bench_function("generate_level_d0", |b| {
        let mut seed = 0;
        b.iter(|| {
            seed += 1;
            black_box(generate(&GenParams {
                seed,
                ..GenParams::default()
            }))
        })
    });
    let world = mid_episode_world();
    c.bench_function("world_clone", |b| b.iter(|| black_box(world.clone())));
    c.bench_function("world_step_mid_episode", |b| {
        b.iter_batched_ref(
            || world.clone(),
            |w| black_box(w.step(Buttons::RIGHT | Buttons::SPEED)),
            criterion::BatchSize::SmallInput,
        )
    });
    let mut obs = Observation::default();
    c.bench_function("world_observe", |b| {
        b.iter(|| world.observe(black_box(&mut obs)))
    });
}

criterion_group!(benches, episodes, pieces);
criterion_main!(benches);
