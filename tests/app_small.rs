//! Every screen at 80×24, the most common terminal size: drawn as `mario-pca screenshot`
//! draws it (insta snapshots of the characters), never a "make it larger", the key bar
//! ending in the way back; and the side panels a small terminal moves behind Tab.

mod app_support;

use std::path::PathBuf;
use std::time::Instant;

use app_support::{Folders, buffer_text, press, settle, text_at};
use mario_pca::app::choice::PlayChoices;
use mario_pca::app::input::InputMode;
use mario_pca::app::screens::pca::PcaState;
use mario_pca::app::screens::watch::{WatchState, Watched};
use mario_pca::app::screenshot::{Shot, ShotOptions, frame};
use mario_pca::app::widgets::world_view::Zoom;
use mario_pca::app::{App, AppOptions};
use ratatui::crossterm::event::KeyCode;

const W: u16 = 80;
const H: u16 = 24;

fn shot(shot: Shot) -> String {
    let buffer = frame(&ShotOptions {
        shot,
        choices: PlayChoices::default(),
        size: (W, H),
        ticks: 30,
        zoom: Zoom::Fit,
        levels_dir: PathBuf::from("levels"),
    })
    .unwrap();
    buffer_text(&buffer)
}

/// What every screen at 80×24 must show: itself, and its keys ending in the way back.
fn works(name: &str, screen: &str, back: &str) {
    assert!(
        !screen.contains("too small") && !screen.contains("larger"),
        "{name} refuses 80×24:\n{screen}"
    );
    let bar = screen.lines().last().unwrap();
    assert!(
        bar.trim_end().ends_with(back),
        "{name}'s key bar does not end in `{back}`: {bar}"
    );
    // Cut words would end in a letter at the edge; the bar keeps whole hints.
    assert!(!bar.contains("paus "), "{bar}");
}

#[test]
fn menu_play_and_levels_at_80x24() {
    let menu = shot(Shot::Menu);
    works("menu", &menu, "quit");
    insta::assert_snapshot!("small_menu", menu);
    let play = shot(Shot::Play);
    works("play", &play, "stop");
    assert!(
        play.contains("scale fit"),
        "the world's scale is shown:\n{play}"
    );
    insta::assert_snapshot!("small_play", play);
    let levels = shot(Shot::Levels);
    works("levels", &levels, "back");
    insta::assert_snapshot!("small_levels", levels);
}

#[test]
fn pca_at_80x24_shows_the_list_and_tab_brings_the_chart_and_the_loadings() {
    let pca = shot(Shot::Pca);
    works("pca", &pca, "back");
    assert!(
        pca.contains("Tab") && pca.contains("default: A* expert"),
        "{pca}"
    );
    assert!(pca.contains("fitted on"), "the fit, below the list:\n{pca}");
    insta::assert_snapshot!("small_pca_list", pca);

    let folders = Folders::new();
    let t0 = Instant::now();
    let mut app = App::new(&folders.options(Default::default()), InputMode::Exact, t0);
    app.set_size(W, H);
    press(&mut app, KeyCode::Char('c'), t0);
    settle(&mut app, t0, |a| {
        a.shown::<PcaState>().is_some_and(|p| p.basis().is_some())
    });
    // A frame drawn narrow is what makes Tab the way to the rest.
    text_at(&app, W, H);
    press(&mut app, KeyCode::Tab, t0);
    let chart = text_at(&app, W, H);
    assert!(
        chart.contains("Variance explained") && chart.contains("PC9"),
        "{chart}"
    );
    assert!(!chart.contains("Demonstrations"), "{chart}");
    press(&mut app, KeyCode::Tab, t0);
    let loadings = text_at(&app, W, H);
    assert!(
        loadings.contains("Loadings") && loadings.contains("PC1"),
        "{loadings}"
    );
    insta::assert_snapshot!("small_pca_loadings", loadings);
    press(&mut app, KeyCode::Tab, t0);
    assert!(text_at(&app, W, H).contains("Demonstrations"));
    // Wide enough for all three, Tab is not offered.
    let wide = text_at(&app, 120, 40);
    assert!(
        wide.contains("Demonstrations") && wide.contains("Loadings") && !wide.contains("Tab "),
        "{wide}"
    );
}

#[test]
fn train_at_80x24_shows_its_form() {
    let train = shot(Shot::Train);
    works("train", &train, "back");
    assert!(
        train.contains("state spaces") && train.contains("press Enter"),
        "{train}"
    );
    insta::assert_snapshot!("small_train_form", train);
}

#[test]
fn watch_at_80x24_shows_the_world_and_tab_brings_what_the_player_sees() {
    let watch = shot(Shot::Watch(Watched::Expert, None));
    works("watch", &watch, "agents");
    assert!(
        watch.contains("scale fit") && watch.contains("Tab"),
        "{watch}"
    );
    insta::assert_snapshot!("small_watch_expert", watch);

    let folders = Folders::new();
    let t0 = Instant::now();
    let options = AppOptions {
        watch: Some((Watched::Expert, PlayChoices::default())),
        ..folders.options(Default::default())
    };
    let mut app = App::new(&options, InputMode::Exact, t0);
    app.set_size(W, H);
    settle(&mut app, t0, |a| {
        a.shown::<WatchState>()
            .and_then(|w| w.viewer.as_ref())
            .is_some_and(|v| v.run().is_some())
    });
    text_at(&app, W, H);
    press(&mut app, KeyCode::Tab, t0);
    let panel = text_at(&app, W, H);
    assert!(
        panel.contains("what the expert plans") && panel.contains("simulated"),
        "{panel}"
    );
    press(&mut app, KeyCode::Tab, t0);
    assert!(!text_at(&app, W, H).contains("what the expert plans"));
}
