//! Where the learner plugs into the experiment: the trial function the CLI runs, and the
//! PCA basis it draws as `loadings.svg`.

use std::borrow::Cow;
use std::sync::{Arc, Mutex};

use anyhow::{Context, Result};

use crate::experiment::config::{LearnerConfig, PcaConfig};
use crate::experiment::{EpisodeRecord, ExperimentConfig, Job, Loadings, Space};
use crate::learn::agent::{self, Agent};
use crate::learn::features::FEATURE_NAMES;
use crate::learn::pca::{Pca, Projection};
use crate::learn::qlambda::QLambdaParams;
use crate::learn::setup::DemoSet;
use crate::learn::train::Trainer;

/// The demonstrations and basis of the last `[pca]` section asked for: every trial of a
/// run shares them, so they are fitted once.
type Fitted = Arc<(DemoSet, Pca)>;
static FITTED: Mutex<Option<(PcaConfig, Fitted)>> = Mutex::new(None);

fn fitted(pca: &PcaConfig) -> Result<Fitted> {
    let mut cache = FITTED.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((config, fitted)) = cache.as_ref()
        && config == pca
    {
        return Ok(Arc::clone(fitted));
    }
    let demos = DemoSet::choose(&pca.demo_choice())?;
    let basis = demos
        .fit(pca.scaling)
        .with_context(|| format!("fitting PCA on {}", demos.name))?;
    let fitted = Arc::new((demos, basis));
    *cache = Some((pca.clone(), Arc::clone(&fitted)));
    Ok(fitted)
}

pub fn params(l: &LearnerConfig) -> QLambdaParams {
    QLambdaParams {
        alpha: l.alpha,
        gamma: l.gamma,
        lambda: l.lambda,
        epsilon: l.epsilon,
        traces: l.traces,
        cutoff: l.trace_cutoff,
    }
}

/// The agent a job starts from: an empty table in the job's state space.
pub fn new_agent(config: &ExperimentConfig, job: &Job) -> Result<Agent> {
    let space = match job.space {
        Space::Full => agent::Space::Full,
        Space::Pca(_) => {
            let f = fitted(&config.pca)?;
            let basis = match config.pca.projection {
                Projection::Pca => Cow::Borrowed(&f.1),
                // Drawn from the trial's seed: trial t has the same directions at every
                // k, and each trial its own.
                Projection::Random => Cow::Owned(f.1.random_directions(&f.0.rows, job.seed)),
            };
            job.space.build(&basis, &f.0, config.learner.discretization)
        }
    };
    Ok(Agent::new(
        space,
        params(&config.learner),
        config.episode.clone(),
        job.seed,
    )
    .with_schedule(config.learner.schedule))
}

/// Play one trial: learn for `config.experiment.episodes` episodes in `job.space`, with
/// everything random drawn from `job.seed`, calling `on_episode` after each episode (numbered
/// from 0, in order). See `runner::TrialFn`.
pub fn run_trial(
    config: &ExperimentConfig,
    job: &Job,
    on_episode: &mut dyn FnMut(&EpisodeRecord),
) -> Result<()> {
    let mut trainer = Trainer::new(new_agent(config, job)?)?;
    for episode in 0..config.experiment.episodes {
        let outcome = trainer.train_episode();
        on_episode(&EpisodeRecord { episode, outcome });
    }
    Ok(())
}

fn has_pca_space(config: &ExperimentConfig) -> bool {
    config
        .experiment
        .spaces
        .iter()
        .any(|s| matches!(s, Space::Pca(_)))
}

/// Which demonstrations PCA is fitted on, and how many states they hold; `None` when the
/// run has no PCA space.
pub fn demonstrations(config: &ExperimentConfig) -> Result<Option<(String, usize)>> {
    if !has_pca_space(config) {
        return Ok(None);
    }
    let f = fitted(&config.pca)?;
    Ok(Some((f.0.name.clone(), f.0.rows.len())))
}

/// The PCA basis the trials learn in, fitted as `config.pca` says; `None` when the run
/// has no PCA space (only the full state) or projects on random directions.
pub fn loadings(config: &ExperimentConfig) -> Result<Option<Loadings>> {
    // Random directions are each trial's own: there is no one basis to draw.
    if !has_pca_space(config) || config.pca.projection == Projection::Random {
        return Ok(None);
    }
    let f = fitted(&config.pca)?;
    Ok(Some(Loadings {
        components: f.1.components,
        explained: f.1.explained_ratio(),
        names: FEATURE_NAMES,
    }))
}
