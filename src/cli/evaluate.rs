//! `mario-pca evaluate`: play a saved agent (or a built-in player) greedily and report
//! how it does.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Result, bail};
use clap::Args;

use crate::learn::agent::{Agent, EpisodeOutcome};
use crate::learn::demo::{AgentKind, play_agent};
use crate::learn::env::{EpisodeConfig, Info};
use crate::learn::train::evaluate;

#[derive(Args, Debug)]
pub struct EvaluateArgs {
    /// A saved agent.
    #[arg(required_unless_present = "agent", conflicts_with = "agent")]
    pub file: Option<PathBuf>,
    /// Evaluate a built-in player instead: `astar` (the A* expert), `right` or `random`.
    #[arg(long, value_parser = AgentKind::parse)]
    pub agent: Option<AgentKind>,
    /// Generator difficulty of the levels, 0 by default (built-in players; a saved agent
    /// plays its own).
    #[arg(long, conflicts_with = "file")]
    pub difficulty: Option<u32>,
    /// Play this level file in every episode (built-in players).
    #[arg(long, conflicts_with = "file")]
    pub level: Option<PathBuf>,
    /// Greedy episodes to play.
    #[arg(long, default_value_t = 100)]
    pub episodes: u32,
    /// Seeds the evaluation episodes (different from training's by default).
    #[arg(long, default_value_t = 1_000_003)]
    pub seed: u64,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// What `evaluate` reports of a saved agent.
#[derive(Debug, serde::Serialize)]
pub struct Evaluation {
    pub agent: String,
    pub space: String,
    pub episodes_trained: usize,
    #[serde(flatten)]
    pub scores: Scores,
}

/// How a player did over the evaluation's episodes.
#[derive(Debug, serde::Serialize)]
pub struct Scores {
    pub episodes: u32,
    pub wins: u32,
    pub win_rate: f64,
    pub mean_reward: f64,
    pub mean_distance: f64,
    pub mean_kills: f64,
    pub mean_coins: f64,
    pub mean_ticks: f64,
}

/// What the scores count of one episode, whoever played it.
struct Played {
    won: bool,
    reward: f64,
    distance: f64,
    kills: u32,
    coins: u32,
    ticks: u32,
}

impl From<&EpisodeOutcome> for Played {
    fn from(o: &EpisodeOutcome) -> Played {
        Played {
            won: o.win,
            reward: o.reward,
            distance: o.distance as f64,
            kills: o.kills,
            coins: o.coins,
            ticks: o.ticks,
        }
    }
}

impl From<&Info> for Played {
    fn from(i: &Info) -> Played {
        Played {
            won: i.won,
            reward: i.total_reward,
            distance: i.distance as f64,
            kills: i.kills,
            coins: i.coins,
            ticks: i.ticks,
        }
    }
}

impl Scores {
    fn of(episodes: impl Iterator<Item = Played>) -> Scores {
        let played: Vec<Played> = episodes.collect();
        let n = played.len().max(1) as f64;
        let mean = |f: &dyn Fn(&Played) -> f64| played.iter().map(f).sum::<f64>() / n;
        let wins = played.iter().filter(|e| e.won).count() as u32;
        Scores {
            episodes: played.len() as u32,
            wins,
            win_rate: wins as f64 / n,
            mean_reward: mean(&|e| e.reward),
            mean_distance: mean(&|e| e.distance),
            mean_kills: mean(&|e| e.kills as f64),
            mean_coins: mean(&|e| e.coins as f64),
            mean_ticks: mean(&|e| e.ticks as f64),
        }
    }

    fn lines(&self) -> String {
        format!(
            "  wins {} ({:.1}%)\n  mean reward {:.1}\n  mean distance {:.0} px\n  mean kills {:.2}\n  mean coins {:.2}\n  mean length {:.0} ticks",
            self.wins,
            100.0 * self.win_rate,
            self.mean_reward,
            self.mean_distance,
            self.mean_kills,
            self.mean_coins,
            self.mean_ticks
        )
    }
}

pub fn run(args: &EvaluateArgs) -> Result<()> {
    if let Some(kind) = args.agent {
        return evaluate_builtin(kind, args);
    }
    let Some(file) = &args.file else {
        bail!("name a saved agent, or a built-in player with --agent");
    };
    let agent = Agent::load(file)?;
    let outcomes = evaluate(&agent, args.episodes as usize, args.seed)?;
    let e = Evaluation {
        agent: file.display().to_string(),
        space: agent.space().label(),
        episodes_trained: agent.episodes(),
        scores: Scores::of(outcomes.iter().map(Played::from)),
    };
    if args.json {
        say!("{}", serde_json::to_string_pretty(&e)?)?;
    } else {
        say!(
            "{} (k={}, {} episodes trained), {} greedy episodes:\n{}",
            e.agent,
            e.space,
            e.episodes_trained,
            e.scores.episodes,
            e.scores.lines()
        )?;
    }
    Ok(())
}

/// What `evaluate --agent` reports of a built-in player.
#[derive(Debug, serde::Serialize)]
pub struct BuiltinEvaluation {
    pub agent: &'static str,
    pub difficulty: u32,
    pub level: Option<String>,
    #[serde(flatten)]
    pub scores: Scores,
    /// Wall-clock time per tick played: the player's thinking and the engine's tick.
    pub ms_per_tick: f64,
}

fn evaluate_builtin(kind: AgentKind, args: &EvaluateArgs) -> Result<()> {
    let config = EpisodeConfig {
        difficulty: args.difficulty.unwrap_or(0),
        level_file: args.level.clone(),
        ..EpisodeConfig::default()
    };
    let start = Instant::now();
    let infos = play_agent(
        kind,
        args.episodes as usize,
        args.seed,
        &config,
        |_, _, _, _| {},
    )?;
    let elapsed = start.elapsed().as_secs_f64();
    let ticks: u64 = infos.iter().map(|i| i.ticks as u64).sum();
    let e = BuiltinEvaluation {
        agent: kind.name(),
        difficulty: config.difficulty,
        level: args.level.as_ref().map(|p| p.display().to_string()),
        scores: Scores::of(infos.iter().map(Played::from)),
        ms_per_tick: 1e3 * elapsed / ticks.max(1) as f64,
    };
    if args.json {
        say!("{}", serde_json::to_string_pretty(&e)?)?;
    } else {
        let on = match &e.level {
            Some(level) => level.clone(),
            None => format!("difficulty-{} levels", e.difficulty),
        };
        say!(
            "{}, {} episodes on {on}:\n{}\n  {:.3} ms per tick",
            e.agent,
            e.scores.episodes,
            e.scores.lines(),
            e.ms_per_tick
        )?;
    }
    Ok(())
}
