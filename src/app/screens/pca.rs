//! The PCA screen: choose the demonstrations (the default set, the A* expert's play, or any of the files in
//! `saves/demos/`), see the basis fitted on them — the variance each component explains
//! and the loadings — pick k, and save the basis to `saves/pca/`.
//!
//! Files are read on a background thread as the screen opens; the fit itself takes
//! milliseconds and runs here whenever the choice changes. The choice is the one
//! training uses: its `[pca]` section (the built-in set or files, and the scaling).

use std::path::{Path, PathBuf};
use std::time::{Instant, SystemTime};

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, List, ListItem, ListState, Paragraph, StatefulWidget, Widget, Wrap};

use super::{About, Request, Screen, train};
use crate::app::background::Background;
use crate::app::choice::files_in;
use crate::app::context::Context;
use crate::app::demo_file::utc_stamp;
use crate::app::demo_sources::{DemoSource, LoadedDemos};
use crate::app::theme::THEME;
use crate::app::widgets::key_hints::Hint;
use crate::app::widgets::loadings::{CELL_WIDTH, LoadingsHeatmap, NAMES_WIDTH};
use crate::app::widgets::variance::VarianceChart;
use crate::experiment::PcaConfig;
use crate::learn::features::N_FEATURES;
use crate::learn::pca::{Pca, Scaling};
use crate::learn::setup::DemoSet;

/// The default folder for saved bases, relative to where the app runs.
pub const PCA_DIR: &str = "saves/pca";

/// What PCA is fitted on, and the k picked; remembered between visits and used by
/// training.
#[derive(Clone, Debug, PartialEq)]
pub struct PcaChoices {
    /// Demonstration files; none for the built-in set.
    pub demos: Vec<PathBuf>,
    pub scaling: Scaling,
    pub k: usize,
}

impl Default for PcaChoices {
    fn default() -> Self {
        PcaChoices {
            demos: Vec::new(),
            scaling: Scaling::Standard,
            k: 4,
        }
    }
}

impl PcaChoices {
    pub fn from_config(pca: &PcaConfig) -> PcaChoices {
        PcaChoices {
            demos: pca.demos.clone(),
            scaling: pca.scaling,
            ..PcaChoices::default()
        }
    }

    pub fn config(&self) -> PcaConfig {
        PcaConfig::with_files(self.scaling, self.demos.clone())
    }

    /// E.g. `built-in set, standard scaling` or `2 files, range scaling`.
    pub fn label(&self) -> String {
        let demos = match self.demos.as_slice() {
            [] => "built-in set".to_string(),
            [one] => DemoSource::File(one.clone()).label(),
            many => format!("{} files", many.len()),
        };
        format!("{demos}, {} scaling", self.scaling.name())
    }

    /// A name for a saved basis, e.g. `builtin-standard-20261214-193005.pca`.
    fn file_name(&self, at: SystemTime) -> String {
        let demos = match self.demos.as_slice() {
            [] => "builtin".to_string(),
            [first, rest @ ..] => {
                let stem = first
                    .file_stem()
                    .map_or_else(|| "demos".into(), |s| s.to_string_lossy().into_owned());
                if rest.is_empty() {
                    stem
                } else {
                    format!("{stem}-and-{}-more", rest.len())
                }
            }
        };
        format!("{demos}-{}-{}.pca", self.scaling.name(), utc_stamp(at))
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

pub const KEYS: &[Hint] = &[
    ("↑ ↓ / K J", "choose a demonstration set"),
    ("Space", "fit on it too (or on the built-in set alone)"),
    ("← → / + -", "keep fewer / more components (k)"),
    ("S", "change the scaling: standard, range, none"),
    ("W", "save the basis to saves/pca/"),
    ("Enter", "train agents in this basis"),
    ("Esc Q", "back to the menu"),
];

const ABOUT: About = About {
    name: "PCA",
    min_size: MIN_SIZE,
    keys: KEYS,
};

pub const MIN_SIZE: (u16, u16) = (28 + 2 + NAMES_WIDTH + 9 * CELL_WIDTH, 28);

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
        HINTS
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
            Constraint::Length(4),
        ]));
        let [list_area, right] = body.layout(&Layout::horizontal([
            Constraint::Fill(1),
            Constraint::Length(NAMES_WIDTH + 9 * CELL_WIDTH + 2),
        ]));
        self.render_list(list_area, buf);
        let [variance_area, loadings_area] = right.layout(&Layout::vertical([
            Constraint::Fill(1),
            Constraint::Length(N_FEATURES as u16 + 3),
        ]));
        let variance_block = Block::bordered()
            .border_style(THEME.border)
            .title(Span::styled(
                " Variance explained: █ each, ● cumulative ",
                THEME.title,
            ));
        let loadings_block = Block::bordered()
            .border_style(THEME.border)
            .title(Span::styled(
                " Loadings: weight of each feature (red +, blue −) ",
                THEME.title,
            ));
        let (variance_inner, loadings_inner) = (
            variance_block.inner(variance_area),
            loadings_block.inner(loadings_area),
        );
        variance_block.render(variance_area, buf);
        loadings_block.render(loadings_area, buf);
        match &self.fit {
            Fit::Fitted(pca) => {
                VarianceChart {
                    explained: &pca.explained_ratio(),
                    k: self.choices.k,
                }
                .render(variance_inner, buf);
                LoadingsHeatmap {
                    components: &pca.components,
                    k: self.choices.k,
                }
                .render(loadings_inner, buf);
            }
            Fit::Waiting => {
                Line::styled("loading the demonstrations…", THEME.dim).render(variance_inner, buf)
            }
            Fit::Failed(e) => Paragraph::new(e.as_str())
                .style(THEME.error)
                .wrap(Wrap { trim: false })
                .render(variance_inner, buf),
        }
        self.render_status(status, buf);
    }
}

impl PcaState {
    fn render_list(&self, area: Rect, buf: &mut Buffer) {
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
                        Line::styled(format!("    {} states", l.set.rows.len()), THEME.dim),
                        Line::styled(format!("    {}", l.player), THEME.dim),
                    ],
                    // In full below the list while it is the one selected.
                    Some(Err(_)) => vec![Line::styled("    does not load", THEME.error)],
                };
                let mut lines = vec![Line::from(vec![
                    Span::styled(mark, THEME.text),
                    Span::styled(e.source.label(), THEME.text),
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
