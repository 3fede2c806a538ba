//! One module per screen, each behind [`Screen`]: its state, how it draws, its keys,
//! what it plays while in view, and what it asks the app to do next ([`Request`]).
//! A new screen is one file here and the line that opens it.

pub mod help;
pub mod levels;
pub mod menu;
pub mod pca;
pub mod play;
pub mod setup;
pub mod train;
mod train_view;
pub mod watch;
mod watch_view;

use std::any::Any;
use std::time::{Duration, Instant};

use ratatui::buffer::Buffer;
use ratatui::crossterm::event::KeyEvent;
use ratatui::layout::Rect;

use crate::app::context::Context;
use crate::app::widgets::key_hints::Hint;

/// A screen of the app. Everything that outlives it (remembered choices, folders, the
/// training session) is in the [`Context`] it is handed.
pub trait Screen: Any {
    fn about(&self) -> &'static About;
    /// The key-hint bar.
    fn hints(&self, ctx: &Context) -> &'static [Hint];
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer);
    fn on_key(&mut self, key: KeyEvent, ctx: &mut Context, now: Instant) -> Request;
    /// Take what its background work has done and, if it can be seen, play the ticks
    /// that are due; if it cannot (help shown, terminal too small), no ticks are owed.
    fn advance(&mut self, _ctx: &mut Context, _now: Instant, _visible: bool) {}
    /// How long the loop may sleep before it needs the loop again, while it plays.
    fn timeout(&self, _now: Instant) -> Option<Duration> {
        None
    }
    /// Whether files are being read or written for it (the loop then draws often).
    fn busy(&self) -> bool {
        false
    }
    /// Whether key releases and repeats reach it, not only presses.
    fn takes_releases(&self) -> bool {
        false
    }
    /// Whether keys are being typed into a text field (so `?` is text).
    fn typing(&self) -> bool {
        false
    }
    /// Whether it holds a game that waits while the terminal is too small.
    fn holds_game(&self) -> bool {
        false
    }
    /// Another screen replaces it: end what is under way, remember its choices.
    fn leave(&mut self, _ctx: &mut Context) {}
}

impl dyn Screen {
    /// The screen as its own type, if it is one.
    pub fn downcast_ref<T: Screen>(&self) -> Option<&T> {
        (self as &dyn Any).downcast_ref()
    }

    pub fn is<T: Screen>(&self) -> bool {
        self.downcast_ref::<T>().is_some()
    }
}

/// What the app needs to know of a screen whatever its state.
pub struct About {
    /// Its name, in the key list's title.
    pub name: &'static str,
    /// The smallest area it draws in.
    pub min_size: (u16, u16),
    /// Its full key list, for the help.
    pub keys: &'static [Hint],
}

/// Makes the next screen, once the one in view has left.
pub type Opener = Box<dyn FnOnce(&mut Context, Instant) -> Box<dyn Screen>>;

/// What a screen asks the app to do after a key.
pub enum Request {
    None,
    /// Back to the menu.
    Back,
    Quit,
    /// Replace this screen by the one `Opener` makes.
    Open(Opener),
    /// Start training with the session settings in the context (a background job that
    /// goes on behind every screen).
    StartTraining,
}

impl Request {
    pub fn open(opener: impl FnOnce(&mut Context, Instant) -> Box<dyn Screen> + 'static) -> Self {
        Request::Open(Box::new(opener))
    }
}
