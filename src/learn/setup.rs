//! Setting up what a run learns in: the demonstrations PCA is fitted on (named files, a
//! built-in player's, the A* expert's by default, or a saved agent's greedy play) and the
//! state space of a given k.

use std::path::{Path, PathBuf};

use super::agent::Agent;
use super::demo::{
    AgentKind, DEFAULT_DEMOS_NAME, DEFAULT_EPISODES, DEFAULT_SEED, Demo, DemoEpisode,
    default_demos, expert_demos, mix_demos, record_agent, record_greedy,
};
use super::env::EpisodeConfig;
use super::features::N_FEATURES;
use super::pca::{Pca, PcaError, Scaling};
pub use super::space_choice::SpaceChoice;
use crate::files::FileError;

/// Where the states PCA is fitted on come from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DemoSource {
    /// The A* expert: the default set shipped in `saves/demos/`, or more episodes of it.
    #[default]
    Expert,
    /// The run-right player.
    Right,
    /// Random buttons.
    Random,
    /// Run-right and random, as many episodes each (the default before the expert).
    Mix,
    /// Demonstration files.
    Files,
    /// A saved agent playing greedily (the authors fitted on learners' states).
    Agent,
}

impl DemoSource {
    pub const ALL: [DemoSource; 6] = [
        DemoSource::Expert,
        DemoSource::Right,
        DemoSource::Random,
        DemoSource::Mix,
        DemoSource::Files,
        DemoSource::Agent,
    ];

    /// How a configuration and the command line spell it.
    pub fn word(self) -> &'static str {
        match self {
            DemoSource::Expert => "expert",
            DemoSource::Right => "right",
            DemoSource::Random => "random",
            DemoSource::Mix => "mix",
            DemoSource::Files => "files",
            DemoSource::Agent => "agent",
        }
    }

    pub fn parse(s: &str) -> Result<DemoSource, String> {
        DemoSource::ALL
            .into_iter()
            .find(|d| d.word() == s)
            .ok_or_else(|| {
                let words: Vec<&str> = DemoSource::ALL.iter().map(|d| d.word()).collect();
                format!("`{s}` is not a source: use {}", words.join(", "))
            })
    }
}

/// Why the chosen demonstrations cannot be had.
#[derive(Debug, thiserror::Error)]
pub enum DemoError {
    #[error(transparent)]
    File(#[from] FileError),
    #[error("the demonstrations are a saved agent's play, but no agent file is named")]
    NoAgent,
}

/// Which demonstrations, and how much of them.
#[derive(Clone, Copy, Debug)]
pub struct DemoChoice<'a> {
    pub source: DemoSource,
    /// The files, for [`DemoSource::Files`].
    pub files: &'a [PathBuf],
    /// The saved agent, for [`DemoSource::Agent`].
    pub agent: Option<&'a Path>,
    /// Episodes a built-in player or the agent plays (0: 30), or the first this many of
    /// the files (0: all).
    pub episodes: usize,
    /// Only the first this many states of those episodes (0: all).
    pub states: usize,
}

/// The states PCA is fitted on, and where they came from.
#[derive(Clone, Debug)]
pub struct DemoSet {
    pub name: String,
    pub rows: Vec<[f64; N_FEATURES]>,
}

impl DemoSet {
    /// The named demonstration files, or the default set when there are none.
    pub fn load(paths: &[PathBuf]) -> Result<DemoSet, DemoError> {
        let source = match paths {
            [] => DemoSource::Expert,
            _ => DemoSource::Files,
        };
        DemoSet::choose(&DemoChoice {
            source,
            files: paths,
            agent: None,
            episodes: 0,
            states: 0,
        })
    }

    /// The states of one demonstration file, named by its path and player.
    pub fn of_file(path: &Path, demo: &Demo) -> DemoSet {
        DemoSet {
            name: file_name(path, demo),
            rows: demo.feature_rows().collect(),
        }
    }

    /// Several sets as one: their states in order, their names joined.
    pub fn join(sets: &[&DemoSet]) -> DemoSet {
        DemoSet {
            name: sets
                .iter()
                .map(|s| s.name.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            rows: sets.iter().flat_map(|s| s.rows.iter().copied()).collect(),
        }
    }

    /// The default set: the expert's play shipped in `saves/demos/expert.demo`, or played
    /// again when that file is missing (the name then says so).
    pub fn builtin() -> DemoSet {
        DemoSet::load(&[]).expect("the default set reads no file it cannot do without")
    }

    /// The chosen demonstrations. A built-in player and the agent play the first
    /// episodes of the paper's setup from [`DEFAULT_SEED`], the same ones.
    pub fn choose(choice: &DemoChoice) -> Result<DemoSet, DemoError> {
        let n = match (choice.episodes, choice.source) {
            (0, DemoSource::Files) => usize::MAX,
            (0, _) => DEFAULT_EPISODES,
            (n, _) => n,
        };
        let from_seed = |what: &str| format!("{what}, {n} episodes from seed {DEFAULT_SEED}");
        let (mut name, episodes): (String, Vec<DemoEpisode>) = match choice.source {
            DemoSource::Expert if n <= DEFAULT_EPISODES => {
                let default = default_demos();
                let mut name = match n {
                    DEFAULT_EPISODES => DEFAULT_DEMOS_NAME.to_string(),
                    _ => from_seed(AgentKind::Expert.name()),
                };
                if let Some(why) = default.fallback {
                    name = format!("{name} ({why})");
                }
                (name, default.demo.episodes.into_iter().take(n).collect())
            }
            DemoSource::Expert => (
                from_seed(AgentKind::Expert.name()),
                expert_demos(n).episodes,
            ),
            DemoSource::Right | DemoSource::Random => {
                let kind = match choice.source {
                    DemoSource::Right => AgentKind::Right,
                    _ => AgentKind::Random,
                };
                let demo = record_agent(kind, n, DEFAULT_SEED, &EpisodeConfig::default())
                    .expect("the default setup is valid");
                (from_seed(kind.name()), demo.episodes)
            }
            DemoSource::Mix => (
                format!("run-right + random agents, {n} episodes each from seed {DEFAULT_SEED}"),
                mix_demos(n).episodes,
            ),
            DemoSource::Files => {
                let mut episodes = Vec::new();
                let mut names = Vec::new();
                for path in choice.files {
                    let demo = Demo::load(path)?;
                    names.push(file_name(path, &demo));
                    episodes.extend(demo.episodes);
                }
                let mut name = names.join(", ");
                if n < episodes.len() {
                    episodes.truncate(n);
                    name.push_str(&format!(", first {n} episodes"));
                }
                (name, episodes)
            }
            DemoSource::Agent => {
                let path = choice.agent.ok_or(DemoError::NoAgent)?;
                let agent = Agent::load(path)?;
                let demo = record_greedy(agent, n, DEFAULT_SEED, &EpisodeConfig::default())
                    .expect("the default setup is valid");
                (from_seed(&file_name(path, &demo)), demo.episodes)
            }
        };
        let mut rows: Vec<[f64; N_FEATURES]> = episodes
            .iter()
            .flat_map(|e| e.features.iter().map(|f| f.as_f64()))
            .collect();
        if choice.states > 0 && choice.states < rows.len() {
            rows.truncate(choice.states);
            name.push_str(&format!(", first {} states", choice.states));
        }
        Ok(DemoSet { name, rows })
    }

    /// A PCA basis fitted on these states.
    pub fn fit(&self, scaling: Scaling) -> Result<Pca, PcaError> {
        let mut pca = Pca::fit(&self.rows, scaling)?;
        pca.source = self.name.clone();
        Ok(pca)
    }
}

/// How a demonstration file is named in a set's name: its path and its player.
fn file_name(path: &Path, demo: &Demo) -> String {
    format!("{} ({})", path.display(), demo.source)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sources_are_spelt_as_the_configuration_spells_them() {
        for source in DemoSource::ALL {
            let json = serde_json::to_value(source).unwrap();
            assert_eq!(json.as_str(), Some(source.word()));
            assert_eq!(DemoSource::parse(source.word()), Ok(source));
        }
        assert!(
            DemoSource::parse("astar")
                .unwrap_err()
                .contains("expert, right")
        );
    }
}
