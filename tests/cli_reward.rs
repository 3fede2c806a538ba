//! `mario-pca train --headless` under the reward readings, run as a user would.

mod cli_support;

use cli_support::{fails, ok};
use mario_pca::learn::agent::Agent;
use mario_pca::learn::reward::{Reading, RewardWeights};

#[test]
fn train_learns_under_the_reward_reading_it_is_given_and_keeps_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("a.agent");
    let out = path.to_str().unwrap();
    let train = [
        "train",
        "--headless",
        "--full",
        "--episodes",
        "2",
        "--out",
        out,
    ];
    ok(&train);
    assert_eq!(
        Agent::load(&path).unwrap().episode.reward,
        RewardWeights::default()
    );
    ok(&[&train[..], &["--reward", "kills"]].concat());
    assert_eq!(
        Agent::load(&path).unwrap().episode.reward.reading,
        Reading::Kills
    );
    fails(
        &[
            "train",
            "--headless",
            "--resume",
            out,
            "--reward",
            "original",
        ],
        "cannot be used with",
    );
    fails(
        &[&train[..], &["--reward", "stomps"]].concat(),
        "original or kills",
    );
}
