//! The menu: where every screen is reached from.

use std::time::Instant;

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

use super::{About, Request, Screen, levels, pca, setup, train, watch};
use crate::app::context::Context;
use crate::app::theme::THEME;
use crate::app::widgets::key_hints::Hint;
use crate::app::widgets::popup::Popup;

/// The menu's entries, in order.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Entry {
    Play,
    Pca,
    Train,
    Watch,
    Levels,
    Quit,
}

impl Entry {
    pub const ALL: [Entry; 6] = [
        Entry::Play,
        Entry::Pca,
        Entry::Train,
        Entry::Watch,
        Entry::Levels,
        Entry::Quit,
    ];

    fn name(self) -> &'static str {
        match self {
            Entry::Play => "Play",
            Entry::Pca => "PCA",
            Entry::Train => "Train",
            Entry::Watch => "Watch",
            Entry::Levels => "Levels",
            Entry::Quit => "Quit",
        }
    }

    fn about(self) -> &'static str {
        match self {
            Entry::Play => "play a level and record a demonstration",
            Entry::Pca => "fit PCA on demonstrations: variance, loadings, k",
            Entry::Train => "train Q(λ) agents at several k, with live curves",
            Entry::Watch => "watch a saved agent play, seeing what it sees",
            Entry::Levels => "browse the level files and generated presets",
            Entry::Quit => "leave mario-pca",
        }
    }
}

#[derive(Clone, Debug, Default)]
pub struct MenuState {
    pub selected: usize,
    /// Quitting was asked for while training runs: the menu asks first.
    pub asking: bool,
}

pub const HINTS: &[Hint] = &[
    ("↑↓", "choose"),
    ("Enter", "open"),
    ("?", "keys"),
    ("Q Esc", "quit"),
];

/// While the menu asks whether to quit with training under way.
pub const ASK_HINTS: &[Hint] = &[
    ("Y Enter", "quit, saving the agents as they stand"),
    ("?", "keys"),
    ("N Esc", "stay"),
];

pub const KEYS: &[Hint] = &[
    ("↑ ↓ / K J", "choose an entry"),
    ("Enter", "open it"),
    ("P C T W L", "open Play, PCA, Train, Watch, Levels"),
    ("Q Esc", "quit (asks first while training runs)"),
];

const ABOUT: About = About {
    name: "menu",
    min_size: MIN_SIZE,
    keys: KEYS,
};

pub const MIN_SIZE: (u16, u16) = (56, 20);

impl MenuState {
    pub fn new() -> MenuState {
        MenuState {
            selected: 0,
            asking: false,
        }
    }

    /// Quit, or with training under way, ask first.
    fn quit(&mut self, ctx: &Context) -> Request {
        if ctx.training.active() {
            self.asking = true;
            Request::None
        } else {
            Request::Quit
        }
    }

    fn on_menu_key(&mut self, key: KeyEvent, ctx: &Context) -> Request {
        if self.asking {
            self.asking = false;
            return match key.code {
                KeyCode::Char('y') | KeyCode::Enter => Request::Quit,
                _ => Request::None,
            };
        }
        let n = Entry::ALL.len();
        match key.code {
            KeyCode::Up | KeyCode::Char('k') => self.selected = (self.selected + n - 1) % n,
            KeyCode::Down | KeyCode::Char('j') => self.selected = (self.selected + 1) % n,
            KeyCode::Enter if Entry::ALL[self.selected] == Entry::Quit => return self.quit(ctx),
            KeyCode::Enter => return open(Entry::ALL[self.selected], ctx),
            KeyCode::Char('p') => return open(Entry::Play, ctx),
            KeyCode::Char('c') => return open(Entry::Pca, ctx),
            KeyCode::Char('t') => return open(Entry::Train, ctx),
            KeyCode::Char('w') => return open(Entry::Watch, ctx),
            KeyCode::Char('l') => return open(Entry::Levels, ctx),
            KeyCode::Char('q') | KeyCode::Esc => return self.quit(ctx),
            _ => {}
        }
        Request::None
    }
}

/// The screen an entry opens.
fn open(entry: Entry, ctx: &Context) -> Request {
    match entry {
        Entry::Play => setup::open(ctx.choices.clone()),
        Entry::Pca => pca::open(),
        Entry::Train => train::open(),
        Entry::Watch => watch::open_list(),
        Entry::Levels => levels::open(),
        Entry::Quit => Request::Quit,
    }
}

impl Screen for MenuState {
    fn about(&self) -> &'static About {
        &ABOUT
    }

    fn hints(&self, _: &Context) -> &'static [Hint] {
        if self.asking { ASK_HINTS } else { HINTS }
    }

    fn on_key(&mut self, key: KeyEvent, ctx: &mut Context, _: Instant) -> Request {
        self.on_menu_key(key, ctx)
    }

    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        let [_, title, _, entries, _, last] = area.layout(&Layout::vertical([
            Constraint::Fill(1),
            Constraint::Length(3),
            Constraint::Length(1),
            Constraint::Length(Entry::ALL.len() as u16 * 2),
            Constraint::Length(1),
            Constraint::Fill(1),
        ]));
        Paragraph::new(vec![
            Line::styled("mario-pca", THEME.title),
            Line::styled(
                "Q(λ) agents learning Infinite Mario in a PCA-projected state",
                THEME.dim,
            ),
        ])
        .centered()
        .render(title, buf);
        let mut lines = Vec::new();
        for (i, entry) in Entry::ALL.iter().enumerate() {
            let style = if i == self.selected {
                THEME.selected
            } else {
                THEME.text
            };
            lines.push(Line::styled(format!("  {:^12}  ", entry.name()), style).centered());
            lines.push(Line::styled(entry.about(), THEME.dim).centered());
        }
        Paragraph::new(lines).render(entries, buf);
        let mut lines = vec![Line::from(vec![
            Span::styled("next play: ", THEME.dim),
            Span::styled(ctx.choices.level.label(), THEME.text),
            Span::styled(format!(", {} Mario", ctx.choices.mode.name()), THEME.text),
        ])];
        if let Some(training) = ctx.training.status() {
            lines.push(Line::styled(training, THEME.good));
        }
        Paragraph::new(lines).centered().render(last, buf);
        if self.asking {
            let status = ctx.training.status().unwrap_or_default();
            Popup {
                title: " quit while training? ".into(),
                lines: vec![
                    Line::styled(format!(" {status}."), THEME.text),
                    Line::styled(
                        " Quitting stops it and saves the agents as they stand.",
                        THEME.text,
                    ),
                    Line::default(),
                    Line::styled(" Y or Enter: quit · N or Esc: stay", THEME.dim),
                ],
                width: 60,
            }
            .render(area, buf);
        }
    }
}
