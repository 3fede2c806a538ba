//! Every screen drawn on a `TestBackend` at 100×32 (insta snapshots of the characters),
//! and the world view's colours checked cell by cell.

mod app_support;

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use app_support::play_for;
use mario_pca::app::choice::{LevelChoice, PlayChoices};
use mario_pca::app::input::InputMode;
use mario_pca::app::screens::menu::MenuState;
use mario_pca::app::screens::play::PlayState;
use mario_pca::app::screens::setup::SetupState;
use mario_pca::app::theme::{colors, palette};
use mario_pca::app::widgets::world_view::WorldView;
use mario_pca::app::{App, AppOptions};
use mario_pca::engine::{Buttons, Mode, Theme, World, WorldConfig, level_text};
use mario_pca::learn::demo::{self, Demo};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use ratatui::layout::Rect;
use ratatui::widgets::Widget;
use tempfile::TempDir;

const W: u16 = 100;
const H: u16 = 32;

/// Demonstrations go to a temporary folder, kept as long as the app.
fn options(play: Option<PlayChoices>, demos: &TempDir) -> AppOptions {
    AppOptions {
        // Relative, as the app is run from the project folder; it keeps paths in the
        // snapshots the same on every machine.
        levels_dir: PathBuf::from("levels"),
        play,
        demos_dir: demos.path().to_path_buf(),
        ..AppOptions::default()
    }
}

fn app_in(play: Option<PlayChoices>, demos: &TempDir, t0: Instant) -> App {
    let mut app = App::new(&options(play, demos), InputMode::Exact, t0);
    app.set_size(W, H);
    app
}

fn app(play: Option<PlayChoices>, t0: Instant) -> App {
    app_in(play, &tempfile::tempdir().unwrap(), t0)
}

fn draw(app: &App) -> Terminal<TestBackend> {
    let mut terminal = Terminal::new(TestBackend::new(W, H)).unwrap();
    terminal.draw(|f| f.render_widget(app, f.area())).unwrap();
    terminal
}

fn press(app: &mut App, code: KeyCode, now: Instant) {
    app.on_key(KeyEvent::new(code, KeyModifiers::NONE), now);
}

fn release(app: &mut App, code: KeyCode, now: Instant) {
    app.on_key(
        KeyEvent::new_with_kind(code, KeyModifiers::NONE, KeyEventKind::Release),
        now,
    );
}

fn seed_one() -> PlayChoices {
    PlayChoices {
        level: LevelChoice::generated(1, 0, Theme::Overground),
        mode: Mode::Large,
        ..PlayChoices::default()
    }
}

#[test]
fn menu() {
    let t0 = Instant::now();
    let mut app = app(None, t0);
    press(&mut app, KeyCode::Down, t0);
    insta::assert_snapshot!(draw(&app).backend());
}

#[test]
fn play_set_up_for_a_generated_level_and_for_a_bad_file() {
    let t0 = Instant::now();
    let mut app = app(None, t0);
    press(&mut app, KeyCode::Enter, t0);
    assert!(app.screen.is::<SetupState>());
    insta::assert_snapshot!("setup_generated", draw(&app).backend());
    // Up to the level source, switch it to a file and type a path that is not there.
    for _ in 0..5 {
        press(&mut app, KeyCode::Up, t0);
    }
    press(&mut app, KeyCode::Right, t0);
    press(&mut app, KeyCode::Down, t0);
    for c in "levels/nope.txt".chars() {
        press(&mut app, KeyCode::Char(c), t0);
    }
    press(&mut app, KeyCode::Enter, t0);
    assert!(
        app.screen.is::<SetupState>(),
        "a bad file stays on the screen"
    );
    insta::assert_snapshot!("setup_bad_file", draw(&app).backend());
}

#[test]
fn levels_lists_files_and_presets_with_a_preview() {
    let t0 = Instant::now();
    let mut app = app(None, t0);
    press(&mut app, KeyCode::Char('l'), t0);
    press(&mut app, KeyCode::Home, t0);
    insta::assert_snapshot!(draw(&app).backend());
    press(&mut app, KeyCode::Enter, t0);
    assert!(app.screen.is::<PlayState>());
    assert_eq!(
        app.ctx.choices.level,
        LevelChoice::File(PathBuf::from("levels/01-first-steps.txt"))
    );
}

#[test]
fn play_with_hud_and_world() {
    let t0 = Instant::now();
    let mut app = app(Some(seed_one()), t0);
    press(&mut app, KeyCode::Right, t0);
    play_for(&mut app, t0, 30);
    insta::assert_snapshot!(draw(&app).backend());
}

#[test]
fn help_lists_the_play_keys_and_stops_the_clock() {
    let t0 = Instant::now();
    let mut app = app(Some(seed_one()), t0);
    press(&mut app, KeyCode::Char('?'), t0);
    assert!(app.help_shown());
    let now = play_for(&mut app, t0, 30);
    insta::assert_snapshot!(draw(&app).backend());
    let play = app.shown::<PlayState>().expect("still playing");
    assert_eq!(
        play.world().ticks(),
        0,
        "no ticks while the key list is shown"
    );
    press(&mut app, KeyCode::Esc, now);
    assert!(!app.help_shown());
}

#[test]
fn summary_after_stopping_names_the_saved_demonstration() {
    let demos = tempfile::tempdir().unwrap();
    let t0 = Instant::now();
    let mut app = app_in(Some(seed_one()), &demos, t0);
    press(&mut app, KeyCode::Right, t0);
    let now = play_for(&mut app, t0, 24);
    release(&mut app, KeyCode::Right, now);
    press(&mut app, KeyCode::Char('q'), now);
    let play = app
        .shown::<PlayState>()
        .expect("the summary is on the Play screen");
    let path = play
        .summary()
        .unwrap()
        .saved
        .clone()
        .expect("the demonstration was saved");
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    assert!(
        name.starts_with("gen-s1-d0-overground-large-") && name.ends_with(".demo"),
        "{name}"
    );
    // The file holds the episode: 24 ticks, right held, with the features after each.
    let demo = Demo::load(&path).unwrap();
    assert_eq!(
        (demo.source.as_str(), demo.input),
        ("human", demo::InputMode::Exact)
    );
    assert_eq!(demo.episodes.len(), 1);
    assert_eq!(demo.episodes[0].buttons.len(), 24);
    assert_eq!(demo.episodes[0].buttons[0], Buttons::RIGHT);
    assert_eq!(demo.episodes[0], play.episodes()[0]);
    assert_eq!(
        demo::replay(&demo.episodes[0]).unwrap(),
        demo.episodes[0].features
    );

    let screen = draw(&app).backend().to_string();
    let folder = format!("{}/", demos.path().display());
    insta::assert_snapshot!(
        screen
            .replace(&folder, &format!("{:<w$}", "[folder]/", w = folder.len()))
            .replace(&name, &format!("{:<w$}", "[name].demo", w = name.len()))
    );
    // Playing again adds a second episode to the same file.
    press(&mut app, KeyCode::Enter, now);
    let now = play_for(&mut app, now, 5);
    press(&mut app, KeyCode::Char('q'), now);
    assert_eq!(Demo::load(&path).unwrap().episodes.len(), 2);
    press(&mut app, KeyCode::Char('q'), now);
    assert!(app.screen.is::<MenuState>());
}

#[test]
fn a_terminal_too_small_gets_a_message_and_the_game_waits() {
    let t0 = Instant::now();
    let mut app = app(Some(seed_one()), t0);
    app.set_size(30, 10);
    play_for(&mut app, t0, 10);
    let mut terminal = Terminal::new(TestBackend::new(30, 10)).unwrap();
    terminal.draw(|f| f.render_widget(&app, f.area())).unwrap();
    insta::assert_snapshot!(terminal.backend());
    let play = app.shown::<PlayState>().expect("still playing");
    assert_eq!(play.world().ticks(), 0);
}

#[test]
fn ctrl_c_quits_from_play() {
    let t0 = Instant::now();
    let mut app = app(Some(seed_one()), t0);
    app.on_key(KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL), t0);
    assert!(app.quitting());
}

/// A small level: Mario on a ground strip with a step and open sky.
const LEVEL: &str = "\
----------
----------
----------
--M----X--
XXXXXXXXXX
XXXXXXXXXX
";

#[test]
fn world_colours_ground_sky_and_mario() {
    let level = Arc::new(level_text::parse(LEVEL.as_bytes(), "test").unwrap());
    let mut world = World::new(
        level,
        &WorldConfig {
            mode: Mode::Small,
            ..WorldConfig::default()
        },
    );
    for _ in 0..20 {
        world.step(Buttons::NONE);
    }
    let area = Rect::new(0, 0, 20, 6);
    let mut buf = Buffer::empty(area);
    WorldView { world: &world }.render(area, &mut buf);
    let pal = palette(Theme::Overground);

    // The level is 10 tiles (20 columns) and 6 rows: it fills the area exactly.
    // Sky: top-left.
    assert_eq!(buf[(0, 0)].bg, pal.sky);
    // Ground inside (row 5): plain ground colour; its top (row 4): grass over ground.
    assert_eq!(buf[(8, 5)].bg, pal.ground);
    assert_eq!(buf[(8, 4)].symbol(), "▀");
    assert_eq!((buf[(8, 4)].fg, buf[(8, 4)].bg), (pal.grass, pal.ground));
    // The raised block at column 7 has its own grassy top, and a lit side facing left.
    assert_eq!(buf[(14, 3)].symbol(), "▛");
    // Small Mario stands on the ground centred at x = 32 px, so over 24..40 px:
    // columns 3 and 4 of row 3, cap and face over the suit.
    let m = world.mario();
    assert!(m.on_ground, "Mario has landed");
    assert_eq!(m.x, 32.0);
    let (cap, face) = (&buf[(3, 3)], &buf[(4, 3)]);
    assert_eq!(
        (cap.symbol(), cap.fg, cap.bg),
        ("▀", colors::MARIO_RED, colors::MARIO_BLUE)
    );
    assert_eq!((face.fg, face.bg), (colors::MARIO_SKIN, colors::MARIO_BLUE));
    // Next to him, sky.
    assert_eq!((buf[(2, 3)].bg, buf[(5, 3)].bg), (pal.sky, pal.sky));
}
