//! Work that must not hold up the UI thread — reading and writing files, building the
//! built-in demonstrations — on a thread of its own; the screens take what it has sent
//! so far each frame. A task that panics ends the app (see [`panicked`]): its screen
//! would otherwise wait for a result that never comes.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};

/// Whether a background task has panicked since the program started.
static PANICKED: AtomicBool = AtomicBool::new(false);

/// Whether a background task has panicked; the app then ends, and the panic's message
/// is printed once the terminal is back (`terminal.rs`).
pub fn panicked() -> bool {
    PANICKED.load(Ordering::SeqCst)
}

/// Set for the end-to-end tests only (`tests/app_e2e.rs`): the app then starts a
/// background task that panics, to show that the terminal is given back.
pub const TEST_PANIC_VAR: &str = "MARIO_PCA_TEST_PANIC";

/// Start the panicking task if [`TEST_PANIC_VAR`] is set.
pub fn panic_if_testing() {
    if std::env::var_os(TEST_PANIC_VAR).is_some() {
        Background::<()>::once(|| panic!("a background task panicked, as {TEST_PANIC_VAR} asks"));
    }
}

/// Results of work under way elsewhere, as they come.
pub struct Background<T> {
    results: Receiver<T>,
}

impl<T: Send + 'static> Background<T> {
    /// Run `work` on a new thread; it sends each result as soon as it has it.
    pub fn stream(work: impl FnOnce(&Sender<T>) + Send + 'static) -> Background<T> {
        let (tx, results) = channel();
        let spawned = std::thread::Builder::new()
            .name("background".into())
            .spawn(move || {
                if catch_unwind(AssertUnwindSafe(|| work(&tx))).is_err() {
                    PANICKED.store(true, Ordering::SeqCst);
                }
            });
        if spawned.is_err() {
            // No thread, no result: the same as a task that fails at once.
            PANICKED.store(true, Ordering::SeqCst);
        }
        Background { results }
    }

    /// Run `work` on a new thread for one result.
    pub fn once(work: impl FnOnce() -> T + Send + 'static) -> Background<T> {
        Background::stream(move |tx| {
            let _ = tx.send(work());
        })
    }

    /// Everything that has arrived since the last call.
    pub fn arrived(&self) -> impl Iterator<Item = T> + '_ {
        self.results.try_iter()
    }
}
