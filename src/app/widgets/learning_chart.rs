//! The mean learning curve of each state space, ± one standard error over its trials,
//! on shared axes: one colour per space, the error band in a darker shade of it.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Span;
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, LegendPosition, Widget};

use crate::app::theme::THEME;
use crate::app::train_stats::CurvePoint;
use crate::experiment::Space;

/// k = 1…9, then the full state.
const COLORS: [(u8, u8, u8); 10] = [
    (255, 120, 120),
    (252, 188, 60),
    (240, 240, 100),
    (120, 220, 120),
    (100, 220, 220),
    (120, 170, 255),
    (190, 140, 255),
    (255, 140, 220),
    (200, 200, 200),
    (255, 255, 255),
];

/// A state space's colour in charts and lists.
pub fn space_color(space: Space) -> Color {
    let (r, g, b) = COLORS[match space {
        Space::Pca(k) => k.clamp(1, 9) - 1,
        Space::Full => 9,
    }];
    Color::Rgb(r, g, b)
}

fn band_color(space: Space) -> Color {
    match space_color(space) {
        Color::Rgb(r, g, b) => Color::Rgb(r / 5 * 2, g / 5 * 2, b / 5 * 2),
        other => other,
    }
}

/// Short name: `k4` or `full`.
pub fn space_name(space: Space) -> String {
    match space {
        Space::Full => "full".into(),
        Space::Pca(k) => format!("k{k}"),
    }
}

pub struct LearningChart<'a> {
    pub curves: &'a [(Space, Vec<CurvePoint>)],
    /// Episodes per trial: the x axis runs to it.
    pub episodes: u32,
}

impl Widget for LearningChart<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let points = self.curves.iter().flat_map(|(_, c)| c);
        let (lo, hi) = points.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.mean - p.stderr), hi.max(p.mean + p.stderr))
        });
        if lo > hi {
            Span::styled(
                " the curves start after the first window of episodes",
                THEME.dim,
            )
            .render(area, buf);
            return;
        }
        // A flat curve still gets a visible range.
        let pad = ((hi - lo) * 0.05).max(1.0);
        let (lo, hi) = (lo - pad, hi + pad);
        let series = |f: fn(&CurvePoint) -> f64| -> Vec<Vec<(f64, f64)>> {
            self.curves
                .iter()
                .map(|(_, c)| c.iter().map(|p| (f64::from(p.episode), f(p))).collect())
                .collect()
        };
        let (means, below, above) = (
            series(|p| p.mean),
            series(|p| p.mean - p.stderr),
            series(|p| p.mean + p.stderr),
        );
        let line = |data, color| {
            Dataset::default()
                .marker(Marker::Braille)
                .graph_type(GraphType::Line)
                .style(Style::new().fg(color))
                .data(data)
        };
        let mut datasets = Vec::new();
        // Bands first, so that the means are drawn over them.
        for (i, (space, _)) in self.curves.iter().enumerate() {
            datasets.push(line(&below[i], band_color(*space)));
            datasets.push(line(&above[i], band_color(*space)));
        }
        for (i, (space, _)) in self.curves.iter().enumerate() {
            datasets.push(line(&means[i], space_color(*space)).name(space_name(*space)));
        }
        let x_max = f64::from(self.episodes.max(1));
        Chart::new(datasets)
            .x_axis(
                Axis::default()
                    .bounds([0.0, x_max])
                    .style(THEME.dim)
                    .labels([
                        "0".to_string(),
                        format!("{}", self.episodes / 2),
                        format!("{} episodes", self.episodes),
                    ]),
            )
            .y_axis(Axis::default().bounds([lo, hi]).style(THEME.dim).labels([
                format!("{lo:.0}"),
                format!("{:.0}", (lo + hi) / 2.0),
                format!("{hi:.0}"),
            ]))
            // Curves rise from the bottom left: the bottom right stays clear longest.
            .legend_position(Some(LegendPosition::BottomRight))
            .hidden_legend_constraints((
                ratatui::layout::Constraint::Ratio(1, 3),
                ratatui::layout::Constraint::Ratio(1, 2),
            ))
            .render(area, buf);
    }
}
