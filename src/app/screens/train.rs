//! The Train screen: choose state spaces (any of k = 1…9, identity and the full state),
//! the schedule (all k components from the start, or n → n+1), trials, episodes and
//! seed; train them all (the app's [`Training`] session, which goes on behind the other
//! screens) and follow each agent and each space's mean learning curve; pause, resume or
//! stop.

use std::time::Instant;

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::Rect;

use super::{About, Request, Screen};
use crate::app::context::Context;
use crate::app::number_field::NumberEntry;
use crate::app::training::{Saving, Training};
use crate::app::widgets::key_hints::Hint;
use crate::experiment::{ExperimentConfig, Space};
use crate::learn::iterative::Schedule;

/// The rows of the set-up form.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(super) enum Field {
    Spaces,
    Schedule,
    Trials,
    Episodes,
    Seed,
    Start,
}

pub(super) const FIELDS: [Field; 6] = [
    Field::Spaces,
    Field::Schedule,
    Field::Trials,
    Field::Episodes,
    Field::Seed,
    Field::Start,
];

pub const FORM_HINTS: &[Hint] = &[
    ("↑↓", "field"),
    ("←→", "change"),
    ("Space 1-9 I F", "spaces"),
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
    ("← → on schedule", "fixed, or iterative n → n+1 up to k"),
    ("Space", "add / remove the space under the cursor"),
    ("1-9 I F", "add / remove k = 1…9, identity, the full state"),
    ("0-9 Backspace", "type trials, episodes, seed"),
    ("Enter", "start training"),
    ("P Space", "pause / resume (while training)"),
    ("S", "stop at the next episode and save"),
    ("↑ ↓", "scroll the agents (while training)"),
    ("W", "watch the saved agents"),
    ("N", "set up a new session"),
    ("Esc Q", "back to the menu; training goes on"),
];

const ABOUT: About = About {
    name: "train",
    min_size: MIN_SIZE,
    keys: KEYS,
};

pub const MIN_SIZE: (u16, u16) = (60, 18);

/// Most trials or episodes the form takes.
const MAX_COUNT: u32 = 1_000_000;

/// Where the set-up form's cursor is; the settings themselves are the session's.
pub struct TrainScreen {
    pub(super) focus: Field,
    /// Which of [`Space::all`] the cursor is on.
    pub(super) space_cursor: usize,
    entry: NumberEntry,
}

/// Open the Train screen; with no session under way, its settings take the PCA
/// screen's last choices.
pub fn open() -> Request {
    Request::open(|ctx, _| {
        if !ctx.training.active() {
            ctx.training.use_pca(&ctx.pca);
        }
        Box::new(TrainScreen::new())
    })
}

impl Default for TrainScreen {
    fn default() -> Self {
        TrainScreen::new()
    }
}

impl TrainScreen {
    pub fn new() -> TrainScreen {
        TrainScreen {
            focus: Field::Start,
            space_cursor: 0,
            entry: NumberEntry::new(),
        }
    }

    fn on_form_key(&mut self, key: KeyEvent, training: &mut Training) -> Request {
        let at = FIELDS.iter().position(|f| *f == self.focus).unwrap_or(0);
        let config = &mut training.config;
        self.entry.before(key.code);
        match key.code {
            KeyCode::Esc | KeyCode::Char('q') => return Request::Back,
            KeyCode::Enter => return Request::StartTraining,
            KeyCode::Up | KeyCode::BackTab => {
                self.focus = FIELDS[(at + FIELDS.len() - 1) % FIELDS.len()]
            }
            KeyCode::Down | KeyCode::Tab => self.focus = FIELDS[(at + 1) % FIELDS.len()],
            KeyCode::Left => self.change(config, -1),
            KeyCode::Right => self.change(config, 1),
            KeyCode::Char(' ') if self.focus == Field::Spaces => {
                training.toggle(Space::all()[self.space_cursor])
            }
            KeyCode::Char('f') => training.toggle(Space::Full),
            KeyCode::Char('i') => training.toggle(Space::Identity),
            KeyCode::Char(c @ '1'..='9') if self.focus == Field::Spaces => {
                training.toggle(Space::Pca(c as usize - '0' as usize))
            }
            KeyCode::Char(c) if c.is_ascii_digit() => {
                self.type_digit(config, c as u64 - '0' as u64)
            }
            KeyCode::Backspace => self.erase_digit(config),
            _ => {}
        }
        Request::None
    }

    fn change(&mut self, config: &mut ExperimentConfig, by: i64) {
        let e = &mut config.experiment;
        let step = |v: u32, unit: i64| {
            // Whole units: 250 goes to 300 or 200.
            let v = (v as i64 / unit + by) * unit;
            v.clamp(1, MAX_COUNT as i64) as u32
        };
        match self.focus {
            Field::Spaces => {
                self.space_cursor =
                    (self.space_cursor as i64 + by).rem_euclid(Space::all().len() as i64) as usize
            }
            Field::Trials => e.trials = step(e.trials, 1),
            Field::Episodes => e.episodes = step(e.episodes, 100),
            Field::Seed => e.seed = e.seed.saturating_add_signed(by),
            // Two choices: either way goes to the other.
            Field::Schedule => {
                config.learner.schedule = match config.learner.schedule {
                    Schedule::Fixed => Schedule::Iterative,
                    Schedule::Iterative => Schedule::Fixed,
                }
            }
            Field::Start => {}
        }
    }

    fn type_digit(&mut self, config: &mut ExperimentConfig, d: u64) {
        let e = &mut config.experiment;
        let max = u64::from(MAX_COUNT);
        let count = |entry: &mut NumberEntry, v: u32| entry.type_digit(v.into(), d, max) as u32;
        match self.focus {
            Field::Trials => e.trials = count(&mut self.entry, e.trials),
            Field::Episodes => e.episodes = count(&mut self.entry, e.episodes),
            Field::Seed => e.seed = self.entry.type_digit(e.seed, d, i64::MAX as u64),
            Field::Spaces | Field::Schedule | Field::Start => {}
        }
    }

    fn erase_digit(&self, config: &mut ExperimentConfig) {
        let e = &mut config.experiment;
        match self.focus {
            Field::Trials => e.trials /= 10,
            Field::Episodes => e.episodes /= 10,
            Field::Seed => e.seed /= 10,
            Field::Spaces | Field::Schedule | Field::Start => {}
        }
    }
}

/// The keys while a session trains or once it has saved its agents.
fn on_run_key(key: KeyEvent, training: &mut Training, now: Instant) -> Request {
    let run = training.run.as_mut().expect("a session");
    let agents = run.stats.agents.len();
    let done = matches!(run.saving, Saving::Done(_));
    match key.code {
        KeyCode::Esc | KeyCode::Char('q') => return Request::Back,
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
        KeyCode::Char('n') if done => training.run = None,
        KeyCode::Char('w') if done => return super::watch::open_list(),
        _ => {}
    }
    Request::None
}

impl Screen for TrainScreen {
    fn about(&self) -> &'static About {
        &ABOUT
    }

    fn hints(&self, ctx: &Context) -> &'static [Hint] {
        match &ctx.training.run {
            None => FORM_HINTS,
            Some(run) if matches!(run.saving, Saving::Done(_)) => DONE_HINTS,
            Some(_) => RUN_HINTS,
        }
    }

    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        self.render(&ctx.training, area, buf);
    }

    fn on_key(&mut self, key: KeyEvent, ctx: &mut Context, now: Instant) -> Request {
        if ctx.training.run.is_some() {
            on_run_key(key, &mut ctx.training, now)
        } else {
            self.on_form_key(key, &mut ctx.training)
        }
    }
}
