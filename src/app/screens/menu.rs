//! The menu: where every screen is reached from.

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

use super::Action;
use crate::app::choice::PlayChoices;
use crate::app::theme::THEME;
use crate::app::widgets::key_hints::Hint;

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

#[derive(Clone, Debug)]
pub struct MenuState {
    pub selected: usize,
    /// The app's remembered choices, shown as what Play starts from.
    pub choices: PlayChoices,
    /// How the training behind the menu is going, if one is.
    pub training: Option<String>,
}

pub const HINTS: &[Hint] = &[
    ("↑↓", "choose"),
    ("Enter", "open"),
    ("?", "keys"),
    ("Q", "quit"),
];

pub const KEYS: &[Hint] = &[
    ("↑ ↓ / K J", "choose an entry"),
    ("Enter", "open it"),
    ("P C T W L", "open Play, PCA, Train, Watch, Levels"),
    ("Q Esc", "quit"),
];

pub const MIN_SIZE: (u16, u16) = (56, 20);

impl MenuState {
    pub fn new(choices: PlayChoices) -> MenuState {
        MenuState {
            selected: 0,
            choices,
            training: None,
        }
    }

    pub fn on_key(&mut self, key: KeyEvent) -> Action {
        let n = Entry::ALL.len();
        match key.code {
            KeyCode::Up | KeyCode::Char('k') => self.selected = (self.selected + n - 1) % n,
            KeyCode::Down | KeyCode::Char('j') => self.selected = (self.selected + 1) % n,
            KeyCode::Enter => return self.open(Entry::ALL[self.selected]),
            KeyCode::Char('p') => return self.open(Entry::Play),
            KeyCode::Char('c') => return self.open(Entry::Pca),
            KeyCode::Char('t') => return self.open(Entry::Train),
            KeyCode::Char('w') => return self.open(Entry::Watch),
            KeyCode::Char('l') => return self.open(Entry::Levels),
            KeyCode::Char('q') | KeyCode::Esc => return Action::Quit,
            _ => {}
        }
        Action::None
    }

    fn open(&self, entry: Entry) -> Action {
        match entry {
            Entry::Play => Action::OpenSetup(self.choices.clone()),
            Entry::Pca => Action::OpenPca,
            Entry::Train => Action::OpenTrain,
            Entry::Watch => Action::OpenWatch,
            Entry::Levels => Action::OpenLevels,
            Entry::Quit => Action::Quit,
        }
    }
}

impl Widget for &MenuState {
    fn render(self, area: Rect, buf: &mut Buffer) {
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
            Span::styled(self.choices.level.label(), THEME.text),
            Span::styled(format!(", {} Mario", self.choices.mode.name()), THEME.text),
        ])];
        if let Some(training) = &self.training {
            lines.push(Line::styled(training.as_str(), THEME.good));
        }
        Paragraph::new(lines).centered().render(last, buf);
    }
}
