//! The period of an oscillating signal from its downward zero crossings.

use super::signal;
use crate::error::{Error, Result};

/// The samples `i` where the signal goes down through zero between `i` and `i + 1`:
/// `sign(x[i + 1]) < sign(x[i])` (+ to -, + to 0, 0 to -), as the original marks them.
fn downward(signal: &[f64]) -> impl Iterator<Item = usize> + '_ {
    let sign = |x: f64| (x > 0.0) as i8 - (x < 0.0) as i8;
    (0..signal.len().saturating_sub(1)).filter(move |&i| sign(signal[i + 1]) < sign(signal[i]))
}

fn too_few(what: &'static str, found: usize) -> Error {
    Error::TooFewFeatures {
        what,
        feature: "downward zero crossings",
        found,
        needed: 2,
        hint: "record at least one full period, and subtract the mean first if the signal does not swing through zero",
    }
}

/// The original's period estimate: the mean time between downward zero crossings, each
/// taken at the sample just before it, in seconds.
///
/// Its resolution is one sample: with `n` crossings in the record and sample interval
/// `dt`, the error is below `dt / (n - 1)` (first order in `dt`).
/// [`estimate_period_interpolated`] is second order.
///
/// When it fails: it counts every sign change, so it needs a clean signal about zero.
/// Noise near the crossings adds crossings (a record with 2 % noise can give half the
/// period or less, with no warning), an offset removes crossings or makes them uneven,
/// and fewer than two crossings is an error (the original returned NaN). It is kept as
/// the original's; for measured records use
/// [`Record::period_from_crossings`](crate::measured::Record::period_from_crossings)
/// (with hysteresis) or
/// [`Record::period_from_spectrum`](crate::measured::Record::period_from_spectrum),
/// which report their uncertainty.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::estimate_period;
/// let t: Vec<f64> = (0..501).map(|i| i as f64 / 100.0).collect();
/// let x: Vec<f64> = t.iter().map(|t| (2.0 * std::f64::consts::PI * t / 0.7).cos()).collect();
/// assert!((estimate_period(&t, &x)? - 0.7).abs() < 1e-12);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn estimate_period(time: &[f64], signal: &[f64]) -> Result<f64> {
    signal::check(time, signal)?;
    let marked: Vec<f64> = downward(signal).map(|i| time[i]).collect();
    if marked.len() < 2 {
        return Err(too_few("estimate_period", marked.len()));
    }
    let gaps = marked.windows(2).map(|w| w[1] - w[0]);
    Ok(gaps.sum::<f64>() / (marked.len() - 1) as f64)
}

/// The mean time between downward zero crossings, each located by linear interpolation
/// between the two samples around it, in seconds.
///
/// The error is second order in the sample interval `dt`: a crossing is off by at most
/// about `|x''/x'| dt² / 8` (at a zero of a damped oscillation `x''/x' = -2 ζ ωn`; 0 for
/// an undamped one, which makes it third order), so the period by that over `n - 1`.
///
/// It is meant for simulated (noise-free) signals: a record whose crossings are not one
/// period apart (spacings differing from their median by more than 10 %, as noise or an
/// offset make them) is refused; use
/// [`Record::period_from_crossings`](crate::measured::Record::period_from_crossings).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::estimate_period_interpolated;
/// let t: Vec<f64> = (0..501).map(|i| i as f64 / 100.0).collect();
/// let x: Vec<f64> = t.iter().map(|t| (-0.5 * t).exp() * (7.0 * t).sin()).collect();
/// let period = 2.0 * std::f64::consts::PI / 7.0;
/// // |x''/x'| = 1 1/s at the crossings, dt = 0.01 s, 5 crossings: within 1e-4 / 32.
/// assert!((estimate_period_interpolated(&t, &x)? - period).abs() < 3.2e-6);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn estimate_period_interpolated(time: &[f64], signal: &[f64]) -> Result<f64> {
    let crossings = interpolated_crossings(time, signal)?;
    super::peaks::irregular(
        "estimate_period_interpolated",
        "downward zero crossings",
        crossings.iter().copied(),
    )?;
    let n = crossings.len();
    Ok((crossings[n - 1] - crossings[0]) / (n - 1) as f64)
}

/// The interpolated downward crossings, at least two.
fn interpolated_crossings(time: &[f64], signal: &[f64]) -> Result<Vec<f64>> {
    signal::check(time, signal)?;
    let crossings: Vec<f64> = downward(signal)
        .map(|i| {
            let (x0, x1) = (signal[i], signal[i + 1]);
            if x0 == 0.0 {
                time[i]
            } else {
                time[i] + x0 / (x0 - x1) * (time[i + 1] - time[i])
            }
        })
        .collect();
    let n = crossings.len();
    if n < 2 {
        return Err(too_few("estimate_period_interpolated", n));
    }
    Ok(crossings)
}

/// The mean spacing of the interpolated downward crossings, irregular or not, for first
/// guesses elsewhere in this module.
pub(crate) fn crossing_period(time: &[f64], signal: &[f64]) -> Option<f64> {
    let c = interpolated_crossings(time, signal).ok()?;
    Some((c[c.len() - 1] - c[0]) / (c.len() - 1) as f64)
}
