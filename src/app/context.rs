//! What outlives a screen: the remembered choices, the folders, the input mode and the
//! training session, handed to the screen in view.

use std::path::PathBuf;

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind};

use crate::app::choice::PcaChoices;
use crate::app::choice::PlayChoices;
use crate::app::input::InputMode;
use crate::app::training::Training;
use crate::app::widgets::world_view::Zoom;

pub struct Context {
    /// The last choices made, offered again by the next play.
    pub choices: PlayChoices,
    /// The demonstrations and scaling PCA is fitted on, and the k picked.
    pub pca: PcaChoices,
    /// The level and mode agents were last watched on.
    pub watch_choices: PlayChoices,
    /// The training session, which goes on behind every screen.
    pub training: Training,
    pub input: InputMode,
    pub levels_dir: PathBuf,
    pub demos_dir: PathBuf,
    pub pca_dir: PathBuf,
    pub agents_dir: PathBuf,
    /// How large Play, Watch and Levels draw the world; kept for the session (the app
    /// has no settings file).
    pub zoom: Zoom,
}

impl Context {
    /// The key that changes the world's scale, on every screen that draws the world:
    /// `true` if `key` was it.
    pub fn zoom_key(&mut self, key: &KeyEvent) -> bool {
        let hit = key.kind == KeyEventKind::Press && key.code == KeyCode::Char('v');
        if hit {
            self.zoom = self.zoom.next();
        }
        hit
    }
}
