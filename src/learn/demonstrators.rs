//! Built-in players that need no learning: they drive benchmarks, smoke tests and the
//! default demonstrations.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::engine::Buttons;

/// Runs right with SPEED held and holds JUMP for the first half of every 24 ticks
/// (the benchmark's own speed-test agent, engine-facts §11).
#[derive(Clone, Debug, Default)]
pub struct RunRight {
    tick: u32,
}

impl RunRight {
    pub fn new() -> RunRight {
        RunRight::default()
    }

    pub fn act(&mut self) -> Buttons {
        let jump = self.tick % 24 < 12;
        self.tick = self.tick.wrapping_add(1);
        Buttons::RIGHT | Buttons::SPEED | if jump { Buttons::JUMP } else { Buttons::NONE }
    }
}

/// Presses each of LEFT, RIGHT, DOWN, JUMP and SPEED with probability ½ every tick,
/// from its own seeded generator.
#[derive(Clone, Debug)]
pub struct RandomButtons {
    rng: ChaCha8Rng,
}

impl RandomButtons {
    pub fn new(seed: u64) -> RandomButtons {
        RandomButtons {
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }

    pub fn act(&mut self) -> Buttons {
        // Five fair coins from the low bits of one draw.
        Buttons((self.rng.next_u32() & 0b1_1111) as u8)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn run_right_jumps_half_of_every_24_ticks() {
        let mut a = RunRight::new();
        let keys: Vec<Buttons> = (0..48).map(|_| a.act()).collect();
        assert!(keys[..12].iter().all(|k| k.has(Buttons::JUMP)));
        assert!(keys[12..24].iter().all(|k| !k.has(Buttons::JUMP)));
        assert!(
            keys.iter()
                .all(|k| k.has(Buttons::RIGHT) && k.has(Buttons::SPEED))
        );
        assert_eq!(keys[..24], keys[24..]);
    }

    #[test]
    fn random_buttons_are_seeded_and_use_the_five_keys() {
        let a: Vec<Buttons> = {
            let mut r = RandomButtons::new(7);
            (0..200).map(|_| r.act()).collect()
        };
        let b: Vec<Buttons> = {
            let mut r = RandomButtons::new(7);
            (0..200).map(|_| r.act()).collect()
        };
        assert_eq!(a, b);
        assert!(a.iter().all(|k| !k.has(Buttons::UP)));
        for key in [
            Buttons::LEFT,
            Buttons::RIGHT,
            Buttons::DOWN,
            Buttons::JUMP,
            Buttons::SPEED,
        ] {
            let n = a.iter().filter(|k| k.has(key)).count();
            assert!((60..140).contains(&n), "{key} pressed {n} times of 200");
        }
    }
}
