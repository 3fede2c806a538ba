//! `mario-pca train`: open the app's Train screen and train there, or with `--headless`
//! train one agent and save it; `mario-pca evaluate`: play a saved agent greedily and
//! report how it does.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;

use crate::app::terminal::InputChoice;
use crate::app::{self, AppOptions};
use crate::cli::trace::parse_reading;
use crate::experiment::{ExperimentConfig, LearnerConfig, PcaConfig};
use crate::learn::agent::{Agent, Space as AgentSpace};
use crate::learn::demo::{AgentKind, play_agent};
use crate::learn::discretize::Discretization;
use crate::learn::env::EpisodeConfig;
use crate::learn::iterative::Schedule;
use crate::learn::pca::Scaling;
use crate::learn::qlambda::{QLambdaParams, TraceKind};
use crate::learn::reward::{Reading, RewardWeights};
use crate::learn::setup::{DemoSet, SpaceChoice};
use crate::learn::train::{Trainer, evaluate};

#[derive(Args, Debug)]
pub struct TrainArgs {
    /// Learn in the first K principal components (1–9).
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=9), conflicts_with = "full", required_unless_present_any = ["full", "resume"])]
    pub k: Option<u8>,
    /// Learn in the full 9-variable state.
    #[arg(long)]
    pub full: bool,
    /// Episodes to train.
    #[arg(long, default_value_t = 5000)]
    pub episodes: u32,
    /// Seeds the episodes and the agent's exploration (with --headless, the agent's
    /// seed; in the app, the session's master seed, as the experiment's) [default: 1].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Train here, without the app, printing progress to stderr.
    #[arg(long)]
    pub headless: bool,
    /// Where to save the agent; default `saves/agents/k<K>-<N>ep-s<S>.agent`.
    #[arg(long, requires = "headless")]
    pub out: Option<PathBuf>,
    /// Go on training this saved agent, exactly as if it had never stopped: it keeps its
    /// own state space, learner, levels and seed, so options that set those are refused.
    #[arg(long, requires = "headless")]
    pub resume: Option<PathBuf>,
    /// Demonstrations to fit PCA on; default: saves/demos/expert.demo.
    #[arg(long, num_args = 1..)]
    pub demos: Vec<PathBuf>,
    /// How features are scaled before PCA: standard, range or none [default: standard].
    #[arg(long, value_parser = parse_scaling)]
    pub scaling: Option<Scaling>,
    /// Bins per component [default: 10].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub bins: Option<u32>,
    /// Tile coding with this many tilings (1 = a plain grid) [default: 32].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=64))]
    pub tilings: Option<u32>,
    /// `fixed`: learn in all K components from the start; `iterative`: start in one and
    /// add one at each switch, up to K (the full state is always fixed) [default: fixed].
    #[arg(long, value_parser = parse_schedule)]
    pub schedule: Option<Schedule>,
    /// Learning rate [default: 0.01].
    #[arg(long)]
    pub alpha: Option<f64>,
    /// Discount [default: 0.9].
    #[arg(long)]
    pub gamma: Option<f64>,
    /// Trace decay [default: 0.5].
    #[arg(long)]
    pub lambda: Option<f64>,
    /// Exploration rate [default: 0.05].
    #[arg(long)]
    pub epsilon: Option<f64>,
    /// Replacing instead of accumulating traces.
    #[arg(long)]
    pub replacing: bool,
    /// Generator difficulty of the training levels [default: 0].
    #[arg(long)]
    pub difficulty: Option<u32>,
    /// Train on this level file in every episode.
    #[arg(long)]
    pub level: Option<PathBuf>,
    /// What the reward's stomp weight pays for: `original` (each stomp, the benchmark's)
    /// or `kills` (each kill of any kind). A resumed agent keeps its own.
    #[arg(long, default_value = "original", value_parser = parse_reading, conflicts_with = "resume")]
    pub reward: Reading,
    /// In the app: how held keys are read.
    #[arg(long, value_enum, default_value_t, conflicts_with = "headless")]
    pub input: InputChoice,
}

fn parse_schedule(s: &str) -> Result<Schedule, String> {
    Schedule::parse(s).ok_or_else(|| format!("`{s}` is not a schedule: use fixed or iterative"))
}

fn parse_scaling(s: &str) -> Result<Scaling, String> {
    Scaling::parse(s).ok_or_else(|| format!("`{s}` is not a scaling: use standard, range or none"))
}

impl TrainArgs {
    fn seed(&self) -> u64 {
        self.seed.unwrap_or(1)
    }

    fn params(&self) -> Result<QLambdaParams> {
        let default = QLambdaParams::default();
        let params = QLambdaParams {
            alpha: self.alpha.unwrap_or(default.alpha),
            gamma: self.gamma.unwrap_or(default.gamma),
            lambda: self.lambda.unwrap_or(default.lambda),
            epsilon: self.epsilon.unwrap_or(default.epsilon),
            traces: if self.replacing {
                TraceKind::Replacing
            } else {
                TraceKind::Accumulating
            },
            ..default
        };
        if let Some((name, message)) = params.problems().into_iter().next() {
            bail!("--{name} {message}");
        }
        Ok(params)
    }

    fn discretization(&self) -> Discretization {
        let default = LearnerConfig::default().discretization;
        let bins = self.bins.unwrap_or(default.bins());
        match self.tilings.unwrap_or(default.tilings() as u32) {
            1 => Discretization::Grid { bins },
            tilings => Discretization::Tiles { tilings, bins },
        }
    }

    fn choice(&self) -> SpaceChoice {
        match self.k {
            Some(k) if !self.full => SpaceChoice::Pca(k as usize),
            _ => SpaceChoice::Full,
        }
    }

    fn episode(&self) -> EpisodeConfig {
        EpisodeConfig {
            difficulty: self.difficulty.unwrap_or(0),
            level_file: self.level.clone(),
            reward: RewardWeights::with_reading(self.reward),
            ..EpisodeConfig::default()
        }
    }

    /// The options given that would change what a resumed `agent` is, each as `--name
    /// value (the agent's: value)`.
    fn conflicts_with(&self, agent: &Agent) -> Vec<String> {
        let mut out = Vec::new();
        let mut differs = |given: bool, name: &str, value: String, saved: String| {
            if given && value != saved {
                let flag = match value.as_str() {
                    "" => format!("--{name}"),
                    value => format!("--{name} {value}"),
                };
                out.push(format!("{flag} (the agent's: {saved})"));
            }
        };
        let p = *agent.learner.params();
        for (name, given, saved) in [
            ("alpha", self.alpha, p.alpha),
            ("gamma", self.gamma, p.gamma),
            ("lambda", self.lambda, p.lambda),
            ("epsilon", self.epsilon, p.epsilon),
        ] {
            differs(
                given.is_some(),
                name,
                given.unwrap_or_default().to_string(),
                saved.to_string(),
            );
        }
        differs(
            self.replacing,
            "replacing",
            "traces".into(),
            format!("{:?} traces", p.traces).to_lowercase(),
        );
        let space = match &agent.space {
            AgentSpace::Full => "full".to_string(),
            AgentSpace::Pca { k, .. } => format!("k {k}"),
        };
        match self.k {
            Some(k) => differs(true, "k", k.to_string(), space.replace("k ", "")),
            None => differs(self.full, "full", String::new(), space.replace("full", "")),
        }
        if let AgentSpace::Pca { discretization, .. } = &agent.space {
            let (tilings, bins) = match *discretization {
                Discretization::Grid { bins } => (1, bins),
                Discretization::Tiles { tilings, bins } => (tilings, bins),
            };
            let given = |v: Option<u32>| v.map(|v| v.to_string()).unwrap_or_default();
            differs(
                self.bins.is_some(),
                "bins",
                given(self.bins),
                bins.to_string(),
            );
            differs(
                self.tilings.is_some(),
                "tilings",
                given(self.tilings),
                tilings.to_string(),
            );
        }
        let saved = match agent.stages {
            Some(_) => Schedule::Iterative,
            None => Schedule::Fixed,
        };
        differs(
            self.schedule.is_some(),
            "schedule",
            self.schedule.unwrap_or_default().name().into(),
            saved.name().into(),
        );
        // The basis is fitted once, when the agent is made.
        differs(
            self.scaling.is_some() || !self.demos.is_empty(),
            "scaling/--demos",
            "(a new basis)".into(),
            "its own basis".into(),
        );
        differs(
            self.difficulty.is_some(),
            "difficulty",
            self.difficulty.unwrap_or_default().to_string(),
            agent.episode.difficulty.to_string(),
        );
        let saved_level = match &agent.episode.level_file {
            Some(path) => path.display().to_string(),
            None => "generated levels".into(),
        };
        differs(
            self.level.is_some(),
            "level",
            self.level
                .as_ref()
                .map(|p| p.display().to_string())
                .unwrap_or_default(),
            saved_level,
        );
        differs(
            self.seed.is_some(),
            "seed",
            self.seed().to_string(),
            agent.seed.to_string(),
        );
        out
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
                schedule: self.schedule.unwrap_or_default(),
            },
            pca: PcaConfig::with_files(self.scaling.unwrap_or_default(), self.demos.clone()),
            ..ExperimentConfig::default()
        };
        let e = &mut config.experiment;
        e.spaces = vec![self.choice()];
        e.trials = 1;
        e.episodes = self.episodes;
        e.seed = self.seed();
        config.validate()?;
        Ok(config)
    }
}

/// The agent `--resume` names, refused if other options given would change it.
fn resumed(path: &std::path::Path, args: &TrainArgs) -> Result<Agent> {
    let agent = Agent::load(path)?;
    let conflicts = args.conflicts_with(&agent);
    if !conflicts.is_empty() {
        bail!(
            "{}: a resumed agent goes on with its own settings, and these options would \
             change them: {}; leave them out (or train a new agent)",
            path.display(),
            conflicts.join(", ")
        );
    }
    Ok(agent)
}

pub fn run(args: &TrainArgs) -> Result<()> {
    if args.resume.is_none()
        && matches!(args.choice(), SpaceChoice::Full)
        && args.schedule == Some(Schedule::Iterative)
    {
        bail!(
            "--schedule iterative brings a PCA space's components in one at a time; \
             the full state has none: use it with --k"
        );
    }
    if !args.headless {
        return app::run(&AppOptions {
            input: args.input,
            training: args.session()?,
            start_training: true,
            ..AppOptions::default()
        });
    }
    let agent = match &args.resume {
        Some(path) => resumed(path, args)?,
        None => new_agent(args)?,
    };
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from(format!(
            "saves/agents/k{}-{}ep-s{}.agent",
            agent.space.label(),
            agent.episodes() + args.episodes as usize,
            agent.seed
        ))
    });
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
                "episode {e}/{}  mean reward (last 100) {:8.1}  wins {}  states {}{}  {:.0} episodes/s  {:.0} steps/s",
                args.episodes,
                a.recent_mean(100),
                a.wins,
                a.learner.table().len(),
                stage(a).map_or_else(String::new, |s| format!("  {s}")),
                e as f64 / secs,
                ticks as f64 / secs,
            );
        }
    }
    trainer.agent.save(&out).context("saving the agent")?;
    say!(
        "trained k={} for {} episodes (total {}{}), saved to {}",
        trainer.agent.space.label(),
        args.episodes,
        trainer.agent.episodes(),
        stage(&trainer.agent).map_or_else(String::new, |s| format!(", iterative, {s}")),
        out.display()
    )?;
    Ok(())
}

/// Under the iterative schedule, `dims 2/4`: the components it learns in now, of k.
fn stage(agent: &Agent) -> Option<String> {
    agent
        .stages
        .as_ref()
        .map(|_| format!("dims {}/{}", agent.dims(), agent.space.dims()))
}

fn new_agent(args: &TrainArgs) -> Result<Agent> {
    let choice = args.choice();
    let disc = args.discretization();
    let space = match choice {
        SpaceChoice::Full => AgentSpace::Full,
        SpaceChoice::Pca(_) => {
            let demos = DemoSet::load(&args.demos)?;
            eprintln!(
                "fitting PCA on {} ({} states)",
                demos.name,
                demos.rows.len()
            );
            let pca = demos.fit(args.scaling.unwrap_or_default())?;
            choice.build(&pca, &demos, disc)
        }
    };
    Ok(
        Agent::new(space, args.params()?, args.episode(), args.seed())
            .with_schedule(args.schedule.unwrap_or_default()),
    )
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
