//! The Watch screen: the built-in A* expert and the saved agents of `saves/agents/`, and
//! one of them playing a level, or two side by side on the same level (B marks the one
//! to watch beside the next chosen); the viewer itself is `watch_view.rs`.
//!
//! Agents are read on a background thread, for the list and again to watch one (a
//! full-state table runs to megabytes).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, List, ListItem, ListState, Paragraph, StatefulWidget, Widget, Wrap};

use super::setup::SetupState;
pub use super::watch_view::Viewer;
use super::{About, Request, Screen};
use crate::app::agent_files::{AgentFiles, date};
use crate::app::choice::PlayChoices;
use crate::app::context::Context;
use crate::app::theme::THEME;
use crate::app::widgets::key_hints::Hint;
use crate::app::widgets::text::ellipsize;

/// The speeds offered, slowest first.
pub const SPEEDS: [f64; 5] = [0.25, 0.5, 1.0, 2.0, 4.0];

pub const LIST_HINTS: &[Hint] = &[
    ("↑↓", "choose"),
    ("Enter", "watch"),
    ("B", "beside"),
    ("R", "reload"),
    ("?", "keys"),
    ("Esc", "back"),
];

/// Tab's first, which two players watched go without.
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
    ("B", "mark one to watch beside the next (list)"),
    ("R", "read the folder (list) / restart (watching)"),
    ("P Space", "pause / resume (both, when two are watched)"),
    ("→ .", "one tick on (pauses)"),
    ("← ,", "one tick back (pauses)"),
    ("Home", "back as far as kept (20 s)"),
    ("+ / -", "faster / slower (0.25× to 4×)"),
    ("L", "watch it on another level"),
    ("V", "world scale: fit, 1×, 2×, 3×, 4×"),
    ("Tab", "small terminal: the world or what it sees"),
    ("Esc Q", "back to the list, then the menu"),
];

const ABOUT: About = About {
    name: "watch",
    min_size: MIN_SIZE,
    keys: KEYS,
};

pub const MIN_SIZE: (u16, u16) = (60, 16);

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

/// Watch `agent` play the level of `choices` (remembered for the next agent watched),
/// and `beside` it, if given, the same level.
pub fn open(agent: Watched, beside: Option<Watched>, choices: PlayChoices) -> Request {
    Request::open(move |ctx, now| {
        ctx.watch_choices = choices.clone();
        Box::new(WatchState::watching(
            &ctx.agents_dir,
            agent,
            beside,
            choices,
            now,
        ))
    })
}

/// Choose a level for `agent` (and `beside`), starting from the last one watched.
pub(super) fn choose_level(agent: Watched, beside: Option<Watched>) -> Request {
    Request::open(move |ctx, _| {
        Box::new(SetupState::for_watch(
            ctx.watch_choices.clone(),
            agent,
            beside,
        ))
    })
}

pub struct WatchState {
    agents: AgentFiles,
    cursor: usize,
    agents_dir: PathBuf,
    /// Marked (B) to be watched beside the next one chosen.
    pub beside: Option<Watched>,
    pub viewer: Option<Viewer>,
}

impl WatchState {
    /// The list of `agents_dir`'s agents.
    pub fn new(agents_dir: &Path) -> WatchState {
        WatchState {
            agents: AgentFiles::scan(agents_dir),
            cursor: 0,
            agents_dir: agents_dir.to_path_buf(),
            beside: None,
            viewer: None,
        }
    }

    /// Watch `agent` (and `beside`) play the level of `choices`.
    pub fn watching(
        agents_dir: &Path,
        agent: Watched,
        beside: Option<Watched>,
        choices: PlayChoices,
        now: Instant,
    ) -> WatchState {
        let mut s = WatchState::new(agents_dir);
        s.beside = beside.clone();
        s.viewer = Some(Viewer::new(agent, beside, choices, now));
        s
    }

    fn bar_hints(&self) -> &'static [Hint] {
        match &self.viewer {
            // Two players have no panel to bring in: all but Tab's.
            Some(v) if v.beside().is_some() => &VIEW_HINTS[1..],
            Some(_) => VIEW_HINTS,
            None => LIST_HINTS,
        }
    }

    /// The entry under the cursor, if it can be watched.
    fn under_cursor(&self) -> Option<Watched> {
        match self.cursor.checked_sub(1) {
            None => Some(Watched::Expert),
            Some(i) => self
                .agents
                .files
                .get(i)
                .filter(|f| matches!(f.summary, Some(Ok(_))))
                .map(|f| Watched::Saved(f.path.clone())),
        }
    }

    /// Whether files are still being read.
    fn reading(&self) -> bool {
        self.agents.busy() || self.viewer.as_ref().is_some_and(Viewer::loading)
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
            v.hold_clock(now);
        }
    }

    /// How long the loop may sleep before this screen needs it again.
    fn until_tick(&self, now: Instant) -> Option<Duration> {
        self.viewer
            .as_ref()
            .filter(|v| v.running())
            .map(|v| v.until_next(now))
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
            KeyCode::Enter => {
                if let Some(agent) = self.under_cursor() {
                    let beside = self.beside.clone().filter(|b| *b != agent);
                    return choose_level(agent, beside);
                }
            }
            KeyCode::Char('b') => {
                let marked = self.under_cursor();
                self.beside = if self.beside == marked { None } else { marked };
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
        // The space's column is as wide as `identity` when one is listed; the name takes
        // what the numbers leave, 16 to 32 columns.
        let kw = (self.agents.files.iter())
            .filter_map(|f| f.summary.as_ref()?.as_ref().ok())
            .map(|s| s.space.len())
            .fold(5, usize::max);
        let w = (inner.width as usize).saturating_sub(53 + kw).clamp(16, 32);
        Line::styled(
            format!(
                "  {:<w$} {:>kw$} {:>9} {:>13} {:>6}   {}",
                "file", "k", "episodes", "mean reward", "wins", "saved (UTC)"
            ),
            THEME.dim,
        )
        .render(header, buf);
        // The one marked to watch beside the next, in the colour of its note below.
        let style_of = |watched: Watched| {
            if self.beside.as_ref() == Some(&watched) {
                THEME.good
            } else {
                THEME.text
            }
        };
        let expert = ListItem::new(Line::from(vec![
            Span::styled(
                format!("{:<w$} ", ellipsize(EXPERT_NAME, w)),
                style_of(Watched::Expert),
            ),
            Span::styled("plans with A* over copies of the world", THEME.dim),
        ]));
        let files = self.agents.files.iter().map(|f| {
            let name = ellipsize(&f.name(), w);
            let when = f.modified.map_or_else(String::new, date);
            let style = style_of(Watched::Saved(f.path.clone()));
            let line = match &f.summary {
                None => Line::from(vec![
                    Span::styled(format!("{name:<w$} "), style),
                    Span::styled("reading…", THEME.dim),
                ]),
                Some(Ok(s)) => Line::styled(
                    format!(
                        "{name:<w$} {:>kw$} {:>9} {:>13.1} {:>6}   {when}",
                        s.space, s.episodes, s.mean_reward, s.wins
                    ),
                    style,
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
        } else if let Some(beside) = &self.beside {
            Paragraph::new(vec![
                Line::styled(format!(" beside: {}", beside.name()), THEME.good),
                Line::styled(
                    " Enter on another watches the two on one level; B on it again unmarks it",
                    THEME.dim,
                ),
            ])
            .wrap(Wrap { trim: false })
            .render(detail, buf);
        }
    }
}
