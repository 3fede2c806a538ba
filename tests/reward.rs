//! The reward `Env::step` pays, event by event, on small hand-drawn levels: the
//! benchmark's intermediate reward by default (`Mario.stomp` +10, hurt −42, death −512),
//! and the older "kills" reading (+10 per kill of any kind, nothing for other stomps).

use mario_pca::engine::buttons::parse_script;
use mario_pca::engine::{DeathCause, Mode, Sprite, SpriteKind, TickEvents};
use mario_pca::learn::env::{Env, EpisodeConfig, Step};
use mario_pca::learn::reward::{Reading, RewardWeights};

/// A 40-column level: ground from row 12 down, `items` (column, row, char) above it and
/// Mario's start `M` at `start` (column, row).
fn level(items: &[(usize, usize, char)], start: (usize, usize)) -> String {
    let mut rows: Vec<Vec<char>> = (0..15)
        .map(|r| vec![if r < 12 { '-' } else { 'X' }; 40])
        .collect();
    for &(c, r, ch) in items {
        rows[r][c] = ch;
    }
    rows[start.1][start.0] = 'M';
    rows.into_iter()
        .map(|r| r.into_iter().collect::<String>() + "\n")
        .collect()
}

/// One tick of an episode: the reward under both readings, and what the tick did.
struct Tick {
    original: f64,
    kills: f64,
    step: Step,
    /// The sprites after the tick.
    sprites: Vec<Sprite>,
    mode: Mode,
}

impl Tick {
    /// The first shell's facing after the tick (0 at rest), if there is a shell.
    fn shell_facing(&self) -> Option<i32> {
        self.sprites
            .iter()
            .find(|s| matches!(s.kind, SpriteKind::Shell { .. }))
            .map(|s| s.facing)
    }
}

/// Steps the default environment (the original reading) and one with the kills reading
/// through the same episode on `text`, Mario starting in `mode` and playing `keys`; the
/// episode may end before the keys do.
fn episode(text: &str, mode: Mode, keys: &str) -> Vec<Tick> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("level.txt");
    std::fs::write(&path, text).unwrap();
    let config = EpisodeConfig {
        level_file: Some(path),
        modes: vec![mode],
        ..EpisodeConfig::default()
    };
    assert_eq!(
        config.reward,
        RewardWeights::with_reading(Reading::Original)
    );
    let mut original = Env::new(config.clone()).unwrap();
    let mut kills = Env::new(EpisodeConfig {
        reward: RewardWeights::with_reading(Reading::Kills),
        ..config
    })
    .unwrap();
    original.reset(Some(0));
    kills.reset(Some(0));
    let mut ticks = Vec::new();
    for b in parse_script(keys).unwrap() {
        let (step, other) = (original.step_buttons(b), kills.step_buttons(b));
        assert_eq!(step.info.events, other.info.events, "the same episode");
        let world = original.world();
        ticks.push(Tick {
            original: step.reward,
            kills: other.reward,
            step,
            sprites: world.sprites().copied().collect(),
            mode: world.mario().mode(),
        });
        if step.done() {
            break;
        }
    }
    ticks
}

/// The number (from 1) of the one tick where `what` holds.
fn the_tick(ticks: &[Tick], what: impl Fn(usize, &Tick) -> bool) -> usize {
    let found: Vec<usize> = (0..ticks.len())
        .filter(|&i| what(i, &ticks[i]))
        .map(|i| i + 1)
        .collect();
    assert_eq!(found.len(), 1, "ticks {found:?}");
    found[0]
}

/// The rewards of the ticks that paid any, as (tick, original, kills).
fn paid(ticks: &[Tick]) -> Vec<(usize, f64, f64)> {
    (0..ticks.len())
        .filter(|&i| ticks[i].original != 0.0 || ticks[i].kills != 0.0)
        .map(|i| (i + 1, ticks[i].original, ticks[i].kills))
        .collect()
}

fn events(t: &Tick) -> &TickEvents {
    &t.step.info.events
}

/// A creature penned between two blocks, right under Mario's start.
fn penned(creature: char, start_row: usize) -> String {
    level(
        &[(8, 11, '#'), (9, 11, creature), (11, 11, '#')],
        (10, start_row),
    )
}

#[test]
fn a_stomp_pays_10() {
    let ticks = episode(&penned('g', 2), Mode::Small, "40:-");
    let t = the_tick(&ticks, |_, t| events(t).stomp_kills == 1);
    assert_eq!(events(&ticks[t - 1]).stomps, 1);
    assert_eq!(paid(&ticks), [(t, 10.0, 10.0)]);
}

#[test]
fn a_stomp_that_only_takes_the_wings_pays_10_but_nothing_under_the_kills_reading() {
    let ticks = episode(&penned('G', 8), Mode::Small, "30:-");
    let wings = the_tick(&ticks, |_, t| {
        events(t).stomps == 1 && events(t).stomp_kills == 0
    });
    let kill = the_tick(&ticks, |_, t| events(t).stomp_kills == 1);
    assert!(
        wings < kill,
        "the second stomp kills the goomba it unwinged"
    );
    assert_eq!(paid(&ticks), [(wings, 10.0, 0.0), (kill, 10.0, 10.0)]);
}

#[test]
fn a_stomp_on_a_shell_pays_10_but_nothing_under_the_kills_reading() {
    // Mario stomps a penned koopa, drifts right during the bounce and comes down on
    // its shell, which sets it off.
    let koopa = level(&[(9, 11, '#'), (10, 11, 'k'), (11, 11, '#')], (10, 2));
    let ticks = episode(&koopa, Mode::Small, "14:-,2:R,10:-");
    let kill = the_tick(&ticks, |_, t| events(t).stomp_kills == 1);
    let shell = the_tick(&ticks, |i, t| {
        events(t).stomps == 1
            && events(t).stomp_kills == 0
            && ticks[i - 1].shell_facing() == Some(0)
    });
    assert_ne!(
        ticks[shell - 1].shell_facing(),
        Some(0),
        "the stomp set it off"
    );
    assert_eq!(paid(&ticks), [(kill, 10.0, 10.0), (shell, 10.0, 0.0)]);
}

#[test]
fn a_stomp_on_a_bullet_bill_pays_10() {
    // A cannon on the ground fires at Mario, who jumps at the right moment.
    let cannon = level(&[(15, 11, 'B')], (3, 11));
    let ticks = episode(&cannon, Mode::Small, "60:-,11:J,40:-");
    let stomp = the_tick(&ticks, |_, t| events(t).stomp_kills == 1);
    assert!(
        ticks[stomp - 1]
            .sprites
            .iter()
            .any(|s| s.kind == SpriteKind::BulletBill && s.dead),
        "the stomp killed the bill"
    );
    assert_eq!(events(&ticks[stomp - 1]).stomps, 1);
    assert_eq!(paid(&ticks), [(stomp, 10.0, 10.0)]);
}

/// Small Mario stomps a koopa walking at him, drifts back left, then walks right into
/// the shell at rest and kicks it into a goomba coming the other way.
fn kick_a_shell_into_a_goomba() -> Vec<Tick> {
    let text = level(&[(10, 11, 'k'), (18, 11, 'g')], (3, 11));
    episode(&text, Mode::Small, "48:-,11:J,4:-,12:L,10:-,40:R")
}

#[test]
fn a_kick_pays_nothing() {
    let ticks = kick_a_shell_into_a_goomba();
    let kick = the_tick(&ticks, |i, t| {
        i > 0 && ticks[i - 1].shell_facing() == Some(0) && t.shell_facing() == Some(1)
    });
    let t = &ticks[kick - 1];
    assert_eq!(*events(t), TickEvents::default(), "a kick is no stomp");
    assert_eq!((t.original, t.kills), (0.0, 0.0));
    assert!(!t.step.done() && t.mode == Mode::Small, "nor a hurt");
}

#[test]
fn a_kill_by_a_shell_pays_nothing_but_10_under_the_kills_reading() {
    let ticks = kick_a_shell_into_a_goomba();
    let stomp = the_tick(&ticks, |_, t| events(t).stomp_kills == 1);
    let kill = the_tick(&ticks, |_, t| events(t).shell_kills == 1);
    assert_eq!(paid(&ticks), [(stomp, 10.0, 10.0), (kill, 0.0, 10.0)]);
}

/// A goomba walking left from column 12 at Mario, who stands still at column 3.
fn goomba_ahead() -> String {
    level(&[(12, 11, 'g')], (3, 11))
}

#[test]
fn a_kill_by_a_fireball_pays_nothing_but_10_under_the_kills_reading() {
    let ticks = episode(&goomba_ahead(), Mode::Fire, "6:-,1:S,20:-");
    assert_eq!(events(&ticks[6]).fireballs_thrown, 1);
    let kill = the_tick(&ticks, |_, t| events(t).fire_kills == 1);
    assert_eq!(paid(&ticks), [(kill, 0.0, 10.0)]);
}

#[test]
fn a_hurt_costs_42() {
    let ticks = episode(&goomba_ahead(), Mode::Large, "100:-");
    let hurt = the_tick(&ticks, |_, t| events(t).hurts == 1);
    let t = &ticks[hurt - 1];
    assert_eq!(t.mode, Mode::Small);
    assert!(!t.step.done());
    assert_eq!(paid(&ticks), [(hurt, -42.0, -42.0)]);
}

#[test]
fn a_hurt_that_kills_small_mario_costs_42_and_512() {
    let ticks = episode(&goomba_ahead(), Mode::Small, "100:-");
    let hurt = the_tick(&ticks, |_, t| events(t).hurts == 1);
    let t = &ticks[hurt - 1];
    assert!(t.step.terminated && !t.step.truncated);
    assert_eq!(t.step.info.death, Some(DeathCause::Enemy));
    assert_eq!(hurt, ticks.len(), "the episode ends there");
    assert_eq!(paid(&ticks), [(hurt, -554.0, -554.0)]);
    assert_eq!(t.step.info.total_reward, -554.0);
}
