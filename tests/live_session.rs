//! The live training session, headless: every episode is reported once and in order,
//! the agents do not depend on the thread count, and pause, resume and stop work
//! between episodes.

use std::time::{Duration, Instant};

use mario_pca::experiment::live::{LiveSession, Report, Trained, save_agents};
use mario_pca::experiment::{ExperimentConfig, Space};

/// Two spaces × two trials of short episodes.
fn config(episodes: u32) -> ExperimentConfig {
    let mut c = ExperimentConfig::default();
    c.experiment.spaces = vec![Space::Pca(2), Space::Full];
    c.experiment.trials = 2;
    c.experiment.episodes = episodes;
    c.experiment.seed = 5;
    c.episode.time_limit = 200;
    c
}

/// Every report that has come, in order.
fn drain(session: &LiveSession) -> Vec<Report> {
    std::iter::from_fn(|| session.try_recv()).collect()
}

/// Wait (a few seconds at most) until `cond` holds for the reports gathered so far.
fn wait_until(session: &LiveSession, reports: &mut Vec<Report>, cond: impl Fn(&[Report]) -> bool) {
    let deadline = Instant::now() + Duration::from_secs(60);
    while !cond(reports) {
        assert!(Instant::now() < deadline, "no progress: {reports:?}");
        std::thread::sleep(Duration::from_millis(5));
        reports.extend(drain(session));
    }
}

/// The agents as their saved bytes, which hold everything they learned.
fn saved_bytes(trained: &[Trained]) -> Vec<Vec<u8>> {
    let dir = tempfile::tempdir().unwrap();
    save_agents(trained, dir.path(), 5)
        .into_iter()
        .map(|p| std::fs::read(p.unwrap()).unwrap())
        .collect()
}

fn run_to_end(threads: usize) -> (Vec<Report>, Vec<Trained>) {
    let mut session = LiveSession::start(&config(EPISODES), threads).unwrap();
    assert_eq!(session.threads(), threads);
    let trained = session.finish();
    (drain(&session), trained)
}

/// Episodes per job: with two workers, a job can pass from one to the other between them.
const EPISODES: u32 = 12;

#[test]
fn every_episode_is_reported_and_the_agents_are_the_same_on_one_or_two_threads() {
    let (one_reports, one) = run_to_end(1);
    let (two_reports, two) = run_to_end(2);
    assert_eq!(one.len(), 4);
    for reports in [&one_reports, &two_reports] {
        assert_eq!(reports.len(), 4 * EPISODES as usize);
        for j in 0..4 {
            let episodes: Vec<u32> = reports
                .iter()
                .filter_map(|r| match r {
                    Report::Episode(p) if p.job == j => Some(p.episode),
                    _ => None,
                })
                .collect();
            let expected: Vec<u32> = (0..EPISODES).collect();
            assert_eq!(episodes, expected, "job {j}: each episode once, in order");
        }
    }
    for (j, t) in one.iter().enumerate() {
        assert_eq!(t.job.trial as usize, j % 2);
        assert_eq!(t.agent.episodes(), EPISODES as usize);
    }
    assert_eq!(
        one.iter().map(|t| t.job).collect::<Vec<_>>(),
        two.iter().map(|t| t.job).collect::<Vec<_>>()
    );
    assert_eq!(saved_bytes(&one), saved_bytes(&two));
    // Trial 0 of k = 2 is not trial 1: the seeds differ.
    assert_ne!(one[0].job.seed, one[1].job.seed);
}

#[test]
fn pause_holds_the_workers_resume_goes_on_and_stop_ends_at_an_episode_boundary() {
    let mut session = LiveSession::start(&config(100_000), 2).unwrap();
    let mut reports = Vec::new();
    wait_until(&session, &mut reports, |r| r.len() >= 4);
    session.pause();
    assert!(session.paused());
    // The episodes under way end; then nothing more comes while paused.
    std::thread::sleep(Duration::from_millis(300));
    reports.extend(drain(&session));
    let at_pause = reports.len();
    std::thread::sleep(Duration::from_millis(300));
    assert!(drain(&session).is_empty(), "no episodes while paused");
    session.resume();
    wait_until(&session, &mut reports, |r| r.len() >= at_pause + 4);
    session.stop();
    let trained = session.finish();
    reports.extend(drain(&session));
    assert!(session.ended());
    // Each agent holds exactly the episodes reported for it, far fewer than asked for.
    for (j, t) in trained.iter().enumerate() {
        let n = reports
            .iter()
            .filter(|r| matches!(r, Report::Episode(p) if p.job == j))
            .count();
        assert_eq!(t.agent.episodes(), n, "job {j}");
        assert!(n < 100_000);
    }
}

#[test]
fn a_job_that_cannot_start_is_reported_and_the_others_still_train() {
    let mut c = config(2);
    c.experiment.spaces = vec![Space::Full];
    c.episode.level_file = Some("no/such/level.txt".into());
    let mut session = LiveSession::start(&c, 2).unwrap();
    let trained = session.finish();
    let reports = drain(&session);
    assert!(trained.is_empty());
    assert_eq!(reports.len(), 2, "{reports:?}");
    for r in reports {
        let Report::Failed { error, .. } = r else {
            panic!("{r:?}")
        };
        assert!(error.contains("no/such/level.txt"), "{error}");
    }
    // A configuration out of range is refused before any thread starts.
    let mut bad = config(2);
    bad.experiment.trials = 0;
    assert!(LiveSession::start(&bad, 2).is_err());
}
