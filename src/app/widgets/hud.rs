//! The line above the world: what the episode has earned so far and how it is played.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::app::input::InputMode;
use crate::app::theme::THEME;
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
        Line::from(vec![
            Span::styled(" ", THEME.dim),
            Span::styled(self.level.to_string(), THEME.title),
            Span::styled("   input ", THEME.dim),
            Span::styled(input, THEME.text),
            Span::styled("   speed ", THEME.dim),
            Span::styled(format!("{}×", self.speed), THEME.text),
        ])
        .render(second, buf);
    }
}
