//! The paper's 9 state variables (agent-facts §1), computed from the world each tick.
//!
//! They follow Liao et al.'s `MarioState`, which Curran et al. built on, with the
//! choices made here where the public record is silent:
//! 1. `can_jump`: 1 while airborne or while Mario may jump;
//! 2. `on_ground`;
//! 3. `can_shoot`: 1 if pressing SPEED now would throw a fireball;
//! 4. `direction` 0–8 of the last tick's movement, with a 0.8 px dead zone, in Liao's
//!    code order (0 "up" = moving down the screen, 1 right, 2 "down", 3 left, 4 up-right,
//!    5 down-right, 6 down-left, 7 up-left, 8 none);
//! 5. `enemies_close`: an 8-direction bitmask of creatures in the ring of cells around
//!    Mario's feet cell within one cell (the ring is one row taller for large Mario);
//! 6. `enemies_mid`: the same for creatures within three cells but not one;
//! 7. `obstacles`: 4 bits for the cells of the column right of Mario, from the row below
//!    his feet up to two above them (Liao's `isObstacle(x + 1, …)`; the lowest is the
//!    most significant bit);
//! 8. `enemy_x`, 9. `enemy_y`: the nearest creature within 10 cells each way, in cells
//!    (rounded) shifted to 0–20, or 21 when there is none.
//!
//! In the bitmasks direction 0 is the most significant bit, as Liao's `BitArray` builds
//! them. "Creature" means a live enemy, shell or bullet bill, never an item or a
//! fireball; creatures are taken from the sprites themselves rather than from the
//! merged grid, where an item in the same cell would hide one.

use crate::engine::World;

pub const N_FEATURES: usize = 9;

pub const FEATURE_NAMES: [&str; N_FEATURES] = [
    "can jump",
    "on ground",
    "can shoot",
    "direction",
    "enemies close",
    "enemies mid",
    "obstacles",
    "enemy x",
    "enemy y",
];

/// Largest value of each feature.
pub const FEATURE_MAX: [u8; N_FEATURES] = [1, 1, 1, 8, 255, 255, 15, 21, 21];

/// One tick's state variables.
#[derive(
    Copy, Clone, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize,
)]
pub struct Features(pub [u8; N_FEATURES]);

impl Features {
    pub fn as_f64(&self) -> [f64; N_FEATURES] {
        self.0.map(f64::from)
    }

    /// The nine values packed into one integer (37 bits), the full-state table's key.
    pub fn key(&self) -> u64 {
        const BITS: [u32; N_FEATURES] = [1, 1, 1, 4, 8, 8, 4, 5, 5];
        self.0
            .iter()
            .zip(BITS)
            .fold(0u64, |k, (&v, bits)| (k << bits) | v as u64)
    }
}

/// Liao's `getDirection`: the code of a movement (`dy` in screen coordinates).
pub fn direction(mut dx: f32, mut dy: f32) -> u8 {
    if dx.abs() < 0.8 {
        dx = 0.0;
    }
    if dy.abs() < 0.8 {
        dy = 0.0;
    }
    match (dx.partial_cmp(&0.0), dy.partial_cmp(&0.0)) {
        (Some(std::cmp::Ordering::Equal), Some(std::cmp::Ordering::Greater)) => 0,
        (Some(std::cmp::Ordering::Greater), Some(std::cmp::Ordering::Equal)) => 1,
        (Some(std::cmp::Ordering::Equal), Some(std::cmp::Ordering::Less)) => 2,
        (Some(std::cmp::Ordering::Less), Some(std::cmp::Ordering::Equal)) => 3,
        (Some(std::cmp::Ordering::Greater), Some(std::cmp::Ordering::Greater)) => 4,
        (Some(std::cmp::Ordering::Greater), Some(std::cmp::Ordering::Less)) => 5,
        (Some(std::cmp::Ordering::Less), Some(std::cmp::Ordering::Less)) => 6,
        (Some(std::cmp::Ordering::Less), Some(std::cmp::Ordering::Greater)) => 7,
        _ => 8,
    }
}

/// The direction code of a cell offset, as a bit of an enemy mask (code 0 is bit 7).
/// Whole cells never fall inside the dead zone unless they are 0, so only the signs
/// matter: this is [`direction`] of the offset, looked up.
#[inline(always)]
fn direction_bit(dx: i32, dy: i32) -> u8 {
    // Indexed by [sign(dx) + 1][sign(dy) + 1]; codes 7 − d as bits, none for (0, 0).
    const BITS: [[u8; 3]; 3] = [
        [1 << 1, 1 << 4, 1 << 0],
        [1 << 5, 0, 1 << 7],
        [1 << 2, 1 << 6, 1 << 3],
    ];
    BITS[(dx.signum() + 1) as usize][(dy.signum() + 1) as usize]
}

/// `v.round() as i32` (halves away from zero) without the library call: in `f64` an
/// `f32` plus one half is exact, so truncating it rounds correctly.
#[inline(always)]
fn round_half_away(v: f32) -> i32 {
    let d = v as f64;
    if d >= 0.0 {
        (d + 0.5) as i32
    } else {
        -((-d + 0.5) as i32)
    }
}

/// Scene codes that count as obstacles: bricks and "?" blocks, solids, pipes and cannons,
/// ladders. Jump-through platforms do not.
fn is_obstacle(code: i8) -> bool {
    matches!(code, -24 | -60 | -85 | 61)
}

/// Computes the features tick by tick; it remembers Mario's last position for the
/// direction.
#[derive(Copy, Clone, Debug)]
pub struct FeatureTracker {
    last: (f32, f32),
}

impl FeatureTracker {
    /// Start tracking at the world's current state (the first direction is "none").
    pub fn new(world: &World) -> FeatureTracker {
        FeatureTracker {
            last: world.mario_pos(),
        }
    }

    /// The features now; call once per tick, after stepping.
    pub fn update(&mut self, world: &World) -> Features {
        let f = features(world, self.last);
        self.last = world.mario_pos();
        f
    }
}

/// The features of `world`, given Mario's position a tick ago.
pub fn features(world: &World, last: (f32, f32)) -> Features {
    let m = world.mario();
    let (mx, my) = world.mario_cell();
    let tall = if m.large { 2 } else { 1 };
    let (mut close, mut mid) = (0u8, 0u8);
    let mut nearest: Option<(i32, i32, i32)> = None;
    for s in world.sprites() {
        if s.is_dying() || !s.kind.is_creature() {
            continue;
        }
        let (dx, dy) = (s.map_x - mx, s.map_y - my);
        // How far above or below, measuring above from the top of a tall Mario.
        let up_down = if dy >= 0 { dy } else { -dy - tall + 1 };
        if dx.abs() <= 1 && up_down <= 1 {
            close |= direction_bit(dx, dy);
        } else if dx.abs() <= 3 && up_down <= 3 {
            mid |= direction_bit(dx, dy);
        }
        let cx = round_half_away((s.x - m.x) / 16.0);
        let cy = round_half_away((s.y - m.y) / 16.0);
        if cx.abs() <= 10 && cy.abs() <= 10 {
            let d = cx * cx + cy * cy;
            if nearest.is_none_or(|(_, _, best)| d < best) {
                nearest = Some((cx, cy, d));
            }
        }
    }
    let mut obstacles = 0u8;
    for dy in [1, 0, -1, -2] {
        obstacles = (obstacles << 1) | is_obstacle(world.scene_code_at(mx + 1, my + dy)) as u8;
    }
    let (ex, ey) = nearest.map_or((21, 21), |(x, y, _)| ((x + 10) as u8, (y + 10) as u8));
    Features([
        (!m.on_ground || m.may_jump()) as u8,
        m.on_ground as u8,
        world.can_shoot() as u8,
        direction(m.x - last.0, m.y - last.1),
        close,
        mid,
        obstacles,
        ex,
        ey,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_follow_liaos_codes() {
        assert_eq!(direction(0.0, 0.0), 8);
        assert_eq!(direction(0.5, -0.7), 8, "inside the dead zone");
        assert_eq!(direction(0.0, 3.0), 0, "falling is code 0");
        assert_eq!(direction(5.0, 0.0), 1);
        assert_eq!(direction(0.0, -3.0), 2);
        assert_eq!(direction(-5.0, 0.3), 3);
        assert_eq!(direction(5.0, 3.0), 4);
        assert_eq!(direction(5.0, -3.0), 5);
        assert_eq!(direction(-5.0, -3.0), 6);
        assert_eq!(direction(-5.0, 3.0), 7);
    }

    #[test]
    fn direction_bits_are_the_directions_of_cell_offsets() {
        for dx in -3..=3 {
            for dy in -3..=3 {
                let expected = match direction(dx as f32, dy as f32) {
                    8 => 0,
                    d => 1 << (7 - d),
                };
                assert_eq!(direction_bit(dx, dy), expected, "({dx}, {dy})");
            }
        }
    }

    #[test]
    fn rounding_matches_the_library_round_everywhere_it_matters() {
        let mut v = -200.0f32;
        while v < 200.0 {
            for x in [v, v.next_up(), v.next_down()] {
                assert_eq!(round_half_away(x), x.round() as i32, "{x}");
            }
            v += 0.25;
        }
    }

    #[test]
    fn the_key_packs_each_value_into_its_own_bits() {
        let a = Features([1, 0, 1, 8, 255, 3, 15, 21, 0]);
        let b = Features([1, 0, 1, 8, 255, 3, 15, 0, 21]);
        assert_ne!(a.key(), b.key());
        assert_eq!(Features([0; 9]).key(), 0);
        assert_eq!(Features(FEATURE_MAX).key() >> 37, 0);
    }
}
