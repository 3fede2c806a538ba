//! How the Train screen draws: the set-up form, or the session — overall progress, one
//! row per agent (recent rewards as a sparkline, progress, rates, mean reward, wins,
//! states), the mean learning curve of each space, and where the agents were saved.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Padding, Paragraph, Sparkline, Widget, Wrap};

use super::train::{Field, TrainScreen};
use crate::app::theme::THEME;
use crate::app::train_stats::AgentStats;
use crate::app::training::{Run, SPACES, Saving, Training};
use crate::app::widgets::learning_chart::{LearningChart, space_color, space_name};
use crate::experiment::ExperimentConfig;
use crate::learn::discretize::Discretization;

/// Columns of an agent's sparkline.
const SPARK: u16 = 24;
/// Columns of a progress bar in an agent's row.
const BAR: u16 = 10;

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
        for f in [
            Field::Spaces,
            Field::Trials,
            Field::Episodes,
            Field::Seed,
            Field::Start,
        ] {
            let focused = f == self.focus;
            let value_style = if focused { THEME.selected } else { THEME.text };
            let mut spans = vec![Span::styled(format!("{:>14}   ", field_name(f)), THEME.dim)];
            match f {
                Field::Spaces => spans.extend(self.space_toggles(&training.config, focused)),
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
                "   {agents} agents · {} episodes in all, on {} worker threads (one per core)",
                agents * u64::from(e.episodes),
                training.threads
            ),
            THEME.text,
        ));
        for (what, value) in settings(&training.config) {
            lines.push(Line::from(vec![
                Span::styled(format!("   {what:<10}"), THEME.dim),
                Span::styled(value, THEME.text),
            ]));
        }
        if let Some(error) = &training.error {
            lines.push(Line::default());
            lines.push(Line::styled(format!("   {error}"), THEME.error));
        }
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .render(inner, buf);
    }

    /// `1 2 [3] … [full]`: chosen spaces bracketed in their colour, the cursor
    /// highlighted while the row has the focus.
    fn space_toggles(&self, config: &ExperimentConfig, focused: bool) -> Vec<Span<'static>> {
        SPACES
            .iter()
            .enumerate()
            .map(|(i, &space)| {
                let chosen = config.experiment.spaces.contains(&space);
                let name = match space {
                    crate::experiment::Space::Full => "full".to_string(),
                    crate::experiment::Space::Pca(k) => k.to_string(),
                };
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
    let block = Block::bordered()
        .border_style(THEME.border)
        .title(Span::styled(
            format!(" Train: {} ", Training::describe(&run.config)),
            THEME.title,
        ))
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
    Line::from(vec![
        Span::styled(format!(" {} ", bar(fraction, 24)), THEME.title),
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
    ])
    .render(progress, buf);
    Line::styled(
        format!(
            " {:<8}{:<w$} {:<b$} {:>13} {:>6} {:>9} {:>6} {:>7}",
            "agent",
            "recent rewards",
            "progress",
            "episodes",
            "ep/s",
            "mean 100",
            "wins",
            "states",
            w = SPARK as usize,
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
        agent_row(a, run, seconds, row, buf);
    }
    let window = run.stats.window;
    let chart_block = Block::bordered()
        .border_style(THEME.border)
        .title(Span::styled(
            format!(" mean reward per {window} episodes, ± 1 s.e. over trials "),
            THEME.title,
        ));
    let chart_inner = chart_block.inner(chart);
    chart_block.render(chart, buf);
    let curves: Vec<_> = run
        .stats
        .spaces()
        .into_iter()
        .map(|s| (s, run.stats.curve(s)))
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

fn agent_row(a: &AgentStats, run: &Run, seconds: f64, area: Rect, buf: &mut Buffer) {
    let [name, spark, rest] = area.layout(&Layout::horizontal([
        Constraint::Length(9),
        Constraint::Length(SPARK + 1),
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
    let recent = a.recent(SPARK as usize);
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
                width: SPARK,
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
    Line::from(vec![
        Span::styled(bar(fraction, BAR), Style::new().fg(color)),
        Span::styled(
            format!(
                " {:>13} {rate:>6.0} {:>9.1} {:>6} {:>7}",
                format!("{episodes}/{}", run.stats.episodes),
                a.recent_mean(100),
                a.wins,
                a.states
            ),
            THEME.text,
        ),
    ])
    .render(rest, buf);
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
            Span::styled(format!("saved {} agents to ", ok.len()), THEME.good),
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
