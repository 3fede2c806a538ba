//! Colours and styles: one constant for the interface, one palette per level theme
//! for the world.

use ratatui::style::{Color, Modifier, Style};

use crate::engine::Theme as LevelTheme;

/// The interface's styles.
pub struct Theme {
    pub title: Style,
    pub text: Style,
    pub dim: Style,
    pub selected: Style,
    pub error: Style,
    pub good: Style,
    pub recording: Style,
    pub paused: Style,
    pub border: Style,
    pub key: Style,
    pub key_desc: Style,
    pub hint_bar: Style,
}

pub const THEME: Theme = Theme {
    title: Style::new()
        .fg(Color::Rgb(252, 188, 60))
        .add_modifier(Modifier::BOLD),
    text: Style::new().fg(Color::Rgb(220, 220, 220)),
    dim: Style::new().fg(Color::Rgb(130, 130, 130)),
    selected: Style::new()
        .fg(Color::Rgb(20, 20, 20))
        .bg(Color::Rgb(252, 188, 60))
        .add_modifier(Modifier::BOLD),
    error: Style::new().fg(Color::Rgb(255, 110, 90)),
    good: Style::new().fg(Color::Rgb(120, 220, 120)),
    recording: Style::new()
        .fg(Color::Rgb(255, 70, 70))
        .add_modifier(Modifier::BOLD),
    paused: Style::new()
        .fg(Color::Rgb(20, 20, 20))
        .bg(Color::Rgb(120, 200, 255))
        .add_modifier(Modifier::BOLD),
    border: Style::new().fg(Color::Rgb(100, 110, 140)),
    key: Style::new()
        .fg(Color::Rgb(20, 20, 20))
        .bg(Color::Rgb(170, 180, 200)),
    key_desc: Style::new().fg(Color::Rgb(170, 180, 200)),
    hint_bar: Style::new().bg(Color::Rgb(30, 32, 40)),
};

/// Colours of the level's scenery.
#[derive(Copy, Clone, Debug)]
pub struct Palette {
    pub sky: Color,
    pub ground: Color,
    /// The lit rim of ground: its top surface and sides.
    pub ground_rim: Color,
    pub grass: Color,
    pub brick: Color,
    pub brick_light: Color,
    pub block: Color,
    pub block_light: Color,
    /// Outside the map, left or right of it.
    pub void: Color,
}

const OVERGROUND: Palette = Palette {
    sky: Color::Rgb(92, 148, 252),
    ground: Color::Rgb(168, 84, 36),
    ground_rim: Color::Rgb(228, 148, 92),
    grass: Color::Rgb(40, 176, 40),
    brick: Color::Rgb(176, 64, 24),
    brick_light: Color::Rgb(232, 124, 72),
    block: Color::Rgb(156, 92, 56),
    block_light: Color::Rgb(220, 160, 112),
    void: Color::Rgb(36, 40, 60),
};

const UNDERGROUND: Palette = Palette {
    sky: Color::Rgb(8, 8, 16),
    ground: Color::Rgb(0, 104, 124),
    ground_rim: Color::Rgb(88, 184, 204),
    grass: Color::Rgb(88, 184, 204),
    brick: Color::Rgb(0, 88, 120),
    brick_light: Color::Rgb(60, 160, 200),
    block: Color::Rgb(0, 80, 96),
    block_light: Color::Rgb(80, 160, 176),
    void: Color::Rgb(30, 30, 40),
};

const CASTLE: Palette = Palette {
    sky: Color::Rgb(12, 12, 12),
    ground: Color::Rgb(112, 112, 112),
    ground_rim: Color::Rgb(184, 184, 184),
    grass: Color::Rgb(184, 184, 184),
    brick: Color::Rgb(96, 96, 96),
    brick_light: Color::Rgb(168, 168, 168),
    block: Color::Rgb(100, 100, 100),
    block_light: Color::Rgb(176, 176, 176),
    void: Color::Rgb(36, 30, 30),
};

pub fn palette(theme: LevelTheme) -> Palette {
    match theme {
        LevelTheme::Overground => OVERGROUND,
        LevelTheme::Underground => UNDERGROUND,
        LevelTheme::Castle => CASTLE,
    }
}

/// Colours shared by every level theme: blocks, pipes, cannons, creatures.
pub mod colors {
    use ratatui::style::Color;

    pub const QUESTION: Color = Color::Rgb(252, 188, 60);
    pub const QUESTION_MARK: Color = Color::Rgb(136, 64, 0);
    pub const QUESTION_SHADE: Color = Color::Rgb(200, 120, 20);
    pub const USED: Color = Color::Rgb(136, 88, 56);
    pub const USED_SHADE: Color = Color::Rgb(96, 56, 32);
    pub const COIN: Color = Color::Rgb(252, 200, 40);
    pub const COIN_SHINE: Color = Color::Rgb(255, 248, 200);
    /// Outlines and shade under blocks.
    pub const SHADOW: Color = Color::Rgb(40, 24, 16);
    pub const PIPE: Color = Color::Rgb(24, 160, 24);
    pub const PIPE_LIGHT: Color = Color::Rgb(140, 220, 60);
    pub const PIPE_DARK: Color = Color::Rgb(0, 88, 0);
    pub const PLATFORM: Color = Color::Rgb(252, 152, 56);
    pub const PLATFORM_BACK: Color = Color::Rgb(200, 168, 120);
    pub const CANNON: Color = Color::Rgb(40, 40, 44);
    pub const CANNON_LIGHT: Color = Color::Rgb(150, 150, 160);
    pub const CANNON_NECK: Color = Color::Rgb(90, 70, 60);
    pub const POLE: Color = Color::Rgb(220, 220, 220);
    pub const FLAG: Color = Color::Rgb(40, 200, 60);
    /// The expert's planned path: a colour no tile or sprite uses.
    pub const PLAN: Color = Color::Rgb(255, 40, 220);

    pub const MARIO_RED: Color = Color::Rgb(220, 30, 30);
    pub const MARIO_BLUE: Color = Color::Rgb(40, 70, 220);
    pub const MARIO_SKIN: Color = Color::Rgb(252, 196, 140);
    pub const MARIO_HAIR: Color = Color::Rgb(110, 60, 20);
    pub const FIRE_WHITE: Color = Color::Rgb(252, 252, 252);

    pub const GOOMBA: Color = Color::Rgb(160, 76, 28);
    pub const GOOMBA_FEET: Color = Color::Rgb(60, 28, 8);
    pub const WING: Color = Color::Rgb(252, 252, 252);
    pub const KOOPA_GREEN: Color = Color::Rgb(0, 184, 0);
    pub const KOOPA_RED: Color = Color::Rgb(228, 48, 32);
    pub const KOOPA_SKIN: Color = Color::Rgb(252, 220, 100);
    pub const SPIKY: Color = Color::Rgb(216, 40, 24);
    pub const SPIKES: Color = Color::Rgb(252, 252, 220);
    pub const FLOWER_HEAD: Color = Color::Rgb(232, 40, 40);
    pub const FLOWER_LIPS: Color = Color::Rgb(252, 252, 252);
    pub const FLOWER_STEM: Color = Color::Rgb(40, 168, 40);
    pub const BULLET: Color = Color::Rgb(24, 24, 24);
    pub const BULLET_EYE: Color = Color::Rgb(252, 252, 252);
    pub const FIREBALL: Color = Color::Rgb(252, 140, 20);
    pub const MUSHROOM: Color = Color::Rgb(228, 40, 24);
    pub const MUSHROOM_STEM: Color = Color::Rgb(252, 228, 180);
    pub const ONE_UP: Color = Color::Rgb(40, 184, 40);
    pub const FIRE_FLOWER: Color = Color::Rgb(252, 120, 20);
    pub const FIRE_FLOWER_STEM: Color = Color::Rgb(40, 168, 40);
}
