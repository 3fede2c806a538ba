//! The benchmark's procedural level generator, ported draw for draw: a level is a pure
//! function of (seed, difficulty, theme, length, height).
//!
//! # What is reproduced
//! The Mario AI Benchmark v0.1.9 generator with its default options (engine-facts §6):
//! four `java.util.Random` streams (terrain, creatures, ceiling, x-jitter), all seeded
//! with seed + theme number (0 overground, 1 underground, 2 castle); a safe start of
//! 10–14 tiles, then zones picked by weight (straight 20, hills 1 (overground only),
//! tubes 2+d, gaps 3d, cannons 5d−10, dead ends 2+2d) until fewer than 11 columns remain;
//! then flat ground to the end. Up to d+1 creatures in the first column of every zone, one
//! on every hill platform, and piranha flowers in pipes.
//!
//! # Version choices
//! Where the stored copies differ, engine-facts §6 decides: the multi-coin "?" block
//! (1–9 coins drawn with `nextInt(9)`, yielding N+1 in play) is in; the creature kind
//! always consumes one `nextInt(9)` first; the internal seed is seed + theme.
//!
//! # Deviations
//! * Options the benchmark leaves off by default are not offered and their code is not
//!   ported: dead ends (`-lde off`; a picked dead end still builds a zero-length zone that
//!   only places creatures, as in the original), hidden blocks (`-lhb off`), ladders,
//!   flat levels and creature lists (`-le`). Their random draws that happen anyway are kept.
//! * No "blockify" pass: ground edges are a matter of drawing, so every ground tile is
//!   [`Tile::Ground`]. The exit's princess tile becomes an empty cell.
//! * Seeds: the benchmark's seed is a Java `int`. Seeds 0 ≤ s < 2³¹ − 2 give exactly its
//!   levels (a negative Java seed s is 2⁶⁴ + s here); other seeds are used as a 64-bit
//!   Java seed, of which `Random` keeps 48 bits.
//! * Sizes are clamped (see [`GenParams::clamped`]) so no parameters can panic or
//!   exhaust memory; heights below 15 are raised to 15 as the original does.

mod creatures;
mod java_random;
pub mod stats;
mod zones;

pub use java_random::JavaRandom;
pub use stats::LevelStats;

use crate::engine::level::{Level, Theme};
use crate::engine::tile::Tile;
use zones::Builder;

/// The original's minimum level length (`LevelLengthMinThreshold`).
pub const MIN_LENGTH: usize = 50;
/// Longest level generated (64 times the default; about 17 minutes of running).
pub const MAX_LENGTH: usize = 16_384;
/// The original raises any smaller height to 15.
pub const MIN_HEIGHT: usize = 15;
pub const MAX_HEIGHT: usize = 64;
/// Well below where the original's `int` zone odds overflow (about 1.9·10⁸); above
/// difficulty 10 little but those odds changes anyway.
pub const MAX_DIFFICULTY: u32 = 1_000_000;

/// Mario starts at pixel (32, 32), the top-left corner of this cell.
pub const START: (i32, i32) = (2, 2);

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct GenParams {
    pub seed: u64,
    pub difficulty: u32,
    pub theme: Theme,
    pub length: usize,
    pub height: usize,
}

impl Default for GenParams {
    /// The benchmark's defaults: `-ls 0 -ld 0 -lt 0 -ll 256 -lh 15`.
    fn default() -> GenParams {
        GenParams {
            seed: 0,
            difficulty: 0,
            theme: Theme::Overground,
            length: 256,
            height: 15,
        }
    }
}

impl GenParams {
    /// The parameters actually used: length, height and difficulty brought into range.
    pub fn clamped(&self) -> GenParams {
        GenParams {
            difficulty: self.difficulty.min(MAX_DIFFICULTY),
            length: self.length.clamp(MIN_LENGTH, MAX_LENGTH),
            height: self.height.clamp(MIN_HEIGHT, MAX_HEIGHT),
            ..*self
        }
    }
}

fn theme_number(theme: Theme) -> i64 {
    match theme {
        Theme::Overground => 0,
        Theme::Underground => 1,
        Theme::Castle => 2,
    }
}

/// Generate the level for `params` (after [`GenParams::clamped`]).
pub fn generate(params: &GenParams) -> Level {
    let p = params.clamped();
    let (builder, exit) = lay_out(&p);
    finish(&p, builder, exit)
}

/// Run the original's level construction; returns the builder and the exit cell.
fn lay_out(p: &GenParams) -> (Builder, (i32, i32)) {
    let (width, height) = (p.length as i32, p.height as i32);
    let seed = (p.seed as i64).wrapping_add(theme_number(p.theme));
    let mut b = Builder::new(
        seed,
        p.difficulty as i32,
        width,
        height,
        p.theme == Theme::Overground,
    );
    let mut done = b.straight(0, width, true);
    while done < width - 10 {
        done += b.zone(done, width - done);
    }
    // The exit row is drawn afresh; when the last zone reached the end of the map it need
    // not match the ground there.
    let floor = b.random_floor();
    b.fill_ground(done, width, floor);
    let exit = (width - 1, floor - 1);
    b.set(exit.0, exit.1, Tile::Empty);
    b.creatures.clear(exit.0, exit.1);
    (b, exit)
}

/// Turn the finished map into a [`Level`]: coin counts for the multi-coin blocks that
/// survived, and every creature where the original leaves it (the x-jitter puts many
/// inside tiles, where they start, as in the original).
fn finish(p: &GenParams, b: Builder, exit: (i32, i32)) -> Level {
    let Builder {
        tiles,
        mut multi_coins,
        creatures,
        ..
    } = b;
    let height = p.height as i32;
    multi_coins.retain(|c| tiles[(c.x * height + c.y) as usize] == Tile::QuestionCoins);
    for c in &mut multi_coins {
        // A block holding N yields a coin per hit until the counter passes zero: N+1 coins.
        c.coins += 1;
    }
    let spawns = creatures.into_spawns();
    Level::new(
        p.length,
        p.height,
        tiles,
        multi_coins,
        spawns,
        START,
        exit,
        p.theme,
    )
    .expect("the generator only places creatures and coin counts where a level allows them")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Creature spawns per level as the benchmark's levels hold them, before stuck ones are
    /// cleaned up: engine-facts §6.5 measured 42.5 (d=0), ~80 (d=1) and ~143 (d=3) on seeds
    /// 0–499. These are the same seeds, so a faithful port gives the same numbers up to their
    /// printed rounding (under 1%).
    #[test]
    fn creature_counts_before_clean_up_are_the_benchmark_ones() {
        for (difficulty, want) in [(0, 42.5), (1, 80.0), (3, 143.0)] {
            let total: usize = (0..500)
                .map(|seed| {
                    let p = GenParams {
                        seed,
                        difficulty,
                        ..GenParams::default()
                    };
                    lay_out(&p).0.creatures.waiting_enemies()
                })
                .sum();
            let mean = total as f64 / 500.0;
            assert!(
                (mean - want).abs() <= 0.01 * want,
                "d={difficulty}: {mean} creatures per level, benchmark {want}"
            );
        }
    }

    #[test]
    fn clamping_brings_sizes_and_difficulty_into_range() {
        let p = GenParams {
            seed: u64::MAX,
            difficulty: u32::MAX,
            theme: Theme::Castle,
            length: usize::MAX,
            height: 0,
        }
        .clamped();
        assert_eq!(
            (p.seed, p.difficulty, p.length, p.height),
            (u64::MAX, MAX_DIFFICULTY, MAX_LENGTH, MIN_HEIGHT)
        );
        assert_eq!(GenParams::default().clamped(), GenParams::default());
    }
}
