//! What the planner may do and how it guesses where that leads: the ten moves of the
//! 2009 winner (right, left or jump, each with or without SPEED) and the time still
//! needed to reach the exit running flat out.

use crate::engine::world::World;
use crate::engine::{Buttons, CELL};

/// Ticks a move is held: one search node is one move.
pub const HOLD: u32 = 2;

/// Mario's sideways push per tick with SPEED held, and what the engine keeps of his
/// speed each tick (`damping::INERTIA`).
const PUSH: f32 = 1.2;
const KEEP: f32 = 0.89;

/// His top speed, in pixels per tick: the fixed point of `x += v + PUSH; v *= KEEP`.
pub const TOP_SPEED: f64 = PUSH as f64 / (1.0 - KEEP as f64);

/// The moves, in the order children are made (which breaks ties between equal costs).
/// The jumping ones are only tried while a jump can start or go higher.
pub fn moves(can_jump: bool, out: &mut Vec<Buttons>) {
    use Buttons as B;
    out.clear();
    let all = [
        (B::JUMP, true),
        (B::JUMP | B::SPEED, true),
        (B::RIGHT | B::SPEED, false),
        (B::RIGHT | B::SPEED | B::JUMP, true),
        (B::RIGHT, false),
        (B::RIGHT | B::JUMP, true),
        (B::LEFT, false),
        (B::LEFT | B::JUMP, true),
        (B::LEFT | B::SPEED, false),
        (B::LEFT | B::SPEED | B::JUMP, true),
    ];
    out.extend(
        all.iter()
            .filter(|(_, jumps)| can_jump || !jumps)
            .map(|(b, _)| *b),
    );
}

/// Whether JUMP does anything now: Mario may start a jump, or is rising in one.
pub fn can_jump(world: &World) -> bool {
    let m = world.mario();
    m.may_jump() || m.jump_time > 0
}

/// Where Mario would be after holding `b` for `ticks` ticks from `x` at speed `xa`,
/// if nothing were in the way: the guess a node gets before it is simulated.
pub fn guess(x: f32, xa: f32, b: Buttons, ticks: u32) -> (f32, f32) {
    let push = if b.has(Buttons::SPEED) {
        PUSH
    } else {
        PUSH / 2.0
    };
    let dir = b.has(Buttons::RIGHT) as i32 - b.has(Buttons::LEFT) as i32;
    let (mut x, mut xa) = (x, xa);
    for _ in 0..ticks {
        xa += push * dir as f32;
        x += xa;
        xa *= KEEP;
    }
    (x, xa)
}

/// Ticks still needed to reach pixel `goal` from `x` at speed `xa`, running flat out.
///
/// From speed v the steps are `TOP_SPEED + KEEP^n (v − KEEP·TOP_SPEED)`, so compared
/// with running at top speed all along he gains `(v − KEEP·TOP_SPEED) / (1 − KEEP)`
/// pixels in all; the rest takes `TOP_SPEED` a tick.
pub fn remaining_ticks(goal: f64, x: f32, xa: f32) -> f64 {
    let keep = KEEP as f64;
    let gain = (xa as f64 - keep * TOP_SPEED) / (1.0 - keep);
    (goal - x as f64 - gain) / TOP_SPEED
}

/// The pixel x at which Mario wins: the left edge of the exit column.
pub fn goal_x(world: &World) -> f64 {
    (world.level().exit().0 * CELL) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_guess_runs_as_the_engine_does_on_flat_ground() {
        // Flat out from rest the steps approach TOP_SPEED.
        let (x, xa) = guess(0.0, 0.0, Buttons::RIGHT | Buttons::SPEED, 200);
        let step = xa as f64 / KEEP as f64;
        assert!((step - TOP_SPEED).abs() < 1e-3, "{step}");
        // The remaining-time estimate from rest is exact for a long run.
        let predicted = remaining_ticks(x as f64, 0.0, 0.0);
        assert!((predicted - 200.0).abs() < 0.05, "{predicted}");
        let (lx, _) = guess(100.0, 0.0, Buttons::LEFT, 3);
        assert!(lx < 100.0);
    }

    #[test]
    fn jumping_moves_only_when_a_jump_can_go_on() {
        let mut out = Vec::new();
        moves(true, &mut out);
        assert_eq!(out.len(), 10);
        moves(false, &mut out);
        assert_eq!(out.len(), 4);
        assert!(out.iter().all(|b| !b.has(Buttons::JUMP)));
    }
}
