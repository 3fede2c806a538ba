//! Where a Play session's demonstration goes: `saves/demos/`, under a name that says
//! what it holds — level, starting mode, and when (UTC), e.g.
//! `01-first-steps-fire-20261214-193005.demo`.

use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

use crate::engine::Mode;

/// The default folder, relative to where the app runs.
pub const DEMOS_DIR: &str = "saves/demos";

/// The file for a session that started at `at`.
pub fn demo_path(dir: &Path, level_slug: &str, mode: Mode, at: SystemTime) -> PathBuf {
    dir.join(format!(
        "{level_slug}-{}-{}.demo",
        mode.name(),
        utc_stamp(at)
    ))
}

/// `YYYYMMDD-HHMMSS` in UTC.
pub fn utc_stamp(at: SystemTime) -> String {
    let secs = at.duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
    let (days, rest) = (secs / 86_400, secs % 86_400);
    let (y, m, d) = civil_from_days(days as i64);
    format!(
        "{y:04}{m:02}{d:02}-{:02}{:02}{:02}",
        rest / 3600,
        rest / 60 % 60,
        rest % 60
    )
}

/// The proleptic Gregorian date of a day count since 1970-01-01 (Howard Hinnant's
/// `civil_from_days`).
fn civil_from_days(days: i64) -> (i64, u32, u32) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn stamps_are_utc_dates_and_times() {
        assert_eq!(utc_stamp(UNIX_EPOCH), "19700101-000000");
        // 2000-02-29 12:34:56 UTC, a leap day.
        let t = UNIX_EPOCH + Duration::from_secs(951_827_696);
        assert_eq!(utc_stamp(t), "20000229-123456");
        assert_eq!(
            demo_path(Path::new("saves/demos"), "gentle", Mode::Fire, t),
            PathBuf::from("saves/demos/gentle-fire-20000229-123456.demo")
        );
    }
}
