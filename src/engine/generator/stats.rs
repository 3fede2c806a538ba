//! What a level contains, counted the way engine-facts §6.5 reports the benchmark's levels,
//! so the port can be checked against those measurements.

use super::{GenParams, generate};
use crate::engine::level::{EnemyKind, Level};
use crate::engine::tile::Tile;

/// Counts for one level, or per-level means over many.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct LevelStats {
    /// Creature spawns other than piranha flowers.
    pub enemies: f64,
    /// Goomba and winged-goomba spawns (not wave goombas).
    pub goombas: f64,
    pub flowers: f64,
    /// Pipes, i.e. pipe top-left tiles.
    pub tubes: f64,
    /// Loose coins only (not the coins inside blocks).
    pub coins: f64,
    /// Bricks of every kind.
    pub bricks: f64,
    /// Visible "?" blocks of every kind.
    pub question_blocks: f64,
    /// Columns without a single ground tile.
    pub gap_columns: f64,
    /// Cannon barrels.
    pub cannons: f64,
}

impl LevelStats {
    pub fn of(level: &Level) -> LevelStats {
        let mut s = LevelStats::default();
        for e in level.enemies() {
            match e.kind {
                EnemyKind::Flower => s.flowers += 1.0,
                kind => {
                    s.enemies += 1.0;
                    if matches!(kind, EnemyKind::Goomba | EnemyKind::GoombaWinged) {
                        s.goombas += 1.0;
                    }
                }
            }
        }
        for column in level.tiles().chunks(level.height()) {
            if !column.contains(&Tile::Ground) {
                s.gap_columns += 1.0;
            }
            for &t in column {
                match t {
                    Tile::PipeTopLeft => s.tubes += 1.0,
                    Tile::Coin => s.coins += 1.0,
                    Tile::CannonHead => s.cannons += 1.0,
                    t if t.is_brick() => s.bricks += 1.0,
                    t if t.is_question() => s.question_blocks += 1.0,
                    _ => {}
                }
            }
        }
        s
    }

    /// Per-level means over the levels of `params` with each seed in `seeds` (all zero for
    /// an empty range).
    pub fn mean(params: GenParams, seeds: std::ops::Range<u64>) -> LevelStats {
        let n = seeds.end.saturating_sub(seeds.start) as f64;
        let mut sum = LevelStats::default();
        for seed in seeds {
            sum.add(&LevelStats::of(&generate(&GenParams { seed, ..params })));
        }
        if n > 0.0 {
            sum.scale(1.0 / n);
        }
        sum
    }

    fn fields_mut(&mut self) -> [&mut f64; 9] {
        [
            &mut self.enemies,
            &mut self.goombas,
            &mut self.flowers,
            &mut self.tubes,
            &mut self.coins,
            &mut self.bricks,
            &mut self.question_blocks,
            &mut self.gap_columns,
            &mut self.cannons,
        ]
    }

    fn add(&mut self, other: &LevelStats) {
        let mut other = *other;
        for (a, b) in self.fields_mut().into_iter().zip(other.fields_mut()) {
            *a += *b;
        }
    }

    fn scale(&mut self, factor: f64) {
        for a in self.fields_mut() {
            *a *= factor;
        }
    }
}
