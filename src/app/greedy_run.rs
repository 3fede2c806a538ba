//! A saved agent playing one episode greedily, tick by tick, with the last few hundred
//! moments kept so that the episode can be rewound: the world clones cheaply, and the
//! agent learns nothing while it plays, so a moment is the environment, what the agent
//! makes of it, and the stream that breaks its ties.

use std::collections::VecDeque;
use std::sync::Arc;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::learn::agent::{Agent, Thought};
use crate::learn::env::{Env, Info};
use crate::learn::features::Features;
use crate::learn::qlambda::choose;

/// Moments kept for rewinding: 20 s of play at 24 ticks a second.
pub const KEPT: usize = 480;

/// One tick of the episode, before the agent acts on it.
#[derive(Clone, Debug)]
pub struct Moment {
    pub env: Env,
    pub features: Features,
    pub thought: Thought,
    /// What the agent does here: a best action, ties broken by its stream.
    pub action: usize,
    /// The stream after choosing `action`.
    rng: ChaCha8Rng,
    /// Ticks so far whose state was seen in training, this one included.
    pub visited_ticks: u32,
    /// How the episode went, once it is over (the agent does not act then).
    pub ended: Option<Info>,
}

pub struct GreedyRun {
    agent: Arc<Agent>,
    /// Oldest first; the last is the newest played.
    moments: VecDeque<Moment>,
    /// The moment shown.
    at: usize,
}

impl GreedyRun {
    /// Play from `env`'s current state, whose features are `features`.
    pub fn new(agent: Arc<Agent>, env: Env, features: Features) -> GreedyRun {
        // Seeded from the agent, so that a replay breaks ties the same way.
        let rng = ChaCha8Rng::seed_from_u64(agent.seed ^ 0x0077_a7c4);
        let first = moment(&agent, env, features, rng, 0, None);
        GreedyRun {
            agent,
            moments: VecDeque::from([first]),
            at: 0,
        }
    }

    pub fn agent(&self) -> &Agent {
        &self.agent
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
        let (action, visited) = (now.action, now.visited_ticks);
        let step = env.step(action);
        let ended = step.done().then_some(step.info);
        let next = moment(&self.agent, env, step.features, rng, visited, ended);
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

/// The agent's view of `env`, and its choice there.
fn moment(
    agent: &Agent,
    env: Env,
    features: Features,
    mut rng: ChaCha8Rng,
    visited_before: u32,
    ended: Option<Info>,
) -> Moment {
    let thought = agent.think(&features);
    let action = choose(&thought.values, 0.0, &mut rng).action;
    Moment {
        visited_ticks: visited_before + u32::from(thought.visited),
        env,
        features,
        thought,
        action,
        rng,
        ended,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Mode;
    use crate::learn::agent::Space;
    use crate::learn::env::EpisodeConfig;
    use crate::learn::qlambda::QLambdaParams;

    #[test]
    fn the_rewind_buffer_holds_at_most_kept_moments() {
        let episode = EpisodeConfig {
            time_limit: 3 * KEPT as u32,
            modes: vec![Mode::Fire],
            ..EpisodeConfig::default()
        };
        let agent = Agent::new(Space::Full, QLambdaParams::default(), episode.clone(), 2);
        let mut env = Env::new(episode).unwrap();
        let (features, _) = env.reset(Some(4));
        let mut run = GreedyRun::new(Arc::new(agent), env, features);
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
}
