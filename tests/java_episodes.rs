//! Generated levels and whole episodes against the original Java engine (v0.1.9): the
//! levels of `tests/fixtures/java-episodes/` (copied from the reference set, whose README
//! sits beside them and says how they were made) print byte for byte from the generator,
//! and every recorded episode ends exactly as the original's did, played from the
//! generator and from the text alike.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use mario_pca::engine::buttons::parse_script;
use mario_pca::engine::level_text::{parse, print};
use mario_pca::engine::{
    GenParams, Level, Mode, Status, Theme, Tile, World, WorldConfig, generate,
};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/java-episodes")
}

/// The rows of a CSV file as maps from column name to field; fields may be quoted.
fn read_csv(name: &str) -> Vec<std::collections::HashMap<String, String>> {
    let text = std::fs::read_to_string(fixtures().join(name)).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = split_fields(lines.next().unwrap());
    lines
        .map(|l| header.iter().cloned().zip(split_fields(l)).collect())
        .collect()
}

fn split_fields(line: &str) -> Vec<String> {
    let (mut fields, mut field, mut quoted) = (Vec::new(), String::new(), false);
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => fields.push(std::mem::take(&mut field)),
            _ => field.push(c),
        }
    }
    fields.push(field);
    fields
}

struct Episode {
    id: String,
    agent: String,
    params: GenParams,
    outcome: std::collections::HashMap<String, String>,
    keys: String,
}

fn episodes() -> Vec<Episode> {
    let scripts = read_csv("scripts.csv");
    read_csv("java_outcomes.csv")
        .into_iter()
        .map(|o| {
            let (id, agent) = (o["id"].clone(), o["agent"].clone());
            let keys = scripts
                .iter()
                .find(|s| s["id"] == id && s["agent"] == agent)
                .unwrap()["script"]
                .clone();
            let theme = match o["type"].as_str() {
                "overground" => Theme::Overground,
                "underground" => Theme::Underground,
                _ => Theme::Castle,
            };
            let params = GenParams {
                seed: o["seed"].parse().unwrap(),
                difficulty: o["difficulty"].parse().unwrap(),
                theme,
                length: 256,
                height: 15,
            };
            Episode {
                id,
                agent,
                params,
                outcome: o,
                keys,
            }
        })
        .collect()
}

fn java_text(id: &str) -> String {
    std::fs::read_to_string(fixtures().join("levels").join(format!("{id}.txt"))).unwrap()
}

#[test]
fn generated_levels_print_as_the_originals_byte_for_byte() {
    let all = episodes();
    assert_eq!(all.len(), 24);
    for e in all.iter().filter(|e| e.agent == "runright") {
        let ours = print(&generate(&e.params));
        assert!(ours == java_text(&e.id), "{}: the level differs", e.id);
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
        assert_eq!(corners, count("passable_ground_cells"), "{}", e.id);
        // And the text reads back as the same level.
        assert_eq!(parse(java_text(&e.id).as_bytes(), &e.id).unwrap(), level);
    }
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
        reward += world.step(keys).original_reward() as i64;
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
    let traces = read_csv("traces.csv");
    let mut wrong = Vec::new();
    for e in &episodes() {
        let (ours, trace) = play(level_of(e), e);
        let want = java_outcome(e);
        if ours != want {
            wrong.push(format!(
                "{} {}: ours {ours:?}\n    java {want:?}",
                e.id, e.agent
            ));
            continue;
        }
        let java_trace = traces
            .iter()
            .filter(|t| t["id"] == e.id && t["agent"] == e.agent);
        for t in java_trace {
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
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn episodes_on_generated_levels_end_as_in_the_original() {
    check_episodes(|e| generate(&e.params));
}

#[test]
fn episodes_on_the_levels_read_from_text_end_as_in_the_original() {
    check_episodes(|e| parse(java_text(&e.id).as_bytes(), &e.id).unwrap());
}
