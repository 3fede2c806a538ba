//! Running the experiment: the jobs of a shard that have no trial file yet, on a rayon
//! pool, each saved the moment it ends; then, once the folder holds every trial, the
//! outputs.

use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use rayon::prelude::*;

use crate::experiment::checkpoint::{TrialKey, prepare_folder, trial_path, write_trial};
use crate::experiment::jobs::jobs;
use crate::experiment::outputs::{LOADINGS, RunReport, write_outputs};
use crate::experiment::progress::{Progress, show_while};
use crate::experiment::sittings::{self, Sitting};
use crate::experiment::svg::loadings::loadings_svg;
use crate::experiment::{EpisodeRecord, ExperimentConfig, Job, Loadings, Shard};
use crate::files::write_atomic;

/// How to run, as opposed to what (which is the configuration): none of it changes the
/// results.
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// Worker threads; `None` for one per core.
    pub threads: Option<usize>,
    pub shard: Shard,
    /// Show a progress line on stderr.
    pub progress: bool,
}

/// A function that plays one trial: it learns for `config.experiment.episodes` episodes
/// in `job.space`, drawing everything random from `job.seed`, and reports each finished
/// episode, numbered from 0, in order. It must be deterministic in (config, job).
pub type TrialFn<'a> =
    dyn Fn(&ExperimentConfig, &Job, &mut dyn FnMut(&EpisodeRecord)) -> Result<()> + Sync + 'a;

/// Run the experiment of `config` into the results folder `dir`, playing each trial with
/// `run_trial` (a `TrialFn`). Trials already in `dir` are skipped; `loadings`, the PCA
/// basis, is drawn as `loadings.svg` when given.
///
/// Stops at the first trial that fails, once the trials under way have finished (and
/// been saved). The jobs are played in order of trial, so a run cut short holds the
/// first trials of every space.
pub fn run_experiment(
    config: &ExperimentConfig,
    dir: &Path,
    options: &RunOptions,
    loadings: Option<&Loadings>,
    run_trial: impl Fn(&ExperimentConfig, &Job, &mut dyn FnMut(&EpisodeRecord)) -> Result<()> + Sync,
) -> Result<RunReport> {
    let start = Instant::now();
    config.validate()?;
    prepare_folder(dir, config)?;
    if let Some(l) = loadings {
        write_atomic(&dir.join(LOADINGS), loadings_svg(l).as_bytes())?;
    }
    let key = TrialKey::of(config);
    let all = jobs(config);
    let mut pending: Vec<&Job> = all
        .iter()
        .enumerate()
        .filter(|(i, job)| options.shard.contains(*i) && !trial_path(dir, job).exists())
        .map(|(_, job)| job)
        .collect();
    // Trial by trial, every space of a trial before the next trial, each job taken in
    // turn by the next free worker: a run stopped part way holds whole trials of every
    // space (the first ones), which compare on paired differences already.
    pending.sort_by_key(|job| job.trial);

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads.unwrap_or(0))
        .build()
        .context("starting the worker threads")?;
    let progress = Progress::new(pending.len(), config.experiment.episodes);
    let shard = (options.shard != Shard::ALL).then(|| options.shard.to_string());
    let mut history = sittings::history(dir);
    history.push(Sitting::begin(pool.current_num_threads(), shard.clone()));
    let in_folder_before = all.iter().filter(|j| trial_path(dir, j).exists()).count();
    let report = Mutex::new(RunReport {
        trials_in_folder: in_folder_before,
        shard,
        threads: Some(pool.current_num_threads()),
        history,
        ..RunReport::new("experiment", config)
    });
    // The report as it stands, in run.json: after every trial, and at the end.
    let account = |finished: usize| -> Result<RunReport> {
        let mut guard = report.lock().unwrap_or_else(|e| e.into_inner());
        let r = &mut *guard;
        r.trials_this_time += finished;
        r.trials_in_folder += finished;
        r.wall_seconds = start.elapsed().as_secs_f64();
        let now = r.history.last_mut().expect("this sitting");
        (now.trials, now.wall_seconds) = (r.trials_this_time, r.wall_seconds);
        r.write(dir)?;
        Ok(r.clone())
    };
    let (next, failed) = (AtomicUsize::new(0), AtomicBool::new(false));
    let worker = || -> Result<()> {
        while !failed.load(Ordering::Relaxed) {
            let Some(job) = pending.get(next.fetch_add(1, Ordering::Relaxed)) else {
                break;
            };
            run_job(config, job, dir, key, &progress, &run_trial)
                .and_then(|()| account(1).map(drop))
                .inspect_err(|_| failed.store(true, Ordering::Relaxed))?;
        }
        Ok(())
    };
    let work = || {
        pool.install(|| {
            (0..pool.current_num_threads())
                .into_par_iter()
                .with_max_len(1)
                .try_for_each(|_| worker())
        })
    };
    if options.progress {
        show_while(&progress, work)
    } else {
        work()
    }?;

    let complete = all.iter().all(|j| trial_path(dir, j).exists());
    if complete {
        write_outputs(dir, config, |job| trial_path(dir, job))?;
    }
    report.lock().unwrap_or_else(|e| e.into_inner()).complete = complete;
    account(0)
}

/// Play one trial and save it.
fn run_job(
    config: &ExperimentConfig,
    job: &Job,
    dir: &Path,
    key: TrialKey,
    progress: &Progress,
    run_trial: &TrialFn,
) -> Result<()> {
    let what = || format!("trial {} of k {} (seed {})", job.trial, job.space, job.seed);
    let mut records = Vec::with_capacity(config.experiment.episodes as usize);
    run_trial(config, job, &mut |r| {
        records.push(*r);
        progress.episode_done();
    })
    .with_context(what)?;
    let in_order = records
        .iter()
        .enumerate()
        .all(|(i, r)| r.episode as usize == i);
    if records.len() != config.experiment.episodes as usize || !in_order {
        bail!(
            "{}: the learner reported {} episodes{}, not episodes 0 to {}",
            what(),
            records.len(),
            if in_order { "" } else { " out of order" },
            config.experiment.episodes - 1
        );
    }
    write_trial(dir, key, job, &records)?;
    progress.trial_done();
    Ok(())
}
