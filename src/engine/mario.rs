//! Mario: his state and his per-tick movement, in the order of the original
//! `Mario.move()` (engine-facts §2–§3). Floating-point operations follow the original
//! one for one, in `f32`, so that trajectories match it bit for bit.

use super::buttons::Buttons;
use super::damping::{INERTIA, damp};
use super::events::DeathCause;
use super::level::{CELL, cell, trunc_i32};
use super::sprite::{Sprite, SpriteKind};
use super::tile::Tile;
use super::world::{Fnv, World};

/// Mario's power.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    Small,
    Large,
    Fire,
}

impl Mode {
    pub const ALL: [Mode; 3] = [Mode::Small, Mode::Large, Mode::Fire];

    /// 0 small, 1 large, 2 fire, as the original reports it.
    pub fn code(self) -> u8 {
        match self {
            Mode::Small => 0,
            Mode::Large => 1,
            Mode::Fire => 2,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Mode::Small => "small",
            Mode::Large => "large",
            Mode::Fire => "fire",
        }
    }

    pub fn parse(s: &str) -> Option<Mode> {
        Mode::ALL.into_iter().find(|m| m.name() == s)
    }
}

/// Whether the episode goes on.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Dead,
    Won,
    Running,
}

impl Status {
    /// 0 dead, 1 win, 2 running, as the original reports it.
    pub fn code(self) -> u8 {
        match self {
            Status::Dead => 0,
            Status::Won => 1,
            Status::Running => 2,
        }
    }
}

const JUMP_TICKS: i32 = 7;
const JUMP_SPEED: f32 = -1.9;
const GRAVITY: f32 = 3.0;
const HALF_WIDTH: i32 = 4;

#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Mario {
    pub x: f32,
    pub y: f32,
    pub xa: f32,
    pub ya: f32,
    pub x_old: f32,
    pub y_old: f32,
    /// The cell as the original tracks it: `map_y` before the move, `map_x` after it.
    pub map_x: i32,
    pub map_y: i32,
    pub facing: i32,
    pub large: bool,
    pub fire: bool,
    pub on_ground: bool,
    pub was_on_ground: bool,
    pub may_jump: bool,
    pub ducking: bool,
    pub sliding: bool,
    pub jump_time: i32,
    pub x_jump_speed: f32,
    pub y_jump_speed: f32,
    /// SPEED was released on the last tick, so pressing it now throws a fireball.
    pub able_to_shoot: bool,
    pub height: i32,
    pub invulnerable_time: i32,
    pub status: Status,
    pub death_cause: Option<DeathCause>,
    /// The id of the shell he holds.
    pub carried: Option<u32>,
    pub keys: Buttons,
}

impl Mario {
    pub fn new(x: f32, y: f32, mode: Mode) -> Mario {
        let mut m = Mario {
            x,
            y,
            xa: 0.0,
            ya: 0.0,
            x_old: x,
            y_old: y,
            map_x: cell(x),
            map_y: cell(y),
            facing: 1,
            large: false,
            fire: false,
            on_ground: false,
            was_on_ground: false,
            may_jump: false,
            ducking: false,
            sliding: false,
            jump_time: 0,
            x_jump_speed: 0.0,
            y_jump_speed: 0.0,
            able_to_shoot: false,
            height: 24,
            invulnerable_time: 0,
            status: Status::Running,
            death_cause: None,
            carried: None,
            keys: Buttons::NONE,
        };
        m.set_mode(mode);
        m
    }

    pub fn mode(&self) -> Mode {
        match (self.large, self.fire) {
            (_, true) => Mode::Fire,
            (true, false) => Mode::Large,
            (false, false) => Mode::Small,
        }
    }

    fn set_mode(&mut self, mode: Mode) {
        self.large = mode != Mode::Small;
        self.fire = mode == Mode::Fire;
        self.update_height();
    }

    fn update_height(&mut self) {
        self.height = if self.large && !self.ducking { 24 } else { 12 };
    }

    /// Mario's own "may jump" flag: on the ground (or sliding) with JUMP released.
    pub fn may_jump(&self) -> bool {
        self.may_jump
    }

    pub fn carrying(&self) -> bool {
        self.carried.is_some()
    }

    pub(crate) fn hash_into(&self, h: &mut Fnv) {
        for v in [
            self.x,
            self.y,
            self.xa,
            self.ya,
            self.x_jump_speed,
            self.y_jump_speed,
        ] {
            h.f32(v);
        }
        for v in [
            self.map_x,
            self.map_y,
            self.facing,
            self.jump_time,
            self.height,
            self.invulnerable_time,
        ] {
            h.u32(v as u32);
        }
        let flags = [
            self.large,
            self.fire,
            self.on_ground,
            self.was_on_ground,
            self.may_jump,
            self.ducking,
            self.sliding,
            self.able_to_shoot,
        ];
        h.u32(flags.iter().fold(0, |a, &f| a << 1 | f as u32));
        h.u32(self.status.code() as u32);
        h.u32(self.carried.unwrap_or(0));
    }
}

impl World {
    /// The original `Sprite.tick()` for Mario.
    pub(crate) fn mario_tick(&mut self) {
        let m = &mut self.mario;
        m.x_old = m.x;
        m.y_old = m.y;
        m.map_y = cell(m.y);
        self.mario_move();
        self.mario.map_x = cell(self.mario.x);
    }

    fn mario_move(&mut self) {
        if self.mario.status != Status::Running {
            // The episode is over. Only a time-out, which strikes before Mario moves, leaves
            // a move in this tick: the first tick of the original's death animation
            // (`deathTime` 25 → 26: `ya += 2`, then `x += xa; y += ya`).
            if self.mario.death_cause == Some(DeathCause::TimeOut) {
                let m = &mut self.mario;
                m.ya += 2.0;
                m.x += m.xa;
                m.y += m.ya;
            }
            return;
        }
        let keys = self.mario.keys;
        let fireballs_on_screen = self.fireballs_on_screen;
        let m = &mut self.mario;
        if m.invulnerable_time > 0 {
            m.invulnerable_time -= 1;
        }
        m.was_on_ground = m.on_ground;
        let side_speed: f32 = if keys.has(Buttons::SPEED) { 1.2 } else { 0.6 };
        if m.on_ground {
            m.ducking = keys.has(Buttons::DOWN) && m.large;
        }
        if m.xa > 2.0 {
            m.facing = 1;
        }
        if m.xa < -2.0 {
            m.facing = -1;
        }

        let jump = keys.has(Buttons::JUMP);
        if jump || (m.jump_time < 0 && !m.on_ground && !m.sliding) {
            if m.jump_time < 0 {
                // Wall-jump: pushed off the wall for a few ticks, held or not.
                m.xa = m.x_jump_speed;
                m.ya = (-m.jump_time) as f32 * m.y_jump_speed;
                m.jump_time += 1;
            } else if m.on_ground && m.may_jump {
                m.x_jump_speed = 0.0;
                m.y_jump_speed = JUMP_SPEED;
                m.jump_time = JUMP_TICKS;
                m.ya = m.jump_time as f32 * m.y_jump_speed;
                m.on_ground = false;
                m.sliding = false;
            } else if m.sliding && m.may_jump {
                m.x_jump_speed = (-m.facing) as f32 * 6.0;
                m.y_jump_speed = -2.0;
                m.jump_time = -6;
                m.xa = m.x_jump_speed;
                m.ya = (-m.jump_time) as f32 * m.y_jump_speed;
                m.on_ground = false;
                m.sliding = false;
                m.facing = -m.facing;
            } else if m.jump_time > 0 {
                m.xa += m.x_jump_speed;
                m.ya = m.jump_time as f32 * m.y_jump_speed;
                m.jump_time -= 1;
            }
        } else {
            m.jump_time = 0;
        }

        let (left, right) = (keys.has(Buttons::LEFT), keys.has(Buttons::RIGHT));
        if left && !m.ducking {
            if m.facing == 1 {
                m.sliding = false;
            }
            m.xa -= side_speed;
            if m.jump_time >= 0 {
                m.facing = -1;
            }
        }
        if right && !m.ducking {
            if m.facing == -1 {
                m.sliding = false;
            }
            m.xa += side_speed;
            if m.jump_time >= 0 {
                m.facing = 1;
            }
        }
        if (!left && !right) || m.ducking || m.ya < 0.0 || m.on_ground {
            m.sliding = false;
        }

        let speed = keys.has(Buttons::SPEED);
        if speed && m.able_to_shoot && m.fire && fireballs_on_screen < 2 {
            let (fx, fy, facing) = (m.x + (m.facing * 6) as f32, m.y - 20.0, m.facing);
            let id = self.new_id();
            self.add_sprite(Sprite::fireball(id, fx, fy, facing));
            self.events.fireballs_thrown += 1;
        }
        let m = &mut self.mario;
        m.able_to_shoot = !speed;
        m.may_jump = (m.on_ground || m.sliding) && !jump;
        if m.xa.abs() < 0.5 {
            m.xa = 0.0;
        }
        m.update_height();
        if m.sliding {
            m.ya *= 0.5;
        }

        m.on_ground = false;
        let (xa, ya) = (m.xa, m.ya);
        self.mario_body_move(xa, 0.0);
        self.mario_body_move(0.0, ya);

        let (level_w, level_h) = (self.map.width, self.map.height);
        let (exit_x, exit_y) = self.level.exit();
        if self.mario.y > (level_h * CELL + CELL) as f32 {
            self.mario_die(DeathCause::Pit);
        }
        let m = &mut self.mario;
        if m.x < 0.0 {
            m.x = 0.0;
            m.xa = 0.0;
        }
        if m.map_x >= exit_x && m.map_y <= exit_y {
            m.x = ((exit_x + 1) * CELL) as f32;
            self.mario_win();
        }
        let m = &mut self.mario;
        if m.x > (level_w * CELL) as f32 {
            m.x = (level_w * CELL) as f32;
            m.xa = 0.0;
        }
        m.ya = damp(m.ya, 0.85);
        m.xa *= INERTIA;
        if !m.on_ground {
            m.ya += GRAVITY;
        }

        if let Some(id) = m.carried {
            let (cx, cy, facing) = (m.x + (m.facing * 8) as f32, m.y - 2.0, m.facing);
            let release = !keys.has(Buttons::SPEED);
            if release {
                self.mario.carried = None;
            }
            if let Some(slot) = self.find(id) {
                let shell = self.slot(slot);
                shell.x = cx;
                shell.y = cy;
                if release {
                    shell.carried = false;
                    shell.facing = facing;
                    shell.x += (facing * 8) as f32;
                }
            }
        }
    }

    /// The original `Mario.move(xa, ya)`: move by at most 8 px at a time against the map,
    /// collecting coins and bumping blocks that the probes touch. Returns false if blocked.
    /// The original `Mario.move(xa, ya)`: move by at most 8 px at a time against the map,
    /// collecting coins and bumping blocks that the probes touch. Returns false if
    /// blocked. Callers move along one axis at a time, as the original does.
    fn mario_body_move(&mut self, xa: f32, ya: f32) -> bool {
        debug_assert!(xa == 0.0 || ya == 0.0);
        if ya == 0.0 {
            self.mario_move_x(xa)
        } else {
            self.mario_move_y(ya)
        }
    }

    fn mario_move_x(&mut self, mut xa: f32) -> bool {
        while xa > 8.0 {
            if !self.mario_move_x(8.0) {
                return false;
            }
            xa -= 8.0;
        }
        while xa < -8.0 {
            if !self.mario_move_x(-8.0) {
                return false;
            }
            xa += 8.0;
        }
        if xa == 0.0 {
            return true;
        }
        let (x, y, height) = (self.mario.x, self.mario.y, self.mario.height);
        let own = (cell(x), cell(y));
        let w = HALF_WIDTH as f32;
        let col = cell(if xa > 0.0 { x + xa + w } else { x + xa - w });
        // Every probe counts: each may take a coin, and blocked at head, middle and feet
        // while in the air means sliding down a wall. A second probe of the same cell
        // finds what the first left and does nothing more, so it is skipped.
        let rows = [
            cell(y - height as f32),
            cell(y - (height / 2) as f32),
            own.1,
        ];
        let mut collide = false;
        let mut sliding = true;
        let mut last: Option<(i32, bool)> = None;
        for row in rows {
            let blocked = match last {
                Some((r, b)) if r == row => b,
                _ => self.mario_probe(own, (col, row), 0.0),
            };
            last = Some((row, blocked));
            collide |= blocked;
            sliding &= blocked;
        }
        self.mario.sliding = sliding;
        let m = &mut self.mario;
        if collide {
            m.x = if xa < 0.0 {
                (cell(x - w) * 16 + HALF_WIDTH) as f32
            } else {
                (trunc_i32((x + w) / 16.0 + 1.0) * 16 - HALF_WIDTH - 1) as f32
            };
            m.xa = 0.0;
            false
        } else {
            m.x += xa;
            true
        }
    }

    fn mario_move_y(&mut self, mut ya: f32) -> bool {
        while ya > 8.0 {
            if !self.mario_move_y(8.0) {
                return false;
            }
            ya -= 8.0;
        }
        while ya < -8.0 {
            if !self.mario_move_y(-8.0) {
                return false;
            }
            ya += 8.0;
        }
        let (x, y, height) = (self.mario.x, self.mario.y, self.mario.height);
        let own = (cell(x), cell(y));
        let w = HALF_WIDTH as f32;
        let (l, r) = (cell(x - w), cell(x + w));
        let collide = if ya > 0.0 {
            // Landing: the feet row counts only what blocks from every side, the row
            // below also jump-through tops. Repeats of a cell are skipped as above.
            let (row, below) = (cell(y + ya), cell(y + ya + 1.0));
            self.mario_probe(own, (l, row), 0.0)
                || (r != l && self.mario_probe(own, (r, row), 0.0))
                || self.mario_probe(own, (l, below), ya)
                || (r != l && self.mario_probe(own, (r, below), ya))
        } else {
            let row = cell(y + ya - height as f32);
            let m = own.0;
            self.mario_probe(own, (m, row), ya)
                || (l != m && self.mario_probe(own, (l, row), ya))
                || (r != m && r != l && self.mario_probe(own, (r, row), ya))
        };
        let m = &mut self.mario;
        if collide {
            if ya < 0.0 {
                m.y = (cell(y - height as f32) * 16 + height) as f32;
                m.jump_time = 0;
                m.ya = 0.0;
            } else {
                m.y = (trunc_i32((y - 1.0) / 16.0 + 1.0) * 16 - 1) as f32;
                m.on_ground = true;
            }
            false
        } else {
            m.y += ya;
            true
        }
    }

    /// The original `Mario.isBlocking`: is the cell solid for Mario, with the side
    /// effects of touching it (a coin is taken, a block hit from below is bumped).
    /// `own` is the cell of Mario's position, which never blocks him.
    #[inline(always)]
    fn mario_probe(&mut self, own: (i32, i32), at: (i32, i32), ya: f32) -> bool {
        if at == own {
            return false;
        }
        let (cx, cy) = at;
        let tile = self.tile(cx, cy);
        let blocking = tile.blocks(ya);
        if tile == Tile::Coin {
            self.gain_coin();
            self.set_tile(cx, cy, Tile::Empty);
        }
        if blocking && ya < 0.0 {
            let large = self.mario.large;
            self.bump(cx, cy, large);
        }
        blocking
    }

    pub(crate) fn gain_coin(&mut self) {
        self.totals.coins += 1;
        self.events.coins += 1;
    }

    /// Mario lands on a creature (or a bullet bill): he bounces up from its middle.
    pub(crate) fn mario_stomp(&mut self, target_y: f32) {
        if self.mario.status == Status::Dead {
            return;
        }
        self.count_stomp();
        self.stomp_bounce(target_y);
    }

    /// Where the original's `stomp` pays its points: only while Mario is alive.
    fn count_stomp(&mut self) {
        self.totals.stomps += 1;
        self.events.stomps += 1;
    }

    fn stomp_bounce(&mut self, target_y: f32) {
        let dy = target_y - self.mario.y;
        self.mario_body_move(0.0, dy);
        let m = &mut self.mario;
        m.map_y = trunc_i32(m.y) / 16;
        m.x_jump_speed = 0.0;
        m.y_jump_speed = JUMP_SPEED;
        m.jump_time = JUMP_TICKS + 1;
        m.ya = m.jump_time as f32 * m.y_jump_speed;
        m.on_ground = false;
        m.sliding = false;
        m.invulnerable_time = 1;
    }

    /// Mario lands on a shell: he picks it up if SPEED is held and it is at rest,
    /// otherwise he bounces off it.
    pub(crate) fn mario_stomp_shell(&mut self, shell: &mut Sprite) {
        if self.mario.status == Status::Dead {
            return;
        }
        self.count_stomp();
        if self.mario.keys.has(Buttons::SPEED) && shell.facing == 0 {
            self.mario.carried = Some(shell.id);
            shell.carried = true;
        } else {
            self.stomp_bounce(shell.y - (shell.height / 2) as f32);
        }
    }

    /// Mario walks into a shell at rest: he picks it up with SPEED held, else kicks it.
    pub(crate) fn mario_kick(&mut self, shell: &mut Sprite) {
        if self.mario.keys.has(Buttons::SPEED) {
            self.mario.carried = Some(shell.id);
            shell.carried = true;
        } else {
            self.mario.invulnerable_time = 1;
        }
    }

    /// Touched by something harmful: lose power, or die if small.
    pub(crate) fn mario_hurt(&mut self) {
        if self.mario.status == Status::Dead || self.mario.invulnerable_time > 0 {
            return;
        }
        self.totals.hurts += 1;
        self.events.hurts += 1;
        if self.mario.large {
            let mode = if self.mario.fire {
                Mode::Large
            } else {
                Mode::Small
            };
            self.mario.set_mode(mode);
            self.mario.invulnerable_time = 32;
        } else {
            self.mario_die(DeathCause::Enemy);
        }
    }

    pub(crate) fn mario_die(&mut self, cause: DeathCause) {
        self.mario.status = Status::Dead;
        self.mario.death_cause = Some(cause);
        self.events.death = Some(cause);
    }

    fn mario_win(&mut self) {
        self.mario.status = Status::Won;
        self.events.win = true;
    }

    pub(crate) fn mario_eat(&mut self, item: SpriteKind) {
        if self.mario.status == Status::Dead {
            return;
        }
        match item {
            SpriteKind::Mushroom => {
                if self.mario.large {
                    self.gain_coin();
                } else {
                    self.mario.set_mode(Mode::Large);
                }
                self.totals.mushrooms += 1;
                self.events.mushrooms += 1;
            }
            SpriteKind::FireFlower => {
                if self.mario.fire {
                    self.gain_coin();
                } else {
                    self.mario.set_mode(Mode::Fire);
                }
                self.totals.flowers += 1;
                self.events.flowers += 1;
            }
            SpriteKind::OneUp => {
                self.totals.one_ups += 1;
                self.events.one_ups += 1;
            }
            SpriteKind::GreenMushroom => self.mario_hurt(),
            _ => {}
        }
    }
}
