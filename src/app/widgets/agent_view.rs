//! What an agent makes of the moment: the 9 features, their projection onto its k
//! components (for identity, the 9 scaled) and the discrete cell they fall in, whether
//! training ever saw this state, and the values of the actions with the one it takes.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use super::q_values::QValues;
use crate::app::theme::THEME;
use crate::learn::actions::N_ACTIONS;
use crate::learn::agent::{StateSpace, Thought};
use crate::learn::features::{FEATURE_NAMES, Features, N_FEATURES};

/// Columns the panel wants, borders included.
pub const WIDTH: u16 = 44;
/// Rows it needs, borders included, one part above the other.
pub const HEIGHT: u16 = 25;
/// Columns of the action values and of the features, each, beside each other.
const SIDE_WIDTH: u16 = 36;

pub struct AgentView<'a> {
    pub space: &'a StateSpace,
    pub features: &'a Features,
    pub thought: &'a Thought,
    pub action: usize,
}

impl Widget for AgentView<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let block = Block::bordered()
            .border_style(THEME.border)
            .title(Span::styled(" what the agent sees ", THEME.title));
        let inner = block.inner(area);
        block.render(area, buf);
        let half = N_FEATURES.div_ceil(2);
        let (features_rows, state_rows) = (half as u16 + 1, 4);
        // Too short for all four one above the other (a small terminal, where the panel
        // takes the world's place): the action values go beside the rest.
        let (left, right) = if inner.height < features_rows + state_rows + 1 + N_ACTIONS as u16
            && inner.width >= 2 * SIDE_WIDTH
        {
            let [left, right] = inner.layout(&Layout::horizontal([
                Constraint::Length(WIDTH - 2),
                Constraint::Fill(1),
            ]));
            (left, right)
        } else {
            let [left, right] = inner.layout(&Layout::vertical([
                Constraint::Length(features_rows + state_rows),
                Constraint::Fill(1),
            ]));
            (left, right)
        };
        let [features, state] = left.layout(&Layout::vertical([
            Constraint::Length(features_rows),
            Constraint::Length(state_rows),
        ]));
        let [q_title, q] = right.layout(&Layout::vertical([
            Constraint::Length(1),
            Constraint::Length(N_ACTIONS as u16),
        ]));
        let cell = |j: usize| {
            vec![
                Span::styled(format!("{:<14}", FEATURE_NAMES[j]), THEME.dim),
                Span::styled(format!("{:>4}   ", self.features.0[j]), THEME.text),
            ]
        };
        let mut lines = vec![Line::styled("features", THEME.title)];
        for r in 0..half {
            let mut spans = cell(r);
            if r + half < N_FEATURES {
                spans.extend(cell(r + half));
            }
            lines.push(Line::from(spans));
        }
        Paragraph::new(lines).render(features, buf);

        let t = self.thought;
        let binned = |what: String| {
            let values: Vec<String> = t.projected.iter().map(|v| format!("{v:.2}")).collect();
            let cell: Vec<String> = t.cell.iter().map(u32::to_string).collect();
            vec![
                Line::from(vec![
                    Span::styled(what, THEME.dim),
                    Span::styled(values.join(" "), THEME.text),
                ]),
                Line::from(vec![
                    Span::styled("cell ", THEME.dim),
                    Span::styled(format!("[{}]", cell.join(", ")), THEME.text),
                ]),
            ]
        };
        let mut lines = match self.space {
            StateSpace::Full => vec![Line::styled(
                "full state: the 9 features are the state",
                THEME.dim,
            )],
            StateSpace::Pca { k, .. } => binned(format!("projected (k={k}) ")),
            StateSpace::Identity { .. } => binned("identity: the 9 scaled ".into()),
        };
        lines.push(if t.visited {
            Line::styled("✓ this state was seen in training", THEME.good)
        } else {
            Line::styled("✗ never seen in training: values are 0", THEME.error)
        });
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .render(state, buf);
        Line::styled("action values (▶ the one taken)", THEME.title).render(q_title, buf);
        QValues {
            values: &t.values,
            chosen: self.action,
        }
        .render(q, buf);
    }
}
