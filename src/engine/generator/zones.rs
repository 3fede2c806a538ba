//! The terrain: zones laid left to right, their blocks and coins, and the ceiling of
//! underground and castle levels. Every draw from the terrain stream happens in the
//! benchmark's order, including draws whose result the default options never use.

use super::creatures::Creatures;
use super::java_random::JavaRandom;
use crate::engine::level::{BlockCoins, read_index, write_index};
use crate::engine::tile::Tile;

#[derive(Clone, Copy)]
enum Zone {
    Straight,
    HillStraight,
    Tubes,
    Gap,
    Cannons,
    /// Still weighted in the draw, but dead ends are off by default (`-lde off`), so picking
    /// one builds nothing: a zero-length zone that only places creatures.
    DeadEnd,
}

const ZONES: [Zone; 6] = [
    Zone::Straight,
    Zone::HillStraight,
    Zone::Tubes,
    Zone::Gap,
    Zone::Cannons,
    Zone::DeadEnd,
];

pub(super) struct Builder {
    width: i32,
    height: i32,
    difficulty: i32,
    /// Where each zone's share starts in `0..total_odds`.
    odds_start: [i32; 6],
    total_odds: i32,
    with_ceiling: bool,
    /// Column-major, `tiles[x * height + y]`, like [`crate::engine::Level`].
    pub tiles: Vec<Tile>,
    /// The coin count N (1–9) of every multi-coin "?" block written; the last write to a
    /// cell wins, and entries whose block was later overwritten are dropped at the end.
    pub multi_coins: Vec<BlockCoins>,
    terrain: JavaRandom,
    ceiling: JavaRandom,
    pub creatures: Creatures,
}

impl Builder {
    pub fn new(seed: i64, difficulty: i32, width: i32, height: i32, overground: bool) -> Builder {
        let d = difficulty;
        let weights = [
            20,
            if overground { 1 } else { 0 },
            2 + d,
            3 * d,
            (5 * d - 10).max(0),
            2 + 2 * d,
        ];
        let mut odds_start = [0; 6];
        let mut total_odds = 0;
        for (start, weight) in odds_start.iter_mut().zip(weights) {
            *start = total_odds;
            total_odds += weight;
        }
        Builder {
            width,
            height,
            difficulty,
            odds_start,
            total_odds,
            with_ceiling: !overground,
            tiles: vec![Tile::Empty; (width * height) as usize],
            multi_coins: Vec::with_capacity(32),
            terrain: JavaRandom::new(seed),
            ceiling: JavaRandom::new(seed),
            creatures: Creatures::new(seed, difficulty, width, height),
        }
    }

    /// The tile at (x, y) with the original's read rules: x clamped to the map, rows above
    /// it empty, rows below it repeating the bottom row.
    fn get(&self, x: i32, y: i32) -> Tile {
        read_index(x, y, self.width, self.height).map_or(Tile::Empty, |i| self.tiles[i])
    }

    /// Writes outside the map are ignored, as in the original.
    pub fn set(&mut self, x: i32, y: i32, tile: Tile) {
        if let Some(i) = write_index(x, y, self.width, self.height) {
            self.tiles[i] = tile;
        }
    }

    fn set_if_empty(&mut self, x: i32, y: i32, tile: Tile) -> bool {
        let empty = self.get(x, y) == Tile::Empty;
        if empty {
            self.set(x, y, tile);
        }
        empty
    }

    fn set_multi_coin(&mut self, x: i32, y: i32, coins: u8) {
        if !(0..self.width).contains(&x) || !(0..self.height).contains(&y) {
            return;
        }
        self.set(x, y, Tile::QuestionCoins);
        match self.multi_coins.iter_mut().find(|b| (b.x, b.y) == (x, y)) {
            Some(b) => b.coins = coins,
            None => self.multi_coins.push(BlockCoins { x, y, coins }),
        }
    }

    /// Ground from row `top` down to the bottom of the map.
    pub fn fill_ground(&mut self, x0: i32, x1: i32, top: i32) {
        let h = self.height;
        let top = top.clamp(0, h);
        for x in x0.max(0)..x1.min(self.width) {
            let column = (x * h) as usize;
            self.tiles[column + top as usize..column + h as usize].fill(Tile::Ground);
        }
    }

    /// A ground top row 1–4 tiles above the bottom.
    pub fn random_floor(&mut self) -> i32 {
        self.height - 1 - self.terrain.next_int_below(4)
    }

    /// One zone starting at column `x`; returns its length (0 for a skipped dead end).
    pub fn zone(&mut self, x: i32, max_length: i32) -> i32 {
        let t = self.terrain.next_int_below(self.total_odds);
        // The last zone whose share starts at or before t; a zero weight is never picked.
        let zone = ZONES[self.odds_start.iter().rposition(|&s| s <= t).unwrap_or(0)];
        let length = match zone {
            Zone::Straight => self.straight(x, max_length, false),
            Zone::HillStraight => self.hill(x, max_length, None),
            Zone::Tubes => self.tubes(x, max_length),
            Zone::Gap => self.gap(x, max_length),
            Zone::Cannons => self.cannons(x, max_length),
            Zone::DeadEnd => 0,
        };
        self.zone_enemies(x);
        if self.with_ceiling {
            self.ceiling(x, length);
        }
        length
    }

    /// Up to d+1 creatures in the zone's first column, scanning up from below the map
    /// (a row past the bottom reads as the bottom row, and a creature put there is lost).
    fn zone_enemies(&mut self, x: i32) {
        let mut placed = 0;
        for y in (1..=self.height).rev() {
            if self.get(x, y) == Tile::Empty
                && self.creatures.roll_for_cell()
                && placed < self.difficulty + 1
                && !self.creatures.occupied(x, y)
            {
                self.creatures.add_enemy(x, y);
                placed += 1;
            }
        }
    }

    /// Flat ground 2–9 tiles long (10–14 for the safe start), decorated when longer than 5.
    pub fn straight(&mut self, x0: i32, max_length: i32, safe: bool) -> i32 {
        let mut length = self.terrain.next_int_below(8) + 2;
        if safe {
            length = 10 + self.terrain.next_int_below(5);
        }
        let length = length.min(max_length);
        let floor = self.random_floor();
        self.fill_ground(x0, x0 + length, floor);
        if !safe && length > 5 {
            self.decorate(x0, x0 + length, floor);
        }
        length
    }

    /// Stacked jump-through platforms, each 2–3 rows above the last, with a creature on the
    /// left end of each. `island_floor` is set for the pillar put in a wide gap: no ground of
    /// its own, platforms reaching to the bottom of the map.
    fn hill(&mut self, x0: i32, max_length: i32, island_floor: Option<i32>) -> i32 {
        let length = (self.terrain.next_int_below(10) + 10).min(max_length);
        let floor = island_floor.unwrap_or_else(|| self.random_floor());
        let bottom = match island_floor {
            Some(_) => self.height,
            None => {
                self.fill_ground(x0, x0 + length, floor);
                floor
            }
        };
        let mut top = floor;
        loop {
            top -= self.terrain.next_int_below(2) + 2;
            if top < 0 {
                break;
            }
            let width = self.terrain.next_int_below(length / 2) + 1;
            let left = self.terrain.next_int_below(width + 1) + x0;
            let last = self.terrain.next_int_below(4) == 0;
            if last {
                self.decorate(left - 1, left + width + 1, top);
            }
            for x in left..left + width {
                for y in top..bottom {
                    let tile = if y == top {
                        Tile::Platform
                    } else {
                        Tile::PlatformBack
                    };
                    self.set_if_empty(x, y, tile);
                }
            }
            self.creatures.add_enemy(left, top - 1);
            if last {
                break;
            }
        }
        length
    }

    /// Pipes 2 wide and 1–3 tall, 3–6 apart; a piranha flower sits in a pipe with
    /// probability (d+1)/11.
    fn tubes(&mut self, x0: i32, max_length: i32) -> i32 {
        let length = (self.terrain.next_int_below(10) + 5).min(max_length);
        let floor = self.random_floor();
        let mut pipe_x = x0 + 1 + self.terrain.next_int_below(4);
        let mut pipe_top = floor - self.terrain.next_int_below(3) - 1;
        // The original's "highest tube" is the largest row number, i.e. the lowest top of
        // the pipes after the first; the blocks above the pipes start from it.
        let mut lowest_top = 0;
        let mut first_pipe = true;
        for x in x0..x0 + length {
            if x > pipe_x + 1 {
                pipe_x += 3 + self.terrain.next_int_below(4);
                pipe_top = floor - self.terrain.next_int_below(2) - 2;
                lowest_top = lowest_top.max(pipe_top);
            }
            if pipe_x >= x0 + length - 2 {
                pipe_x += 10;
            }
            if x == pipe_x && self.terrain.next_int_below(11) < self.difficulty + 1 {
                self.creatures.add_flower(x, pipe_top);
            }
            for y in 0..self.height {
                if y >= floor {
                    self.set(x, y, Tile::Ground);
                } else if (x == pipe_x || x == pipe_x + 1) && y >= pipe_top {
                    let left = x == pipe_x;
                    let tile = match (y == pipe_top, left) {
                        (true, true) => Tile::PipeTopLeft,
                        (true, false) => Tile::PipeTopRight,
                        (false, true) => Tile::PipeLeft,
                        (false, false) => Tile::PipeRight,
                    };
                    self.set(x, y, tile);
                    if y == pipe_top && left {
                        if !first_pipe {
                            self.creatures.skip_line_roll();
                        }
                        first_pipe = false;
                    }
                }
            }
        }
        if self.terrain.next_boolean() {
            self.blocks(x0, x0 + length, floor - lowest_top - 2, 0, 0);
        }
        length
    }

    /// Two ledges of 2–6 columns around a gap of 3, or of 10 (with a platform pillar in it)
    /// when `nextInt(d) + d > 7`; a third of the gaps get rock stairs up to the edges.
    fn gap(&mut self, x0: i32, max_length: i32) -> i32 {
        let ledge = self.terrain.next_int_below(5) + 2;
        let wide = self.terrain.next_int_below(self.difficulty) + self.difficulty > 7;
        let gap = if wide { 10 } else { 3 };
        let length = (2 * ledge + gap).min(max_length);
        let stairs = self.terrain.next_int_below(3) == 0;
        let floor = self.random_floor();
        let x1 = x0 + length;
        for x in x0..x1 {
            let left_ledge = x < x0 + ledge;
            if !left_ledge && x < x1 - ledge {
                continue;
            }
            self.fill_ground(x, x + 1, floor);
            if stairs {
                let first_rock = if left_ledge {
                    floor - (x - x0) + 1
                } else {
                    floor - (x1 - x) + 2
                };
                for y in first_rock.max(0)..floor {
                    self.set(x, y, Tile::Block);
                }
            }
        }
        if wide {
            let island = x0 + ledge + self.terrain.next_int_below((gap - 4) / 2 + 1);
            self.hill(island, 3, Some(floor));
        }
        length
    }

    /// Bullet-bill cannons 1–3 tall, 2–5 columns apart.
    fn cannons(&mut self, x0: i32, max_length: i32) -> i32 {
        let length = (self.terrain.next_int_below(10) + 2).min(max_length);
        let floor = self.random_floor();
        let mut cannon_x = x0 + 1 + self.terrain.next_int_below(4);
        let mut first_cannon = true;
        for x in x0..x0 + length {
            if x > cannon_x {
                cannon_x += 2 + self.terrain.next_int_below(4);
            }
            if cannon_x == x0 + length - 1 {
                cannon_x += 10;
            }
            // Drawn for every column, cannon or not.
            let top = floor - self.terrain.next_int_below(3) - 1;
            self.fill_ground(x, x + 1, floor);
            if x == cannon_x {
                for y in top..floor {
                    let tile = if y == top {
                        if !first_cannon {
                            self.creatures.skip_line_roll();
                        }
                        first_cannon = false;
                        Tile::CannonHead
                    } else {
                        Tile::CannonNeck
                    };
                    self.set(x, y, tile);
                }
            }
        }
        if self.terrain.next_boolean() {
            // The original subtracts a "highest cannon" that stays 0 with default options.
            self.blocks(x0, x0 + length, floor - 2, 0, 0);
        }
        length
    }

    /// Coins and tiers of blocks over a stretch whose ground top row is `floor`.
    fn decorate(&mut self, x0: i32, x1: i32, floor: i32) {
        if floor < 1 {
            return;
        }
        let s = self.terrain.next_int_below(4);
        let e = self.terrain.next_int_below(4);
        // The original's "hidden blocks instead" flag (true with probability d/(d+1)) also
        // suppresses the coin row; with hidden blocks off nothing else comes of it.
        let coins = self.terrain.next_int_below(self.difficulty + 1) == 0;
        if floor - 2 > 0 && coins {
            self.coin_row(x0, x1, floor, s, e);
        }
        self.blocks(x0, x1, floor, s, e);
    }

    /// Tiers of blocks: the first directly on the ground, each next one 3–8 rows higher,
    /// up to the top of the map, each narrowed by a random 0–3 columns at either end.
    fn blocks(&mut self, x0: i32, x1: i32, floor: i32, mut s: i32, mut e: i32) {
        let mut row = floor - 1;
        while row > 0 {
            if (x1 - 1 - e) - (x0 + 1 + s) > 0 {
                let mut placed = false;
                for x in x0 + s..x1 - e {
                    placed |= self.block(x, row, x != x0 + 1 && x != x1 - 2);
                }
                // The original lays the coin row after every block it places; the tier only
                // writes its own row, so once after the tier gives the same coins.
                if placed {
                    self.coin_row(x0, x1, row, s, e);
                }
                // The original's hidden-block flag for the next tier; hidden blocks are off.
                self.terrain.next_int_below(4);
            }
            row -= self.terrain.next_int_below(6) + 3;
            s = self.terrain.next_int_below(4);
            e = self.terrain.next_int_below(4);
        }
        // Decided whether a ladder may follow; ladders are off.
        self.terrain.next_boolean();
    }

    /// One cell of a tier: 1/3 "?" (power-up, coin or 1–9 coins; not allowed in the 2nd and
    /// second-to-last column), else 1/4 brick with a coin (¾) or power-up (¼), else ½ plain
    /// brick. Blocks only go into empty cells, except the multi-coin "?" which overwrites.
    /// Returns whether it counts as placed (which the original also says for a "?" or
    /// content brick that found its cell taken).
    fn block(&mut self, x: i32, y: i32, question_allowed: bool) -> bool {
        if question_allowed && self.terrain.next_int_below(3) == 0 {
            match self.terrain.next_int_below(6) {
                0 | 1 => {
                    self.set_if_empty(x, y, Tile::QuestionPowerUp);
                }
                2 | 3 => {
                    self.set_if_empty(x, y, Tile::QuestionCoin);
                }
                _ => {
                    let coins = self.terrain.next_int_below(9) as u8 + 1;
                    self.set_multi_coin(x, y, coins);
                }
            }
            true
        } else if self.terrain.next_int_below(4) == 0 {
            let tile = if self.terrain.next_int_below(4) == 0 {
                Tile::BrickPowerUp
            } else {
                Tile::BrickCoin
            };
            self.set_if_empty(x, y, tile);
            true
        } else {
            self.terrain.next_int_below(2) == 1 && self.set_if_empty(x, y, Tile::Brick)
        }
    }

    /// Coins two rows above `floor`, in the empty cells of the narrowed stretch.
    fn coin_row(&mut self, x0: i32, x1: i32, floor: i32, s: i32, e: i32) {
        let y = floor - 2;
        if y < 0 || (x1 - 1 - e) - (x0 + 1 + s) <= 1 {
            return;
        }
        for x in x0 + 1 + s..x1 - 1 - e {
            self.set_if_empty(x, y, Tile::Coin);
        }
    }

    /// Ceiling over a zone: sections of 2–3 columns, 1–3 rows thick. The last section is
    /// not cut at the zone's end, so it may reach into the next zone.
    fn ceiling(&mut self, x0: i32, length: i32) {
        if length < 2 {
            return;
        }
        let mut done = 0;
        while done < length {
            let section = (self.ceiling.next_int_below(2) + 2).min(length);
            let depth = self.ceiling.next_int_below(3) + 1;
            for x in x0 + done..x0 + done + section {
                for y in 0..depth {
                    self.set(x, y, Tile::Ground);
                }
            }
            done += section;
        }
    }
}
