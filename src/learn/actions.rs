//! The 12 super-actions of the paper (Liao's `MarioAction`): one choice from each of
//! (left, right, no direction) × (jump, no jump) × (run/fire, no run/fire).

use crate::engine::Buttons;

pub const N_ACTIONS: usize = 12;

/// Action names, in index order.
pub const ACTION_NAMES: [&str; N_ACTIONS] = [
    "nothing",
    "left",
    "right",
    "jump",
    "fire",
    "left+jump",
    "right+jump",
    "left+fire",
    "right+fire",
    "jump+fire",
    "left+jump+fire",
    "right+jump+fire",
];

const L: u8 = Buttons::LEFT.0;
const R: u8 = Buttons::RIGHT.0;
const J: u8 = Buttons::JUMP.0;
const S: u8 = Buttons::SPEED.0;

const BUTTONS: [u8; N_ACTIONS] = [
    0,
    L,
    R,
    J,
    S,
    L | J,
    R | J,
    L | S,
    R | S,
    J | S,
    L | J | S,
    R | J | S,
];

/// The buttons held for action `a` (DOWN and UP are never pressed).
#[inline(always)]
pub fn buttons(a: usize) -> Buttons {
    Buttons(BUTTONS[a])
}

/// The action whose buttons are `b` (DOWN and UP ignored; LEFT with RIGHT reads as neither,
/// as the engine cancels them out).
pub fn action_of(b: Buttons) -> usize {
    let mut b = Buttons(b.0 & (L | R | J | S));
    if b.has(Buttons::LEFT) && b.has(Buttons::RIGHT) {
        b = Buttons(b.0 & !(L | R));
    }
    BUTTONS
        .iter()
        .position(|&x| x == b.0)
        .expect("every combination is an action")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actions_press_the_paper_buttons() {
        assert_eq!(buttons(0), Buttons::NONE);
        assert_eq!(buttons(2), Buttons::RIGHT);
        assert_eq!(buttons(4), Buttons::SPEED, "fire is the run/fire button");
        assert_eq!(buttons(11), Buttons::RIGHT | Buttons::JUMP | Buttons::SPEED);
        let all: std::collections::BTreeSet<u8> = (0..N_ACTIONS).map(|a| buttons(a).0).collect();
        assert_eq!(all.len(), 12, "all distinct");
        for (a, name) in ACTION_NAMES.iter().enumerate() {
            assert!(!buttons(a).has(Buttons::DOWN) && !buttons(a).has(Buttons::UP));
            assert_eq!(action_of(buttons(a)), a);
            assert_eq!(name.contains("left"), buttons(a).has(Buttons::LEFT));
            assert_eq!(name.contains("right"), buttons(a).has(Buttons::RIGHT));
            assert_eq!(name.contains("jump"), buttons(a).has(Buttons::JUMP));
            assert_eq!(name.contains("fire"), buttons(a).has(Buttons::SPEED));
        }
        assert_eq!(action_of(Buttons::LEFT | Buttons::RIGHT | Buttons::DOWN), 0);
    }
}
