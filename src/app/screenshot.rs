//! A frame of a screen, drawn as the terminal would get it, with no terminal: the app on
//! a test backend, driven by keys and a clock of its own for a number of ticks. The
//! `screenshot` command writes it as SVG (`svg_frame.rs`).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use super::choice::PlayChoices;
use super::clock::TICKS_PER_SECOND;
use super::input::InputMode;
use super::screens::watch::Watched;
use super::training::AGENTS_DIR;
use super::widgets::world_view::Zoom;
use super::{App, AppOptions};

/// Which screen to draw.
#[derive(Clone, Debug)]
pub enum Shot {
    /// The main menu.
    Menu,
    /// Mario running right through the level.
    Play,
    /// The level list, on the remembered level.
    Levels,
    /// The basis fitted on the built-in demonstrations.
    Pca,
    /// The Train set-up form.
    Train,
    /// This player playing the level: the A* expert or an agent saved in a file; and
    /// another beside it, if given.
    Watch(Watched, Option<Watched>),
}

#[derive(Clone, Debug)]
pub struct ShotOptions {
    pub shot: Shot,
    pub choices: PlayChoices,
    /// Columns and rows.
    pub size: (u16, u16),
    /// Ticks played before the frame is taken.
    pub ticks: u32,
    pub zoom: Zoom,
    pub levels_dir: PathBuf,
}

/// How long loading a saved agent may take.
const LOADING: Duration = Duration::from_secs(60);

/// The frame, or why it cannot be drawn.
pub fn frame(o: &ShotOptions) -> Result<Buffer, String> {
    // A play records a demonstration; it goes nowhere that lasts.
    let scratch = tempfile::tempdir().map_err(|e| e.to_string())?;
    let mut options = AppOptions {
        levels_dir: o.levels_dir.clone(),
        demos_dir: scratch.path().join("demos"),
        pca_dir: scratch.path().join("pca"),
        agents_dir: scratch.path().join("agents"),
        ..AppOptions::default()
    };
    match &o.shot {
        Shot::Play => options.play = Some(o.choices.clone()),
        Shot::Watch(player, beside) => {
            for watched in std::iter::once(player).chain(beside) {
                if let Watched::Saved(agent) = watched
                    && !agent.is_file()
                {
                    return Err(format!("{}: no such file", agent.display()));
                }
            }
            options.watch = Some((player.clone(), o.choices.clone()));
            options.watch_beside = beside.clone();
        }
        // The form names the folder its agents would go to: the app's, though it saves
        // nothing until a session is started.
        Shot::Train => options.agents_dir = PathBuf::from(AGENTS_DIR),
        Shot::Menu | Shot::Levels | Shot::Pca => {}
    }
    let t0 = Instant::now();
    let mut app = App::new(&options, InputMode::Exact, t0);
    app.ctx.zoom = o.zoom;
    app.set_size(o.size.0, o.size.1);
    let press = |app: &mut App, code| app.on_key(KeyEvent::new(code, KeyModifiers::NONE), t0);
    match &o.shot {
        Shot::Menu | Shot::Watch(..) => {}
        Shot::Play => press(&mut app, KeyCode::Right),
        Shot::Levels => press(&mut app, KeyCode::Char('l')),
        Shot::Pca => press(&mut app, KeyCode::Char('c')),
        Shot::Train => press(&mut app, KeyCode::Char('t')),
    }
    // Files (an agent, demonstrations) are read in the background.
    let deadline = Instant::now() + LOADING;
    app.update(t0);
    while app.screen.busy() {
        if Instant::now() > deadline {
            return Err("its files took over a minute to load".into());
        }
        std::thread::sleep(Duration::from_millis(5));
        app.update(t0);
    }
    let tick = Duration::from_secs_f64(1.0 / TICKS_PER_SECOND);
    let mut now = t0;
    for _ in 0..o.ticks {
        now += tick;
        app.update(now);
    }
    let (w, h) = o.size;
    let mut terminal = Terminal::new(TestBackend::new(w, h)).map_err(|e| e.to_string())?;
    terminal
        .draw(|f| f.render_widget(&app, f.area()))
        .map_err(|e| e.to_string())?;
    Ok(terminal.backend().buffer().clone())
}
