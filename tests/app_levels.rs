//! The team's levels in `levels/`: each loads, and each can be finished from small
//! Mario within the time limit. A beam search over short button patterns stands in for
//! a player; if it finds no way through, a jump is too long or an enemy unfair.

use std::path::PathBuf;
use std::sync::Arc;

use mario_pca::app::choice::level_files;
use mario_pca::engine::{Buttons, Level, Mode, Status, World, WorldConfig, level_text};

fn team_levels() -> Vec<PathBuf> {
    let files = level_files(&PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("levels"));
    assert!(
        files.len() >= 5,
        "levels/ holds at least five levels: {files:?}"
    );
    files
}

/// Button patterns tried at every step of the search, each held for `STEP` ticks.
const PATTERNS: [&str; 7] = ["RS", "RSJ", "R", "RJ", "-", "L", "LSJ"];
const STEP: usize = 6;
const BEAM: usize = 40;

/// A way through the level from small Mario, as the ticks' buttons, if the search finds one.
fn way_through(level: Arc<Level>) -> Option<Vec<Buttons>> {
    let config = WorldConfig {
        mode: Mode::Small,
        ..WorldConfig::default()
    };
    let patterns: Vec<Buttons> = PATTERNS
        .iter()
        .map(|p| Buttons::from_letters(p).unwrap())
        .collect();
    let mut beam = vec![(World::new(level, &config), Vec::new())];
    while !beam.is_empty() {
        let mut next = Vec::with_capacity(beam.len() * patterns.len());
        for (world, keys) in &beam {
            for &b in &patterns {
                let mut w = world.clone();
                let mut k: Vec<Buttons> = keys.clone();
                for _ in 0..STEP {
                    w.step(b);
                    k.push(b);
                }
                match w.status() {
                    Status::Won => return Some(k),
                    Status::Dead => {}
                    Status::Running => next.push((w, k)),
                }
            }
        }
        // Keep the furthest, one per 8 px cell of position so the beam stays varied.
        next.sort_by(|a, b| b.0.mario().x.total_cmp(&a.0.mario().x));
        let mut seen = std::collections::HashSet::new();
        next.retain(|(w, _)| {
            let m = w.mario();
            seen.insert(((m.x / 8.0) as i32, (m.y / 8.0) as i32))
        });
        next.truncate(BEAM);
        beam = next;
    }
    None
}

#[test]
fn every_team_level_loads_and_has_its_exit_past_the_start() {
    for path in team_levels() {
        let level = level_text::parse_file(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(level.height(), 15, "{}", path.display());
        assert!(level.exit().0 > level.start().0 + 20, "{}", path.display());
    }
}

#[test]
fn every_team_level_can_be_finished_by_small_mario() {
    for path in team_levels() {
        let level = Arc::new(level_text::parse_file(&path).unwrap());
        let keys = way_through(Arc::clone(&level))
            .unwrap_or_else(|| panic!("{}: no way through found", path.display()));
        // The way found replays to a win: the search did not fool itself.
        let mut w = World::new(
            level,
            &WorldConfig {
                mode: Mode::Small,
                ..WorldConfig::default()
            },
        );
        for b in &keys {
            w.step(*b);
        }
        assert_eq!(w.status(), Status::Won, "{}", path.display());
        println!("{}: won in {} ticks", path.display(), keys.len());
    }
}
