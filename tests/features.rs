//! Each of the agent's 9 state variables on a small level where its value is known.

use std::sync::Arc;

use mario_pca::engine::{Buttons, Mode, World, WorldConfig, level_text};
use mario_pca::learn::features::{FeatureTracker, Features, N_FEATURES};

const NONE: Buttons = Buttons::NONE;

/// `rows` drawn over 12 empty rows and 3 of ground; Mario at column `col`, standing.
fn world(overlay: &[(usize, usize, char)], mode: Mode, col: i32) -> World {
    let mut rows: Vec<Vec<char>> = (0..15)
        .map(|r| vec![if r >= 12 { 'X' } else { '-' }; 30])
        .collect();
    for &(c, r, ch) in overlay {
        rows[r][c] = ch;
    }
    let text: String = rows
        .into_iter()
        .map(|r| r.into_iter().collect::<String>() + "\n")
        .collect();
    let level = level_text::parse(text.as_bytes(), "test").unwrap();
    let config = WorldConfig {
        mode,
        start: Some(((16 * col + 8) as f32, 191.0)),
        ..WorldConfig::default()
    };
    World::new(Arc::new(level), &config)
}

/// Step `n` ticks with `keys` and return the last tick's features.
fn run(w: &mut World, keys: Buttons, n: usize) -> Features {
    let mut t = FeatureTracker::new(w);
    let mut f = Features::default();
    for _ in 0..n {
        w.step(keys);
        f = t.update(w);
    }
    f
}

const CAN_JUMP: usize = 0;
const ON_GROUND: usize = 1;
const CAN_SHOOT: usize = 2;
const DIRECTION: usize = 3;
const CLOSE: usize = 4;
const MID: usize = 5;
const OBSTACLES: usize = 6;
const ENEMY_X: usize = 7;
const ENEMY_Y: usize = 8;

#[test]
fn standing_mario_is_on_the_ground_and_may_jump() {
    let mut w = world(&[], Mode::Small, 5);
    let f = run(&mut w, NONE, 5).0;
    assert_eq!((f[CAN_JUMP], f[ON_GROUND], f[DIRECTION]), (1, 1, 8));
    assert_eq!((f[ENEMY_X], f[ENEMY_Y]), (21, 21), "no creature in range");
    assert_eq!(f[CLOSE] | f[MID], 0);
    assert_eq!(
        f[OBSTACLES], 0b1000,
        "only the ground ahead, below his feet"
    );
}

#[test]
fn holding_jump_after_landing_means_he_cannot_jump() {
    let mut w = world(&[], Mode::Small, 5);
    run(&mut w, NONE, 3);
    // In the air: can jump is 1 (airborne), on ground 0.
    let f = run(&mut w, Buttons::JUMP, 4).0;
    assert_eq!((f[CAN_JUMP], f[ON_GROUND]), (1, 0));
    assert_eq!(f[DIRECTION], 2, "rising is code 2");
    // Landed with JUMP still held.
    let f = run(&mut w, Buttons::JUMP, 40).0;
    assert_eq!((f[CAN_JUMP], f[ON_GROUND]), (0, 1));
}

#[test]
fn directions_of_running_and_falling() {
    let mut w = world(&[], Mode::Small, 5);
    run(&mut w, NONE, 3);
    assert_eq!(
        run(&mut w, Buttons::RIGHT | Buttons::SPEED, 10).0[DIRECTION],
        1
    );
    assert_eq!(
        run(&mut w, Buttons::LEFT | Buttons::SPEED, 20).0[DIRECTION],
        3
    );
    let mut w = world(&[], Mode::Small, 5);
    run(&mut w, NONE, 3);
    w.step(Buttons::RIGHT | Buttons::SPEED | Buttons::JUMP);
    assert_eq!(
        run(&mut w, Buttons::RIGHT | Buttons::SPEED | Buttons::JUMP, 3).0[DIRECTION],
        5
    );
    assert_eq!(
        run(&mut w, Buttons::RIGHT | Buttons::SPEED, 6).0[DIRECTION],
        4,
        "falling right"
    );
}

#[test]
fn can_shoot_needs_fire_mode_and_speed_released() {
    let mut w = world(&[], Mode::Fire, 5);
    assert_eq!(run(&mut w, NONE, 3).0[CAN_SHOOT], 1);
    assert_eq!(run(&mut w, Buttons::SPEED, 1).0[CAN_SHOOT], 0, "SPEED held");
    assert_eq!(run(&mut w, NONE, 1).0[CAN_SHOOT], 1);
    run(&mut w, Buttons::SPEED, 1);
    run(&mut w, NONE, 1);
    run(&mut w, Buttons::SPEED, 1);
    assert_eq!(
        run(&mut w, NONE, 1).0[CAN_SHOOT],
        0,
        "two fireballs are out"
    );
    let mut small = world(&[], Mode::Small, 5);
    assert_eq!(run(&mut small, NONE, 3).0[CAN_SHOOT], 0);
}

#[test]
fn a_creature_beside_mario_is_close_and_two_cells_off_is_midrange() {
    // Goombas penned so they stay put: one right beside Mario, one two cells left.
    let overlay = [
        (6, 11, 'g'),
        (7, 11, '#'),
        (1, 11, '#'),
        (2, 11, '-'),
        (3, 11, 'g'),
        (4, 11, '#'),
    ];
    let mut w = world(&overlay, Mode::Small, 5);
    let f = run(&mut w, NONE, 3).0;
    assert_eq!(f[CLOSE], 1 << (7 - 1), "right of Mario (code 1)");
    assert_eq!(f[MID], 1 << (7 - 3), "left of Mario (code 3)");
    assert_eq!(
        (f[ENEMY_X], f[ENEMY_Y]),
        (11, 10),
        "nearest: one cell right"
    );
    assert_eq!(
        f[OBSTACLES] & 0b1000,
        0b1000,
        "ground below the next column"
    );
}

#[test]
fn large_marios_ring_is_a_row_taller() {
    // A goomba standing on a block, two rows above the ground: level with a large
    // Mario's head, above a small Mario's reach.
    let overlay = [(6, 10, '#'), (6, 9, 'g'), (5, 9, '#'), (7, 9, '#')];
    let mut large = world(&overlay, Mode::Large, 5);
    let f = run(&mut large, NONE, 3).0;
    assert_eq!(
        f[CLOSE],
        1 << (7 - 5),
        "above-right of a tall Mario (code 5)"
    );
    let mut small = world(&overlay, Mode::Small, 5);
    let f = run(&mut small, NONE, 3).0;
    assert_eq!((f[CLOSE], f[MID]), (0, 1 << (7 - 5)));
}

#[test]
fn obstacles_read_the_column_right_of_mario_from_below_his_feet() {
    // A wall of two blocks right of Mario, then a brick above them; a platform top
    // is not an obstacle.
    let overlay = [(6, 11, '#'), (6, 10, 'S'), (6, 9, '%')];
    let mut w = world(&overlay, Mode::Small, 5);
    let f = run(&mut w, NONE, 3).0;
    assert_eq!(
        f[OBSTACLES], 0b1110,
        "ground, block and brick; not the platform"
    );
    let mut w = world(&[(6, 9, 'X')], Mode::Small, 5);
    assert_eq!(run(&mut w, NONE, 3).0[OBSTACLES], 0b1001);
}

#[test]
fn the_nearest_creature_is_reported_in_cells_or_21() {
    let mut w = world(
        &[(10, 11, 'g'), (11, 11, '#'), (9, 11, '#')],
        Mode::Small,
        5,
    );
    let f = run(&mut w, NONE, 3).0;
    assert_eq!(
        (f[ENEMY_X], f[ENEMY_Y]),
        (15, 10),
        "five cells right, same row"
    );
    let mut far = world(
        &[(20, 11, 'g'), (21, 11, '#'), (19, 11, '#')],
        Mode::Small,
        5,
    );
    let f = run(&mut far, NONE, 3).0;
    assert_eq!(
        (f[ENEMY_X], f[ENEMY_Y]),
        (21, 21),
        "15 cells away is out of range"
    );
    assert!(
        f.iter()
            .zip(mario_pca::learn::features::FEATURE_MAX)
            .all(|(v, m)| *v <= m)
    );
    assert_eq!(f.len(), N_FEATURES);
}
