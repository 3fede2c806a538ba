//! `mario-pca train --headless` with its default name: a second run with the same
//! seed and other settings gets a name of its own, and the first agent stays.

use std::process::Command;

use mario_pca::learn::agent::Agent;

#[test]
fn a_second_run_with_the_same_seed_and_another_scaling_keeps_the_first_agent() {
    let dir = tempfile::tempdir().unwrap();
    let train = |scaling: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_mario-pca"))
            .args(["train", "--headless", "--k", "2", "--tilings", "2"])
            .args(["--episodes", "2", "--seed", "5", "--scaling", scaling])
            .current_dir(dir.path())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let agents = dir.path().join("saves/agents");
    let said = train("range");
    assert!(said.contains("saves/agents/k2-2ep-s5.agent"), "{said}");
    let first = std::fs::read(agents.join("k2-2ep-s5.agent")).unwrap();
    let said = train("standard");
    assert!(said.contains("saves/agents/k2-2ep-s5-2.agent"), "{said}");
    assert_eq!(
        std::fs::read(agents.join("k2-2ep-s5.agent")).unwrap(),
        first
    );
    let second = Agent::load(&agents.join("k2-2ep-s5-2.agent")).unwrap();
    assert_eq!(second.episodes(), 2);
}
