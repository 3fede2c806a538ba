//! The world: a level in play, Mario, the sprites, and the per-tick order of the
//! original `LevelScene.tick()` (engine-facts §2, §4.7).

use std::ops::Range;
use std::sync::{Arc, OnceLock};

use super::buttons::Buttons;
use super::creatures::{Surroundings, flower_move};
use super::events::{DeathCause, TickEvents, Totals};
use super::generator::JavaRandom;
use super::level::{CELL, Level, read_index, trunc_i32, write_index};
use super::mario::{Mario, Mode, Status};
use super::observation::FIELD;
use super::sprite::{NO_TEMPLATE, Sprite, SpriteKind};
use super::tile::Tile;

/// The camera window of the original, which also decides what spawns: 320×240 px.
pub const VIEW_WIDTH: i32 = 320;
pub const VIEW_HEIGHT: i32 = 240;

/// Ticks per game-second of the original clock.
pub const TICKS_PER_SECOND: u32 = 15;

/// How an episode starts.
#[derive(Copy, Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WorldConfig {
    pub mode: Mode,
    /// Ticks until a time-out death; 0 means no limit.
    pub time_limit: u32,
    /// Mario's pixel start (centre x, feet y); `None` uses the level's start cell.
    pub start: Option<(f32, f32)>,
    /// The seed of the world's own randomness: the original `LevelScene`'s
    /// `java.util.Random`, which decides whether a bumped power-up block gives a green
    /// mushroom at difficulty > 4 (one draw per bump of such a block, at any difficulty).
    /// The benchmark starts it from 0 for every episode, so 0 plays its episodes.
    pub seed: i64,
    /// The level's difficulty, for that same rule.
    pub difficulty: u32,
}

impl Default for WorldConfig {
    fn default() -> Self {
        WorldConfig {
            mode: Mode::Fire,
            time_limit: 200 * TICKS_PER_SECOND,
            start: None,
            seed: 0,
            difficulty: 0,
        }
    }
}

/// Where a sprite sits while the tick runs: in the list, or among those added this tick.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Slot {
    Main(usize),
    New(usize),
}

/// A spawn point's life: killed for good, when it was last in view, and whether the
/// creature it made is still in the list.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct TemplateState {
    pub dead: bool,
    /// The last tick it was in the spawn window, written when it leaves the window:
    /// while it is in there, that is every tick (see [`World::last_visible`]).
    pub last_visible: i32,
    pub live: bool,
}

/// A running episode. Cloning it takes a full snapshot that steps on independently.
#[derive(Clone, Debug)]
pub struct World {
    pub(crate) level: Arc<Level>,
    pub(crate) map: Map,
    /// Coins left in each multi-coin block, parallel to `level.block_coins()`.
    pub(crate) block_coins_left: Vec<u8>,
    pub(crate) templates: Vec<TemplateState>,
    pub(crate) mario: Mario,
    /// The sprites in reverse update order: the original updates the newest first, and
    /// Mario (kept apart here) last.
    pub(crate) sprites: Vec<Sprite>,
    pub(crate) added: Vec<Sprite>,
    pub(crate) shells_to_check: Vec<Slot>,
    pub(crate) fireballs_to_check: Vec<Slot>,
    /// The columns the last spawn pass covered (see [`World::spawn_in_view`]).
    pub(crate) spawn_window: Range<usize>,
    /// The sprite taken out of the list while it moves, so that loops over the list skip it.
    pub(crate) current: Option<usize>,
    pub(crate) next_id: u32,
    pub(crate) tick_count: i32,
    pub(crate) ticks: u32,
    pub(crate) time_left: i32,
    pub(crate) time_limited: bool,
    pub(crate) cam_x: f32,
    pub(crate) view_height: i32,
    pub(crate) fireballs_on_screen: u32,
    pub(crate) difficulty: u32,
    pub(crate) bump_random: JavaRandom,
    pub(crate) totals: Totals,
    pub(crate) events: TickEvents,
    /// Blocks bumped in the last few ticks, for drawing (x, y, tick).
    pub(crate) bumps: [(i32, i32, i32); 4],
}

impl World {
    pub fn new(level: Arc<Level>, config: &WorldConfig) -> World {
        let height = level.height();
        let (sx, sy) = config.start.unwrap_or_else(|| {
            let (cx, cy) = level.start();
            ((cx * CELL) as f32, (cy * CELL) as f32)
        });
        let time_left = config.time_limit.min(i32::MAX as u32) as i32;
        World {
            map: Map::new(&level),
            block_coins_left: level.block_coins().iter().map(|b| b.coins).collect(),
            templates: vec![
                TemplateState {
                    dead: false,
                    last_visible: -1,
                    live: false
                };
                level.enemies().len()
            ],
            mario: Mario::new(sx, sy, config.mode),
            sprites: Vec::with_capacity(64),
            added: Vec::with_capacity(32),
            shells_to_check: Vec::with_capacity(8),
            fireballs_to_check: Vec::with_capacity(8),
            spawn_window: 0..0,
            current: None,
            next_id: 0,
            tick_count: 0,
            ticks: 0,
            time_left,
            time_limited: config.time_limit > 0,
            cam_x: 0.0,
            view_height: VIEW_HEIGHT.max(height as i32 * CELL),
            fireballs_on_screen: 0,
            difficulty: config.difficulty,
            bump_random: JavaRandom::new(config.seed),
            totals: Totals::default(),
            events: TickEvents::default(),
            bumps: [(0, 0, i32::MIN); 4],
            level,
        }
    }

    /// Advance one tick (1/24 s of play) with these buttons held. After the episode has
    /// ended this changes nothing and reports nothing.
    pub fn step(&mut self, keys: Buttons) -> TickEvents {
        self.events = TickEvents::default();
        if self.mario.status != Status::Running {
            return self.events;
        }
        self.mario.keys = keys;
        self.ticks += 1;
        if self.time_limited {
            self.time_left -= 1;
            if self.time_left == 0 {
                self.mario_die(DeathCause::TimeOut);
            }
        }
        self.update_camera();
        self.cull_sprites();
        self.tick_count += 1;
        self.spawn_in_view();
        self.move_sprites();
        self.mario_tick();
        for i in (0..self.sprites.len()).rev() {
            if self.may_touch_mario(&self.sprites[i]) {
                self.with_sprite(i, |w, s| w.sprite_collide(s));
            }
        }
        self.check_shells();
        self.check_fireballs();
        self.end_tick();
        self.events
    }

    /// Whether a sprite is near enough to Mario for its contact check to do anything:
    /// every check needs |dx| < 16 and an overlap in height.
    #[inline(always)]
    fn may_touch_mario(&self, s: &Sprite) -> bool {
        let (dx, dy) = (self.mario.x - s.x, self.mario.y - s.y);
        dx > -16.0 && dx < 16.0 && dy > -(s.height as f32) && dy < self.mario.height as f32
    }

    /// Every sprite's `tick()`, in update order. Most sprites only need the map and
    /// Mario's position and move in place; a shell can bump blocks, which changes the
    /// world around it, so it is taken out of the list while it moves.
    fn move_sprites(&mut self) {
        for i in (0..self.sprites.len()).rev() {
            if self.sprites[i].is_shell() {
                self.with_sprite(i, |w, s| w.sprite_move(s, Slot::Main(i)));
            } else {
                let mut around = Surroundings {
                    map: &self.map,
                    mario_x: self.mario.x,
                    fireballs_to_check: &mut self.fireballs_to_check,
                };
                around.sprite_move(&mut self.sprites[i], Slot::Main(i));
            }
        }
    }

    /// Run `f` on sprite `i` taken out of the list, then put it back.
    #[inline]
    pub(crate) fn with_sprite(&mut self, i: usize, f: impl FnOnce(&mut World, &mut Sprite)) {
        let mut s = self.sprites[i];
        self.current = Some(i);
        f(self, &mut s);
        self.current = None;
        self.sprites[i] = s;
    }

    fn update_camera(&mut self) {
        let max = (self.map.width * CELL - VIEW_WIDTH) as f32;
        let mut cam = self.mario.x - 160.0;
        if cam < 0.0 {
            cam = 0.0;
        }
        if cam > max {
            cam = max;
        }
        self.cam_x = cam;
    }

    /// Schedule sprites far outside the view for removal and count the fireballs in it.
    fn cull_sprites(&mut self) {
        self.fireballs_on_screen = 0;
        let (cam, vw, vh) = (self.cam_x, VIEW_WIDTH as f32, self.view_height as f32);
        for s in self.sprites.iter_mut().rev() {
            let xd = s.x - cam;
            let yd = s.y;
            if xd < -64.0 || xd > vw + 64.0 || yd < -64.0 || yd > vh + 64.0 {
                s.removed = true;
            } else if s.kind == SpriteKind::Fireball {
                self.fireballs_on_screen += 1;
            }
        }
    }

    /// Spawn creatures whose cells have just come into view, and fire cannons. The
    /// original visits every cell of the window, column by column, top to bottom, and a
    /// spawn point spawns only if it was not in the window on the previous tick; so only
    /// the columns that have just come into view can spawn, and of the rest only cannons
    /// do anything. Both are visited here in the original's order.
    fn spawn_in_view(&mut self) {
        let x0 = trunc_i32(self.cam_x) / CELL - 1;
        let x1 = trunc_i32(self.cam_x + VIEW_WIDTH as f32) / CELL + 1;
        let window = self.level.columns_within(x0, x1);
        let previous = std::mem::replace(&mut self.spawn_window, window.clone());
        // Spawn points leaving the window were last in it on the previous tick.
        let (gone_left, gone_right) = outside(&previous, &window);
        for t in (self.level.enemies_in(gone_left)).chain(self.level.enemies_in(gone_right)) {
            self.templates[t].last_visible = self.tick_count - 1;
        }
        // Indexes rather than borrows of the level (whose `Arc` is not cloned: that is
        // two atomic operations a tick), so that spawning may change the world.
        let (new_left, new_right) = outside(&window, &previous);
        let mut spawns = (self.level.enemies_in(new_left))
            .chain(self.level.enemies_in(new_right))
            .peekable();
        let mut cannons = self.level.cannons_in(window).peekable();
        loop {
            let enemies = self.level.enemies();
            let (x, y) = match cannons.peek() {
                Some(&c) => self.level.cannons()[c],
                None => (i32::MAX, i32::MAX),
            };
            match spawns.peek() {
                Some(&t) if (enemies[t].x, enemies[t].y) < (x, y) => {
                    spawns.next();
                    self.spawn_from(t);
                }
                _ if cannons.next().is_some() => {
                    if (self.tick_count - x * 2) % 100 == 0 {
                        self.fire_cannon(x, y);
                    }
                }
                _ => break,
            }
        }
    }

    /// −1 if column `x` is more than a cell right of Mario, +1 if more than a cell left.
    fn direction_to_mario(&self, x: i32) -> i32 {
        let centre = (x * CELL + 8) as f32;
        if centre > self.mario.x + CELL as f32 {
            -1
        } else if centre < self.mario.x - CELL as f32 {
            1
        } else {
            0
        }
    }

    /// A spawn point that has just come into view makes its creature, unless that one
    /// is still about or was killed.
    fn spawn_from(&mut self, t: usize) {
        let state = self.templates[t];
        if state.live || state.dead {
            return;
        }
        let spawn = self.level.enemies()[t];
        let dir = self.direction_to_mario(spawn.x);
        let id = self.new_id();
        let (cx, cy) = (spawn.x * CELL, spawn.y * CELL);
        let mut s = match spawn.kind {
            super::level::EnemyKind::Flower => {
                let mut f = Sprite::flower(id, (cx + 15) as f32, (cy + 24) as f32);
                for _ in 0..4 {
                    flower_move(&mut f, self.mario.x);
                }
                f
            }
            super::level::EnemyKind::WaveGoomba => Sprite::enemy(
                id,
                spawn.kind,
                (cx + 8) as f32,
                (cy + 15 - 3 * CELL) as f32,
                dir,
            ),
            kind => Sprite::enemy(id, kind, (cx + 8) as f32, (cy + 15) as f32, dir),
        };
        s.template = t as u16;
        self.templates[t].live = true;
        self.add_sprite(s);
    }

    /// A cannon whose turn it is fires at Mario, unless he stands in front of it.
    fn fire_cannon(&mut self, x: i32, y: i32) {
        let dir = self.direction_to_mario(x);
        if dir != 0 {
            let bill = Sprite::bullet_bill(
                self.new_id(),
                (x * CELL + 8 + dir * 8) as f32,
                (y * CELL + 15) as f32,
                dir,
            );
            self.add_sprite(bill);
        }
    }

    /// The last tick on which spawn point `t` was in the spawn window (−1 for never).
    fn last_visible(&self, t: usize) -> i32 {
        let x = self.level.enemies()[t].x as usize;
        if self.spawn_window.contains(&x) {
            self.tick_count
        } else {
            self.templates[t].last_visible
        }
    }

    pub(crate) fn new_id(&mut self) -> u32 {
        self.next_id = self.next_id.wrapping_add(1);
        self.next_id
    }

    /// The original's `addSprite`: the newcomer moves once at once and joins the list at
    /// the end of the tick, ahead of everything already there.
    pub(crate) fn add_sprite(&mut self, mut s: Sprite) {
        let slot = Slot::New(self.added.len());
        self.sprite_move(&mut s, slot);
        self.added.push(s);
    }

    fn end_tick(&mut self) {
        if self.sprites.iter().any(|s| s.removed) {
            let templates = &mut self.templates;
            self.sprites.retain(|s| {
                if s.removed && s.template != NO_TEMPLATE {
                    templates[s.template as usize].live = false;
                }
                !s.removed
            });
        }
        // Newcomers go to the front of the update order, in the order they were added.
        while let Some(mut s) = self.added.pop() {
            if s.removed {
                if s.template != NO_TEMPLATE {
                    self.templates[s.template as usize].live = false;
                }
                continue;
            }
            s.removed = false;
            self.sprites.push(s);
        }
        self.shells_to_check.clear();
        self.fireballs_to_check.clear();
    }

    /// The sprite in a slot, wherever it sits this tick.
    pub(crate) fn slot(&mut self, slot: Slot) -> &mut Sprite {
        match slot {
            Slot::Main(i) => &mut self.sprites[i],
            Slot::New(i) => &mut self.added[i],
        }
    }

    /// The slot of the sprite with this id, if it is still around.
    pub(crate) fn find(&self, id: u32) -> Option<Slot> {
        if let Some(i) = self.sprites.iter().position(|s| s.id == id) {
            return Some(Slot::Main(i));
        }
        self.added.iter().position(|s| s.id == id).map(Slot::New)
    }

    #[inline(always)]
    pub(crate) fn tile(&self, x: i32, y: i32) -> Tile {
        self.map.tile(x, y)
    }

    pub(crate) fn set_tile(&mut self, x: i32, y: i32, t: Tile) {
        self.map.set(x, y, t);
    }

    // ----- read access for observers, renderers and tests -----

    pub fn level(&self) -> &Arc<Level> {
        &self.level
    }

    pub fn mario(&self) -> &Mario {
        &self.mario
    }

    /// The sprites in the original's update order (newest first).
    pub fn sprites(&self) -> impl DoubleEndedIterator<Item = &Sprite> {
        self.sprites.iter().rev()
    }

    /// The map as it is now, with edge rules of [`Level::tile`].
    pub fn tile_at(&self, x: i32, y: i32) -> Tile {
        self.tile(x, y)
    }

    pub fn status(&self) -> Status {
        self.mario.status
    }

    pub fn is_over(&self) -> bool {
        self.mario.status != Status::Running
    }

    /// Ticks played this episode.
    pub fn ticks(&self) -> u32 {
        self.ticks
    }

    /// Ticks left before a time-out (`None` without a limit).
    pub fn time_left(&self) -> Option<u32> {
        self.time_limited.then_some(self.time_left.max(0) as u32)
    }

    pub fn camera_x(&self) -> f32 {
        self.cam_x
    }

    pub fn totals(&self) -> &Totals {
        &self.totals
    }

    /// What the last tick did.
    pub fn last_events(&self) -> &TickEvents {
        &self.events
    }

    /// Blocks bumped recently, as (x, y, ticks ago), for drawing.
    pub fn recent_bumps(&self) -> impl Iterator<Item = (i32, i32, i32)> + '_ {
        self.bumps
            .iter()
            .filter(|b| b.2 != i32::MIN)
            .map(|&(x, y, t)| (x, y, self.tick_count - t))
    }

    pub(crate) fn record_bump(&mut self, x: i32, y: i32) {
        self.bumps.rotate_right(1);
        self.bumps[0] = (x, y, self.tick_count);
    }

    /// A hash of everything that decides what happens next, for determinism checks.
    pub fn state_hash(&self) -> u64 {
        let mut h = Fnv::new();
        self.mario.hash_into(&mut h);
        for s in &self.sprites {
            h.u32(s.id);
            h.u32(s.kind.code() as u32);
            for v in [s.x, s.y, s.xa, s.ya, s.y_start, s.wave_sin] {
                h.f32(v);
            }
            for v in [s.facing, s.dead_time, s.life, s.rest_time, s.wave_ticks] {
                h.u32(v as u32);
            }
            h.u32(
                s.on_ground as u32
                    | (s.winged as u32) << 1
                    | (s.dead as u32) << 2
                    | (s.carried as u32) << 3,
            );
        }
        for t in &self.map.tiles {
            h.u32(*t as u32);
        }
        for c in &self.block_coins_left {
            h.u32(*c as u32);
        }
        for (i, t) in self.templates.iter().enumerate() {
            h.u32(t.dead as u32 | (t.live as u32) << 1);
            h.u32(self.last_visible(i) as u32);
        }
        h.u32(self.tick_count as u32);
        h.u32(self.time_left as u32);
        h.0
    }
}

/// The map as play has changed it (coins taken, bricks broken, blocks spent),
/// column-major like the level's, with its size kept here for quick lookups.
#[derive(Clone, Debug)]
pub(crate) struct Map {
    tiles: Vec<Tile>,
    /// The observation's scene code of each tile, kept beside the map: column by column,
    /// each padded with a field's height of zeros above and below, so that a column of
    /// the receptive field is one fixed-size copy. Made at the first observation, so
    /// that an episode nobody observes does not pay for it.
    scene_codes: OnceLock<Vec<i8>>,
    pub width: i32,
    pub height: i32,
}

impl Map {
    fn new(level: &Level) -> Map {
        Map {
            tiles: level.tiles().to_vec(),
            scene_codes: OnceLock::new(),
            width: level.width() as i32,
            height: level.height() as i32,
        }
    }

    /// The tile at (x, y) with the edge rules of [`Level::tile`].
    #[inline(always)]
    pub fn tile(&self, x: i32, y: i32) -> Tile {
        let Some(i) = read_index(x, y, self.width, self.height) else {
            return Tile::Empty;
        };
        debug_assert!(i < self.tiles.len());
        // SAFETY: `read_index` stays below `width * height`, the length of `tiles`
        // (`Map::new` copies a level, which is never empty, and nothing resizes it). The
        // probes of every move go through this lookup.
        unsafe { *self.tiles.get_unchecked(i) }
    }

    /// Whether the cell blocks a body moving with vertical speed `ya`.
    #[inline(always)]
    pub fn blocking(&self, x: i32, y: i32, ya: f32) -> bool {
        self.tile(x, y).blocks(ya)
    }

    /// Writes outside the map change nothing.
    pub fn set(&mut self, x: i32, y: i32, t: Tile) {
        if let Some(i) = write_index(x, y, self.width, self.height) {
            self.tiles[i] = t;
            if let Some(codes) = self.scene_codes.get_mut() {
                let stride = self.height + 2 * FIELD as i32;
                codes[(x * stride + FIELD as i32 + y) as usize] = t.scene_code_z1();
            }
        }
    }

    /// The scene codes of columns `x0..x0 + out.len()`, which lie in the map, rows
    /// `y0..y0 + FIELD`; rows off the map read 0.
    pub fn copy_scene_columns(&self, x0: i32, y0: i32, out: &mut [[i8; FIELD]]) {
        let f = FIELD as i32;
        if y0 < -f || y0 > self.height {
            // Far above or below the map: nothing of it in view.
            out.fill([0; FIELD]);
            return;
        }
        debug_assert!(x0 >= 0 && x0 as usize + out.len() <= self.width as usize);
        let stride = (self.height + 2 * f) as usize;
        let codes = self
            .scene_codes
            .get_or_init(|| padded_scene_codes(&self.tiles, self.height as usize, stride));
        let mut start = x0 as usize * stride + (f + y0) as usize;
        for column in out {
            column.copy_from_slice(&codes[start..start + FIELD]);
            start += stride;
        }
    }
}

/// The parts of `a` left and right of `b`.
fn outside(a: &Range<usize>, b: &Range<usize>) -> (Range<usize>, Range<usize>) {
    let left = a.start..b.start.clamp(a.start, a.end);
    let right = b.end.clamp(a.start, a.end)..a.end;
    (left, right)
}

/// Scene codes of the column-major `tiles` (columns of `height`), column by column,
/// each column padded with `FIELD` zeros at both ends (`stride` codes a column).
fn padded_scene_codes(tiles: &[Tile], height: usize, stride: usize) -> Vec<i8> {
    let mut codes = vec![0; tiles.len() / height * stride];
    for (padded, column) in codes
        .chunks_exact_mut(stride)
        .zip(tiles.chunks_exact(height))
    {
        for (code, tile) in padded[FIELD..].iter_mut().zip(column) {
            *code = tile.scene_code_z1();
        }
    }
    codes
}

/// 64-bit FNV-1a, enough to tell states apart in tests.
pub(crate) struct Fnv(pub u64);

impl Fnv {
    pub fn new() -> Fnv {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    pub fn u32(&mut self, v: u32) {
        for b in v.to_le_bytes() {
            self.0 = (self.0 ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }
    pub fn f32(&mut self, v: f32) {
        self.u32(v.to_bits());
    }
}
