//! Each game mechanic on a small hand-drawn level where the outcome is known.

use std::sync::Arc;

use mario_pca::engine::{
    Buttons, DeathCause, Mode, SpriteKind, Status, Tile, World, WorldConfig, level_text,
};

const L: Buttons = Buttons::LEFT;
const R: Buttons = Buttons::RIGHT;
const D: Buttons = Buttons::DOWN;
const J: Buttons = Buttons::JUMP;
const S: Buttons = Buttons::SPEED;
const NONE: Buttons = Buttons::NONE;

/// A world on a level drawn as text, Mario in `mode` at pixel `start` (x centre, y feet).
fn world(text: &str, mode: Mode, start: (f32, f32)) -> World {
    let level = level_text::parse(text.as_bytes(), "test").unwrap();
    let config = WorldConfig {
        mode,
        start: Some(start),
        ..WorldConfig::default()
    };
    World::new(Arc::new(level), &config)
}

/// Feet y of Mario standing on ground whose top is row `r`.
fn on_row(r: i32) -> f32 {
    (16 * r - 1) as f32
}

/// Centre x of column `c`.
fn col(c: i32) -> f32 {
    (16 * c + 8) as f32
}

/// Step with `keys` until `done` holds (true) or `limit` ticks pass (false).
fn step_until(
    w: &mut World,
    keys: Buttons,
    limit: u32,
    mut done: impl FnMut(&World) -> bool,
) -> bool {
    for _ in 0..limit {
        w.step(keys);
        if done(w) {
            return true;
        }
    }
    false
}

fn count(w: &World, pred: impl Fn(SpriteKind) -> bool) -> usize {
    w.sprites()
        .filter(|s| pred(s.kind) && !s.is_dying())
        .count()
}

fn is_shell(k: SpriteKind) -> bool {
    matches!(k, SpriteKind::Shell { .. })
}

const FLAT: &str = "\
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
XXXXXXXXXXXXXXXXXXXXXXXXXXXXXX
XXXXXXXXXXXXXXXXXXXXXXXXXXXXXX
XXXXXXXXXXXXXXXXXXXXXXXXXXXXXX
";

/// `FLAT` with the given characters put on row 11 (just above the ground) at columns.
fn flat_with(items: &[(usize, char)]) -> String {
    let mut rows: Vec<Vec<char>> = FLAT.lines().map(|l| l.chars().collect()).collect();
    for &(c, ch) in items {
        rows[11][c] = ch;
    }
    rows.into_iter()
        .map(|r| r.into_iter().collect::<String>() + "\n")
        .collect()
}

#[test]
fn stomping_a_goomba_kills_it_and_bounces_mario() {
    // The goomba is penned in between two blocks so it stays under Mario.
    let mut w = world(
        &flat_with(&[(9, '#'), (10, 'g'), (11, '#')]),
        Mode::Small,
        (col(10), 120.0),
    );
    assert!(step_until(&mut w, NONE, 40, |w| w
        .last_events()
        .stomp_kills
        > 0));
    assert_eq!(w.totals().kills_by_stomp, 1);
    assert_eq!(w.totals().hurts, 0);
    assert!(w.mario().ya < 0.0, "Mario bounces up off the goomba");
    // The squashed goomba lies there for 10 ticks, then is gone.
    step_until(&mut w, NONE, 12, |_| false);
    assert_eq!(count(&w, |k| k.code() == 80), 0);
    assert_eq!(w.status(), Status::Running);
}

#[test]
fn a_spiky_cannot_be_stomped_and_hurts_mario() {
    let mut w = world(
        &flat_with(&[(9, '#'), (10, 'y'), (11, '#')]),
        Mode::Large,
        (col(10), 100.0),
    );
    assert!(step_until(&mut w, NONE, 40, |w| w.last_events().hurts > 0));
    assert_eq!(w.mario().mode(), Mode::Small);
    assert_eq!(w.totals().kills, 0);
    assert_eq!(count(&w, |k| k.code() == 93), 1, "the spiky lives on");
}

/// A green koopa walks from column 10 towards small Mario, who jumps onto it at the
/// right moment (timings read off a trace), then drifts left during the bounce if `away`.
fn stomp_koopa(extra: &[(usize, char)], away: bool) -> World {
    let mut items = vec![(10, 'k')];
    items.extend_from_slice(extra);
    let mut w = world(&flat_with(&items), Mode::Small, (56.0, on_row(12)));
    step_until(&mut w, NONE, 50, |_| false);
    step_until(&mut w, J, 11, |_| false);
    assert!(
        step_until(&mut w, NONE, 10, |w| w.last_events().stomp_kills > 0),
        "stomped the koopa"
    );
    assert_eq!(count(&w, is_shell), 1, "the koopa became a shell");
    if away {
        w.step(NONE);
        assert!(step_until(&mut w, L, 40, |w| w.mario().on_ground));
        step_until(&mut w, NONE, 10, |_| false);
    }
    w
}

fn shell(w: &World) -> mario_pca::engine::Sprite {
    *w.sprites().find(|s| is_shell(s.kind)).expect("a shell")
}

#[test]
fn a_stomped_koopa_leaves_a_shell_that_landing_on_again_kicks() {
    let mut w = stomp_koopa(&[], false);
    assert_eq!(shell(&w).facing, 0, "the shell lies still");
    // Mario comes down on the shell at rest: that sets it moving.
    assert!(step_until(&mut w, NONE, 40, |w| w.last_events().stomps > 0));
    w.step(NONE);
    assert_ne!(shell(&w).facing, 0);
    assert!(
        shell(&w).xa.abs() > 9.0,
        "at shell speed, got {}",
        shell(&w).xa
    );
}

#[test]
fn walking_into_a_still_shell_kicks_it() {
    let mut w = stomp_koopa(&[], true);
    assert!(
        w.mario().x + 16.0 < shell(&w).x,
        "Mario waits left of the shell"
    );
    assert_eq!(shell(&w).facing, 0);
    assert!(step_until(&mut w, R, 60, |w| shell(w).facing != 0));
    assert_eq!(shell(&w).facing, 1, "kicked the way Mario walks");
    assert!(!w.mario().carrying());
    assert_eq!(w.totals().hurts, 0, "a kick does not hurt");
    step_until(&mut w, NONE, 3, |_| false);
    assert!(shell(&w).xa > 9.0);
}

#[test]
fn holding_speed_picks_a_shell_up_and_releasing_it_throws_it() {
    let mut w = stomp_koopa(&[], true);
    assert!(step_until(&mut w, R | S, 60, |w| w.mario().carrying()));
    for _ in 0..10 {
        w.step(L | S);
        let (m, s) = (*w.mario(), shell(&w));
        assert!(s.carried);
        assert_eq!(
            (s.x, s.y),
            (m.x + (m.facing * 8) as f32, m.y - 2.0),
            "held in front"
        );
    }
    assert_eq!(w.mario().facing, -1);
    w.step(L);
    assert!(!w.mario().carrying());
    w.step(L);
    let s = shell(&w);
    assert!(!s.carried);
    assert_eq!(s.facing, -1, "thrown the way Mario faces");
    assert!(s.xa < -9.0);
}

#[test]
fn a_kicked_shell_kills_the_creatures_it_hits() {
    let mut w = stomp_koopa(&[(18, 'g'), (20, 'g')], true);
    assert!(step_until(&mut w, R, 60, |w| shell(w).facing != 0));
    assert!(step_until(&mut w, NONE, 60, |w| w.totals().kills_by_shell >= 2));
    assert_eq!(count(&w, |k| k.code() == 80 && !is_shell(k)), 0);
}

#[test]
fn fireballs_kill_goombas_and_at_most_two_fly_at_once() {
    let text = flat_with(&[(14, 'g'), (16, 'g'), (18, 'g'), (20, 'g'), (22, 'g')]);
    let mut w = world(&text, Mode::Fire, (col(3), on_row(12)));
    step_until(&mut w, NONE, 5, |_| false);
    let mut most = 0;
    let mut thrown = 0;
    for t in 0..120 {
        // Tap SPEED every other tick: a fresh press each time.
        let keys = if t % 2 == 0 { S } else { NONE };
        w.step(keys);
        thrown += w.last_events().fireballs_thrown as u32;
        most = most.max(count(&w, |k| k == SpriteKind::Fireball));
    }
    assert!(w.totals().kills_by_fire >= 1, "a fireball killed a goomba");
    assert!(most <= 2, "{most} fireballs at once");
    assert_eq!(most, 2);
    assert!(
        thrown < 60,
        "presses while two fly are ignored ({thrown} thrown of 60 presses)"
    );
    // Holding SPEED throws only once: SPEED must be released to throw again.
    let mut w = world(FLAT, Mode::Fire, (col(3), on_row(12)));
    w.step(NONE);
    let mut thrown = 0;
    for _ in 0..50 {
        w.step(S);
        thrown += w.last_events().fireballs_thrown as u32;
    }
    assert_eq!(thrown, 1);
}

#[test]
fn small_mario_cannot_throw_fire() {
    let mut w = world(FLAT, Mode::Small, (col(3), on_row(12)));
    for t in 0..20 {
        w.step(if t % 2 == 0 { S } else { NONE });
    }
    assert_eq!(count(&w, |k| k == SpriteKind::Fireball), 0);
}

const LEDGE: &str = "\
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
------------------------------
XXXX--------XXXXXX------------
XXXX--------XXXXXX------------
XXXX--------XXXXXX------------
";

fn koopa_on_ledge(koopa: char) -> World {
    let mut rows: Vec<Vec<char>> = LEDGE.lines().map(|l| l.chars().collect()).collect();
    rows[11][14] = koopa;
    let text: String = rows
        .into_iter()
        .map(|r| r.into_iter().collect::<String>() + "\n")
        .collect();
    world(&text, Mode::Small, (col(1), on_row(12)))
}

#[test]
fn a_red_koopa_turns_at_ledges_and_a_green_one_walks_off() {
    let mut red = koopa_on_ledge('r');
    let mut turned = 0;
    let mut last = 0;
    for _ in 0..300 {
        red.step(NONE);
        let k = red
            .sprites()
            .find(|s| s.kind.code() == 82)
            .expect("the red koopa stays");
        assert!(
            k.x >= col(12) - 8.0 && k.x <= col(17) + 8.0,
            "stays on its ledge, x {}",
            k.x
        );
        assert_eq!(k.y, on_row(12));
        if last != 0 && k.facing != last {
            turned += 1;
        }
        last = k.facing;
    }
    assert!(turned >= 2, "turned {turned} times");

    let mut green = koopa_on_ledge('k');
    let fell = step_until(&mut green, NONE, 300, |w| {
        w.sprites().all(|s| s.kind.code() != 81 || s.y > on_row(12))
    });
    assert!(fell, "the green koopa walks off the ledge");
}

/// A level with one block two rows above the ground over column 10.
fn block_overhead(block: char, extra: &str) -> String {
    let mut rows: Vec<Vec<char>> = FLAT.lines().map(|l| l.chars().collect()).collect();
    rows[9][10] = block;
    let mut text: String = rows
        .into_iter()
        .map(|r| r.into_iter().collect::<String>() + "\n")
        .collect();
    text.push_str(extra);
    text
}

/// Jump straight up under column 10 and come back down.
fn jump_under(w: &mut World) {
    step_until(w, NONE, 3, |_| false);
    w.step(J);
    step_until(w, J, 12, |_| false);
    step_until(w, NONE, 30, |w| w.mario().on_ground);
    w.step(NONE);
}

#[test]
fn only_large_mario_breaks_bricks() {
    let mut small = world(&block_overhead('S', ""), Mode::Small, (col(10), on_row(12)));
    jump_under(&mut small);
    assert_eq!(
        small.tile_at(10, 9),
        Tile::Brick,
        "small Mario only bumps it"
    );
    assert!(small.recent_bumps().any(|(x, y, _)| (x, y) == (10, 9)));

    let mut large = world(&block_overhead('S', ""), Mode::Large, (col(10), on_row(12)));
    let mut broken = 0;
    step_until(&mut large, NONE, 3, |_| false);
    for _ in 0..14 {
        large.step(J);
        broken += large.last_events().bricks_broken;
    }
    assert_eq!(broken, 1);
    assert_eq!(large.tile_at(10, 9), Tile::Empty);
}

#[test]
fn a_multi_coin_block_pays_each_hit_then_is_spent() {
    let mut w = world(
        &block_overhead('Q', ";coins 10 9 3\n"),
        Mode::Small,
        (col(10), on_row(12)),
    );
    let mut coins = vec![];
    for _ in 0..4 {
        jump_under(&mut w);
        step_until(&mut w, NONE, 2, |_| false);
        coins.push(w.totals().coins);
    }
    assert_eq!(coins, vec![1, 2, 3, 3]);
    assert_eq!(w.tile_at(10, 9), Tile::Used);
}

#[test]
fn a_hidden_block_is_found_by_jumping_under_it() {
    let mut w = world(&block_overhead('2', ""), Mode::Small, (col(10), on_row(12)));
    jump_under(&mut w);
    assert_eq!(w.totals().hidden_blocks, 1);
    assert_eq!(w.totals().coins, 1);
    assert_eq!(w.tile_at(10, 9), Tile::Used, "found, it is a solid block");
}

#[test]
fn a_hidden_block_does_not_stop_mario_walking_through_it() {
    let mut w = world(&flat_with(&[(8, '2')]), Mode::Small, (col(3), on_row(12)));
    assert!(step_until(&mut w, R, 60, |w| w.mario().x > col(10)));
    assert_eq!(w.totals().hidden_blocks, 0);
}

#[test]
fn a_hidden_block_lets_mario_fall_through_it_from_above() {
    let mut rows: Vec<Vec<char>> = FLAT.lines().map(|l| l.chars().collect()).collect();
    rows[8][10] = '2';
    let text: String = rows
        .into_iter()
        .map(|r| r.into_iter().collect::<String>() + "\n")
        .collect();
    let mut w = world(&text, Mode::Small, (col(10), 40.0));
    assert!(step_until(&mut w, NONE, 40, |w| w.mario().on_ground));
    assert_eq!(
        w.mario().y,
        on_row(12),
        "he lands on the ground, not on the hidden block"
    );
}

#[test]
fn a_mushroom_makes_small_mario_large_and_a_flower_makes_him_fire() {
    let mut w = world(&block_overhead('?', ""), Mode::Small, (col(10), on_row(12)));
    jump_under(&mut w);
    assert_eq!(count(&w, |k| k == SpriteKind::Mushroom), 1);
    // The mushroom rises, then walks right; follow it.
    assert!(step_until(&mut w, R, 120, |w| w.totals().mushrooms == 1));
    assert_eq!(w.mario().mode(), Mode::Large);

    let mut w = world(&block_overhead('?', ""), Mode::Large, (col(10), on_row(12)));
    jump_under(&mut w);
    assert_eq!(count(&w, |k| k == SpriteKind::FireFlower), 1);
    // The flower stays on top of the block: step out from under the block, close enough
    // to reach it (within 16 px), and jump up beside it.
    step_until(&mut w, L, 3, |_| false);
    assert!(step_until(&mut w, NONE, 20, |w| w.mario().xa == 0.0));
    let x = w.mario().x;
    assert!(
        x > col(10) - 16.0 && x < (16 * 10 - 4) as f32,
        "beside the block, x {x}"
    );
    assert!(step_until(&mut w, J, 30, |w| w.totals().flowers == 1));
    assert_eq!(w.mario().mode(), Mode::Fire);
}

#[test]
fn getting_hurt_drops_a_mode_and_gives_32_invulnerable_ticks() {
    let text = flat_with(&[(9, '#'), (10, 'g'), (14, '#')]);
    let mut w = world(&text, Mode::Fire, (col(12), on_row(12)));
    assert!(step_until(&mut w, NONE, 60, |w| w.last_events().hurts > 0));
    assert_eq!(w.mario().mode(), Mode::Large);
    assert_eq!(w.mario().invulnerable_time, 32);
    // Standing in the goomba's way: no second hurt while invulnerable.
    let hurts = w.totals().hurts;
    for _ in 0..31 {
        w.step(NONE);
    }
    assert_eq!(w.totals().hurts, hurts, "invulnerable for 32 ticks");
    // Afterwards the goomba (still bouncing in its pen with Mario) hurts again.
    assert!(step_until(&mut w, NONE, 120, |w| w.totals().hurts > hurts));
    assert_eq!(w.mario().mode(), Mode::Small);
    // And a small Mario dies of it.
    assert!(step_until(&mut w, NONE, 200, |w| w.is_over()));
    assert_eq!(w.mario().death_cause, Some(DeathCause::Enemy));
}

#[test]
fn falling_into_a_pit_is_death() {
    let mut w = world(LEDGE, Mode::Large, (col(1), on_row(12)));
    assert!(step_until(&mut w, R, 200, |w| w.is_over()));
    assert_eq!(w.status(), Status::Dead);
    assert_eq!(w.last_events().death, Some(DeathCause::Pit));
}

#[test]
fn running_out_of_time_is_death() {
    let level = level_text::parse(FLAT.as_bytes(), "flat").unwrap();
    let config = WorldConfig {
        time_limit: 10,
        ..WorldConfig::default()
    };
    let mut w = World::new(Arc::new(level), &config);
    for _ in 0..9 {
        w.step(NONE);
        assert!(!w.is_over());
    }
    let e = w.step(NONE);
    assert_eq!(e.death, Some(DeathCause::TimeOut));
    assert_eq!(w.status(), Status::Dead);
    assert_eq!(
        w.step(R),
        Default::default(),
        "nothing happens after the end"
    );
}

#[test]
fn reaching_the_exit_wins() {
    let mut rows: Vec<Vec<char>> = FLAT.lines().map(|l| l.chars().collect()).collect();
    rows[11][20] = 'F';
    let text: String = rows
        .into_iter()
        .map(|r| r.into_iter().collect::<String>() + "\n")
        .collect();
    let mut w = world(&text, Mode::Small, (col(2), on_row(12)));
    assert!(step_until(&mut w, R | S, 200, |w| w.is_over()));
    assert_eq!(w.status(), Status::Won);
    assert!(w.last_events().win);
    assert_eq!(w.mario().x, (21 * 16) as f32);
}

const WALL: &str = "\
------------------------------
------------------------------
------------------------------
-----------X------------------
-----------X------------------
-----------X------------------
-----------X------------------
-----------X------------------
-----------X------------------
-----------X------------------
-----------X------------------
-----------X------------------
XXXXXXXXXXXXXXXXXXXXXXXXXXXXXX
XXXXXXXXXXXXXXXXXXXXXXXXXXXXXX
XXXXXXXXXXXXXXXXXXXXXXXXXXXXXX
";

#[test]
fn mario_slides_down_a_wall_and_jumps_off_it() {
    let mut w = world(WALL, Mode::Small, (col(8), on_row(12)));
    // Run at the wall and jump into it, then keep pushing with JUMP released.
    step_until(&mut w, R | S, 7, |_| false);
    step_until(&mut w, R | S | J, 8, |_| false);
    assert!(
        step_until(&mut w, R | S, 20, |w| w.mario().sliding),
        "slides down the wall"
    );
    let falling = w.mario().ya;
    w.step(R | S);
    assert!(w.mario().sliding);
    assert!(
        w.mario().ya < 8.0,
        "slides slowly, ya {falling} then {}",
        w.mario().ya
    );
    assert_eq!(w.mario().facing, 1);
    w.step(R | S | J);
    let m = w.mario();
    assert_eq!(m.facing, -1, "turns away from the wall");
    assert!(m.xa < 0.0, "pushed away from the wall, xa {}", m.xa);
    assert!(m.ya < 0.0, "and up, ya {}", m.ya);
}

#[test]
fn ducking_shrinks_large_mario_and_stops_him_walking() {
    let mut w = world(FLAT, Mode::Large, (col(5), on_row(12)));
    step_until(&mut w, NONE, 3, |_| false);
    w.step(D | R);
    assert!(w.mario().ducking);
    assert_eq!(w.mario().height, 12);
    let x = w.mario().x;
    step_until(&mut w, D | R, 10, |_| false);
    assert_eq!(w.mario().x, x, "no walking while ducking");
    w.step(NONE);
    assert_eq!(w.mario().height, 24);
}

#[test]
fn jump_must_be_released_to_jump_again() {
    let mut w = world(FLAT, Mode::Small, (col(5), on_row(12)));
    step_until(&mut w, NONE, 3, |_| false);
    let mut takeoffs = 0;
    let mut was_ground = true;
    for _ in 0..100 {
        w.step(J);
        if was_ground && !w.mario().on_ground {
            takeoffs += 1;
        }
        was_ground = w.mario().on_ground;
    }
    assert_eq!(takeoffs, 1, "holding JUMP gives one jump");
}
