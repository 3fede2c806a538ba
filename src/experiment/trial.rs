//! Where the learner plugs into the experiment: the one constructor of an agent from a
//! configuration (a trial's, and `train --headless`'s), the trial function the CLI runs,
//! and the PCA basis it draws as `loadings.svg`.
//!
//! Fitting the basis (and, for a built-in player's or a saved agent's demonstrations,
//! playing them) is the slow part of starting a trial, so the fits are kept in a [`Fits`] that whoever runs
//! the trials owns and passes in: every trial of a run shares one fit, and a sweep whose
//! variants alternate `[pca]` settings fits each once.

use std::borrow::Cow;
use std::sync::{Arc, Mutex};

use anyhow::{Context, Result};

use crate::experiment::config::PcaConfig;
use crate::experiment::{EpisodeRecord, ExperimentConfig, Job, Loadings, Space};
use crate::learn::agent::{self, Agent};
use crate::learn::features::FEATURE_NAMES;
use crate::learn::pca::{Pca, Projection};
use crate::learn::setup::DemoSet;
use crate::learn::train::Trainer;

/// Demonstrations and the basis fitted on them.
type Fitted = Arc<(DemoSet, Pca)>;

/// The demonstrations and bases fitted so far, keyed by what a fit depends on: the
/// `[pca]` section but its projection (random directions are drawn in the fitted basis's
/// scaled space, so they share its fit).
#[derive(Default)]
pub struct Fits {
    fitted: Mutex<Vec<(PcaConfig, Fitted)>>,
}

impl Fits {
    fn fitted(&self, pca: &PcaConfig) -> Result<Fitted> {
        let key = PcaConfig {
            projection: Projection::default(),
            ..pca.clone()
        };
        // Held while fitting: the trials that start together wait for one fit.
        let mut fitted = self.fitted.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, fit)) = fitted.iter().find(|(k, _)| *k == key) {
            return Ok(Arc::clone(fit));
        }
        let demos = DemoSet::choose(&pca.demo_choice())?;
        let basis = demos
            .fit(pca.scaling)
            .with_context(|| format!("fitting PCA on {}", demos.name))?;
        let fit = Arc::new((demos, basis));
        fitted.push((key, Arc::clone(&fit)));
        Ok(fit)
    }

    /// The agent a job starts from: an empty table in the job's state space, learning
    /// with `config`'s `[learner]` on `config`'s `[episode]`, everything random drawn
    /// from the job's seed.
    pub fn new_agent(&self, config: &ExperimentConfig, job: &Job) -> Result<Agent> {
        let space = match job.space {
            Space::Full => agent::StateSpace::Full,
            Space::Pca(_) | Space::Identity => {
                let f = self.fitted(&config.pca)?;
                let basis = match (job.space, config.pca.projection) {
                    // Drawn from the trial's seed: trial t has the same directions at
                    // every k, and each trial its own.
                    (Space::Pca(_), Projection::Random) => {
                        Cow::Owned(f.1.random_directions(&f.0.rows, job.seed))
                    }
                    // Identity keeps the fit's scaling only, whatever the directions.
                    _ => Cow::Borrowed(&f.1),
                };
                job.space.build(&basis, &f.0, config.learner.discretization)
            }
        };
        Ok(Agent::new(
            space,
            config.learner.params(),
            config.episode.clone(),
            job.seed,
        )
        .with_schedule(config.learner.schedule))
    }

    /// Play one trial: learn for `config.experiment.episodes` episodes in `job.space`,
    /// with everything random drawn from `job.seed`, calling `on_episode` after each
    /// episode (numbered from 0, in order). See `runner::TrialFn`.
    pub fn run_trial(
        &self,
        config: &ExperimentConfig,
        job: &Job,
        on_episode: &mut dyn FnMut(&EpisodeRecord),
    ) -> Result<()> {
        let mut trainer = Trainer::new(self.new_agent(config, job)?)?;
        for episode in 0..config.experiment.episodes {
            let outcome = trainer.train_episode();
            on_episode(&EpisodeRecord { episode, outcome });
        }
        Ok(())
    }

    /// Which demonstrations PCA is fitted on, and how many states they hold; `None` when
    /// the run has no space that needs them (only the full state).
    pub fn demonstrations(&self, config: &ExperimentConfig) -> Result<Option<(String, usize)>> {
        if !config
            .experiment
            .spaces
            .iter()
            .any(Space::needs_demonstrations)
        {
            return Ok(None);
        }
        let f = self.fitted(&config.pca)?;
        Ok(Some((f.0.name.clone(), f.0.rows.len())))
    }

    /// The PCA basis the trials learn in, fitted as `config.pca` says; `None` when the
    /// run has no PCA space (only identity or the full state) or projects on random
    /// directions.
    pub fn loadings(&self, config: &ExperimentConfig) -> Result<Option<Loadings>> {
        // Random directions are each trial's own: there is no one basis to draw.
        if !has_pca_space(config) || config.pca.projection == Projection::Random {
            return Ok(None);
        }
        let f = self.fitted(&config.pca)?;
        Ok(Some(Loadings {
            components: f.1.components,
            explained: f.1.explained_ratio(),
            names: FEATURE_NAMES,
        }))
    }

    /// How many fits are kept.
    #[cfg(test)]
    fn len(&self) -> usize {
        self.fitted.lock().unwrap().len()
    }
}

/// One agent, fitting its basis afresh (for a caller that makes one).
pub fn new_agent(config: &ExperimentConfig, job: &Job) -> Result<Agent> {
    Fits::default().new_agent(config, job)
}

fn has_pca_space(config: &ExperimentConfig) -> bool {
    config
        .experiment
        .spaces
        .iter()
        .any(|s| matches!(s, Space::Pca(_)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::pca::Scaling;

    #[test]
    fn alternating_pca_settings_fit_each_once_and_random_shares_the_fit() {
        let fits = Fits::default();
        let mut standard = ExperimentConfig::default();
        standard.experiment.spaces = vec![Space::Pca(2)];
        let mut range = standard.clone();
        range.pca.scaling = Scaling::Range;
        let mut random = standard.clone();
        random.pca.projection = Projection::Random;
        let job = Job {
            space: Space::Pca(2),
            trial: 0,
            seed: 5,
        };
        let first = fits.new_agent(&standard, &job).unwrap();
        for config in [&range, &standard, &random, &range, &standard] {
            fits.new_agent(config, &job).unwrap();
        }
        assert_eq!(fits.len(), 2, "one fit per scaling, the projection aside");
        // A kept fit makes the agent a fresh one would.
        let again = fits.new_agent(&standard, &job).unwrap();
        assert_eq!(again.space(), first.space());
        assert_eq!(again.space(), new_agent(&standard, &job).unwrap().space());
        assert_ne!(
            fits.new_agent(&random, &job).unwrap().space(),
            first.space(),
            "random directions are not the principal components"
        );
        // Identity keeps the fit's scaling, whichever directions the projections take.
        let identity = Job {
            space: Space::Identity,
            ..job
        };
        let scaled = fits.new_agent(&standard, &identity).unwrap();
        assert_eq!(scaled.space().label(), "identity");
        assert_eq!(
            fits.new_agent(&random, &identity).unwrap().space(),
            scaled.space()
        );
        assert_eq!(fits.len(), 2, "and shares the fit");
    }

    #[test]
    fn identity_needs_the_demonstrations_and_draws_no_loadings() {
        let fits = Fits::default();
        let mut config = ExperimentConfig::default();
        let mut with = |spaces: &[Space]| {
            config.experiment.spaces = spaces.to_vec();
            (
                fits.demonstrations(&config).unwrap().is_some(),
                fits.loadings(&config).unwrap().is_some(),
            )
        };
        assert_eq!(with(&[Space::Full]), (false, false));
        assert_eq!(with(&[Space::Identity, Space::Full]), (true, false));
        assert_eq!(with(&[Space::Pca(2), Space::Identity]), (true, true));
        assert_eq!(fits.len(), 1, "fitted once");
    }
}
