//! One module per screen: its state, its keys and how it draws (`impl Widget for &State`).

pub mod help;
pub mod levels;
pub mod menu;
pub mod pca;
pub mod play;
pub mod setup;
pub mod train;
mod train_view;
pub mod watch;

use std::path::PathBuf;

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
    OpenPca,
    OpenTrain,
    /// The list of saved agents.
    OpenWatch,
    /// Choose a level for the agent saved in this file.
    ChooseWatchLevel(PathBuf),
    /// Watch the agent saved in `agent` play a level.
    Watch {
        agent: PathBuf,
        choices: PlayChoices,
    },
}
