//! The same level, seed and keys give the same game, tick for tick, in a fresh world
//! and in a snapshot taken part-way.

use std::sync::Arc;

use mario_pca::engine::generator::{GenParams, generate};
use mario_pca::engine::{Buttons, Mode, Theme, World, WorldConfig};
use mario_pca::learn::demonstrators::RandomButtons;

fn hashes(world: &mut World, keys: &[Buttons]) -> Vec<u64> {
    keys.iter()
        .map(|k| {
            world.step(*k);
            world.state_hash()
        })
        .collect()
}

fn random_keys(seed: u64, n: usize) -> Vec<Buttons> {
    let mut r = RandomButtons::new(seed);
    (0..n).map(|_| r.act()).collect()
}

fn fresh(seed: u64, difficulty: u32) -> World {
    let level = generate(&GenParams {
        seed,
        difficulty,
        theme: Theme::Overground,
        ..GenParams::default()
    });
    let config = WorldConfig {
        mode: Mode::Fire,
        difficulty,
        seed: seed as i64,
        ..WorldConfig::default()
    };
    World::new(Arc::new(level), &config)
}

#[test]
fn replaying_the_same_keys_gives_the_same_state_every_tick() {
    for (seed, difficulty) in [(1, 0), (7, 3), (42, 6)] {
        let keys = random_keys(seed, 3000);
        let a = hashes(&mut fresh(seed, difficulty), &keys);
        let b = hashes(&mut fresh(seed, difficulty), &keys);
        assert_eq!(a, b, "seed {seed}, difficulty {difficulty}");
        // The state does change: the hash is not blind.
        assert!(a.windows(2).filter(|w| w[0] != w[1]).count() > 10);
    }
}

#[test]
fn a_snapshot_steps_on_exactly_like_the_original() {
    let keys = random_keys(9, 2000);
    let mut world = fresh(9, 2);
    let before = hashes(&mut world, &keys[..500]);
    let mut snapshot = world.clone();
    assert_eq!(snapshot.state_hash(), *before.last().unwrap());
    let a = hashes(&mut world, &keys[500..]);
    let b = hashes(&mut snapshot, &keys[500..]);
    assert_eq!(a, b);
}

#[test]
fn different_keys_give_different_games() {
    let a = hashes(&mut fresh(3, 0), &random_keys(1, 300));
    let b = hashes(&mut fresh(3, 0), &random_keys(2, 300));
    assert_ne!(a, b);
}
