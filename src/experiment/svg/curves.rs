//! `curves.svg`: mean reward per episode against episodes, one line per state space with
//! ± one standard error bars at every window, as the paper's Figure 3.

use std::fmt::Write;

use super::{FONT, colour, escape, tick_label, ticks};
use crate::experiment::Space;
use crate::experiment::summary::SpaceSummary;

const WIDTH: f64 = 900.0;
const HEIGHT: f64 = 560.0;
const LEFT: f64 = 90.0;
const RIGHT: f64 = WIDTH - 150.0;
const TOP: f64 = 50.0;
const BOTTOM: f64 = HEIGHT - 60.0;

/// Index of the reward in `summary::METRICS`.
const REWARD: usize = 0;

/// One line of a curves figure: a space's curve, how it is named and drawn.
pub struct Line<'a> {
    pub label: String,
    pub colour: &'static str,
    pub summary: &'a SpaceSummary,
}

/// The figure for the curves of `spaces`, trials of `episodes` episodes each.
pub fn curves_svg(spaces: &[SpaceSummary], episodes: u32) -> String {
    let lines: Vec<Line> = spaces
        .iter()
        .map(|s| Line {
            label: name(s.space),
            colour: colour(s.space),
            summary: s,
        })
        .collect();
    lines_svg(&lines, episodes)
}

/// The figure for any curves, e.g. one space from each of several runs; a full state's
/// line is drawn wider, as the reference.
pub fn lines_svg(lines: &[Line], episodes: u32) -> String {
    // Lines of a run under way may have different numbers of trials.
    let counts: Vec<usize> = lines
        .iter()
        .flat_map(|l| l.summary.windows.first())
        .map(|w| w.trials)
        .collect();
    let (fewest, most) = (
        counts.iter().copied().min().unwrap_or(0),
        counts.iter().copied().max().unwrap_or(0),
    );
    let trials = if fewest == most {
        most.to_string()
    } else {
        format!("{fewest}–{most}")
    };
    // Each window is drawn at its middle, in episodes played.
    let points = |s: &SpaceSummary| -> Vec<(f64, f64, f64)> {
        s.windows
            .iter()
            .map(|w| {
                let x = f64::from(w.first + w.last + 1) / 2.0;
                (x, w.mean[REWARD], w.stderr[REWARD])
            })
            .filter(|(_, m, e)| m.is_finite() && e.is_finite())
            .collect()
    };
    let all: Vec<(f64, f64, f64)> = lines.iter().flat_map(|l| points(l.summary)).collect();
    let lo = all
        .iter()
        .map(|(_, m, e)| m - e)
        .fold(f64::INFINITY, f64::min);
    let hi = all
        .iter()
        .map(|(_, m, e)| m + e)
        .fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = match (lo.is_finite(), hi > lo) {
        (true, true) => (lo, hi),
        (true, false) => (lo - 1.0, lo + 1.0),
        (false, _) => (0.0, 1.0),
    };
    let (y_ticks, y_step) = ticks(lo, hi, 6);
    let (y0, y1) = (y_ticks[0], *y_ticks.last().unwrap());
    let (x_ticks, x_step) = ticks(0.0, f64::from(episodes.max(1)), 5);
    let x1 = *x_ticks.last().unwrap();
    let sx = |x: f64| LEFT + (RIGHT - LEFT) * x / x1;
    let sy = |y: f64| BOTTOM - (BOTTOM - TOP) * (y - y0) / (y1 - y0);

    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" {FONT} font-size="13">"#
    );
    let _ = writeln!(
        out,
        r#"<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>
<text x="{:.1}" y="28" text-anchor="middle" font-size="16">Mean reward per episode over {trials} trials (bars: ± 1 standard error)</text>"#,
        (LEFT + RIGHT) / 2.0
    );
    // Grid and axes.
    for &y in &y_ticks {
        let py = sy(y);
        let _ = writeln!(
            out,
            r##"<line x1="{LEFT}" y1="{py:.1}" x2="{RIGHT}" y2="{py:.1}" stroke="#e6e6e6"/>
<text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"##,
            LEFT - 8.0,
            py + 4.0,
            tick_label(y, y_step)
        );
    }
    for &x in &x_ticks {
        let px = sx(x);
        let _ = writeln!(
            out,
            r##"<line x1="{px:.1}" y1="{BOTTOM}" x2="{px:.1}" y2="{:.1}" stroke="#444"/>
<text x="{px:.1}" y="{:.1}" text-anchor="middle">{}</text>"##,
            BOTTOM + 5.0,
            BOTTOM + 20.0,
            tick_label(x, x_step)
        );
    }
    let _ = writeln!(
        out,
        r##"<path d="M{LEFT} {TOP}V{BOTTOM}H{RIGHT}" fill="none" stroke="#444"/>
<text x="{:.1}" y="{:.1}" text-anchor="middle">Episodes</text>
<text transform="translate(22 {:.1}) rotate(-90)" text-anchor="middle">Mean reward per episode</text>"##,
        (LEFT + RIGHT) / 2.0,
        HEIGHT - 18.0,
        (TOP + BOTTOM) / 2.0
    );
    // One group per space: its error bars as one path, its line as one polyline.
    for l in lines {
        let (c, pts) = (l.colour, points(l.summary));
        let mut bars = String::new();
        let mut line = String::new();
        for &(x, m, e) in &pts {
            let (px, top, bottom) = (sx(x), sy(m + e), sy(m - e));
            let _ = write!(
                bars,
                "M{px:.1} {top:.1}V{bottom:.1}M{:.1} {top:.1}h4M{:.1} {bottom:.1}h4",
                px - 2.0,
                px - 2.0
            );
            let _ = write!(line, "{px:.1},{:.1} ", sy(m));
        }
        // The baselines, thicker: what the projections are read against.
        let width = if matches!(l.summary.space, Space::Pca(_)) {
            1.8
        } else {
            2.5
        };
        let _ = writeln!(
            out,
            r#"<g><title>{}</title>
<path d="{bars}" fill="none" stroke="{c}" stroke-opacity="0.55"/>
<polyline points="{}" fill="none" stroke="{c}" stroke-width="{width}"/>
</g>"#,
            escape(&l.label),
            line.trim_end()
        );
    }
    // The legend, in the lines' order.
    for (i, l) in lines.iter().enumerate() {
        let y = TOP + 10.0 + 22.0 * i as f64;
        let _ = writeln!(
            out,
            r#"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="{}" stroke-width="3"/>
<text x="{:.1}" y="{:.1}">{}</text>"#,
            RIGHT + 20.0,
            RIGHT + 45.0,
            l.colour,
            RIGHT + 52.0,
            y + 4.0,
            escape(&l.label)
        );
    }
    out.push_str("</svg>\n");
    out
}

/// A space as the legend names it.
fn name(space: Space) -> String {
    match space {
        Space::Full => "full state".into(),
        Space::Identity => "identity".into(),
        Space::Pca(k) => format!("k = {k}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::EpisodeRecord;
    use crate::experiment::summary::{summarize, trial_windows};
    use crate::learn::agent::EpisodeOutcome;

    fn curve(space: Space, reward: f64) -> SpaceSummary {
        let records: Vec<EpisodeRecord> = (0..30)
            .map(|e| EpisodeRecord {
                episode: e,
                outcome: EpisodeOutcome {
                    reward: reward + e as f64,
                    ..EpisodeOutcome::default()
                },
            })
            .collect();
        let t = trial_windows(&records, 10);
        summarize(space, &[t.clone(), t], 10, 30)
    }

    #[test]
    fn one_line_and_one_legend_entry_per_space() {
        let spaces = [curve(Space::Pca(1), -500.0), curve(Space::Full, 200.0)];
        let svg = curves_svg(&spaces, 30);
        assert!(svg.starts_with("<svg"));
        assert!(svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<polyline").count(), 2);
        assert!(svg.contains(">k = 1</text>") && svg.contains(">full state</text>"));
        assert!(!svg.contains("NaN") && !svg.contains("inf"));
    }

    #[test]
    fn a_flat_curve_and_no_curve_still_draw() {
        let flat = curves_svg(&[curve(Space::Pca(2), 0.0)], 1);
        assert!(!flat.contains("NaN"));
        let empty = curves_svg(&[], 0);
        assert!(empty.starts_with("<svg") && !empty.contains("NaN"));
    }
}
