//! Every public level of the corpus plays for 3000 ticks under scripted players without
//! a panic. The corpus is third-party data kept outside the project: without it, skip.

mod common;

use std::sync::Arc;

use mario_pca::engine::{Mode, Status, World, WorldConfig, level_text};
use mario_pca::learn::demonstrators::{RandomButtons, RunRight};

#[test]
fn every_corpus_level_plays_3000_ticks() {
    let Some(files) = common::corpus_levels() else {
        return;
    };
    let (mut wins, mut episodes, mut furthest) = (0, 0, 0.0f32);
    for path in &files {
        let level = Arc::new(level_text::parse_file(path).unwrap_or_else(|e| panic!("{e}")));
        for (i, mode) in Mode::ALL.into_iter().enumerate() {
            // 3000 ticks of play in each mode, starting over whenever an episode ends.
            let config = WorldConfig {
                mode,
                ..WorldConfig::default()
            };
            let mut world = World::new(Arc::clone(&level), &config);
            let mut right = RunRight::new();
            let mut random = RandomButtons::new(i as u64);
            for t in 0..3000 {
                if world.is_over() {
                    wins += (world.status() == Status::Won) as usize;
                    episodes += 1;
                    world = World::new(Arc::clone(&level), &config);
                }
                let keys = if t % 200 < 150 {
                    right.act()
                } else {
                    random.act()
                };
                world.step(keys);
                furthest = furthest.max(world.mario().x);
            }
        }
    }
    println!(
        "{} levels: {episodes} episodes ended ({wins} won), furthest x {furthest}",
        files.len()
    );
    assert!(furthest > 16.0 * 100.0, "the players got somewhere");
}
