//! One module per screen: its state, its keys and how it draws (`impl Widget for &State`).

pub mod help;
pub mod levels;
pub mod menu;
pub mod play;
pub mod setup;

use crate::app::choice::PlayChoices;

/// What a screen asks the app to do after a key.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    None,
    /// Back to the menu.
    Back,
    Quit,
    OpenLevels,
    /// Set up a play, starting from these choices.
    OpenSetup(PlayChoices),
    Play(PlayChoices),
}
