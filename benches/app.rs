//! Criterion benchmark of the terminal app: one frame of the Play screen at 200×60 on a
//! `TestBackend` (layout, world view, HUD, key hints and the backend's diff).

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use mario_pca::app::choice::PlayChoices;
use mario_pca::app::input::InputMode;
use mario_pca::app::{App, AppOptions};
use mario_pca::engine::Mode;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

fn play_frame(c: &mut Criterion) {
    let t0 = Instant::now();
    let options = AppOptions {
        play: Some(PlayChoices {
            mode: Mode::Large,
            ..PlayChoices::default()
        }),
        ..AppOptions::default()
    };
    let mut app = App::new(&options, InputMode::Exact, t0);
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
    c.bench_function("play_frame_200x60", |b| {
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

criterion_group!(benches, play_frame);
criterion_main!(benches);
