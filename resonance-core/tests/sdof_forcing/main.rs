//! Single-DoF forced responses, frequency response and transmissibility: one test binary,
//! a module per concern.

mod errors;
mod regimes;
mod steady_state;
mod textbook;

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
