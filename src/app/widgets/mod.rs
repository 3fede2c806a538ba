//! Widgets shared by the screens.

pub mod hud;
pub mod key_hints;
pub mod minimap;
pub mod popup;
pub mod world_view;
