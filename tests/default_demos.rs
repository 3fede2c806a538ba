//! The shipped default demonstrations are exactly what the expert plays now: playing the
//! episodes again gives the file byte for byte (else regenerate it as
//! saves/demos/README.md says), and without the file the same set is played in memory.

use std::path::Path;

use mario_pca::learn::demo::{DEFAULT_DEMOS_PATH, Demo, default_demos_at, expert_demos};

fn shipped() -> Vec<u8> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(DEFAULT_DEMOS_PATH);
    std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn bytes(demo: &Demo) -> Vec<u8> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("d.demo");
    demo.save(&path).unwrap();
    std::fs::read(path).unwrap()
}

#[test]
fn without_the_file_the_set_is_played_again_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let d = default_demos_at(&dir.path().join("expert.demo"));
    let why = d.fallback.expect("no file there");
    assert!(why.contains("not found"), "{why}");
    let file = shipped();
    assert!(file.len() < 1 << 20, "{} bytes", file.len());
    assert!(
        bytes(&d.demo) == file,
        "{DEFAULT_DEMOS_PATH} is stale: regenerate it as saves/demos/README.md says"
    );
}

#[test]
fn a_short_set_played_now_is_the_start_of_the_shipped_one() {
    let mut start =
        Demo::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(DEFAULT_DEMOS_PATH)).unwrap();
    start.episodes.truncate(2);
    assert_eq!(bytes(&expert_demos(2)), bytes(&start));
}
