//! Creatures: which kind comes next and where each one waits.

use super::java_random::JavaRandom;
use crate::engine::level::{EnemyKind, EnemySpawn, write_index};

/// The kinds a difficulty-driven draw picks from, in the benchmark's order
/// (goomba, winged goomba, green koopa ±wings, red koopa ±wings, spiky ±wings, wave goomba).
const KINDS: [EnemyKind; 9] = [
    EnemyKind::Goomba,
    EnemyKind::GoombaWinged,
    EnemyKind::GreenKoopa,
    EnemyKind::GreenKoopaWinged,
    EnemyKind::RedKoopa,
    EnemyKind::RedKoopaWinged,
    EnemyKind::Spiky,
    EnemyKind::SpikyWinged,
    EnemyKind::WaveGoomba,
];

/// At difficulty 1–2 only the first six kinds (no spikies, no wave goomba).
const EASY_KINDS: usize = 6;

/// The creature stream, the x-jitter stream and one spawn slot per map cell (a later
/// creature in a cell replaces the earlier one, as in the original).
pub(super) struct Creatures {
    kinds: JavaRandom,
    jitter: JavaRandom,
    difficulty: i32,
    width: i32,
    height: i32,
    /// Column-major like the tile map.
    cells: Vec<Option<EnemyKind>>,
    /// Every cell ever given a creature, so the end need not scan the whole map.
    used: Vec<usize>,
}

impl Creatures {
    pub fn new(seed: i64, difficulty: i32, width: i32, height: i32) -> Creatures {
        Creatures {
            kinds: JavaRandom::new(seed),
            jitter: JavaRandom::new(seed),
            difficulty,
            width,
            height,
            cells: vec![None; (width * height) as usize],
            // Room for a default-length level's creatures, so the list seldom grows.
            used: Vec::with_capacity(256),
        }
    }

    fn index(&self, x: i32, y: i32) -> Option<usize> {
        write_index(x, y, self.width, self.height)
    }

    /// Whether a creature waits at (x, y); cells outside the map hold none.
    pub fn occupied(&self, x: i32, y: i32) -> bool {
        self.index(x, y).is_some_and(|i| self.cells[i].is_some())
    }

    pub fn clear(&mut self, x: i32, y: i32) {
        if let Some(i) = self.index(x, y) {
            self.cells[i] = None;
        }
    }

    fn put(&mut self, x: i32, y: i32, kind: EnemyKind) {
        if let Some(i) = self.index(x, y) {
            if self.cells[i].is_none() {
                self.used.push(i);
            }
            self.cells[i] = Some(kind);
        }
    }

    /// The per-cell roll of a zone's first column: true with probability
    /// P[U{1..d+1} > ⌊(d+1)/2⌋].
    pub fn roll_for_cell(&mut self) -> bool {
        let d = self.difficulty;
        self.kinds.next_int_below(d + 1) + 1 > (d + 1) / 2
    }

    /// A draw the original makes between neighbouring tubes or cannons for an enemy line it
    /// never builds; it still advances the creature stream.
    pub fn skip_line_roll(&mut self) {
        self.kinds.next_int_below(35);
    }

    /// A creature meant for (x, y), moved sideways by a truncated N(0, 1) number of cells.
    pub fn add_enemy(&mut self, x: i32, y: i32) {
        let jitter = self.jitter.next_gaussian() as i32;
        let kind = self.next_kind();
        self.put(x + jitter, y, kind);
    }

    pub fn add_flower(&mut self, x: i32, y: i32) {
        self.put(x, y, EnemyKind::Flower);
    }

    fn next_kind(&mut self) -> EnemyKind {
        // The first draw is always made, even when the difficulty then overrides it.
        let any = KINDS[self.kinds.next_int_below(KINDS.len() as i32) as usize];
        match self.difficulty {
            0 => EnemyKind::Goomba,
            1 | 2 => KINDS[self.kinds.next_int_below(EASY_KINDS as i32) as usize],
            _ => any,
        }
    }

    /// Non-flower creatures waiting, stuck ones included: what the original level holds.
    #[cfg(test)]
    pub fn waiting_enemies(&self) -> usize {
        let enemy = |c: &&Option<EnemyKind>| c.is_some_and(|k| k != EnemyKind::Flower);
        self.cells.iter().filter(enemy).count()
    }

    /// The spawn list for the finished map: every creature stays where the original puts
    /// it, inside a tile or not (the x-jitter leaves many in ground, blocks, pipes and
    /// hill backgrounds; they start there and act from there, as in the original). Only
    /// a flower needs its pipe: one whose pipe-top cell was later taken by another
    /// creature is gone, as in the original, where the later template replaces it.
    pub fn into_spawns(mut self) -> Vec<EnemySpawn> {
        self.used.sort_unstable();
        self.used.dedup();
        let height = self.height;
        self.used
            .iter()
            .filter_map(|&i| {
                self.cells[i].take().map(|kind| EnemySpawn {
                    x: i as i32 / height,
                    y: i as i32 % height,
                    kind,
                })
            })
            .collect()
    }
}
