//! The world at 2× and above: a grid of pixels, two per cell (8/scale px of the world
//! each), painted with the pixel art of `pixel_art.rs` — tiles, then the exit, bumped
//! blocks, sprites and Mario — and written out as `▀` cells.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Color;

use super::pixel_art::{self as art, Paint, Picture};
use super::world_view::{Camera, PIXEL};
use crate::app::theme::{Palette, colors};
use crate::engine::{EnemyKind, Sprite, SpriteKind, Status, Tile, World};

/// Draw `world` as seen by `cam` (whose scale is 2 or more) into `area`.
pub fn render(world: &World, cam: Camera, pal: &Palette, area: Rect, buf: &mut Buffer) {
    let mut grid = Grid {
        width: area.width as i32,
        height: 2 * area.height as i32,
        x0: cam.col0,
        y0: 2 * cam.row0,
        tile: 2 * cam.scale,
        scale: cam.scale,
        px: vec![pal.sky; area.width as usize * 2 * area.height as usize],
        world,
        pal,
        cache: vec![Vec::new(); SLOTS],
    };
    grid.tiles();
    grid.exit_pole();
    grid.bumps();
    for s in world.sprites() {
        grid.sprite(s);
    }
    grid.mario();
    grid.write(area, buf);
}

/// The pixels in view; positions are in pixels from the world's top-left corner.
struct Grid<'a> {
    width: i32,
    height: i32,
    /// The pixel at the view's top-left corner.
    x0: i32,
    y0: i32,
    /// Pixels per tile side (2 × the scale).
    tile: i32,
    scale: i32,
    px: Vec<Color>,
    world: &'a World,
    pal: &'a Palette,
    /// Each look's pixels once painted this frame, by [`Look::slot`].
    cache: Vec<Vec<Color>>,
}

/// What a tile looks like: a picture, or ground with its open edges.
#[derive(Copy, Clone)]
enum Look {
    Art(&'static Picture),
    Ground { edges: usize, tuft: usize },
}

/// Pictures a tile can show, for the cache's slots.
static TILE_ART: [&Picture; 13] = [
    &art::BLOCK,
    &art::PLATFORM,
    &art::PLATFORM_BACK,
    &art::CANNON_HEAD,
    &art::CANNON_NECK,
    &art::QUESTION,
    &art::USED,
    &art::BRICK,
    &art::COIN,
    &art::PIPE_TOP_LEFT,
    &art::PIPE_TOP_RIGHT,
    &art::PIPE_LEFT,
    &art::PIPE_RIGHT,
];
/// Slots: the pictures, then ground by its 8 edge sets and 3 tuft phases.
const SLOTS: usize = TILE_ART.len() + 8 * 3;

impl Look {
    fn slot(self) -> usize {
        match self {
            Look::Art(p) => TILE_ART
                .iter()
                .position(|q| std::ptr::eq(*q, p))
                .expect("a tile picture"),
            Look::Ground { edges, tuft } => TILE_ART.len() + edges * 3 + tuft,
        }
    }
}

/// How to place a picture: its size in pixels and which way it is turned.
#[derive(Copy, Clone)]
struct Placing {
    width: i32,
    height: i32,
    mirrored: bool,
    upside_down: bool,
    /// Leave the pixels that fall on pipes alone (a flower in its pipe).
    behind_pipes: bool,
}

/// The letter of `rows` (a picture at some size) that pixel (i, j) of a `width`×`height`
/// drawing of it shows: the one under the pixel's centre.
fn sample(rows: &[&[u8]], width: i32, height: i32, i: i32, j: i32) -> u8 {
    let (w, h) = (rows[0].len() as i32, rows.len() as i32);
    let x = ((2 * i + 1) * w / (2 * width)).clamp(0, w - 1);
    let y = ((2 * j + 1) * h / (2 * height)).clamp(0, h - 1);
    rows[y as usize][x as usize]
}

impl Grid<'_> {
    fn put(&mut self, x: i32, y: i32, color: Color) {
        let (x, y) = (x - self.x0, y - self.y0);
        if x >= 0 && y >= 0 && x < self.width && y < self.height {
            self.px[(y * self.width + x) as usize] = color;
        }
    }

    fn tiles(&mut self) {
        let t = self.tile;
        let (first_x, last_x) = (
            self.x0.div_euclid(t),
            (self.x0 + self.width - 1).div_euclid(t),
        );
        let (first_y, last_y) = (
            self.y0.div_euclid(t),
            (self.y0 + self.height - 1).div_euclid(t),
        );
        for ty in first_y..=last_y {
            for tx in first_x..=last_x {
                self.tile_at(tx, ty, 0);
            }
        }
    }

    /// Paint tile (tx, ty), `lift` pixels above its place.
    fn tile_at(&mut self, tx: i32, ty: i32, lift: i32) {
        let t = self.tile;
        let (left, top) = (tx * t, ty * t - lift);
        if tx < 0 || tx >= self.world.level().width() as i32 {
            self.fill(left, top, t, t, self.pal.void);
            return;
        }
        let look = match self.world.tile_at(tx, ty) {
            Tile::Empty | Tile::HiddenCoin | Tile::HiddenOneUp => {
                self.fill(left, top, t, t, self.pal.sky);
                return;
            }
            Tile::Ground | Tile::GroundCorner => {
                let is_ground = |x, y| self.world.tile_at(x, y).is_ground();
                let edges = [
                    !is_ground(tx, ty - 1),
                    !is_ground(tx - 1, ty),
                    !is_ground(tx + 1, ty),
                ];
                let bits = edges.iter().enumerate().map(|(i, &e)| (e as usize) << i);
                Look::Ground {
                    edges: bits.sum(),
                    tuft: tx.rem_euclid(3) as usize,
                }
            }
            Tile::Block => Look::Art(&art::BLOCK),
            Tile::Platform => Look::Art(&art::PLATFORM),
            Tile::PlatformBack => Look::Art(&art::PLATFORM_BACK),
            Tile::CannonHead => Look::Art(&art::CANNON_HEAD),
            Tile::CannonNeck => Look::Art(&art::CANNON_NECK),
            Tile::QuestionPowerUp | Tile::QuestionCoin | Tile::QuestionCoins => {
                Look::Art(&art::QUESTION)
            }
            Tile::Used => Look::Art(&art::USED),
            Tile::Brick | Tile::BrickCoin | Tile::BrickPowerUp | Tile::BrickOneUp => {
                Look::Art(&art::BRICK)
            }
            Tile::Coin => Look::Art(&art::COIN),
            Tile::PipeTopLeft => Look::Art(&art::PIPE_TOP_LEFT),
            Tile::PipeTopRight => Look::Art(&art::PIPE_TOP_RIGHT),
            Tile::PipeLeft => Look::Art(&art::PIPE_LEFT),
            Tile::PipeRight => Look::Art(&art::PIPE_RIGHT),
        };
        let slot = look.slot();
        if self.cache[slot].is_empty() {
            self.cache[slot] = self.paint_tile(look);
        }
        let block = std::mem::take(&mut self.cache[slot]);
        self.blit(&block, left, top);
        self.cache[slot] = block;
    }

    /// The pixels of one tile, row by row.
    fn paint_tile(&self, look: Look) -> Vec<Color> {
        let t = self.tile;
        let paint = Paint::new(self.pal);
        let mut block = Vec::with_capacity((t * t) as usize);
        for j in 0..t {
            for i in 0..t {
                block.push(match look {
                    Look::Art(picture) => paint
                        .color(sample(picture.rows(self.scale), t, t, i, j))
                        .unwrap_or(self.pal.sky),
                    Look::Ground { edges, tuft } => self.ground(edges, tuft, i, j),
                });
            }
        }
        block
    }

    /// Copy a tile's pixels to (left, top), as much of it as is in view.
    fn blit(&mut self, block: &[Color], left: i32, top: i32) {
        let t = self.tile;
        let (x0, x1) = (
            (left - self.x0).max(0),
            (left + t - self.x0).min(self.width),
        );
        if x0 >= x1 {
            return;
        }
        for j in 0..t {
            let y = top + j - self.y0;
            if y < 0 || y >= self.height {
                continue;
            }
            let from = (j * t + x0 - (left - self.x0)) as usize;
            let to = (y * self.width + x0) as usize;
            let n = (x1 - x0) as usize;
            self.px[to..to + n].copy_from_slice(&block[from..from + n]);
        }
    }

    fn fill(&mut self, left: i32, top: i32, width: i32, height: i32, color: Color) {
        for y in top..top + height {
            for x in left..left + width {
                self.put(x, y, color);
            }
        }
    }

    /// Ground is one tile in the engine; its look comes from its neighbours (`edges`:
    /// open above, left, right): grass on top where open sky is above it, a lit rim on
    /// sides that face open space. Pixel (i, j) of it.
    fn ground(&self, edges: usize, tuft: usize, i: i32, j: i32) -> Color {
        let t = self.tile;
        let (open_top, open_left, open_right) = (edges & 1 != 0, edges & 2 != 0, edges & 4 != 0);
        let grass = (t / 4).max(1);
        if open_top && (j < grass || (j == grass && (i as usize + tuft).is_multiple_of(3))) {
            // With tufts hanging over the edge.
            self.pal.grass
        } else if (open_left && i == 0) || (open_right && i == t - 1) {
            self.pal.ground_rim
        } else {
            Paint::new(self.pal)
                .color(sample(art::GROUND.rows(self.scale), t, t, i, j))
                .unwrap_or(self.pal.ground)
        }
    }

    /// A pole over the exit column down to the exit row, a flag at its top.
    fn exit_pole(&mut self) {
        let (ex, ey) = self.world.level().exit();
        let t = self.tile;
        let top = (ey - 8).max(0);
        let pole = ex * t + t / 2;
        let thick = (self.scale / 3).max(1);
        for ty in top..=ey {
            if self.world.tile_at(ex, ty) != Tile::Empty {
                continue;
            }
            self.fill(pole, ty * t, thick, t, colors::POLE);
        }
        // A ball on top and a pennant to the left.
        self.fill(
            pole - thick / 2,
            top * t - thick,
            2 * thick,
            thick,
            colors::POLE,
        );
        let flag = t / 2;
        for j in 0..flag {
            let reach = flag - (2 * j - flag + 1).abs() / 2;
            self.fill(pole - reach, top * t + j + thick, reach, 1, colors::FLAG);
        }
    }

    /// Blocks hit in the last few ticks jump up half a tile.
    fn bumps(&mut self) {
        let bumps: Vec<(i32, i32, i32)> = self.world.recent_bumps().collect();
        for (bx, by, ago) in bumps {
            if !(0..3).contains(&ago) {
                continue;
            }
            let t = self.tile;
            self.tile_at(bx, by, t / 2);
            self.fill(bx * t, by * t + t / 2, t, t / 2, self.pal.sky);
        }
    }

    /// Draw `picture` with its bottom centre at world position (x, y) px, y being the
    /// bottom pixel row as the engine counts it.
    fn draw(&mut self, picture: &Picture, paint: &Paint, x: f32, y: f32, how: Placing) {
        let rows = picture.rows(self.scale);
        let per_px = self.scale as f32 / PIXEL as f32;
        let left = ((x - (how.width as f32 / per_px) / 2.0) * per_px).round() as i32;
        let bottom = ((y + 1.0) * per_px).round() as i32;
        let top = bottom - how.height;
        for j in 0..how.height {
            for i in 0..how.width {
                let (si, sj) = (
                    if how.mirrored { how.width - 1 - i } else { i },
                    if how.upside_down {
                        how.height - 1 - j
                    } else {
                        j
                    },
                );
                let Some(color) = paint.color(sample(rows, how.width, how.height, si, sj)) else {
                    continue;
                };
                let (px, py) = (left + i, top + j);
                if how.behind_pipes
                    && self
                        .world
                        .tile_at(px.div_euclid(self.tile), py.div_euclid(self.tile))
                        .is_pipe()
                {
                    continue;
                }
                self.put(px, py, color);
            }
        }
    }

    /// The size in pixels of a picture drawn at this scale.
    fn size_of(&self, picture: &Picture) -> (i32, i32) {
        // The fine picture has a pixel per 2 px of the world.
        let (w, h) = (picture.fine[0].len() as i32, picture.fine.len() as i32);
        (
            (w * 2 * self.scale / PIXEL).max(1),
            (h * 2 * self.scale / PIXEL).max(1),
        )
    }

    fn sprite(&mut self, s: &Sprite) {
        let mut paint = Paint::new(self.pal);
        let (picture, turns) = match s.kind {
            SpriteKind::Enemy(kind) => (
                match kind {
                    EnemyKind::Goomba | EnemyKind::GoombaWinged | EnemyKind::WaveGoomba => {
                        &art::GOOMBA
                    }
                    EnemyKind::GreenKoopa | EnemyKind::GreenKoopaWinged => &art::KOOPA,
                    EnemyKind::RedKoopa | EnemyKind::RedKoopaWinged => {
                        paint.shell = colors::KOOPA_RED;
                        &art::KOOPA
                    }
                    EnemyKind::Spiky | EnemyKind::SpikyWinged => &art::SPIKY,
                    EnemyKind::Flower => &art::FLOWER,
                },
                true,
            ),
            SpriteKind::Shell { red } => {
                if red {
                    paint.shell = colors::KOOPA_RED;
                }
                (&art::SHELL, false)
            }
            SpriteKind::BulletBill => (&art::BULLET_BILL, true),
            SpriteKind::Fireball => (&art::FIREBALL, false),
            SpriteKind::Mushroom => (&art::MUSHROOM, false),
            SpriteKind::GreenMushroom | SpriteKind::OneUp => {
                paint.cap = colors::ONE_UP;
                (&art::MUSHROOM, false)
            }
            SpriteKind::FireFlower => (&art::FIRE_FLOWER, false),
        };
        let (width, height) = self.size_of(picture);
        let mut how = Placing {
            width,
            height,
            mirrored: turns && s.facing < 0,
            upside_down: false,
            behind_pipes: s.kind == SpriteKind::Enemy(EnemyKind::Flower),
        };
        if s.dead_time > 0 {
            if s.fly_death {
                how.upside_down = true;
            } else {
                return self.squashed(picture, &paint, s, how);
            }
        }
        self.draw(picture, &paint, s.x, s.y, how);
        if s.winged {
            self.wings(s, how);
        }
    }

    /// A creature stomped flat: the bottom of its picture, squeezed to a third.
    fn squashed(&mut self, picture: &Picture, paint: &Paint, s: &Sprite, how: Placing) {
        let rows = picture.rows(self.scale);
        let keep = (rows.len() * 3 / 8).max(1);
        let flat = Picture {
            coarse: &rows[rows.len() - keep..],
            fine: &rows[rows.len() - keep..],
        };
        let height = (how.height * keep as i32 / rows.len() as i32).max(1);
        self.draw(&flat, paint, s.x, s.y, Placing { height, ..how });
    }

    /// White wings beside the top of a winged creature, flapping with its walk.
    fn wings(&mut self, s: &Sprite, how: Placing) {
        let per_px = self.scale as f32 / PIXEL as f32;
        let centre = (s.x * per_px).round() as i32;
        let top = ((s.y + 1.0) * per_px).round() as i32 - how.height;
        let (w, h) = ((how.width / 4).max(1), (how.height / 3).max(1));
        let up = if (s.x as i32 / 8) % 2 == 0 { h / 2 } else { 0 };
        for x in [centre - how.width / 2 - w, centre + how.width / 2] {
            self.fill(x, top - up, w, h, colors::WING);
        }
    }

    fn mario(&mut self) {
        let m = self.world.mario();
        // Blink while hurt and invulnerable, as the original does.
        if m.invulnerable_time > 0 && (m.invulnerable_time / 2) % 2 == 1 {
            return;
        }
        let mut paint = Paint::new(self.pal);
        if m.fire {
            (paint.hat, paint.suit) = (colors::FIRE_WHITE, colors::MARIO_RED);
        }
        let picture = if !m.large {
            &art::MARIO_SMALL
        } else if m.ducking {
            &art::MARIO_DUCKING
        } else {
            &art::MARIO_LARGE
        };
        let (width, height) = self.size_of(picture);
        let how = Placing {
            width,
            height,
            mirrored: m.facing < 0,
            upside_down: m.status == Status::Dead,
            behind_pipes: false,
        };
        self.draw(picture, &paint, m.x, m.y, how);
    }

    /// Two pixels a cell: upper in the foreground of `▀`, lower in the background.
    fn write(&self, area: Rect, buf: &mut Buffer) {
        let w = self.width as usize;
        for r in 0..area.height as usize {
            for c in 0..w {
                let (top, bottom) = (self.px[2 * r * w + c], self.px[(2 * r + 1) * w + c]);
                let cell = &mut buf[(area.x + c as u16, area.y + r as u16)];
                if top == bottom {
                    cell.set_char(' ').set_bg(top);
                } else {
                    cell.set_char('▀').set_fg(top).set_bg(bottom);
                }
            }
        }
    }
}
