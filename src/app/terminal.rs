//! The terminal's set-up and tear-down: raw mode and the alternate screen (ratatui's
//! `init`/`restore`), plus the kitty keyboard flags that make key releases visible.
//! Whatever way the app ends — quit, error, panic, Ctrl-C — the terminal is put back.

use std::io::{self, stdout};

use ratatui::DefaultTerminal;
use ratatui::crossterm::event::{
    KeyboardEnhancementFlags, PopKeyboardEnhancementFlags, PushKeyboardEnhancementFlags,
};
use ratatui::crossterm::execute;
use ratatui::crossterm::terminal::supports_keyboard_enhancement;

use super::input::InputMode;

/// How to find out whether key releases will be reported.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum InputChoice {
    /// Ask the terminal (Windows consoles always report releases).
    #[default]
    Auto,
    /// Use the kitty keyboard protocol even if the terminal does not say it has it.
    Kitty,
    /// Guess releases from auto-repeat.
    Legacy,
}

/// Report releases and repeats, for every key including plain letters and Space.
const FLAGS: KeyboardEnhancementFlags = KeyboardEnhancementFlags::DISAMBIGUATE_ESCAPE_CODES
    .union(KeyboardEnhancementFlags::REPORT_EVENT_TYPES)
    .union(KeyboardEnhancementFlags::REPORT_ALL_KEYS_AS_ESCAPE_CODES);

/// The terminal while the app runs; dropping it restores the terminal.
pub struct Session {
    pub terminal: DefaultTerminal,
    pub input: InputMode,
    flags_pushed: bool,
}

impl Session {
    pub fn start(choice: InputChoice) -> io::Result<Session> {
        // Installs a panic hook that restores the terminal, then enters raw mode and
        // the alternate screen.
        let terminal = ratatui::try_init()?;
        let exact = match choice {
            InputChoice::Kitty => true,
            InputChoice::Legacy => false,
            InputChoice::Auto => cfg!(windows) || supports_keyboard_enhancement().unwrap_or(false),
        };
        // Windows consoles report releases without any flags.
        let flags_pushed = exact && !cfg!(windows);
        let session = Session {
            terminal,
            input: if exact {
                InputMode::Exact
            } else {
                InputMode::Heuristic
            },
            flags_pushed,
        };
        if flags_pushed {
            execute!(stdout(), PushKeyboardEnhancementFlags(FLAGS))?;
        }
        // ratatui's hook restores the terminal, then prints the panic. Only a panic of
        // this (the drawing) thread ends the app: a training worker's panic is caught and
        // shown as its job's failure, and must leave the screen alone. The alternate
        // screen has its own keyboard-flag stack: pop it first, before the screen is left.
        let restore = std::panic::take_hook();
        let ui = std::thread::current().id();
        std::panic::set_hook(Box::new(move |info| {
            if std::thread::current().id() != ui {
                return;
            }
            if flags_pushed {
                let _ = execute!(stdout(), PopKeyboardEnhancementFlags);
            }
            restore(info);
        }));
        Ok(session)
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        // A panic has restored the terminal in its hook already.
        if std::thread::panicking() {
            return;
        }
        if self.flags_pushed {
            let _ = execute!(stdout(), PopKeyboardEnhancementFlags);
        }
        let _ = self.terminal.show_cursor();
        ratatui::restore();
    }
}
