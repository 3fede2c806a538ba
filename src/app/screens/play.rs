//! The Play screen: a level in real time, driven by the keyboard, recorded tick by tick.
//! One key hands the controls to the A* expert and back, so that a person can see how
//! a level is beaten and then take over; the demonstration says who played.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use super::setup::SetupState;
use super::{About, Request, Screen};
use crate::app::choice::PlayChoices;
use crate::app::clock::{SPEEDS, TickClock};
use crate::app::context::Context;
use crate::app::demo_file::demo_path;
use crate::app::input::{HeldKeys, InputMode};
use crate::app::theme::THEME;
use crate::app::widgets::hud::Hud;
use crate::app::widgets::key_hints::Hint;
use crate::app::widgets::popup::Popup;
use crate::app::widgets::world_view::{PathView, WorldView, Zoom};
use crate::engine::world::TICKS_PER_SECOND as GAME_TICKS_PER_SECOND;
use crate::engine::{DeathCause, Status};
use crate::learn::demo::{self, Demo, DemoEpisode, Recorder};
use crate::learn::demonstrators::AgentKind;
use crate::learn::env::{Env, EpisodeConfig, Info};
use crate::learn::expert::Expert;

/// How an episode ended.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Ending {
    Won,
    Died(DeathCause),
    /// The player stopped it.
    Stopped,
}

impl Ending {
    /// How an episode that is over ended.
    pub fn of(info: &Info) -> Ending {
        match info.death {
            _ if info.won => Ending::Won,
            Some(cause) => Ending::Died(cause),
            None => Ending::Stopped,
        }
    }

    pub fn headline(self) -> &'static str {
        match self {
            Ending::Won => "Level complete!",
            Ending::Died(DeathCause::Enemy) => "Mario was hit",
            Ending::Died(DeathCause::Pit) => "Mario fell into a pit",
            Ending::Died(DeathCause::TimeOut) => "Time is up",
            Ending::Stopped => "Stopped",
        }
    }

    /// The headline's colour: good for a win, else an error's.
    pub fn style(self) -> ratatui::style::Style {
        if self == Ending::Won {
            THEME.good
        } else {
            THEME.error
        }
    }
}

/// An ended episode, for the summary.
#[derive(Clone, Debug)]
pub struct Summary {
    pub ending: Ending,
    pub info: Info,
    pub states: usize,
    /// Where the session's demonstration was saved, or why it was not.
    pub saved: Result<PathBuf, String>,
    /// Episodes and states in that file now: every episode on this screen goes into it.
    pub file_episodes: usize,
    pub file_states: usize,
}

pub struct PlayState {
    pub choices: PlayChoices,
    label: String,
    env: Env,
    keys: HeldKeys,
    clock: TickClock,
    paused: bool,
    recorder: Recorder,
    /// Episodes finished on this screen, oldest first; all go into one file.
    episodes: Vec<DemoEpisode>,
    demo_path: PathBuf,
    summary: Option<Summary>,
    /// The expert, kept between hand-overs (it plans afresh from a world it did not
    /// expect), and whether it has the controls.
    expert: Expert,
    expert_plays: bool,
    /// Ticks the expert played, of those recorded this session.
    expert_ticks: usize,
}

pub const HINTS: &[Hint] = &[
    ("←→ AD", "move"),
    ("↓ S", "duck"),
    ("Space Z K", "jump"),
    ("X J", "run/fire"),
    ("E", "expert"),
    ("P", "pause"),
    ("R", "restart"),
    ("+ -", "speed"),
    ("V", "scale"),
    ("?", "keys"),
    ("Q Esc", "stop"),
];

pub const SUMMARY_HINTS: &[Hint] = &[("Enter R", "play again"), ("?", "keys"), ("Q Esc", "back")];

/// The full key list, for the help screen.
pub const KEYS: &[Hint] = &[
    ("← → / A D", "walk left / right"),
    ("↓ / S", "duck (large Mario)"),
    ("Space Z K ↑ W", "jump (hold for a higher jump)"),
    ("X J", "run; throw a fireball in fire mode"),
    ("E", "hand over to the A* expert and back"),
    ("P", "pause / resume"),
    (". N", "one tick while paused"),
    ("+ / -", "faster / slower (0.25× to 2×)"),
    ("R", "restart the level"),
    ("V", "world scale: fit, 1×, 2×, 3×, 4×"),
    ("Q Esc", "stop: show the summary"),
];

/// Smallest area the screen draws in.
const ABOUT: About = About {
    name: "play",
    min_size: MIN_SIZE,
    keys: KEYS,
};

pub const MIN_SIZE: (u16, u16) = (40, 12);

/// Play the level of `choices` (remembered for the next play), or, if it does not
/// load, set it up again with the reason.
pub fn open(choices: PlayChoices) -> Request {
    Request::open(move |ctx, now| {
        ctx.choices = choices.clone();
        match PlayState::new(choices.clone(), ctx.input, &ctx.demos_dir, now) {
            Ok(play) => Box::new(play),
            Err(e) => {
                let mut setup = SetupState::new(choices);
                setup.error = Some(e);
                Box::new(setup)
            }
        }
    })
}

impl PlayState {
    /// Load the chosen level and start; the error says why a level does not load.
    /// Episodes are saved as one demonstration in `demos_dir`.
    pub fn new(
        choices: PlayChoices,
        input: InputMode,
        demos_dir: &Path,
        now: Instant,
    ) -> Result<PlayState, String> {
        let (env, _) = choices.start(&EpisodeConfig::default())?;
        let spec = env.spec().clone();
        let demo_path = demo_path(
            demos_dir,
            &choices.level.slug(),
            choices.mode,
            SystemTime::now(),
        );
        Ok(PlayState {
            label: choices.level.label(),
            clock: TickClock::new(SPEEDS[choices.speed], now),
            choices,
            env,
            keys: HeldKeys::new(input),
            paused: false,
            recorder: Recorder::new(spec),
            episodes: Vec::new(),
            demo_path,
            summary: None,
            expert: Expert::default(),
            expert_plays: false,
            expert_ticks: 0,
        })
    }

    pub fn world(&self) -> &crate::engine::World {
        self.env.world()
    }

    pub fn summary(&self) -> Option<&Summary> {
        self.summary.as_ref()
    }

    pub fn episodes(&self) -> &[DemoEpisode] {
        &self.episodes
    }

    /// Whether the expert has the controls.
    pub fn expert_plays(&self) -> bool {
        self.expert_plays
    }

    /// Whether ticks are being played.
    pub fn running(&self) -> bool {
        !self.paused && self.summary.is_none()
    }

    fn bar_hints(&self) -> &'static [Hint] {
        if self.summary.is_some() {
            SUMMARY_HINTS
        } else {
            HINTS
        }
    }

    /// How long the loop may sleep before this screen needs it again.
    fn until_tick(&self, now: Instant) -> Option<Duration> {
        self.running().then(|| self.clock.until_next(now))
    }

    /// Play the ticks that are due.
    fn play_due(&mut self, now: Instant) {
        if !self.running() {
            return;
        }
        for _ in 0..self.clock.due(now) {
            self.tick(now);
            if self.summary.is_some() {
                break;
            }
        }
    }

    /// Time stood still (help shown, terminal too small): no ticks are owed for it.
    fn hold_clock(&mut self, now: Instant) {
        self.clock.restart(now);
        self.keys.release_all();
    }

    fn tick(&mut self, now: Instant) {
        let keys = self.keys.sample(now);
        let buttons = if self.expert_plays {
            self.expert_ticks += 1;
            self.expert.act(self.env.world())
        } else {
            keys
        };
        let step = self.env.step_buttons(buttons);
        self.recorder.record(buttons, step.features);
        if step.done() {
            self.end_episode(Ending::of(&step.info));
        }
    }

    /// Close the episode in play and save the session's demonstration with it; an
    /// episode stopped before its first tick adds nothing.
    fn end_episode(&mut self, ending: Ending) {
        let fresh = Recorder::new(self.env.spec().clone());
        let episode = std::mem::replace(&mut self.recorder, fresh).finish();
        let states = episode.buttons.len();
        if states > 0 {
            self.episodes.push(episode);
        }
        let saved = if self.episodes.is_empty() {
            Err("nothing was played".into())
        } else {
            self.save()
        };
        self.summary = Some(Summary {
            ending,
            info: *self.env.info(),
            states,
            saved,
            file_episodes: self.episodes.len(),
            file_states: self.episodes.iter().map(|e| e.buttons.len()).sum(),
        });
        self.keys.release_all();
    }

    /// Write every episode of this session to its file (small: a few bytes a tick).
    fn save(&self) -> Result<PathBuf, String> {
        let demo = Demo {
            source: self.source(),
            input: match self.keys.mode() {
                InputMode::Exact => demo::InputMode::Exact,
                InputMode::Heuristic => demo::InputMode::Heuristic,
            },
            episodes: self.episodes.clone(),
        };
        demo.save(&self.demo_path)
            .map(|()| self.demo_path.clone())
            .map_err(|e| e.to_string())
    }

    /// Who played the session's recorded ticks: the person, the expert, or both.
    fn source(&self) -> String {
        let expert = AgentKind::Expert.name();
        let states: usize = self.episodes.iter().map(|e| e.buttons.len()).sum();
        match self.expert_ticks {
            0 => "human".into(),
            n if n == states => expert.into(),
            n => format!("human and {expert} ({expert} played {n} of {states} ticks)"),
        }
    }

    /// The player leaves the app: the episode in play ends here.
    pub fn stop(&mut self) {
        if self.summary.is_none() {
            self.end_episode(Ending::Stopped);
        }
    }

    fn restart(&mut self, now: Instant) {
        self.env
            .reset_to(self.env.spec().clone())
            .expect("the level loaded when the screen opened");
        self.recorder = Recorder::new(self.env.spec().clone());
        self.summary = None;
        self.paused = false;
        self.hold_clock(now);
    }

    fn change_speed(&mut self, faster: bool, now: Instant) {
        let s = self.choices.speed;
        self.choices.speed = if faster {
            (s + 1).min(SPEEDS.len() - 1)
        } else {
            s.saturating_sub(1)
        };
        self.clock.set_speed(SPEEDS[self.choices.speed], now);
    }

    fn on_play_key(&mut self, key: KeyEvent, now: Instant) -> Request {
        if self.summary.is_some() {
            if key.kind != KeyEventKind::Press {
                return Request::None;
            }
            return match key.code {
                KeyCode::Enter | KeyCode::Char('r') => {
                    self.restart(now);
                    Request::None
                }
                KeyCode::Char('q') | KeyCode::Esc => Request::Back,
                _ => Request::None,
            };
        }
        if self.keys.key(key.code, key.kind, now) || key.kind != KeyEventKind::Press {
            return Request::None;
        }
        match key.code {
            KeyCode::Char('p') => {
                self.paused = !self.paused;
                self.hold_clock(now);
            }
            KeyCode::Char('e') => {
                self.expert_plays = !self.expert_plays;
                self.keys.release_all();
            }
            KeyCode::Char('.') | KeyCode::Char('n') if self.paused => {
                self.tick(now);
            }
            KeyCode::Char('r') => {
                self.end_episode(Ending::Stopped);
                self.restart(now);
            }
            KeyCode::Char('+') | KeyCode::Char('=') => self.change_speed(true, now),
            KeyCode::Char('-') | KeyCode::Char('_') => self.change_speed(false, now),
            KeyCode::Char('q') | KeyCode::Esc => self.end_episode(Ending::Stopped),
            _ => {}
        }
        Request::None
    }
}

impl Screen for PlayState {
    fn about(&self) -> &'static About {
        &ABOUT
    }

    fn hints(&self, _: &Context) -> &'static [Hint] {
        self.bar_hints()
    }

    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        self.render(ctx.zoom, area, buf);
    }

    fn on_key(&mut self, key: KeyEvent, ctx: &mut Context, now: Instant) -> Request {
        if ctx.zoom_key(&key) {
            return Request::None;
        }
        self.on_play_key(key, now)
    }

    fn advance(&mut self, _: &mut Context, now: Instant, visible: bool) {
        if visible {
            self.play_due(now);
        } else {
            self.hold_clock(now);
        }
    }

    fn timeout(&self, now: Instant) -> Option<Duration> {
        self.until_tick(now)
    }

    /// Releases and repeats drive the held-key tracker.
    fn takes_releases(&self) -> bool {
        true
    }

    fn holds_game(&self) -> bool {
        true
    }

    fn leave(&mut self, ctx: &mut Context) {
        self.stop();
        ctx.choices = self.choices.clone();
    }
}

impl PlayState {
    fn render(&self, zoom: Zoom, area: Rect, buf: &mut Buffer) {
        let [hud, world] = area.layout(&Layout::vertical([
            Constraint::Length(2),
            Constraint::Fill(1),
        ]));
        let w = self.env.world();
        let m = w.mario();
        Hud {
            level: &self.label,
            reward: self.env.info().total_reward,
            coins: self.env.info().coins,
            time_left: w.time_left().map(|t| t.div_ceil(GAME_TICKS_PER_SECOND)),
            mode: m.mode(),
            x: m.x,
            recorded: self
                .summary
                .as_ref()
                .map_or(self.env.info().ticks as usize, |s| s.states),
            input: self.keys.mode(),
            speed: SPEEDS[self.choices.speed],
            zoom,
            paused: self.paused,
            expert: self.expert_plays,
        }
        .render(hud, buf);
        WorldView { world: w, zoom }.render(world, buf);
        if self.expert_plays && self.summary.is_none() {
            let path = self.expert.planned_path();
            PathView {
                world: w,
                zoom,
                path: &path,
            }
            .render(world, buf);
        }
        if let Some(summary) = &self.summary {
            render_summary(summary, w.status(), world, buf);
        }
    }
}

fn render_summary(s: &Summary, status: Status, area: Rect, buf: &mut Buffer) {
    let seconds = s.info.ticks as f64 / crate::app::clock::TICKS_PER_SECOND;
    let headline_style = if status == Status::Won {
        THEME.good
    } else {
        THEME.error
    };
    let row = |k: &str, v: String| {
        Line::from(vec![
            Span::styled(format!("{k:>16} "), THEME.dim),
            Span::styled(v, THEME.text),
        ])
    };
    let mut lines = vec![
        Line::styled(s.ending.headline(), headline_style).centered(),
        Line::default(),
        row("reward", format!("{}", s.info.total_reward)),
        row("distance", format!("{:.0} px", s.info.distance)),
        row("coins", s.info.coins.to_string()),
        row("kills", s.info.kills.to_string()),
        row("time", format!("{} ticks ({seconds:.1} s)", s.info.ticks)),
        row("states recorded", s.states.to_string()),
        Line::default(),
    ];
    match &s.saved {
        Ok(path) => {
            // Left-aligned, so that the path's length moves nothing else.
            let folder = path
                .parent()
                .map_or_else(String::new, |p| p.display().to_string());
            let name = path
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
            lines.push(Line::styled(
                match s.file_episodes {
                    1 => "  demonstration saved to".to_string(),
                    n => format!(
                        "  added as episode {n} ({} states in all) to",
                        s.file_states
                    ),
                },
                THEME.dim,
            ));
            lines.push(Line::styled(format!("  {folder}/"), THEME.good));
            lines.push(Line::styled(format!("  {name}"), THEME.good));
        }
        Err(e) => lines.push(Line::styled(format!("  not saved: {e}"), THEME.error)),
    }
    Popup {
        title: " summary ".into(),
        lines,
        width: 64,
    }
    .render(area, buf);
}
