//! Demonstrations: what was played, episode by episode — the level and start, the buttons
//! held each tick and the features after it. PCA is fitted on their features; since the
//! engine is deterministic, the buttons alone replay an episode.

use std::path::Path;

use crate::engine::Buttons;
use crate::files::{self, FileError, Kind};
pub use crate::learn::demonstrators::AgentKind;
use crate::learn::demonstrators::Player;
use crate::learn::env::{Env, EnvError, EpisodeConfig, EpisodeSpec, Info, Step};
use crate::learn::features::{Features, N_FEATURES};

const KIND: Kind = Kind {
    tag: *b"DEMO",
    version: 1,
    name: "demonstration",
};

/// How the buttons were read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum InputMode {
    /// Key releases reported by the terminal.
    Exact,
    /// Key releases guessed (terminals that report presses only).
    Heuristic,
    /// A built-in agent.
    Scripted,
}

/// One recorded episode.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DemoEpisode {
    pub spec: EpisodeSpec,
    /// The buttons held each tick.
    pub buttons: Vec<Buttons>,
    /// The features after each tick.
    pub features: Vec<Features>,
}

/// A demonstration file: one player's episodes.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Demo {
    /// Who played: "human", "random agent", "run-right agent", …
    pub source: String,
    pub input: InputMode,
    pub episodes: Vec<DemoEpisode>,
}

impl Demo {
    /// Ticks recorded, over all episodes.
    pub fn states(&self) -> usize {
        self.episodes.iter().map(|e| e.features.len()).sum()
    }

    /// Every recorded state as numbers, episode after episode.
    pub fn feature_rows(&self) -> impl Iterator<Item = [f64; N_FEATURES]> + '_ {
        self.episodes
            .iter()
            .flat_map(|e| e.features.iter().map(Features::as_f64))
    }

    pub fn save(&self, path: &Path) -> Result<(), FileError> {
        files::save(path, KIND, self)
    }

    pub fn load(path: &Path) -> Result<Demo, FileError> {
        files::load(path, KIND).map(|(_, demo)| demo)
    }
}

/// Records an episode tick by tick.
#[derive(Clone, Debug)]
pub struct Recorder {
    episode: DemoEpisode,
}

impl Recorder {
    pub fn new(spec: EpisodeSpec) -> Recorder {
        Recorder {
            episode: DemoEpisode {
                spec,
                buttons: Vec::new(),
                features: Vec::new(),
            },
        }
    }

    /// One tick: the buttons held and the features after it.
    pub fn record(&mut self, buttons: Buttons, features: Features) {
        self.episode.buttons.push(buttons);
        self.episode.features.push(features);
    }

    pub fn finish(self) -> DemoEpisode {
        self.episode
    }
}

/// Play an episode's buttons again from its start; the features after each tick.
pub fn replay(ep: &DemoEpisode) -> Result<Vec<Features>, EnvError> {
    let mut env = Env::new(EpisodeConfig::default())?;
    env.reset_to(ep.spec.clone())?;
    Ok(ep
        .buttons
        .iter()
        .map(|&b| env.step_buttons(b).features)
        .collect())
}

/// Episodes stop here when the configuration sets no time limit (an hour of game
/// time), so a player that never finishes still ends.
const UNLIMITED_CAP: u32 = 24 * 60 * 60;

/// Keeps the random player's stream apart from the environment's, which is seeded
/// with the same number; the agents then play the same levels at the same seed.
const PLAYER_SALT: u64 = 0x9e37_79b9_7f4a_7c15;

/// Play `episodes` episodes of a built-in agent: the environment is seeded once with
/// `seed`, so episode i is the i-th of that seed's stream. `each` sees every tick: the
/// episode's number and start, the buttons held and what they did. Returns each
/// episode's final report.
pub fn play_agent(
    agent: AgentKind,
    episodes: usize,
    seed: u64,
    config: &EpisodeConfig,
    mut each: impl FnMut(usize, &EpisodeSpec, Buttons, &Step),
) -> Result<Vec<Info>, EnvError> {
    let mut env = Env::new(config.clone())?;
    let mut player = Player::new(agent, seed ^ PLAYER_SALT);
    let cap = if config.time_limit == 0 {
        UNLIMITED_CAP
    } else {
        u32::MAX // the time limit ends it
    };
    Ok((0..episodes)
        .map(|i| {
            env.reset((i == 0).then_some(seed));
            player.start_episode();
            for _ in 0..cap {
                let b = player.act(env.world());
                let step = env.step_buttons(b);
                each(i, env.spec(), b, &step);
                if step.done() {
                    break;
                }
            }
            *env.info()
        })
        .collect())
}

/// Record `episodes` episodes of a built-in agent (see [`play_agent`]).
pub fn record_agent(
    agent: AgentKind,
    episodes: usize,
    seed: u64,
    config: &EpisodeConfig,
) -> Result<Demo, EnvError> {
    let mut recorded: Vec<Recorder> = Vec::with_capacity(episodes);
    play_agent(agent, episodes, seed, config, |i, spec, b, step| {
        if recorded.len() == i {
            recorded.push(Recorder::new(spec.clone()));
        }
        recorded[i].record(b, step.features);
    })?;
    Ok(Demo {
        source: agent.name().into(),
        input: InputMode::Scripted,
        episodes: recorded.into_iter().map(Recorder::finish).collect(),
    })
}

/// What [`default_demos`] holds, for every report of a basis fitted on it.
pub const DEFAULT_DEMOS_NAME: &str = "built-in: 30 run-right + 30 random episodes, seed 2015";

/// The demonstrations PCA, training and experiments use when given none (until an
/// expert planner exists): both built-in agents on the same 30 episodes (levels and
/// starting modes) of the paper's setup.
pub fn default_demos() -> Demo {
    let config = EpisodeConfig::default();
    let record =
        |agent| record_agent(agent, 30, 2015, &config).expect("the default setup is valid");
    let mut demo = record(AgentKind::Right);
    demo.episodes.extend(record(AgentKind::Random).episodes);
    demo.source = DEFAULT_DEMOS_NAME.into();
    demo
}
