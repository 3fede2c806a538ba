//! What the expert does at the moment: the buttons it holds, how far ahead its plan
//! reaches, and how many world copies it simulated to decide.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use crate::app::theme::THEME;
use crate::engine::Buttons;
use crate::learn::expert::HOLD;

pub struct ExpertView<'a> {
    pub buttons: Buttons,
    /// Mario's planned positions, see `Expert::planned_path`.
    pub path: &'a [(f32, f32)],
    pub simulated: u64,
    /// Mario's x now, pixels.
    pub x: f32,
}

impl Widget for ExpertView<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let block = Block::bordered()
            .border_style(THEME.border)
            .title(Span::styled(" what the expert plans ", THEME.title));
        let inner = block.inner(area);
        block.render(area, buf);
        let row = |k: &str, v: String| {
            Line::from(vec![
                Span::styled(format!("{k:<12}"), THEME.dim),
                Span::styled(v, THEME.text),
            ])
        };
        let reach = self.path.last().map_or(self.x, |p| p.0);
        let moves = self.path.len().saturating_sub(1);
        Paragraph::new(vec![
            row("buttons", self.buttons.to_string()),
            row(
                "plan",
                format!("{moves} moves of {HOLD} ticks ahead of the committed ones"),
            ),
            row(
                "reaches",
                format!("x {reach:.0} px ({:+.0})", reach - self.x),
            ),
            row(
                "simulated",
                format!(
                    "{} node{} this tick",
                    self.simulated,
                    if self.simulated == 1 { "" } else { "s" }
                ),
            ),
            Line::default(),
            Line::styled(
                "A* over copies of the world: the dots are where it plans Mario's \
                 feet, one every move.",
                THEME.dim,
            ),
        ])
        .wrap(Wrap { trim: true })
        .render(inner, buf);
    }
}
