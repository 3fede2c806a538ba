//! The training session: the settings of the next one and the one under way, a
//! background job of the app (`experiment::live`'s worker threads) that goes on behind
//! every screen; when it ends or is stopped, its agents are saved to `saves/agents/`.
//! The Train screen edits the settings and shows the session.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::app::background::Background;
use crate::app::choice::PcaChoices;
use crate::app::train_stats::RunStats;
use crate::app::widgets::learning_chart::space_name;
use crate::experiment::live::{LiveSession, agent_file_name, save_agents};
use crate::experiment::{ExperimentConfig, Space};

/// The default folder for trained agents, relative to where the app runs.
pub const AGENTS_DIR: &str = "saves/agents";

/// The Train screen's settings when no command gave any: the paper's episodes and
/// learner, two trials of k = 4 and the full state, 1000 episodes each.
pub fn default_session() -> ExperimentConfig {
    let mut config = ExperimentConfig::default();
    let e = &mut config.experiment;
    e.spaces = vec![Space::Pca(4), Space::Full];
    e.trials = 2;
    e.episodes = 1000;
    config
}

/// Where a session's saving stands.
pub(crate) enum Saving {
    /// Training, or stopping at the next episode boundary.
    NotYet,
    Writing(Background<Vec<Result<PathBuf, String>>>),
    Done(Vec<Result<PathBuf, String>>),
}

/// A session and what has been seen of it.
pub struct Run {
    pub session: LiveSession,
    pub stats: RunStats,
    pub(crate) config: ExperimentConfig,
    pub(crate) clock: RunClock,
    pub(crate) stopping: bool,
    pub(crate) saving: Saving,
    /// First agent row shown.
    pub(crate) scroll: usize,
    /// The time of the last update, which the rates and the ETA are drawn at.
    pub(crate) now: Instant,
    /// Worker threads it started with.
    pub(crate) threads: usize,
}

/// Training time, with pauses left out, for rates and the ETA.
#[derive(Copy, Clone, Debug)]
pub(crate) struct RunClock {
    started: Instant,
    /// When the current pause began.
    paused_at: Option<Instant>,
    paused_for: Duration,
    ended_at: Option<Instant>,
}

impl RunClock {
    fn new(now: Instant) -> RunClock {
        RunClock {
            started: now,
            paused_at: None,
            paused_for: Duration::ZERO,
            ended_at: None,
        }
    }

    pub(crate) fn pause(&mut self, now: Instant) {
        self.paused_at.get_or_insert(now);
    }

    pub(crate) fn resume(&mut self, now: Instant) {
        if let Some(at) = self.paused_at.take() {
            self.paused_for += now.saturating_duration_since(at);
        }
    }

    fn end(&mut self, now: Instant) {
        self.resume(now);
        self.ended_at.get_or_insert(now);
    }

    /// Seconds spent training by `now`.
    pub(crate) fn seconds(&self, now: Instant) -> f64 {
        let until = self.ended_at.or(self.paused_at).unwrap_or(now);
        until
            .saturating_duration_since(self.started)
            .saturating_sub(self.paused_for)
            .as_secs_f64()
    }
}

pub struct Training {
    /// The settings of the next session: learner, episodes, PCA, and in
    /// `experiment` the spaces, trials, episodes and seed the form edits.
    pub config: ExperimentConfig,
    /// Why the last start failed.
    pub error: Option<String>,
    pub run: Option<Run>,
    pub threads: usize,
    agents_dir: PathBuf,
    /// The k last picked on the PCA screen: picking another adds it to the spaces.
    pca_k: usize,
}

impl Training {
    pub fn new(config: ExperimentConfig, agents_dir: &Path, threads: usize) -> Training {
        Training {
            config,
            error: None,
            run: None,
            threads,
            agents_dir: agents_dir.to_path_buf(),
            pca_k: PcaChoices::default().k,
        }
    }

    /// Where the next session's agents go, and the names they are saved under, space by
    /// space and trial by trial (a name already taken gets `-2`, `-3`, …: nothing
    /// trained before is replaced).
    pub fn planned_files(&self) -> (&Path, Vec<String>) {
        let e = &self.config.experiment;
        let names = e
            .spaces
            .iter()
            .flat_map(|space| {
                (0..e.trials).map(move |trial| {
                    agent_file_name(&space.to_string(), Some(trial), e.episodes as usize, e.seed)
                })
            })
            .collect();
        (&self.agents_dir, names)
    }

    /// The settings of a session with these choices of PCA; a k newly picked there joins
    /// the spaces to train (one the user took out again stays out until k changes).
    pub fn use_pca(&mut self, pca: &PcaChoices) {
        self.config.pca = pca.config();
        if pca.k != self.pca_k {
            self.pca_k = pca.k;
            if !self.config.experiment.spaces.contains(&Space::Pca(pca.k)) {
                self.toggle(Space::Pca(pca.k));
            }
        }
    }

    /// Whether a session is training or saving.
    pub fn active(&self) -> bool {
        self.run
            .as_ref()
            .is_some_and(|r| !matches!(r.saving, Saving::Done(_)))
    }

    /// How a session under way is going, for the menu, e.g. `training k4, full: 45%
    /// of 2000 episodes`.
    pub fn status(&self) -> Option<String> {
        let run = self.run.as_ref().filter(|_| self.active())?;
        let (done, remaining) = (run.stats.done(), run.stats.remaining());
        let total = (done + remaining).max(1);
        let doing = if run.session.paused() {
            "paused"
        } else {
            "training"
        };
        let spaces: Vec<String> = run
            .config
            .experiment
            .spaces
            .iter()
            .map(|s| space_name(*s))
            .collect();
        Some(format!(
            "{doing} {}: {:.0}% of {total} episodes",
            spaces.join(", "),
            100.0 * done as f64 / total as f64
        ))
    }

    /// Start a session with the form's settings; the error says why it cannot.
    pub fn start(&mut self, now: Instant) {
        if self.config.experiment.spaces.is_empty() {
            self.error = Some("choose at least one state space".into());
            return;
        }
        match LiveSession::start(&self.config, self.threads) {
            Ok(session) => {
                self.error = None;
                self.run = Some(Run {
                    stats: RunStats::new(session.jobs(), session.episodes()),
                    threads: session.threads(),
                    session,
                    config: self.config.clone(),
                    clock: RunClock::new(now),
                    stopping: false,
                    saving: Saving::NotYet,
                    scroll: 0,
                    now,
                });
            }
            Err(e) => self.error = Some(format!("{e:#}")),
        }
    }

    /// Take the workers' reports; once they have all ended, save the agents in the
    /// background.
    pub fn update(&mut self, now: Instant) {
        let Some(run) = &mut self.run else {
            return;
        };
        run.now = now;
        match &run.saving {
            Saving::NotYet => {
                let ended = run.session.ended();
                while let Some(report) = run.session.try_recv() {
                    run.stats.record(&report);
                }
                if ended {
                    run.clock.end(now);
                    let trained = run.session.finish();
                    let (dir, seed) = (self.agents_dir.clone(), run.config.experiment.seed);
                    run.saving = Saving::Writing(Background::once(move || {
                        save_agents(&trained, &dir, seed)
                            .into_iter()
                            .map(|r| r.map_err(|e| e.to_string()))
                            .collect()
                    }));
                }
            }
            Saving::Writing(task) => {
                let saved = task.arrived().next();
                if let Some(saved) = saved {
                    run.saving = Saving::Done(saved);
                }
            }
            Saving::Done(_) => {}
        }
    }

    /// The app is quitting: stop training, and save what was trained before it ends.
    /// What was saved, for the terminal once it is restored.
    pub fn shutdown(&mut self) -> Vec<String> {
        let Some(run) = &mut self.run else {
            return Vec::new();
        };
        let saved = match std::mem::replace(&mut run.saving, Saving::NotYet) {
            Saving::Done(_) => return Vec::new(),
            // Saving already; it ends with the app, so wait for it.
            Saving::Writing(task) => loop {
                if let Some(saved) = task.arrived().next() {
                    break saved;
                }
                std::thread::sleep(Duration::from_millis(10));
            },
            Saving::NotYet => {
                run.session.stop();
                let trained = run.session.finish();
                save_agents(&trained, &self.agents_dir, run.config.experiment.seed)
                    .into_iter()
                    .map(|r| r.map_err(|e| e.to_string()))
                    .collect()
            }
        };
        saved
            .iter()
            .map(|r| match r {
                Ok(path) => format!("saved {}", path.display()),
                Err(e) => format!("not saved: {e}"),
            })
            .collect()
    }

    /// Add or take out a space to train.
    pub fn toggle(&mut self, space: Space) {
        let spaces = &mut self.config.experiment.spaces;
        if let Some(i) = spaces.iter().position(|s| *s == space) {
            spaces.remove(i);
        } else {
            spaces.push(space);
            // k = 1…9, identity, then full (the spaces' order), as the curves and the
            // files list them.
            spaces.sort();
        }
        self.error = None;
    }

    /// E.g. `k2, k4, full · fixed · 2 trials · 500 episodes · seed 2015`.
    pub fn describe(config: &ExperimentConfig) -> String {
        let e = &config.experiment;
        let spaces: Vec<String> = e.spaces.iter().map(|s| space_name(*s)).collect();
        format!(
            "{} · {} · {} trial{} · {} episodes · seed {}",
            spaces.join(", "),
            config.learner.schedule.name(),
            e.trials,
            if e.trials == 1 { "" } else { "s" },
            e.episodes,
            e.seed
        )
    }
}
