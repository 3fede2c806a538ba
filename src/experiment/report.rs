//! A results folder read back and summed up per state space: what `mario-pca experiment
//! report` prints. It reads `summary.csv`, so it works on any finished (or merged) run.

use std::fmt::Write;
use std::path::Path;

use anyhow::{Context, Result, bail};

/// One space's learning, reduced to a few numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct SpaceReport {
    pub k: String,
    pub trials: u32,
    /// Mean reward (± standard error over trials) in the first and the last window.
    pub first: (f64, f64),
    pub last: (f64, f64),
    /// Win rate in the last window.
    pub last_win_rate: f64,
    /// The best window's mean reward, and the first episode of that window.
    pub best: (f64, u32),
    /// Mean reward over all windows: the area under the learning curve per episode, which
    /// rewards learning fast as well as learning well.
    pub overall: f64,
}

/// Read `dir/summary.csv` into one report per space, in the file's order.
pub fn read(dir: &Path) -> Result<Vec<SpaceReport>> {
    let path = dir.join("summary.csv");
    let text = std::fs::read_to_string(&path).with_context(|| {
        format!(
            "{}: cannot read it (is the run finished or merged?)",
            path.display()
        )
    })?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .with_context(|| format!("{}: no `{name}` column", path.display()))
    };
    let (k, start, trials) = (col("k")?, col("window_start")?, col("trials")?);
    let (reward, stderr, wins) = (
        col("mean_reward")?,
        col("stderr_reward")?,
        col("mean_win_rate")?,
    );
    let mut reports: Vec<SpaceReport> = Vec::new();
    let mut windows = 0u32;
    for (i, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        let num = |c: usize| -> Result<f64> {
            f.get(c).and_then(|v| v.parse().ok()).with_context(|| {
                format!(
                    "{}:{}: column {} is not a number",
                    path.display(),
                    i + 2,
                    c + 1
                )
            })
        };
        let (mean, se, win) = (num(reward)?, num(stderr)?, num(wins)?);
        let (first_episode, n) = (num(start)? as u32, num(trials)? as u32);
        match reports.last_mut() {
            Some(r) if r.k == f[k] => {
                r.last = (mean, se);
                r.last_win_rate = win;
                if mean > r.best.0 {
                    r.best = (mean, first_episode);
                }
                r.overall += mean;
                windows += 1;
            }
            _ => {
                if let Some(r) = reports.last_mut() {
                    r.overall /= windows as f64;
                }
                windows = 1;
                reports.push(SpaceReport {
                    k: f[k].to_string(),
                    trials: n,
                    first: (mean, se),
                    last: (mean, se),
                    last_win_rate: win,
                    best: (mean, first_episode),
                    overall: mean,
                });
            }
        }
    }
    match reports.last_mut() {
        Some(r) => r.overall /= windows as f64,
        None => bail!("{}: no windows in it", path.display()),
    }
    Ok(reports)
}

/// The reports as a table.
pub fn table(reports: &[SpaceReport]) -> String {
    // As wide as `identity` when it is there.
    let width = reports.iter().map(|r| r.k.len()).max().unwrap_or(0).max(5);
    let mut out = format!(
        "{:>width$}  trials   first window        last window         wins   best window           overall\n",
        "k"
    );
    for r in reports {
        let _ = writeln!(
            out,
            "{:>width$}  {:>6}   {:>8.1} ± {:<7.1}  {:>8.1} ± {:<7.1}  {:>4.0}%  {:>8.1} (from {:<5})  {:>8.1}",
            r.k,
            r.trials,
            r.first.0,
            r.first.1,
            r.last.0,
            r.last.1,
            100.0 * r.last_win_rate,
            r.best.0,
            r.best.1,
            r.overall
        );
    }
    out.push_str(
        "mean reward per episode ± standard error over trials; overall = mean over all windows\n",
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_reduce_to_first_last_best_and_overall() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("summary.csv"),
            "k,window_start,window_end,trials,mean_reward,stderr_reward,mean_win_rate,stderr_win_rate\n\
             2,0,9,3,-100,5,0,0\n2,10,19,3,50,4,0.1,0\n2,20,29,3,20,3,0.2,0\n\
             full,0,9,3,-200,6,0,0\nfull,10,19,3,-50,2,0.05,0\n",
        )
        .unwrap();
        let r = read(dir.path()).unwrap();
        assert_eq!(r.len(), 2);
        assert_eq!(
            (r[0].first, r[0].last, r[0].best),
            ((-100.0, 5.0), (20.0, 3.0), (50.0, 10))
        );
        assert!((r[0].overall - (-10.0)).abs() < 1e-9);
        assert_eq!(r[0].last_win_rate, 0.2);
        assert_eq!((r[1].k.as_str(), r[1].overall), ("full", -125.0));
        assert!(table(&r).contains("full"));
        // A longer name widens the first column: the trials still line up.
        let mut wide = r.clone();
        wide[1].k = "identity".into();
        let t = table(&wide);
        let lines: Vec<&str> = t.lines().collect();
        let end = lines[0].find("trials").unwrap() + "trials".len();
        for row in &lines[1..3] {
            assert_eq!(&row[end - 1..end], "3", "{t}");
        }
        assert!(read(&dir.path().join("nowhere")).is_err());
    }
}
