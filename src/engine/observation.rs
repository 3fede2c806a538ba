//! What an agent sees, computed on demand (engine-facts §7): the 19×19 grid around
//! Mario's feet cell at zoom level 1, the list of creatures, and Mario's own state.

use super::mario::{Mode, Status};
use super::sprite::SpriteKind;
use super::world::{TICKS_PER_SECOND, World};

/// Side of the receptive field.
pub const FIELD: usize = 19;
/// Mario's row and column in it.
pub const EGO: usize = 9;

/// A creature in view, relative to Mario in pixels (the original `getEnemiesFloatPos`).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct SeenEnemy {
    /// The original kind code (80 goomba, 13 shell, 84 bullet bill, …).
    pub kind: i32,
    pub dx: f32,
    pub dy: f32,
}

/// Mario's state (the original `getMarioState`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct MarioState {
    pub status: Status,
    pub mode: Mode,
    pub on_ground: bool,
    pub may_jump: bool,
    pub able_to_shoot: bool,
    pub carrying: bool,
    pub kills: u32,
    pub kills_by_fire: u32,
    pub kills_by_stomp: u32,
    pub kills_by_shell: u32,
    /// Game-seconds left (ticks / 15), or `u32::MAX` without a limit.
    pub time_left: u32,
}

/// A reusable observation buffer: `World::observe` overwrites it without allocating
/// once the enemy list has grown to its working size. The grids are stored column by
/// column (the map's own order, so filling them is a copy per column); read them with
/// [`Observation::scene`] and [`Observation::sprite`].
#[derive(Clone, Debug, PartialEq)]
pub struct Observation {
    /// Scene codes, `[column][row]`, Mario's feet cell at `[EGO][EGO]`.
    pub scene_columns: [[i8; FIELD]; FIELD],
    /// Sprite codes at their cells (80 stompable, 93 not, 2 mushroom, 3 flower, 25
    /// fireball), `[column][row]`.
    pub sprite_columns: [[i8; FIELD]; FIELD],
    pub enemies: Vec<SeenEnemy>,
    pub mario: MarioState,
    pub mario_x: f32,
    pub mario_y: f32,
}

impl Default for Observation {
    fn default() -> Self {
        Observation {
            scene_columns: [[0; FIELD]; FIELD],
            sprite_columns: [[0; FIELD]; FIELD],
            enemies: Vec::with_capacity(32),
            mario: MarioState {
                status: Status::Running,
                mode: Mode::Small,
                on_ground: false,
                may_jump: false,
                able_to_shoot: false,
                carrying: false,
                kills: 0,
                kills_by_fire: 0,
                kills_by_stomp: 0,
                kills_by_shell: 0,
                time_left: 0,
            },
            mario_x: 0.0,
            mario_y: 0.0,
        }
    }
}

impl Observation {
    /// The scene code at `row`, `col` of the field.
    #[inline(always)]
    pub fn scene(&self, row: usize, col: usize) -> i8 {
        self.scene_columns[col][row]
    }

    /// The sprite code at `row`, `col` of the field (0 for none).
    #[inline(always)]
    pub fn sprite(&self, row: usize, col: usize) -> i8 {
        self.sprite_columns[col][row]
    }

    /// The merged grid cell: a sprite code where there is one, else the scene code.
    pub fn merged(&self, row: usize, col: usize) -> i8 {
        match self.sprite(row, col) {
            0 => self.scene(row, col),
            s => s,
        }
    }
}

impl World {
    /// Fill `obs` with what Mario sees now.
    pub fn observe(&self, obs: &mut Observation) {
        self.observe_scene(&mut obs.scene_columns);
        self.observe_sprites(&mut obs.sprite_columns);
        self.observe_enemies(&mut obs.enemies);
        obs.mario = self.mario_state();
        obs.mario_x = self.mario.x;
        obs.mario_y = self.mario.y;
    }

    /// The scene grid. Cells outside the map, and columns past the exit, read 0.
    pub fn observe_scene(&self, columns: &mut [[i8; FIELD]; FIELD]) {
        let last_col = (self.level.exit().0).min(self.map.width - 1);
        let (mx, my) = (self.mario.map_x, self.mario.map_y);
        let first = mx - EGO as i32;
        // The field's columns that show the map: from column 0 to `last_col`.
        let shown = |x: i32| (x - first).clamp(0, FIELD as i32) as usize;
        let (lo, hi) = (shown(0), shown(last_col + 1).max(shown(0)));
        columns[..lo].fill([0; FIELD]);
        columns[hi..].fill([0; FIELD]);
        let y0 = my - EGO as i32;
        self.map
            .copy_scene_columns(first + lo as i32, y0, &mut columns[lo..hi]);
    }

    /// The sprite grid: each live sprite at its cell.
    pub fn observe_sprites(&self, columns: &mut [[i8; FIELD]; FIELD]) {
        *columns = [[0; FIELD]; FIELD];
        let (mx, my) = (self.mario.map_x, self.mario.map_y);
        for s in self.sprites.iter() {
            if s.is_dying() {
                continue;
            }
            let c = s.map_x - mx + EGO as i32;
            let r = s.map_y - my + EGO as i32;
            if (0..FIELD as i32).contains(&c) && (0..FIELD as i32).contains(&r) {
                columns[c as usize][r as usize] = s.kind.code_z1();
            }
        }
    }

    /// Live creatures and shells relative to Mario, in the original's list order. Unlike
    /// the original (which leaves it out), the wave goomba is listed: it is a creature.
    pub fn observe_enemies(&self, out: &mut Vec<SeenEnemy>) {
        out.clear();
        for s in self.sprites.iter().rev() {
            if s.is_dying() || !s.kind.is_creature() {
                continue;
            }
            out.push(SeenEnemy {
                kind: s.kind.code(),
                dx: s.x - self.mario.x,
                dy: s.y - self.mario.y,
            });
        }
    }

    pub fn mario_state(&self) -> MarioState {
        let t = &self.totals;
        MarioState {
            status: self.mario.status,
            mode: self.mario.mode(),
            on_ground: self.mario.on_ground,
            may_jump: self.mario.may_jump,
            able_to_shoot: self.mario.able_to_shoot,
            carrying: self.mario.carried.is_some(),
            kills: t.kills,
            kills_by_fire: t.kills_by_fire,
            kills_by_stomp: t.kills_by_stomp,
            kills_by_shell: t.kills_by_shell,
            time_left: if self.time_limited {
                self.time_left.max(0) as u32 / TICKS_PER_SECOND
            } else {
                u32::MAX
            },
        }
    }

    /// Whether Mario could throw a fireball by pressing SPEED now: fire mode, SPEED
    /// released on the last tick, and fewer than two fireballs in view.
    pub fn can_shoot(&self) -> bool {
        let in_view = || {
            self.sprites
                .iter()
                .filter(|s| {
                    s.kind == SpriteKind::Fireball
                        && !s.removed
                        && (s.x - self.cam_x) >= -64.0
                        && (s.x - self.cam_x) <= (super::world::VIEW_WIDTH + 64) as f32
                })
                .count()
        };
        self.mario.fire && self.mario.able_to_shoot && in_view() < 2
    }

    /// The scene code of map cell (x, y) as the observation reports it: 0 outside the
    /// map and in columns past the exit.
    #[inline]
    pub fn scene_code_at(&self, x: i32, y: i32) -> i8 {
        let last_col = (self.level.exit().0).min(self.map.width - 1);
        if x < 0 || x > last_col || y < 0 || y >= self.map.height {
            return 0;
        }
        self.tile(x, y).scene_code_z1()
    }

    /// Mario's feet cell as the observation centres it.
    pub fn mario_cell(&self) -> (i32, i32) {
        (self.mario.map_x, self.mario.map_y)
    }

    /// Mario's position in pixels.
    pub fn mario_pos(&self) -> (f32, f32) {
        (self.mario.x, self.mario.y)
    }
}
