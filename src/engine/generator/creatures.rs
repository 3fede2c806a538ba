//! Creatures: which kind comes next, where each one waits, and the final clean-up of
//! spawns that ended up inside something solid.

use super::java_random::JavaRandom;
use crate::engine::level::{EnemyKind, EnemySpawn, write_index};
use crate::engine::tile::Tile;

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

/// A creature waiting in a cell, with how far the jitter moved it from the cell it was
/// meant for.
#[derive(Clone, Copy)]
struct Waiting {
    kind: EnemyKind,
    jitter: i8,
}

/// The creature stream, the x-jitter stream and one spawn slot per map cell (a later
/// creature in a cell replaces the earlier one, as in the original).
pub(super) struct Creatures {
    kinds: JavaRandom,
    jitter: JavaRandom,
    difficulty: i32,
    width: i32,
    height: i32,
    /// Column-major like the tile map.
    cells: Vec<Option<Waiting>>,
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

    fn put(&mut self, x: i32, y: i32, kind: EnemyKind, jitter: i8) {
        if let Some(i) = self.index(x, y) {
            if self.cells[i].is_none() {
                self.used.push(i);
            }
            self.cells[i] = Some(Waiting { kind, jitter });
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
        // |N(0,1)| stays below 9 for every double the polar method can produce.
        self.put(x + jitter, y, kind, jitter as i8);
    }

    pub fn add_flower(&mut self, x: i32, y: i32) {
        self.put(x, y, EnemyKind::Flower, 0);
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
        let enemy = |c: &&Option<Waiting>| c.is_some_and(|w| w.kind != EnemyKind::Flower);
        self.cells.iter().filter(enemy).count()
    }

    /// The spawn list for the finished map `tiles`. A walker or flyer must wait in an empty
    /// cell and a flower on a pipe's top-left cell. One the jitter pushed into something
    /// solid goes back to the cell it was meant for when that is empty and free; otherwise
    /// it is dropped (in the original it would start stuck inside the wall).
    pub fn into_spawns(mut self, tiles: &mut [Tile]) -> Vec<EnemySpawn> {
        // A hill's background is passable scenery: a creature there plays as in the
        // original, and its cell is cleared so that the level prints as text.
        let fits = |tile: Tile, kind: EnemyKind| match kind {
            EnemyKind::Flower => tile == Tile::PipeTopLeft,
            _ => matches!(tile, Tile::Empty | Tile::PlatformBack),
        };
        // A cleared cell may be listed twice; sorting also makes the order below the map's.
        self.used.sort_unstable();
        self.used.dedup();
        let mut stuck = Vec::new();
        for &i in &self.used {
            if let Some(w) = self.cells[i]
                && !fits(tiles[i], w.kind)
            {
                self.cells[i] = None;
                stuck.push((i, w));
            }
        }
        let column = self.height as isize;
        for (i, w) in stuck {
            let home = i as isize - w.jitter as isize * column;
            if let Ok(home) = usize::try_from(home)
                && home < tiles.len()
                && self.cells[home].is_none()
                && fits(tiles[home], w.kind)
            {
                self.cells[home] = Some(Waiting { jitter: 0, ..w });
                self.used.push(home);
            }
        }
        let height = self.height;
        self.used
            .iter()
            .filter_map(|&i| {
                if self.cells[i].is_some_and(|w| w.kind != EnemyKind::Flower) {
                    tiles[i] = Tile::Empty;
                }
                self.cells[i].take().map(|w| EnemySpawn {
                    x: i as i32 / height,
                    y: i as i32 % height,
                    kind: w.kind,
                })
            })
            .collect()
    }
}
