//! The bar at the bottom of every screen: the keys that work there.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::app::theme::THEME;

/// Key and what it does, e.g. `("Enter", "start")`.
pub type Hint = (&'static str, &'static str);

pub struct KeyHints<'a>(pub &'a [Hint]);

/// Columns a hint takes in the bar.
fn width((key, what): &Hint) -> usize {
    key.chars().count() + what.chars().count() + 5
}

/// The hints that fit in `columns`: whole ones, never a cut word. The last two (`?`
/// keys and `Esc` back, on every screen) stay; the ones before them go from the right,
/// since the help lists every key anyway.
pub fn fitting(hints: &[Hint], columns: usize) -> Vec<Hint> {
    let mut kept: Vec<Hint> = hints.to_vec();
    let pinned = 2.min(kept.len());
    while kept.iter().map(width).sum::<usize>() > columns && kept.len() > pinned {
        kept.remove(kept.len() - pinned - 1);
    }
    kept
}

impl Widget for KeyHints<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        buf.set_style(area, THEME.hint_bar);
        let hints = fitting(self.0, area.width as usize);
        let mut spans = Vec::with_capacity(hints.len() * 2);
        for (key, what) in hints {
            spans.push(Span::styled(format!(" {key} "), THEME.key));
            spans.push(Span::styled(format!(" {what}  "), THEME.key_desc));
        }
        Line::from(spans).render(area, buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_narrow_bar_drops_middle_hints_and_keeps_help_and_back() {
        let hints: &[Hint] = &[
            ("P", "pause"),
            ("← →", "tick"),
            ("Home", "rewind"),
            ("?", "keys"),
            ("Esc", "agents"),
        ];
        let all: usize = hints.iter().map(width).sum();
        assert_eq!(fitting(hints, all), hints);
        let kept = fitting(hints, all - 1);
        assert_eq!(kept, [hints[0], hints[1], hints[3], hints[4]]);
        let kept = fitting(hints, 10);
        assert_eq!(kept, [hints[3], hints[4]]);
    }
}
