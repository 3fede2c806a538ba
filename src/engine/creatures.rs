//! How every sprite other than Mario moves and what touching it does (engine-facts §4–§5),
//! plus blocks bumped from below. Each function follows its original counterpart
//! (`Enemy`, `Shell`, `Fireball`, `BulletBill`, `FlowerEnemy`, `WaveGoomba`, `Mushroom`,
//! `FireFlower`, `LevelScene.bump`) step by step.

use super::damping::{INERTIA, damp};
use super::level::{CELL, EnemyKind, cell, trunc_i32};
use super::sprite::{NO_TEMPLATE, Sprite, SpriteKind};
use super::tile::{Tile, bits};
use super::world::{Map, Slot, World};

const WALK_SPEED: f32 = 1.75;
const CREATURE_GRAVITY: f32 = 2.0;

/// `v *= c` where the original multiplies a float by a double constant.
#[inline(always)]
fn scale_f64(v: f32, c: f64) -> f32 {
    (v as f64 * c) as f32
}

/// The original `Sprite.tick()` around a kind's own move: remember the old position,
/// and update the cell, `map_y` before the move and `map_x` after it.
#[inline(always)]
fn tick_around(s: &mut Sprite, kind_move: impl FnOnce(&mut Sprite)) {
    s.x_old = s.x;
    s.y_old = s.y;
    s.map_y = cell(s.y);
    kind_move(s);
    s.map_x = cell(s.x);
}

/// What a sprite other than a shell reads and writes while it moves: the map, Mario's
/// x (a flower stays in its pipe while he stands close) and the fireballs to check. A
/// sprite moving with only these borrowed can stay in place in the list.
pub(crate) struct Surroundings<'a> {
    pub map: &'a Map,
    pub mario_x: f32,
    pub fireballs_to_check: &'a mut Vec<Slot>,
}

impl Surroundings<'_> {
    /// The original `Sprite.tick()` of any sprite but a shell. Inlined into the sprite
    /// loop: the call cost more than a walker's whole tick body around it.
    #[inline(always)]
    pub(crate) fn sprite_move(&mut self, s: &mut Sprite, slot: Slot) {
        debug_assert!(!s.is_shell());
        tick_around(s, |s| match s.kind {
            SpriteKind::Enemy(EnemyKind::Flower) => flower_move(s, self.mario_x),
            SpriteKind::Enemy(_) => enemy_move(self.map, s),
            SpriteKind::Fireball => {
                if fireball_move(self.map, s) {
                    self.fireballs_to_check.push(slot);
                }
            }
            SpriteKind::BulletBill => bill_move(s),
            SpriteKind::Mushroom | SpriteKind::GreenMushroom | SpriteKind::OneUp => {
                mushroom_move(self.map, s)
            }
            SpriteKind::FireFlower => {
                if s.life < 9 {
                    s.y -= 1.0;
                    s.life += 1;
                }
            }
            SpriteKind::Shell { .. } => {}
        });
    }
}

/// Shared by creatures knocked out of play: count down, fall off-screen if flying.
fn death_animation(s: &mut Sprite, falls: bool) {
    s.dead_time -= 1;
    if s.dead_time == 0 {
        s.dead_time = 1;
        s.removed = true;
    }
    if falls {
        s.x += s.xa;
        s.y += s.ya;
        s.ya = scale_f64(s.ya, 0.95);
        s.ya += 1.0;
    }
}

fn enemy_move(map: &Map, s: &mut Sprite) {
    s.anim = s.anim.wrapping_add(1);
    if s.dead_time > 0 {
        death_animation(s, s.fly_death);
        return;
    }
    if s.kind == SpriteKind::Enemy(EnemyKind::WaveGoomba) {
        wave_goomba_move(map, s);
        return;
    }
    walk(map, s, WALK_SPEED);
    map.move_y(s, s.ya);
    fade(s, if s.winged { 0.95 } else { 0.85 });
    if !s.on_ground {
        s.ya += if s.winged { 0.6 } else { CREATURE_GRAVITY };
    } else if s.winged {
        s.ya = -10.0;
    }
}

/// The original `WaveGoomba.move()`: slower in the air; while winged its height follows
/// ten times the change of sin(x / 10) since the last tick, and it turns round every 100
/// ticks; without wings it is a plain walker that does not avoid cliffs.
fn wave_goomba_move(map: &Map, s: &mut Sprite) {
    walk(map, s, if s.on_ground { WALK_SPEED } else { 0.55 });
    if s.winged {
        // `(float) Math.sin(x / 10)`: a float division, the sine in double.
        let sine = ((s.x / 10.0) as f64).sin() as f32;
        s.ya = (sine - s.wave_sin) * 10.0;
        s.wave_sin = sine;
        s.wave_ticks += 1;
    }
    map.move_y(s, s.ya);
    if s.wave_ticks >= 100 {
        s.wave_ticks = 0;
        s.facing = -s.facing;
    }
    // `ya *= winged ? 0.95 : 0.85f` multiplies in double; 0.85f in double is the float's
    // own product, so only the winged factor needs `scale_f64`.
    s.ya = if s.winged {
        scale_f64(s.ya, 0.95)
    } else {
        damp(s.ya, 0.85)
    };
    s.xa *= INERTIA;
    if !s.on_ground && !s.winged {
        s.ya += CREATURE_GRAVITY;
    }
}

/// A piranha flower rises out of its pipe every 40 ticks, unless Mario stands close.
pub(crate) fn flower_move(s: &mut Sprite, mario_x: f32) {
    if s.dead_time > 0 {
        death_animation(s, true);
        return;
    }
    s.life += 1;
    if s.y >= s.y_start {
        s.y = s.y_start;
        let xd = trunc_i32((mario_x - s.x).abs());
        s.rest_time += 1;
        s.ya = if s.rest_time > 40 && xd > 24 {
            -8.0
        } else {
            0.0
        };
    } else {
        s.rest_time = 0;
    }
    s.y += s.ya;
    s.ya = scale_f64(s.ya, 0.9);
    s.ya += 0.1;
}

/// Returns whether the fireball is to be checked against the others this tick.
fn fireball_move(map: &Map, s: &mut Sprite) -> bool {
    if s.dead_time > 0 {
        s.removed = true;
        return false;
    }
    if s.facing != 0 {
        s.anim = s.anim.wrapping_add(1);
    }
    face_motion(s);
    s.xa = s.facing as f32 * 8.0;
    if !map.move_x(s, s.xa) {
        fireball_die(s);
    }
    s.on_ground = false;
    map.move_y(s, s.ya);
    if s.on_ground {
        s.ya = -10.0;
    }
    fade(s, 0.95);
    if !s.on_ground {
        s.ya += 1.5;
    }
    true
}

/// Walkers: face the way they were pushed, walk, turn at a wall.
fn walk(map: &Map, s: &mut Sprite, speed: f32) {
    face_motion(s);
    s.xa = s.facing as f32 * speed;
    if !map.move_x(s, s.xa) {
        s.facing = -s.facing;
    }
    s.on_ground = false;
}

/// The end of a move: the sideways speed fades by [`INERTIA`], the vertical by
/// `ya_factor` (see [`damp`] for why not a plain multiplication).
#[inline(always)]
fn fade(s: &mut Sprite, ya_factor: f32) {
    s.ya = damp(s.ya, ya_factor);
    s.xa *= INERTIA;
}

/// Moving fast enough sideways turns a sprite that way.
#[inline(always)]
fn face_motion(s: &mut Sprite) {
    if s.xa > 2.0 {
        s.facing = 1;
    }
    if s.xa < -2.0 {
        s.facing = -1;
    }
}

fn mushroom_move(map: &Map, s: &mut Sprite) {
    if s.life < 9 {
        s.y -= 1.0;
        s.life += 1;
        return;
    }
    walk(map, s, WALK_SPEED);
    map.move_y(s, s.ya);
    fade(s, 0.85);
    if !s.on_ground {
        s.ya += CREATURE_GRAVITY;
    }
}

fn bill_move(s: &mut Sprite) {
    if s.dead_time > 0 {
        death_animation(s, true);
        return;
    }
    s.xa = s.facing as f32 * 4.0;
    s.x += s.xa;
}

/// One axis of the sprites' `move(xa, ya)`: at most 8 px a step, stopping at the first
/// step that is blocked. Every caller moves along one axis at a time, as the original
/// does, so each axis has its own step.
#[inline(always)]
fn in_steps(mut d: f32, mut step: impl FnMut(f32) -> bool) -> bool {
    while d > 8.0 {
        if !step(8.0) {
            return false;
        }
        d -= 8.0;
    }
    while d < -8.0 {
        if !step(-8.0) {
            return false;
        }
        d += 8.0;
    }
    step(d)
}

/// The cells a sprite's horizontal step of `xa` probes: its leading edge's column at
/// its head, middle and feet rows, as seen from its own cell (which never blocks it).
struct SideProbe {
    own: (i32, i32),
    col: i32,
    rows: [i32; 3],
}

impl SideProbe {
    #[inline(always)]
    fn new(s: &Sprite, xa: f32) -> SideProbe {
        let (x, y) = (s.x, s.y);
        let own = (cell(x), cell(y));
        let w = s.width as f32;
        let col = cell(if xa > 0.0 { x + xa + w } else { x + xa - w });
        let rows = [
            cell(y - s.height as f32),
            cell(y - (s.height / 2) as f32),
            own.1,
        ];
        SideProbe { own, col, rows }
    }

    /// The original `isBlocking` of a sprite moving sideways at `row`.
    #[inline(always)]
    fn solid(&self, map: &Map, row: i32) -> bool {
        (self.col, row) != self.own && map.blocking(self.col, row, 0.0)
    }
}

/// Where a horizontal step of `xa` ends: blocked, the sprite stops flush against the
/// cell; free, it moves on. Returns whether it moved.
#[inline(always)]
fn end_side_step(s: &mut Sprite, xa: f32, collide: bool) -> bool {
    if collide {
        let (x, w) = (s.x, s.width as f32);
        s.x = if xa < 0.0 {
            (cell(x - w) * 16 + s.width) as f32
        } else {
            (trunc_i32((x + w) / 16.0 + 1.0) * 16 - s.width - 1) as f32
        };
        s.xa = 0.0;
        false
    } else {
        s.x += xa;
        true
    }
}

impl Map {
    /// A sprite's horizontal `move(xa, 0)` (not a shell's, which bumps blocks). Red
    /// koopas also stop at ledges.
    fn move_x(&self, s: &mut Sprite, xa: f32) -> bool {
        in_steps(xa, |xa| {
            if xa == 0.0 {
                return true;
            }
            let p = SideProbe::new(s, xa);
            // Probes without side effects: the first solid cell settles it.
            let collide = p.solid(self, p.rows[0])
                || (p.rows[1] != p.rows[0] && p.solid(self, p.rows[1]))
                || (p.rows[2] != p.rows[1] && p.solid(self, p.rows[2]))
                || (s.avoid_cliffs
                    && s.on_ground
                    && !self.blocking(p.col, trunc_i32(s.y / 16.0 + 1.0), 1.0));
            end_side_step(s, xa, collide)
        })
    }

    /// A sprite's vertical `move(0, ya)`; a zero move does nothing, as in the original.
    fn move_y(&self, s: &mut Sprite, ya: f32) -> bool {
        if ya == 0.0 {
            return true;
        }
        in_steps(ya, |ya| self.step_y(s, ya))
    }

    #[inline(always)]
    fn step_y(&self, s: &mut Sprite, ya: f32) -> bool {
        let (x, y) = (s.x, s.y);
        let own = (cell(x), cell(y));
        // Every probe is read and the answers or-ed without branching: probes have no
        // side effects, and which of them blocks is too varied to predict.
        let solid = |at: (i32, i32), ya: f32| (at != own) & self.blocking(at.0, at.1, ya);
        let w = s.width as f32;
        let (l, r) = (cell(x - w), cell(x + w));
        let collide = if ya > 0.0 {
            // Landing: the feet row counts only what blocks from every side, the row
            // below also jump-through tops.
            let (row, below) = (cell(y + ya), cell(y + ya + 1.0));
            solid((l, row), 0.0)
                | solid((r, row), 0.0)
                | solid((l, below), ya)
                | solid((r, below), ya)
        } else {
            let row = cell(y + ya - s.height as f32);
            solid((own.0, row), ya) | solid((l, row), ya) | solid((r, row), ya)
        };
        if collide {
            if ya < 0.0 {
                s.y = (cell(y - s.height as f32) * 16 + s.height) as f32;
                s.ya = 0.0;
            } else {
                s.y = (trunc_i32(y / 16.0 + 1.0) * 16 - 1) as f32;
                s.on_ground = true;
            }
            false
        } else {
            s.y += ya;
            true
        }
    }
}

impl World {
    /// The original `Sprite.tick()` of any sprite, in the list or just added.
    pub(crate) fn sprite_move(&mut self, s: &mut Sprite, slot: Slot) {
        if s.is_shell() {
            tick_around(s, |s| self.shell_move(s, slot));
        } else {
            let mut around = Surroundings {
                map: &self.map,
                mario_x: self.mario.x,
                fireballs_to_check: &mut self.fireballs_to_check,
            };
            around.sprite_move(s, slot);
        }
    }

    fn shell_move(&mut self, s: &mut Sprite, slot: Slot) {
        if s.carried {
            self.shells_to_check.push(slot);
            return;
        }
        if s.dead_time > 0 {
            death_animation(s, true);
            return;
        }
        if s.facing != 0 {
            s.anim = s.anim.wrapping_add(1);
        }
        face_motion(s);
        s.xa = s.facing as f32 * 11.0;
        if s.facing != 0 {
            self.shells_to_check.push(slot);
        }
        if !self.shell_move_x(s, s.xa) {
            s.facing = -s.facing;
        }
        s.on_ground = false;
        self.map.move_y(s, s.ya);
        fade(s, 0.85);
        if !s.on_ground {
            s.ya += CREATURE_GRAVITY;
        }
    }

    /// A shell's horizontal `move(xa, 0)`: it bumps the block at every probe that finds
    /// one, as in the original, so a later probe sees what an earlier bump left.
    fn shell_move_x(&mut self, s: &mut Sprite, xa: f32) -> bool {
        in_steps(xa, |xa| {
            if xa == 0.0 {
                return true;
            }
            let p = SideProbe::new(s, xa);
            let mut collide = false;
            for row in p.rows {
                if p.solid(&self.map, row) {
                    collide = true;
                    self.bump(p.col, row, true);
                }
            }
            end_side_step(s, xa, collide)
        })
    }

    /// The sprite's `collideCheck()` against Mario, after everything has moved.
    pub(crate) fn sprite_collide(&mut self, s: &mut Sprite) {
        match s.kind {
            SpriteKind::Enemy(kind) => self.enemy_collide(s, kind),
            SpriteKind::Shell { .. } => self.shell_collide(s),
            SpriteKind::BulletBill => self.bill_collide(s),
            SpriteKind::Mushroom
            | SpriteKind::GreenMushroom
            | SpriteKind::OneUp
            | SpriteKind::FireFlower => {
                let (dx, dy) = (self.mario.x - s.x, self.mario.y - s.y);
                if dx > -16.0
                    && dx < 16.0
                    && dy > -(s.height as f32)
                    && dy < self.mario.height as f32
                {
                    self.mario_eat(s.kind);
                    s.removed = true;
                }
            }
            SpriteKind::Fireball => {}
        }
    }

    /// Mario falling onto it from above (not standing on the ground both this tick and
    /// the last) is a stomp.
    fn stomps(&self, dy: f32) -> bool {
        let m = &self.mario;
        m.ya > 0.0 && dy <= 0.0 && (!m.on_ground || !m.was_on_ground)
    }

    fn enemy_collide(&mut self, s: &mut Sprite, kind: EnemyKind) {
        if s.dead_time != 0 {
            return;
        }
        let (dx, dy) = (self.mario.x - s.x, self.mario.y - s.y);
        let reach = (s.width * 2 + 4) as f32;
        if !(dx > -reach && dx < reach && dy > -(s.height as f32) && dy < self.mario.height as f32)
        {
            return;
        }
        if kind.stompable() && self.stomps(dy) {
            self.mario_stomp(s.y - (s.height / 2) as f32);
            if s.winged {
                s.winged = false;
                s.ya = 0.0;
            } else {
                self.kill_template(s);
                s.dead_time = 10;
                s.winged = false;
                if kind.is_koopa() {
                    let red = matches!(kind, EnemyKind::RedKoopa | EnemyKind::RedKoopaWinged);
                    let id = self.new_id();
                    self.add_sprite(Sprite::shell(id, red, s.x, s.y));
                }
                self.totals.kills += 1;
                self.totals.kills_by_stomp += 1;
                self.events.stomp_kills += 1;
            }
        } else {
            self.mario_hurt();
        }
    }

    fn shell_collide(&mut self, s: &mut Sprite) {
        if s.carried || s.dead || s.dead_time > 0 {
            return;
        }
        let (dx, dy) = (self.mario.x - s.x, self.mario.y - s.y);
        if !(dx > -16.0 && dx < 16.0 && dy > -(s.height as f32) && dy < self.mario.height as f32) {
            return;
        }
        if self.stomps(dy) {
            self.mario_stomp_shell(s);
            if s.facing != 0 {
                s.xa = 0.0;
                s.facing = 0;
            } else {
                s.facing = self.mario.facing;
            }
        } else if s.facing != 0 {
            self.mario_hurt();
        } else {
            self.mario_kick(s);
            s.facing = self.mario.facing;
        }
    }

    fn bill_collide(&mut self, s: &mut Sprite) {
        if s.dead {
            return;
        }
        let (dx, dy) = (self.mario.x - s.x, self.mario.y - s.y);
        if !(dx > -16.0 && dx < 16.0 && dy > -(s.height as f32) && dy < self.mario.height as f32) {
            return;
        }
        if self.stomps(dy) {
            self.mario_stomp(s.y - (s.height / 2) as f32);
            s.dead = true;
            s.xa = 0.0;
            s.ya = 1.0;
            s.dead_time = 100;
            self.totals.kills += 1;
            self.totals.kills_by_stomp += 1;
            self.events.stomp_kills += 1;
        } else {
            self.mario_hurt();
        }
    }

    fn kill_template(&mut self, s: &Sprite) {
        if s.template != NO_TEMPLATE {
            self.templates[s.template as usize].dead = true;
        }
    }

    /// Knock a creature off the screen (fireball, shell or bump).
    fn fly_kill(&mut self, s: &mut Sprite, dir: i32) {
        s.xa = (dir * 2) as f32;
        s.ya = -5.0;
        s.fly_death = true;
        self.kill_template(s);
        s.dead_time = 100;
        s.winged = false;
    }

    /// Moving (or carried) shells against everything else in the list.
    pub(crate) fn check_shells(&mut self) {
        let mut k = 0;
        while k < self.shells_to_check.len() {
            let slot = self.shells_to_check[k];
            k += 1;
            let mut shell = *self.slot(slot);
            for j in (0..self.sprites.len()).rev() {
                if Slot::Main(j) == slot || shell.dead {
                    continue;
                }
                let mut other = self.sprites[j];
                let hit = self.shell_hits(&mut other, &mut shell);
                self.sprites[j] = other;
                if hit && self.mario.carried == Some(shell.id) && !shell.dead {
                    self.mario.carried = None;
                    shell_die(&mut shell);
                    self.totals.kills += 1;
                }
            }
            *self.slot(slot) = shell;
        }
    }

    /// `other.shellCollideCheck(shell)`.
    fn shell_hits(&mut self, other: &mut Sprite, shell: &mut Sprite) -> bool {
        if other.dead_time != 0 {
            return false;
        }
        let (dx, dy) = (shell.x - other.x, shell.y - other.y);
        let touches =
            dx > -16.0 && dx < 16.0 && dy > -(other.height as f32) && dy < shell.height as f32;
        if !touches {
            return false;
        }
        match other.kind {
            SpriteKind::Enemy(_) => {
                self.fly_kill(other, shell.facing);
                self.totals.kills += 1;
                self.totals.kills_by_shell += 1;
                self.events.shell_kills += 1;
                true
            }
            SpriteKind::Shell { .. } => {
                if self.mario.carried == Some(shell.id) || self.mario.carried == Some(other.id) {
                    self.mario.carried = None;
                }
                shell_die(other);
                shell_die(shell);
                true
            }
            SpriteKind::BulletBill => {
                other.dead = true;
                other.xa = 0.0;
                other.ya = 1.0;
                other.dead_time = 100;
                true
            }
            _ => false,
        }
    }

    /// Fireballs against everything else in the list.
    pub(crate) fn check_fireballs(&mut self) {
        let mut k = 0;
        while k < self.fireballs_to_check.len() {
            let slot = self.fireballs_to_check[k];
            k += 1;
            let mut ball = *self.slot(slot);
            for j in (0..self.sprites.len()).rev() {
                if Slot::Main(j) == slot || ball.dead {
                    continue;
                }
                let mut other = self.sprites[j];
                let hit = self.fireball_hits(&mut other, &ball);
                self.sprites[j] = other;
                if hit {
                    fireball_die(&mut ball);
                }
            }
            *self.slot(slot) = ball;
        }
    }

    /// `other.fireballCollideCheck(ball)`.
    fn fireball_hits(&mut self, other: &mut Sprite, ball: &Sprite) -> bool {
        if other.dead_time != 0 {
            return false;
        }
        let (dx, dy) = (ball.x - other.x, ball.y - other.y);
        let touches =
            dx > -16.0 && dx < 16.0 && dy > -(other.height as f32) && dy < ball.height as f32;
        if !touches {
            return false;
        }
        match other.kind {
            SpriteKind::Enemy(kind) => {
                if !kind.is_spiky() {
                    self.fly_kill(other, ball.facing);
                    self.totals.kills += 1;
                    self.totals.kills_by_fire += 1;
                    self.events.fire_kills += 1;
                }
                true
            }
            SpriteKind::Shell { .. } => {
                if other.facing == 0 {
                    other.xa = (ball.facing * 2) as f32;
                    other.ya = -5.0;
                    other.dead_time = 100;
                }
                true
            }
            SpriteKind::BulletBill => true,
            _ => false,
        }
    }

    /// A block hit from below by Mario's head (or sideways by a shell).
    pub(crate) fn bump(&mut self, x: i32, y: i32, can_break: bool) {
        let tile = self.tile(x, y);
        if tile.has(bits::BUMPABLE) {
            self.record_bump(x, y);
            if matches!(tile, Tile::HiddenCoin | Tile::HiddenOneUp) {
                self.totals.hidden_blocks += 1;
                self.events.hidden_blocks += 1;
            }
            self.bump_into(x, y - 1);
            let spent = if tile == Tile::QuestionCoins {
                let i = self
                    .level
                    .block_coins()
                    .binary_search_by_key(&(x, y), |b| (b.x, b.y))
                    .ok();
                match i {
                    Some(i) => {
                        self.block_coins_left[i] = self.block_coins_left[i].saturating_sub(1);
                        self.block_coins_left[i] == 0
                    }
                    None => true,
                }
            } else {
                true
            };
            if spent {
                self.set_tile(x, y, Tile::Used);
            }
            let (px, py) = ((x * CELL + 8) as f32, (y * CELL + 8) as f32);
            if tile.has(bits::SPECIAL) {
                // The original draws first, whatever the difficulty.
                let green = self.bump_random.next_int_below(5) == 0;
                let kind = if green && self.difficulty > 4 {
                    SpriteKind::GreenMushroom
                } else if self.mario.large {
                    SpriteKind::FireFlower
                } else {
                    SpriteKind::Mushroom
                };
                let id = self.new_id();
                self.add_sprite(Sprite::item(id, kind, px, py));
            } else if matches!(tile, Tile::HiddenOneUp | Tile::BrickOneUp) {
                let id = self.new_id();
                self.add_sprite(Sprite::item(id, SpriteKind::OneUp, px, py));
            } else {
                self.gain_coin();
            }
        }
        if tile.has(bits::BREAKABLE) {
            self.record_bump(x, y);
            self.bump_into(x, y - 1);
            if can_break {
                self.set_tile(x, y, Tile::Empty);
                self.events.bricks_broken += 1;
            }
        }
    }

    /// Whatever stands on a bumped block: a coin is collected, creatures are flipped,
    /// shells and mushrooms hop.
    fn bump_into(&mut self, x: i32, y: i32) {
        if self.tile(x, y).has(bits::PICKUPABLE) {
            self.gain_coin();
            self.set_tile(x, y, Tile::Empty);
        }
        let mario_facing = self.mario.facing;
        for j in (0..self.sprites.len()).rev() {
            if self.current == Some(j) {
                continue;
            }
            let mut s = self.sprites[j];
            let over = s.x + s.width as f32 > (x * CELL) as f32
                && s.x - (s.width as f32) < (x * CELL + CELL) as f32
                && y == cell(s.y - 1.0);
            if !over {
                continue;
            }
            match s.kind {
                SpriteKind::Enemy(_) if s.dead_time == 0 => {
                    self.fly_kill(&mut s, -mario_facing);
                    self.events.bump_kills += 1;
                }
                SpriteKind::Shell { .. }
                | SpriteKind::Mushroom
                | SpriteKind::GreenMushroom
                | SpriteKind::OneUp => {
                    s.facing = -mario_facing;
                    s.ya = -10.0;
                }
                _ => {}
            }
            self.sprites[j] = s;
        }
    }
}

fn shell_die(s: &mut Sprite) {
    s.dead = true;
    s.carried = false;
    s.xa = (-s.facing * 2) as f32;
    s.ya = -5.0;
    s.dead_time = 100;
}

fn fireball_die(s: &mut Sprite) {
    s.dead = true;
    s.xa = (-s.facing * 2) as f32;
    s.ya = -5.0;
    s.dead_time = 100;
}
