//! Setting up what a run learns in: the demonstrations PCA is fitted on (named files or
//! a built-in player's, the A* expert's by default) and the state space of a given k.

use std::path::PathBuf;

use super::agent::Space;
use super::demo::{
    AgentKind, DEFAULT_DEMOS_NAME, DEFAULT_EPISODES, DEFAULT_SEED, Demo, DemoEpisode,
    default_demos, expert_demos, mix_demos, record_agent,
};
use super::discretize::Discretization;
use super::env::EpisodeConfig;
use super::features::N_FEATURES;
use super::pca::{Pca, PcaError, Scaling};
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
}

impl DemoSource {
    pub const ALL: [DemoSource; 5] = [
        DemoSource::Expert,
        DemoSource::Right,
        DemoSource::Random,
        DemoSource::Mix,
        DemoSource::Files,
    ];
}

/// Which demonstrations, and how much of them.
#[derive(Clone, Copy, Debug)]
pub struct DemoChoice<'a> {
    pub source: DemoSource,
    /// The files, for [`DemoSource::Files`].
    pub files: &'a [PathBuf],
    /// Episodes a built-in player plays (0: 30), or the first this many of the files
    /// (0: all).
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
    pub fn load(paths: &[PathBuf]) -> Result<DemoSet, FileError> {
        let source = match paths {
            [] => DemoSource::Expert,
            _ => DemoSource::Files,
        };
        DemoSet::choose(&DemoChoice {
            source,
            files: paths,
            episodes: 0,
            states: 0,
        })
    }

    /// The default set: the expert's play shipped in `saves/demos/expert.demo`, or played
    /// again when that file is missing (the name then says so).
    pub fn builtin() -> DemoSet {
        DemoSet::load(&[]).expect("the default set reads no file it cannot do without")
    }

    /// The chosen demonstrations.
    pub fn choose(choice: &DemoChoice) -> Result<DemoSet, FileError> {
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
                    episodes.extend(demo.episodes);
                    names.push(format!("{} ({})", path.display(), demo.source));
                }
                let mut name = names.join(", ");
                if n < episodes.len() {
                    episodes.truncate(n);
                    name.push_str(&format!(", first {n} episodes"));
                }
                (name, episodes)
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

/// Which state space, before it is built: the full state or k components.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SpaceChoice {
    Full,
    Components(usize),
}

impl SpaceChoice {
    /// `"full"` or `"1"`…`"9"`.
    pub fn parse(s: &str) -> Option<SpaceChoice> {
        match s.trim() {
            "full" => Some(SpaceChoice::Full),
            k => k
                .parse()
                .ok()
                .filter(|k| (1..=N_FEATURES).contains(k))
                .map(SpaceChoice::Components),
        }
    }

    pub fn label(&self) -> String {
        match self {
            SpaceChoice::Full => "full".into(),
            SpaceChoice::Components(k) => k.to_string(),
        }
    }

    /// Build the space: the full state, or `pca`'s first k components binned over the
    /// range the demonstrations span.
    pub fn build(&self, pca: &Pca, demos: &DemoSet, disc: Discretization) -> Space {
        match self {
            SpaceChoice::Full => Space::Full,
            SpaceChoice::Components(k) => Space::pca(pca.clone(), *k, &demos.rows, disc),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn space_choices_read_full_and_one_to_nine() {
        assert_eq!(SpaceChoice::parse("full"), Some(SpaceChoice::Full));
        assert_eq!(SpaceChoice::parse(" 4"), Some(SpaceChoice::Components(4)));
        for bad in ["0", "10", "k4", ""] {
            assert_eq!(SpaceChoice::parse(bad), None, "{bad}");
        }
        assert_eq!(SpaceChoice::Components(9).label(), "9");
    }
}
