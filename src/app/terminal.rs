//! The terminal's set-up and tear-down: raw mode and the alternate screen (ratatui's
//! `init`/`restore`), plus the kitty keyboard flags that make key releases visible.
//! Whatever way the app ends — quit, error, a panic of any thread, Ctrl-C — the terminal
//! is put back, and panics are printed after it is.

use std::io::{self, IsTerminal, stdout};
use std::panic::{self, PanicHookInfo};
use std::sync::{Arc, Mutex};

use ratatui::DefaultTerminal;
use ratatui::crossterm::cursor::Show;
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

/// The panic hook that was installed before the app's, put back when the app ends.
type Hook = Arc<dyn Fn(&PanicHookInfo<'_>) + Send + Sync>;

/// Panics of threads other than the drawing one while the app's screen is up, each as
/// the standard hook would have printed it; printed once the terminal is back
/// ([`Session::end`]). Printing them at once would draw over the screen.
static PANICS: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// The terminal while the app runs; [`Session::end`] (or dropping it) restores the
/// terminal, and the panic hook that was there before.
pub struct Session {
    pub terminal: DefaultTerminal,
    pub input: InputMode,
    flags_pushed: bool,
    previous: Option<Hook>,
}

impl Session {
    pub fn start(choice: InputChoice) -> io::Result<Session> {
        // Checked before anything is written, so that nothing stray reaches a pipe.
        if !io::stdin().is_terminal() || !stdout().is_terminal() {
            return Err(io::Error::other(
                "the app needs a terminal: run it in one, with neither input nor output \
                 redirected (the headless commands, e.g. `train --headless`, need none)",
            ));
        }
        let previous: Hook = Arc::from(panic::take_hook());
        // ratatui installs a hook of its own; ours, below, replaces it.
        let terminal = match ratatui::try_init() {
            Ok(terminal) => terminal,
            Err(e) => {
                ratatui::restore();
                set_hook(Arc::clone(&previous));
                return Err(e);
            }
        };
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
            previous: Some(Arc::clone(&previous)),
        };
        if flags_pushed {
            execute!(stdout(), PushKeyboardEnhancementFlags(FLAGS))?;
        }
        // A panic of this (the drawing) thread ends the app: the terminal is put back
        // first, then the panic printed by the previous hook. Another thread's panic
        // leaves the screen alone and is kept to be printed when the app ends: a
        // training worker's is shown as its job's failure meanwhile, and one of a
        // background task ends the app (`background.rs`).
        let ui = std::thread::current().id();
        panic::set_hook(Box::new(move |info| {
            if std::thread::current().id() == ui {
                restore(flags_pushed);
                previous(info);
            } else {
                let thread = std::thread::current();
                let name = thread.name().unwrap_or("<unnamed>");
                let message = format!("thread '{name}' {info}");
                PANICS
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .push(message);
            }
        }));
        Ok(session)
    }

    /// Put the terminal and the previous panic hook back, then print what other
    /// threads' panics said while the screen was up.
    pub fn end(mut self) {
        self.restore_all();
    }

    fn restore_all(&mut self) {
        // Once: `end` and then the drop.
        let Some(previous) = self.previous.take() else {
            return;
        };
        restore(self.flags_pushed);
        set_hook(previous);
        for message in std::mem::take(&mut *PANICS.lock().unwrap_or_else(|e| e.into_inner())) {
            eprintln!("{message}");
        }
    }
}

/// Install `hook` as the process's panic hook.
fn set_hook(hook: Hook) {
    let _ = panic::take_hook();
    panic::set_hook(Box::new(move |info| hook(info)));
}

/// Leave raw mode and the alternate screen and show the cursor. The alternate screen
/// has its own keyboard-flag stack: pop it first, before the screen is left.
fn restore(flags_pushed: bool) {
    if flags_pushed {
        let _ = execute!(stdout(), PopKeyboardEnhancementFlags);
    }
    ratatui::restore();
    let _ = execute!(stdout(), Show);
}

impl Drop for Session {
    fn drop(&mut self) {
        // A panic of the drawing thread has restored the terminal in its hook already,
        // and a hook cannot be replaced while the thread panics.
        if std::thread::panicking() {
            return;
        }
        self.restore_all();
    }
}
