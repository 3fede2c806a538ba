//! Demonstrations: recording, the file, replaying, and the default set.

use mario_pca::engine::generator::{GenParams, generate};
use mario_pca::engine::{Buttons, Mode, level_text};
use mario_pca::learn::demo::{
    self, AgentKind, DEFAULT_DEMOS_NAME, Demo, InputMode, Recorder, record_agent, replay,
};
use mario_pca::learn::env::{Env, EpisodeConfig, LevelSource};
use mario_pca::learn::features::Features;

/// Save, load back, and check that every episode's buttons replay to its features.
fn assert_replays(demo: &Demo) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("d.demo");
    demo.save(&path).unwrap();
    let back = Demo::load(&path).unwrap();
    assert_eq!(&back, demo);
    for (i, ep) in back.episodes.iter().enumerate() {
        assert_eq!(ep.buttons.len(), ep.features.len());
        assert_eq!(replay(ep).unwrap(), ep.features, "episode {i}");
    }
}

#[test]
fn scripted_demos_on_generated_levels_replay_exactly() {
    let config = EpisodeConfig::default();
    for agent in [AgentKind::Right, AgentKind::Random] {
        let demo = record_agent(agent, 3, 11, &config).unwrap();
        assert_eq!(demo.source, agent.name());
        assert_eq!(demo.input, InputMode::Scripted);
        assert_eq!(demo.episodes.len(), 3);
        assert_eq!(demo.states(), demo.feature_rows().count());
        assert_replays(&demo);
    }
}

#[test]
fn scripted_demos_on_a_level_file_replay_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("level.txt");
    let level = generate(&GenParams {
        seed: 77,
        ..GenParams::default()
    });
    std::fs::write(&path, level_text::print(&level)).unwrap();
    let config = EpisodeConfig {
        level_file: Some(path.clone()),
        time_limit: 600,
        ..EpisodeConfig::default()
    };
    for agent in [AgentKind::Right, AgentKind::Random] {
        let demo = record_agent(agent, 2, 5, &config).unwrap();
        for ep in &demo.episodes {
            assert!(matches!(&ep.spec.level, LevelSource::File { path: p, .. } if *p == path));
            assert!(ep.features.len() <= 600);
        }
        assert_replays(&demo);
    }
}

#[test]
fn recording_is_seeded_and_both_agents_meet_the_same_levels() {
    let config = EpisodeConfig {
        time_limit: 300,
        ..EpisodeConfig::default()
    };
    let a = record_agent(AgentKind::Random, 4, 9, &config).unwrap();
    assert_eq!(a, record_agent(AgentKind::Random, 4, 9, &config).unwrap());
    assert_ne!(a, record_agent(AgentKind::Random, 4, 10, &config).unwrap());
    let right = record_agent(AgentKind::Right, 4, 9, &config).unwrap();
    let specs = |d: &Demo| {
        d.episodes
            .iter()
            .map(|e| e.spec.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(specs(&a), specs(&right));
    assert_ne!(specs(&a)[0], specs(&a)[1]);
    // Every episode was played to its end.
    let mut env = Env::new(config.clone()).unwrap();
    for ep in &a.episodes {
        env.reset_to(ep.spec.clone()).unwrap();
        let last = ep
            .buttons
            .iter()
            .map(|&b| env.step_buttons(b))
            .last()
            .unwrap();
        assert!(last.done());
    }
}

#[test]
fn a_recorder_keeps_ticks_in_order() {
    let mut env = Env::new(EpisodeConfig::default()).unwrap();
    env.reset(Some(1));
    let mut r = Recorder::new(env.spec().clone());
    r.record(Buttons::RIGHT, Features([1; 9]));
    r.record(Buttons::JUMP, Features([2; 9]));
    let ep = r.finish();
    assert_eq!(ep.spec, *env.spec());
    assert_eq!(ep.buttons, [Buttons::RIGHT, Buttons::JUMP]);
    assert_eq!(ep.features, [Features([1; 9]), Features([2; 9])]);
}

#[test]
fn the_shipped_default_set_is_the_experts_over_every_mode() {
    let d = demo::default_demos();
    assert_eq!(d.fallback, None, "saves/demos/expert.demo is used");
    let d = d.demo;
    assert_eq!(d.source, AgentKind::Expert.name());
    assert_eq!(d.episodes.len(), demo::DEFAULT_EPISODES);
    let modes: std::collections::BTreeSet<_> =
        d.episodes.iter().map(|e| e.spec.mode.code()).collect();
    assert_eq!(modes.len(), Mode::ALL.len());
    let rows: Vec<[f64; 9]> = d.feature_rows().collect();
    assert_eq!(rows.len(), d.states());
    // Every feature varies somewhere in the set.
    for j in 0..9 {
        assert!(
            rows.iter().any(|r| r[j] != rows[0][j]),
            "feature {j} never changes"
        );
    }
    let set = mario_pca::learn::setup::DemoSet::builtin();
    assert_eq!((set.name.as_str(), set.rows), (DEFAULT_DEMOS_NAME, rows));
}

#[test]
fn a_damaged_or_foreign_demo_file_is_an_error_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("x.demo");
    let demo = record_agent(AgentKind::Right, 1, 3, &EpisodeConfig::default()).unwrap();
    demo.save(&path).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    std::fs::write(&path, &bytes[..bytes.len() / 2]).unwrap();
    let e = Demo::load(&path).unwrap_err().to_string();
    assert!(e.contains("x.demo") && e.contains("truncated"), "{e}");
    let rows: Vec<[f64; 9]> = demo.feature_rows().collect();
    mario_pca::learn::pca::Pca::fit(&rows, Default::default())
        .unwrap()
        .save(&path)
        .unwrap();
    let e = Demo::load(&path).unwrap_err().to_string();
    assert!(e.contains("not a demonstration file"), "{e}");
}

#[test]
fn files_are_cut_to_the_episodes_and_states_asked_for() {
    use mario_pca::learn::setup::{DemoChoice, DemoSet, DemoSource};
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("r.demo");
    let demo = record_agent(AgentKind::Right, 3, 4, &EpisodeConfig::default()).unwrap();
    demo.save(&path).unwrap();
    let files = [path];
    let choose = |episodes, states| {
        DemoSet::choose(&DemoChoice {
            source: DemoSource::Files,
            files: &files,
            agent: None,
            episodes,
            states,
        })
        .unwrap()
    };
    assert_eq!(choose(0, 0).rows.len(), demo.states());
    let two = choose(2, 0);
    let first_two = demo.episodes[0].features.len() + demo.episodes[1].features.len();
    assert_eq!(two.rows.len(), first_two);
    assert!(
        two.name.ends_with("(run-right agent), first 2 episodes"),
        "{}",
        two.name
    );
    let few = choose(2, 10);
    assert_eq!(few.rows, two.rows[..10]);
    assert!(
        few.name.ends_with("first 2 episodes, first 10 states"),
        "{}",
        few.name
    );
}
