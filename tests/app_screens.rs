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
use mario_pca::app::widgets::world_view::{Camera, WorldView, Zoom};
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

/// In a 120×40 terminal the level's 15 rows fit twice over: the world is drawn at 2×,
/// a tile four columns by two rows, and it fills the height (no empty sky on top).
#[test]
fn play_at_2x_in_a_120x40_terminal() {
    let t0 = Instant::now();
    let mut app = app(Some(seed_one()), t0);
    app.set_size(120, 40);
    press(&mut app, KeyCode::Right, t0);
    play_for(&mut app, t0, 30);
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|f| f.render_widget(&app, f.area())).unwrap();
    insta::assert_snapshot!(terminal.backend());
    let buf = terminal.backend().buffer();
    let pal = palette(Theme::Overground);
    // HUD two rows, the world 37 rows, the key bar: 15 rows × 2 = 30 of world at the
    // bottom, the 7 above it sky (the level's top row is open sky too).
    assert_eq!(buf[(0, 2)].bg, pal.sky);
    assert_eq!(buf[(0, 38)].bg, pal.ground, "ground at the bottom, left");
    // Large Mario is 16×32 px: 4 columns by 4 rows, hat on top, overalls lower down.
    let cells = |c: ratatui::style::Color| {
        (0..buf.area.height)
            .flat_map(|y| (0..buf.area.width).map(move |x| (x, y)))
            .filter(|&(x, y)| buf[(x, y)].fg == c || buf[(x, y)].bg == c)
            .collect::<Vec<_>>()
    };
    let suit = cells(colors::MARIO_BLUE);
    let (xs, ys): (Vec<u16>, Vec<u16>) = suit.iter().copied().unzip();
    let width = xs.iter().max().unwrap() - xs.iter().min().unwrap() + 1;
    let height = ys.iter().max().unwrap() - ys.iter().min().unwrap() + 1;
    assert!(
        (3..=4).contains(&width) && (2..=3).contains(&height),
        "overalls {width}×{height} cells: {suit:?}"
    );
    let hat = cells(colors::MARIO_RED);
    assert!(
        hat.iter().map(|c| c.1).min() < suit.iter().map(|c| c.1).min(),
        "the hat is above the overalls"
    );
}

/// At every scale the camera keeps Mario where the original's does: 160 px into its
/// 320 px window, which the wider view is centred on.
#[test]
fn the_camera_follows_mario_at_every_scale() {
    let level = Arc::new(level_text::parse(LONG.as_bytes(), "long").unwrap());
    let mut world = World::new(level, &WorldConfig::default());
    for _ in 0..120 {
        world.step(Buttons::RIGHT);
    }
    let x = world.mario().x;
    assert!(x > 400.0, "Mario ran into the level: {x}");
    for scale in 1..=4u16 {
        let (width, height) = (40 * scale, 15 * scale);
        let cam = Camera::follow(&world, width, height, scale);
        let column = |px: f32| (px * scale as f32 / 8.0) as i32 - cam.col0;
        // The original's window centre (its camera, 160 px behind Mario at the start
        // of the tick) is the view's centre column...
        let centre = column(world.camera_x() + 160.0);
        assert!(
            (centre - width as i32 / 2).abs() <= 1,
            "scale {scale}: the window's centre at column {centre} of {width}"
        );
        // ...and Mario is there, give or take this tick's step (under 8 px).
        let mario = column(x);
        assert!(
            (mario - width as i32 / 2).abs() <= scale as i32 + 1,
            "scale {scale}: Mario at column {mario} of {width}"
        );
        assert_eq!(cam.row0, 0, "the level fills the height");
    }
}

/// A long flat level for the camera.
const LONG: &str = "\
----------------------------------------------------------------------------------
----------------------------------------------------------------------------------
----------------------------------------------------------------------------------
--M-------------------------------------------------------------------------------
----------------------------------------------------------------------------------
----------------------------------------------------------------------------------
----------------------------------------------------------------------------------
----------------------------------------------------------------------------------
----------------------------------------------------------------------------------
----------------------------------------------------------------------------------
----------------------------------------------------------------------------------
----------------------------------------------------------------------------------
----------------------------------------------------------------------------F-----
XXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXX
XXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXX
";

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
    WorldView {
        world: &world,
        zoom: Zoom::Fit,
    }
    .render(area, &mut buf);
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

#[test]
fn e_hands_the_controls_to_the_expert_and_back_and_the_demo_says_so() {
    let demos = tempfile::tempdir().unwrap();
    let t0 = Instant::now();
    let mut app = app_in(Some(seed_one()), &demos, t0);
    let x = |app: &App| app.shown::<PlayState>().unwrap().world().mario().x;
    let x0 = x(&app);
    // No key held: the expert runs Mario right, and draws where it plans to go.
    press(&mut app, KeyCode::Char('e'), t0);
    let now = play_for(&mut app, t0, 48);
    assert!(app.shown::<PlayState>().unwrap().expert_plays());
    assert!(x(&app) > x0 + 100.0, "from {x0} to {}", x(&app));
    let terminal = draw(&app);
    let dots = terminal
        .backend()
        .buffer()
        .content()
        .iter()
        .filter(|c| c.symbol() == "•" && c.fg == colors::PLAN)
        .count();
    assert!(dots >= 3, "the planned path is drawn: {dots} dots");
    insta::assert_snapshot!("play_expert", terminal.backend());
    // Back to the person, who holds nothing.
    press(&mut app, KeyCode::Char('e'), now);
    let now = play_for(&mut app, now, 24);
    let screen = draw(&app).backend().to_string();
    assert!(!screen.contains("EXPERT PLAYING"), "{screen}");
    press(&mut app, KeyCode::Char('q'), now);
    let play = app.shown::<PlayState>().unwrap();
    let path = play.summary().unwrap().saved.clone().unwrap();
    let demo = Demo::load(&path).unwrap();
    assert_eq!(
        demo.source,
        "human and A* expert (A* expert played 48 of 72 ticks)"
    );
    let buttons = &demo.episodes[0].buttons;
    assert_eq!(buttons.len(), 72);
    assert!(
        buttons[..48]
            .iter()
            .filter(|b| b.has(Buttons::RIGHT))
            .count()
            > 40
    );
    assert!(buttons[48..].iter().all(|&b| b == Buttons::NONE));
}
