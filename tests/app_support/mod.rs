//! What the tests of the PCA, Train and Watch screens share: an app whose folders are
//! temporary, keys, frames at the fixed test size, and waiting for background work.

#![allow(dead_code)] // Each test file uses its own part.

pub mod pty;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use mario_pca::app::input::InputMode;
use mario_pca::app::{App, AppOptions};
use mario_pca::experiment::ExperimentConfig;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use tempfile::TempDir;

pub const W: u16 = 100;
pub const H: u16 = 32;

/// The app's folders, inside one temporary folder.
pub struct Folders {
    pub root: TempDir,
}

impl Folders {
    pub fn new() -> Folders {
        Folders {
            root: tempfile::tempdir().unwrap(),
        }
    }

    pub fn demos(&self) -> PathBuf {
        self.root.path().join("demos")
    }

    pub fn pca(&self) -> PathBuf {
        self.root.path().join("pca")
    }

    pub fn agents(&self) -> PathBuf {
        self.root.path().join("agents")
    }

    pub fn options(&self, training: ExperimentConfig) -> AppOptions {
        AppOptions {
            levels_dir: PathBuf::from("levels"),
            demos_dir: self.demos(),
            pca_dir: self.pca(),
            agents_dir: self.agents(),
            training,
            // Fixed, so that the screens read the same on every machine.
            threads: 2,
            ..AppOptions::default()
        }
    }

    /// `text` with this folder's path written as `[tmp]`, padded to the same width so
    /// that nothing else moves.
    pub fn mask(&self, text: &str) -> String {
        let root = self.root.path().display().to_string();
        text.replace(&root, &format!("{:<w$}", "[tmp]", w = root.len()))
    }
}

pub fn app(options: &AppOptions, t0: Instant) -> App {
    let mut app = App::new(options, InputMode::Exact, t0);
    app.set_size(W, H);
    app
}

pub fn press(app: &mut App, code: KeyCode, now: Instant) {
    app.on_key(KeyEvent::new(code, KeyModifiers::NONE), now);
}

pub fn type_keys(app: &mut App, keys: &str, now: Instant) {
    for c in keys.chars() {
        press(app, KeyCode::Char(c), now);
    }
}

pub fn draw(app: &App) -> Terminal<TestBackend> {
    let mut terminal = Terminal::new(TestBackend::new(W, H)).unwrap();
    terminal.draw(|f| f.render_widget(app, f.area())).unwrap();
    terminal
}

pub fn buffer(app: &App) -> Buffer {
    draw(app).backend().buffer().clone()
}

/// The screen as text, one line per row.
pub fn text(app: &App) -> String {
    buffer_text(&buffer(app))
}

/// Take what the background has done, at the app time `now`, until `done` holds (a
/// minute at most: the workers and file readers run on real threads).
pub fn settle(app: &mut App, now: Instant, done: impl Fn(&App) -> bool) {
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        app.update(now);
        if done(app) {
            return;
        }
        assert!(
            Instant::now() < deadline,
            "the background never finished; the screen:\n{}",
            text(app)
        );
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Play `ticks` ticks of real time after `t0`, one wake-up per tick; the time after.
pub fn play_for(app: &mut App, t0: Instant, ticks: u32) -> Instant {
    let tick = Duration::from_secs_f64(1.0 / 24.0);
    let mut now = t0;
    for _ in 0..ticks {
        now += tick;
        app.update(now);
    }
    now
}

/// A file that is not what its name says.
pub fn write_junk(path: &Path) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(path, b"not a save file at all").unwrap();
}

/// The screen as text at `width`×`height`, one line per row.
pub fn text_at(app: &App, width: u16, height: u16) -> String {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    terminal.draw(|f| f.render_widget(app, f.area())).unwrap();
    buffer_text(terminal.backend().buffer())
}

/// A buffer as text, one line per row.
pub fn buffer_text(buf: &Buffer) -> String {
    (0..buf.area.height)
        .map(|y| {
            (0..buf.area.width)
                .map(|x| buf[(x, y)].symbol())
                .collect::<String>()
        })
        .collect::<Vec<_>>()
        .join("\n")
}
