//! Running the experiment: the jobs of a shard that have no trial file yet, on a rayon
//! pool, each saved the moment it ends; then, once the folder holds every trial, the
//! outputs.

use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicI32, AtomicUsize, Ordering};
use std::time::Duration;

use anyhow::{Context, Result, bail};
use rayon::prelude::*;

use crate::experiment::checkpoint::{TrialKey, prepare_folder, trial_path, write_trial};
use crate::experiment::jobs::jobs;
use crate::experiment::outputs::{LOADINGS, RunReport, write_outputs};
use crate::experiment::progress::{Progress, SetOnDrop, show_while};
use crate::experiment::sittings::{Current, write_report};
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
    /// End on SIGTERM or SIGINT by recording the sitting and exiting (status 128 +
    /// the signal), the trials under way lost: for a command, not a library caller.
    pub end_on_signal: bool,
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
    let threads = pool.current_num_threads();
    let sitting = Current::begin(dir, threads, shard.clone())?;
    let sitting = Mutex::new((
        sitting,
        RunReport {
            shard,
            threads: Some(threads),
            ..RunReport::new("experiment", config)
        },
    ));
    // This sitting's record and run.json as they stand: after every trial, and at the
    // end. Trial files are saved under the same lock, so a signal that takes it ends
    // the sitting between two saves.
    let account = |played: Option<(&Job, &[EpisodeRecord])>| -> Result<RunReport> {
        let mut guard = sitting.lock().unwrap_or_else(|e| e.into_inner());
        let (now, report) = &mut *guard;
        if let Some((job, records)) = played
            && write_trial(dir, key, job, records)?
        {
            report.trials_this_time += 1;
        }
        now.record(report.trials_this_time)?;
        report.wall_seconds = now.wall_seconds();
        report.trials_in_folder = all.iter().filter(|j| trial_path(dir, j).exists()).count();
        write_report(dir, report)?;
        Ok(report.clone())
    };
    let (next, failed) = (AtomicUsize::new(0), AtomicBool::new(false));
    let worker = || -> Result<()> {
        while !failed.load(Ordering::Relaxed) {
            let Some(job) = pending.get(next.fetch_add(1, Ordering::Relaxed)) else {
                break;
            };
            // Another process sharing the folder may have played it meanwhile.
            if trial_path(dir, job).exists() {
                continue;
            }
            play(config, job, &progress, &run_trial)
                .and_then(|records| account(Some((job, &records))).map(drop))
                .inspect_err(|_| failed.store(true, Ordering::Relaxed))?;
            progress.trial_done();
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
    let ending = options.end_on_signal.then(EndSignals::catch);
    let end = |signal: i32| -> ! {
        // Holding the lock, no trial is being saved, and none will be.
        let mut guard = sitting.lock().unwrap_or_else(|e| e.into_inner());
        let (now, report) = &mut *guard;
        let recorded = now.record(report.trials_this_time).and_then(|()| {
            report.wall_seconds = now.wall_seconds();
            write_report(dir, report)
        });
        if let Err(e) = recorded {
            eprintln!("error: recording this sitting: {e:#}");
        }
        eprintln!(
            "\nstopped by signal {signal} after {} trials (the trials under way are lost: \
             each is saved only once finished); run the same command again to resume",
            report.trials_this_time
        );
        std::process::exit(128 + signal)
    };
    let done = AtomicBool::new(false);
    std::thread::scope(|scope| {
        if ending.is_some() {
            scope.spawn(|| {
                while !done.load(Ordering::Relaxed) {
                    if let Some(signal) = EndSignals::caught() {
                        end(signal);
                    }
                    std::thread::sleep(Duration::from_millis(50));
                }
            });
        }
        let _stop = SetOnDrop(&done);
        if options.progress {
            show_while(&progress, work)
        } else {
            work()
        }
    })?;

    let complete = all.iter().all(|j| trial_path(dir, j).exists());
    if complete {
        write_outputs(dir, config, |job| trial_path(dir, job))?;
    }
    sitting.lock().unwrap_or_else(|e| e.into_inner()).1.complete = complete;
    let report = account(None)?;
    // A signal while the last trials were saved or the outputs written: the run is whole,
    // but the command was asked to stop (a sweep must not start its next variant).
    if let Some(signal) = ending.as_ref().and_then(|_| EndSignals::caught()) {
        end(signal);
    }
    Ok(report)
}

/// SIGTERM (what `scancel` and a time limit send) and SIGINT (Ctrl-C), caught while this
/// lives, so that the sitting can be recorded before the process ends; the previous
/// handlers come back when it is dropped.
struct EndSignals {
    previous: [(libc::c_int, libc::sighandler_t); 2],
}

/// The signal caught, or 0.
static CAUGHT: AtomicI32 = AtomicI32::new(0);

extern "C" fn note_signal(signal: libc::c_int) {
    // An atomic store is all a signal handler may safely do here.
    CAUGHT.store(signal, Ordering::SeqCst);
}

impl EndSignals {
    fn catch() -> EndSignals {
        CAUGHT.store(0, Ordering::SeqCst);
        let handler = note_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
        // SAFETY: the handler only stores to an atomic, which is async-signal-safe.
        let previous = [libc::SIGTERM, libc::SIGINT]
            .map(|signal| (signal, unsafe { libc::signal(signal, handler) }));
        EndSignals { previous }
    }

    fn caught() -> Option<i32> {
        Some(CAUGHT.load(Ordering::SeqCst)).filter(|&s| s != 0)
    }
}

impl Drop for EndSignals {
    fn drop(&mut self) {
        for (signal, handler) in self.previous {
            // SAFETY: puts back the handler that was there before `catch`.
            unsafe { libc::signal(signal, handler) };
        }
    }
}

/// Play one trial: its episodes, checked to be the trial's, in order.
fn play(
    config: &ExperimentConfig,
    job: &Job,
    progress: &Progress,
    run_trial: &TrialFn,
) -> Result<Vec<EpisodeRecord>> {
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
    Ok(records)
}
