//! Everything in the world that moves, apart from Mario: creatures, shells, fireballs,
//! bullet bills and items. One plain struct serves every kind, so the list is a `Vec`
//! of `Copy` values that a snapshot clones in one go.

use super::level::{EnemyKind, cell};

/// What a sprite is.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum SpriteKind {
    Enemy(EnemyKind),
    /// A koopa's shell; `red` only changes its colour.
    Shell {
        red: bool,
    },
    Fireball,
    BulletBill,
    Mushroom,
    FireFlower,
    /// The harmful mushroom that may come out of a block at difficulty 5 and above.
    GreenMushroom,
    /// A 1-up mushroom from a 1-up block.
    OneUp,
}

impl SpriteKind {
    /// The original engine's kind code (`Sprite.KIND_*`).
    pub fn code(self) -> i32 {
        match self {
            SpriteKind::Enemy(e) => e.code(),
            SpriteKind::Shell { .. } => 13,
            SpriteKind::Fireball => 25,
            SpriteKind::BulletBill => 84,
            SpriteKind::Mushroom => 2,
            SpriteKind::FireFlower => 3,
            SpriteKind::GreenMushroom => 9,
            SpriteKind::OneUp => 9,
        }
    }

    /// A creature, in the sense of the agent's features: not an item or a fireball.
    pub fn is_creature(self) -> bool {
        matches!(
            self,
            SpriteKind::Enemy(_) | SpriteKind::Shell { .. } | SpriteKind::BulletBill
        )
    }

    /// Zoom level 1 enemy code of the observation: 80 for what can be stomped, 93 for
    /// spikies and flowers, 2 mushroom, 3 fire flower, 25 fireball.
    pub fn code_z1(self) -> i8 {
        match self {
            SpriteKind::Enemy(e) if !e.stompable() => 93,
            SpriteKind::Enemy(_) | SpriteKind::Shell { .. } | SpriteKind::BulletBill => 80,
            SpriteKind::Mushroom | SpriteKind::GreenMushroom | SpriteKind::OneUp => 2,
            SpriteKind::FireFlower => 3,
            SpriteKind::Fireball => 25,
        }
    }
}

/// Marks a sprite that came from no spawn point.
pub const NO_TEMPLATE: u16 = u16::MAX;

/// A moving thing. Positions are the original's: `x` the horizontal centre, `y` the
/// bottom, in pixels; velocities in pixels per tick.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Sprite {
    /// Unique within a world, so that Mario can hold on to the shell he carries.
    pub id: u32,
    pub kind: SpriteKind,
    pub x: f32,
    pub y: f32,
    pub xa: f32,
    pub ya: f32,
    /// Position before this tick's move (for smooth drawing).
    pub x_old: f32,
    pub y_old: f32,
    /// The cell, updated as the original does: `map_y` before the move, `map_x` after it.
    pub map_x: i32,
    pub map_y: i32,
    /// −1 left, +1 right; 0 for a shell at rest.
    pub facing: i32,
    /// Half the hit-box width.
    pub width: i32,
    pub height: i32,
    pub on_ground: bool,
    pub winged: bool,
    pub avoid_cliffs: bool,
    /// Dying by being knocked off-screen (fireball, shell, bump) rather than squashed.
    pub fly_death: bool,
    /// Shells, fireballs and bullet bills: hit and on their way out.
    pub dead: bool,
    /// Ticks left of the death animation, 0 while alive.
    pub dead_time: i32,
    pub carried: bool,
    /// Items: ticks spent rising out of their block. Flowers: ticks alive.
    pub life: i32,
    /// Flowers: ticks spent resting inside the pipe.
    pub rest_time: i32,
    /// Flowers: the resting height.
    pub y_start: f32,
    /// Wave goombas: the last sin(x / 10), and the ticks flown since the last turn.
    pub wave_sin: f32,
    pub wave_ticks: i32,
    /// Index of the spawn point it came from, or [`NO_TEMPLATE`].
    pub template: u16,
    /// Scheduled to leave the list at the end of this tick.
    pub removed: bool,
    /// Animation counter (drawing only).
    pub anim: u32,
}

impl Sprite {
    fn base(id: u32, kind: SpriteKind, x: f32, y: f32) -> Sprite {
        Sprite {
            id,
            kind,
            x,
            y,
            xa: 0.0,
            ya: 0.0,
            x_old: x,
            y_old: y,
            map_x: cell(x),
            map_y: cell(y),
            facing: 1,
            width: 4,
            height: 12,
            on_ground: false,
            winged: false,
            avoid_cliffs: false,
            fly_death: false,
            dead: false,
            dead_time: 0,
            carried: false,
            life: 0,
            rest_time: 0,
            y_start: y,
            wave_sin: 0.0,
            wave_ticks: 0,
            template: NO_TEMPLATE,
            removed: false,
            anim: 0,
        }
    }

    /// A walking or flying creature from a spawn point (not a flower).
    pub fn enemy(id: u32, kind: EnemyKind, x: f32, y: f32, dir: i32) -> Sprite {
        let mut s = Sprite::base(id, SpriteKind::Enemy(kind), x, y);
        s.winged = kind.is_winged();
        s.avoid_cliffs = kind == EnemyKind::RedKoopa;
        s.height = if kind.is_koopa() { 24 } else { 12 };
        s.facing = if dir == 0 { 1 } else { dir };
        if kind == EnemyKind::WaveGoomba {
            // The original starts from the sine of its whole-pixel x, not of x / 10.
            s.wave_sin = (x as i32 as f64).sin() as f32;
        }
        s
    }

    /// A piranha flower resting at `y`; it starts half-way out, as the original does.
    pub fn flower(id: u32, x: f32, y: f32) -> Sprite {
        let mut s = Sprite::base(id, SpriteKind::Enemy(EnemyKind::Flower), x, y);
        s.width = 2;
        s.y_start = y;
        s.ya = -8.0;
        s.y = y - 1.0;
        s
    }

    pub fn shell(id: u32, red: bool, x: f32, y: f32) -> Sprite {
        let mut s = Sprite::base(id, SpriteKind::Shell { red }, x, y);
        s.facing = 0;
        s.ya = -5.0;
        s
    }

    pub fn fireball(id: u32, x: f32, y: f32, facing: i32) -> Sprite {
        let mut s = Sprite::base(id, SpriteKind::Fireball, x, y);
        s.height = 8;
        s.facing = facing;
        s.ya = 4.0;
        s
    }

    pub fn bullet_bill(id: u32, x: f32, y: f32, dir: i32) -> Sprite {
        let mut s = Sprite::base(id, SpriteKind::BulletBill, x, y);
        s.facing = dir;
        s.ya = -5.0;
        s
    }

    /// A mushroom, flower, green mushroom or 1-up rising out of a block.
    pub fn item(id: u32, kind: SpriteKind, x: f32, y: f32) -> Sprite {
        Sprite::base(id, kind, x, y)
    }

    pub fn is_shell(&self) -> bool {
        matches!(self.kind, SpriteKind::Shell { .. })
    }

    /// Gone for the observation: killed and playing its death animation.
    pub fn is_dying(&self) -> bool {
        self.dead || self.dead_time > 0
    }
}
