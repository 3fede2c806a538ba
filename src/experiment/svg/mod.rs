//! The figures, written by hand as SVG: the learning curves (the paper's Figure 3) and
//! the features × components loadings (Figure 2). Coordinates print with one decimal, so
//! the same numbers always give the same bytes.

pub mod curves;
pub mod loadings;

use crate::experiment::Space;

/// Tableau 10, one colour per k; the baselines in greys: the full state in near-black,
/// identity in Tableau's grey.
const PALETTE: [&str; 9] = [
    "#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7",
    "#9c755f",
];

/// The colour of the `i`-th PCA line of a figure of chosen lines; a baseline keeps its
/// reference colour.
pub fn chosen_colour(space: Space, i: usize) -> &'static str {
    match space {
        Space::Pca(_) => PALETTE[i % PALETTE.len()],
        baseline => colour(baseline),
    }
}

/// A space's colour, the same in every figure whatever the list of spaces.
fn colour(space: Space) -> &'static str {
    match space {
        Space::Pca(k) => PALETTE[(k - 1) % PALETTE.len()],
        Space::Identity => "#7f7f7f",
        Space::Full => "#222222",
    }
}

const FONT: &str = r#"font-family="Helvetica, Arial, sans-serif""#;

/// Text safe inside an SVG element or attribute.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Round tick positions covering `lo..=hi`: about `target` of them, 1, 2 or 5 × 10ⁿ apart.
/// Returns the ticks and their spacing; the first and last tick enclose the range.
fn ticks(lo: f64, hi: f64, target: usize) -> (Vec<f64>, f64) {
    let raw = (hi - lo) / target.max(1) as f64;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * magnitude);
    let first = (lo / step).floor() as i64;
    let last = (hi / step).ceil() as i64;
    ((first..=last).map(|i| i as f64 * step).collect(), step)
}

/// A tick label with as many decimals as the spacing needs.
fn tick_label(value: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let s = format!("{value:.decimals$}");
    // A value rounded to zero prints without its sign.
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_enclose_the_range() {
        let (t, step) = ticks(-537.0, 112.0, 6);
        assert_eq!(step, 200.0);
        assert_eq!(t, [-600.0, -400.0, -200.0, 0.0, 200.0]);
        let (t, step) = ticks(0.0, 5000.0, 5);
        assert_eq!((t.len(), step), (6, 1000.0));
        let (_, step) = ticks(0.12, 0.19, 4);
        assert_eq!(tick_label(0.15, step), "0.15");
        assert_eq!(tick_label(-0.0001, 0.05), "0.00");
        assert_eq!(tick_label(-400.0, 200.0), "-400");
    }
}
