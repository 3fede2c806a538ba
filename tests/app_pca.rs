//! The PCA screen: the built-in set and the demonstration files listed with their
//! states, the basis fitted on the choice (variance bars, loadings heatmap in sign
//! colours), a bad file's error in the screen, and the basis saved.

mod app_support;

use std::time::Instant;

use app_support::{Folders, app, buffer, draw, press, settle, text, write_junk};
use mario_pca::app::screens::Screen;
use mario_pca::app::screens::pca::PcaState;
use mario_pca::app::widgets::loadings::{CELL_WIDTH, NAMES_WIDTH, loading_color};
use mario_pca::experiment::{ExperimentConfig, Space};
use mario_pca::learn::demo::{AgentKind, record_agent};
use mario_pca::learn::env::EpisodeConfig;
use mario_pca::learn::features::FEATURE_NAMES;
use mario_pca::learn::pca::Pca;
use mario_pca::learn::setup::DemoSet;
use ratatui::crossterm::event::KeyCode;
use ratatui::style::Color;

fn pca_ready(app: &mario_pca::app::App) -> bool {
    app.shown::<PcaState>().is_some_and(|p| !p.busy())
}

fn basis(app: &mario_pca::app::App) -> Pca {
    let p = app.shown::<PcaState>().expect("on the PCA screen");
    p.basis().expect("a basis is fitted").clone()
}

#[test]
fn pca_fits_the_chosen_demonstrations_shows_a_bad_file_and_saves_the_basis() {
    let folders = Folders::new();
    let short = EpisodeConfig {
        time_limit: 300,
        ..EpisodeConfig::default()
    };
    let right = folders.demos().join("right.demo");
    record_agent(AgentKind::Right, 2, 3, &short)
        .unwrap()
        .save(&right)
        .unwrap();
    write_junk(&folders.demos().join("broken.demo"));
    let t0 = Instant::now();
    let mut session = ExperimentConfig::default();
    session.experiment.spaces = vec![Space::Pca(4), Space::Full];
    let mut app = app(&folders.options(session), t0);
    press(&mut app, KeyCode::Char('c'), t0);
    settle(&mut app, t0, pca_ready);
    // The built-in set is chosen: the basis training fits by default.
    assert_eq!(
        basis(&app),
        DemoSet::builtin().fit(Default::default()).unwrap()
    );
    insta::assert_snapshot!(
        "pca_builtin",
        folders.mask(&draw(&app).backend().to_string())
    );

    // The file instead (the list: built-in, broken, right).
    press(&mut app, KeyCode::Down, t0);
    press(&mut app, KeyCode::Down, t0);
    press(&mut app, KeyCode::Char(' '), t0);
    assert_eq!(
        basis(&app),
        DemoSet::load(std::slice::from_ref(&right))
            .unwrap()
            .fit(Default::default())
            .unwrap()
    );
    // And the broken one too: its error is shown, nothing is fitted.
    press(&mut app, KeyCode::Up, t0);
    press(&mut app, KeyCode::Char(' '), t0);
    insta::assert_snapshot!(
        "pca_bad_file",
        folders.mask(&draw(&app).backend().to_string())
    );
    press(&mut app, KeyCode::Char(' '), t0);

    // k = 2, range scaling, saved.
    press(&mut app, KeyCode::Left, t0);
    press(&mut app, KeyCode::Left, t0);
    press(&mut app, KeyCode::Char('s'), t0);
    press(&mut app, KeyCode::Char('w'), t0);
    settle(&mut app, t0, pca_ready);
    let fitted = basis(&app);
    let saved: Vec<_> = std::fs::read_dir(folders.pca())
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(saved.len(), 1);
    let name = saved[0].file_name().unwrap().to_string_lossy().into_owned();
    assert!(
        name.starts_with("right-range-") && name.ends_with(".pca"),
        "{name}"
    );
    assert_eq!(Pca::load(&saved[0]).unwrap(), fitted);
    assert!(text(&app).contains("basis saved to"), "{}", text(&app));

    // Leaving remembers the choice, which training then fits on.
    press(&mut app, KeyCode::Esc, t0);
    assert_eq!(app.ctx.pca.demos, [right]);
    assert_eq!(app.ctx.pca.k, 2);
    press(&mut app, KeyCode::Char('t'), t0);
    assert_eq!(app.ctx.training.config.pca, app.ctx.pca.config());
    assert!(
        app.ctx
            .training
            .config
            .experiment
            .spaces
            .contains(&Space::Pca(2)),
        "the k picked joins the spaces to train: {:?}",
        app.ctx.training.config.experiment.spaces
    );
}

#[test]
fn loadings_are_red_when_positive_and_blue_when_negative() {
    let folders = Folders::new();
    let t0 = Instant::now();
    let mut app = app(&folders.options(ExperimentConfig::default()), t0);
    press(&mut app, KeyCode::Char('c'), t0);
    settle(&mut app, t0, pca_ready);
    let pca = basis(&app);
    let buf = buffer(&app);
    let screen = text(&app);
    let (mut positive, mut negative) = (0, 0);
    for (f, name) in FEATURE_NAMES.iter().enumerate() {
        // The feature's row in the heatmap: its name at the start of the names column.
        let start = format!("│{name}");
        let (y, x0) = screen
            .lines()
            .enumerate()
            .find_map(|(y, l)| Some((y, l[..l.find(&start)?].chars().count() as u16 + 1)))
            .unwrap_or_else(|| panic!("{name} has a row:\n{screen}"));
        for (c, component) in pca.components.iter().enumerate() {
            let w = component[f];
            let cell = &buf[(x0 + NAMES_WIDTH + c as u16 * CELL_WIDTH + 1, y as u16)];
            assert_eq!(cell.bg, loading_color(w), "{name}, PC{}", c + 1);
            let Color::Rgb(r, _, b) = cell.bg else {
                panic!("an RGB colour")
            };
            if w > 0.05 {
                assert!(r > b, "{name}, PC{}: {w} is red", c + 1);
                positive += 1;
            } else if w < -0.05 {
                assert!(b > r, "{name}, PC{}: {w} is blue", c + 1);
                negative += 1;
            }
        }
    }
    assert!(
        positive > 0 && negative > 0,
        "{positive} positive, {negative} negative"
    );
}
