//! How the Train screen draws: the set-up form, or the session — overall progress, one
//! row per agent (recent rewards as a sparkline, progress, rates, mean reward, wins,
//! states), the mean learning curve of each space, and where the agents were saved.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Padding, Paragraph, Sparkline, Widget, Wrap};

use super::train::{FIELDS, Field, TrainScreen};
use crate::app::theme::THEME;
use crate::app::train_stats::AgentStats;
use crate::app::training::{Run, Saving, Training};
use crate::app::widgets::learning_chart::{
    LearningChart, SWITCH_SYMBOL, SpaceCurve, space_color, space_name,
};
use crate::app::widgets::text::{ellipsize, wrap_words};
use crate::experiment::{ExperimentConfig, Space};
use crate::learn::discretize::Discretization;
use crate::learn::iterative::Schedule;

/// Most columns of an agent's sparkline, and fewest, in a narrow terminal.
const SPARK: u16 = 24;
const MIN_SPARK: u16 = 8;
/// Columns of a progress bar in an agent's row.
const BAR: u16 = 10;
/// Columns of an agent's row besides the sparkline: name, gap, progress bar, the
/// numbers, and under the iterative schedule its components.
const ROW_REST: u16 = 9 + 1 + BAR + 39;
/// Columns of the episodes-per-second column, which a narrow terminal leaves out (the
/// progress line has the session's rate).
const RATE: u16 = 7;
const DIMS: u16 = 7;
/// Columns before a setting's value in the form: indent and name.
const SETTING_NAME: usize = 13;

impl TrainScreen {
    /// The set-up form, or the session under way.
    pub(super) fn render(&self, training: &Training, area: Rect, buf: &mut Buffer) {
        match &training.run {
            None => self.render_form(training, area, buf),
            Some(run) => render_run(run, area, buf),
        }
    }
}

fn field_name(f: Field) -> &'static str {
    match f {
        Field::Spaces => "state spaces",
        Field::Schedule => "schedule",
        Field::Trials => "trials",
        Field::Episodes => "episodes",
        Field::Seed => "seed",
        Field::Start => "train",
    }
}

impl TrainScreen {
    fn render_form(&self, training: &Training, area: Rect, buf: &mut Buffer) {
        let block = Block::bordered()
            .border_style(THEME.border)
            .title(Span::styled(" Train: set up ", THEME.title));
        let inner = block.inner(area);
        block.render(area, buf);
        let e = &training.config.experiment;
        let mut lines = vec![Line::default()];
        for f in FIELDS {
            let focused = f == self.focus;
            let value_style = if focused { THEME.selected } else { THEME.text };
            let mut spans = vec![Span::styled(format!("{:>14}   ", field_name(f)), THEME.dim)];
            match f {
                Field::Spaces => spans.extend(self.space_toggles(&training.config, focused)),
                Field::Schedule => {
                    let schedule = training.config.learner.schedule;
                    spans.push(Span::styled(
                        format!(" {} ", schedule_name(schedule)),
                        value_style,
                    ));
                    spans.push(Span::styled(
                        format!("  {}", schedule_means(schedule)),
                        THEME.dim,
                    ));
                }
                Field::Trials => spans.push(Span::styled(format!(" {} ", e.trials), value_style)),
                Field::Episodes => {
                    spans.push(Span::styled(format!(" {} ", e.episodes), value_style))
                }
                Field::Seed => spans.push(Span::styled(format!(" {} ", e.seed), value_style)),
                Field::Start => spans.push(Span::styled(" press Enter ", value_style)),
            }
            lines.push(Line::from(spans));
        }
        let agents = e.spaces.len() as u64 * u64::from(e.trials);
        lines.push(Line::default());
        lines.push(Line::styled(
            format!(
                "   {} · {} episodes in all, on {} worker threads (one per core)",
                agents_count(agents),
                agents * u64::from(e.episodes),
                training.threads
            ),
            THEME.text,
        ));
        // Each value wrapped under itself, right of its name.
        let room = (inner.width as usize).saturating_sub(SETTING_NAME).max(16);
        for (what, value) in settings(&training.config) {
            for (i, part) in wrap_words(&value, room).into_iter().enumerate() {
                let name = if i == 0 { what } else { "" };
                lines.push(Line::from(vec![
                    Span::styled(format!("   {name:<w$}", w = SETTING_NAME - 3), THEME.dim),
                    Span::styled(part, THEME.text),
                ]));
            }
        }
        if let Some(error) = &training.error {
            lines.push(Line::default());
            lines.push(Line::styled(format!("   {error}"), THEME.error));
        }
        let free = (inner.height as usize).saturating_sub(lines.len() + 2);
        lines.extend(saved_files(training, free, inner.width as usize));
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .render(inner, buf);
    }

    /// `1 2 [3] … [full]`: chosen spaces bracketed in their colour, the cursor
    /// highlighted while the row has the focus.
    fn space_toggles(&self, config: &ExperimentConfig, focused: bool) -> Vec<Span<'static>> {
        Space::all()
            .into_iter()
            .enumerate()
            .map(|(i, space)| {
                let chosen = config.experiment.spaces.contains(&space);
                let name = space.to_string();
                let text = if chosen {
                    format!("[{name}]")
                } else {
                    format!(" {name} ")
                };
                let style = if focused && i == self.space_cursor {
                    THEME.selected
                } else if chosen {
                    Style::new().fg(space_color(space))
                } else {
                    THEME.dim
                };
                Span::styled(text, style)
            })
            .collect()
    }
}

/// `fixed` or `iterative n → n+1`.
fn schedule_name(schedule: Schedule) -> &'static str {
    match schedule {
        Schedule::Fixed => "fixed",
        Schedule::Iterative => "iterative n → n+1",
    }
}

fn schedule_means(schedule: Schedule) -> &'static str {
    match schedule {
        Schedule::Fixed => "all k components from the first episode",
        Schedule::Iterative => "1 component first, one more at each switch",
    }
}

/// What else a session is set to: where its basis comes from, its episodes, its
/// learner.
fn settings(config: &ExperimentConfig) -> Vec<(&'static str, String)> {
    let p = &config.episode;
    let levels = match &p.level_file {
        Some(path) => format!("the level file {}", path.display()),
        None => format!(
            "generated {} levels, difficulty {}",
            p.theme.name(),
            p.difficulty
        ),
    };
    let modes: Vec<&str> = p.modes.iter().map(|m| m.name()).collect();
    let limit = match p.time_limit {
        0 => "no time limit".to_string(),
        t => format!("{t}-tick limit"),
    };
    let l = &config.learner;
    let grid = match l.discretization {
        Discretization::Grid { bins } => format!("grid of {bins} bins"),
        Discretization::Tiles { tilings, bins } => format!("{tilings} tilings of {bins} bins"),
    };
    let demos = match config.pca.demos.as_slice() {
        [] => "the built-in demonstrations".to_string(),
        files => format!("{} demonstration files", files.len()),
    };
    vec![
        (
            "PCA",
            format!(
                "fitted on {demos}, {} scaling (chosen on the PCA screen)",
                config.pca.scaling.name()
            ),
        ),
        (
            "episodes",
            format!("{levels}; {}; {limit}", modes.join(", ")),
        ),
        (
            "learner",
            format!(
                "Q(λ) α {} γ {} λ {} ε {}, {grid}",
                l.alpha, l.gamma, l.lambda, l.epsilon
            ),
        ),
    ]
}

/// `███░░░`, `fraction` of `width` filled.
fn bar(fraction: f64, width: u16) -> String {
    let filled =
        ((fraction.clamp(0.0, 1.0) * f64::from(width)).round() as usize).min(width as usize);
    format!(
        "{}{}",
        "█".repeat(filled),
        "░".repeat(width as usize - filled)
    )
}

/// `m:ss`, or `h:mm:ss` past an hour.
fn clock_time(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    if s >= 3600 {
        format!("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
    } else {
        format!("{}:{:02}", s / 60, s % 60)
    }
}

fn state_of(run: &Run) -> (&'static str, Style) {
    match &run.saving {
        Saving::Done(_) if run.stopping => ("stopped", THEME.dim),
        Saving::Done(_) => ("finished", THEME.good),
        Saving::Writing(_) => ("saving…", THEME.dim),
        Saving::NotYet if run.stopping => ("stopping…", THEME.dim),
        Saving::NotYet if run.session.paused() => ("PAUSED", THEME.paused),
        Saving::NotYet => ("training", THEME.good),
    }
}

fn render_run(run: &Run, area: Rect, buf: &mut Buffer) {
    let (state, state_style) = state_of(run);
    // Cut short, rather than clipped, where the state would cover it: a clipped seed
    // would read as another seed.
    let room = (area.width as usize).saturating_sub(state.chars().count() + 14);
    let about = ellipsize(&Training::describe(&run.config), room);
    let block = Block::bordered()
        .border_style(THEME.border)
        .title(Span::styled(format!(" Train: {about} "), THEME.title))
        .title_top(Line::styled(format!(" {state} "), state_style).right_aligned());
    let inner = block.inner(area);
    block.render(area, buf);
    let agents = run.stats.agents.len() as u16;
    let saved_rows = if matches!(run.saving, Saving::Done(_)) {
        3
    } else {
        0
    };
    let [progress, header, rows, chart, saved] = inner.layout(&Layout::vertical([
        Constraint::Length(1),
        Constraint::Length(1),
        Constraint::Max(agents.min(12)),
        Constraint::Min(6),
        Constraint::Length(saved_rows),
    ]));
    let seconds = run.clock.seconds(run.now);
    let (done, remaining) = (run.stats.done(), run.stats.remaining());
    let total = done + remaining;
    let rate = if seconds > 0.0 {
        done as f64 / seconds
    } else {
        0.0
    };
    let eta = if remaining == 0 {
        "done".to_string()
    } else if rate > 0.0 && !run.stopping {
        clock_time(remaining as f64 / rate)
    } else {
        "–".to_string()
    };
    let fraction = if total == 0 {
        1.0
    } else {
        done as f64 / total as f64
    };
    let mut spans = vec![
        Span::styled(format!("{:>3.0}%  ", 100.0 * fraction), THEME.text),
        Span::styled(format!("{done}/{total} episodes"), THEME.text),
        Span::styled(format!(" · {rate:.0}/s · ETA {eta}"), THEME.dim),
        Span::styled(
            format!(
                " · {} on {} thread{}",
                clock_time(seconds),
                run.threads,
                if run.threads == 1 { "" } else { "s" }
            ),
            THEME.dim,
        ),
    ];
    // The bar takes what the numbers leave, so that they fit a narrow terminal.
    let numbers: usize = spans.iter().map(Span::width).sum();
    let width = (inner.width as usize)
        .saturating_sub(numbers + 2)
        .clamp(8, 24);
    spans.insert(
        0,
        Span::styled(format!(" {} ", bar(fraction, width as u16)), THEME.title),
    );
    Line::from(spans).render(progress, buf);
    let iterative = run.config.learner.schedule == Schedule::Iterative;
    let columns = Columns::fit(inner.width, iterative);
    Line::styled(
        format!(
            " {:<8}{:<w$} {:<b$} {:>13}{} {:>9} {:>6} {:>7}{}",
            "agent",
            if columns.spark >= 14 {
                "recent rewards"
            } else {
                "rewards"
            },
            "progress",
            "episodes",
            if columns.rate { "   ep/s" } else { "" },
            "mean 100",
            "wins",
            "states",
            if iterative { "   dims" } else { "" },
            w = columns.spark as usize,
            b = BAR as usize
        ),
        THEME.dim,
    )
    .render(header, buf);
    let shown = run
        .stats
        .agents
        .iter()
        .skip(run.scroll)
        .take(rows.height as usize);
    for (i, a) in shown.enumerate() {
        let row = Rect {
            y: rows.y + i as u16,
            height: 1,
            ..rows
        };
        agent_row(a, run, &columns, seconds, row, buf);
    }
    let window = run.stats.window;
    let mut chart_title = vec![Span::styled(
        format!(" mean reward per {window} episodes, ± 1 s.e. over trials "),
        THEME.title,
    )];
    if iterative {
        chart_title.push(Span::styled(
            format!("· {SWITCH_SYMBOL} one component more "),
            THEME.title,
        ));
    }
    let chart_block = Block::bordered()
        .border_style(THEME.border)
        .title(Line::from(chart_title));
    let chart_inner = chart_block.inner(chart);
    chart_block.render(chart, buf);
    let curves: Vec<SpaceCurve> = run
        .stats
        .spaces()
        .into_iter()
        .map(|space| SpaceCurve {
            space,
            points: run.stats.curve(space),
            switches: run.stats.switches(space),
        })
        .collect();
    LearningChart {
        curves: &curves,
        episodes: run.stats.episodes,
    }
    .render(chart_inner, buf);
    if let Saving::Done(results) = &run.saving {
        saved_lines(results).render(saved, buf);
    }
}

/// The widths of an agent row's parts that depend on the terminal and the session.
struct Columns {
    spark: u16,
    /// Whether the row has the agent's episodes per second.
    rate: bool,
    /// Whether the row ends with the agent's components.
    dims: bool,
}

impl Columns {
    /// The sparkline takes what the numbers leave of `width`, up to [`SPARK`].
    fn fit(width: u16, iterative: bool) -> Columns {
        let rest = ROW_REST + if iterative { DIMS } else { 0 };
        let rate = width >= rest + RATE + MIN_SPARK;
        let rest = rest + if rate { RATE } else { 0 };
        Columns {
            spark: width.saturating_sub(rest).clamp(MIN_SPARK, SPARK),
            rate,
            dims: iterative,
        }
    }
}

fn agent_row(
    a: &AgentStats,
    run: &Run,
    columns: &Columns,
    seconds: f64,
    area: Rect,
    buf: &mut Buffer,
) {
    let [name, spark, rest] = area.layout(&Layout::horizontal([
        Constraint::Length(9),
        Constraint::Length(columns.spark + 1),
        Constraint::Fill(1),
    ]));
    let color = space_color(a.job.space);
    Span::styled(
        format!(" {} t{}", space_name(a.job.space), a.job.trial),
        Style::new().fg(color),
    )
    .render(name, buf);
    if let Some(error) = &a.failed {
        Span::styled(format!("cannot start: {error}"), THEME.error).render(
            Rect {
                width: spark.width + rest.width,
                ..spark
            },
            buf,
        );
        return;
    }
    let recent = a.recent(columns.spark as usize);
    let (lo, hi) = recent
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(l, h), &r| {
            (l.min(r), h.max(r))
        });
    let scaled: Vec<u64> = recent
        .iter()
        .map(|&r| {
            if hi > lo {
                // The lowest still gets the lowest bar, so that no episode is a gap.
                (125.0 + 875.0 * (r - lo) / (hi - lo)) as u64
            } else {
                500
            }
        })
        .collect();
    Sparkline::default()
        .data(&scaled)
        .max(1000)
        .style(Style::new().fg(color))
        .render(
            Rect {
                width: columns.spark,
                ..spark
            },
            buf,
        );
    let episodes = a.played;
    let rate = if seconds > 0.0 {
        episodes as f64 / seconds
    } else {
        0.0
    };
    let fraction = episodes as f64 / f64::from(run.stats.episodes.max(1));
    let mut spans = vec![
        Span::styled(bar(fraction, BAR), Style::new().fg(color)),
        Span::styled(
            format!(
                " {:>13}{} {:>9.1} {:>6} {:>7}",
                format!("{episodes}/{}", run.stats.episodes),
                if columns.rate {
                    format!(" {rate:>6.0}")
                } else {
                    String::new()
                },
                a.recent_mean(100),
                a.wins,
                a.states
            ),
            THEME.text,
        ),
    ];
    if columns.dims {
        // Components now, of k; the full state has no stages.
        let dims = match a.job.space {
            Space::Pca(k) if a.dims > 0 => format!("{}/{k}", a.dims),
            _ => "–".to_string(),
        };
        spans.push(Span::styled(
            format!(" {dims:>w$}", w = DIMS as usize - 1),
            Style::new().fg(color),
        ));
    }
    Line::from(spans).render(rest, buf);
}

/// "1 agent", "4 agents".
/// What the session will save, in the room left (`rows` lines of `width`): the folder,
/// then the agents' names in columns, the last line saying how many more there are.
fn saved_files(training: &Training, rows: usize, width: usize) -> Vec<Line<'static>> {
    let (dir, names) = training.planned_files();
    if rows < 2 || names.is_empty() {
        return Vec::new();
    }
    let mut lines = vec![
        Line::default(),
        Line::from(vec![
            Span::styled(
                format!("   {:<w$}", "saves", w = SETTING_NAME - 3),
                THEME.dim,
            ),
            Span::styled(
                ellipsize(
                    &format!("{}/ (a name already taken gets -2, -3, …)", dir.display()),
                    width.saturating_sub(SETTING_NAME),
                ),
                THEME.text,
            ),
        ]),
    ];
    let cell = names.iter().map(|n| n.chars().count()).max().unwrap_or(0) + 3;
    let columns = (width.saturating_sub(SETTING_NAME) / cell).max(1);
    let room = (rows - 2) * columns;
    let shown = if names.len() <= room {
        names.len()
    } else {
        room.saturating_sub(1)
    };
    let mut cells: Vec<String> = names[..shown].to_vec();
    if shown < names.len() {
        cells.push(format!("… and {} more", names.len() - shown));
    }
    for row in cells.chunks(columns) {
        let text: String = row.iter().map(|c| format!("{c:<cell$}")).collect();
        lines.push(Line::from(vec![
            Span::raw(" ".repeat(SETTING_NAME)),
            Span::styled(text.trim_end().to_string(), THEME.dim),
        ]));
    }
    lines
}

fn agents_count(n: u64) -> String {
    if n == 1 {
        "1 agent".to_string()
    } else {
        format!("{n} agents")
    }
}

/// Where the agents went: the folder, then the file names.
fn saved_lines(results: &[Result<std::path::PathBuf, String>]) -> Paragraph<'static> {
    let ok: Vec<&std::path::PathBuf> = results.iter().filter_map(|r| r.as_ref().ok()).collect();
    let mut lines = Vec::new();
    if let Some(first) = ok.first() {
        let folder = first
            .parent()
            .map_or_else(String::new, |p| p.display().to_string());
        lines.push(Line::from(vec![
            Span::styled(
                format!("saved {} to ", agents_count(ok.len() as u64)),
                THEME.good,
            ),
            Span::styled(format!("{folder}/"), THEME.good),
        ]));
        let names: Vec<String> = ok
            .iter()
            .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
            .collect();
        lines.push(Line::styled(names.join("  "), THEME.text));
    } else if results.is_empty() {
        lines.push(Line::styled(
            "no agent trained an episode: nothing saved",
            THEME.dim,
        ));
    }
    for e in results.iter().filter_map(|r| r.as_ref().err()) {
        lines.push(Line::styled(format!("not saved: {e}"), THEME.error));
    }
    Paragraph::new(lines)
        .wrap(Wrap { trim: false })
        .block(Block::new().padding(Padding::horizontal(1)))
}
