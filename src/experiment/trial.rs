//! Where the learner plugs into the experiment: the trial function the CLI runs, and the
//! PCA basis it draws as `loadings.svg`.

use anyhow::{Result, bail};

use crate::experiment::{EpisodeRecord, ExperimentConfig, Job, Loadings};

/// Play one trial: learn for `config.experiment.episodes` episodes in `job.space`, with
/// everything random drawn from `job.seed`, calling `on_episode` after each episode (numbered
/// from 0, in order). See `runner::TrialFn`.
pub fn run_trial(
    config: &ExperimentConfig,
    job: &Job,
    on_episode: &mut dyn FnMut(&EpisodeRecord),
) -> Result<()> {
    let _ = (config, job, on_episode);
    bail!("the learner is not built yet")
}

/// The PCA basis the trials learn in, fitted as `config.pca` says; `None` draws no
/// `loadings.svg`.
pub fn loadings(config: &ExperimentConfig) -> Result<Option<Loadings>> {
    let _ = config;
    Ok(None)
}
