//! PCA against numpy (tests/fixtures/make_pca_fixture.py made the fixtures), and the
//! basis's invariants and file.

use mario_pca::learn::features::Features;
use mario_pca::learn::pca::{Pca, PcaError, Scaling};
use serde_json::Value;

fn input() -> Vec<[f64; 9]> {
    include_str!("fixtures/pca_input.csv")
        .lines()
        .map(|line| {
            let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
            v.try_into().unwrap()
        })
        .collect()
}

fn expected() -> Value {
    serde_json::from_str(include_str!("fixtures/pca_expected.json")).unwrap()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Equal to 1e-9 of the larger of the value and the largest value it is listed with
/// (a zero eigenvalue is compared with the largest one).
fn assert_close(what: &str, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len(), "{what}");
    let size = want.iter().fold(0f64, |m, x| m.max(x.abs()));
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= 1e-9 * w.abs().max(size),
            "{what}[{i}]: {g} vs numpy {w}"
        );
    }
}

#[test]
fn the_basis_matches_numpy_for_every_scaling() {
    let x = input();
    let all = expected();
    assert_eq!(x.len(), all["rows"].as_u64().unwrap() as usize);
    let rows: Vec<usize> = numbers(&all["projected_rows"])
        .iter()
        .map(|&r| r as usize)
        .collect();
    for scaling in Scaling::ALL {
        let want = &all[scaling.name()];
        let pca = Pca::fit(&x, scaling).unwrap();
        let name = |what: &str| format!("{} {what}", scaling.name());
        assert_eq!(pca.samples, 500);
        assert_close(&name("mean"), &pca.mean, &numbers(&want["mean"]));
        assert_close(&name("scale"), &pca.scale, &numbers(&want["scale"]));
        assert_close(
            &name("variances"),
            &pca.variances,
            &numbers(&want["variances"]),
        );
        assert_close(
            &name("explained"),
            &pca.explained_ratio(),
            &numbers(&want["explained_ratio"]),
        );
        for (i, c) in want["components"].as_array().unwrap().iter().enumerate() {
            assert_close(
                &name(&format!("component {i}")),
                &pca.components[i],
                &numbers(c),
            );
        }
        // The projection training runs (`Pca::linear`, which the encoder folds with
        // the bins), checked against numpy's.
        let full = pca.linear(9);
        let first3 = pca.linear(3);
        for (&r, p) in rows.iter().zip(want["projections"].as_array().unwrap()) {
            let p = numbers(p);
            let mut out = [0.0; 9];
            full.apply_row(&x[r], &mut out);
            assert_close(&name(&format!("row {r} projected")), &out, &p);
            let mut three = [0.0; 3];
            first3.apply_row(&x[r], &mut three);
            assert_eq!(three, out[..3]);
        }
    }
}

#[test]
fn a_constant_feature_centres_to_zero_and_carries_no_variance() {
    let x = input();
    for scaling in Scaling::ALL {
        let pca = Pca::fit(&x, scaling).unwrap();
        assert_eq!((pca.mean[3], pca.scale[3]), (7.0, 1.0));
        // Its own component (the last) reads 0 for every sample.
        let mut y = [f64::NAN; 9];
        pca.linear(9).apply_row(&x[17], &mut y);
        assert_eq!(y[8], 0.0);
        assert_eq!(pca.variances[8], 0.0, "{scaling:?}");
        assert_eq!(
            pca.components[8],
            std::array::from_fn(|j| (j == 3) as u8 as f64)
        );
        assert!(pca.components[..8].iter().all(|c| c[3] == 0.0));
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        assert!(finite(&pca.variances) && finite(&pca.explained_ratio()));
        assert!(pca.components.iter().all(|c| finite(c)));
    }
    // All constant: nothing to explain.
    let pca = Pca::fit(&[[4.0; 9]; 10], Scaling::Standard).unwrap();
    assert_eq!(pca.variances, [0.0; 9]);
    assert_eq!(pca.explained_ratio(), [0.0; 9]);
    assert!(pca.components.iter().flatten().all(|x| x.is_finite()));
}

#[test]
fn components_are_sorted_orthonormal_and_signed_by_their_largest_loading() {
    let x = input();
    for scaling in Scaling::ALL {
        let pca = Pca::fit(&x, scaling).unwrap();
        assert!(pca.variances.windows(2).all(|w| w[0] >= w[1]));
        for (i, a) in pca.components.iter().enumerate() {
            let top = a
                .iter()
                .copied()
                .reduce(|m, v| if v.abs() > m.abs() { v } else { m })
                .unwrap();
            assert!(top > 0.0, "component {i}: {a:?}");
            for (j, b) in pca.components.iter().enumerate() {
                let d: f64 = a.iter().zip(b).map(|(p, q)| p * q).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((d - want).abs() < 1e-12, "{i}·{j} = {d}");
            }
        }
        let sum: f64 = pca.explained_ratio().iter().sum();
        assert!((sum - 1.0).abs() < 1e-12);
    }
}

#[test]
fn ranges_and_feature_projection_agree_with_the_projection() {
    let x = input();
    let pca = Pca::fit(&x, Scaling::Range).unwrap();
    let ranges = pca.ranges(&x, 4);
    assert_eq!(ranges.len(), 4);
    let linear = pca.linear(4);
    for (c, &(lo, hi)) in ranges.iter().enumerate() {
        let coord = |row: &[f64; 9]| {
            let mut out = [0.0; 4];
            linear.apply_row(row, &mut out);
            out[c]
        };
        let want_lo = x.iter().map(coord).fold(f64::INFINITY, f64::min);
        let want_hi = x.iter().map(coord).fold(f64::NEG_INFINITY, f64::max);
        assert_eq!((lo, hi), (want_lo, want_hi));
        assert!(lo < hi);
    }
    let f = Features([1, 0, 1, 4, 128, 3, 8, 12, 21]);
    let p = pca.linear(2);
    assert_eq!(p.k(), 2);
    let mut out = [f64::NAN; 9];
    p.apply(&f, &mut out);
    let mut want = [0.0; 4];
    linear.apply_row(&f.as_f64(), &mut want);
    assert_eq!(out[..2], want[..2]);
    assert!(out[2].is_nan(), "only k coordinates are written");
}

#[test]
fn bad_inputs_are_refused() {
    assert_eq!(
        Pca::fit(&[[1.0; 9]], Scaling::None),
        Err(PcaError::TooFewSamples(1))
    );
    let mut x = input();
    x[3][5] = f64::NAN;
    assert_eq!(Pca::fit(&x, Scaling::Standard), Err(PcaError::NotFinite(3)));
}

#[test]
fn a_basis_saves_and_loads_back_and_a_damaged_file_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("basis.pca");
    let mut pca = Pca::fit(&input(), Scaling::Standard).unwrap();
    pca.source = "fixture".into();
    pca.save(&path).unwrap();
    assert_eq!(Pca::load(&path).unwrap(), pca);

    let bytes = std::fs::read(&path).unwrap();
    std::fs::write(&path, &bytes[..bytes.len() - 7]).unwrap();
    let e = Pca::load(&path).unwrap_err().to_string();
    assert!(e.contains("truncated") && e.contains("basis.pca"), "{e}");
    std::fs::write(&path, "x,y\n1,2\n").unwrap();
    let e = Pca::load(&path).unwrap_err().to_string();
    assert!(e.contains("not a PCA basis file"), "{e}");
}
