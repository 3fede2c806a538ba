//! The paper's experiment, headless: every state space × trial × episode, run on a rayon
//! pool, checkpointed trial by trial, summarised as CSV and drawn as SVG (Figures 2 and 3).
//!
//! The runner, the checkpoints and the outputs are generic over the function that plays
//! one trial (a `TrialFn`), so they can be tested with a stand-in learner; the rest of the
//! layer uses the learner: `trial` builds a trial's agent from the configuration (the one
//! place that does) and plays it, `live` trains the same trials for the app, and the
//! configuration, statistics and figures speak of its settings and outcomes.
//!
//! A results folder holds `trials/` (one CSV per finished trial: the checkpoint),
//! `config.toml`, and, once every trial is there, `episodes.csv`, `summary.csv`,
//! `curves.svg`; `loadings.svg` when a PCA basis is given; `run.json` (timings, every
//! sitting's, joined from each sitting's own record in `sittings/`); and
//! `paired.csv` once `experiment report` has compared the spaces.
//! Everything but `run.json` and `sittings/` depends only on the configuration, byte for
//! byte.

pub mod checkpoint;
pub mod claims;
pub mod claims_report;
pub mod config;
pub mod convergence;
pub mod jobs;
pub mod live;
pub mod merge;
pub mod outputs;
pub mod paired;
mod progress;
pub mod records;
pub mod report;
pub mod runner;
pub mod significance;
pub mod sittings;
pub mod summary;
pub mod svg;
pub mod sweep;
pub mod trial;
mod validation;

pub use config::{ConfigError, ExperimentConfig, LearnerConfig, PcaConfig};
pub use jobs::{Job, Shard, Space};
pub use merge::merge;
pub use outputs::RunReport;
pub use records::EpisodeRecord;
pub use runner::{RunOptions, TrialFn, run_experiment};
pub use svg::loadings::Loadings;
