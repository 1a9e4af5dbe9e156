//! Peaks of an oscillation about zero, and the logarithmic decrement of a decay.

use std::f64::consts::PI;

use super::signal;
use crate::error::{Error, Result};

/// One peak of a signal: the vertex of the parabola through the largest sample of a
/// positive half-cycle and its two neighbours.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// The time of the peak, in seconds.
    pub time: f64,
    /// The signal's value there.
    pub value: f64,
    /// The index of the largest sample.
    pub index: usize,
}

/// The peaks of a signal oscillating about zero: one per positive half-cycle (a run of
/// positive samples), at its largest sample if that is a local maximum inside the
/// record, refined by a parabola through it and its neighbours.
///
/// Only one peak is taken between two zero crossings, so noise adds no peaks only while
/// it cannot make the signal cross zero: noise well below the signal near its crossings,
/// which a decay loses as it dies out. Noise of standard deviation `s` makes spurious
/// crossings (and so spurious small peaks) wherever the signal stays within a few `s` of
/// zero for more than a sample: a record with noise of 2 % of the amplitude that decays
/// below 10 % has dozens. For measured records use
/// [`Record::peaks`](crate::measured::Record::peaks) (prominence, spacing and a
/// hysteresis of five noise levels), to which noise cannot add.
///
/// The refined value is off by about `|x'''| dt³ / 27` for a sample interval `dt`
/// (third order; fourth for a peak symmetric in time). Subtract an offset first: a
/// signal that does not swing through zero has at most one peak.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::find_peaks;
/// let t: Vec<f64> = (0..400).map(|i| i as f64 / 100.0).collect();
/// let x: Vec<f64> = t.iter().map(|t| (2.0 * std::f64::consts::PI * t).sin()).collect();
/// let peaks = find_peaks(&t, &x)?;
/// assert_eq!(peaks.len(), 4);
/// assert!((peaks[1].time - 1.25).abs() < 1e-9 && (peaks[1].value - 1.0).abs() < 1e-9);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn find_peaks(time: &[f64], signal: &[f64]) -> Result<Vec<Peak>> {
    signal::check(time, signal)?;
    let n = signal.len();
    let mut peaks = Vec::new();
    let mut i = 0;
    while i < n {
        if signal[i] <= 0.0 {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && signal[i] > 0.0 {
            i += 1;
        }
        let best = (start..i)
            .reduce(|b, j| if signal[j] > signal[b] { j } else { b })
            .unwrap_or(start);
        if best > 0 && best + 1 < n && signal[best] > signal[best - 1] {
            peaks.push(vertex(time, signal, best));
        }
    }
    Ok(peaks)
}

/// The vertex of the parabola through samples `i - 1`, `i` and `i + 1`.
fn vertex(time: &[f64], x: &[f64], i: usize) -> Peak {
    let (t0, t1, t2) = (time[i - 1] - time[i], 0.0, time[i + 1] - time[i]);
    let (y0, y1, y2) = (x[i - 1], x[i], x[i + 1]);
    // Newton's divided differences: p(t) = y0 + d01 (t - t0) + d2 (t - t0)(t - t1).
    let d01 = (y1 - y0) / (t1 - t0);
    let d12 = (y2 - y1) / (t2 - t1);
    let d2 = (d12 - d01) / (t2 - t0);
    if d2 >= 0.0 {
        return Peak {
            time: time[i],
            value: y1,
            index: i,
        };
    }
    // p'(t) = d01 + d2 (2 t - t0 - t1) = 0.
    let s = ((t0 + t1) / 2.0 - d01 / (2.0 * d2)).clamp(t0, t2);
    let value = y0 + d01 * (s - t0) + d2 * (s - t0) * (s - t1);
    Peak {
        time: time[i] + s,
        value,
        index: i,
    }
}

/// The logarithmic decrement of a free decay about zero and what follows from it.
#[derive(Clone, Debug, PartialEq)]
pub struct LogDecrement {
    /// δ = ln(x_k / x_(k+1)), the least-squares slope of the peaks' logarithms against
    /// their number (equal to `ln(x_0 / x_n) / n` for an exact decay).
    pub decrement: f64,
    /// ζ = δ / sqrt(4 π² + δ²).
    pub damping_ratio: f64,
    /// The damped period, the mean time between peaks, in seconds.
    pub damped_period: f64,
    /// The peaks used.
    pub peaks: Vec<Peak>,
}

impl LogDecrement {
    /// The damped natural frequency `2 π / Td` in rad/s.
    pub fn damped_natural_frequency(&self) -> f64 {
        2.0 * PI / self.damped_period
    }

    /// The undamped natural frequency `ωd / sqrt(1 - ζ²)` in rad/s.
    pub fn natural_frequency(&self) -> f64 {
        self.damped_natural_frequency() / (1.0 - self.damping_ratio.powi(2)).sqrt()
    }

    /// The undamped natural frequency in Hz.
    pub fn natural_frequency_hz(&self) -> f64 {
        self.natural_frequency() / (2.0 * PI)
    }
}

/// The logarithmic decrement of a viscously damped free decay about zero, from its
/// [peaks](find_peaks): the decrement, damping ratio and damped period.
///
/// For an exact decay `A e^(-ζ ωn t) cos(ωd t - φ)` the peaks are one damped period apart
/// and each is `e^(ζ ωn Td)` times the next, so the only error is the peaks'
/// (third order in the sample interval).
///
/// It is meant for simulated (noise-free) decays. On a noisy record the spurious peaks
/// of [`find_peaks`] would give a wrong decrement and period, so a record whose peaks are
/// not one period apart (spacings differing from their median by more than 10 %) is
/// refused; use [`Record::log_decrement`](crate::measured::Record::log_decrement),
/// which reports its uncertainty.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::logarithmic_decrement;
/// use resonance::prelude::*;
/// let mut sys = resonance::systems::mass_spring_damper(); // 1 kg, 100 N/m
/// sys.set_constant("damping", 1.0)?; // zeta = 0.05
/// sys.set_coordinate("position", 0.1)?;
/// let t = sys.free_response(Sampling::until(5.0).at_rate(1000.0))?;
/// let decay = logarithmic_decrement(t.time(), t.column("position")?)?;
/// assert!((decay.damping_ratio - 0.05).abs() < 1e-6);
/// assert!((decay.natural_frequency() - 10.0).abs() < 1e-5);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn logarithmic_decrement(time: &[f64], signal: &[f64]) -> Result<LogDecrement> {
    let decay = decrement_of_peaks(time, signal)?;
    irregular(
        "the logarithmic decrement",
        "peaks",
        decay.peaks.iter().map(|p| p.time),
    )?;
    Ok(decay)
}

/// [`logarithmic_decrement`] without the check that the peaks are one period apart, for
/// the fit's first guess.
pub(crate) fn decrement_of_peaks(time: &[f64], signal: &[f64]) -> Result<LogDecrement> {
    let peaks = find_peaks(time, signal)?;
    let n = peaks.len();
    if n < 2 {
        return Err(Error::TooFewFeatures {
            what: "the logarithmic decrement",
            feature: "peaks",
            found: n,
            needed: 2,
            hint: "record at least two cycles of the decay, and subtract its offset first so that it swings through zero",
        });
    }
    // Least squares of ln(x_k) = ln(x_0) - δ k.
    let mean_k = (n - 1) as f64 / 2.0;
    let logs: Vec<f64> = peaks.iter().map(|p| p.value.ln()).collect();
    let mean_log = logs.iter().sum::<f64>() / n as f64;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (k, l) in logs.iter().enumerate() {
        let dk = k as f64 - mean_k;
        sxy += dk * (l - mean_log);
        sxx += dk * dk;
    }
    let decrement = -sxy / sxx;
    Ok(LogDecrement {
        decrement,
        damping_ratio: decrement / (4.0 * PI * PI + decrement * decrement).sqrt(),
        damped_period: (peaks[n - 1].time - peaks[0].time) / (n - 1) as f64,
        peaks,
    })
}

/// An error when the spacings of `times` differ from their median by more than 10 %:
/// some of the features are noise, not the oscillation.
pub(crate) fn irregular(
    what: &'static str,
    feature: &'static str,
    times: impl Iterator<Item = f64>,
) -> Result<()> {
    let times: Vec<f64> = times.collect();
    let mut gaps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    if gaps.len() < 2 {
        return Ok(());
    }
    gaps.sort_by(f64::total_cmp);
    let median = gaps[gaps.len() / 2];
    let (smallest, largest) = (gaps[0], gaps[gaps.len() - 1]);
    if smallest < 0.9 * median || largest > 1.1 * median {
        return Err(Error::IrregularFeatures {
            what,
            feature,
            found: times.len(),
            smallest,
            largest,
        });
    }
    Ok(())
}
