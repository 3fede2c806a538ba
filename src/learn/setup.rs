//! Setting up what a run learns in: the demonstrations PCA is fitted on (named files or
//! the built-in set) and the state space of a given k.

use std::path::{Path, PathBuf};

use super::demo::{DEFAULT_DEMOS_NAME, Demo, default_demos};
use super::features::N_FEATURES;
use super::pca::{Pca, PcaError, Scaling};
pub use super::space_choice::SpaceChoice;
use crate::files::FileError;

/// The states PCA is fitted on, and where they came from.
#[derive(Clone, Debug)]
pub struct DemoSet {
    pub name: String,
    pub rows: Vec<[f64; N_FEATURES]>,
}

impl DemoSet {
    /// The named demonstration files, or the built-in set when there are none.
    pub fn load(paths: &[PathBuf]) -> Result<DemoSet, FileError> {
        if paths.is_empty() {
            return Ok(DemoSet::builtin());
        }
        let sets = paths
            .iter()
            .map(|path| Ok(DemoSet::of_file(path, &Demo::load(path)?)))
            .collect::<Result<Vec<_>, FileError>>()?;
        Ok(DemoSet::join(&sets.iter().collect::<Vec<_>>()))
    }

    /// The states of one demonstration file, named by its path and player.
    pub fn of_file(path: &Path, demo: &Demo) -> DemoSet {
        DemoSet {
            name: format!("{} ({})", path.display(), demo.source),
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

    pub fn builtin() -> DemoSet {
        DemoSet {
            name: DEFAULT_DEMOS_NAME.into(),
            rows: default_demos().feature_rows().collect(),
        }
    }

    /// A PCA basis fitted on these states.
    pub fn fit(&self, scaling: Scaling) -> Result<Pca, PcaError> {
        let mut pca = Pca::fit(&self.rows, scaling)?;
        pca.source = self.name.clone();
        Ok(pca)
    }
}
