//! Training and evaluating an agent episode by episode.

use super::agent::{Agent, EpisodeOutcome};
use super::env::{Env, EnvError};

/// The seed of the episode stream an agent trains on after `done` episodes: a loaded
/// agent goes on with episodes it has not seen, and a fresh one starts from its seed.
fn stream_seed(seed: u64, done: usize) -> u64 {
    seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ done as u64
}

/// An agent and the environment it trains in.
#[derive(Clone, Debug)]
pub struct Trainer {
    pub agent: Agent,
    env: Env,
}

impl Trainer {
    pub fn new(agent: Agent) -> Result<Trainer, EnvError> {
        let mut env = Env::new(agent.episode.clone())?;
        env.reseed(stream_seed(agent.seed, agent.episodes()));
        Ok(Trainer { agent, env })
    }

    /// Learn from one more episode.
    pub fn train_episode(&mut self) -> EpisodeOutcome {
        self.agent.run_episode(&mut self.env, true)
    }

    pub fn env(&self) -> &Env {
        &self.env
    }
}

/// Play `episodes` greedy episodes of the agent's own kind from `seed`, learning nothing.
pub fn evaluate(
    agent: &Agent,
    episodes: usize,
    seed: u64,
) -> Result<Vec<EpisodeOutcome>, EnvError> {
    let mut agent = agent.clone();
    let mut env = Env::new(agent.episode.clone())?;
    env.reseed(seed);
    Ok((0..episodes)
        .map(|_| agent.run_episode(&mut env, false))
        .collect())
}
