//! The bar at the bottom of every screen: the keys that work there.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::app::theme::THEME;

/// Key and what it does, e.g. `("Enter", "start")`.
pub type Hint = (&'static str, &'static str);

pub struct KeyHints<'a>(pub &'a [Hint]);

impl Widget for KeyHints<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        buf.set_style(area, THEME.hint_bar);
        let mut spans = Vec::with_capacity(self.0.len() * 3);
        for (key, what) in self.0 {
            spans.push(Span::styled(format!(" {key} "), THEME.key));
            spans.push(Span::styled(format!(" {what}  "), THEME.key_desc));
        }
        Line::from(spans).render(area, buf);
    }
}
