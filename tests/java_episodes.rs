//! Generated levels and whole episodes against the original Java engine (v0.1.9): the
//! levels of `tests/fixtures/java-episodes/` (copied from the reference set, whose README
//! sits beside them and says how they were made) print byte for byte from the generator,
//! and every recorded episode ends exactly as the original's did, played from the
//! generator and from the text alike.
//!
//! `MARIO_PCA_JAVA_EPISODES=DIR[:DIR…]` checks more sets made the same way (same files,
//! `traces.csv` uncompressed) besides the fixture.

mod java_csv;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use mario_pca::engine::buttons::parse_script;
use mario_pca::engine::level_text::{parse, print};
use mario_pca::engine::{
    GenParams, Level, Mode, Status, Theme, Tile, World, WorldConfig, generate,
};
use mario_pca::learn::reward::RewardWeights;

/// The fixture set, and any named by `MARIO_PCA_JAVA_EPISODES`.
fn sets() -> Vec<PathBuf> {
    let fixture = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/java-episodes");
    let more = std::env::var("MARIO_PCA_JAVA_EPISODES").unwrap_or_default();
    std::iter::once(fixture)
        .chain(more.split(':').filter(|d| !d.is_empty()).map(PathBuf::from))
        .collect()
}

type Row = std::collections::BTreeMap<String, String>;

fn read_csv(path: &Path) -> Vec<Row> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    java_csv::read_csv(&text)
}

struct Episode {
    set: PathBuf,
    id: String,
    agent: String,
    params: GenParams,
    outcome: Row,
    keys: String,
}

fn episodes() -> Vec<Episode> {
    sets().iter().flat_map(|set| episodes_of(set)).collect()
}

fn episodes_of(set: &Path) -> Vec<Episode> {
    let scripts = read_csv(&set.join("scripts.csv"));
    read_csv(&set.join("java_outcomes.csv"))
        .into_iter()
        .map(|o| {
            let (id, agent) = (o["id"].clone(), o["agent"].clone());
            let keys = scripts
                .iter()
                .find(|s| s["id"] == id && s["agent"] == agent)
                .unwrap()["script"]
                .clone();
            Episode {
                set: set.to_owned(),
                id,
                agent,
                params: params_of(&o),
                outcome: o,
                keys,
            }
        })
        .collect()
}

/// The generator's parameters for a row naming a recorded level's seed, difficulty and
/// type (the original's levels are 256 × 15).
fn params_of(row: &Row) -> GenParams {
    let theme = match row["type"].as_str() {
        "overground" => Theme::Overground,
        "underground" => Theme::Underground,
        _ => Theme::Castle,
    };
    GenParams {
        seed: row["seed"].parse().unwrap(),
        difficulty: row["difficulty"].parse().unwrap(),
        theme,
        length: 256,
        height: 15,
    }
}

fn java_text(e: &Episode) -> String {
    std::fs::read_to_string(e.set.join("levels").join(format!("{}.txt", e.id))).unwrap()
}

#[test]
fn generated_levels_print_as_the_originals_byte_for_byte() {
    let all = episodes();
    assert!(all.len() >= 24);
    for e in all.iter().filter(|e| e.agent == "runright") {
        let ours = print(&generate(&e.params));
        assert!(ours == java_text(e), "{}: the level differs", e.id);
    }
}

#[test]
fn generated_levels_hold_the_originals_creatures_and_passable_corners() {
    for e in episodes().iter().filter(|e| e.agent == "runright") {
        let level = generate(&e.params);
        let count = |n: &str| e.outcome[n].parse::<usize>().unwrap();
        assert_eq!(level.enemies().len(), count("creatures"), "{}", e.id);
        let in_tiles = level
            .enemies()
            .iter()
            .filter(|c| level.tile(c.x, c.y) != Tile::Empty)
            .filter(|c| c.kind != mario_pca::engine::EnemyKind::Flower)
            .count();
        assert_eq!(in_tiles, count("in_tile_creatures"), "{}", e.id);
        let corners = level
            .tiles()
            .iter()
            .filter(|&&t| t == Tile::GroundCorner)
            .count();
        // Whether the original's exit held ground under its princess tile is not in the
        // text: where the cell left of the exit is ground, `Level::new` guesses that it did
        // (see `mark_ground_corners`), and is wrong on a few levels in a hundred, by a
        // cell under the surface beside the exit. The episodes check those levels.
        let (ex, ey) = level.exit();
        if !level.tile(ex - 1, ey).is_ground() {
            assert_eq!(corners, count("passable_ground_cells"), "{}", e.id);
        }
        // And the text reads back as the same level.
        assert_eq!(parse(java_text(e).as_bytes(), &e.id).unwrap(), level);
    }
}

/// The levels of `tests/fixtures/java-levels/` (its README says how they were found): the
/// original writes no `F` on them, because its exit is the one the parser infers from the
/// text, while the ground under the exit holds an inside corner, which stops nothing in
/// play but is the `X` of the text. `no_f.csv` lists all of them, with the original's
/// exit; four are in `levels/` in full.
#[test]
fn levels_with_an_inside_corner_under_the_exit_print_no_f_as_the_original() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/java-levels");
    let rows = read_csv(&dir.join("no_f.csv"));
    assert!(rows.len() >= 80);
    let mut in_full = 0;
    for row in &rows {
        let id = row["id"].as_str();
        let level = generate(&params_of(row));
        let (ex, ey) = (
            row["exit_x"].parse().unwrap(),
            row["exit_y"].parse().unwrap(),
        );
        assert_eq!(level.exit(), (ex, ey), "{id}");
        let corner =
            (ey + 1..level.height() as i32).any(|y| level.tile(ex, y) == Tile::GroundCorner);
        assert!(corner, "{id}: no inside corner under the exit");
        let text = print(&level);
        assert!(
            !text.contains('F'),
            "{id}: an `F` the original does not write"
        );
        assert_eq!(parse(text.as_bytes(), id).unwrap(), level, "{id}");
        let recorded = dir.join("levels").join(format!("{id}.txt"));
        if recorded.exists() {
            let java = std::fs::read_to_string(&recorded).unwrap();
            assert!(text == java, "{id}: the level differs");
            in_full += 1;
        }
    }
    assert_eq!(in_full, 4);
}

/// What an episode came to, in the terms of the original's outcome file.
#[derive(Debug, PartialEq)]
struct Outcome {
    ticks: u32,
    status: u8,
    x: f32,
    y: f32,
    mode: u8,
    coins: u32,
    kills: u32,
    reward: i64,
}

/// Play `keys` from a fresh reset as the reference runs did: fire Mario, 3000 ticks, the
/// bump generator from 0. Returns the outcome and Mario's position and running reward
/// after each of the first ticks.
fn play(level: Level, e: &Episode) -> (Outcome, Vec<(f32, f32, i64)>) {
    let config = WorldConfig {
        mode: Mode::Fire,
        time_limit: 3000,
        start: None,
        seed: 0,
        difficulty: e.params.difficulty,
    };
    let mut world = World::new(Arc::new(level), &config);
    let (mut reward, mut trace) = (0i64, vec![(world.mario().x, world.mario().y, 0)]);
    for keys in parse_script(&e.keys).unwrap() {
        if world.is_over() {
            break;
        }
        reward += RewardWeights::default().reward(&world.step(keys)) as i64;
        trace.push((world.mario().x, world.mario().y, reward));
    }
    assert!(world.is_over(), "{} {}: the script ran out", e.id, e.agent);
    let m = world.mario();
    let outcome = Outcome {
        ticks: world.ticks(),
        status: (world.status() == Status::Won) as u8,
        x: m.x,
        y: m.y,
        mode: match m.mode() {
            Mode::Small => 0,
            Mode::Large => 1,
            Mode::Fire => 2,
        },
        coins: world.totals().coins,
        kills: world.totals().kills,
        reward,
    };
    (outcome, trace)
}

fn java_outcome(e: &Episode) -> Outcome {
    let o = &e.outcome;
    Outcome {
        ticks: o["ticks"].parse().unwrap(),
        status: o["status"].parse().unwrap(),
        x: o["x"].parse().unwrap(),
        y: o["y"].parse().unwrap(),
        mode: o["mode"].parse().unwrap(),
        coins: o["coins"].parse().unwrap(),
        kills: o["kills"].parse().unwrap(),
        reward: o["reward"].parse().unwrap(),
    }
}

fn check_episodes(level_of: impl Fn(&Episode) -> Level) {
    let mut traces: std::collections::HashMap<(String, String), Vec<Row>> = Default::default();
    for row in sets()
        .iter()
        .flat_map(|set| read_csv(&set.join("traces.csv")))
    {
        let key = (row["id"].clone(), row["agent"].clone());
        traces.entry(key).or_default().push(row);
    }
    let mut wrong = Vec::new();
    let all = episodes();
    for e in &all {
        let (ours, trace) = play(level_of(e), e);
        let want = java_outcome(e);
        if ours != want {
            wrong.push(format!(
                "{} {}: ours {ours:?}\n    java {want:?}",
                e.id, e.agent
            ));
            continue;
        }
        for t in &traces[&(e.id.clone(), e.agent.clone())] {
            let tick: usize = t["tick"].parse().unwrap();
            let java: (f32, f32, i64) = (
                t["x"].parse().unwrap(),
                t["y"].parse().unwrap(),
                t["reward"].parse().unwrap(),
            );
            if trace[tick] != java {
                wrong.push(format!(
                    "{} {} tick {tick}: ours {:?}, java {java:?}",
                    e.id, e.agent, trace[tick]
                ));
                break;
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {} episodes differ:\n{}",
        wrong.len(),
        all.len(),
        wrong.join("\n")
    );
}

#[test]
fn episodes_on_generated_levels_end_as_in_the_original() {
    check_episodes(|e| generate(&e.params));
}

#[test]
fn episodes_on_the_levels_read_from_text_end_as_in_the_original() {
    check_episodes(|e| parse(java_text(e).as_bytes(), &e.id).unwrap());
}
