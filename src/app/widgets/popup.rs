//! A bordered box of lines centred over whatever is drawn below it.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget};

use crate::app::theme::THEME;

pub struct Popup<'a> {
    pub title: String,
    pub lines: Vec<Line<'a>>,
    /// Width of the box, borders included; cut to the area.
    pub width: u16,
}

impl Widget for Popup<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let height = (self.lines.len() as u16 + 2).min(area.height);
        let [_, mid, _] = area.layout(&Layout::vertical([
            Constraint::Fill(1),
            Constraint::Length(height),
            Constraint::Fill(1),
        ]));
        let [_, popup, _] = mid.layout(&Layout::horizontal([
            Constraint::Fill(1),
            Constraint::Length(self.width.min(area.width)),
            Constraint::Fill(1),
        ]));
        Clear.render(popup, buf);
        Paragraph::new(self.lines)
            .block(
                Block::bordered()
                    .border_style(THEME.border)
                    .title(Span::styled(self.title, THEME.title)),
            )
            .render(popup, buf);
    }
}
