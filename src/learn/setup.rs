//! Setting up what a run learns in: the demonstrations PCA is fitted on (named files or
//! the built-in set) and the state space of a given k.

use std::path::PathBuf;

use super::agent::Space;
use super::demo::{DEFAULT_DEMOS_NAME, Demo, default_demos};
use super::discretize::Discretization;
use super::features::N_FEATURES;
use super::pca::{Pca, PcaError, Scaling};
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
        let mut rows = Vec::new();
        let mut names = Vec::new();
        for path in paths {
            let demo = Demo::load(path)?;
            rows.extend(demo.feature_rows());
            names.push(format!("{} ({})", path.display(), demo.source));
        }
        Ok(DemoSet {
            name: names.join(", "),
            rows,
        })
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
