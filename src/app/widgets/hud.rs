//! The line above the world: what the episode has earned so far and how it is played.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::app::input::InputMode;
use crate::app::theme::THEME;
use crate::app::widgets::text::ellipsize;
use crate::app::widgets::world_view::Zoom;
use crate::engine::Mode;

/// What the HUD shows.
pub struct Hud<'a> {
    pub level: &'a str,
    pub reward: f64,
    pub coins: u32,
    /// Game-seconds left, if there is a limit.
    pub time_left: Option<u32>,
    pub mode: Mode,
    /// Mario's x in pixels.
    pub x: f32,
    pub recorded: usize,
    pub input: InputMode,
    pub speed: f64,
    /// The world's scale (V).
    pub zoom: Zoom,
    pub paused: bool,
    /// Whether the expert has the controls.
    pub expert: bool,
}

/// The episode so far, as the HUD's first line starts: reward, coins, game-seconds
/// left, Mario's mode and x.
pub fn episode_spans(
    reward: f64,
    coins: u32,
    time_left: Option<u32>,
    mode: Mode,
    x: f32,
) -> Vec<Span<'static>> {
    let time = time_left.map_or_else(|| "∞".to_string(), |t| t.to_string());
    vec![
        Span::styled(" reward ", THEME.dim),
        Span::styled(format!("{reward:<6}"), THEME.text),
        Span::styled(" coins ", THEME.dim),
        Span::styled(format!("{coins:<3}"), THEME.text),
        Span::styled(" time ", THEME.dim),
        Span::styled(format!("{time:<4}"), THEME.text),
        Span::styled(" mode ", THEME.dim),
        Span::styled(format!("{:<6}", mode.name()), THEME.text),
        Span::styled(" x ", THEME.dim),
        Span::styled(format!("{:<6}", x.round() as i32), THEME.text),
    ]
}

/// A name and its value, kept together: a HUD line drops whole pairs that do not fit,
/// never half a value.
pub fn pair(name: &str, value: String) -> Vec<Span<'static>> {
    vec![
        Span::styled(format!(" {name} "), THEME.dim),
        Span::styled(value, THEME.text),
    ]
}

/// `first`, then as many of `more` (in order) as fit in `width` columns.
pub fn fitted_line(
    first: Vec<Span<'static>>,
    more: Vec<Vec<Span<'static>>>,
    width: u16,
) -> Line<'static> {
    let mut spans = first;
    let mut used: usize = spans.iter().map(Span::width).sum();
    for group in more {
        let w: usize = group.iter().map(Span::width).sum();
        if used + w > width as usize {
            break;
        }
        used += w;
        spans.extend(group);
    }
    Line::from(spans)
}

impl Widget for Hud<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let [first, second] = area.layout(&ratatui::layout::Layout::vertical([1, 1]));
        let mut stats = episode_spans(self.reward, self.coins, self.time_left, self.mode, self.x);
        stats.push(Span::styled(
            format!(" ● REC {} states ", self.recorded),
            THEME.recording,
        ));
        if self.expert {
            stats.push(Span::styled(" EXPERT PLAYING ", THEME.selected));
        }
        if self.paused {
            stats.push(Span::styled(" PAUSED ", THEME.paused));
        }
        Line::from(stats).render(first, buf);
        let input = if self.expert {
            "the A* expert (E: take over)"
        } else {
            self.input.describe()
        };
        // The level gives way first: the scale and speed are what keys change here.
        let level_room = (second.width as usize).saturating_sub(30).max(12);
        fitted_line(
            vec![Span::styled(
                format!(" {}", ellipsize(self.level, level_room)),
                THEME.title,
            )],
            vec![
                pair("  speed", format!("{}×", self.speed)),
                pair("  scale", self.zoom.label()),
                pair("  input", input.to_string()),
            ],
            second.width,
        )
        .render(second, buf);
    }
}
