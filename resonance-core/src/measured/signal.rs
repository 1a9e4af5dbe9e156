//! The checks every estimator makes on a sampled signal: one value per sample time,
//! finite values, increasing times.

use crate::error::{finite, Error, Result};

/// Checks `(time, signal)`: the same length, every value finite, times increasing.
pub(crate) fn check(time: &[f64], signal: &[f64]) -> Result<()> {
    if time.len() != signal.len() {
        return Err(Error::SignalLength {
            time: time.len(),
            signal: signal.len(),
        });
    }
    for (i, &t) in time.iter().enumerate() {
        finite(|| format!("sample time {i}"), t)?;
        if i > 0 && t <= time[i - 1] {
            return Err(Error::TimeNotIncreasing {
                where_: format!("sample time {i}"),
                time: t,
                previous: time[i - 1],
            });
        }
    }
    for (i, &x) in signal.iter().enumerate() {
        finite(|| format!("the signal at t = {} s", time[i]), x)?;
    }
    Ok(())
}

/// The constant sample interval of `time`, or an error naming the first uneven step:
/// steps may differ from their mean by 0.1 % (logger jitter), no more.
pub(crate) fn uniform_step(what: &'static str, time: &[f64]) -> Result<f64> {
    let n = time.len();
    let dt = (time[n - 1] - time[0]) / (n - 1) as f64;
    for i in 1..n {
        let step = time[i] - time[i - 1];
        if (step - dt).abs() > 1e-3 * dt {
            return Err(Error::UnevenSampling {
                what,
                index: i,
                step,
                expected: dt,
            });
        }
    }
    Ok(dt)
}

/// At least `needed` samples, or an error saying so.
pub(crate) fn at_least(what: &'static str, n: usize, needed: usize) -> Result<()> {
    if n < needed {
        return Err(Error::TooFewFeatures {
            what,
            feature: "samples",
            found: n,
            needed,
            hint: "give a longer record",
        });
    }
    Ok(())
}

/// Checks a frequency grid: finite, zero or positive, increasing.
pub(crate) fn increasing_frequencies(frequencies: &[f64]) -> Result<()> {
    for (i, &w) in frequencies.iter().enumerate() {
        let bad = |requirement| Error::BadFrequency {
            argument: format!("frequencies[{i}]"),
            value: w,
            unit: " rad/s",
            requirement,
        };
        if !(w.is_finite() && w >= 0.0) {
            return Err(bad("a finite frequency, zero or positive"));
        }
        if i > 0 && w <= frequencies[i - 1] {
            return Err(bad(
                "above the frequency before it (the grid must increase)",
            ));
        }
    }
    Ok(())
}
