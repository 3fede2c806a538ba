//! Criterion benchmark of the terminal app: one frame of the Play screen at 200×60 (at the
//! scale that fits, 3×, and at 1×) on a
//! `TestBackend` (layout, world view, HUD, key hints and the backend's diff), and one of
//! the Train screen at 120×40 while its workers train on every core (taking their
//! reports, the agents' rows and the curves): the UI's cost per frame under load.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use mario_pca::app::choice::PlayChoices;
use mario_pca::app::input::InputMode;
use mario_pca::app::widgets::world_view::Zoom;
use mario_pca::app::{App, AppOptions};
use mario_pca::engine::Mode;
use mario_pca::experiment::Space;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// Play at 200×60: at the scale that fits (3×, drawn as pixels) and fixed at 1×.
fn play_frame(c: &mut Criterion) {
    for (name, zoom) in [
        ("play_frame_200x60", Zoom::Fit),
        ("play_frame_200x60_1x", Zoom::Fixed(1)),
    ] {
        play_frame_at(c, name, zoom);
    }
}

fn play_frame_at(c: &mut Criterion, name: &str, zoom: Zoom) {
    let t0 = Instant::now();
    let options = AppOptions {
        play: Some(PlayChoices {
            mode: Mode::Large,
            ..PlayChoices::default()
        }),
        ..AppOptions::default()
    };
    let mut app = App::new(&options, InputMode::Exact, t0);
    app.ctx.zoom = zoom;
    app.set_size(200, 60);
    // Run into the level so that creatures are in view.
    app.on_key(KeyEvent::new(KeyCode::Right, KeyModifiers::NONE), t0);
    let tick = Duration::from_secs_f64(1.0 / 24.0);
    let mut now = t0;
    for _ in 0..60 {
        now += tick;
        app.update(now);
    }
    let mut terminal = Terminal::new(TestBackend::new(200, 60)).unwrap();
    c.bench_function(name, |b| {
        b.iter(|| {
            // A tick between frames, so that each frame has changes to diff.
            now += tick;
            app.update(now);
            terminal
                .draw(|f| f.render_widget(black_box(&app), f.area()))
                .unwrap();
        })
    });
}

fn train_frame(c: &mut Criterion) {
    let t0 = Instant::now();
    let mut training = mario_pca::experiment::ExperimentConfig::default();
    training.experiment.spaces = vec![Space::Pca(2), Space::Pca(4), Space::Full];
    training.experiment.trials = 3;
    training.experiment.episodes = 1_000_000;
    let agents = tempfile::tempdir().unwrap();
    let options = AppOptions {
        training,
        start_training: true,
        agents_dir: agents.path().to_path_buf(),
        ..AppOptions::default()
    };
    let mut app = App::new(&options, InputMode::Exact, t0);
    app.set_size(120, 40);
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    c.bench_function("train_frame_120x40", |b| {
        b.iter(|| {
            app.update(Instant::now());
            terminal
                .draw(|f| f.render_widget(black_box(&app), f.area()))
                .unwrap();
        })
    });
}

criterion_group!(benches, play_frame, train_frame);
criterion_main!(benches);
