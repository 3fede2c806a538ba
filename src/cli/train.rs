//! `mario-pca train`: open the app's Train screen and train there, or with `--headless`
//! train one agent and save it. The agent is the experiment's: the options (over an
//! optional `--config` file) make an experiment configuration of one trial, and
//! `experiment::trial` builds the agent from it as it does a trial's.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;

#[cfg(feature = "tui")]
use crate::app::{self, AppOptions, terminal::InputChoice};
use crate::cli::trace::parse_reading;
use crate::experiment::config::ExperimentSection;
use crate::experiment::live::{agent_file_name, unused_path};
use crate::experiment::trial::Fits;
use crate::experiment::{ExperimentConfig, Job, LearnerConfig};
use crate::learn::agent::Agent;
use crate::learn::discretize::Discretization;
use crate::learn::iterative::Schedule;
use crate::learn::pca::Scaling;
use crate::learn::qlambda::TraceKind;
use crate::learn::reward::Reading;
use crate::learn::setup::{DemoSource, SpaceChoice};
use crate::learn::train::Trainer;

/// The seed of a trained agent when `--seed` is not given.
const DEFAULT_SEED: u64 = 1;

#[derive(Args, Debug)]
pub struct TrainArgs {
    /// Learn in the first K principal components (1–9), or in `identity`: the 9
    /// variables scaled as for PCA and discretized as the components are.
    #[arg(long, value_name = "K", conflicts_with = "full", required_unless_present_any = ["full", "resume"])]
    pub k: Option<SpaceChoice>,
    /// Learn in the full 9-variable state, an exact table.
    #[arg(long)]
    pub full: bool,
    /// Episodes to train.
    #[arg(long, default_value_t = ExperimentSection::default().episodes)]
    pub episodes: u32,
    /// Seeds the episodes and the agent's exploration (with --headless, the agent's
    /// seed; in the app, the session's master seed, as the experiment's) [default: 1].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Train here, without the app, printing progress to stderr.
    #[arg(long)]
    pub headless: bool,
    /// Where to save the agent; default `saves/agents/k<K>-<N>ep-s<S>.agent`, or
    /// `…-2.agent` and on if that is taken.
    #[arg(long, requires = "headless")]
    pub out: Option<PathBuf>,
    /// Go on training this saved agent, exactly as if it had never stopped: it keeps its
    /// own state space, learner, levels and seed, so options that set those are refused.
    #[arg(long, requires = "headless", conflicts_with = "config")]
    pub resume: Option<PathBuf>,
    /// Train as an experiment configuration's trial does: its [episode], [learner] and
    /// [pca] sections (any demonstration source, random projections), the options below
    /// overriding them; the state space, episodes and seed come from the options above.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Demonstrations to fit PCA on; default: saves/demos/expert.demo.
    #[arg(long, num_args = 1..)]
    pub demos: Vec<PathBuf>,
    #[arg(long, value_parser = parse_scaling, help = with_default(
        "How features are scaled before PCA: standard, range or none",
        defaults().pca.scaling.name(),
    ))]
    pub scaling: Option<Scaling>,
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1000), help = with_default(
        "Bins per component",
        learner().discretization.bins(),
    ))]
    pub bins: Option<u32>,
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=64), help = with_default(
        "Tile coding with this many tilings (1 = a plain grid)",
        learner().discretization.tilings(),
    ))]
    pub tilings: Option<u32>,
    #[arg(long, value_parser = parse_schedule, help = with_default(
        "`fixed`: learn in all K components from the start; `iterative`: start in one and \
         add one at each switch, up to K (identity and the full state are always fixed)",
        learner().schedule.name(),
    ))]
    pub schedule: Option<Schedule>,
    #[arg(long, help = with_default("Learning rate", learner().alpha))]
    pub alpha: Option<f64>,
    #[arg(long, help = with_default("Discount", learner().gamma))]
    pub gamma: Option<f64>,
    #[arg(long, help = with_default("Trace decay", learner().lambda))]
    pub lambda: Option<f64>,
    #[arg(long, help = with_default("Exploration rate", learner().epsilon))]
    pub epsilon: Option<f64>,
    /// Replacing instead of accumulating traces.
    #[arg(long)]
    pub replacing: bool,
    #[arg(long, help = with_default(
        "Generator difficulty of the training levels",
        defaults().episode.difficulty,
    ))]
    pub difficulty: Option<u32>,
    /// Train on this level file in every episode.
    #[arg(long)]
    pub level: Option<PathBuf>,
    #[arg(long, value_parser = parse_reading, conflicts_with = "resume", help = with_default(
        "What the reward's stomp weight pays for: `original` (each stomp, the benchmark's) \
         or `kills` (each kill of any kind). A resumed agent keeps its own",
        defaults().episode.reward.reading.name(),
    ))]
    pub reward: Option<Reading>,
    /// In the app: how held keys are read.
    #[cfg(feature = "tui")]
    #[arg(long, value_enum, default_value_t, conflicts_with = "headless")]
    pub input: InputChoice,
}

fn defaults() -> ExperimentConfig {
    ExperimentConfig::default()
}

fn learner() -> LearnerConfig {
    LearnerConfig::default()
}

/// An option's help with the default the configuration gives it (with `--config`, the
/// file's value is the default instead).
fn with_default(what: &str, value: impl std::fmt::Display) -> String {
    format!("{what} [default: {value}]")
}

fn parse_schedule(s: &str) -> Result<Schedule, String> {
    Schedule::parse(s).ok_or_else(|| format!("`{s}` is not a schedule: use fixed or iterative"))
}

fn parse_scaling(s: &str) -> Result<Scaling, String> {
    Scaling::parse(s).ok_or_else(|| format!("`{s}` is not a scaling: use standard, range or none"))
}

impl TrainArgs {
    fn seed(&self) -> u64 {
        self.seed.unwrap_or(DEFAULT_SEED)
    }

    fn choice(&self) -> SpaceChoice {
        match self.k {
            Some(k) if !self.full => k,
            _ => SpaceChoice::Full,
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
        let p = *agent.learner().params();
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
        let space = agent.space().phrase();
        match self.k {
            Some(k) => differs(true, "k", k.to_string(), space.replace("k ", "")),
            None => differs(self.full, "full", String::new(), space.replace("full", "")),
        }
        if let Some(discretization) = agent.space().binned().map(|b| b.discretization) {
            let given = |v: Option<u32>| v.map(|v| v.to_string()).unwrap_or_default();
            differs(
                self.bins.is_some(),
                "bins",
                given(self.bins),
                discretization.bins().to_string(),
            );
            differs(
                self.tilings.is_some(),
                "tilings",
                given(self.tilings),
                discretization.tilings().to_string(),
            );
        }
        let saved = match agent.stages() {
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

    /// The experiment configuration of what these options train: the `--config` file's
    /// (or the default) with the options given over it, one trial in one space. The app's
    /// training session runs it; `--headless` builds its one agent from it.
    fn config(&self) -> Result<ExperimentConfig> {
        let mut config = match &self.config {
            Some(path) => ExperimentConfig::load(path)?,
            None => ExperimentConfig::default(),
        };
        let episode = &mut config.episode;
        episode.difficulty = self.difficulty.unwrap_or(episode.difficulty);
        if let Some(level) = &self.level {
            episode.level_file = Some(level.clone());
        }
        episode.reward.reading = self.reward.unwrap_or(episode.reward.reading);

        let l = &mut config.learner;
        l.alpha = self.alpha.unwrap_or(l.alpha);
        l.gamma = self.gamma.unwrap_or(l.gamma);
        l.lambda = self.lambda.unwrap_or(l.lambda);
        l.epsilon = self.epsilon.unwrap_or(l.epsilon);
        if self.replacing {
            l.traces = TraceKind::Replacing;
        }
        l.schedule = self.schedule.unwrap_or(l.schedule);
        if self.bins.is_some() || self.tilings.is_some() {
            let d = l.discretization;
            l.discretization = Discretization::from_counts(
                self.bins.unwrap_or(d.bins()),
                self.tilings.unwrap_or(d.tilings() as u32),
            );
        }
        // A file's values were checked as it was read: what is out of range now was given
        // here.
        if let Some((name, message)) = l.params().problems().into_iter().next() {
            bail!("--{name} {message}");
        }
        if !matches!(self.choice(), SpaceChoice::Pca(_)) && l.schedule == Schedule::Iterative {
            let space = match self.choice() {
                SpaceChoice::Identity => "identity keeps the 9 variables whole",
                _ => "the full state has none",
            };
            bail!(
                "--schedule iterative brings a PCA space's components in one at a time; \
                 {space}: use it with --k 1 to 9"
            );
        }

        let pca = &mut config.pca;
        pca.scaling = self.scaling.unwrap_or(pca.scaling);
        if !self.demos.is_empty() {
            pca.source = DemoSource::Files;
            pca.demos = self.demos.clone();
            pca.agent = None;
        }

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
fn resumed(path: &Path, args: &TrainArgs) -> Result<Agent> {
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

/// The agent `config` (of one trial) starts from, as that trial's would be but seeded
/// with `--seed` itself.
fn new_agent(config: &ExperimentConfig, args: &TrainArgs) -> Result<Agent> {
    let fits = Fits::default();
    if let Some((name, states)) = fits.demonstrations(config)? {
        eprintln!("PCA fitted on {name} ({states} states)");
    }
    let job = Job {
        space: args.choice(),
        trial: 0,
        seed: args.seed(),
    };
    fits.new_agent(config, &job)
}

#[cfg(feature = "tui")]
fn in_the_app(args: &TrainArgs, config: ExperimentConfig) -> Result<()> {
    app::run(&AppOptions {
        input: args.input,
        training: config,
        start_training: true,
        ..AppOptions::default()
    })
}

#[cfg(not(feature = "tui"))]
fn in_the_app(_: &TrainArgs, _: ExperimentConfig) -> Result<()> {
    bail!(
        "this mario-pca was built without the terminal app (cargo feature `tui`): \
         train with --headless"
    )
}

/// Where the trained agent goes: `--out` (the user named it, so it may replace a file),
/// else a free name in `saves/agents/`, so that a default name never replaces an agent
/// trained before (say with the same seed and another `--scaling`).
fn save_path(args: &TrainArgs, agent: &Agent) -> PathBuf {
    if let Some(out) = &args.out {
        return out.clone();
    }
    let name = agent_file_name(
        &agent.space().label(),
        None,
        agent.episodes() + args.episodes as usize,
        agent.seed,
    );
    unused_path(Path::new("saves/agents"), &name)
}

pub fn run(args: &TrainArgs) -> Result<()> {
    let agent = match &args.resume {
        Some(path) => resumed(path, args)?,
        None => {
            let config = args.config()?;
            if !args.headless {
                return in_the_app(args, config);
            }
            new_agent(&config, args)?
        }
    };
    let out = save_path(args, &agent);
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
                a.learner().table().len(),
                stage(a).map_or_else(String::new, |s| format!("  {s}")),
                e as f64 / secs,
                ticks as f64 / secs,
            );
        }
    }
    trainer.agent.save(&out).context("saving the agent")?;
    say!(
        "trained k={} for {} episodes (total {}{}), saved to {}",
        trainer.agent.space().label(),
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
        .stages()
        .map(|_| format!("dims {}/{}", agent.dims(), agent.space().dims()))
}
