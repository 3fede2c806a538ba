//! The port reproduces a trajectory recorded from the original engine, bit for bit.

use std::sync::Arc;

use mario_pca::engine::buttons::parse_script;
use mario_pca::engine::{Level, Mode, Theme, Tile, World, WorldConfig};

/// Flat 256×15 level with ground from row 12 down, no exit in reach.
fn flat_level() -> Level {
    let (w, h) = (256, 15);
    let mut tiles = vec![Tile::Empty; w * h];
    for x in 0..w {
        for y in 12..h {
            tiles[x * h + y] = Tile::Ground;
        }
    }
    Level::new(
        w,
        h,
        tiles,
        vec![],
        vec![],
        (2, 2),
        (255, 11),
        Theme::Overground,
    )
    .unwrap()
}

#[test]
fn small_mario_runs_and_jumps_exactly_as_the_original() {
    let csv = include_str!("fixtures/reference_trajectory.csv");
    let config = WorldConfig {
        mode: Mode::Small,
        start: Some((32.0, 32.0)),
        ..WorldConfig::default()
    };
    let mut world = World::new(Arc::new(flat_level()), &config);
    let script = parse_script("30:-,40:RS,12:RSJ,48:RS").unwrap();
    let mut rows = csv.lines();
    assert_eq!(rows.next(), Some("tick,x,y,xa,ya,onGround"));
    let mut checked = 0;
    for (tick, line) in rows.enumerate() {
        if tick > 0 {
            world.step(script[tick - 1]);
        }
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f[0].parse::<usize>().unwrap(), tick);
        let want: Vec<f32> = f[1..5].iter().map(|v| v.parse().unwrap()).collect();
        let m = world.mario();
        let got = [m.x, m.y, m.xa, m.ya];
        for (i, name) in ["x", "y", "xa", "ya"].iter().enumerate() {
            assert_eq!(
                got[i].to_bits(),
                want[i].to_bits(),
                "tick {tick}: {name} is {} but the original has {}",
                got[i],
                want[i]
            );
        }
        assert_eq!(
            m.on_ground as u8,
            f[5].parse::<u8>().unwrap(),
            "tick {tick}: onGround"
        );
        checked += 1;
    }
    assert_eq!(checked, 131);
}
