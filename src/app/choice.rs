//! What the user picked and the app remembers between screens: a level (generated or a
//! file) and how Mario starts; the demonstrations and scaling PCA is fitted on.

use std::path::{Path, PathBuf};
use std::time::SystemTime;

use crate::engine::generator::{GenParams, generate};
use crate::engine::{Level, Mode, Theme, level_text};
use crate::learn::env::{Env, EpisodeConfig, EpisodeSpec, LevelSource};
use crate::learn::features::Features;

use super::clock::NORMAL_SPEED;
use super::demo_file::utc_stamp;
use super::demo_sources::DemoSource;
use crate::experiment::PcaConfig;
use crate::learn::pca::Scaling;

/// A level to play.
#[derive(Clone, Debug, PartialEq)]
pub enum LevelChoice {
    /// The benchmark generator's level for these parameters.
    Generated(GenParams),
    /// A level file in the text format.
    File(PathBuf),
}

impl LevelChoice {
    pub fn generated(seed: u64, difficulty: u32, theme: Theme) -> LevelChoice {
        LevelChoice::Generated(GenParams {
            seed,
            difficulty,
            theme,
            ..GenParams::default()
        })
    }

    /// How lists and the HUD name it.
    pub fn label(&self) -> String {
        match self {
            LevelChoice::Generated(p) => format!(
                "seed {} · difficulty {} · {}",
                p.seed,
                p.difficulty,
                p.theme.name()
            ),
            LevelChoice::File(path) => path.display().to_string(),
        }
    }

    /// A short name fit for a file name, e.g. `gen-s1-d0-overground` or `gentle`.
    pub fn slug(&self) -> String {
        let raw = match self {
            LevelChoice::Generated(p) => {
                format!("gen-s{}-d{}-{}", p.seed, p.difficulty, p.theme.name())
            }
            LevelChoice::File(path) => path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "level".into()),
        };
        raw.chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                    c
                } else {
                    '_'
                }
            })
            .collect()
    }

    /// Build the level, or say why it cannot be built.
    pub fn level(&self) -> Result<Level, String> {
        match self {
            LevelChoice::Generated(p) => Ok(generate(p)),
            LevelChoice::File(path) => level_text::parse_file(path).map_err(|e| e.to_string()),
        }
    }
}

/// Everything the Play screen needs to start, remembered between plays.
#[derive(Clone, Debug, PartialEq)]
pub struct PlayChoices {
    pub level: LevelChoice,
    pub mode: Mode,
    /// Index into [`super::clock::SPEEDS`].
    pub speed: usize,
}

impl PlayChoices {
    /// An environment at the start of this level and mode, with `base`'s other
    /// settings (time limit, reward weights); and the features there.
    pub fn start(&self, base: &EpisodeConfig) -> Result<(Env, Features), String> {
        let config = EpisodeConfig {
            modes: vec![self.mode],
            level_file: match &self.level {
                LevelChoice::File(path) => Some(path.clone()),
                LevelChoice::Generated(_) => None,
            },
            ..base.clone()
        };
        let time_limit = config.time_limit;
        let mut env = Env::new(config).map_err(|e| e.to_string())?;
        let spec = match &self.level {
            LevelChoice::Generated(p) => EpisodeSpec {
                level: LevelSource::Generated(*p),
                mode: self.mode,
                time_limit,
            },
            // The file, loaded once by the environment.
            LevelChoice::File(_) => env.spec().clone(),
        };
        let (features, _) = env.reset_to(spec).map_err(|e| e.to_string())?;
        Ok((env, features))
    }
}

impl Default for PlayChoices {
    fn default() -> Self {
        PlayChoices {
            level: LevelChoice::generated(1, 0, Theme::Overground),
            mode: Mode::Fire,
            speed: NORMAL_SPEED,
        }
    }
}

/// The level files in `dir` (`*.txt`), sorted by name; none if it cannot be read.
pub fn level_files(dir: &Path) -> Vec<PathBuf> {
    files_in(dir, "txt")
}

/// The files in `dir` whose names end in `.extension`, sorted by name; none if it
/// cannot be read.
pub fn files_in(dir: &Path, extension: &str) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == extension))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    files
}

/// Generated levels offered beside the files.
pub fn presets() -> Vec<LevelChoice> {
    vec![
        LevelChoice::generated(1, 0, Theme::Overground),
        LevelChoice::generated(2, 0, Theme::Overground),
        LevelChoice::generated(3, 1, Theme::Overground),
        LevelChoice::generated(4, 1, Theme::Underground),
        LevelChoice::generated(5, 2, Theme::Castle),
        LevelChoice::generated(6, 3, Theme::Overground),
    ]
}

/// The default folder for saved bases, relative to where the app runs.
pub const PCA_DIR: &str = "saves/pca";

/// What PCA is fitted on, and the k picked; remembered between visits and used by
/// training.
#[derive(Clone, Debug, PartialEq)]
pub struct PcaChoices {
    /// Demonstration files; none for the built-in set.
    pub demos: Vec<PathBuf>,
    pub scaling: Scaling,
    pub k: usize,
}

impl Default for PcaChoices {
    fn default() -> Self {
        PcaChoices {
            demos: Vec::new(),
            scaling: Scaling::Standard,
            k: 4,
        }
    }
}

impl PcaChoices {
    pub fn from_config(pca: &PcaConfig) -> PcaChoices {
        PcaChoices {
            demos: pca.demos.clone(),
            scaling: pca.scaling,
            ..PcaChoices::default()
        }
    }

    pub fn config(&self) -> PcaConfig {
        PcaConfig::with_files(self.scaling, self.demos.clone())
    }

    /// E.g. `built-in set, standard scaling` or `2 files, range scaling`.
    pub fn label(&self) -> String {
        let demos = match self.demos.as_slice() {
            [] => "built-in set".to_string(),
            [one] => DemoSource::File(one.clone()).label(),
            many => format!("{} files", many.len()),
        };
        format!("{demos}, {} scaling", self.scaling.name())
    }

    /// A name for a saved basis, e.g. `builtin-standard-20261214-193005.pca`.
    pub fn file_name(&self, at: SystemTime) -> String {
        let demos = match self.demos.as_slice() {
            [] => "builtin".to_string(),
            [first, rest @ ..] => {
                let stem = first
                    .file_stem()
                    .map_or_else(|| "demos".into(), |s| s.to_string_lossy().into_owned());
                if rest.is_empty() {
                    stem
                } else {
                    format!("{stem}-and-{}-more", rest.len())
                }
            }
        };
        format!("{demos}-{}-{}.pca", self.scaling.name(), utc_stamp(at))
    }
}
