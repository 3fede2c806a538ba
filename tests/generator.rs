//! The level generator against the benchmark's measured statistics, and the properties
//! every generated level must have.

use mario_pca::engine::generator::{MAX_LENGTH, MIN_HEIGHT, MIN_LENGTH, START};
use mario_pca::engine::{EnemyKind, GenParams, Level, LevelStats, Theme, Tile, generate};

const THEMES: [Theme; 3] = [Theme::Overground, Theme::Underground, Theme::Castle];

fn params(seed: u64, difficulty: u32) -> GenParams {
    GenParams {
        seed,
        difficulty,
        ..GenParams::default()
    }
}

/// Asserts `got` is `want` up to the rounding `want` was printed with (half a unit in its
/// last digit). The reference was measured on the same seeds 0–499, so a faithful port
/// reproduces it to that precision.
fn assert_as_printed(what: &str, got: f64, want: f64, last_digit: f64) {
    assert!(
        (got - want).abs() <= last_digit / 2.0 + 1e-9,
        "{what}: {got} per level, the benchmark gives {want}"
    );
}

/// For the figures engine-facts gives only as "~N": within 1 %.
fn assert_about(what: &str, got: f64, about: f64) {
    assert!(
        (got - about).abs() <= 0.01 * about,
        "{what}: {got} per level, the benchmark gives about {about}"
    );
}

#[test]
fn difficulty_0_matches_the_benchmark() {
    let s = LevelStats::mean(params(0, 0), 0..500);
    assert_as_printed("flowers", s.flowers, 0.47, 0.01);
    assert_as_printed("tubes", s.tubes, 4.98, 0.01);
    assert_as_printed("coins", s.coins, 141.0, 1.0);
    assert_as_printed("bricks", s.bricks, 87.0, 1.0);
    assert_as_printed("question blocks", s.question_blocks, 48.0, 1.0);
    assert_eq!(s.gap_columns, 0.0);
    assert_eq!(s.cannons, 0.0);
    assert_eq!(s.goombas, s.enemies, "difficulty 0 has only goombas");
    assert_as_printed("goombas", s.goombas, 42.5, 0.1);
}

#[test]
fn difficulty_1_matches_the_benchmark() {
    let s = LevelStats::mean(params(0, 1), 0..500);
    assert_as_printed("gap columns", s.gap_columns, 11.0, 1.0);
    assert_eq!(s.cannons, 0.0);
    assert_about("enemies", s.enemies, 80.0);
}

#[test]
fn difficulty_3_matches_the_benchmark() {
    let s = LevelStats::mean(params(0, 3), 0..500);
    assert_as_printed("gap columns", s.gap_columns, 21.5, 0.1);
    assert_as_printed("cannons", s.cannons, 5.2, 0.1);
    assert_about("enemies", s.enemies, 143.0);
}

#[test]
fn a_level_is_a_function_of_its_parameters() {
    for theme in THEMES {
        for difficulty in [0, 4] {
            let p = GenParams {
                seed: 17,
                difficulty,
                theme,
                ..GenParams::default()
            };
            assert_eq!(generate(&p), generate(&p));
            let other = generate(&GenParams { seed: 18, ..p });
            assert_ne!(generate(&p).tiles(), other.tiles());
        }
    }
}

fn check_level(level: &Level, p: &GenParams) {
    let what = format!("{p:?}");
    let (width, height) = (level.width() as i32, level.height() as i32);
    assert_eq!(
        level.width(),
        p.length.clamp(MIN_LENGTH, MAX_LENGTH),
        "{what}"
    );
    assert_eq!(level.height(), p.height.max(MIN_HEIGHT), "{what}");
    assert_eq!(level.theme(), p.theme, "{what}");
    assert_eq!(level.start(), START, "{what}");
    // The exit is in the last column, over a ground top row 1–4 tiles above the bottom.
    let (ex, ey) = level.exit();
    assert_eq!(ex, width - 1, "{what}");
    assert!(
        (height - 5..=height - 2).contains(&ey),
        "{what}: exit row {ey}"
    );
    for x in START.0 - 1..=START.0 + 1 {
        for y in START.1 - 1..=START.1 + 1 {
            assert_eq!(level.tile(x, y), Tile::Empty, "{what}: ({x}, {y})");
        }
    }
    assert!(
        level.enemies().iter().all(|e| e.x > START.0 + 2),
        "{what}: a creature next to Mario's start"
    );
    for b in level.block_coins() {
        assert!((2..=10).contains(&b.coins), "{what}: {b:?}");
    }
    let ceiling = (0..width).any(|x| level.tile(x, 0) == Tile::Ground);
    assert_eq!(ceiling, p.theme != Theme::Overground, "{what}: ceiling");
    // Hill zones are overground only; the pillar in a 10-wide gap (from d=5) is made of
    // hill platforms in every theme.
    if p.theme != Theme::Overground && p.difficulty < 5 {
        assert!(!level.tiles().contains(&Tile::Platform), "{what}: a hill");
    }
    if p.difficulty == 0 {
        let stats = LevelStats::of(level);
        assert_eq!((stats.gap_columns, stats.cannons), (0.0, 0.0), "{what}");
    }
}

#[test]
fn every_theme_difficulty_and_size_gives_a_sound_level() {
    for theme in THEMES {
        for difficulty in 0..=10 {
            for (length, height) in [(50, 15), (256, 15), (300, 20), (1000, 32), (80, 0)] {
                for seed in [0, 1, 99] {
                    let p = GenParams {
                        seed,
                        difficulty,
                        theme,
                        length,
                        height,
                    };
                    check_level(&generate(&p), &p);
                }
            }
        }
    }
}

#[test]
fn extreme_parameters_are_brought_into_range() {
    for (length, height) in [(0, 0), (usize::MAX, usize::MAX), (49, 14)] {
        for difficulty in [11, 1000, u32::MAX] {
            for seed in [u64::MAX, 1 << 63, 2_147_483_646] {
                let p = GenParams {
                    seed,
                    difficulty,
                    theme: Theme::Underground,
                    length,
                    height,
                };
                let level = generate(&p);
                let used = p.clamped();
                assert_eq!((level.width(), level.height()), (used.length, used.height));
                assert_eq!(level, generate(&used));
            }
        }
    }
}

#[test]
fn the_benchmark_kinds_appear_at_their_difficulties() {
    let kinds = |difficulty| {
        let mut seen: Vec<EnemyKind> = (0..40)
            .flat_map(|seed| generate(&params(seed, difficulty)).enemies().to_vec())
            .map(|e| e.kind)
            .collect();
        seen.sort();
        seen.dedup();
        seen
    };
    use EnemyKind::*;
    assert_eq!(kinds(0), [Goomba, Flower]);
    let easy: Vec<EnemyKind> = EnemyKind::ALL
        .into_iter()
        .filter(|&k| !k.is_spiky() && k != WaveGoomba)
        .collect();
    assert_eq!(kinds(1), easy);
    assert_eq!(kinds(3), EnemyKind::ALL);
}

#[test]
fn stats_count_what_the_level_holds() {
    let level = generate(&params(5, 3));
    let s = LevelStats::of(&level);
    let count = |t: Tile| level.tiles().iter().filter(|&&x| x == t).count() as f64;
    assert_eq!(s.tubes, count(Tile::PipeTopLeft));
    assert_eq!(s.cannons, count(Tile::CannonHead));
    assert_eq!(s.coins, count(Tile::Coin));
    assert_eq!(s.enemies + s.flowers, level.enemies().len() as f64);
    assert_eq!(LevelStats::mean(params(0, 3), 5..6), s);
    assert_eq!(LevelStats::mean(params(0, 3), 5..5), LevelStats::default());
}

#[test]
fn generated_levels_of_every_type_print_and_read_back_unchanged() {
    use mario_pca::engine::level_text::{parse, print};
    for theme in [Theme::Overground, Theme::Underground, Theme::Castle] {
        for difficulty in [0, 1, 3, 5, 8] {
            for seed in 0..12 {
                let level = generate(&GenParams {
                    seed,
                    difficulty,
                    theme,
                    ..GenParams::default()
                });
                let text = print(&level);
                let back = parse(text.as_bytes(), "printed").unwrap_or_else(|e| panic!("{e}"));
                assert_eq!(
                    back, level,
                    "seed {seed}, difficulty {difficulty}, {theme:?}"
                );
            }
        }
    }
}
