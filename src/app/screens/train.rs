//! The Train screen: choose state spaces (any of k = 1…9 and the full state), trials,
//! episodes and seed; train them all on worker threads (`experiment::live`) and follow
//! each agent and each space's mean learning curve; pause, resume or stop. When the
//! session ends or is stopped, its agents are saved to `saves/agents/`.
//!
//! The app keeps this screen's state while it shows others, so a session goes on
//! training behind the menu and the other screens.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use ratatui::crossterm::event::{KeyCode, KeyEvent};

use super::Action;
use super::pca::PcaChoices;
use crate::app::background::Background;
use crate::app::train_stats::RunStats;
use crate::app::widgets::key_hints::Hint;
use crate::app::widgets::learning_chart::space_name;
use crate::experiment::live::{LiveSession, save_agents};
use crate::experiment::{ExperimentConfig, Space};

/// The default folder for trained agents, relative to where the app runs.
pub const AGENTS_DIR: &str = "saves/agents";

/// The spaces offered, in order: k = 1…9, then the full state.
pub const SPACES: [Space; 10] = [
    Space::Pca(1),
    Space::Pca(2),
    Space::Pca(3),
    Space::Pca(4),
    Space::Pca(5),
    Space::Pca(6),
    Space::Pca(7),
    Space::Pca(8),
    Space::Pca(9),
    Space::Full,
];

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

/// The rows of the set-up form.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(super) enum Field {
    Spaces,
    Trials,
    Episodes,
    Seed,
    Start,
}

const FIELDS: [Field; 5] = [
    Field::Spaces,
    Field::Trials,
    Field::Episodes,
    Field::Seed,
    Field::Start,
];

/// Where a session's saving stands.
pub(super) enum Saving {
    /// Training, or stopping at the next episode boundary.
    NotYet,
    Writing(Background<Vec<Result<PathBuf, String>>>),
    Done(Vec<Result<PathBuf, String>>),
}

/// A session and what has been seen of it.
pub struct Run {
    pub session: LiveSession,
    pub stats: RunStats,
    pub(super) config: ExperimentConfig,
    pub(super) clock: RunClock,
    pub(super) stopping: bool,
    pub(super) saving: Saving,
    /// First agent row shown.
    pub(super) scroll: usize,
    /// The time of the last update, which the rates and the ETA are drawn at.
    pub(super) now: Instant,
    /// Worker threads it started with.
    pub(super) threads: usize,
}

/// Training time, with pauses left out, for rates and the ETA.
#[derive(Copy, Clone, Debug)]
pub(super) struct RunClock {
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

    fn pause(&mut self, now: Instant) {
        self.paused_at.get_or_insert(now);
    }

    fn resume(&mut self, now: Instant) {
        if let Some(at) = self.paused_at.take() {
            self.paused_for += now.saturating_duration_since(at);
        }
    }

    fn end(&mut self, now: Instant) {
        self.resume(now);
        self.ended_at.get_or_insert(now);
    }

    /// Seconds spent training by `now`.
    pub(super) fn seconds(&self, now: Instant) -> f64 {
        let until = self.ended_at.or(self.paused_at).unwrap_or(now);
        until
            .saturating_duration_since(self.started)
            .saturating_sub(self.paused_for)
            .as_secs_f64()
    }
}

pub struct TrainState {
    /// The settings of the next session: learner, episodes, PCA, and in
    /// `experiment` the spaces, trials, episodes and seed the form edits.
    pub config: ExperimentConfig,
    pub(super) focus: Field,
    /// Which of [`SPACES`] the cursor is on.
    pub(super) space_cursor: usize,
    /// Why the last start failed.
    pub(super) error: Option<String>,
    pub run: Option<Run>,
    pub(super) threads: usize,
    agents_dir: PathBuf,
    /// The k last picked on the PCA screen: picking another adds it to the spaces.
    pca_k: usize,
}

pub const FORM_HINTS: &[Hint] = &[
    ("↑↓", "field"),
    ("←→", "change"),
    ("Space 1-9 F", "spaces"),
    ("Enter", "train"),
    ("?", "keys"),
    ("Esc", "back"),
];

pub const RUN_HINTS: &[Hint] = &[
    ("P", "pause/resume"),
    ("S", "stop and save"),
    ("↑↓", "scroll"),
    ("?", "keys"),
    ("Esc", "menu (training goes on)"),
];

pub const DONE_HINTS: &[Hint] = &[
    ("W", "watch them"),
    ("N", "new session"),
    ("↑↓", "scroll"),
    ("?", "keys"),
    ("Esc", "back"),
];

pub const KEYS: &[Hint] = &[
    ("↑ ↓ / Tab", "move between fields (set-up)"),
    ("← →", "change the value; on spaces, move"),
    ("Space", "add / remove the space under the cursor"),
    ("1-9 F", "add / remove k = 1…9, the full state"),
    ("0-9 Backspace", "type trials, episodes, seed"),
    ("Enter", "start training"),
    ("P Space", "pause / resume (while training)"),
    ("S", "stop at the next episode and save"),
    ("↑ ↓", "scroll the agents (while training)"),
    ("W", "watch the saved agents"),
    ("N", "set up a new session"),
    ("Esc Q", "back to the menu; training goes on"),
];

pub const MIN_SIZE: (u16, u16) = (84, 24);

/// Most trials or episodes the form takes.
const MAX_COUNT: u32 = 1_000_000;

impl TrainState {
    pub fn new(config: ExperimentConfig, agents_dir: &Path, threads: usize) -> TrainState {
        TrainState {
            config,
            focus: Field::Start,
            space_cursor: 0,
            error: None,
            run: None,
            threads,
            agents_dir: agents_dir.to_path_buf(),
            pca_k: PcaChoices::default().k,
        }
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

    pub fn hints(&self) -> &'static [Hint] {
        match &self.run {
            None => FORM_HINTS,
            Some(run) if matches!(run.saving, Saving::Done(_)) => DONE_HINTS,
            Some(_) => RUN_HINTS,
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

    pub fn on_key(&mut self, key: KeyEvent, now: Instant) -> Action {
        if self.run.is_some() {
            return self.on_run_key(key, now);
        }
        let at = FIELDS.iter().position(|f| *f == self.focus).unwrap_or(0);
        match key.code {
            KeyCode::Esc | KeyCode::Char('q') => return Action::Back,
            KeyCode::Enter => self.start(now),
            KeyCode::Up | KeyCode::BackTab => {
                self.focus = FIELDS[(at + FIELDS.len() - 1) % FIELDS.len()]
            }
            KeyCode::Down | KeyCode::Tab => self.focus = FIELDS[(at + 1) % FIELDS.len()],
            KeyCode::Left => self.change(-1),
            KeyCode::Right => self.change(1),
            KeyCode::Char(' ') if self.focus == Field::Spaces => {
                self.toggle(SPACES[self.space_cursor])
            }
            KeyCode::Char('f') => self.toggle(Space::Full),
            KeyCode::Char(c @ '1'..='9') if self.focus == Field::Spaces => {
                self.toggle(Space::Pca(c as usize - '0' as usize))
            }
            KeyCode::Char(c) if c.is_ascii_digit() => self.type_digit(c as u64 - '0' as u64),
            KeyCode::Backspace => self.erase_digit(),
            _ => {}
        }
        Action::None
    }

    fn on_run_key(&mut self, key: KeyEvent, now: Instant) -> Action {
        let run = self.run.as_mut().expect("a session");
        let agents = run.stats.agents.len();
        let done = matches!(run.saving, Saving::Done(_));
        match key.code {
            KeyCode::Esc | KeyCode::Char('q') => return Action::Back,
            KeyCode::Up | KeyCode::Char('k') => run.scroll = run.scroll.saturating_sub(1),
            KeyCode::Down | KeyCode::Char('j') => {
                run.scroll = (run.scroll + 1).min(agents.saturating_sub(1))
            }
            KeyCode::Char('p') | KeyCode::Char(' ') if !run.stopping && !done => {
                if run.session.paused() {
                    run.session.resume();
                    run.clock.resume(now);
                } else {
                    run.session.pause();
                    run.clock.pause(now);
                }
            }
            KeyCode::Char('s') if !done => {
                run.stopping = true;
                run.session.stop();
                run.clock.resume(now);
            }
            KeyCode::Char('n') if done => self.run = None,
            KeyCode::Char('w') if done => return Action::OpenWatch,
            _ => {}
        }
        Action::None
    }

    fn toggle(&mut self, space: Space) {
        let spaces = &mut self.config.experiment.spaces;
        if let Some(i) = spaces.iter().position(|s| *s == space) {
            spaces.remove(i);
        } else {
            spaces.push(space);
            // The order of SPACES, as the curves and the files list them.
            spaces.sort_by_key(|s| SPACES.iter().position(|x| x == s));
        }
        self.error = None;
    }

    fn change(&mut self, by: i64) {
        let e = &mut self.config.experiment;
        let step = |v: u32, unit: i64| {
            // Whole units: 250 goes to 300 or 200.
            let v = (v as i64 / unit + by) * unit;
            v.clamp(1, MAX_COUNT as i64) as u32
        };
        match self.focus {
            Field::Spaces => {
                self.space_cursor =
                    (self.space_cursor as i64 + by).rem_euclid(SPACES.len() as i64) as usize
            }
            Field::Trials => e.trials = step(e.trials, 1),
            Field::Episodes => e.episodes = step(e.episodes, 100),
            Field::Seed => e.seed = e.seed.saturating_add_signed(by),
            Field::Start => {}
        }
    }

    fn type_digit(&mut self, d: u64) {
        let e = &mut self.config.experiment;
        let append = |v: u64, max: u64| {
            v.checked_mul(10)
                .and_then(|v| v.checked_add(d))
                .filter(|v| *v <= max)
        };
        match self.focus {
            Field::Trials => {
                e.trials = append(e.trials.into(), MAX_COUNT.into()).map_or(e.trials, |v| v as u32)
            }
            Field::Episodes => {
                e.episodes =
                    append(e.episodes.into(), MAX_COUNT.into()).map_or(e.episodes, |v| v as u32)
            }
            Field::Seed => e.seed = append(e.seed, i64::MAX as u64).unwrap_or(e.seed),
            Field::Spaces | Field::Start => {}
        }
    }

    fn erase_digit(&mut self) {
        let e = &mut self.config.experiment;
        match self.focus {
            Field::Trials => e.trials /= 10,
            Field::Episodes => e.episodes /= 10,
            Field::Seed => e.seed /= 10,
            Field::Spaces | Field::Start => {}
        }
    }

    /// E.g. `k2, k4, full · 2 trials · 500 episodes · seed 2015`.
    pub(super) fn describe(config: &ExperimentConfig) -> String {
        let e = &config.experiment;
        let spaces: Vec<String> = e.spaces.iter().map(|s| space_name(*s)).collect();
        format!(
            "{} · {} trial{} · {} episodes · seed {}",
            spaces.join(", "),
            e.trials,
            if e.trials == 1 { "" } else { "s" },
            e.episodes,
            e.seed
        )
    }
}
