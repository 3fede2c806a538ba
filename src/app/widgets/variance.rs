//! The share of the variance each principal component explains, as bars, with the
//! cumulative share as a dotted line over them (a scree plot); the first k components
//! bright, the rest dim.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::widgets::Widget;

use crate::app::theme::THEME;
use crate::learn::features::N_FEATURES;

/// The colour of the bars of the components kept.
pub const KEPT: Color = Color::Rgb(252, 188, 60);
/// The colour of the cumulative dots.
pub const CUMULATIVE: Color = Color::Rgb(120, 200, 255);

pub struct VarianceChart<'a> {
    /// Each component's share, in [0, 1], by decreasing variance.
    pub explained: &'a [f64; N_FEATURES],
    pub k: usize,
}

/// Columns left of the bars, for the axis labels.
const AXIS: u16 = 5;
/// Eighths of a cell, bottom up.
const EIGHTHS: [char; 8] = ['▁', '▂', '▃', '▄', '▅', '▆', '▇', '█'];

impl Widget for VarianceChart<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        // Two rows under the plot: the component's name and its share.
        if area.width <= AXIS + N_FEATURES as u16 || area.height < 4 {
            return;
        }
        let plot_h = area.height - 2;
        let column = (area.width - AXIS) / N_FEATURES as u16;
        let bar_w = column.saturating_sub(2).max(1);
        let (bottom, labels) = (area.y + plot_h - 1, area.y + plot_h);
        for (text, row) in [
            ("100%", area.y),
            (" 50%", area.y + plot_h / 2),
            ("  0%", bottom),
        ] {
            buf.set_string(area.x, row, text, THEME.dim);
        }
        let mut cumulative = 0.0;
        // The last dot drawn, to join the next one to.
        let mut last: Option<(u16, u16)> = None;
        for (c, &share) in self.explained.iter().enumerate() {
            cumulative += share;
            let x0 = area.x + AXIS + c as u16 * column;
            let kept = c < self.k;
            let style = if kept {
                Style::new().fg(KEPT)
            } else {
                THEME.dim
            };
            // Heights in eighths of a cell.
            let height = (share.clamp(0.0, 1.0) * f64::from(plot_h) * 8.0).round() as u16;
            for r in 0..plot_h {
                let filled = height.saturating_sub(r * 8).min(8);
                if filled == 0 {
                    break;
                }
                for x in x0 + 1..x0 + 1 + bar_w {
                    buf[(x, bottom - r)]
                        .set_char(EIGHTHS[filled as usize - 1])
                        .set_style(style);
                }
            }
            // In the gap right of the bar, so that it never hides the bar's top.
            let dot = (
                x0 + column.saturating_sub(1).max(1),
                bottom - (cumulative.clamp(0.0, 1.0) * f64::from(plot_h - 1)).round() as u16,
            );
            if let Some((x1, y1)) = last {
                for x in x1 + 1..dot.0 {
                    let t = f64::from(x - x1) / f64::from(dot.0 - x1);
                    let y = (f64::from(y1) + t * (f64::from(dot.1) - f64::from(y1))).round();
                    buf[(x, y as u16)].set_char('·').set_fg(CUMULATIVE);
                }
            }
            buf[dot].set_char('●').set_fg(CUMULATIVE);
            last = Some(dot);
            let name_style = if kept { THEME.title } else { THEME.dim };
            buf.set_string(x0 + 1, labels, format!("PC{}", c + 1), name_style);
            buf.set_string(
                x0 + 1,
                labels + 1,
                format!("{:.0}%", 100.0 * share),
                THEME.dim,
            );
        }
    }
}
