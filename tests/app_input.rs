//! The held-key tracker, with time passed in: exact presses and releases, and the
//! linger heuristic of terminals that only repeat presses.

use std::time::{Duration, Instant};

use mario_pca::app::input::{FIRST_LINGER, FULL_JUMP_TICKS, HeldKeys, InputMode, REPEAT_LINGER};
use mario_pca::engine::Buttons;
use ratatui::crossterm::event::{KeyCode, KeyEventKind};

const PRESS: KeyEventKind = KeyEventKind::Press;
const RELEASE: KeyEventKind = KeyEventKind::Release;
const REPEAT: KeyEventKind = KeyEventKind::Repeat;

fn ms(t0: Instant, n: u64) -> Instant {
    t0 + Duration::from_millis(n)
}

#[test]
fn with_releases_a_button_is_held_from_press_to_release() {
    let t0 = Instant::now();
    let mut keys = HeldKeys::new(InputMode::Exact);
    assert_eq!(keys.sample(t0), Buttons::NONE);
    assert!(keys.key(KeyCode::Right, PRESS, t0));
    // Held however long it takes, with no repeats needed.
    for i in 1..50 {
        assert_eq!(keys.sample(ms(t0, 42 * i)), Buttons::RIGHT);
    }
    keys.key(KeyCode::Char('x'), PRESS, ms(t0, 2000));
    assert_eq!(keys.sample(ms(t0, 2001)), Buttons::RIGHT | Buttons::SPEED);
    keys.key(KeyCode::Right, RELEASE, ms(t0, 2010));
    assert_eq!(keys.sample(ms(t0, 2042)), Buttons::SPEED);
    // Auto-repeats change nothing.
    keys.key(KeyCode::Char('x'), REPEAT, ms(t0, 2050));
    keys.key(KeyCode::Char('x'), RELEASE, ms(t0, 2060));
    assert_eq!(keys.sample(ms(t0, 2084)), Buttons::NONE);
}

#[test]
fn with_releases_a_tap_between_two_ticks_still_counts_for_one() {
    let t0 = Instant::now();
    let mut keys = HeldKeys::new(InputMode::Exact);
    keys.key(KeyCode::Char(' '), PRESS, ms(t0, 5));
    keys.key(KeyCode::Char(' '), RELEASE, ms(t0, 20));
    assert_eq!(keys.sample(ms(t0, 42)), Buttons::JUMP);
    assert_eq!(keys.sample(ms(t0, 84)), Buttons::NONE);
}

#[test]
fn two_keys_for_one_button_hold_it_until_both_are_up() {
    let t0 = Instant::now();
    let mut keys = HeldKeys::new(InputMode::Exact);
    keys.key(KeyCode::Left, PRESS, t0);
    keys.key(KeyCode::Char('a'), PRESS, t0);
    keys.key(KeyCode::Left, RELEASE, ms(t0, 10));
    assert_eq!(keys.sample(ms(t0, 42)), Buttons::LEFT);
    keys.key(KeyCode::Char('a'), RELEASE, ms(t0, 50));
    assert_eq!(keys.sample(ms(t0, 84)), Buttons::NONE);
    assert!(!keys.key(KeyCode::Char('p'), PRESS, t0), "P is no game key");
}

#[test]
fn without_releases_a_key_lingers_longer_before_the_first_repeat() {
    let t0 = Instant::now();
    let mut keys = HeldKeys::new(InputMode::Heuristic);
    keys.key(KeyCode::Right, PRESS, t0);
    // Before the terminal's repeat delay the key counts as held...
    assert_eq!(keys.sample(ms(t0, 500)), Buttons::RIGHT);
    // ...and it goes once the first linger passes with no repeat.
    assert_eq!(keys.sample(t0 + FIRST_LINGER), Buttons::NONE);
}

#[test]
fn without_releases_repeats_keep_a_key_held_and_it_goes_soon_after_they_stop() {
    let t0 = Instant::now();
    let mut keys = HeldKeys::new(InputMode::Heuristic);
    keys.key(KeyCode::Right, PRESS, t0);
    // Legacy terminals send each auto-repeat as another press: 500 ms delay, then 30 Hz.
    let mut t = 500;
    while t <= 2000 {
        keys.key(KeyCode::Right, PRESS, ms(t0, t));
        assert_eq!(keys.sample(ms(t0, t + 20)), Buttons::RIGHT, "at {t} ms");
        t += 33;
    }
    let last = ms(t0, t - 33);
    assert_eq!(
        keys.sample(last + REPEAT_LINGER - Duration::from_millis(1)),
        Buttons::RIGHT
    );
    assert_eq!(keys.sample(last + REPEAT_LINGER), Buttons::NONE);
}

#[test]
fn without_releases_a_jump_press_is_a_full_jump_and_holding_it_is_one_jump() {
    let t0 = Instant::now();
    let mut keys = HeldKeys::new(InputMode::Heuristic);
    keys.key(KeyCode::Char(' '), PRESS, t0);
    let mut held = 0;
    // Held down: repeats from 500 ms on, 30 Hz, for two seconds; one tick every 42 ms.
    let mut next_repeat = 500;
    for tick in 1..48u64 {
        let now = 42 * tick;
        while next_repeat <= now {
            keys.key(KeyCode::Char(' '), PRESS, ms(t0, next_repeat));
            next_repeat += 33;
        }
        if keys.sample(ms(t0, now)).has(Buttons::JUMP) {
            held += 1;
        }
    }
    assert_eq!(held, FULL_JUMP_TICKS, "one full jump, then released");
    // Let go, then press again: a new jump.
    let later = ms(t0, next_repeat + 1000);
    keys.key(KeyCode::Char(' '), PRESS, later);
    assert!(keys.sample(later).has(Buttons::JUMP));
}

#[test]
fn without_releases_a_key_held_when_another_is_pressed_is_carried_by_it() {
    let t0 = Instant::now();
    let mut keys = HeldKeys::new(InputMode::Heuristic);
    // Right held and repeating...
    let mut t = 0;
    keys.key(KeyCode::Right, PRESS, ms(t0, t));
    t = 500;
    while t < 1000 {
        keys.key(KeyCode::Right, PRESS, ms(t0, t));
        t += 33;
    }
    // ...then X pressed and held too: the terminal now repeats only X.
    keys.key(KeyCode::Char('x'), PRESS, ms(t0, t));
    let x_down = t;
    assert_eq!(keys.sample(ms(t0, t + 20)), Buttons::RIGHT | Buttons::SPEED);
    t += 500;
    while t < 3000 {
        keys.key(KeyCode::Char('x'), PRESS, ms(t0, t));
        assert_eq!(
            keys.sample(ms(t0, t + 20)),
            Buttons::RIGHT | Buttons::SPEED,
            "at {t} ms"
        );
        t += 33;
    }
    assert!(t - x_down > 1000);
    // X let go: no more events at all, and both go.
    assert_eq!(keys.sample(ms(t0, t - 33) + REPEAT_LINGER), Buttons::NONE);
    // A later press of X alone does not bring Right back.
    keys.key(KeyCode::Char('x'), PRESS, ms(t0, t + 1000));
    assert_eq!(keys.sample(ms(t0, t + 1010)), Buttons::SPEED);
}

#[test]
fn letting_go_of_everything_clears_held_keys() {
    let t0 = Instant::now();
    let mut keys = HeldKeys::new(InputMode::Exact);
    keys.key(KeyCode::Right, PRESS, t0);
    keys.release_all();
    assert_eq!(keys.sample(ms(t0, 42)), Buttons::NONE);
}
