//! Helpers shared by integration tests.

use std::path::{Path, PathBuf};

/// The public level corpus's files, sorted, or `None` (after saying so) when the corpus
/// is not beside the checkout: it is third-party data, kept out of the repository.
pub fn corpus_levels() -> Option<Vec<PathBuf>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/level-corpus");
    let Ok(entries) = std::fs::read_dir(&dir) else {
        println!("skipped: no level corpus at {}", dir.display());
        return None;
    };
    let mut files: Vec<_> = entries
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "txt"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no levels in {}", dir.display());
    Some(files)
}
