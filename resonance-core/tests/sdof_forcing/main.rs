//! Single-DoF forced responses, frequency response and transmissibility (issue 3): one
//! test binary, a module per concern.

mod errors;
mod regimes;
mod steady_state;
mod textbook;

use resonance_core::prelude::*;

/// A mass-spring-damper with constants `m`, `c`, `k`, coordinate `x` and speed `v`.
pub fn msd(m: f64, c: f64, k: f64, x0: f64, v0: f64) -> SingleDoFLinearSystem {
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("m", m).unwrap();
    sys.add_constant("c", c).unwrap();
    sys.add_constant("k", k).unwrap();
    sys.add_coordinate_with_speed("x", x0, "v", v0).unwrap();
    sys.set_unit("x", "m").unwrap();
    sys.set_canonical_coefficients(by_name(["m", "c", "k"], |[m, c, k]| (m, c, k)))
        .unwrap();
    sys
}

/// An independent reference: classic fixed-step RK4 on `m x'' + c x' + k x = force(t)`
/// from (x0, v0) at `times[0]`, `substeps` steps between consecutive samples.
pub fn rk4(
    (m, c, k): (f64, f64, f64),
    (x0, v0): (f64, f64),
    force: impl Fn(f64) -> f64,
    times: &[f64],
    substeps: usize,
) -> (Vec<f64>, Vec<f64>) {
    let rate = |t: f64, x: f64, v: f64| (v, (force(t) - c * v - k * x) / m);
    let (mut x, mut v) = (x0, v0);
    let (mut xs, mut vs) = (vec![x0], vec![v0]);
    for pair in times.windows(2) {
        let h = (pair[1] - pair[0]) / substeps as f64;
        for s in 0..substeps {
            let t = pair[0] + s as f64 * h;
            let (k1x, k1v) = rate(t, x, v);
            let (k2x, k2v) = rate(t + h / 2.0, x + h / 2.0 * k1x, v + h / 2.0 * k1v);
            let (k3x, k3v) = rate(t + h / 2.0, x + h / 2.0 * k2x, v + h / 2.0 * k2v);
            let (k4x, k4v) = rate(t + h, x + h * k3x, v + h * k3v);
            x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        xs.push(x);
        vs.push(v);
    }
    (xs, vs)
}

/// The largest |a - b| over the largest |b| (or alone, when b is all zeros).
pub fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
    let error = a
        .iter()
        .zip(b)
        .fold(0.0_f64, |s, (x, y)| s.max((x - y).abs()));
    if scale == 0.0 {
        error
    } else {
        error / scale
    }
}

/// Least-squares `a cos(w t) + b sin(w t)` through the samples with `t >= start`, and the
/// largest residual.
pub fn fit_sinusoid(times: &[f64], values: &[f64], w: f64, start: f64) -> (f64, f64, f64) {
    let (mut cc, mut cs, mut ss, mut yc, mut ys) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let samples: Vec<(f64, f64)> = times
        .iter()
        .zip(values)
        .filter(|(t, _)| **t >= start)
        .map(|(&t, &y)| (t, y))
        .collect();
    for &(t, y) in &samples {
        let (s, c) = (w * t).sin_cos();
        cc += c * c;
        cs += c * s;
        ss += s * s;
        yc += y * c;
        ys += y * s;
    }
    let det = cc * ss - cs * cs;
    let a = (yc * ss - ys * cs) / det;
    let b = (ys * cc - yc * cs) / det;
    let residual = samples.iter().fold(0.0_f64, |r, &(t, y)| {
        let (s, c) = (w * t).sin_cos();
        r.max((y - a * c - b * s).abs())
    });
    (a, b, residual)
}
