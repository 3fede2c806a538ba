//! The PCA screen: choose the demonstrations (the default set, the A* expert's play, or any of the files in
//! `saves/demos/`), see the basis fitted on them — the variance each component explains
//! and the loadings — pick k, and save the basis to `saves/pca/`.
//!
//! Files are read on a background thread as the screen opens; the fit itself takes
//! milliseconds and runs here whenever the choice changes. The choice is the one
//! training uses: its `[pca]` section (the built-in set or files, and the scaling).

use std::cell::Cell;
use std::path::{Path, PathBuf};
use std::time::{Instant, SystemTime};

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, List, ListItem, ListState, Paragraph, StatefulWidget, Widget, Wrap};

use super::{About, Request, Screen, train};
use crate::app::background::Background;
use crate::app::choice::{PcaChoices, files_in};
use crate::app::context::Context;
use crate::app::demo_sources::{DemoSource, LoadedDemos};
use crate::app::theme::THEME;
use crate::app::widgets::key_hints::Hint;
use crate::app::widgets::loadings::{CELL_WIDTH, LoadingsHeatmap, NAMES_WIDTH};
use crate::app::widgets::text::ellipsize;
use crate::app::widgets::variance::VarianceChart;
use crate::learn::features::N_FEATURES;
use crate::learn::pca::{Pca, Scaling};
use crate::learn::setup::DemoSet;

/// The part of the screen a narrow terminal shows, one at a time; Tab goes to the next.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum NarrowView {
    List,
    Variance,
    Loadings,
}

impl NarrowView {
    fn next(self) -> NarrowView {
        match self {
            NarrowView::List => NarrowView::Variance,
            NarrowView::Variance => NarrowView::Loadings,
            NarrowView::Loadings => NarrowView::List,
        }
    }
}

/// A set in the list, loaded or not yet.
struct Entry {
    source: DemoSource,
    /// `None` while it loads.
    loaded: Option<Result<LoadedDemos, String>>,
}

/// Where the basis stands.
enum Fit {
    /// A chosen set is still loading.
    Waiting,
    Fitted(Box<Pca>),
    Failed(String),
}

pub struct PcaState {
    entries: Vec<Entry>,
    loading: Background<(usize, Result<LoadedDemos, String>)>,
    cursor: usize,
    pub choices: PcaChoices,
    fit: Fit,
    /// What a terminal too small for the list and the basis side by side shows.
    pub narrow_view: NarrowView,
    /// Whether the last frame was drawn narrow (the key bar then offers Tab).
    narrow: Cell<bool>,
    saving: Option<Background<Result<PathBuf, String>>>,
    saved: Option<Result<PathBuf, String>>,
    pca_dir: PathBuf,
}

pub const HINTS: &[Hint] = &[
    ("↑↓", "choose"),
    ("Space", "use"),
    ("←→", "k"),
    ("S", "scaling"),
    ("W", "save"),
    ("Enter", "train"),
    ("?", "keys"),
    ("Esc", "back"),
];

/// The same, when the list and the basis take turns (Tab).
pub const NARROW_HINTS: &[Hint] = &[
    ("Tab", "view"),
    ("←→", "k"),
    ("Space", "use"),
    ("↑↓", "move"),
    ("Enter", "train"),
    ("W", "save"),
    ("S", "scaling"),
    ("?", "keys"),
    ("Esc", "back"),
];

pub const KEYS: &[Hint] = &[
    ("↑ ↓ / K J", "choose a demonstration set"),
    ("Space", "fit on it too (or on the built-in set alone)"),
    ("← → / + -", "keep fewer / more components (k)"),
    ("S", "change the scaling: standard, range, none"),
    ("W", "save the basis to saves/pca/"),
    ("Enter", "train agents in this basis"),
    (
        "Tab",
        "in a small terminal: the list, the chart, the loadings",
    ),
    ("Esc Q", "back to the menu"),
];

const ABOUT: About = About {
    name: "PCA",
    min_size: MIN_SIZE,
    keys: KEYS,
};

/// Smallest area for the loadings, borders included.
const LOADINGS_SIZE: (u16, u16) = (NAMES_WIDTH + 9 * CELL_WIDTH + 2, N_FEATURES as u16 + 3);
/// Rows under the list and the charts, for the fit, errors and the save.
const STATUS_ROWS: u16 = 4;
/// Smallest area with the list, the chart and the loadings side by side; below it they
/// take turns.
const WIDE_SIZE: (u16, u16) = (28 + LOADINGS_SIZE.0, LOADINGS_SIZE.1 + 12 + STATUS_ROWS);

pub const MIN_SIZE: (u16, u16) = (LOADINGS_SIZE.0, LOADINGS_SIZE.1 + STATUS_ROWS);

/// Open the screen on the remembered choices.
pub fn open() -> Request {
    Request::open(|ctx, _| Box::new(PcaState::new(&ctx.demos_dir, &ctx.pca_dir, ctx.pca.clone())))
}

impl PcaState {
    /// List the built-in set and the files of `demos_dir` (and any chosen file outside
    /// it), and start loading them all.
    pub fn new(demos_dir: &Path, pca_dir: &Path, choices: PcaChoices) -> PcaState {
        let mut sources = vec![DemoSource::Builtin];
        let files = files_in(demos_dir, "demo");
        let outside: Vec<PathBuf> = choices
            .demos
            .iter()
            .filter(|p| !files.contains(p))
            .cloned()
            .collect();
        sources.extend(files.into_iter().chain(outside).map(DemoSource::File));
        let to_load = sources.clone();
        let loading = Background::stream(move |tx| {
            for (i, source) in to_load.iter().enumerate() {
                if tx.send((i, source.load())).is_err() {
                    return;
                }
            }
        });
        PcaState {
            entries: sources
                .into_iter()
                .map(|source| Entry {
                    source,
                    loaded: None,
                })
                .collect(),
            loading,
            cursor: 0,
            narrow_view: NarrowView::List,
            narrow: Cell::new(false),
            choices,
            fit: Fit::Waiting,
            saving: None,
            saved: None,
            pca_dir: pca_dir.to_path_buf(),
        }
    }

    /// Take the sets loaded and the save finished since the last frame.
    fn take_arrived(&mut self) {
        let mut changed = false;
        for (i, loaded) in self.loading.arrived() {
            self.entries[i].loaded = Some(loaded);
            changed = true;
        }
        if changed {
            self.refit();
        }
        if let Some(result) = self.saving.as_ref().and_then(|s| s.arrived().next()) {
            self.saved = Some(result);
            self.saving = None;
        }
    }

    /// Whether files are still being read or written.
    fn loading(&self) -> bool {
        self.saving.is_some() || self.entries.iter().any(|e| e.loaded.is_none())
    }

    /// The basis of the current choice, once fitted.
    pub fn basis(&self) -> Option<&Pca> {
        match &self.fit {
            Fit::Fitted(pca) => Some(pca),
            _ => None,
        }
    }

    fn chosen(&self, source: &DemoSource) -> bool {
        match source {
            DemoSource::Builtin => self.choices.demos.is_empty(),
            DemoSource::File(path) => self.choices.demos.contains(path),
        }
    }

    /// Fit on the chosen sets, if they are all loaded.
    fn refit(&mut self) {
        let mut sets = Vec::new();
        for e in self.entries.iter().filter(|e| self.chosen(&e.source)) {
            match &e.loaded {
                None => {
                    self.fit = Fit::Waiting;
                    return;
                }
                Some(Err(error)) => {
                    self.fit = Fit::Failed(format!("{} cannot be used: {error}", e.source.label()));
                    return;
                }
                Some(Ok(loaded)) => sets.push(&*loaded.set),
            }
        }
        let result = match sets.as_slice() {
            [one] => one.fit(self.choices.scaling),
            many => DemoSet::join(many).fit(self.choices.scaling),
        };
        self.fit = match result {
            Ok(pca) => Fit::Fitted(Box::new(pca)),
            Err(e) => Fit::Failed(e.to_string()),
        };
        self.saved = None;
    }

    fn toggle(&mut self) {
        match &self.entries[self.cursor].source {
            DemoSource::Builtin => self.choices.demos.clear(),
            DemoSource::File(path) => {
                if let Some(i) = self.choices.demos.iter().position(|p| p == path) {
                    self.choices.demos.remove(i);
                } else {
                    self.choices.demos.push(path.clone());
                }
            }
        }
        self.refit();
    }

    fn save(&mut self) {
        let Fit::Fitted(pca) = &self.fit else {
            return;
        };
        let path = self.pca_dir.join(self.choices.file_name(SystemTime::now()));
        let pca = pca.clone();
        self.saving = Some(Background::once(move || {
            pca.save(&path).map(|()| path).map_err(|e| e.to_string())
        }));
    }

    fn on_screen_key(&mut self, key: KeyEvent) -> Request {
        let n = self.entries.len();
        match key.code {
            KeyCode::Up | KeyCode::Char('k') => self.cursor = (self.cursor + n - 1) % n,
            KeyCode::Down | KeyCode::Char('j') => self.cursor = (self.cursor + 1) % n,
            KeyCode::Char(' ') => self.toggle(),
            KeyCode::Left | KeyCode::Char('-') => self.choices.k = (self.choices.k - 1).max(1),
            KeyCode::Right | KeyCode::Char('+') | KeyCode::Char('=') => {
                self.choices.k = (self.choices.k + 1).min(N_FEATURES)
            }
            KeyCode::Char('s') => {
                let i = Scaling::ALL
                    .iter()
                    .position(|s| *s == self.choices.scaling)
                    .unwrap_or(0);
                self.choices.scaling = Scaling::ALL[(i + 1) % Scaling::ALL.len()];
                self.refit();
            }
            KeyCode::Char('w') => self.save(),
            KeyCode::Tab if self.narrow.get() => self.narrow_view = self.narrow_view.next(),
            KeyCode::Enter => return train::open(),
            KeyCode::Esc | KeyCode::Char('q') => return Request::Back,
            _ => {}
        }
        Request::None
    }
}

impl Screen for PcaState {
    fn about(&self) -> &'static About {
        &ABOUT
    }

    fn hints(&self, _: &Context) -> &'static [Hint] {
        if self.narrow.get() {
            NARROW_HINTS
        } else {
            HINTS
        }
    }

    fn draw(&self, _: &Context, area: Rect, buf: &mut Buffer) {
        self.render(area, buf);
    }

    fn on_key(&mut self, key: KeyEvent, _: &mut Context, _: Instant) -> Request {
        self.on_screen_key(key)
    }

    fn advance(&mut self, _: &mut Context, _: Instant, _: bool) {
        self.take_arrived();
    }

    fn busy(&self) -> bool {
        self.loading()
    }

    fn leave(&mut self, ctx: &mut Context) {
        ctx.pca = self.choices.clone();
    }
}

impl Widget for &PcaState {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let [body, status] = area.layout(&Layout::vertical([
            Constraint::Fill(1),
            Constraint::Length(STATUS_ROWS),
        ]));
        let narrow = area.width < WIDE_SIZE.0 || area.height < WIDE_SIZE.1;
        self.narrow.set(narrow);
        if narrow {
            match self.narrow_view {
                NarrowView::List => self.render_list(body, buf),
                NarrowView::Variance => self.render_variance(body, buf),
                NarrowView::Loadings => self.render_loadings(body, buf),
            }
        } else {
            // The list takes a third (less if the loadings need it), the charts the rest.
            let list_width = (body.width / 3)
                .clamp(28, 56)
                .min(body.width.saturating_sub(LOADINGS_SIZE.0));
            let [list_area, right] = body.layout(&Layout::horizontal([
                Constraint::Length(list_width),
                Constraint::Fill(1),
            ]));
            self.render_list(list_area, buf);
            let [variance_area, loadings_area] = right.layout(&Layout::vertical([
                Constraint::Fill(1),
                Constraint::Length(LOADINGS_SIZE.1),
            ]));
            self.render_variance(variance_area, buf);
            self.render_loadings(loadings_area, buf);
        }
        self.render_status(status, buf);
    }
}

/// A bordered box titled `title`; the area inside it.
fn boxed(title: &str, area: Rect, buf: &mut Buffer) -> Rect {
    let block = Block::bordered()
        .border_style(THEME.border)
        .title(Span::styled(format!(" {title} "), THEME.title));
    let inner = block.inner(area);
    block.render(area, buf);
    inner
}

impl PcaState {
    fn render_variance(&self, area: Rect, buf: &mut Buffer) {
        let inner = boxed("Variance explained: █ each, ● cumulative", area, buf);
        match &self.fit {
            Fit::Fitted(pca) => VarianceChart {
                explained: &pca.explained_ratio(),
                k: self.choices.k,
            }
            .render(inner, buf),
            Fit::Waiting => {
                Line::styled("loading the demonstrations…", THEME.dim).render(inner, buf)
            }
            Fit::Failed(e) => Paragraph::new(e.as_str())
                .style(THEME.error)
                .wrap(Wrap { trim: false })
                .render(inner, buf),
        }
    }

    fn render_loadings(&self, area: Rect, buf: &mut Buffer) {
        let inner = boxed(
            "Loadings: weight of each feature (red +, blue −)",
            area,
            buf,
        );
        if let Fit::Fitted(pca) = &self.fit {
            LoadingsHeatmap {
                components: &pca.components,
                k: self.choices.k,
            }
            .render(inner, buf);
        }
    }
}

impl PcaState {
    fn render_list(&self, area: Rect, buf: &mut Buffer) {
        // Inside the borders, after the mark or the indent.
        let room = area.width.saturating_sub(6) as usize;
        let items: Vec<ListItem> = self
            .entries
            .iter()
            .map(|e| {
                let mark = if self.chosen(&e.source) {
                    "[x] "
                } else {
                    "[ ] "
                };
                let details = match &e.loaded {
                    None => vec![Line::styled("    loading…", THEME.dim)],
                    Some(Ok(l)) => vec![
                        Line::styled(
                            format!(
                                "    {}",
                                ellipsize(
                                    &format!(
                                        "{} episode{}, {} states",
                                        l.episodes,
                                        if l.episodes == 1 { "" } else { "s" },
                                        l.set.rows.len()
                                    ),
                                    room
                                )
                            ),
                            THEME.dim,
                        ),
                        Line::styled(format!("    {}", ellipsize(&l.player, room)), THEME.dim),
                    ],
                    // In full below the list while it is the one selected.
                    Some(Err(_)) => vec![Line::styled("    does not load", THEME.error)],
                };
                let mut lines = vec![Line::from(vec![
                    Span::styled(mark, THEME.text),
                    Span::styled(ellipsize(&e.source.label(), room), THEME.text),
                ])];
                lines.extend(details);
                ListItem::new(lines)
            })
            .collect();
        let list = List::new(items)
            .block(
                Block::bordered()
                    .border_style(THEME.border)
                    .title(Span::styled(" Demonstrations ", THEME.title)),
            )
            .highlight_style(THEME.selected);
        let mut state = ListState::default().with_selected(Some(self.cursor));
        StatefulWidget::render(list, area, buf, &mut state);
    }

    fn render_status(&self, area: Rect, buf: &mut Buffer) {
        let k = self.choices.k;
        let mut lines = Vec::new();
        if let Fit::Fitted(pca) = &self.fit {
            let kept: f64 = pca.explained_ratio()[..k].iter().sum();
            lines.push(Line::from(vec![
                Span::styled(format!(" fitted on {} states", pca.samples), THEME.text),
                Span::styled(
                    format!(" · {} scaling", self.choices.scaling.name()),
                    THEME.text,
                ),
                Span::styled(" · k = ", THEME.dim),
                Span::styled(k.to_string(), THEME.title),
                Span::styled(
                    format!(" keeps {:.1}% of the variance", 100.0 * kept),
                    THEME.text,
                ),
            ]));
        } else {
            lines.push(Line::styled(
                format!(" {} scaling · k = {k}", self.choices.scaling.name()),
                THEME.dim,
            ));
        }
        // A chosen one's error is in the chart's place already.
        let selected = &self.entries[self.cursor];
        if let Some(Err(e)) = &selected.loaded
            && !self.chosen(&selected.source)
        {
            lines.push(Line::styled(format!(" {e}"), THEME.error));
        }
        lines.push(match (&self.saving, &self.saved) {
            (Some(_), _) => Line::styled(" saving…", THEME.dim),
            (None, Some(Ok(path))) => {
                Line::styled(format!(" basis saved to {}", path.display()), THEME.good)
            }
            (None, Some(Err(e))) => Line::styled(format!(" not saved: {e}"), THEME.error),
            (None, None) => Line::styled(
                " training fits this basis; W saves it to saves/pca/",
                THEME.dim,
            ),
        });
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .render(area, buf);
    }
}
