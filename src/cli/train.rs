//! `mario-pca train`: open the app's Train screen and train there, or with `--headless`
//! train one agent and save it; `mario-pca evaluate`: play a saved agent greedily and
//! report how it does.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;

use crate::app::terminal::InputChoice;
use crate::app::{self, AppOptions};
use crate::experiment::{ExperimentConfig, LearnerConfig, PcaConfig, Space};
use crate::learn::agent::Agent;
use crate::learn::demo::{AgentKind, play_agent};
use crate::learn::discretize::Discretization;
use crate::learn::env::EpisodeConfig;
use crate::learn::pca::Scaling;
use crate::learn::qlambda::{QLambdaParams, TraceKind};
use crate::learn::setup::{DemoSet, SpaceChoice};
use crate::learn::train::{Trainer, evaluate};

#[derive(Args, Debug)]
pub struct TrainArgs {
    /// Learn in the first K principal components (1–9).
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=9), conflicts_with = "full", required_unless_present = "full")]
    pub k: Option<u8>,
    /// Learn in the full 9-variable state.
    #[arg(long)]
    pub full: bool,
    /// Episodes to train.
    #[arg(long, default_value_t = 5000)]
    pub episodes: u32,
    /// Seeds the episodes and the agent's exploration (with --headless, the agent's
    /// seed; in the app, the session's master seed, as the experiment's).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Train here, without the app, printing progress to stderr.
    #[arg(long)]
    pub headless: bool,
    /// Where to save the agent; default `saves/agents/k<K>-<N>ep-s<S>.agent`.
    #[arg(long, requires = "headless")]
    pub out: Option<PathBuf>,
    /// Go on training this saved agent instead of a new one.
    #[arg(long, requires = "headless")]
    pub resume: Option<PathBuf>,
    /// Demonstrations to fit PCA on; default: saves/demos/expert.demo.
    #[arg(long, num_args = 1..)]
    pub demos: Vec<PathBuf>,
    #[arg(long, default_value = "standard", value_parser = parse_scaling)]
    pub scaling: Scaling,
    /// Bins per component.
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub bins: u32,
    /// Tile coding with this many tilings (1 = a plain grid).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=16))]
    pub tilings: u32,
    #[arg(long, default_value_t = 0.01)]
    pub alpha: f64,
    #[arg(long, default_value_t = 0.9)]
    pub gamma: f64,
    #[arg(long, default_value_t = 0.5)]
    pub lambda: f64,
    #[arg(long, default_value_t = 0.05)]
    pub epsilon: f64,
    /// Replacing instead of accumulating traces.
    #[arg(long)]
    pub replacing: bool,
    /// Generator difficulty of the training levels.
    #[arg(long, default_value_t = 0)]
    pub difficulty: u32,
    /// Train on this level file in every episode.
    #[arg(long)]
    pub level: Option<PathBuf>,
    /// In the app: how held keys are read.
    #[arg(long, value_enum, default_value_t, conflicts_with = "headless")]
    pub input: InputChoice,
}

fn parse_scaling(s: &str) -> Result<Scaling, String> {
    Scaling::parse(s).ok_or_else(|| format!("`{s}` is not a scaling: use standard, range or none"))
}

impl TrainArgs {
    fn params(&self) -> Result<QLambdaParams> {
        for (name, v, lo_open) in [
            ("alpha", self.alpha, true),
            ("gamma", self.gamma, false),
            ("lambda", self.lambda, false),
            ("epsilon", self.epsilon, false),
        ] {
            if !(v.is_finite() && v <= 1.0 && (v > 0.0 || (!lo_open && v == 0.0))) {
                bail!(
                    "--{name} must be in {}0, 1], not {v}",
                    if lo_open { "(" } else { "[" }
                );
            }
        }
        Ok(QLambdaParams {
            alpha: self.alpha,
            gamma: self.gamma,
            lambda: self.lambda,
            epsilon: self.epsilon,
            traces: if self.replacing {
                TraceKind::Replacing
            } else {
                TraceKind::Accumulating
            },
            ..QLambdaParams::default()
        })
    }

    fn discretization(&self) -> Discretization {
        match self.tilings {
            1 => Discretization::Grid { bins: self.bins },
            tilings => Discretization::Tiles {
                tilings,
                bins: self.bins,
            },
        }
    }

    fn choice(&self) -> SpaceChoice {
        match self.k {
            Some(k) if !self.full => SpaceChoice::Components(k as usize),
            _ => SpaceChoice::Full,
        }
    }

    fn episode(&self) -> EpisodeConfig {
        EpisodeConfig {
            difficulty: self.difficulty,
            level_file: self.level.clone(),
            ..EpisodeConfig::default()
        }
    }

    /// The app's training session for these settings: one trial in one space.
    fn session(&self) -> Result<ExperimentConfig> {
        let params = self.params()?;
        let mut config = ExperimentConfig {
            episode: self.episode(),
            learner: LearnerConfig {
                alpha: params.alpha,
                gamma: params.gamma,
                lambda: params.lambda,
                epsilon: params.epsilon,
                traces: params.traces,
                trace_cutoff: params.cutoff,
                discretization: self.discretization(),
            },
            pca: PcaConfig::with_files(self.scaling, self.demos.clone()),
            ..ExperimentConfig::default()
        };
        let e = &mut config.experiment;
        e.spaces = vec![match self.choice() {
            SpaceChoice::Full => Space::Full,
            SpaceChoice::Components(k) => Space::Pca(k),
        }];
        e.trials = 1;
        e.episodes = self.episodes;
        e.seed = self.seed;
        config.validate()?;
        Ok(config)
    }
}

pub fn run(args: &TrainArgs) -> Result<()> {
    if !args.headless {
        return app::run(&AppOptions {
            input: args.input,
            training: args.session()?,
            start_training: true,
            ..AppOptions::default()
        });
    }
    let mut agent = match &args.resume {
        Some(path) => Agent::load(path)?,
        None => new_agent(args)?,
    };
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from(format!(
            "saves/agents/k{}-{}ep-s{}.agent",
            agent.space.label(),
            agent.episodes() + args.episodes as usize,
            args.seed
        ))
    });
    agent.episode.level_file = args.level.clone().or(agent.episode.level_file.take());
    let mut trainer = Trainer::new(agent)?;
    let start = Instant::now();
    let mut last_report = Instant::now();
    let mut ticks = 0u64;
    for e in 1..=args.episodes {
        let o = trainer.train_episode();
        ticks += o.ticks as u64;
        if last_report.elapsed().as_secs_f64() > 1.0 || e == args.episodes {
            last_report = Instant::now();
            let secs = start.elapsed().as_secs_f64();
            let a = &trainer.agent;
            eprintln!(
                "episode {e}/{}  mean reward (last 100) {:8.1}  wins {}  states {}  {:.0} episodes/s  {:.0} steps/s",
                args.episodes,
                a.recent_mean(100),
                a.wins,
                a.learner.table.len(),
                e as f64 / secs,
                ticks as f64 / secs,
            );
        }
    }
    trainer.agent.save(&out).context("saving the agent")?;
    println!(
        "trained k={} for {} episodes (total {}), saved to {}",
        trainer.agent.space.label(),
        args.episodes,
        trainer.agent.episodes(),
        out.display()
    );
    Ok(())
}

fn new_agent(args: &TrainArgs) -> Result<Agent> {
    let choice = args.choice();
    let disc = args.discretization();
    let space = match choice {
        SpaceChoice::Full => crate::learn::agent::Space::Full,
        SpaceChoice::Components(_) => {
            let demos = DemoSet::load(&args.demos)?;
            eprintln!(
                "fitting PCA on {} ({} states)",
                demos.name,
                demos.rows.len()
            );
            let pca = demos.fit(args.scaling)?;
            choice.build(&pca, &demos, disc)
        }
    };
    Ok(Agent::new(space, args.params()?, args.episode(), args.seed))
}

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

/// One episode's won, reward, distance, kills, coins and ticks.
type EpisodeRow = (bool, f64, f64, u32, u32, u32);

impl Scores {
    fn of(episodes: &[EpisodeRow]) -> Scores {
        let n = episodes.len().max(1) as f64;
        let mean = |f: &dyn Fn(&EpisodeRow) -> f64| episodes.iter().map(f).sum::<f64>() / n;
        let wins = episodes.iter().filter(|e| e.0).count() as u32;
        Scores {
            episodes: episodes.len() as u32,
            wins,
            win_rate: wins as f64 / n,
            mean_reward: mean(&|e| e.1),
            mean_distance: mean(&|e| e.2),
            mean_kills: mean(&|e| e.3 as f64),
            mean_coins: mean(&|e| e.4 as f64),
            mean_ticks: mean(&|e| e.5 as f64),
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

pub fn run_evaluate(args: &EvaluateArgs) -> Result<()> {
    if let Some(kind) = args.agent {
        return evaluate_builtin(kind, args);
    }
    let Some(file) = &args.file else {
        bail!("name a saved agent, or a built-in player with --agent");
    };
    let agent = Agent::load(file)?;
    let outcomes = evaluate(&agent, args.episodes as usize, args.seed)?;
    let rows: Vec<_> = outcomes
        .iter()
        .map(|o| {
            (
                o.win,
                o.reward,
                o.distance as f64,
                o.kills,
                o.coins,
                o.ticks,
            )
        })
        .collect();
    let e = Evaluation {
        agent: file.display().to_string(),
        space: agent.space.label(),
        episodes_trained: agent.episodes(),
        scores: Scores::of(&rows),
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&e)?);
    } else {
        println!(
            "{} (k={}, {} episodes trained), {} greedy episodes:\n{}",
            e.agent,
            e.space,
            e.episodes_trained,
            e.scores.episodes,
            e.scores.lines()
        );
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
    let rows: Vec<_> = infos
        .iter()
        .map(|i| {
            (
                i.won,
                i.total_reward,
                i.distance as f64,
                i.kills,
                i.coins,
                i.ticks,
            )
        })
        .collect();
    let e = BuiltinEvaluation {
        agent: kind.name(),
        difficulty: config.difficulty,
        level: args.level.as_ref().map(|p| p.display().to_string()),
        scores: Scores::of(&rows),
        ms_per_tick: 1e3 * elapsed / ticks.max(1) as f64,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&e)?);
    } else {
        let on = match &e.level {
            Some(level) => level.clone(),
            None => format!("difficulty-{} levels", e.difficulty),
        };
        println!(
            "{}, {} episodes on {on}:\n{}\n  {:.3} ms per tick",
            e.agent,
            e.scores.episodes,
            e.scores.lines(),
            e.ms_per_tick
        );
    }
    Ok(())
}
