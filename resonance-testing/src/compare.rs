//! Error measures between a computed sequence and its reference.

/// The largest absolute difference between two sequences of the same length.
pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The largest absolute value (0 for an empty sequence).
pub fn max_abs(a: &[f64]) -> f64 {
    a.iter().map(|x| x.abs()).fold(0.0, f64::max)
}

/// The largest |a - b| over the largest |b|, or alone when `b` is all zeros, so that a
/// zero reference still asks for a zero result.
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
