//! Built-in players that need no learning: they drive benchmarks, smoke tests and the
//! demonstrations (the A* expert, in `expert/`, plays the default ones).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::engine::{Buttons, World};
use crate::learn::expert::Expert;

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

/// Which built-in player.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AgentKind {
    /// [`RandomButtons`].
    Random,
    /// [`RunRight`].
    Right,
    /// The A* [`Expert`].
    #[serde(rename = "astar")]
    Expert,
}

impl AgentKind {
    pub const ALL: [AgentKind; 3] = [AgentKind::Expert, AgentKind::Right, AgentKind::Random];

    /// What a demonstration file records as its source.
    pub fn name(self) -> &'static str {
        match self {
            AgentKind::Random => "random agent",
            AgentKind::Right => "run-right agent",
            AgentKind::Expert => "A* expert",
        }
    }

    /// The command line's word for it.
    pub fn word(self) -> &'static str {
        match self {
            AgentKind::Random => "random",
            AgentKind::Right => "right",
            AgentKind::Expert => "astar",
        }
    }

    pub fn parse(s: &str) -> Result<AgentKind, String> {
        AgentKind::ALL
            .into_iter()
            .find(|k| k.word() == s)
            .ok_or_else(|| format!("`{s}` is not an agent: use astar, right or random"))
    }
}

/// A built-in player in play.
#[derive(Clone, Debug)]
pub enum Player {
    Random(Box<RandomButtons>),
    Right(RunRight),
    Expert(Box<Expert>),
}

impl Player {
    /// `seed` seeds the random player; the others need none.
    pub fn new(kind: AgentKind, seed: u64) -> Player {
        match kind {
            AgentKind::Random => Player::Random(Box::new(RandomButtons::new(seed))),
            AgentKind::Right => Player::Right(RunRight::new()),
            AgentKind::Expert => Player::Expert(Box::default()),
        }
    }

    /// Get ready for a new episode: the scripted player starts its script again and the
    /// expert forgets its plan; the random player's stream goes on.
    pub fn start_episode(&mut self) {
        match self {
            Player::Random(_) => {}
            Player::Right(r) => *r = RunRight::new(),
            Player::Expert(e) => **e = Expert::default(),
        }
    }

    /// The buttons to hold in `world` this tick.
    pub fn act(&mut self, world: &World) -> Buttons {
        match self {
            Player::Random(r) => r.act(),
            Player::Right(r) => r.act(),
            Player::Expert(e) => e.act(world),
        }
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
