//! The level text format of the Mario AI Framework (2019), read into a [`Level`] and printed
//! back out.
//!
//! # Map
//!
//! One character per 16 px cell, one line per row, top row first. Legend:
//!
//! | chars | meaning |
//! | --- | --- |
//! | `-` | empty |
//! | `X` `#` | ground, pyramid block |
//! | `%` `\|` | jump-through platform, its background |
//! | `B` `b` `*` | cannon head, cannon neck; `*` by stacking: head atop its run, neck below |
//! | `?` `@` | "?" block with a power-up |
//! | `Q` `!` | "?" block with a coin (several with a `;coins` line) |
//! | `1` `2` | hidden 1-up block, hidden coin block |
//! | `D` | used block |
//! | `S` `C` `U` `L` | brick: plain, with a coin, with a mushroom, with a 1-up |
//! | `o` | coin |
//! | `<` `>` `[` `]` | pipe top-left, top-right, body-left, body-right |
//! | `t` `T` | pipe, pipe with a piranha flower (see below) |
//! | `M` `F` | Mario's start, the exit |
//! | `g` `E`, `G` | goomba, winged goomba |
//! | `k` `K`, `r` `R` | green koopa (winged), red koopa (winged) |
//! | `y` `Y` | spiky (winged) |
//! | `w` | wave goomba (this project's addition) |
//!
//! `M`, `F` and creature letters stand on empty cells (see `;creature` for a creature inside a tile). A `t`/`T` is a pipe part, found as the framework
//! does: the top-left half, moved to the right half when the cell to its left is a `t`/`T`
//! that is a left half (so `tttt` is two pipes), and to the body when the cell above is a
//! `t`/`T`. A `T` that comes out as a top-left half holds a flower; other `T`s are plain pipe.
//! Unlike the framework, a pipe one cell wide is not special: it is a column of left halves,
//! with a flower on a `T` top.
//!
//! Rows shorter than the longest are padded with `-`. A blank line before the last row is a
//! row of empty cells (leading blank lines too); blank lines after it are not rows. `\r\n`
//! line ends and a leading UTF-8 byte-order mark are accepted. Anything else outside the
//! legend, a tab or a control character among them, is an error.
//!
//! # Start and exit
//!
//! With `M` at column x, row y the level starts at (x, y): Mario's starting point is that
//! cell's top-left corner, (16x, 16y) px. With `F` at (x, y), Mario wins in any column from x
//! rightwards at row y or above. Where several `M`s (or `F`s) appear the last one in reading
//! order counts, as in the framework.
//!
//! Without `M` the start is in column 0 at its first floor: scanning up from the bottom row,
//! past the cells Mario cannot stand on, then past the ones he can, the first cell he cannot
//! stand on. Without `F` the exit is the last column's first floor. "Can stand on" means the
//! tile stops a body falling onto it: the framework's solid list (`X # @ ! B C Q < > [ ] ? S U
//! D % t T`) plus the cannon parts `b` `*` and the 1-up brick `L`, which it forgets. A column
//! with no floor (no such tile, or one whose solid run reaches the top) starts Mario in row
//! −1, above the map, as the framework does (he falls in); the exit falls back to the bottom
//! row, so reaching that column at any height wins.
//!
//! # Annotations
//!
//! This project's extension, so that generated levels print and read back unchanged. After
//! the map rows come lines starting with `;`: the first `;` line ends the map, and after it
//! only `;` lines and blank lines may follow. Words are separated by spaces; numbers are
//! decimal, columns and rows count from 0 at the top-left cell.
//!
//! - `;theme overground|underground|castle`: the level's look (default overground).
//! - `;coins X Y N`: the `Q` (or `!`) block at column X, row Y yields N coins, 2 to 255.
//! - `;creature X Y C`: a creature of letter `C` (`g E G k K r R y Y w`) waits in the cell at
//!   column X, row Y, which keeps the tile its map character says. The original's generator
//!   leaves many creatures inside tiles (ground, blocks, pipes, a hill's background), and
//!   they start from there; a letter in the map cannot say that.
//!
//! # Printing
//!
//! [`print()`] writes the canonical form: `<>[]` for pipes with `T` on a pipe top holding a
//! flower, `B`/`b` for cannons, `?`, `Q`, `g`, never the aliases `@ ! E * t`; `M` and `F` only
//! where the start or exit differ from what the parser infers from the printed map (where an
//! inside corner of the ground is the `X` it prints as, solid); `;theme` unless overground,
//! then one `;coins` line per multi-coin block, then one `;creature` line per creature in a
//! cell that holds a tile (creatures in empty cells are letters in the map), each sorted by
//! column, then row; `\n` line ends.
//!
//! `parse(print(level)) == level` holds for every level [`parse()`] returns, and for any level
//! except in these cases:
//! - its start differs from the inferred one and its cell is outside the map, holds a tile or
//!   a creature: no `M` can be printed, so the start reads back as the inferred one;
//! - the same for the exit, or the exit cell is the start cell that got the `M`;
//! - a pipe top with a flower sits right of or below another one: `TT` reads back as a
//!   top-left and a top-right half.

use std::path::Path;

use super::level::{BlockCoins, EnemyKind, EnemySpawn, Level, Theme};
use super::tile::Tile;

/// Why a text does not make a level. `line` and `column` are 1-based (column counts
/// characters); both are 0 when the file could not be read. Displays as
/// `ORIGIN:LINE:COLUMN: message`, or `ORIGIN: message` when the line is 0.
#[derive(Debug, thiserror::Error)]
#[error("{}{message}", place(origin, *line, *column))]
pub struct LevelTextError {
    /// The file name, or whatever the caller named the text after.
    pub origin: String,
    pub line: usize,
    pub column: usize,
    pub message: String,
}

fn place(origin: &str, line: usize, column: usize) -> String {
    if line == 0 {
        format!("{origin}: ")
    } else {
        format!("{origin}:{line}:{column}: ")
    }
}

/// Read a level from the text format; `origin` names it in error messages.
pub fn parse(bytes: &[u8], origin: &str) -> Result<Level, LevelTextError> {
    parse_text(bytes).map_err(|f| LevelTextError {
        origin: origin.to_owned(),
        line: f.line,
        column: f.column,
        message: f.message,
    })
}

/// Read a level file; an unreadable file is an error naming it.
pub fn parse_file(path: &Path) -> Result<Level, LevelTextError> {
    parse(&read_file(path)?, &path.display().to_string())
}

/// The bytes of a level file, or an error naming it.
pub fn read_file(path: &Path) -> Result<Vec<u8>, LevelTextError> {
    std::fs::read(path).map_err(|e| LevelTextError {
        origin: path.display().to_string(),
        line: 0,
        column: 0,
        message: format!("cannot read the file: {e}"),
    })
}

/// The canonical text of a level (see the module doc for what it cannot express).
pub fn print(level: &Level) -> String {
    let (width, height) = (level.width(), level.height());
    let tiles = level.tiles();
    let mut grid: Vec<u8> = (0..height)
        .flat_map(|y| (0..width).map(move |x| tiles[x * height + y].symbol() as u8))
        .collect();
    // A flower's symbol is `T`, which also stands for the pipe top it sits on; any other
    // creature is a letter only where no tile shares its cell.
    let mut in_tiles = Vec::new();
    for e in level.enemies() {
        let tile = tiles[e.x as usize * height + e.y as usize];
        if e.kind == EnemyKind::Flower || tile == Tile::Empty {
            grid[e.y as usize * width + e.x as usize] = e.kind.symbol() as u8;
        } else {
            in_tiles.push(e);
        }
    }
    let mut mark = |(x, y): (i32, i32), inferred: (i32, i32), symbol: u8| {
        let inside = x >= 0 && y >= 0 && (x as usize) < width && (y as usize) < height;
        if (x, y) != inferred && inside && grid[y as usize * width + x as usize] == b'-' {
            grid[y as usize * width + x as usize] = symbol;
        }
    };
    mark(level.start(), default_start(tiles, height), b'M');
    mark(level.exit(), default_exit(tiles, width, height), b'F');

    let mut out = String::with_capacity((width + 1) * height + 32);
    for row in grid.chunks(width) {
        out.extend(row.iter().map(|&b| char::from(b)));
        out.push('\n');
    }
    if level.theme() != Theme::Overground {
        out.push_str(&format!(";theme {}\n", level.theme().name()));
    }
    for b in level.block_coins() {
        out.push_str(&format!(";coins {} {} {}\n", b.x, b.y, b.coins));
    }
    for e in in_tiles {
        out.push_str(&format!(";creature {} {} {}\n", e.x, e.y, e.kind.symbol()));
    }
    out
}

/// An error before the origin is attached.
struct Fault {
    line: usize,
    column: usize,
    message: String,
}

fn fault(line: usize, column: usize, message: impl Into<String>) -> Fault {
    Fault {
        line,
        column,
        message: message.into(),
    }
}

/// What a map character stands for before its neighbours are looked at.
#[derive(Copy, Clone, PartialEq)]
enum Glyph {
    Plain(Tile),
    Creature(EnemyKind),
    /// `*`: head or neck by stacking.
    Cannon,
    /// `t` or `T`: a pipe part by its neighbours.
    Pipe {
        flower: bool,
    },
    Start,
    Exit,
}

fn glyph(c: char) -> Option<Glyph> {
    use Glyph::*;
    Some(match c {
        '-' => Plain(Tile::Empty),
        'X' => Plain(Tile::Ground),
        '#' => Plain(Tile::Block),
        '%' => Plain(Tile::Platform),
        '|' => Plain(Tile::PlatformBack),
        'B' => Plain(Tile::CannonHead),
        'b' => Plain(Tile::CannonNeck),
        '?' | '@' => Plain(Tile::QuestionPowerUp),
        'Q' | '!' => Plain(Tile::QuestionCoin),
        '1' => Plain(Tile::HiddenOneUp),
        '2' => Plain(Tile::HiddenCoin),
        'D' => Plain(Tile::Used),
        'S' => Plain(Tile::Brick),
        'C' => Plain(Tile::BrickCoin),
        'U' => Plain(Tile::BrickPowerUp),
        'L' => Plain(Tile::BrickOneUp),
        'o' => Plain(Tile::Coin),
        '<' => Plain(Tile::PipeTopLeft),
        '>' => Plain(Tile::PipeTopRight),
        '[' => Plain(Tile::PipeLeft),
        ']' => Plain(Tile::PipeRight),
        '*' => Cannon,
        't' => Pipe { flower: false },
        'T' => Pipe { flower: true },
        'M' => Start,
        'F' => Exit,
        'g' | 'E' => Creature(EnemyKind::Goomba),
        'G' => Creature(EnemyKind::GoombaWinged),
        'k' => Creature(EnemyKind::GreenKoopa),
        'K' => Creature(EnemyKind::GreenKoopaWinged),
        'r' => Creature(EnemyKind::RedKoopa),
        'R' => Creature(EnemyKind::RedKoopaWinged),
        'y' => Creature(EnemyKind::Spiky),
        'Y' => Creature(EnemyKind::SpikyWinged),
        'w' => Creature(EnemyKind::WaveGoomba),
        _ => return None,
    })
}

/// How a character outside the legend is named in a message.
fn describe(c: char) -> String {
    match c {
        ' ' => "a space".to_owned(),
        '\t' => "a tab".to_owned(),
        _ if c.is_ascii_control() => format!("control character 0x{:02X}", c as u32),
        _ if c.is_control() => format!("control character U+{:04X}", c as u32),
        _ if c.is_ascii() => format!("'{c}'"),
        _ => format!("'{c}' (U+{:04X})", c as u32),
    }
}

fn parse_text(bytes: &[u8]) -> Result<Level, Fault> {
    let text = decode(bytes)?;
    let mut rows: Vec<Vec<Glyph>> = Vec::new();
    let mut notes: Vec<(usize, &str)> = Vec::new();
    for (i, line) in text.split('\n').enumerate() {
        let line = line.strip_suffix('\r').unwrap_or(line);
        if line.starts_with(';') {
            notes.push((i + 1, line));
        } else if notes.is_empty() {
            rows.push(row(line, i + 1)?);
        } else if !line.is_empty() {
            return Err(fault(i + 1, 1, "a map row after the `;` lines"));
        }
    }
    // Row y is on line y + 1; trailing blank lines (a final newline makes one) are not rows.
    while rows.last().is_some_and(Vec::is_empty) {
        rows.pop();
    }
    if rows.is_empty() {
        return Err(fault(1, 1, "empty level"));
    }
    let mut map = Map::resolve(&rows);
    let (theme, block_coins) = annotations(&notes, &mut map)?;
    let start = map
        .start
        .unwrap_or_else(|| default_start(&map.tiles, map.height));
    let exit = map
        .exit
        .unwrap_or_else(|| default_exit(&map.tiles, map.width, map.height));
    // Cannot fail: the map puts flowers on pipe tops and one creature in a cell, and the
    // annotations are checked above. An error still beats a panic.
    Level::new(
        map.width,
        map.height,
        map.tiles,
        block_coins,
        map.enemies,
        start,
        exit,
        theme,
    )
    .map_err(|e| fault(1, 1, e.to_string()))
}

/// The text of the bytes, or where they stop being UTF-8.
fn decode(bytes: &[u8]) -> Result<&str, Fault> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    std::str::from_utf8(bytes).map_err(|e| {
        let good = String::from_utf8_lossy(&bytes[..e.valid_up_to()]);
        let line = good.matches('\n').count() + 1;
        let column = good.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        let byte = bytes[e.valid_up_to()];
        fault(
            line,
            column,
            format!("not a text file: byte 0x{byte:02X} is not UTF-8"),
        )
    })
}

fn row(line: &str, number: usize) -> Result<Vec<Glyph>, Fault> {
    line.chars()
        .enumerate()
        .map(|(i, c)| {
            glyph(c).ok_or_else(|| {
                fault(
                    number,
                    i + 1,
                    format!("{} is not in the legend", describe(c)),
                )
            })
        })
        .collect()
}

/// The map with every cell resolved.
struct Map {
    width: usize,
    height: usize,
    /// Column-major, as `Level` keeps them.
    tiles: Vec<Tile>,
    enemies: Vec<EnemySpawn>,
    start: Option<(i32, i32)>,
    exit: Option<(i32, i32)>,
}

impl Map {
    fn resolve(rows: &[Vec<Glyph>]) -> Map {
        let height = rows.len();
        let width = rows.iter().map(Vec::len).max().unwrap_or(0);
        let at = |x: usize, y: usize| rows[y].get(x).copied();
        let mut map = Map {
            width,
            height,
            tiles: vec![Tile::Empty; width * height],
            enemies: Vec::new(),
            start: None,
            exit: None,
        };
        // Row by row, left to right: a pipe cell looks at its resolved left neighbour.
        for (y, line) in rows.iter().enumerate() {
            for (x, &g) in line.iter().enumerate() {
                let cell = (x as i32, y as i32);
                let above = |g: Glyph| y > 0 && at(x, y - 1) == Some(g);
                let tile = match g {
                    Glyph::Plain(t) => t,
                    Glyph::Cannon if above(Glyph::Cannon) => Tile::CannonNeck,
                    Glyph::Cannon => Tile::CannonHead,
                    Glyph::Pipe { flower } => {
                        let is_pipe = |g: Option<Glyph>| matches!(g, Some(Glyph::Pipe { .. }));
                        let right = x > 0
                            && is_pipe(at(x - 1, y))
                            && matches!(
                                map.tiles[(x - 1) * height + y],
                                Tile::PipeTopLeft | Tile::PipeLeft
                            );
                        let body = y > 0 && is_pipe(at(x, y - 1));
                        let part = match (right, body) {
                            (false, false) => Tile::PipeTopLeft,
                            (true, false) => Tile::PipeTopRight,
                            (false, true) => Tile::PipeLeft,
                            (true, true) => Tile::PipeRight,
                        };
                        if flower && part == Tile::PipeTopLeft {
                            map.spawn(cell, EnemyKind::Flower);
                        }
                        part
                    }
                    Glyph::Creature(kind) => {
                        map.spawn(cell, kind);
                        Tile::Empty
                    }
                    Glyph::Start => {
                        map.start = Some(cell);
                        Tile::Empty
                    }
                    Glyph::Exit => {
                        map.exit = Some(cell);
                        Tile::Empty
                    }
                };
                map.tiles[x * height + y] = tile;
            }
        }
        map
    }

    fn spawn(&mut self, (x, y): (i32, i32), kind: EnemyKind) {
        self.enemies.push(EnemySpawn { x, y, kind });
    }
}

/// Whether Mario can stand on a tile as the text reads it: it stops a body moving down.
/// An inside corner of the ground stops nothing in play, but it prints as `X` and the
/// parser infers the start and exit before corners are told apart, so it counts: the
/// printer then agrees with the parser (and with the original's texts) on where no `F` is
/// needed.
fn floor_tile(t: Tile) -> bool {
    t.blocks(1.0) || t.is_ground()
}

/// The framework's "first floor" of one column (top to bottom), if it has one.
fn first_floor(column: &[Tile]) -> Option<usize> {
    let lowest = column.iter().rposition(|&t| floor_tile(t))?;
    column[..lowest].iter().rposition(|&t| !floor_tile(t))
}

/// The start when there is no `M`; `tiles` column-major.
fn default_start(tiles: &[Tile], height: usize) -> (i32, i32) {
    (0, first_floor(&tiles[..height]).map_or(-1, |y| y as i32))
}

/// The exit when there is no `F`; `tiles` column-major.
fn default_exit(tiles: &[Tile], width: usize, height: usize) -> (i32, i32) {
    let last = &tiles[(width - 1) * height..];
    let row = first_floor(last).unwrap_or(height - 1);
    (width as i32 - 1, row as i32)
}

/// Reads the `;` lines; a `;coins` line turns its `Q` block into a multi-coin block.
fn annotations(notes: &[(usize, &str)], map: &mut Map) -> Result<(Theme, Vec<BlockCoins>), Fault> {
    let mut theme: Option<(usize, Theme)> = None;
    // With the line each count came from, to point back at it.
    let mut coins: Vec<(usize, BlockCoins)> = Vec::new();
    for &(number, line) in notes {
        if let Some((i, c)) = line.chars().enumerate().find(|(_, c)| c.is_control()) {
            return Err(fault(
                number,
                i + 1,
                format!("{} in an annotation", describe(c)),
            ));
        }
        let mut words = Words::new(number, line);
        let (column, key) = words.next("`theme`, `coins` or `creature` after `;`")?;
        match key {
            "theme" => {
                let (column, name) = words.next("a theme: overground, underground or castle")?;
                let Some(t) = [Theme::Overground, Theme::Underground, Theme::Castle]
                    .into_iter()
                    .find(|t| t.name() == name)
                else {
                    let message = format!(
                        "unknown theme `{name}`; expected overground, underground or castle"
                    );
                    return Err(fault(number, column, message));
                };
                if let Some((first, _)) = theme {
                    let message = format!("a second `;theme` (the first is on line {first})");
                    return Err(fault(number, column, message));
                }
                theme = Some((number, t));
            }
            "coins" => {
                let (xc, x, y) = words.cell(map)?;
                let (nc, nw, n) = words.number("the number of coins")?;
                let tile = &mut map.tiles[x as usize * map.height + y as usize];
                // An earlier `;coins` line made it a multi-coin block.
                if *tile == Tile::QuestionCoins {
                    let first = coins.iter().find(|(_, b)| (b.x, b.y) == (x, y));
                    let first = first.map_or(0, |(line, _)| *line);
                    let message = format!(
                        "a second coin count for this block (the first is on line {first})"
                    );
                    return Err(fault(number, xc, message));
                }
                if *tile != Tile::QuestionCoin {
                    let message = format!("the cell at column {x}, row {y} is not a `Q` block");
                    return Err(fault(number, xc, message));
                }
                let Ok(coins_in_block @ 2..=255) = u8::try_from(n) else {
                    let message = format!("a block holds 2 to 255 coins, not {nw}");
                    return Err(fault(number, nc, message));
                };
                *tile = Tile::QuestionCoins;
                let block = BlockCoins {
                    x,
                    y,
                    coins: coins_in_block,
                };
                coins.push((number, block));
            }
            "creature" => {
                let (xc, x, y) = words.cell(map)?;
                let (kc, letter) = words.next("a creature's letter (g E G k K r R y Y w)")?;
                let kind = match letter.parse::<char>().ok().and_then(glyph) {
                    Some(Glyph::Creature(kind)) => kind,
                    _ => {
                        let message = format!(
                            "`{letter}` is not a creature's letter; expected one of g E G k K r R y Y w"
                        );
                        return Err(fault(number, kc, message));
                    }
                };
                if map.enemies.iter().any(|e| (e.x, e.y) == (x, y)) {
                    let message = format!("a second creature in the cell at column {x}, row {y}");
                    return Err(fault(number, xc, message));
                }
                map.spawn((x, y), kind);
            }
            _ => {
                let message = format!(
                    "unknown annotation `;{key}`; expected `;theme`, `;coins` or `;creature`"
                );
                return Err(fault(number, column, message));
            }
        }
        words.end()?;
    }
    let theme = theme.map_or(Theme::Overground, |(_, t)| t);
    Ok((theme, coins.into_iter().map(|(_, b)| b).collect()))
}

/// The space-separated words of a `;` line after the `;`, each with its 1-based column.
struct Words<'a> {
    line: usize,
    /// The column just past the line, where a missing word is reported.
    end: usize,
    rest: std::str::Split<'a, char>,
    column: usize,
}

impl<'a> Words<'a> {
    fn new(line: usize, text: &'a str) -> Words<'a> {
        Words {
            line,
            end: text.chars().count() + 1,
            rest: text[1..].split(' '),
            column: 2,
        }
    }

    fn try_next(&mut self) -> Option<(usize, &'a str)> {
        loop {
            let word = self.rest.next()?;
            let at = self.column;
            self.column += word.chars().count() + 1;
            if !word.is_empty() {
                return Some((at, word));
            }
        }
    }

    fn next(&mut self, what: &str) -> Result<(usize, &'a str), Fault> {
        self.try_next()
            .ok_or_else(|| fault(self.line, self.end, format!("expected {what}")))
    }

    /// A decimal number, with its column and word. One too large to hold reads as
    /// `usize::MAX`, which every range check rejects.
    fn number(&mut self, what: &str) -> Result<(usize, &'a str, usize), Fault> {
        let (column, word) = self.next(what)?;
        if !word.bytes().all(|b| b.is_ascii_digit()) {
            let message = format!("expected a whole number, found `{word}`");
            return Err(fault(self.line, column, message));
        }
        Ok((column, word, word.parse().unwrap_or(usize::MAX)))
    }

    /// A column and a row of the map; returns the column's position and the cell.
    fn cell(&mut self, map: &Map) -> Result<(usize, i32, i32), Fault> {
        let (xc, xw, x) = self.number("a column")?;
        let (yc, yw, y) = self.number("a row")?;
        if x >= map.width {
            let message = format!(
                "column {xw} is outside the map (columns 0 to {})",
                map.width - 1
            );
            return Err(fault(self.line, xc, message));
        }
        if y >= map.height {
            let message = format!("row {yw} is outside the map (rows 0 to {})", map.height - 1);
            return Err(fault(self.line, yc, message));
        }
        Ok((xc, x as i32, y as i32))
    }

    fn end(mut self) -> Result<(), Fault> {
        match self.try_next() {
            Some((column, extra)) => Err(fault(
                self.line,
                column,
                format!("unexpected `{extra}` at the end"),
            )),
            None => Ok(()),
        }
    }
}
