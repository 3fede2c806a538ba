//! Demonstrations: what was played, episode by episode — the level and start, the buttons
//! held each tick and the features after it. PCA is fitted on their features; since the
//! engine is deterministic, the buttons alone replay an episode.

use std::path::Path;

use crate::engine::{Buttons, World};
use crate::files::{self, FileError, Kind};
use crate::learn::actions::buttons;
use crate::learn::agent::Agent;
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
    /// A program: a built-in agent, or a saved one playing greedily.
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

/// Keeps the random player's stream apart from the environment's, which is seeded
/// with the same number; the agents then play the same levels at the same seed.
const PLAYER_SALT: u64 = 0x9e37_79b9_7f4a_7c15;

/// Whoever plays a demonstration's episodes: a built-in player or a saved agent.
trait Demonstrator {
    fn start_episode(&mut self);
    /// The buttons to hold this tick in `world`, whose features are `features`.
    fn act(&mut self, world: &World, features: &Features) -> Buttons;
}

impl Demonstrator for Player {
    fn start_episode(&mut self) {
        Player::start_episode(self);
    }

    fn act(&mut self, world: &World, _: &Features) -> Buttons {
        Player::act(self, world)
    }
}

/// A saved agent plays greedily, learning nothing; its tie-breaking stream goes on
/// from episode to episode, as in `evaluate`.
impl Demonstrator for Agent {
    fn start_episode(&mut self) {}

    fn act(&mut self, _: &World, features: &Features) -> Buttons {
        buttons(self.greedy(features))
    }
}

/// Play `episodes` episodes of a built-in agent: the environment is seeded once with
/// `seed`, so episode i is the i-th of that seed's stream. `each` sees every tick: the
/// episode's number and start, the buttons held and what they did. Returns each
/// episode's final report.
pub fn play_agent(
    agent: AgentKind,
    episodes: usize,
    seed: u64,
    config: &EpisodeConfig,
    each: impl FnMut(usize, &EpisodeSpec, Buttons, &Step),
) -> Result<Vec<Info>, EnvError> {
    let mut player = Player::new(agent, seed ^ PLAYER_SALT);
    play(&mut player, episodes, seed, config, each)
}

/// [`play_agent`] for any player.
fn play(
    player: &mut impl Demonstrator,
    episodes: usize,
    seed: u64,
    config: &EpisodeConfig,
    mut each: impl FnMut(usize, &EpisodeSpec, Buttons, &Step),
) -> Result<Vec<Info>, EnvError> {
    let mut env = Env::new(config.clone())?;
    Ok((0..episodes)
        .map(|i| {
            let (mut features, _) = env.reset((i == 0).then_some(seed));
            player.start_episode();
            // `Env::new` refuses an episode without a time limit, so each one ends.
            loop {
                let b = player.act(env.world(), &features);
                let step = env.step_buttons(b);
                each(i, env.spec(), b, &step);
                if step.done() {
                    break;
                }
                features = step.features;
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
    let mut player = Player::new(agent, seed ^ PLAYER_SALT);
    record(&mut player, agent.name(), episodes, seed, config)
}

/// Record `episodes` episodes of a saved agent's greedy play, on the episodes a built-in
/// agent plays at `seed` (see [`play_agent`]).
pub fn record_greedy(
    mut agent: Agent,
    episodes: usize,
    seed: u64,
    config: &EpisodeConfig,
) -> Result<Demo, EnvError> {
    let source = format!(
        "greedy saved agent, k = {}, {} episodes trained",
        agent.space().label(),
        agent.episodes()
    );
    record(&mut agent, &source, episodes, seed, config)
}

fn record(
    player: &mut impl Demonstrator,
    source: &str,
    episodes: usize,
    seed: u64,
    config: &EpisodeConfig,
) -> Result<Demo, EnvError> {
    let mut recorded: Vec<Recorder> = Vec::with_capacity(episodes);
    play(player, episodes, seed, config, |i, spec, b, step| {
        if recorded.len() == i {
            recorded.push(Recorder::new(spec.clone()));
        }
        recorded[i].record(b, step.features);
    })?;
    Ok(Demo {
        source: source.into(),
        input: InputMode::Scripted,
        episodes: recorded.into_iter().map(Recorder::finish).collect(),
    })
}

/// The default demonstrations: the expert on the first [`DEFAULT_EPISODES`] episodes of
/// the paper's setup from seed [`DEFAULT_SEED`], shipped in [`DEFAULT_DEMOS_PATH`]. The
/// file is exactly what this writes:
///
/// ```text
/// mario-pca record --agent astar --episodes 30 --seed 2015 --out saves/demos/expert.demo
/// ```
pub const DEFAULT_DEMOS_PATH: &str = "saves/demos/expert.demo";
pub const DEFAULT_EPISODES: usize = 30;
pub const DEFAULT_SEED: u64 = 2015;

/// What the default set is called wherever a basis fitted on it is described.
pub const DEFAULT_DEMOS_NAME: &str = "A* expert, 30 episodes from seed 2015";

/// The default demonstrations, and why the shipped file was not used if it was not.
#[derive(Clone, Debug)]
pub struct DefaultDemos {
    pub demo: Demo,
    pub fallback: Option<String>,
}

/// The expert on the first `episodes` episodes of the default stream, played now.
pub fn expert_demos(episodes: usize) -> Demo {
    record_agent(
        AgentKind::Expert,
        episodes,
        DEFAULT_SEED,
        &EpisodeConfig::default(),
    )
    .expect("the default setup is valid")
}

/// The default demonstrations: [`DEFAULT_DEMOS_PATH`] (from the working folder) if it holds
/// the expert's play and replays on this engine, else the same set played now.
pub fn default_demos() -> DefaultDemos {
    default_demos_at(Path::new(DEFAULT_DEMOS_PATH))
}

/// [`default_demos`], with the shipped file looked for at `path`.
pub fn default_demos_at(path: &Path) -> DefaultDemos {
    let why = match Demo::load(path) {
        Err(FileError::Io { error, .. }) if error.kind() == std::io::ErrorKind::NotFound => {
            format!("{} not found", path.display())
        }
        Err(e) => e.to_string(),
        Ok(demo) if !is_default_set(&demo) => {
            format!("{} does not hold the default set", path.display())
        }
        Ok(demo) => {
            return DefaultDemos {
                demo,
                fallback: None,
            };
        }
    };
    DefaultDemos {
        demo: expert_demos(DEFAULT_EPISODES),
        fallback: Some(format!("{why}: played the expert's episodes again")),
    }
}

/// Whether a file holds the expert's default episodes as this engine plays them: the
/// expert's, from the default stream, each replaying to its recorded features.
fn is_default_set(demo: &Demo) -> bool {
    let mut env = Env::new(EpisodeConfig::default()).expect("the default setup is valid");
    env.reseed(DEFAULT_SEED);
    demo.source == AgentKind::Expert.name()
        && demo.episodes.len() == DEFAULT_EPISODES
        && demo.episodes.iter().all(|ep| {
            env.reset(None);
            *env.spec() == ep.spec && replay(ep).is_ok_and(|f| f == ep.features)
        })
}

/// The old default: the run-right and random players, each on the first `episodes`
/// episodes of the default stream.
pub fn mix_demos(episodes: usize) -> Demo {
    let config = EpisodeConfig::default();
    let record = |agent| {
        record_agent(agent, episodes, DEFAULT_SEED, &config).expect("the default setup is valid")
    };
    let mut demo = record(AgentKind::Right);
    demo.episodes.extend(record(AgentKind::Random).episodes);
    demo.source = "run-right + random agents".into();
    demo
}
