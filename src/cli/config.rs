//! `mario-pca config`: print the experiment's configuration as TOML, the default or a
//! file's with command-line overrides, checked.

use std::path::{Path, PathBuf};

use anyhow::Result;
use clap::Args;

use crate::experiment::{ExperimentConfig, Space};

#[derive(Args, Debug)]
pub struct ConfigArgs {
    /// Configuration file to check and print with its defaults filled in.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    #[command(flatten)]
    pub overrides: Overrides,
}

/// Options that override the configuration's `[experiment]` section.
#[derive(Args, Debug, Default)]
pub struct Overrides {
    /// Trials per state space.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub trials: Option<u32>,
    /// Episodes per trial.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub episodes: Option<u32>,
    /// State spaces, e.g. `1,2,4,identity,full`.
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub k: Option<Vec<Space>>,
    /// Master seed.
    #[arg(long, value_parser = clap::value_parser!(u64).range(..=i64::MAX as u64))]
    pub seed: Option<u64>,
}

/// The configuration of `file` (the default without one) with `overrides` applied, checked.
pub fn effective_config(file: Option<&Path>, overrides: &Overrides) -> Result<ExperimentConfig> {
    let mut config = match file {
        Some(path) => ExperimentConfig::load(path)?,
        None => ExperimentConfig::default(),
    };
    let e = &mut config.experiment;
    e.trials = overrides.trials.unwrap_or(e.trials);
    e.episodes = overrides.episodes.unwrap_or(e.episodes);
    e.seed = overrides.seed.unwrap_or(e.seed);
    if let Some(k) = &overrides.k {
        e.spaces = k.clone();
    }
    config.validate()?;
    Ok(config)
}

pub fn run(args: &ConfigArgs) -> Result<()> {
    let config = effective_config(args.config.as_deref(), &args.overrides)?;
    super::put(&config.to_toml())?;
    Ok(())
}
