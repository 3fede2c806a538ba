//! The environment in the Gymnasium shape: `reset(seed) → (features, info)` and
//! `step(action) → (features, reward, terminated, truncated, info)`. The learner, the
//! demonstrators, the terminal app and the tests all play through it.
//!
//! An episode is a level and a starting mode. By default (the paper's setup) the level
//! is generated from a seed drawn uniformly from 0..=10⁶ at difficulty 0, and the mode is
//! drawn uniformly from small, large and fire; the limit is 3000 ticks. Winning or dying
//! by a creature or a pit *terminates* an episode; running out of time *truncates* it
//! (a limit outside the game), though the engine counts it a death and the reward's death
//! weight applies, as in the paper.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::engine::generator::{GenParams, generate};
use crate::engine::{
    Buttons, DeathCause, Level, Mode, Status, Theme, TickEvents, World, WorldConfig,
};
use crate::engine::{LevelTextError, level_text};
use crate::files::content_hash;
use crate::learn::actions::buttons;
use crate::learn::features::{FeatureTracker, Features};
use crate::learn::reward::RewardWeights;

/// Where the levels of an episode come from.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EpisodeConfig {
    /// Generator difficulty.
    pub difficulty: u32,
    /// Level type of generated levels.
    pub theme: Theme,
    /// Length of generated levels, in tiles.
    pub length: usize,
    /// Level seeds are drawn uniformly from `0..=level_seeds`.
    pub level_seeds: u64,
    /// Play this level file in every episode instead of generated levels.
    pub level_file: Option<PathBuf>,
    /// Starting modes, one drawn uniformly per episode.
    pub modes: Vec<Mode>,
    /// Ticks before a time-out, at least 1: every episode ends.
    pub time_limit: u32,
    pub reward: RewardWeights,
}

impl Default for EpisodeConfig {
    fn default() -> Self {
        EpisodeConfig {
            difficulty: 0,
            theme: Theme::Overground,
            length: 256,
            level_seeds: 1_000_000,
            level_file: None,
            modes: Mode::ALL.to_vec(),
            time_limit: 3000,
            reward: RewardWeights::default(),
        }
    }
}

/// The longest episode time limit, in ticks: an hour of game time (the benchmark's
/// default is 200 seconds), so that no episode runs unbounded.
pub const MAX_TIME_LIMIT: u32 = 24 * 60 * 60;

/// Which level an episode plays.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum LevelSource {
    Generated(GenParams),
    /// A level file, with a hash of its contents to tell if it changed since.
    File {
        path: PathBuf,
        hash: u64,
    },
}

impl LevelSource {
    /// Read a level file and remember its contents' hash.
    pub fn file(path: &Path) -> Result<(LevelSource, Level), LevelTextError> {
        let bytes = level_text::read_file(path)?;
        let level = level_text::parse(&bytes, &path.display().to_string())?;
        let source = LevelSource::File {
            path: path.to_path_buf(),
            hash: content_hash(&bytes),
        };
        Ok((source, level))
    }

    /// Build the level. A file must still hold what it held when the source was made.
    pub fn load(&self) -> Result<Level, LevelTextError> {
        match self {
            LevelSource::Generated(p) => Ok(generate(p)),
            LevelSource::File { path, hash } => {
                let (now, level) = LevelSource::file(path)?;
                match now {
                    LevelSource::File { hash: h, .. } if h != *hash => Err(LevelTextError {
                        origin: path.display().to_string(),
                        line: 0,
                        column: 0,
                        message: "the level file has changed since it was recorded".into(),
                    }),
                    _ => Ok(level),
                }
            }
        }
    }

    /// A short description for lists and summaries.
    pub fn describe(&self) -> String {
        match self {
            LevelSource::Generated(p) => format!(
                "seed {} difficulty {} {}",
                p.seed,
                p.difficulty,
                p.theme.name()
            ),
            LevelSource::File { path, .. } => path.display().to_string(),
        }
    }
}

/// One episode's level and starting mode.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EpisodeSpec {
    pub level: LevelSource,
    pub mode: Mode,
    pub time_limit: u32,
}

/// What the environment reports besides the features.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct Info {
    /// Ticks played this episode.
    pub ticks: u32,
    /// How far right Mario has got, in pixels.
    pub distance: f32,
    pub coins: u32,
    pub kills: u32,
    /// The reward summed over the episode so far.
    pub total_reward: f64,
    pub won: bool,
    pub death: Option<DeathCause>,
    /// This tick's events.
    pub events: TickEvents,
}

/// The result of one step.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Step {
    pub features: Features,
    pub reward: f64,
    /// The episode ended inside the game: a win, or a death by a creature or a pit.
    pub terminated: bool,
    /// The episode ended at the time limit.
    pub truncated: bool,
    pub info: Info,
}

impl Step {
    pub fn done(&self) -> bool {
        self.terminated || self.truncated
    }
}

/// Why an environment could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum EnvError {
    #[error(transparent)]
    Level(#[from] LevelTextError),
    #[error("the episode configuration lists no starting modes")]
    NoModes,
    #[error(
        "the episode configuration sets no time limit: an agent that stands still would never \
         finish; give a number of ticks (24 a second)"
    )]
    NoTimeLimit,
    #[error("the episode time limit is {0} ticks; at most {MAX_TIME_LIMIT} (an hour of game time)")]
    TimeLimitTooLong(u32),
}

/// The environment.
#[derive(Clone, Debug)]
pub struct Env {
    config: EpisodeConfig,
    /// The level file every episode plays, loaded once.
    file_level: Option<(LevelSource, Arc<Level>)>,
    rng: ChaCha8Rng,
    world: World,
    tracker: FeatureTracker,
    spec: EpisodeSpec,
    info: Info,
}

impl Env {
    pub fn new(config: EpisodeConfig) -> Result<Env, EnvError> {
        if config.modes.is_empty() {
            return Err(EnvError::NoModes);
        }
        if config.time_limit == 0 {
            return Err(EnvError::NoTimeLimit);
        }
        if config.time_limit > MAX_TIME_LIMIT {
            return Err(EnvError::TimeLimitTooLong(config.time_limit));
        }
        let file_level = match &config.level_file {
            Some(path) => {
                let (source, level) = LevelSource::file(path)?;
                Some((source, Arc::new(level)))
            }
            None => None,
        };
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let spec = draw_spec(&config, &file_level, &mut rng);
        let (world, tracker) = start(&spec, file_level.as_ref().map(|f| &f.1))?;
        Ok(Env {
            config,
            file_level,
            rng,
            world,
            tracker,
            spec,
            info: Info::default(),
        })
    }

    /// Start a new episode. With a seed the environment's generator is re-seeded first
    /// (as Gymnasium does); without one it continues, so a run of resets after one seeded
    /// reset is a fixed sequence of episodes.
    pub fn reset(&mut self, seed: Option<u64>) -> (Features, Info) {
        if let Some(s) = seed {
            self.rng = ChaCha8Rng::seed_from_u64(s);
        }
        let spec = draw_spec(&self.config, &self.file_level, &mut self.rng);
        self.reset_to(spec)
            .expect("drawn episodes use the loaded level or a generated one")
    }

    /// Re-seed the episode stream without starting an episode: the next `reset(None)`
    /// draws the stream's first episode.
    pub fn reseed(&mut self, seed: u64) {
        self.rng = ChaCha8Rng::seed_from_u64(seed);
    }

    /// The episode stream where it stands: the next `reset(None)` draws from here.
    pub fn stream(&self) -> &ChaCha8Rng {
        &self.rng
    }

    /// Go on with `stream` (one taken from [`Env::stream`]) as the episode stream.
    pub fn set_stream(&mut self, stream: ChaCha8Rng) {
        self.rng = stream;
    }

    /// Start a given episode.
    pub fn reset_to(&mut self, spec: EpisodeSpec) -> Result<(Features, Info), EnvError> {
        let file = match (&spec.level, &self.file_level) {
            (LevelSource::File { .. }, Some((source, level))) if *source == spec.level => {
                Some(level)
            }
            _ => None,
        };
        let (world, tracker) = start(&spec, file)?;
        self.world = world;
        self.tracker = tracker;
        self.spec = spec;
        self.info = Info {
            distance: self.world.mario().x,
            ..Info::default()
        };
        Ok((self.tracker.update(&self.world), self.info))
    }

    /// Play one tick with action `a` (0..12).
    pub fn step(&mut self, a: usize) -> Step {
        self.step_buttons(buttons(a))
    }

    /// Play one tick with any buttons held (a person's or a recording's).
    pub fn step_buttons(&mut self, b: Buttons) -> Step {
        let events = self.world.step(b);
        let features = self.tracker.update(&self.world);
        let reward = self.config.reward.reward(&events);
        let info = &mut self.info;
        info.ticks = self.world.ticks();
        info.distance = info.distance.max(self.world.mario().x);
        info.coins += events.coins as u32;
        info.kills += events.kills();
        info.total_reward += reward;
        info.events = events;
        let status = self.world.status();
        info.won = status == Status::Won;
        if let Some(d) = events.death {
            info.death = Some(d);
        }
        let over = status != Status::Running;
        let truncated = over && self.world.mario().death_cause == Some(DeathCause::TimeOut);
        Step {
            features,
            reward,
            terminated: over && !truncated,
            truncated,
            info: *info,
        }
    }

    pub fn world(&self) -> &World {
        &self.world
    }

    pub fn spec(&self) -> &EpisodeSpec {
        &self.spec
    }

    pub fn config(&self) -> &EpisodeConfig {
        &self.config
    }

    pub fn info(&self) -> &Info {
        &self.info
    }

    /// The environment's own generator, for players that share its stream.
    pub fn rng(&mut self) -> &mut impl Rng {
        &mut self.rng
    }
}

fn draw_spec(
    config: &EpisodeConfig,
    file: &Option<(LevelSource, Arc<Level>)>,
    rng: &mut ChaCha8Rng,
) -> EpisodeSpec {
    let level = match file {
        Some((source, _)) => source.clone(),
        None => LevelSource::Generated(GenParams {
            seed: rng.random_range(0..=config.level_seeds),
            difficulty: config.difficulty,
            theme: config.theme,
            length: config.length,
            ..GenParams::default()
        }),
    };
    let mode = config.modes[rng.random_range(0..config.modes.len())];
    EpisodeSpec {
        level,
        mode,
        time_limit: config.time_limit,
    }
}

fn start(
    spec: &EpisodeSpec,
    loaded: Option<&Arc<Level>>,
) -> Result<(World, FeatureTracker), EnvError> {
    let level = match loaded {
        Some(level) => Arc::clone(level),
        None => Arc::new(spec.level.load()?),
    };
    let world = World::new(level, &spec.world_config());
    let tracker = FeatureTracker::new(&world);
    Ok((world, tracker))
}

impl EpisodeSpec {
    /// How the episode's world is set up besides its level: the mode, the time limit, and
    /// what a block's power-up draw depends on. A level file plays at difficulty 0.
    pub fn world_config(&self) -> WorldConfig {
        let difficulty = match &self.level {
            LevelSource::Generated(p) => p.difficulty,
            LevelSource::File { .. } => 0,
        };
        WorldConfig {
            mode: self.mode,
            time_limit: self.time_limit,
            start: None,
            // As the benchmark, whose bump generator starts afresh from 0 every episode.
            seed: 0,
            difficulty,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_seeded_reset_starts_the_same_episode_and_resets_continue_the_stream() {
        let mut env = Env::new(EpisodeConfig::default()).unwrap();
        env.reset(Some(5));
        let first = env.spec().clone();
        let second = {
            env.reset(None);
            env.spec().clone()
        };
        env.reset(Some(5));
        assert_eq!(*env.spec(), first);
        env.reset(None);
        assert_eq!(*env.spec(), second);
        assert_ne!(first, second);
    }

    #[test]
    fn an_episode_ends_and_reports_why() {
        let config = EpisodeConfig {
            time_limit: 40,
            modes: vec![Mode::Small],
            ..EpisodeConfig::default()
        };
        let mut env = Env::new(config).unwrap();
        env.reset(Some(1));
        let mut last = None;
        for _ in 0..40 {
            let s = env.step(0);
            if s.done() {
                last = Some(s);
                break;
            }
        }
        let s = last.expect("the 40-tick limit ends it");
        assert!(s.truncated && !s.terminated);
        assert_eq!(s.info.death, Some(DeathCause::TimeOut));
        assert_eq!(s.reward, -512.0);
        assert_eq!(s.info.ticks, 40);
        assert_eq!(s.info.total_reward, -512.0);
    }

    #[test]
    fn modes_are_drawn_from_the_configured_ones() {
        let mut env = Env::new(EpisodeConfig::default()).unwrap();
        let mut seen = std::collections::BTreeSet::new();
        for i in 0..60 {
            env.reset(if i == 0 { Some(3) } else { None });
            seen.insert(env.spec().mode.code());
            if let LevelSource::Generated(p) = &env.spec().level {
                assert!(p.seed <= 1_000_000 && p.difficulty == 0);
            }
        }
        assert_eq!(seen.len(), 3);
        assert!(
            Env::new(EpisodeConfig {
                modes: vec![],
                ..EpisodeConfig::default()
            })
            .is_err()
        );
    }
}
