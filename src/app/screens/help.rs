//! The key list: the keys of the screen below it and those that work everywhere.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::app::theme::THEME;
use crate::app::widgets::key_hints::Hint;
use crate::app::widgets::popup::Popup;

/// Keys that work on every screen.
pub const GLOBAL_KEYS: &[Hint] = &[("?", "show / hide this list"), ("Ctrl-C", "quit at once")];

pub const HINTS: &[Hint] = &[("? Esc", "close")];

/// The key list over the screen it belongs to.
pub struct Help {
    pub screen: &'static str,
    pub keys: &'static [Hint],
}

impl Widget for &Help {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let row = |(key, what): &Hint| {
            Line::from(vec![
                Span::styled(format!("{key:>16}  "), THEME.title),
                Span::styled(*what, THEME.text),
            ])
        };
        let mut lines: Vec<Line> = self.keys.iter().map(row).collect();
        lines.push(Line::default());
        lines.extend(GLOBAL_KEYS.iter().map(row));
        Popup {
            title: format!(" keys: {} ", self.screen),
            lines,
            width: 64,
        }
        .render(area, buf);
    }
}
