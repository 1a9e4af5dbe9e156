//! Independent reference methods shared by the integration tests.
#![allow(dead_code)]

use nalgebra::{DMatrix, DVector};

/// Classical fixed-step RK4 on x' = A x, returning the state at every multiple of
/// `sample_step`, taking `substeps` steps per sample.
pub fn rk4_linear(
    a: &DMatrix<f64>,
    x0: &DVector<f64>,
    sample_step: f64,
    samples: usize,
    substeps: usize,
) -> Vec<DVector<f64>> {
    let h = sample_step / substeps as f64;
    let mut x = x0.clone();
    let mut out = vec![x.clone()];
    for _ in 1..samples {
        for _ in 0..substeps {
            let k1 = a * &x;
            let k2 = a * (&x + &k1 * (h / 2.0));
            let k3 = a * (&x + &k2 * (h / 2.0));
            let k4 = a * (&x + &k3 * h);
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        }
        out.push(x.clone());
    }
    out
}

/// Largest absolute difference between two sequences.
pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Largest absolute value.
pub fn max_abs(a: &[f64]) -> f64 {
    a.iter().map(|x| x.abs()).fold(0.0, f64::max)
}
