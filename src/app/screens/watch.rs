//! The Watch screen: the built-in A* expert and the saved agents of `saves/agents/`, and
//! one of them playing a level (an agent greedily, beside what it sees; the expert with
//! the path it plans drawn over the world) — at an adjustable speed, paused, stepped a tick
//! at a time or rewound — with a summary when the episode ends.
//!
//! Agents are read on a background thread, for the list and again to watch one (a
//! full-state table runs to megabytes).

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, List, ListItem, ListState, Paragraph, StatefulWidget, Widget, Wrap};

use super::play::Ending;
use super::setup::SetupState;
use super::{About, Request, Screen};
use crate::app::agent_files::{AgentFiles, date};
use crate::app::background::Background;
use crate::app::choice::PlayChoices;
use crate::app::clock::TickClock;
use crate::app::context::Context;
use crate::app::greedy_run::{Choice, GreedyRun, Moment, Player};
use crate::app::theme::THEME;
use crate::app::widgets::agent_view::{self, AgentView};
use crate::app::widgets::expert_view::ExpertView;
use crate::app::widgets::hud::{episode_spans, fitted_line, pair};
use crate::app::widgets::key_hints::Hint;
use crate::app::widgets::popup::Popup;
use crate::app::widgets::text::ellipsize;
use crate::app::widgets::world_view::{PathView, WorldView, Zoom};
use crate::engine::world::TICKS_PER_SECOND as GAME_TICKS_PER_SECOND;
use crate::learn::agent::Agent;
use crate::learn::env::EpisodeConfig;

/// The speeds offered, slowest first.
pub const SPEEDS: [f64; 5] = [0.25, 0.5, 1.0, 2.0, 4.0];
const NORMAL_SPEED: usize = 2;

pub const LIST_HINTS: &[Hint] = &[
    ("↑↓", "choose"),
    ("Enter", "choose a level and watch"),
    ("R", "reload"),
    ("?", "keys"),
    ("Esc", "back"),
];

pub const VIEW_HINTS: &[Hint] = &[
    ("Tab", "panel"),
    ("P", "pause"),
    ("← →", "tick"),
    ("Home", "rewind"),
    ("+ -", "speed"),
    ("R", "restart"),
    ("L", "level"),
    ("V", "scale"),
    ("?", "keys"),
    ("Esc", "agents"),
];

pub const KEYS: &[Hint] = &[
    ("↑ ↓ / K J", "choose the expert or an agent (list)"),
    ("Enter", "choose a level for it, then watch"),
    ("R", "read the folder again (list) / restart (watching)"),
    ("P Space", "pause / resume"),
    ("→ .", "one tick on (pauses)"),
    ("← ,", "one tick back (pauses)"),
    ("Home", "back as far as kept (20 s)"),
    ("+ / -", "faster / slower (0.25× to 4×)"),
    ("L", "watch it on another level"),
    ("V", "world scale: fit, 1×, 2×, 3×, 4×"),
    (
        "Tab",
        "in a small terminal: the world, or what the player sees",
    ),
    ("Esc Q", "back to the list, then the menu"),
];

const ABOUT: About = About {
    name: "watch",
    min_size: MIN_SIZE,
    keys: KEYS,
};

pub const MIN_SIZE: (u16, u16) = (60, 16);
/// Smallest area with the world and the panel side by side (the HUD above them).
const WIDE_SIZE: (u16, u16) = (agent_view::WIDTH + 36, agent_view::HEIGHT + 2);

/// The list's first entry.
pub const EXPERT_NAME: &str = "A* expert (built-in)";

/// Who is watched: the built-in expert, or an agent saved in a file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Watched {
    Expert,
    Saved(PathBuf),
}

impl Watched {
    /// The expert's name, or the agent's file name.
    pub fn name(&self) -> String {
        match self {
            Watched::Expert => EXPERT_NAME.into(),
            Watched::Saved(path) => path
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned()),
        }
    }
}

/// Open the list of saved agents.
pub fn open_list() -> Request {
    Request::open(|ctx, _| Box::new(WatchState::new(&ctx.agents_dir)))
}

/// Watch `agent` play the level of `choices` (remembered for the next agent watched).
pub fn open(agent: Watched, choices: PlayChoices) -> Request {
    Request::open(move |ctx, now| {
        ctx.watch_choices = choices.clone();
        Box::new(WatchState::watching(&ctx.agents_dir, agent, choices, now))
    })
}

/// Choose a level for `agent`, starting from the last one watched.
fn choose_level(agent: Watched) -> Request {
    Request::open(move |ctx, _| Box::new(SetupState::for_watch(ctx.watch_choices.clone(), agent)))
}

/// Where watching an agent stands.
enum Watching {
    Loading(Background<Result<Box<Ready>, String>>),
    Failed(String),
    Ready(Box<Ready>),
}

/// A player playing, and where its episode started (for a restart).
struct Ready {
    run: GreedyRun,
    start: Moment,
}

/// One player on one level.
pub struct Viewer {
    pub agent: Watched,
    pub choices: PlayChoices,
    watching: Watching,
    clock: TickClock,
    speed: usize,
    paused: bool,
    /// Tab pressed: the panel hidden, or in a narrow terminal shown in the world's place.
    swapped: bool,
}

pub struct WatchState {
    agents: AgentFiles,
    cursor: usize,
    agents_dir: PathBuf,
    pub viewer: Option<Viewer>,
}

impl WatchState {
    /// The list of `agents_dir`'s agents.
    pub fn new(agents_dir: &Path) -> WatchState {
        WatchState {
            agents: AgentFiles::scan(agents_dir),
            cursor: 0,
            agents_dir: agents_dir.to_path_buf(),
            viewer: None,
        }
    }

    /// Watch `agent` play the level of `choices`.
    pub fn watching(
        agents_dir: &Path,
        agent: Watched,
        choices: PlayChoices,
        now: Instant,
    ) -> WatchState {
        let mut s = WatchState::new(agents_dir);
        s.viewer = Some(Viewer::new(agent, choices, now));
        s
    }

    fn bar_hints(&self) -> &'static [Hint] {
        if self.viewer.is_some() {
            VIEW_HINTS
        } else {
            LIST_HINTS
        }
    }

    /// Whether files are still being read.
    fn reading(&self) -> bool {
        self.agents.busy()
            || self
                .viewer
                .as_ref()
                .is_some_and(|v| matches!(v.watching, Watching::Loading(_)))
    }

    /// Take what the background has read, and play the ticks that are due.
    fn take_and_play(&mut self, now: Instant) {
        self.agents.update();
        self.cursor = self.cursor.min(self.agents.files.len());
        if let Some(v) = &mut self.viewer {
            v.advance(now);
        }
    }

    /// Time stood still (help shown, terminal too small): no ticks are owed for it.
    fn hold_clock(&mut self, now: Instant) {
        if let Some(v) = &mut self.viewer {
            v.clock.restart(now);
        }
    }

    /// How long the loop may sleep before this screen needs it again.
    fn until_tick(&self, now: Instant) -> Option<Duration> {
        self.viewer
            .as_ref()
            .filter(|v| v.running())
            .map(|v| v.clock.until_next(now))
    }

    fn on_watch_key(&mut self, key: KeyEvent, now: Instant) -> Request {
        if let Some(v) = &mut self.viewer {
            return match v.on_key(key, now) {
                Some(action) => action,
                None => {
                    self.viewer = None;
                    Request::None
                }
            };
        }
        // The expert, then the files.
        let n = self.agents.files.len() + 1;
        match key.code {
            KeyCode::Up | KeyCode::Char('k') => self.cursor = (self.cursor + n - 1) % n,
            KeyCode::Down | KeyCode::Char('j') => self.cursor = (self.cursor + 1) % n,
            KeyCode::Char('r') => self.agents = AgentFiles::scan(&self.agents_dir),
            KeyCode::Enter if self.cursor == 0 => return choose_level(Watched::Expert),
            KeyCode::Enter => {
                if let Some(f) = self.agents.files.get(self.cursor - 1)
                    && matches!(f.summary, Some(Ok(_)))
                {
                    return choose_level(Watched::Saved(f.path.clone()));
                }
            }
            KeyCode::Esc | KeyCode::Char('q') => return Request::Back,
            _ => {}
        }
        Request::None
    }
}

impl Screen for WatchState {
    fn about(&self) -> &'static About {
        &ABOUT
    }

    fn hints(&self, _: &Context) -> &'static [Hint] {
        self.bar_hints()
    }

    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        match &self.viewer {
            Some(v) => v.render(ctx.zoom, area, buf),
            None => self.render_list(area, buf),
        }
    }

    fn on_key(&mut self, key: KeyEvent, ctx: &mut Context, now: Instant) -> Request {
        if self.viewer.is_some() && ctx.zoom_key(&key) {
            return Request::None;
        }
        self.on_watch_key(key, now)
    }

    fn advance(&mut self, _: &mut Context, now: Instant, visible: bool) {
        if visible {
            self.take_and_play(now);
        } else {
            self.hold_clock(now);
        }
    }

    fn timeout(&self, now: Instant) -> Option<Duration> {
        self.until_tick(now)
    }

    fn busy(&self) -> bool {
        self.reading()
    }

    fn holds_game(&self) -> bool {
        true
    }
}

impl Viewer {
    fn new(agent: Watched, choices: PlayChoices, now: Instant) -> Viewer {
        let (watched, level) = (agent.clone(), choices.clone());
        let load = Background::once(move || {
            // The expert plays the episodes Play does.
            let run = match watched {
                Watched::Saved(path) => {
                    let agent = Agent::load(&path).map_err(|e| e.to_string())?;
                    let (env, features) = level.start(&agent.episode)?;
                    GreedyRun::new(Player::Agent(Arc::new(agent)), env, features)
                }
                Watched::Expert => {
                    let (env, features) = level.start(&EpisodeConfig::default())?;
                    GreedyRun::new(Player::Expert(Box::default()), env, features)
                }
            };
            Ok(Box::new(Ready {
                start: run.now().clone(),
                run,
            }))
        });
        Viewer {
            agent,
            choices,
            watching: Watching::Loading(load),
            clock: TickClock::new(SPEEDS[NORMAL_SPEED], now),
            speed: NORMAL_SPEED,
            paused: false,
            swapped: false,
        }
    }

    /// The agent playing, once it is loaded.
    pub fn run(&self) -> Option<&GreedyRun> {
        match &self.watching {
            Watching::Ready(r) => Some(&r.run),
            _ => None,
        }
    }

    fn running(&self) -> bool {
        !self.paused && self.run().is_some_and(|r| r.now().ended.is_none())
    }

    fn advance(&mut self, now: Instant) {
        if let Watching::Loading(task) = &self.watching {
            let loaded = task.arrived().next();
            match loaded {
                Some(Ok(ready)) => {
                    self.watching = Watching::Ready(ready);
                    self.clock.restart(now);
                }
                Some(Err(e)) => self.watching = Watching::Failed(e),
                None => {}
            }
            return;
        }
        if !self.running() {
            return;
        }
        let Watching::Ready(r) = &mut self.watching else {
            return;
        };
        for _ in 0..self.clock.due(now) {
            if !r.run.forward() {
                break;
            }
        }
    }

    /// The viewer's keys; `None` to close it.
    fn on_key(&mut self, key: KeyEvent, now: Instant) -> Option<Request> {
        match key.code {
            KeyCode::Esc | KeyCode::Char('q') => return None,
            KeyCode::Char('l') => return Some(choose_level(self.agent.clone())),
            KeyCode::Tab => self.swapped = !self.swapped,
            KeyCode::Char('+') | KeyCode::Char('=') => {
                self.speed = (self.speed + 1).min(SPEEDS.len() - 1);
                self.clock.set_speed(SPEEDS[self.speed], now);
            }
            KeyCode::Char('-') | KeyCode::Char('_') => {
                self.speed = self.speed.saturating_sub(1);
                self.clock.set_speed(SPEEDS[self.speed], now);
            }
            _ => {}
        }
        let Watching::Ready(r) = &mut self.watching else {
            return Some(Request::None);
        };
        match key.code {
            KeyCode::Char('p') | KeyCode::Char(' ') => {
                self.paused = !self.paused;
                self.clock.restart(now);
            }
            KeyCode::Right | KeyCode::Char('.') => {
                self.paused = true;
                r.run.forward();
            }
            KeyCode::Left | KeyCode::Char(',') => {
                self.paused = true;
                r.run.back();
            }
            KeyCode::Home => {
                self.paused = true;
                r.run.rewind_all();
            }
            KeyCode::Char('r') | KeyCode::Enter => {
                r.run.restart(&r.start);
                self.paused = false;
                self.clock.restart(now);
            }
            _ => {}
        }
        Some(Request::None)
    }
}

impl WatchState {
    fn render_list(&self, area: Rect, buf: &mut Buffer) {
        let block = Block::bordered()
            .border_style(THEME.border)
            .title(Span::styled(
                format!(
                    " The expert, and saved agents in {}/ ",
                    self.agents_dir.display()
                ),
                THEME.title,
            ));
        let inner = block.inner(area);
        block.render(area, buf);
        let [header, list_area, detail] = inner.layout(&Layout::vertical([
            Constraint::Length(1),
            Constraint::Fill(1),
            Constraint::Length(3),
        ]));
        // The name takes what the numbers leave, 16 to 32 columns.
        let w = (inner.width as usize).saturating_sub(58).clamp(16, 32);
        Line::styled(
            format!(
                "  {:<w$} {:>5} {:>9} {:>13} {:>6}   {}",
                "file", "k", "episodes", "mean reward", "wins", "saved (UTC)"
            ),
            THEME.dim,
        )
        .render(header, buf);
        let expert = ListItem::new(Line::from(vec![
            Span::styled(format!("{:<w$} ", ellipsize(EXPERT_NAME, w)), THEME.text),
            Span::styled("plans with A* over copies of the world", THEME.dim),
        ]));
        let files = self.agents.files.iter().map(|f| {
            let name = ellipsize(&f.name(), w);
            let when = f.modified.map_or_else(String::new, date);
            let line = match &f.summary {
                None => Line::from(vec![
                    Span::styled(format!("{name:<w$} "), THEME.text),
                    Span::styled("reading…", THEME.dim),
                ]),
                Some(Ok(s)) => Line::styled(
                    format!(
                        "{name:<w$} {:>5} {:>9} {:>13.1} {:>6}   {when}",
                        s.space, s.episodes, s.mean_reward, s.wins
                    ),
                    THEME.text,
                ),
                // In full below the list while it is the one selected.
                Some(Err(_)) => Line::from(vec![
                    Span::styled(format!("{name:<w$} "), THEME.text),
                    Span::styled("does not load", THEME.error),
                ]),
            };
            ListItem::new(line)
        });
        let items: Vec<ListItem> = std::iter::once(expert).chain(files).collect();
        let shown = items.len() as u16;
        let mut state = ListState::default().with_selected(Some(self.cursor));
        StatefulWidget::render(
            List::new(items)
                .highlight_style(THEME.selected)
                .highlight_symbol("▶ "),
            list_area,
            buf,
            &mut state,
        );
        let [_, note] = list_area.layout(&Layout::vertical([
            Constraint::Length(shown + 1),
            Constraint::Fill(1),
        ]));
        if !self.agents.listed {
            Line::styled("  reading the folder…", THEME.dim).render(note, buf);
        } else if self.agents.files.is_empty() {
            Paragraph::new(vec![
                Line::styled("  No saved agents yet.", THEME.text),
                Line::styled(
                    "  Train some on the Train screen; they are saved here when training ends.",
                    THEME.dim,
                ),
            ])
            .render(note, buf);
        }
        let selected = self
            .cursor
            .checked_sub(1)
            .and_then(|i| self.agents.files.get(i));
        if let Some(Some(Err(e))) = selected.map(|f| &f.summary) {
            Paragraph::new(e.as_str())
                .style(THEME.error)
                .wrap(Wrap { trim: false })
                .render(detail, buf);
        }
    }
}

impl Viewer {
    fn render(&self, zoom: Zoom, area: Rect, buf: &mut Buffer) {
        let name = self.agent.name();
        let ready = match &self.watching {
            Watching::Ready(r) => r,
            Watching::Loading(_) => {
                Line::styled(format!(" loading {name}…"), THEME.dim).render(area, buf);
                return;
            }
            Watching::Failed(e) => {
                Paragraph::new(vec![
                    Line::styled(format!(" {name} cannot be watched:"), THEME.error),
                    Line::default(),
                    Line::styled(format!(" {e}"), THEME.error),
                ])
                .wrap(Wrap { trim: false })
                .render(area, buf);
                return;
            }
        };
        let run = &ready.run;
        let m = run.now();
        let [hud, body] = area.layout(&Layout::vertical([
            Constraint::Length(2),
            Constraint::Fill(1),
        ]));
        // Too small for the world and the panel side by side: they take turns (Tab).
        let narrow = area.width < WIDE_SIZE.0 || area.height < WIDE_SIZE.1;
        let (world_area, panel) = if !narrow && !self.swapped {
            let [world_area, panel] = body.layout(&Layout::horizontal([
                Constraint::Fill(1),
                Constraint::Length(agent_view::WIDTH),
            ]));
            (world_area, Some(panel))
        } else if narrow && self.swapped {
            (Rect::default(), Some(body))
        } else {
            (body, None)
        };
        self.render_hud(&name, run, zoom, hud, buf);
        let world = m.env.world();
        WorldView { world, zoom }.render(world_area, buf);
        match (&m.choice, run.player()) {
            (Choice::Agent { thought, action }, Player::Agent(agent)) => {
                if let Some(panel) = panel {
                    AgentView {
                        space: &agent.space,
                        features: &m.features,
                        thought,
                        action: *action,
                    }
                    .render(panel, buf)
                }
            }
            (
                Choice::Expert {
                    buttons,
                    path,
                    simulated,
                },
                _,
            ) => {
                PathView { world, zoom, path }.render(world_area, buf);
                if let Some(panel) = panel {
                    ExpertView {
                        buttons: *buttons,
                        path,
                        simulated: *simulated,
                        x: world.mario().x,
                    }
                    .render(panel, buf);
                }
            }
            (Choice::Agent { .. }, Player::Expert(_)) => {}
        }
        if let Some(info) = &m.ended {
            let ticks = info.ticks.max(1);
            let row = |k: &str, v: String| {
                Line::from(vec![
                    Span::styled(format!("{k:>18} "), THEME.dim),
                    Span::styled(v, THEME.text),
                ])
            };
            let ending = Ending::of(info);
            let style = if ending == Ending::Won {
                THEME.good
            } else {
                THEME.error
            };
            let mut lines = vec![
                Line::styled(ending.headline(), style).centered(),
                Line::default(),
                row("reward", format!("{}", info.total_reward)),
                row("distance", format!("{:.0} px", info.distance)),
                row("kills", info.kills.to_string()),
                row("coins", info.coins.to_string()),
                row("time", format!("{} ticks", info.ticks)),
            ];
            // The expert was never trained.
            if let Player::Agent(_) = run.player() {
                lines.push(row(
                    "seen in training",
                    format!(
                        "{:.0}% of its {} states",
                        100.0 * f64::from(m.visited_ticks) / f64::from(ticks + 1),
                        ticks + 1
                    ),
                ));
            }
            lines.extend([
                Line::default(),
                Line::styled(
                    "  R again · L another level · ← rewind · Esc agents",
                    THEME.dim,
                ),
            ]);
            Popup {
                title: " episode summary ".into(),
                lines,
                width: 56,
            }
            .render(
                if world_area.is_empty() {
                    body
                } else {
                    world_area
                },
                buf,
            );
        }
    }

    fn render_hud(&self, name: &str, run: &GreedyRun, zoom: Zoom, area: Rect, buf: &mut Buffer) {
        let [first, second] = area.layout(&Layout::vertical([1, 1]));
        let m = run.now();
        let (world, info) = (m.env.world(), m.env.info());
        let mut spans = episode_spans(
            info.total_reward,
            info.coins,
            world.time_left().map(|t| t.div_ceil(GAME_TICKS_PER_SECOND)),
            world.mario().mode(),
            world.mario().x,
        );
        if self.paused {
            spans.push(Span::styled(" PAUSED ", THEME.paused));
        }
        fitted_line(
            spans,
            vec![
                pair("speed", format!("{}×", SPEEDS[self.speed])),
                pair("scale", zoom.label()),
                pair("tick", info.ticks.to_string()),
                pair("rewind", run.behind().to_string()),
            ],
            first.width,
        )
        .render(first, buf);
        let about = match run.player() {
            Player::Agent(agent) => {
                format!("(k {}, {} episodes)", agent.space.label(), agent.episodes())
            }
            Player::Expert(_) => "(plans every tick; the dots are its path)".into(),
        };
        let level = format!(
            "{}, {}",
            self.choices.level.label(),
            self.choices.mode.name()
        );
        let name_room = (second.width as usize / 2).max(12);
        let line = fitted_line(
            vec![Span::styled(
                format!(" {}", ellipsize(name, name_room)),
                THEME.title,
            )],
            vec![vec![Span::styled(format!(" {about}"), THEME.dim)]],
            second.width,
        );
        // The level takes what is left, cut with an ellipsis if need be.
        let room = (second.width as usize).saturating_sub(line.width() + 9);
        let mut spans = line.spans;
        if room >= 12 {
            spans.extend(pair("  level", ellipsize(&level, room)));
        }
        Line::from(spans).render(second, buf);
    }
}
