//! `loadings.svg`: each feature's weight in each principal component, a features ×
//! components heatmap as the paper's Figure 2, with the share of variance each
//! component explains.

use std::fmt::Write;

use super::{FONT, escape};
use crate::learn::features::N_FEATURES;

/// A fitted PCA basis, as the figure needs it.
#[derive(Clone, Debug, PartialEq)]
pub struct Loadings {
    /// `components[c][f]`: the weight of feature `f` in component `c` (components by
    /// decreasing variance, each a unit vector).
    pub components: [[f64; N_FEATURES]; N_FEATURES],
    /// The share of the variance each component explains, in [0, 1].
    pub explained: [f64; N_FEATURES],
    /// The features' names, e.g. `learn::features::FEATURE_NAMES`.
    pub names: [&'static str; N_FEATURES],
}

const CELL_W: f64 = 64.0;
const CELL_H: f64 = 36.0;
const LEFT: f64 = 130.0;
const TOP: f64 = 86.0;

/// The heatmap: red for positive weights, blue for negative, white for zero.
pub fn loadings_svg(l: &Loadings) -> String {
    let n = N_FEATURES as f64;
    let bar_x = LEFT + n * CELL_W + 30.0;
    let (width, height) = (bar_x + 80.0, TOP + n * CELL_H + 30.0);
    let mut out = String::new();
    let _ = writeln!(
        out,
        r##"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" {FONT} font-size="13">
<rect width="{width}" height="{height}" fill="white"/>
<text x="{:.1}" y="26" text-anchor="middle" font-size="16">Weight of each feature in each principal component</text>
<defs><linearGradient id="scale" x1="0" y1="0" x2="0" y2="1"><stop offset="0" stop-color="{}"/><stop offset="0.5" stop-color="#ffffff"/><stop offset="1" stop-color="{}"/></linearGradient></defs>"##,
        LEFT + n * CELL_W / 2.0,
        fill(1.0),
        fill(-1.0)
    );
    for (c, explained) in l.explained.iter().enumerate() {
        let x = LEFT + (c as f64 + 0.5) * CELL_W;
        let _ = writeln!(
            out,
            r##"<text x="{x:.1}" y="{:.1}" text-anchor="middle">PC{}</text>
<text x="{x:.1}" y="{:.1}" text-anchor="middle" font-size="11" fill="#555">{:.1}%</text>"##,
            TOP - 28.0,
            c + 1,
            TOP - 12.0,
            finite(100.0 * explained)
        );
    }
    for (f, name) in l.names.iter().enumerate() {
        let y = TOP + f as f64 * CELL_H;
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
            LEFT - 8.0,
            y + CELL_H / 2.0 + 4.0,
            escape(name)
        );
        for (c, component) in l.components.iter().enumerate() {
            let w = finite(component[f]);
            let x = LEFT + c as f64 * CELL_W;
            let ink = if w.abs() > 0.6 { "white" } else { "#222" };
            let _ = writeln!(
                out,
                r#"<rect x="{x:.1}" y="{y:.1}" width="{CELL_W}" height="{CELL_H}" fill="{}" stroke="white"/>
<text x="{:.1}" y="{:.1}" text-anchor="middle" fill="{ink}">{}</text>"#,
                fill(w),
                x + CELL_W / 2.0,
                y + CELL_H / 2.0 + 4.0,
                signed(w)
            );
        }
    }
    let bar_h = n * CELL_H;
    let _ = writeln!(
        out,
        r##"<rect x="{bar_x:.1}" y="{TOP:.1}" width="16" height="{bar_h:.1}" fill="url(#scale)" stroke="#999"/>
<text x="{:.1}" y="{:.1}">+1</text>
<text x="{:.1}" y="{:.1}">0</text>
<text x="{:.1}" y="{:.1}">−1</text>
</svg>"##,
        bar_x + 22.0,
        TOP + 10.0,
        bar_x + 22.0,
        TOP + bar_h / 2.0 + 4.0,
        bar_x + 22.0,
        TOP + bar_h
    );
    out
}

/// A weight in [−1, 1] as a colour between blue (−1), white (0) and red (+1).
fn fill(w: f64) -> String {
    let t = w.clamp(-1.0, 1.0).abs();
    let (r, g, b) = if w >= 0.0 {
        (178.0, 24.0, 43.0)
    } else {
        (33.0, 102.0, 172.0)
    };
    let mix = |c: f64| (255.0 + (c - 255.0) * t).round() as u8;
    format!("#{:02x}{:02x}{:02x}", mix(r), mix(g), mix(b))
}

/// Two decimals, and no "-0.00".
fn signed(w: f64) -> String {
    let s = format!("{w:.2}");
    if s == "-0.00" { "0.00".into() } else { s }
}

/// Keep NaN out of the figure: it would be drawn as zero weight.
fn finite(x: f64) -> f64 {
    if x.is_finite() { x } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::features::FEATURE_NAMES;

    #[test]
    fn a_cell_per_feature_and_component() {
        let mut components = [[0.0; N_FEATURES]; N_FEATURES];
        for (c, row) in components.iter_mut().enumerate() {
            row[c] = if c % 2 == 0 { 1.0 } else { -1.0 };
        }
        let l = Loadings {
            components,
            explained: [1.0 / 9.0; N_FEATURES],
            names: FEATURE_NAMES,
        };
        let svg = loadings_svg(&l);
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(
            svg.matches(r#"width="64" height="36""#).count(),
            N_FEATURES * N_FEATURES
        );
        for name in FEATURE_NAMES {
            assert!(svg.contains(&format!(">{name}</text>")));
        }
        assert!(svg.contains(">PC9</text>") && svg.contains(">11.1%</text>"));
        assert!(!svg.contains("NaN"));
        assert_eq!(fill(0.0), "#ffffff");
        assert_eq!(fill(1.0), "#b2182b");
        assert_eq!(fill(-1.0), "#2166ac");
    }
}
