//! The values of the 12 actions in a state, as bars from the lowest value to the
//! highest, the action the agent takes marked and in its own colour.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::app::theme::THEME;
use crate::learn::actions::{ACTION_NAMES, N_ACTIONS};

/// The bar of the action taken.
pub const CHOSEN: Color = Color::Rgb(120, 220, 120);
/// The bars of the others.
pub const OTHER: Color = Color::Rgb(90, 110, 160);

/// Columns for the mark and the action names.
const NAMES: u16 = 18;
/// Columns for the values.
const VALUES: u16 = 9;

pub struct QValues<'a> {
    pub values: &'a [f64; N_ACTIONS],
    pub chosen: usize,
}

impl Widget for QValues<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (lo, hi) = self
            .values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                (l.min(v), h.max(v))
            });
        let width = area.width.saturating_sub(NAMES + VALUES);
        for (a, &v) in self.values.iter().enumerate().take(area.height as usize) {
            let chosen = a == self.chosen;
            // The lowest value gets no bar; all equal, none does.
            let share = if hi > lo { (v - lo) / (hi - lo) } else { 0.0 };
            let cells = (share * f64::from(width)).round() as usize;
            let (mark, name_style, color) = if chosen {
                ("▶ ", THEME.title, CHOSEN)
            } else {
                ("  ", THEME.text, OTHER)
            };
            Line::from(vec![
                Span::styled(mark, name_style),
                Span::styled(
                    format!("{:<w$}", ACTION_NAMES[a], w = NAMES as usize - 2),
                    name_style,
                ),
                Span::styled(
                    format!("{:<w$}", "█".repeat(cells), w = width as usize),
                    Style::new().fg(color),
                ),
                Span::styled(format!("{v:>w$.2}", w = VALUES as usize), name_style),
            ])
            .render(
                Rect {
                    y: area.y + a as u16,
                    height: 1,
                    ..area
                },
                buf,
            );
        }
    }
}
