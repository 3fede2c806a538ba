//! A level as loaded: the tile map, what the blocks hold, where creatures wait to spawn,
//! where Mario starts and where the exit is. A `World` plays on a copy of it.

use std::ops::Range;

use super::tile::Tile;

/// Pixels per tile side.
pub const CELL: i32 = 16;

/// The cell coordinate of a pixel coordinate (truncating, as the original's `(int)`).
#[inline(always)]
pub(crate) fn cell(v: f32) -> i32 {
    trunc_i32(v / 16.0)
}

/// `v as i32`: truncation toward zero, saturating, NaN to 0. Rust's `as` checks for NaN
/// and overflow after the conversion, six instructions on x86-64 that the engine would
/// pay some forty times a tick. The hardware conversion gives the same answer for every
/// value that fits and `i32::MIN` for every other, so only that answer is checked (and
/// then converted again the slow way): the result is that of `as` for every input.
#[inline(always)]
pub(crate) fn trunc_i32(v: f32) -> i32 {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_mm_cvttss_si32, _mm_set_ss};
        // SAFETY: the intrinsics need SSE, which every x86-64 processor has; they have
        // no other requirement.
        let t = unsafe { _mm_cvttss_si32(_mm_set_ss(v)) };
        if t != i32::MIN {
            return t;
        }
    }
    trunc_i32_saturating(v)
}

#[cold]
#[inline(never)]
fn trunc_i32_saturating(v: f32) -> i32 {
    v as i32
}

/// Where the original engine reads cell (x, y) of a column-major map of `width` ×
/// `height` (both at least 1): columns left of the map read column 0 and right of it the
/// last column, rows below it repeat the bottom row, and rows above it (`None`) are empty.
/// The result is always below `width * height`.
#[inline(always)]
pub(crate) fn read_index(x: i32, y: i32, width: i32, height: i32) -> Option<usize> {
    if y < 0 {
        return None;
    }
    // Not `clamp`, which checks on every call that its bounds are in order.
    let x = x.max(0).min(width - 1);
    let y = y.min(height - 1);
    Some((x * height + y) as usize)
}

/// Where cell (x, y) of a column-major map of `width` × `height` is stored, if it lies in
/// the map: writes outside it change nothing, as in the original.
#[inline(always)]
pub(crate) fn write_index(x: i32, y: i32, width: i32, height: i32) -> Option<usize> {
    let inside = (0..width).contains(&x) && (0..height).contains(&y);
    inside.then(|| (x * height + y) as usize)
}

/// A creature that waits in a cell of the map until the camera comes near.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum EnemyKind {
    Goomba,
    GoombaWinged,
    RedKoopa,
    RedKoopaWinged,
    GreenKoopa,
    GreenKoopaWinged,
    Spiky,
    SpikyWinged,
    /// Piranha flower; sits in the pipe whose top-left cell holds it.
    Flower,
    /// Sinusoidal flyer (generated at difficulty 3 and above).
    WaveGoomba,
}

impl EnemyKind {
    pub const ALL: [EnemyKind; 10] = [
        EnemyKind::Goomba,
        EnemyKind::GoombaWinged,
        EnemyKind::RedKoopa,
        EnemyKind::RedKoopaWinged,
        EnemyKind::GreenKoopa,
        EnemyKind::GreenKoopaWinged,
        EnemyKind::Spiky,
        EnemyKind::SpikyWinged,
        EnemyKind::Flower,
        EnemyKind::WaveGoomba,
    ];

    /// The kind code of the original engine (`Sprite.KIND_*`), as the observation reports it.
    pub fn code(self) -> i32 {
        match self {
            EnemyKind::Goomba => 80,
            EnemyKind::GoombaWinged => 95,
            EnemyKind::RedKoopa => 82,
            EnemyKind::RedKoopaWinged => 97,
            EnemyKind::GreenKoopa => 81,
            EnemyKind::GreenKoopaWinged => 96,
            EnemyKind::Spiky => 93,
            EnemyKind::SpikyWinged => 99,
            EnemyKind::Flower => 91,
            EnemyKind::WaveGoomba => 98,
        }
    }

    /// Its character in the level text format (`w` for the wave goomba is this project's
    /// addition: the 2019 format has no such creature).
    pub fn symbol(self) -> char {
        match self {
            EnemyKind::Goomba => 'g',
            EnemyKind::GoombaWinged => 'G',
            EnemyKind::RedKoopa => 'r',
            EnemyKind::RedKoopaWinged => 'R',
            EnemyKind::GreenKoopa => 'k',
            EnemyKind::GreenKoopaWinged => 'K',
            EnemyKind::Spiky => 'y',
            EnemyKind::SpikyWinged => 'Y',
            EnemyKind::Flower => 'T',
            EnemyKind::WaveGoomba => 'w',
        }
    }

    pub fn is_winged(self) -> bool {
        matches!(
            self,
            EnemyKind::GoombaWinged
                | EnemyKind::RedKoopaWinged
                | EnemyKind::GreenKoopaWinged
                | EnemyKind::SpikyWinged
                | EnemyKind::WaveGoomba
        )
    }

    pub fn is_koopa(self) -> bool {
        matches!(
            self,
            EnemyKind::RedKoopa
                | EnemyKind::RedKoopaWinged
                | EnemyKind::GreenKoopa
                | EnemyKind::GreenKoopaWinged
        )
    }

    pub fn is_spiky(self) -> bool {
        matches!(self, EnemyKind::Spiky | EnemyKind::SpikyWinged)
    }

    /// Whether jumping on it hurts it (false for spikies and flowers).
    pub fn stompable(self) -> bool {
        !self.is_spiky() && self != EnemyKind::Flower
    }

    pub fn name(self) -> &'static str {
        match self {
            EnemyKind::Goomba => "goomba",
            EnemyKind::GoombaWinged => "winged goomba",
            EnemyKind::RedKoopa => "red koopa",
            EnemyKind::RedKoopaWinged => "winged red koopa",
            EnemyKind::GreenKoopa => "green koopa",
            EnemyKind::GreenKoopaWinged => "winged green koopa",
            EnemyKind::Spiky => "spiky",
            EnemyKind::SpikyWinged => "winged spiky",
            EnemyKind::Flower => "piranha flower",
            EnemyKind::WaveGoomba => "wave goomba",
        }
    }
}

/// A creature's spawn point.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct EnemySpawn {
    pub x: i32,
    pub y: i32,
    pub kind: EnemyKind,
}

/// A "?" block that yields several coins: `coins` hits before it is spent.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BlockCoins {
    pub x: i32,
    pub y: i32,
    pub coins: u8,
}

/// The look of a level; it changes nothing in play.
#[derive(
    Copy, Clone, Debug, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum Theme {
    #[default]
    Overground,
    Underground,
    Castle,
}

impl Theme {
    pub fn name(self) -> &'static str {
        match self {
            Theme::Overground => "overground",
            Theme::Underground => "underground",
            Theme::Castle => "castle",
        }
    }
}

/// Why a set of level parts does not make a level.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LevelError {
    #[error("a level needs at least one row and one column")]
    Empty,
    #[error("the tile list has {got} entries, {width}×{height} needs {want}")]
    TileCount {
        width: usize,
        height: usize,
        got: usize,
        want: usize,
    },
    #[error("{what} at column {x}, row {y} is outside the {width}×{height} map")]
    OutOfMap {
        what: &'static str,
        x: i32,
        y: i32,
        width: usize,
        height: usize,
    },
    #[error("the piranha flower at column {x}, row {y} is on a {tile:?} tile, not a pipe top")]
    FlowerOffPipe { x: i32, y: i32, tile: Tile },
    #[error("two creatures spawn in the cell at column {x}, row {y}")]
    TwoCreatures { x: i32, y: i32 },
    #[error("the coin count at column {x}, row {y} is for a {tile:?} tile, not a \"?\" block")]
    CoinsNotInBlock { x: i32, y: i32, tile: Tile },
    #[error("the \"?\" block at column {x}, row {y} holds {coins} coins; it must hold 2 to 255")]
    CoinCount { x: i32, y: i32, coins: u8 },
}

/// A playable level. The map is column-major: cell (x, y) is `tiles[x * height + y]`,
/// x to the right, y down, 16 px a cell.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Level {
    width: usize,
    height: usize,
    tiles: Vec<Tile>,
    block_coins: Vec<BlockCoins>,
    enemies: Vec<EnemySpawn>,
    start: (i32, i32),
    exit: (i32, i32),
    theme: Theme,
    /// Derived indexes for spawning: for each column the range of `enemies` in it,
    /// the cannon barrels sorted by column then row, and for each column their range.
    enemy_columns: Vec<u32>,
    cannons: Vec<(i32, i32)>,
    cannon_columns: Vec<u32>,
}

/// Cells per chunk of [`Level::new`]'s scan for cannons and multi-coin blocks.
const SCAN_CHUNK: usize = 16;

/// Whether a chunk of the map holds a cannon barrel or a multi-coin block. Written over
/// the tiles' bytes and without an early exit, so that it compiles to a vector
/// comparison (comparing the enum values does not).
#[inline(always)]
fn holds_cannon_or_coins(chunk: &[Tile; SCAN_CHUNK]) -> bool {
    let (cannon, coins) = (Tile::CannonHead as u8, Tile::QuestionCoins as u8);
    chunk.iter().fold(0u8, |found, &t| {
        found | (t as u8 == cannon) as u8 | (t as u8 == coins) as u8
    }) != 0
}

/// For each column, where its entries start in a list sorted by column (plus the end).
fn column_starts(width: usize, xs: impl Iterator<Item = i32>) -> Vec<u32> {
    let mut starts = vec![0u32; width + 1];
    for x in xs {
        starts[x as usize + 1] += 1;
    }
    for i in 1..starts.len() {
        starts[i] += starts[i - 1];
    }
    starts
}

/// Tell the ground's inside corners ([`Tile::GroundCorner`]) from the rest, as the
/// original's "blockify" pass (`LevelGenerator.fixWalls`) does: a corner point of the grid
/// is inside the ground when the four cells around it are ground (cells beyond the map
/// repeat its edge cells), and a ground cell is an inside corner when exactly three of
/// its four corner points are.
///
/// The original runs that pass before it puts the princess tile on the exit, and the
/// generator's last zone often leaves ground there. So an empty exit cell in the last
/// column counts as ground when the cell left of it is ground, as it then mostly was: on 2472
/// levels recorded from the original this gives its passable cells on all but 24 (103
/// without the rule), which differ by a cell under the surface beside the exit, out of
/// reach: every one of their episodes ends as in the original.
fn mark_ground_corners(tiles: &mut [Tile], width: usize, height: usize, exit: (i32, i32)) {
    let (ex, ey) = exit;
    let exit_ground = (ex as usize == width - 1
        && ex > 0
        && (0..height as i32).contains(&ey)
        && tiles[ex as usize * height + ey as usize] == Tile::Empty
        && tiles[(ex as usize - 1) * height + ey as usize].is_ground())
    .then(|| ex as usize * height + ey as usize);
    if height < u64::BITS as usize {
        ground_corners_by_columns(tiles, width, height, exit_ground);
    } else {
        ground_corners_by_cells(tiles, width, height, exit_ground);
    }
}

/// The rule a column at a time, each column's cells as the bits of a number: a few
/// operations a column instead of a few a cell. For maps less than 64 rows high.
fn ground_corners_by_columns(
    tiles: &mut [Tile],
    width: usize,
    height: usize,
    exit_ground: Option<usize>,
) {
    // Start from plain ground everywhere (a loop the compiler turns into vector code).
    for t in tiles.iter_mut() {
        if *t == Tile::GroundCorner {
            *t = Tile::Ground;
        }
    }
    // Bit y: cell (x, y) is ground; then the same for the rule, with the bottom row
    // repeated in bit `height` for the row below the map.
    let column = |tiles: &[Tile], x: usize| {
        let cells = &tiles[x * height..(x + 1) * height];
        let ground = cells
            .iter()
            .rev()
            .fold(0u64, |bits, &t| bits << 1 | (t == Tile::Ground) as u64);
        let mut rule = ground;
        if let Some(i) = exit_ground.filter(|i| i / height == x) {
            rule |= 1 << (i % height);
        }
        (rule | (rule >> (height - 1) & 1) << height, ground)
    };
    // Bit y: corner point (x, y), between cell rows y − 1 and y (row −1 repeating row 0)
    // and the cell columns on either side, is inside the ground.
    let points = |left: u64, right: u64| {
        let pair = left & right;
        pair & (pair << 1 | pair & 1)
    };
    let (mut left, mut ground) = column(tiles, 0);
    let mut here = points(left, left);
    for x in 0..width {
        let next = column(tiles, (x + 1).min(width - 1));
        let there = points(left, next.0);
        // Corners of cell y: points y and y + 1 on either side; exactly three inside.
        let (a, b, c, d) = (here, there, here >> 1, there >> 1);
        let three = (a & b & c & !d) | (a & b & !c & d) | (a & !b & c & d) | (!a & b & c & d);
        let mut corners = three & ground;
        while corners != 0 {
            tiles[x * height + corners.trailing_zeros() as usize] = Tile::GroundCorner;
            corners &= corners - 1;
        }
        (left, ground) = next;
        here = there;
    }
}

/// The rule cell by cell, as the original states it: for maps of any height.
fn ground_corners_by_cells(
    tiles: &mut [Tile],
    width: usize,
    height: usize,
    exit_ground: Option<usize>,
) {
    let ground = |tiles: &[Tile], x: usize, y: usize| {
        let i = x.min(width - 1) * height + y.min(height - 1);
        (tiles[i].is_ground() || Some(i) == exit_ground) as u8
    };
    // Point (x, y), the top-left corner of cell (x, y), is inside the ground.
    let inside = |tiles: &[Tile], x: usize, y: usize| {
        let (l, t) = (x.saturating_sub(1), y.saturating_sub(1));
        ground(tiles, l, t) & ground(tiles, x, t) & ground(tiles, l, y) & ground(tiles, x, y)
    };
    let mut corners = Vec::new();
    for x in 0..width {
        for y in 0..height {
            if tiles[x * height + y].is_ground() {
                let n = inside(tiles, x, y)
                    + inside(tiles, x + 1, y)
                    + inside(tiles, x, y + 1)
                    + inside(tiles, x + 1, y + 1);
                corners.push((x * height + y, n == 3));
            }
        }
    }
    for (i, corner) in corners {
        tiles[i] = if corner {
            Tile::GroundCorner
        } else {
            Tile::Ground
        };
    }
}

impl Level {
    /// Assemble and check a level. `start` is the cell whose top-left corner is Mario's
    /// starting point (he falls from there); `exit` is the exit cell: Mario wins in any
    /// column from it rightwards, at its row or above. Spawns and coin counts are sorted.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        width: usize,
        height: usize,
        tiles: Vec<Tile>,
        mut block_coins: Vec<BlockCoins>,
        mut enemies: Vec<EnemySpawn>,
        start: (i32, i32),
        exit: (i32, i32),
        theme: Theme,
    ) -> Result<Level, LevelError> {
        if width == 0 || height == 0 {
            return Err(LevelError::Empty);
        }
        let want = width * height;
        if tiles.len() != want {
            return Err(LevelError::TileCount {
                width,
                height,
                got: tiles.len(),
                want,
            });
        }
        let inside = |what: &'static str, x: i32, y: i32| {
            if x < 0 || y < 0 || x as usize >= width || y as usize >= height {
                Err(LevelError::OutOfMap {
                    what,
                    x,
                    y,
                    width,
                    height,
                })
            } else {
                Ok(())
            }
        };
        let tile_at = |x: i32, y: i32| tiles[x as usize * height + y as usize];
        enemies.sort();
        for (i, e) in enemies.iter().enumerate() {
            inside(e.kind.name(), e.x, e.y)?;
            // Other creatures may wait inside any tile: the original's generator leaves
            // many in ground, blocks and pipes, and they start from there.
            let t = tile_at(e.x, e.y);
            if e.kind == EnemyKind::Flower && t != Tile::PipeTopLeft {
                return Err(LevelError::FlowerOffPipe {
                    x: e.x,
                    y: e.y,
                    tile: t,
                });
            }
            if i > 0 && enemies[i - 1].x == e.x && enemies[i - 1].y == e.y {
                return Err(LevelError::TwoCreatures { x: e.x, y: e.y });
            }
        }
        block_coins.sort();
        for b in &block_coins {
            inside("a coin count", b.x, b.y)?;
            let t = tile_at(b.x, b.y);
            if t != Tile::QuestionCoins {
                return Err(LevelError::CoinsNotInBlock {
                    x: b.x,
                    y: b.y,
                    tile: t,
                });
            }
            if b.coins < 2 {
                return Err(LevelError::CoinCount {
                    x: b.x,
                    y: b.y,
                    coins: b.coins,
                });
            }
        }
        let mut tiles = tiles;
        mark_ground_corners(&mut tiles, width, height, exit);
        // One pass over the map: a multi-coin block without a count is a one-coin block,
        // and cannon barrels are indexed for spawning. Few cells hold either, so the map
        // is scanned a chunk at a time and only chunks holding one are looked into.
        let mut cannons = Vec::new();
        let mut look_into = |start: usize, chunk: &mut [Tile]| {
            for (i, t) in (start..).zip(chunk) {
                let at = || ((i / height) as i32, (i % height) as i32);
                match *t {
                    Tile::CannonHead => cannons.push(at()),
                    Tile::QuestionCoins
                        if block_coins
                            .binary_search_by_key(&at(), |b| (b.x, b.y))
                            .is_err() =>
                    {
                        *t = Tile::QuestionCoin
                    }
                    _ => {}
                }
            }
        };
        let (chunks, rest) = tiles.as_chunks_mut::<SCAN_CHUNK>();
        for (c, chunk) in chunks.iter_mut().enumerate() {
            if holds_cannon_or_coins(chunk) {
                look_into(c * SCAN_CHUNK, chunk);
            }
        }
        look_into(want - rest.len(), rest);
        Ok(Level {
            enemy_columns: column_starts(width, enemies.iter().map(|e| e.x)),
            cannon_columns: column_starts(width, cannons.iter().map(|c| c.0)),
            cannons,
            width,
            height,
            tiles,
            block_coins,
            enemies,
            start,
            exit,
            theme,
        })
    }

    pub fn width(&self) -> usize {
        self.width
    }

    pub fn height(&self) -> usize {
        self.height
    }

    /// The tile at (x, y), with the original engine's edge rules: columns left of the map
    /// read as column 0 and right of it as the last column, rows above the map are empty,
    /// rows below it repeat the bottom row.
    #[inline(always)]
    pub fn tile(&self, x: i32, y: i32) -> Tile {
        read_index(x, y, self.width as i32, self.height as i32)
            .map_or(Tile::Empty, |i| self.tiles[i])
    }

    /// The tiles in column-major order.
    pub fn tiles(&self) -> &[Tile] {
        &self.tiles
    }

    pub fn block_coins(&self) -> &[BlockCoins] {
        &self.block_coins
    }

    /// Creature spawn points, sorted by column, then row.
    pub fn enemies(&self) -> &[EnemySpawn] {
        &self.enemies
    }

    /// The cell whose top-left corner is Mario's starting point.
    pub fn start(&self) -> (i32, i32) {
        self.start
    }

    pub fn exit(&self) -> (i32, i32) {
        self.exit
    }

    pub fn theme(&self) -> Theme {
        self.theme
    }

    /// The columns `x0..=x1` that lie in the map.
    pub(crate) fn columns_within(&self, x0: i32, x1: i32) -> Range<usize> {
        let last = self.width as i32 - 1;
        if x1 < 0 || x0 > last || x1 < x0 {
            return 0..0;
        }
        x0.max(0) as usize..x1.min(last) as usize + 1
    }

    /// The spawn points in columns `columns` (of the map), as a range of
    /// [`Level::enemies`]; they are sorted by column, then row.
    pub(crate) fn enemies_in(&self, columns: Range<usize>) -> Range<usize> {
        self.enemy_columns[columns.start] as usize..self.enemy_columns[columns.end] as usize
    }

    /// The cannon barrels in columns `columns` (of the map), as a range of
    /// [`Level::cannons`].
    pub(crate) fn cannons_in(&self, columns: Range<usize>) -> Range<usize> {
        self.cannon_columns[columns.start] as usize..self.cannon_columns[columns.end] as usize
    }

    /// The cannon barrels, sorted by column, then row.
    pub(crate) fn cannons(&self) -> &[(i32, i32)] {
        &self.cannons
    }

    /// How many coins the block at (x, y) yields (1 for anything but a multi-coin block).
    pub fn coins_in_block(&self, x: i32, y: i32) -> u8 {
        self.block_coins
            .binary_search_by_key(&(x, y), |b| (b.x, b.y))
            .map(|i| self.block_coins[i].coins)
            .unwrap_or(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(width: usize, height: usize) -> Vec<Tile> {
        let mut t = vec![Tile::Empty; width * height];
        for x in 0..width {
            t[x * height + height - 1] = Tile::Ground;
        }
        t
    }

    #[test]
    fn edges_follow_the_original_rules() {
        let mut tiles = flat(4, 3);
        tiles[3 * 3 + 1] = Tile::Brick;
        let l = Level::new(
            4,
            3,
            tiles,
            vec![],
            vec![],
            (0, 0),
            (3, 1),
            Theme::Overground,
        )
        .unwrap();
        assert_eq!(l.tile(-5, 2), Tile::Ground);
        assert_eq!(l.tile(0, -1), Tile::Empty);
        assert_eq!(l.tile(9, 1), Tile::Brick);
        assert_eq!(l.tile(1, 7), Tile::Ground);
    }

    #[test]
    fn creatures_may_wait_inside_tiles_but_flowers_need_a_pipe_top() {
        let level = |kind| {
            Level::new(
                2,
                2,
                flat(2, 2),
                vec![],
                vec![EnemySpawn { x: 0, y: 1, kind }],
                (0, 0),
                (1, 0),
                Theme::Overground,
            )
        };
        let goomba = level(EnemyKind::Goomba).unwrap();
        assert_eq!(goomba.enemies()[0].x, 0);
        assert_eq!(goomba.tile(0, 1), Tile::Ground, "the tile stays");
        assert!(matches!(
            level(EnemyKind::Flower),
            Err(LevelError::FlowerOffPipe { .. })
        ));
    }

    #[test]
    fn both_ways_of_finding_ground_corners_agree() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..200 {
            let (width, height) = (1 + (seed % 9) as usize, 1 + (seed / 9 % 7) as usize);
            let tiles: Vec<Tile> = (0..width * height)
                .map(|_| {
                    seed ^= seed << 13;
                    seed ^= seed >> 7;
                    seed ^= seed << 17;
                    [Tile::Ground, Tile::GroundCorner, Tile::Empty, Tile::Brick]
                        [(seed % 4) as usize]
                })
                .collect();
            let exit = Some((width - 1) * height + (seed as usize / 4 % height));
            let (mut a, mut b) = (tiles.clone(), tiles);
            ground_corners_by_columns(&mut a, width, height, exit);
            ground_corners_by_cells(&mut b, width, height, exit);
            assert_eq!(a, b, "{width}x{height}");
        }
    }

    #[test]
    fn an_inside_corner_of_the_ground_is_passable() {
        // A step up: the ground cell at the foot of the wall, diagonal to the open cell
        // in front of the wall, is an inside corner.
        let (w, h) = (4, 4);
        let mut tiles = vec![Tile::Empty; w * h];
        for x in 0..w {
            for y in 2..h {
                tiles[x * h + y] = Tile::Ground;
            }
        }
        for x in 2..w {
            tiles[x * h + 1] = Tile::Ground;
        }
        let l = Level::new(
            w,
            h,
            tiles,
            vec![],
            vec![],
            (0, 0),
            (0, 1),
            Theme::Overground,
        )
        .unwrap();
        assert_eq!(l.tile(2, 2), Tile::GroundCorner);
        assert!(!l.tile(2, 2).blocks(1.0));
        assert_eq!(l.tile(1, 2), Tile::Ground);
        assert_eq!(l.tile(2, 1), Tile::Ground);
    }

    #[test]
    fn a_multi_coin_block_without_a_count_holds_one_coin() {
        let mut tiles = flat(2, 3);
        tiles[1] = Tile::QuestionCoins;
        let l = Level::new(
            2,
            3,
            tiles,
            vec![],
            vec![],
            (0, 0),
            (1, 1),
            Theme::Overground,
        )
        .unwrap();
        assert_eq!(l.tile(0, 1), Tile::QuestionCoin);
        assert_eq!(l.coins_in_block(0, 1), 1);
    }
}
