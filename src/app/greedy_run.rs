//! A saved agent playing one episode greedily, or the A* expert playing it, tick by
//! tick, with the last few hundred moments kept so that the episode can be rewound: the
//! world clones cheaply, and neither player learns while it plays, so a moment is the
//! environment, what the player makes of it, and the stream that breaks an agent's ties.
//! The expert keeps its search tree between ticks; after a rewind or a restart it is
//! given a world it did not expect and plans afresh from it.

use std::collections::VecDeque;
use std::sync::Arc;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::engine::Buttons;
use crate::learn::agent::{Agent, Thought};
use crate::learn::env::{Env, Info};
use crate::learn::expert::Expert;
use crate::learn::features::Features;
use crate::learn::qlambda::choose;

/// Moments kept for rewinding: 20 s of play at 24 ticks a second.
pub const KEPT: usize = 480;

/// Who plays.
pub enum Player {
    Agent(Arc<Agent>),
    Expert(Box<Expert>),
}

/// What the player makes of a moment, and what it does there.
#[derive(Clone, Debug)]
pub enum Choice {
    /// A best action, ties broken by the agent's stream.
    Agent { thought: Thought, action: usize },
    /// The expert's buttons, and where it plans Mario to go (see
    /// [`Expert::planned_path`]); nothing once the episode is over.
    Expert {
        buttons: Buttons,
        path: Vec<(f32, f32)>,
        /// Nodes it simulated to decide.
        simulated: u64,
    },
}

/// One tick of the episode, before the player acts on it.
#[derive(Clone, Debug)]
pub struct Moment {
    pub env: Env,
    pub features: Features,
    pub choice: Choice,
    /// The agent's stream after choosing its action (unused by the expert).
    rng: ChaCha8Rng,
    /// Ticks so far whose state was seen in training, this one included.
    pub visited_ticks: u32,
    /// How the episode went, once it is over (the agent does not act then).
    pub ended: Option<Info>,
}

pub struct GreedyRun {
    player: Player,
    /// Oldest first; the last is the newest played.
    moments: VecDeque<Moment>,
    /// The moment shown.
    at: usize,
}

impl GreedyRun {
    /// Play from `env`'s current state, whose features are `features`.
    pub fn new(mut player: Player, env: Env, features: Features) -> GreedyRun {
        // Seeded from the agent, so that a replay breaks ties the same way.
        let seed = match &player {
            Player::Agent(agent) => agent.seed,
            Player::Expert(_) => 0,
        };
        let rng = ChaCha8Rng::seed_from_u64(seed ^ 0x0077_a7c4);
        let first = moment(&mut player, env, features, rng, 0, None);
        GreedyRun {
            player,
            moments: VecDeque::from([first]),
            at: 0,
        }
    }

    pub fn player(&self) -> &Player {
        &self.player
    }

    pub fn now(&self) -> &Moment {
        &self.moments[self.at]
    }

    /// Ticks that can be stepped back.
    pub fn behind(&self) -> usize {
        self.at
    }

    /// One tick on: again through moments already played after a rewind, else the
    /// agent acts. False once the episode is over.
    pub fn forward(&mut self) -> bool {
        if self.at + 1 < self.moments.len() {
            self.at += 1;
            return true;
        }
        let now = self.now();
        if now.ended.is_some() {
            return false;
        }
        let (mut env, rng) = (now.env.clone(), now.rng.clone());
        let visited = now.visited_ticks;
        let step = match &now.choice {
            Choice::Agent { action, .. } => env.step(*action),
            Choice::Expert { buttons, .. } => env.step_buttons(*buttons),
        };
        let ended = step.done().then_some(step.info);
        let next = moment(&mut self.player, env, step.features, rng, visited, ended);
        self.moments.push_back(next);
        if self.moments.len() > KEPT {
            self.moments.pop_front();
        } else {
            self.at += 1;
        }
        true
    }

    /// One tick back; false at the oldest moment kept.
    pub fn back(&mut self) -> bool {
        if self.at == 0 {
            return false;
        }
        self.at -= 1;
        true
    }

    /// Start the episode again from `start` (its first moment).
    pub fn restart(&mut self, start: &Moment) {
        self.moments = VecDeque::from([start.clone()]);
        self.at = 0;
    }

    /// Back to the oldest moment kept.
    pub fn rewind_all(&mut self) {
        self.at = 0;
    }
}

/// The player's view of `env`, and its choice there.
fn moment(
    player: &mut Player,
    env: Env,
    features: Features,
    mut rng: ChaCha8Rng,
    visited_before: u32,
    ended: Option<Info>,
) -> Moment {
    let (choice, visited) = match player {
        Player::Agent(agent) => {
            let thought = agent.think(&features);
            let action = choose(&thought.values, 0.0, &mut rng).action;
            let visited = u32::from(thought.visited);
            (Choice::Agent { thought, action }, visited)
        }
        // Nothing to plan once the episode is over.
        Player::Expert(_) if ended.is_some() => (
            Choice::Expert {
                buttons: Buttons::NONE,
                path: Vec::new(),
                simulated: 0,
            },
            0,
        ),
        Player::Expert(expert) => {
            let before = expert.simulated();
            let buttons = expert.act(env.world());
            let choice = Choice::Expert {
                buttons,
                path: expert.planned_path(),
                simulated: expert.simulated() - before,
            };
            (choice, 0)
        }
    };
    Moment {
        visited_ticks: visited_before + visited,
        env,
        features,
        choice,
        rng,
        ended,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Mode;
    use crate::learn::agent::StateSpace;
    use crate::learn::env::EpisodeConfig;
    use crate::learn::qlambda::QLambdaParams;

    #[test]
    fn the_rewind_buffer_holds_at_most_kept_moments() {
        let episode = EpisodeConfig {
            time_limit: 3 * KEPT as u32,
            modes: vec![Mode::Fire],
            ..EpisodeConfig::default()
        };
        let agent = Agent::new(
            StateSpace::Full,
            QLambdaParams::default(),
            episode.clone(),
            2,
        );
        let mut env = Env::new(episode).unwrap();
        let (features, _) = env.reset(Some(4));
        let mut run = GreedyRun::new(Player::Agent(Arc::new(agent)), env, features);
        let mut ticks = 0;
        while run.forward() {
            ticks += 1;
            assert!(run.moments.len() <= KEPT && run.behind() < KEPT);
        }
        assert!(
            ticks > KEPT,
            "the episode outlived the buffer: {ticks} ticks"
        );
        assert_eq!(run.behind(), KEPT - 1);
        while run.back() {}
        assert_eq!(run.behind(), 0);
    }

    #[test]
    fn the_expert_runs_right_and_plans_again_after_a_restart() {
        let episode = EpisodeConfig {
            modes: vec![Mode::Small],
            ..EpisodeConfig::default()
        };
        let mut env = Env::new(episode).unwrap();
        let (features, _) = env.reset(Some(4));
        let mut run = GreedyRun::new(Player::Expert(Box::default()), env, features);
        let first = run.now().clone();
        let start_x = first.env.world().mario().x;
        for _ in 0..2 {
            for _ in 0..72 {
                assert!(run.forward(), "alive for 3 s");
            }
            let m = run.now();
            let x = m.env.world().mario().x;
            assert!(x > start_x + 150.0, "from {start_x} to {x} in 3 s");
            let Choice::Expert { path, .. } = &m.choice else {
                panic!("the expert chose");
            };
            assert!(path.len() > 2 && path.iter().all(|p| p.0 >= x - 16.0));
            run.rewind_all();
            run.restart(&first);
        }
    }
}
