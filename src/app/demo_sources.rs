//! The demonstration sets PCA can be fitted on: the default set (the A* expert's play) and the files in
//! `saves/demos/`, each loaded as the experiment loads it (`DemoSet`), so that a basis
//! fitted here is the one training fits on the same choice.

use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

use crate::learn::demo::Demo;
use crate::learn::setup::DemoSet;

/// Where a set of states comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DemoSource {
    Builtin,
    File(PathBuf),
}

/// A set loaded: its states, and who played them.
#[derive(Clone, Debug)]
pub struct LoadedDemos {
    pub set: Arc<DemoSet>,
    /// "human", "random agent", … or the built-in set's description.
    pub player: String,
    /// Episodes in it: each "play again" on the Play screen adds one to its file.
    pub episodes: usize,
}

impl DemoSource {
    /// How lists name it.
    pub fn label(&self) -> String {
        match self {
            DemoSource::Builtin => "default: A* expert".into(),
            DemoSource::File(path) => path.file_name().map_or_else(
                || path.display().to_string(),
                |n| n.to_string_lossy().into(),
            ),
        }
    }

    /// Read it (the built-in set is played once per run of the app, then kept).
    pub fn load(&self) -> Result<LoadedDemos, String> {
        match self {
            DemoSource::Builtin => {
                static BUILTIN: OnceLock<Arc<DemoSet>> = OnceLock::new();
                let set = Arc::clone(BUILTIN.get_or_init(|| Arc::new(DemoSet::builtin())));
                Ok(LoadedDemos {
                    player: "expert play".into(),
                    episodes: 30,
                    set,
                })
            }
            DemoSource::File(path) => {
                let demo = Demo::load(path).map_err(|e| e.to_string())?;
                let set = DemoSet::of_file(path, &demo);
                Ok(LoadedDemos {
                    player: demo.source,
                    episodes: demo.episodes.len(),
                    set: Arc::new(set),
                })
            }
        }
    }
}
