//! The world drawn in character cells, at the largest whole scale at which the level's
//! height fits (or one the player fixes). Every cell is split into two "pixels" with
//! `▀` (upper pixel in the foreground colour, lower in the background).
//!
//! At 1× a 16 px tile is two columns wide and one row tall, a pixel is 8 px, and tiles
//! are drawn with block characters (this file). At scale s a tile is 2s columns by s
//! rows and a pixel 8/s px, and everything is drawn as pixel art (`world_pixels.rs`).

use ratatui::buffer::{Buffer, Cell};
use ratatui::layout::Rect;
use ratatui::style::Color;
use ratatui::widgets::Widget;

use super::world_pixels;
use crate::app::theme::{Palette, colors, palette};
use crate::engine::{CELL, EnemyKind, Sprite, SpriteKind, Status, Tile, World};

/// Pixels of the world per terminal column, and per half a terminal row, at 1×.
pub const PIXEL: i32 = 8;
/// The largest scale the player can fix; the one that fits may be larger.
pub const MAX_FIXED_SCALE: u16 = 4;
/// The largest scale chosen to fit.
pub const MAX_SCALE: u16 = 8;
/// Tiles that stay in view across at any chosen scale (the original shows 20), so that
/// what lies ahead of Mario is seen.
pub const MIN_TILES_ACROSS: u16 = 16;

/// How large the world is drawn: the largest scale that fits, or a fixed one.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum Zoom {
    #[default]
    Fit,
    Fixed(u16),
}

impl Zoom {
    /// The next choice: fit, 1×, 2× … up to [`MAX_FIXED_SCALE`], then fit again.
    pub fn next(self) -> Zoom {
        match self {
            Zoom::Fit => Zoom::Fixed(1),
            Zoom::Fixed(s) if s < MAX_FIXED_SCALE => Zoom::Fixed(s + 1),
            Zoom::Fixed(_) => Zoom::Fit,
        }
    }

    /// E.g. `fit` or `2×`.
    pub fn label(self) -> String {
        match self {
            Zoom::Fit => "fit".into(),
            Zoom::Fixed(s) => format!("{s}×"),
        }
    }

    /// The scale for a level `level_rows` tiles tall in `width`×`height` cells.
    pub fn scale(self, level_rows: usize, width: u16, height: u16) -> u16 {
        match self {
            Zoom::Fit => fitting_scale(level_rows, width, height),
            Zoom::Fixed(s) => s,
        }
    }
}

/// The largest scale at which a level `level_rows` tiles tall fits in `height` rows
/// with [`MIN_TILES_ACROSS`] tiles across `width` columns; 1× if none does.
pub fn fitting_scale(level_rows: usize, width: u16, height: u16) -> u16 {
    let by_height = height as usize / level_rows.max(1);
    let by_width = width as usize / (2 * MIN_TILES_ACROSS as usize);
    by_height.min(by_width).clamp(1, MAX_SCALE as usize) as u16
}

/// The world around Mario, fitted to the area it is drawn in.
pub struct WorldView<'a> {
    pub world: &'a World,
    pub zoom: Zoom,
}

/// Which part of the world is in view, at a scale: the left edge in columns (8/scale
/// px each) and the top in rows (16/scale px each; negative above the map).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Camera {
    pub col0: i32,
    pub row0: i32,
    pub scale: i32,
}

impl Camera {
    /// Follow Mario as the original does (its camera keeps him 160 px into a 320 px
    /// window), widened or narrowed to `width` columns around the same centre and held
    /// inside the level, at every scale. A level shorter than the view sits on the
    /// bottom; a taller one scrolls to keep Mario in view.
    pub fn follow(world: &World, width: u16, height: u16, scale: u16) -> Camera {
        let level = world.level();
        let scale = scale.max(1) as i32;
        let column_px = PIXEL as f32 / scale as f32;
        let view_px = width as f32 * column_px;
        let level_px = (level.width() as i32 * CELL) as f32;
        let centre = world.camera_x() + 160.0;
        let left = (centre - view_px / 2.0).min(level_px - view_px).max(0.0);
        let (rows, level_rows) = (height as i32, level.height() as i32 * scale);
        let row0 = if rows >= level_rows {
            level_rows - rows
        } else {
            let mario_row = (world.mario().y * scale as f32 / CELL as f32) as i32;
            (mario_row - rows * 2 / 3).clamp(0, level_rows - rows)
        };
        Camera {
            col0: (left / column_px).floor() as i32,
            row0,
            scale,
        }
    }
}

impl Widget for WorldView<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        if area.is_empty() {
            return;
        }
        let world = self.world;
        let scale = self
            .zoom
            .scale(world.level().height(), area.width, area.height);
        let cam = Camera::follow(world, area.width, area.height, scale);
        let pal = palette(world.level().theme());
        if scale > 1 {
            world_pixels::render(world, cam, &pal, area, buf);
            return;
        }
        for r in 0..area.height {
            let ty = cam.row0 + r as i32;
            for c in 0..area.width {
                let col = cam.col0 + c as i32;
                let (ch, fg, bg) = tile_look(world, col.div_euclid(2), ty, col % 2 == 1, &pal);
                buf[(area.x + c, area.y + r)]
                    .set_char(ch)
                    .set_fg(fg)
                    .set_bg(bg);
            }
        }
        let mut canvas = Canvas {
            buf,
            area,
            cam,
            world,
        };
        canvas.exit_pole(&pal);
        canvas.bumps(&pal);
        for s in world.sprites() {
            canvas.sprite(s);
        }
        canvas.mario();
    }
}

/// Positions in the world (pixels; x, feet y) marked with dots over a world already
/// drawn by [`WorldView`] with the same world, zoom and area: the expert's planned path.
pub struct PathView<'a> {
    pub world: &'a World,
    pub zoom: Zoom,
    pub path: &'a [(f32, f32)],
}

impl Widget for PathView<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        if area.is_empty() {
            return;
        }
        let scale = self
            .zoom
            .scale(self.world.level().height(), area.width, area.height);
        let cam = Camera::follow(self.world, area.width, area.height, scale);
        let s = cam.scale as f32;
        for &(x, y) in self.path {
            // A column is 8/s px and a row 16/s px; the dot sits just above the feet.
            let col = (x * s / PIXEL as f32).floor() as i32 - cam.col0;
            let row = ((y - 1.0) * s / CELL as f32).floor() as i32 - cam.row0;
            if col < 0 || row < 0 || col >= area.width as i32 || row >= area.height as i32 {
                continue;
            }
            buf[(area.x + col as u16, area.y + row as u16)]
                .set_char('•')
                .set_fg(colors::PLAN);
        }
    }
}

/// The character and colours of one half (left or right column) of a tile.
fn tile_look(world: &World, tx: i32, ty: i32, right: bool, pal: &Palette) -> (char, Color, Color) {
    let level = world.level();
    if tx < 0 || tx >= level.width() as i32 {
        return (' ', pal.void, pal.void);
    }
    let sky = pal.sky;
    let side = |left_char, right_char| if right { right_char } else { left_char };
    match world.tile_at(tx, ty) {
        Tile::Empty | Tile::HiddenCoin | Tile::HiddenOneUp => (' ', sky, sky),
        Tile::Ground | Tile::GroundCorner => ground_look(world, tx, ty, right, pal),
        Tile::Block => (side('▛', '▜'), pal.block_light, pal.block),
        Tile::Platform => ('▀', colors::PLATFORM, sky),
        Tile::PlatformBack => (side('▐', '▌'), colors::PLATFORM_BACK, sky),
        Tile::CannonHead => (side('▐', '█'), colors::CANNON_LIGHT, colors::CANNON),
        Tile::CannonNeck => (side('▐', '▌'), colors::CANNON, colors::CANNON_NECK),
        Tile::QuestionPowerUp | Tile::QuestionCoin | Tile::QuestionCoins => {
            if right {
                ('▐', colors::QUESTION_SHADE, colors::QUESTION)
            } else {
                ('?', colors::QUESTION_MARK, colors::QUESTION)
            }
        }
        Tile::Used => (side(' ', '▐'), colors::USED_SHADE, colors::USED),
        Tile::Brick | Tile::BrickCoin | Tile::BrickPowerUp | Tile::BrickOneUp => {
            if right {
                ('▄', pal.brick_light, pal.brick)
            } else {
                ('▀', pal.brick_light, pal.brick)
            }
        }
        Tile::Coin => (side('▐', '▌'), colors::COIN, sky),
        Tile::PipeTopLeft => (side('▌', '▀'), colors::PIPE_LIGHT, colors::PIPE),
        Tile::PipeTopRight => (side('▀', '▐'), colors::PIPE_DARK, colors::PIPE),
        Tile::PipeLeft => (side('▐', ' '), colors::PIPE_LIGHT, colors::PIPE),
        Tile::PipeRight => (side(' ', '▌'), colors::PIPE_DARK, colors::PIPE),
    }
}

/// Ground is one tile in the engine; its look comes from its neighbours: grass on top
/// where open sky is above it, a lit rim on sides that face open space.
fn ground_look(
    world: &World,
    tx: i32,
    ty: i32,
    right: bool,
    pal: &Palette,
) -> (char, Color, Color) {
    let is_ground = |x, y| world.tile_at(x, y).is_ground();
    let top = !is_ground(tx, ty - 1);
    let open_side = if right {
        !is_ground(tx + 1, ty)
    } else {
        !is_ground(tx - 1, ty)
    };
    let rim = if top { pal.grass } else { pal.ground_rim };
    let ch = match (top, open_side, right) {
        (true, false, _) => '▀',
        (true, true, false) => '▛',
        (true, true, true) => '▜',
        (false, true, false) => '▌',
        (false, true, true) => '▐',
        (false, false, _) => ' ',
    };
    (ch, rim, pal.ground)
}

/// Up to 4×4 pixels of a sprite, rows from the top, `None` where it is transparent.
type Pixels = [[Option<Color>; 4]; 4];

/// A sprite's picture: its pixels and how many columns and rows of them it uses.
struct Look {
    px: Pixels,
    width: i32,
    height: i32,
}

impl Look {
    /// Rows of two-pixel-wide art, top first.
    fn rows(rows: &[[Color; 2]]) -> Look {
        let mut px: Pixels = [[None; 4]; 4];
        for (r, row) in rows.iter().enumerate() {
            px[r][0] = Some(row[0]);
            px[r][1] = Some(row[1]);
        }
        Look {
            px,
            width: 2,
            height: rows.len() as i32,
        }
    }

    fn mirrored(mut self) -> Look {
        for row in &mut self.px[..self.height as usize] {
            row[..self.width as usize].reverse();
        }
        self
    }

    fn upside_down(mut self) -> Look {
        self.px[..self.height as usize].reverse();
        self
    }

    /// Only the bottom row, for a creature squashed flat.
    fn squashed(mut self) -> Look {
        self.px[0] = self.px[self.height as usize - 1];
        self.height = 1;
        self
    }

    /// Wings one pixel out on both sides of the top row.
    fn winged(self) -> Look {
        let mut px: Pixels = [[None; 4]; 4];
        for (to, from) in px.iter_mut().zip(&self.px[..self.height as usize]) {
            to[1] = from[0];
            to[2] = from[1];
        }
        px[0][0] = Some(colors::WING);
        px[0][3] = Some(colors::WING);
        Look {
            px,
            width: 4,
            height: self.height,
        }
    }
}

fn creature_look(s: &Sprite) -> Look {
    use colors::*;
    let facing_right = s.facing >= 0;
    let look = match s.kind {
        SpriteKind::Enemy(kind) => {
            let look = match kind {
                EnemyKind::Goomba | EnemyKind::GoombaWinged | EnemyKind::WaveGoomba => {
                    Look::rows(&[[GOOMBA, GOOMBA], [GOOMBA_FEET, GOOMBA_FEET]])
                }
                EnemyKind::GreenKoopa | EnemyKind::GreenKoopaWinged => koopa(KOOPA_GREEN),
                EnemyKind::RedKoopa | EnemyKind::RedKoopaWinged => koopa(KOOPA_RED),
                EnemyKind::Spiky | EnemyKind::SpikyWinged => {
                    Look::rows(&[[SPIKES, SPIKES], [SPIKY, SPIKY]])
                }
                EnemyKind::Flower => Look::rows(&[
                    [FLOWER_HEAD, FLOWER_HEAD],
                    [FLOWER_LIPS, FLOWER_LIPS],
                    [FLOWER_STEM, FLOWER_STEM],
                ]),
            };
            let look = if facing_right { look } else { look.mirrored() };
            if s.winged { look.winged() } else { look }
        }
        SpriteKind::Shell { red } => {
            let shell = if red { KOOPA_RED } else { KOOPA_GREEN };
            Look::rows(&[[shell, shell], [KOOPA_SKIN, KOOPA_SKIN]])
        }
        SpriteKind::BulletBill => {
            let look = Look::rows(&[[BULLET, BULLET_EYE], [BULLET, BULLET]]);
            if facing_right { look } else { look.mirrored() }
        }
        SpriteKind::Fireball => {
            let mut px: Pixels = [[None; 4]; 4];
            px[0][0] = Some(FIREBALL);
            Look {
                px,
                width: 1,
                height: 1,
            }
        }
        SpriteKind::Mushroom => Look::rows(&[[MUSHROOM, MUSHROOM], [MUSHROOM_STEM, MUSHROOM_STEM]]),
        SpriteKind::GreenMushroom | SpriteKind::OneUp => {
            Look::rows(&[[ONE_UP, ONE_UP], [MUSHROOM_STEM, MUSHROOM_STEM]])
        }
        SpriteKind::FireFlower => Look::rows(&[
            [FIRE_FLOWER, FIRE_FLOWER],
            [FIRE_FLOWER_STEM, FIRE_FLOWER_STEM],
        ]),
    };
    if s.dead_time > 0 {
        if s.fly_death {
            look.upside_down()
        } else {
            look.squashed()
        }
    } else {
        look
    }
}

/// A koopa facing right: head in front, shell, feet.
fn koopa(shell: Color) -> Look {
    let mut look = Look::rows(&[
        [shell, colors::KOOPA_SKIN],
        [shell, shell],
        [colors::KOOPA_SKIN, colors::KOOPA_SKIN],
    ]);
    look.px[0][0] = None;
    look
}

fn mario_look(world: &World) -> Look {
    use colors::*;
    let m = world.mario();
    let (hat, suit) = if m.fire {
        (FIRE_WHITE, MARIO_RED)
    } else {
        (MARIO_RED, MARIO_BLUE)
    };
    // Ducking, large Mario is as tall as small Mario.
    let look = if !m.large || m.ducking {
        Look::rows(&[[hat, MARIO_SKIN], [suit, suit]])
    } else {
        Look::rows(&[
            [hat, hat],
            [MARIO_HAIR, MARIO_SKIN],
            [hat, suit],
            [suit, suit],
        ])
    };
    let look = if m.facing >= 0 { look } else { look.mirrored() };
    if m.status == Status::Dead {
        look.upside_down()
    } else {
        look
    }
}

/// Drawing pixels over the tiles already in the buffer.
struct Canvas<'a, 'b> {
    buf: &'a mut Buffer,
    area: Rect,
    cam: Camera,
    world: &'b World,
}

/// A cell's two pixels: upper and lower colour.
fn pixels_of(cell: &Cell) -> (Color, Color) {
    match cell.symbol() {
        "▀" => (cell.fg, cell.bg),
        "▄" => (cell.bg, cell.fg),
        "█" => (cell.fg, cell.fg),
        _ => (cell.bg, cell.bg),
    }
}

impl Canvas<'_, '_> {
    /// Colour the pixel at world pixel column `col`, world half-row `half`.
    fn put(&mut self, col: i32, half: i32, color: Color) {
        let (x, y) = (col - self.cam.col0, half - 2 * self.cam.row0);
        if x < 0 || y < 0 || x >= self.area.width as i32 || y >= 2 * self.area.height as i32 {
            return;
        }
        let cell = &mut self.buf[(self.area.x + x as u16, self.area.y + (y / 2) as u16)];
        let (mut top, mut bottom) = pixels_of(cell);
        if y % 2 == 0 {
            top = color;
        } else {
            bottom = color;
        }
        if top == bottom {
            cell.set_char(' ').set_bg(top);
        } else {
            cell.set_char('▀').set_fg(top).set_bg(bottom);
        }
    }

    /// Draw `look` with its bottom centre at world pixel position (x, y), y being the
    /// bottom pixel row as the engine counts it.
    fn draw(&mut self, look: &Look, x: f32, y: f32, behind_pipes: bool) {
        let left = ((x - (look.width * PIXEL / 2) as f32) / PIXEL as f32).round() as i32;
        let bottom = ((y + 1.0) / PIXEL as f32).round() as i32 - 1;
        let top = bottom - look.height + 1;
        for r in 0..look.height {
            for c in 0..look.width {
                let Some(color) = look.px[r as usize][c as usize] else {
                    continue;
                };
                let (col, half) = (left + c, top + r);
                if behind_pipes
                    && self
                        .world
                        .tile_at(col.div_euclid(2), half.div_euclid(2))
                        .is_pipe()
                {
                    continue;
                }
                self.put(col, half, color);
            }
        }
    }

    fn sprite(&mut self, s: &Sprite) {
        let flower = s.kind == SpriteKind::Enemy(EnemyKind::Flower);
        self.draw(&creature_look(s), s.x, s.y, flower);
    }

    fn mario(&mut self) {
        let m = self.world.mario();
        // Blink while hurt and invulnerable, as the original does.
        if m.invulnerable_time > 0 && (m.invulnerable_time / 2) % 2 == 1 {
            return;
        }
        self.draw(&mario_look(self.world), m.x, m.y, false);
    }

    /// A pole with a flag over the exit column, down to the exit row.
    fn exit_pole(&mut self, pal: &Palette) {
        let (ex, ey) = self.world.level().exit();
        let top = (ey - 8).max(0);
        for ty in top..=ey {
            if self.world.tile_at(ex, ty) != Tile::Empty {
                continue;
            }
            for (col, ch, fg) in [(2 * ex + 1, '▏', colors::POLE), (2 * ex, '▀', colors::FLAG)]
            {
                if ch == '▀' && ty != top {
                    continue;
                }
                let (x, y) = (col - self.cam.col0, ty - self.cam.row0);
                if x >= 0 && y >= 0 && x < self.area.width as i32 && y < self.area.height as i32 {
                    self.buf[(self.area.x + x as u16, self.area.y + y as u16)]
                        .set_char(ch)
                        .set_fg(fg)
                        .set_bg(pal.sky);
                }
            }
        }
    }

    /// Blocks hit in the last few ticks jump up half a tile.
    fn bumps(&mut self, pal: &Palette) {
        for (bx, by, ago) in self.world.recent_bumps() {
            if !(0..3).contains(&ago) {
                continue;
            }
            let (_, _, color) = tile_look(self.world, bx, by, false, pal);
            for col in [2 * bx, 2 * bx + 1] {
                self.put(col, 2 * by - 1, color);
                self.put(col, 2 * by + 1, pal.sky);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The usual level is 15 tiles tall: the scale is the largest at which its rows
    /// fit and at least 16 tiles fit across.
    #[test]
    fn the_fitting_scale_is_the_largest_whole_one_the_area_holds() {
        // Play's world area in an 80×24, 120×40, 200×60 and 160×45 terminal.
        assert_eq!(fitting_scale(15, 80, 21), 1);
        assert_eq!(fitting_scale(15, 120, 37), 2);
        assert_eq!(fitting_scale(15, 200, 57), 3);
        assert_eq!(fitting_scale(15, 160, 42), 2);
        // Exactly the level's height at 2×; one row short of it.
        assert_eq!(fitting_scale(15, 200, 30), 2);
        assert_eq!(fitting_scale(15, 200, 29), 1);
        // Narrow: 16 tiles across at 2× need 64 columns.
        assert_eq!(fitting_scale(15, 64, 57), 2);
        assert_eq!(fitting_scale(15, 63, 57), 1);
        // A taller level, and an area too small for even 1×: 1×, scrolling.
        assert_eq!(fitting_scale(30, 200, 57), 1);
        assert_eq!(fitting_scale(15, 30, 8), 1);
        // Huge terminals stop at the largest scale.
        assert_eq!(fitting_scale(15, 2000, 600), MAX_SCALE);
    }

    #[test]
    fn the_zoom_key_cycles_fit_and_the_fixed_scales() {
        let mut zoom = Zoom::default();
        let mut seen = vec![zoom];
        for _ in 0..MAX_FIXED_SCALE + 1 {
            zoom = zoom.next();
            seen.push(zoom);
        }
        assert_eq!(
            seen,
            [
                Zoom::Fit,
                Zoom::Fixed(1),
                Zoom::Fixed(2),
                Zoom::Fixed(3),
                Zoom::Fixed(4),
                Zoom::Fit
            ]
        );
        // A fixed scale holds whatever the area.
        assert_eq!(Zoom::Fixed(3).scale(15, 80, 21), 3);
        assert_eq!(Zoom::Fit.scale(15, 120, 37), 2);
    }
}
