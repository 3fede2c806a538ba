//! A live training session, for the terminal app: the jobs of a configuration trained on
//! worker threads episode by episode, with each finished episode reported over a
//! channel, and pause, resume and stop between episodes.
//!
//! Workers take turns on the jobs rather than owning one each: a worker trains one
//! episode of the job that has the fewest, so every curve moves at once. Each job's
//! agent depends only on its own seed and episodes, never on which thread trained which
//! episode, so a session's agents are the same whatever the thread count — and the same
//! as the headless experiment's trials of the same configuration.

use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex};
use std::thread::{self, JoinHandle};
use std::time::Duration;

use anyhow::{Context, Result};

use crate::experiment::jobs::jobs;
use crate::experiment::trial::Fits;
use crate::experiment::{ExperimentConfig, Job};
use crate::files::FileError;
use crate::learn::agent::{Agent, EpisodeOutcome};
use crate::learn::train::Trainer;

/// One finished episode of one job.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Progress {
    /// Index into [`LiveSession::jobs`].
    pub job: usize,
    /// Numbered from 0.
    pub episode: u32,
    pub outcome: EpisodeOutcome,
}

/// What the workers send.
#[derive(Clone, Debug, PartialEq)]
pub enum Report {
    Episode(Progress),
    /// The job could not start (its agent or environment could not be built), or one
    /// of its episodes panicked; it trains no more, and the other jobs go on.
    Failed {
        job: usize,
        error: String,
    },
}

/// A job's trainer, built by the worker that plays its first episode.
struct Slot {
    trainer: Mutex<Option<Trainer>>,
    /// Episodes finished, readable without the lock, to pick the job furthest behind.
    done: AtomicU32,
    failed: AtomicBool,
}

/// What the workers and the session share.
struct Shared {
    config: ExperimentConfig,
    jobs: Vec<Job>,
    slots: Vec<Slot>,
    /// The session's PCA fit, made once for all its jobs.
    fits: Fits,
    paused: AtomicBool,
    stopped: AtomicBool,
}

/// How long an idle worker sleeps before it looks again (paused, or every job left is
/// being trained by another worker); resume and stop wake it at once.
const IDLE: Duration = Duration::from_millis(50);

/// Training under way on worker threads. Dropping it stops the workers and waits for them.
pub struct LiveSession {
    shared: Arc<Shared>,
    workers: Vec<JoinHandle<()>>,
    reports: Receiver<Report>,
}

/// A trained agent and the job it is.
#[derive(Clone, Debug)]
pub struct Trained {
    pub job: Job,
    pub agent: Agent,
}

/// One worker thread per core.
pub fn cores() -> usize {
    thread::available_parallelism().map_or(1, |n| n.get())
}

impl LiveSession {
    /// Check `config` and start training its jobs (`config.experiment`'s spaces ×
    /// trials, each for its episodes) on `threads` workers (at most one per job).
    pub fn start(config: &ExperimentConfig, threads: usize) -> Result<LiveSession> {
        config.validate()?;
        let jobs = jobs(config);
        let slots = jobs
            .iter()
            .map(|_| Slot {
                trainer: Mutex::new(None),
                done: AtomicU32::new(0),
                failed: AtomicBool::new(false),
            })
            .collect();
        let shared = Arc::new(Shared {
            config: config.clone(),
            jobs,
            slots,
            fits: Fits::default(),
            paused: AtomicBool::new(false),
            stopped: AtomicBool::new(false),
        });
        let (tx, reports) = channel();
        let mut session = LiveSession {
            workers: Vec::new(),
            shared: Arc::clone(&shared),
            reports,
        };
        for i in 0..threads.clamp(1, shared.jobs.len().max(1)) {
            let (shared, tx) = (Arc::clone(&shared), tx.clone());
            let worker = thread::Builder::new()
                .name(format!("trainer-{i}"))
                .spawn(move || work(&shared, &tx))
                .context("starting a training thread")?;
            // On an error the session is dropped, which stops the workers started so far.
            session.workers.push(worker);
        }
        Ok(session)
    }

    /// The jobs, in the configuration's order; reports name them by index.
    pub fn jobs(&self) -> &[Job] {
        &self.shared.jobs
    }

    /// Episodes per job.
    pub fn episodes(&self) -> u32 {
        self.shared.config.experiment.episodes
    }

    /// The worker threads.
    pub fn threads(&self) -> usize {
        self.workers.len()
    }

    /// The next report, if one is waiting.
    pub fn try_recv(&self) -> Option<Report> {
        self.reports.try_recv().ok()
    }

    /// Let the workers finish the episodes under way, then wait.
    pub fn pause(&self) {
        self.shared.paused.store(true, Ordering::SeqCst);
    }

    pub fn resume(&self) {
        self.shared.paused.store(false, Ordering::SeqCst);
        self.wake();
    }

    pub fn paused(&self) -> bool {
        self.shared.paused.load(Ordering::SeqCst)
    }

    /// End every job at its next episode boundary.
    pub fn stop(&self) {
        self.shared.stopped.store(true, Ordering::SeqCst);
        self.wake();
    }

    /// Whether every worker has ended (all jobs done or failed, or stopped).
    pub fn ended(&self) -> bool {
        self.workers.iter().all(JoinHandle::is_finished)
    }

    fn wake(&self) {
        for w in &self.workers {
            w.thread().unpark();
        }
    }

    /// Wait for the workers to end (they end on their own when every job is done; call
    /// [`LiveSession::stop`] first to end sooner) and take the agents of the jobs that
    /// trained at least one episode, in job order. Reports not yet received can still be
    /// taken with [`LiveSession::try_recv`].
    pub fn finish(&mut self) -> Vec<Trained> {
        for w in self.workers.drain(..) {
            // A worker that panicked has poisoned its job's lock; the rest are intact.
            let _ = w.join();
        }
        self.shared
            .jobs
            .iter()
            .zip(&self.shared.slots)
            .filter_map(|(job, slot)| {
                let trainer = slot
                    .trainer
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .take()?;
                Some(Trained {
                    job: *job,
                    agent: trainer.agent,
                })
            })
            .collect()
    }
}

impl Drop for LiveSession {
    fn drop(&mut self) {
        self.stop();
        for w in self.workers.drain(..) {
            let _ = w.join();
        }
    }
}

/// A worker: train one episode of the job furthest behind that no other worker holds,
/// until every job is done or the session stops.
fn work(shared: &Shared, tx: &Sender<Report>) {
    let episodes = shared.config.experiment.episodes;
    // (episodes done, job) of the jobs left, read once: other workers move them on
    // while this one sorts.
    let mut open: Vec<(u32, usize)> = Vec::with_capacity(shared.slots.len());
    loop {
        if shared.stopped.load(Ordering::SeqCst) {
            return;
        }
        if shared.paused.load(Ordering::SeqCst) {
            thread::park_timeout(IDLE);
            continue;
        }
        open.clear();
        open.extend(shared.slots.iter().enumerate().filter_map(|(i, s)| {
            let done = s.done.load(Ordering::SeqCst);
            (!s.failed.load(Ordering::SeqCst) && done < episodes).then_some((done, i))
        }));
        if open.is_empty() {
            return;
        }
        open.sort_unstable();
        let taken = open
            .iter()
            .find_map(|&(_, i)| Some((i, shared.slots[i].trainer.try_lock().ok()?)));
        let Some((i, mut trainer)) = taken else {
            // Every open job is being trained by another worker.
            thread::park_timeout(IDLE);
            continue;
        };
        let slot = &shared.slots[i];
        // Another worker may have finished it between the check and the lock.
        let episode = slot.done.load(Ordering::SeqCst);
        if episode >= episodes {
            continue;
        }
        // A job that cannot start, or whose episode panics, is reported and left; the
        // other jobs go on.
        let played = panic::catch_unwind(AssertUnwindSafe(|| -> Result<EpisodeOutcome> {
            if trainer.is_none() {
                *trainer = Some(Trainer::new(
                    shared.fits.new_agent(&shared.config, &shared.jobs[i])?,
                )?);
            }
            Ok(trainer.as_mut().expect("built above").train_episode())
        }));
        let report = match played {
            Ok(Ok(outcome)) => {
                slot.done.store(episode + 1, Ordering::SeqCst);
                Report::Episode(Progress {
                    job: i,
                    episode,
                    outcome,
                })
            }
            Ok(Err(e)) => {
                slot.failed.store(true, Ordering::SeqCst);
                Report::Failed {
                    job: i,
                    error: format!("{e:#}"),
                }
            }
            Err(payload) => {
                slot.failed.store(true, Ordering::SeqCst);
                // Half an episode's learning is no agent to save.
                *trainer = None;
                Report::Failed {
                    job: i,
                    error: format!("episode {episode} panicked: {}", panic_message(&*payload)),
                }
            }
        };
        // Reported before the job is let go, so that its next episode, which another
        // worker may take at once, is reported after this one. The receiver may be
        // gone (the app quit); the work ends at the stop.
        let _ = tx.send(report);
        drop(trainer);
    }
}

/// What a panic said.
fn panic_message(payload: &(dyn std::any::Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("(no message)")
}

/// A trained agent's file name — its state space (`4`, `full`), the trial if it is one
/// of a session's, episodes trained and the master seed — e.g. `k4-t0-500ep-s2015.agent`,
/// `kfull-t1-80ep-s7.agent` or, for `train --headless`, `k4-1000ep-s2015.agent`. The one
/// place agents are named, for the app, sessions and `train`.
pub fn agent_file_name(space: &str, trial: Option<u32>, episodes: usize, seed: u64) -> String {
    let trial = trial.map_or_else(String::new, |t| format!("-t{t}"));
    format!("k{space}{trial}-{episodes}ep-s{seed}.agent")
}

/// `dir/name`, or where a file has that name already, the first of `dir/<stem>-2.<ext>`,
/// `-3`, … that is free: saving never replaces an agent trained before (a second session
/// with other settings and the same seed gets names of its own).
pub fn unused_path(dir: &Path, name: &str) -> PathBuf {
    let first = dir.join(name);
    if !first.exists() {
        return first;
    }
    let (stem, ext) = name.rsplit_once('.').unwrap_or((name, ""));
    (2..)
        .map(|n| dir.join(format!("{stem}-{n}.{ext}")))
        .find(|p| !p.exists())
        .expect("a free name")
}

/// Save each agent to `dir` under [`agent_file_name`], or a free name beside it
/// ([`unused_path`]); where each went, or why not.
pub fn save_agents(trained: &[Trained], dir: &Path, seed: u64) -> Vec<Result<PathBuf, FileError>> {
    trained
        .iter()
        .map(|t| {
            let space = t.job.space.to_string();
            let name = agent_file_name(&space, Some(t.job.trial), t.agent.episodes(), seed);
            let path = unused_path(dir, &name);
            t.agent.save(&path).map(|()| path)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_names_say_space_trial_episodes_and_seed() {
        assert_eq!(
            agent_file_name("4", Some(0), 500, 2015),
            "k4-t0-500ep-s2015.agent"
        );
        assert_eq!(
            agent_file_name("full", Some(3), 80, 7),
            "kfull-t3-80ep-s7.agent"
        );
        assert_eq!(agent_file_name("2", None, 300, 1), "k2-300ep-s1.agent");
    }

    #[test]
    fn a_name_taken_already_gets_a_number_and_the_first_file_stays() {
        let dir = tempfile::tempdir().unwrap();
        let name = "k4-t0-500ep-s2015.agent";
        assert_eq!(unused_path(dir.path(), name), dir.path().join(name));
        std::fs::write(dir.path().join(name), "first").unwrap();
        let second = unused_path(dir.path(), name);
        assert_eq!(second, dir.path().join("k4-t0-500ep-s2015-2.agent"));
        std::fs::write(&second, "second").unwrap();
        assert_eq!(
            unused_path(dir.path(), name),
            dir.path().join("k4-t0-500ep-s2015-3.agent")
        );
        assert_eq!(
            std::fs::read_to_string(dir.path().join(name)).unwrap(),
            "first"
        );
    }
}
