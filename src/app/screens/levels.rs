//! The Levels screen: the level files in `levels/` and the generated presets, with a
//! preview of the one selected (its start in the world view, the whole of it as a
//! minimap), or why it does not load.

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, List, ListState, Paragraph, StatefulWidget, Widget, Wrap};

use super::{About, Request, Screen, play, setup};
use crate::app::choice::{LevelChoice, PlayChoices, level_files, presets};
use crate::app::context::Context;
use crate::app::theme::THEME;
use crate::app::widgets::key_hints::Hint;
use crate::app::widgets::minimap::Minimap;
use crate::app::widgets::world_view::{WorldView, Zoom};
use crate::engine::{Buttons, Level, World, WorldConfig};

pub struct LevelsState {
    entries: Vec<LevelChoice>,
    selected: usize,
    preview: Result<Level, String>,
    /// The previewed level at its start, for the world view.
    start: Option<World>,
    /// The app's remembered choices; a pick replaces the level.
    choices: PlayChoices,
}

pub const HINTS: &[Hint] = &[
    ("↑↓", "choose"),
    ("Enter", "play"),
    ("E", "set up"),
    ("V", "scale"),
    ("?", "keys"),
    ("Esc", "back"),
];

pub const KEYS: &[Hint] = &[
    ("↑ ↓ / K J", "choose a level"),
    ("Home End", "first / last"),
    ("Enter", "play it with the remembered mode"),
    ("E", "open it in the Play set-up (mode, seed)"),
    ("V", "world scale: fit, 1×, 2×, 3×, 4×"),
    ("Esc Q", "back to the menu"),
];

const ABOUT: About = About {
    name: "levels",
    min_size: MIN_SIZE,
    keys: KEYS,
};

pub const MIN_SIZE: (u16, u16) = (60, 16);

/// Most ticks the preview plays for Mario to land.
const PREVIEW_TICKS: u32 = 48;

/// Open the list on the remembered level.
pub fn open() -> Request {
    Request::open(|ctx, _| Box::new(LevelsState::new(&ctx.levels_dir, ctx.choices.clone())))
}

impl LevelsState {
    /// List the files of `dir` (read now; it is small) and the presets.
    pub fn new(dir: &Path, choices: PlayChoices) -> LevelsState {
        let mut entries: Vec<LevelChoice> = level_files(dir)
            .into_iter()
            .map(LevelChoice::File)
            .collect();
        entries.extend(presets());
        let selected = entries
            .iter()
            .position(|e| *e == choices.level)
            .unwrap_or(0);
        let mut s = LevelsState {
            entries,
            selected,
            preview: Err(String::new()),
            start: None,
            choices,
        };
        s.load_preview();
        s
    }

    fn load_preview(&mut self) {
        self.preview = self.entries[self.selected].level();
        self.start = self.preview.as_ref().ok().map(|level| {
            let config = WorldConfig {
                mode: self.choices.mode,
                ..WorldConfig::default()
            };
            let mut world = World::new(Arc::new(level.clone()), &config);
            // Until Mario lands (generated levels drop him from the sky): a view too
            // short for the whole level follows him, and would show only sky. The
            // creatures near the start have appeared by then too.
            for _ in 0..PREVIEW_TICKS {
                world.step(Buttons::NONE);
                if world.mario().on_ground {
                    break;
                }
            }
            world
        });
    }

    fn picked(&self) -> PlayChoices {
        PlayChoices {
            level: self.entries[self.selected].clone(),
            ..self.choices.clone()
        }
    }

    fn on_list_key(&mut self, key: KeyEvent) -> Request {
        let n = self.entries.len();
        let before = self.selected;
        match key.code {
            KeyCode::Up | KeyCode::Char('k') => self.selected = (self.selected + n - 1) % n,
            KeyCode::Down | KeyCode::Char('j') => self.selected = (self.selected + 1) % n,
            KeyCode::Home => self.selected = 0,
            KeyCode::End => self.selected = n - 1,
            KeyCode::Enter if self.preview.is_ok() => return play::open(self.picked()),
            KeyCode::Char('e') => return setup::open(self.picked()),
            KeyCode::Esc | KeyCode::Char('q') => return Request::Back,
            _ => {}
        }
        if self.selected != before {
            self.load_preview();
        }
        Request::None
    }
}

impl Screen for LevelsState {
    fn about(&self) -> &'static About {
        &ABOUT
    }

    fn hints(&self, _: &Context) -> &'static [Hint] {
        HINTS
    }

    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        self.render(ctx.zoom, area, buf);
    }

    fn on_key(&mut self, key: KeyEvent, ctx: &mut Context, _: Instant) -> Request {
        if ctx.zoom_key(&key) {
            return Request::None;
        }
        self.on_list_key(key)
    }
}

impl LevelsState {
    fn render(&self, zoom: Zoom, area: Rect, buf: &mut Buffer) {
        let [list_area, preview_area] = area.layout(&Layout::horizontal([
            Constraint::Length(36),
            Constraint::Fill(1),
        ]));
        let items: Vec<Line> = self
            .entries
            .iter()
            .map(|e| match e {
                LevelChoice::File(path) => Line::from(vec![
                    Span::styled("file  ", THEME.dim),
                    Span::styled(
                        path.file_name()
                            .map_or_else(String::new, |n| n.to_string_lossy().into_owned()),
                        THEME.text,
                    ),
                ]),
                LevelChoice::Generated(p) => Line::from(vec![
                    Span::styled("gen   ", THEME.dim),
                    Span::styled(
                        format!("seed {} d{} {}", p.seed, p.difficulty, p.theme.name()),
                        THEME.text,
                    ),
                ]),
            })
            .collect();
        let list = List::new(items)
            .block(
                Block::bordered()
                    .border_style(THEME.border)
                    .title(Span::styled(" Levels ", THEME.title)),
            )
            .highlight_style(THEME.selected);
        let mut state = ListState::default().with_selected(Some(self.selected));
        StatefulWidget::render(list, list_area, buf, &mut state);

        let block = Block::bordered()
            .border_style(THEME.border)
            .title(Span::styled(
                format!(" {} ", self.entries[self.selected].label()),
                THEME.title,
            ));
        let inner = block.inner(preview_area);
        block.render(preview_area, buf);
        match &self.preview {
            Ok(level) => {
                let [info, view, _, map] = inner.layout(&Layout::vertical([
                    Constraint::Length(3),
                    Constraint::Fill(1),
                    Constraint::Length(1),
                    Constraint::Length(Minimap::rows(level)),
                ]));
                Paragraph::new(vec![
                    Line::styled(
                        format!(
                            "{}×{} tiles · {} creatures · {}",
                            level.width(),
                            level.height(),
                            level.enemies().len(),
                            level.theme().name()
                        ),
                        THEME.text,
                    ),
                    Line::styled(
                        format!("start {:?} · exit {:?}", level.start(), level.exit()),
                        THEME.dim,
                    ),
                ])
                .render(info, buf);
                if let Some(world) = &self.start {
                    WorldView { world, zoom }.render(view, buf);
                }
                Minimap(level).render(map, buf);
            }
            Err(e) => Paragraph::new(vec![
                Line::styled("This level does not load:", THEME.error),
                Line::default(),
                Line::styled(e.as_str(), THEME.error),
            ])
            .wrap(Wrap { trim: false })
            .render(inner, buf),
        }
    }
}
