//! Work that must not hold up the UI thread — reading and writing files, building the
//! built-in demonstrations — on a thread of its own; the screens take what it has sent
//! so far each frame.

use std::sync::mpsc::{Receiver, Sender, channel};

/// Results of work under way elsewhere, as they come.
pub struct Background<T> {
    results: Receiver<T>,
}

impl<T: Send + 'static> Background<T> {
    /// Run `work` on a new thread; it sends each result as soon as it has it.
    pub fn stream(work: impl FnOnce(&Sender<T>) + Send + 'static) -> Background<T> {
        let (tx, results) = channel();
        std::thread::spawn(move || work(&tx));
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
