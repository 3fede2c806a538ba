//! The loadings as the paper's Figure 2: features × components, each cell coloured by
//! its weight — red positive, blue negative, stronger the larger — with the weight
//! written in it, as `loadings.svg` draws them.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::widgets::Widget;

use crate::app::theme::THEME;
use crate::learn::features::{FEATURE_NAMES, N_FEATURES};

/// A zero weight.
const NEUTRAL: (u8, u8, u8) = (44, 44, 52);
const POSITIVE: (u8, u8, u8) = (214, 52, 44);
const NEGATIVE: (u8, u8, u8) = (44, 100, 224);

/// Columns for the feature names.
pub const NAMES_WIDTH: u16 = 14;
/// Columns per component.
pub const CELL_WIDTH: u16 = 6;

pub struct LoadingsHeatmap<'a> {
    /// `components[c][f]`: the weight of feature `f` in component `c`.
    pub components: &'a [[f64; N_FEATURES]; N_FEATURES],
    /// Components kept (their names are bright).
    pub k: usize,
}

/// The colour of a cell of weight `w` (in [-1, 1]).
pub fn loading_color(w: f64) -> Color {
    let to = if w >= 0.0 { POSITIVE } else { NEGATIVE };
    let t = w.abs().min(1.0);
    let mix = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * t).round() as u8;
    Color::Rgb(
        mix(NEUTRAL.0, to.0),
        mix(NEUTRAL.1, to.1),
        mix(NEUTRAL.2, to.2),
    )
}

impl Widget for LoadingsHeatmap<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        if area.height < 2 || area.width < NAMES_WIDTH + CELL_WIDTH {
            return;
        }
        let shown = ((area.width - NAMES_WIDTH) / CELL_WIDTH).min(N_FEATURES as u16);
        for c in 0..shown {
            let style = if (c as usize) < self.k {
                THEME.title
            } else {
                THEME.dim
            };
            let x = area.x + NAMES_WIDTH + c * CELL_WIDTH;
            buf.set_string(x, area.y, format!("{:>5} ", format!("PC{}", c + 1)), style);
        }
        let rows = (area.height - 1).min(N_FEATURES as u16);
        for f in 0..rows {
            let y = area.y + 1 + f;
            buf.set_string(area.x, y, FEATURE_NAMES[f as usize], THEME.text);
            for c in 0..shown {
                let w = self.components[c as usize][f as usize];
                let x = area.x + NAMES_WIDTH + c * CELL_WIDTH;
                let fg = if w.abs() >= 0.4 {
                    Color::Rgb(250, 250, 250)
                } else {
                    Color::Rgb(170, 170, 180)
                };
                buf.set_string(
                    x,
                    y,
                    format!("{w:>+5.2} "),
                    Style::new().fg(fg).bg(loading_color(w)),
                );
            }
        }
    }
}
