//! Setting up a play: a generated level (seed, difficulty, type) or a level file, and
//! the mode Mario starts in, with a preview of the level.

use std::path::PathBuf;
use std::time::Instant;

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use super::{About, Request, Screen, play, watch};
use crate::app::choice::{LevelChoice, PlayChoices};
use crate::app::context::Context;
use crate::app::number_field::NumberEntry;
use crate::app::theme::THEME;
use crate::app::widgets::key_hints::Hint;
use crate::app::widgets::minimap::Minimap;
use crate::engine::generator::GenParams;
use crate::engine::{Level, Mode, Theme};

/// The rows of the form.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum Field {
    Source,
    Seed,
    Difficulty,
    Type,
    File,
    Mode,
    Start,
}

const THEMES: [Theme; 3] = [Theme::Overground, Theme::Underground, Theme::Castle];
/// Highest difficulty offered; the generator goes on, but play gets unfair well before.
const MAX_DIFFICULTY: u32 = 10;

pub struct SetupState {
    choices: PlayChoices,
    from_file: bool,
    params: GenParams,
    path: String,
    focus: Field,
    preview: Result<Level, String>,
    /// Why the last start failed.
    pub error: Option<String>,
    entry: NumberEntry,
    /// The expert or saved agent to watch on the level, for the Watch screen's set-up; `None`
    /// to play it.
    pub watch: Option<watch::Watched>,
    /// The one watched beside it, on the same level.
    pub beside: Option<watch::Watched>,
}

pub const HINTS: &[Hint] = &[
    ("↑↓", "field"),
    ("←→", "change"),
    ("Enter", "play"),
    ("?", "keys"),
    ("Esc", "back"),
];

pub const WATCH_HINTS: &[Hint] = &[
    ("↑↓", "field"),
    ("←→", "change"),
    ("Enter", "watch"),
    ("?", "keys"),
    ("Esc", "agents"),
];

pub const KEYS: &[Hint] = &[
    ("↑ ↓ / Tab", "move between fields"),
    ("← →", "change the value"),
    ("0-9 Backspace", "type the seed"),
    ("any text", "type the level file's path"),
    ("Enter", "start playing"),
    ("Esc", "back to the menu"),
];

const ABOUT: About = About {
    name: "play set-up",
    min_size: MIN_SIZE,
    keys: KEYS,
};

pub const MIN_SIZE: (u16, u16) = (50, 16);

/// Open the form to set up a play, starting from `choices`.
pub fn open(choices: PlayChoices) -> Request {
    Request::open(move |_, _| Box::new(SetupState::new(choices)))
}

impl SetupState {
    pub fn new(choices: PlayChoices) -> SetupState {
        let (from_file, params, path) = match &choices.level {
            LevelChoice::Generated(p) => (false, *p, String::new()),
            LevelChoice::File(path) => (true, GenParams::default(), path.display().to_string()),
        };
        let mut s = SetupState {
            choices,
            from_file,
            params,
            path,
            focus: Field::Start,
            preview: Err(String::new()),
            error: None,
            entry: NumberEntry::new(),
            watch: None,
            beside: None,
        };
        s.refresh();
        s
    }

    /// The same form, for watching `agent` (and `beside`) play the level.
    pub fn for_watch(
        choices: PlayChoices,
        agent: watch::Watched,
        beside: Option<watch::Watched>,
    ) -> SetupState {
        SetupState {
            watch: Some(agent),
            beside,
            ..SetupState::new(choices)
        }
    }

    fn form_hints(&self) -> &'static [Hint] {
        if self.watch.is_some() {
            WATCH_HINTS
        } else {
            HINTS
        }
    }

    fn fields(&self) -> &'static [Field] {
        if self.from_file {
            &[Field::Source, Field::File, Field::Mode, Field::Start]
        } else {
            &[
                Field::Source,
                Field::Seed,
                Field::Difficulty,
                Field::Type,
                Field::Mode,
                Field::Start,
            ]
        }
    }

    fn level_choice(&self) -> LevelChoice {
        if self.from_file {
            LevelChoice::File(PathBuf::from(self.path.trim()))
        } else {
            LevelChoice::Generated(self.params)
        }
    }

    /// Rebuild the choices and the preview after a change.
    fn refresh(&mut self) {
        self.choices.level = self.level_choice();
        self.preview = if self.from_file && self.path.trim().is_empty() {
            Err("type the path of a level file".into())
        } else {
            self.choices.level.level()
        };
        self.error = None;
    }

    fn on_form_key(&mut self, key: KeyEvent) -> Request {
        let fields = self.fields();
        let at = fields.iter().position(|f| *f == self.focus).unwrap_or(0);
        self.entry.before(key.code);
        match key.code {
            KeyCode::Esc if self.watch.is_some() => return watch::open_list(),
            KeyCode::Esc => return Request::Back,
            KeyCode::Enter => {
                return match &self.watch {
                    Some(agent) => {
                        watch::open(agent.clone(), self.beside.clone(), self.choices.clone())
                    }
                    None => play::open(self.choices.clone()),
                };
            }
            KeyCode::Up | KeyCode::BackTab => {
                self.focus = fields[(at + fields.len() - 1) % fields.len()]
            }
            KeyCode::Down | KeyCode::Tab => self.focus = fields[(at + 1) % fields.len()],
            KeyCode::Left => self.change(-1),
            KeyCode::Right => self.change(1),
            KeyCode::Backspace => match self.focus {
                Field::Seed => {
                    self.params.seed /= 10;
                    self.refresh();
                }
                Field::File => {
                    self.path.pop();
                    self.refresh();
                }
                _ => {}
            },
            KeyCode::Char(c) => match self.focus {
                Field::Seed => {
                    if let Some(d) = c.to_digit(10) {
                        self.params.seed =
                            self.entry.type_digit(self.params.seed, d.into(), u64::MAX);
                        self.refresh();
                    }
                }
                Field::File => {
                    self.path.push(c);
                    self.refresh();
                }
                _ => {}
            },
            _ => {}
        }
        Request::None
    }

    fn change(&mut self, by: i64) {
        let step = |i: usize, n: usize| (i as i64 + by).rem_euclid(n as i64) as usize;
        match self.focus {
            Field::Source => self.from_file = !self.from_file,
            Field::Seed => self.params.seed = self.params.seed.saturating_add_signed(by),
            Field::Difficulty => {
                self.params.difficulty =
                    (self.params.difficulty as i64 + by).clamp(0, MAX_DIFFICULTY as i64) as u32
            }
            Field::Type => {
                let i = THEMES
                    .iter()
                    .position(|t| *t == self.params.theme)
                    .unwrap_or(0);
                self.params.theme = THEMES[step(i, THEMES.len())];
            }
            Field::Mode => {
                let i = Mode::ALL
                    .iter()
                    .position(|m| *m == self.choices.mode)
                    .unwrap_or(0);
                self.choices.mode = Mode::ALL[step(i, Mode::ALL.len())];
            }
            Field::File | Field::Start => return,
        }
        self.refresh();
    }

    fn value(&self, field: Field) -> String {
        match field {
            Field::Source => {
                if self.from_file {
                    "level file".into()
                } else {
                    "generated".into()
                }
            }
            Field::Seed => self.params.seed.to_string(),
            Field::Difficulty => self.params.difficulty.to_string(),
            Field::Type => self.params.theme.name().into(),
            Field::File => format!("{}▏", self.path),
            Field::Mode => self.choices.mode.name().into(),
            Field::Start => "press Enter".into(),
        }
    }
}

fn field_name(field: Field) -> &'static str {
    match field {
        Field::Source => "level",
        Field::Seed => "seed",
        Field::Difficulty => "difficulty",
        Field::Type => "type",
        Field::File => "file",
        Field::Mode => "start as",
        Field::Start => "play",
    }
}

impl Widget for &SetupState {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let title = match (&self.watch, &self.beside) {
            (Some(agent), Some(beside)) => format!(
                " Watch {} beside {}: choose a level ",
                agent.name(),
                beside.name()
            ),
            (Some(agent), None) => format!(" Watch {}: choose a level ", agent.name()),
            (None, _) => " Play: set up ".to_string(),
        };
        let block = Block::bordered()
            .border_style(THEME.border)
            .title(Span::styled(title, THEME.title));
        let inner = block.inner(area);
        block.render(area, buf);
        let fields = self.fields();
        let [form, _, preview, message] = inner.layout(&Layout::vertical([
            Constraint::Length(fields.len() as u16),
            Constraint::Length(1),
            Constraint::Length(9),
            Constraint::Fill(1),
        ]));
        let lines: Vec<Line> = fields
            .iter()
            .map(|&f| {
                let style = if f == self.focus {
                    THEME.selected
                } else {
                    THEME.text
                };
                let arrows = matches!(
                    f,
                    Field::Source | Field::Seed | Field::Difficulty | Field::Type | Field::Mode
                );
                let value = if arrows && f == self.focus {
                    format!("◀ {} ▶", self.value(f))
                } else {
                    self.value(f)
                };
                let name = match f {
                    Field::Start if self.watch.is_some() => "watch",
                    f => field_name(f),
                };
                Line::from(vec![
                    Span::styled(format!("{name:>12}  "), THEME.dim),
                    Span::styled(format!(" {value} "), style),
                ])
            })
            .collect();
        Paragraph::new(lines).render(form, buf);
        match &self.preview {
            Ok(level) => {
                let [info, map] = preview.layout(&Layout::vertical([
                    Constraint::Length(1),
                    Constraint::Fill(1),
                ]));
                Line::styled(
                    format!(
                        "preview: {}×{} tiles, {} creatures",
                        level.width(),
                        level.height(),
                        level.enemies().len()
                    ),
                    THEME.dim,
                )
                .render(info, buf);
                Minimap(level).render(map, buf);
            }
            Err(e) => Paragraph::new(e.as_str())
                .style(THEME.error)
                .wrap(Wrap { trim: false })
                .render(preview, buf),
        }
        if let Some(e) = &self.error {
            Paragraph::new(e.as_str())
                .style(THEME.error)
                .wrap(Wrap { trim: false })
                .render(message, buf);
        }
    }
}

impl Screen for SetupState {
    fn about(&self) -> &'static About {
        &ABOUT
    }

    fn hints(&self, _: &Context) -> &'static [Hint] {
        self.form_hints()
    }

    fn draw(&self, _: &Context, area: Rect, buf: &mut Buffer) {
        self.render(area, buf);
    }

    fn on_key(&mut self, key: KeyEvent, _: &mut Context, _: Instant) -> Request {
        self.on_form_key(key)
    }

    fn typing(&self) -> bool {
        self.focus == Field::File
    }
}
