//! Training and evaluating an agent episode by episode.

use super::agent::{Agent, EpisodeOutcome};
use super::env::{Env, EnvError};

/// An agent and the environment it trains in.
#[derive(Clone, Debug)]
pub struct Trainer {
    pub agent: Agent,
    env: Env,
}

impl Trainer {
    pub fn new(agent: Agent) -> Result<Trainer, EnvError> {
        let mut env = Env::new(agent.episode.clone())?;
        // Where the agent's episodes stand, so that a saved agent trained further goes
        // on with exactly the episodes it would have met had it never stopped.
        env.set_stream(agent.episode_stream.clone());
        Ok(Trainer { agent, env })
    }

    /// Learn from one more episode.
    pub fn train_episode(&mut self) -> EpisodeOutcome {
        let outcome = self.agent.run_episode(&mut self.env, true);
        self.agent.episode_stream.clone_from(self.env.stream());
        outcome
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
