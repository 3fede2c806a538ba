//! The mean learning curve of each state space, ± one standard error over its trials,
//! on shared axes: one colour per space, the error band in a darker shade of it, and
//! under the iterative schedule a mark on the curve where a trial switched to one more
//! component.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, Widget};

use crate::app::theme::THEME;
use crate::app::train_stats::CurvePoint;
use crate::experiment::Space;

/// k = 1…9, identity, then the full state.
const COLORS: [(u8, u8, u8); 11] = [
    (255, 120, 120),
    (252, 188, 60),
    (240, 240, 100),
    (120, 220, 120),
    (100, 220, 220),
    (120, 170, 255),
    (190, 140, 255),
    (255, 140, 220),
    (200, 200, 200),
    (230, 160, 110),
    (255, 255, 255),
];

/// A state space's colour in charts and lists.
pub fn space_color(space: Space) -> Color {
    let (r, g, b) = COLORS[match space {
        Space::Pca(k) => k.clamp(1, 9) - 1,
        Space::Identity => 9,
        Space::Full => 10,
    }];
    Color::Rgb(r, g, b)
}

fn band_color(space: Space) -> Color {
    match space_color(space) {
        Color::Rgb(r, g, b) => Color::Rgb(r / 5 * 2, g / 5 * 2, b / 5 * 2),
        other => other,
    }
}

/// Short name: `k4`, `identity` or `full`.
pub fn space_name(space: Space) -> String {
    match space {
        Space::Pca(k) => format!("k{k}"),
        other => other.to_string(),
    }
}

/// One space's curve and the episodes at which its trials switched.
pub struct SpaceCurve {
    pub space: Space,
    pub points: Vec<CurvePoint>,
    pub switches: Vec<u32>,
}

pub struct LearningChart<'a> {
    pub curves: &'a [SpaceCurve],
    /// Episodes per trial: the x axis runs to it.
    pub episodes: u32,
}

/// How a switch is marked: a whole cell, so that it stands out from the curves' fine
/// Braille dots at any size, in the space's colour so that it says whose switch it was.
const SWITCH_MARKER: Marker = Marker::Block;
/// What [`SWITCH_MARKER`] draws, for the chart's key.
pub const SWITCH_SYMBOL: &str = ratatui::symbols::block::FULL;

/// The curve's height at episode `x`: between its points, on the line joining them;
/// before the first or after the last, that point's.
fn height_at(points: &[CurvePoint], x: u32) -> Option<f64> {
    let after = points.iter().position(|p| p.episode >= x);
    Some(match after {
        None => points.last()?.mean,
        Some(0) => points[0].mean,
        Some(i) => {
            let (a, b) = (points[i - 1], points[i]);
            let t = f64::from(x - a.episode) / f64::from(b.episode - a.episode);
            a.mean + t * (b.mean - a.mean)
        }
    })
}

impl Widget for LearningChart<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let points = self.curves.iter().flat_map(|c| &c.points);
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
        let [key, plot] = area.layout(&Layout::vertical([
            Constraint::Length(1),
            Constraint::Fill(1),
        ]));
        // A flat curve still gets a visible range.
        let pad = ((hi - lo) * 0.05).max(1.0);
        let (lo, hi) = (lo - pad, hi + pad);
        let series = |f: fn(&CurvePoint) -> f64| -> Vec<Vec<(f64, f64)>> {
            self.curves
                .iter()
                .map(|c| {
                    c.points
                        .iter()
                        .map(|p| (f64::from(p.episode), f(p)))
                        .collect()
                })
                .collect()
        };
        let marks: Vec<Vec<(f64, f64)>> = self
            .curves
            .iter()
            .map(|c| {
                c.switches
                    .iter()
                    .filter_map(|&x| Some((f64::from(x), height_at(&c.points, x)?)))
                    .collect()
            })
            .collect();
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
        for (i, c) in self.curves.iter().enumerate() {
            datasets.push(line(&below[i], band_color(c.space)));
            datasets.push(line(&above[i], band_color(c.space)));
        }
        for (i, c) in self.curves.iter().enumerate() {
            datasets.push(line(&means[i], space_color(c.space)).name(space_name(c.space)));
        }
        // The switches over everything.
        for (i, c) in self.curves.iter().enumerate() {
            datasets.push(
                Dataset::default()
                    .marker(SWITCH_MARKER)
                    .graph_type(GraphType::Scatter)
                    .style(Style::new().fg(space_color(c.space)))
                    .data(&marks[i]),
            );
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
            // The legend is a row of its own, above: inside the plot it hides points.
            .legend_position(None)
            .render(plot, buf);
        let legend: Vec<Span> = self
            .curves
            .iter()
            .flat_map(|c| {
                [
                    Span::styled(" ━ ", Style::new().fg(space_color(c.space))),
                    Span::styled(space_name(c.space), THEME.text),
                ]
            })
            .collect();
        Line::from(legend).right_aligned().render(key, buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(means: &[f64]) -> Vec<CurvePoint> {
        means
            .iter()
            .enumerate()
            .map(|(i, &mean)| CurvePoint {
                episode: 10 * (i as u32 + 1),
                mean,
                stderr: 1.0,
            })
            .collect()
    }

    #[test]
    fn a_switch_sits_on_the_line_between_the_points_around_it() {
        let p = points(&[0.0, 10.0, 40.0]);
        assert_eq!(height_at(&p, 15), Some(5.0));
        assert_eq!(height_at(&p, 27), Some(31.0));
        assert_eq!(height_at(&p, 20), Some(10.0));
        // Before the first window ends, and past the last, the nearest point.
        assert_eq!(height_at(&p, 4), Some(0.0));
        assert_eq!(height_at(&p, 38), Some(40.0));
        assert_eq!(height_at(&[], 38), None);
    }

    /// The cells drawn as switch marks in `space`'s colour.
    fn marks(switches: Vec<u32>) -> usize {
        let space = Space::Pca(3);
        let curves = [SpaceCurve {
            space,
            points: points(&[0.0, 10.0, 40.0, 20.0]),
            switches,
        }];
        let area = Rect::new(0, 0, 60, 16);
        let mut buf = Buffer::empty(area);
        LearningChart {
            curves: &curves,
            episodes: 40,
        }
        .render(area, &mut buf);
        buf.content()
            .iter()
            .filter(|c| c.symbol() == SWITCH_SYMBOL && c.fg == space_color(space))
            .count()
    }

    #[test]
    fn each_switch_is_one_mark_in_its_spaces_colour() {
        assert_eq!(marks(vec![]), 0);
        assert_eq!(marks(vec![15]), 1);
        assert_eq!(marks(vec![15, 33]), 2);
    }
}
