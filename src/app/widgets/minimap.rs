//! A level drawn small for previews: one column per tile (or per share of the tiles
//! when it is wider than the area), two tile rows per terminal row.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Color;
use ratatui::widgets::Widget;

use crate::app::theme::{colors, palette};
use crate::engine::{Level, Tile};

pub struct Minimap<'a>(pub &'a Level);

impl Minimap<'_> {
    /// Terminal rows the map needs.
    pub fn rows(level: &Level) -> u16 {
        level.height().div_ceil(2) as u16
    }
}

impl Widget for Minimap<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let level = self.0;
        if area.is_empty() {
            return;
        }
        // Every column of the area, each over its share of the tiles (one or two), so
        // that a wide area is filled rather than a fixed half of the tiles drawn.
        let columns = level.width().min(area.width as usize);
        let rows = Minimap::rows(level).min(area.height);
        // Bottom-align: the ground is what matters when the map is cut.
        let skip = level.height() as i32 - 2 * rows as i32;
        for c in 0..columns {
            let tx = (c * level.width() / columns) as i32;
            let step = ((c + 1) * level.width() / columns - tx as usize).max(1);
            for r in 0..rows {
                let ty = skip + 2 * r as i32;
                let top = color_at(level, tx, step, ty);
                let bottom = color_at(level, tx, step, ty + 1);
                buf[(area.x + c as u16, area.y + r)]
                    .set_char('▀')
                    .set_fg(top)
                    .set_bg(bottom);
            }
        }
    }
}

/// The colour of the tiles `tx..tx + step` in row `ty`: the most telling one wins.
fn color_at(level: &Level, tx: i32, step: usize, ty: i32) -> Color {
    let pal = palette(level.theme());
    if ty < 0 {
        return pal.sky;
    }
    let marks = |x: i32| {
        if (x, ty) == level.start() {
            Some(colors::MARIO_RED)
        } else if x == level.exit().0 && ty <= level.exit().1 && ty >= level.exit().1 - 3 {
            Some(colors::POLE)
        } else {
            level
                .enemies()
                .iter()
                .any(|e| e.x == x && e.y == ty)
                .then_some(colors::GOOMBA_FEET)
        }
    };
    let mut best = (0, pal.sky);
    for x in tx..(tx + step as i32).min(level.width() as i32) {
        let (rank, color) = match marks(x) {
            Some(c) => (5, c),
            None => match level.tile(x, ty) {
                Tile::Empty | Tile::HiddenCoin | Tile::HiddenOneUp => (0, pal.sky),
                Tile::Coin => (1, colors::COIN),
                Tile::Ground | Tile::GroundCorner => (2, pal.ground),
                Tile::Block | Tile::Used => (2, pal.block),
                Tile::Platform | Tile::PlatformBack => (2, colors::PLATFORM),
                Tile::CannonHead | Tile::CannonNeck => (3, colors::CANNON),
                t if t.is_pipe() => (3, colors::PIPE),
                t if t.is_question() => (4, colors::QUESTION),
                _ => (3, pal.brick),
            },
        };
        if rank > best.0 {
            best = (rank, color);
        }
    }
    best.1
}
