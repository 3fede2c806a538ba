//! Widgets shared by the screens.

pub mod agent_view;
pub mod expert_view;
pub mod hud;
pub mod key_hints;
pub mod learning_chart;
pub mod loadings;
pub mod minimap;
pub mod pixel_art;
pub mod popup;
pub mod q_values;
pub mod text;
pub mod variance;
pub mod world_pixels;
pub mod world_view;
