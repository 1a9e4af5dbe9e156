//! A measured record made ready for the robust estimators: evenly sampled (resampled on
//! request), its constant offset (or linear drift) estimated and removed, its noise level
//! estimated, and warnings for what the estimators cannot see past (clipping, drift).

use std::f64::consts::PI;
use std::fmt;

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

use super::signal;
use crate::error::{num, Error, Result};

/// What is removed from a record before estimating.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Detrend {
    /// Nothing: the record oscillates about zero already.
    None,
    /// A constant offset, the mean over the record's whole cycles (the default).
    #[default]
    Offset,
    /// A straight line, fitted to the means of the record's whole cycles (a sensor that
    /// drifts).
    Linear,
}

/// How a record is prepared: what is removed, and whether uneven sampling is resampled.
///
/// The default removes the offset and refuses uneven sampling.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Preparation {
    /// What to remove.
    pub detrend: Detrend,
    /// Resample unevenly spaced samples onto an even grid (linear interpolation, the same
    /// number of samples over the same span) instead of refusing them.
    pub resample: bool,
}

/// Something a record's estimates should be read with: the number is given, but with a
/// reason to doubt it.
#[derive(Clone, Debug, PartialEq)]
pub enum Warning {
    /// The record drifts: the means of its cycles change along it by more than the noise
    /// explains, and only the offset was removed.
    Drift {
        /// The drift over the record, in the signal's unit.
        change: f64,
        /// That drift as a fraction of the oscillation's largest amplitude.
        fraction: f64,
    },
    /// Several samples in a row sit at the record's largest or smallest value: the sensor
    /// or logger clipped the signal there.
    Clipped {
        /// The clipped value, in the signal's unit.
        value: f64,
        /// How many samples sit at it.
        samples: usize,
    },
    /// The record holds less than one whole cycle, so the offset is the plain mean.
    NoWholeCycle,
    /// Too few samples per cycle to tell the noise from the signal: the noise level is an
    /// upper bound, and so are the uncertainties that follow from it.
    NoiseUnresolved,
    /// The spectrum's peak is no wider than the record's length makes any peak, so it does
    /// not measure the damping; the natural frequency is taken as the damped one.
    DampingUnresolved {
        /// The smallest fraction the oscillation can decay to over the record for a peak
        /// this wide (the spectrum needs 0.05 or less).
        decays_to: f64,
    },
    /// The peak heights scatter about their exponential decay more than the noise
    /// explains (a nonlinear damping, a beat, a disturbance): the uncertainty is widened
    /// by the scatter.
    NotExponential {
        /// The ratio of the scatter to what the noise explains.
        ratio: f64,
    },
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Warning::Drift { change, fraction } => write!(
                f,
                "the record drifts by {} over its length ({:.1} % of its largest amplitude); only the offset was removed, so remove a linear drift too",
                num(*change),
                100.0 * fraction
            ),
            Warning::Clipped { value, samples } => write!(
                f,
                "{samples} samples in a row sit at {}, so the record looks clipped there; peaks near it are too low",
                num(*value)
            ),
            Warning::NoWholeCycle => write!(
                f,
                "the record holds less than one whole cycle, so the offset removed is the plain mean of the record"
            ),
            Warning::NoiseUnresolved => write!(
                f,
                "the record has too few samples per cycle to tell its noise from its signal; the uncertainties are upper bounds"
            ),
            Warning::DampingUnresolved { decays_to } => write!(
                f,
                "the spectrum's peak is too narrow for a record this long to measure the damping: its width allows a decay to no less than {:.1} % over the record, and the spectrum needs one to 5 % or less; the natural frequency given is the damped one",
                100.0 * decays_to
            ),
            Warning::NotExponential { ratio } => write!(
                f,
                "the peaks scatter about an exponential decay {ratio:.1} times more than the noise explains (nonlinear damping, a beat or a disturbance); the uncertainty is widened to match"
            ),
        }
    }
}

/// A record ready for the robust estimators: evenly sampled, less its offset (or drift),
/// with its noise level and warnings.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::{Noise, Preparation, Record};
/// let t: Vec<f64> = (0..400).map(|i| 1.5 + i as f64 / 40.0).collect(); // starts at 1.5 s
/// let mut x: Vec<f64> = t.iter().map(|t| 0.3 + (-0.1 * t).exp() * (6.0 * t).sin()).collect();
/// Noise::seeded(1).add_gaussian(&mut x, 0.01)?;
/// let record = Record::prepare(&t, &x, &Preparation::default())?;
/// assert!((record.offset - 0.3).abs() < 3.0 * record.offset_sigma + 0.005);
/// assert!((record.noise - 0.01).abs() < 0.002); // from the spectrum above the oscillation
/// assert!(record.warnings.is_empty());
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub(crate) time: Vec<f64>,
    pub(crate) signal: Vec<f64>,
    pub(crate) step: f64,
    /// The constant removed (the line's value at the first sample for a linear drift),
    /// in the signal's unit.
    pub offset: f64,
    /// Its standard deviation from the noise alone.
    pub offset_sigma: f64,
    /// The slope removed with [`Detrend::Linear`], in the signal's unit per second (0
    /// otherwise).
    pub drift: f64,
    /// How the record was resampled, if it was (`"linear interpolation onto 501 evenly
    /// spaced times 0.02 s apart"`).
    pub resampled: Option<String>,
    /// The noise's standard deviation, in the signal's unit: from the spectrum above
    /// four times the oscillation's frequency (Hann window, the median bin power), where
    /// white noise is alone.
    pub noise: f64,
    /// The oscillation's frequency from the spectrum's largest bin, rad/s (a first guess
    /// for the estimators).
    pub(crate) coarse_frequency: f64,
    /// The spectrum's estimate, computed once the record is prepared.
    pub(crate) spectrum: Option<crate::measured::DecayEstimate>,
    /// The log decrement, computed once the record is prepared.
    pub(crate) decay: Option<crate::measured::DecayEstimate>,
    /// Warnings on the record.
    pub warnings: Vec<Warning>,
}

impl Record {
    /// Prepares `(time, signal)` as `preparation` says: at least 8 samples, evenly spaced
    /// (to 0.1 % of the step) unless resampling is asked for, then offset or drift removed.
    pub fn prepare(time: &[f64], signal: &[f64], preparation: &Preparation) -> Result<Record> {
        signal::check(time, signal)?;
        signal::at_least("a measured record", signal.len(), 8)?;
        let (time, signal, resampled) = match signal::uniform_step("a measured record", time) {
            Ok(_) => (time.to_vec(), signal.to_vec(), None),
            Err(e) if !preparation.resample => return Err(e),
            Err(_) => resample(time, signal),
        };
        let n = time.len();
        let step = (time[n - 1] - time[0]) / (n - 1) as f64;
        let mean = signal.iter().sum::<f64>() / n as f64;
        let centred: Vec<f64> = signal.iter().map(|x| x - mean).collect();
        let (noise, coarse_frequency, resolved) = noise_and_peak(&centred, step)?;
        let mut warnings = Vec::new();
        if !resolved {
            warnings.push(Warning::NoiseUnresolved);
        }
        if let Some(w) = clipping(&signal) {
            warnings.push(w);
        }
        let mut record = Record {
            time,
            signal,
            step,
            offset: 0.0,
            offset_sigma: 0.0,
            drift: 0.0,
            resampled,
            noise,
            coarse_frequency,
            spectrum: None,
            decay: None,
            warnings,
        };
        if preparation.detrend != Detrend::None {
            record.detrend(preparation.detrend, mean);
            record.refine_offset();
        } else {
            record.spectrum = record.compute_spectrum().ok();
        }
        Ok(record)
    }

    /// The sample times, in seconds (evenly spaced).
    pub fn time(&self) -> &[f64] {
        &self.time
    }

    /// The signal less the offset or drift removed.
    pub fn signal(&self) -> &[f64] {
        &self.signal
    }

    /// The sample interval, in seconds.
    pub fn step(&self) -> f64 {
        self.step
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether the record has no samples (never, once prepared).
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Removes the offset (and the drift) from the means of whole cycles: the samples
    /// between successive downward crossings of the current estimate, found with a
    /// hysteresis of 5 noise levels, twice over.
    fn detrend(&mut self, how: Detrend, mean: f64) {
        let (t0, n) = (self.time[0], self.len());
        let h = self.hysteresis();
        let mut line = (mean, 0.0); // value at t0, slope
        let mut whole = false;
        for _ in 0..2 {
            let residual: Vec<f64> = (0..n)
                .map(|i| self.signal[i] - line.0 - line.1 * (self.time[i] - t0))
                .collect();
            let cuts = downward_crossing_samples(&residual, h);
            if cuts.len() < 2 {
                break;
            }
            whole = true;
            // (mid time, mean, samples) of each cycle.
            let cycles: Vec<(f64, f64, f64)> = cuts
                .windows(2)
                .map(|w| {
                    let xs = &self.signal[w[0]..w[1]];
                    let mid = (self.time[w[0]] + self.time[w[1] - 1]) / 2.0 - t0;
                    (
                        mid,
                        xs.iter().sum::<f64>() / xs.len() as f64,
                        xs.len() as f64,
                    )
                })
                .collect();
            let total: f64 = cycles.iter().map(|c| c.2).sum();
            let mean_t = cycles.iter().map(|c| c.0 * c.2).sum::<f64>() / total;
            let mean_x = cycles.iter().map(|c| c.1 * c.2).sum::<f64>() / total;
            let (mut sxy, mut sxx) = (0.0, 0.0);
            for c in &cycles {
                sxy += c.2 * (c.0 - mean_t) * (c.1 - mean_x);
                sxx += c.2 * (c.0 - mean_t).powi(2);
            }
            let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
            line = match how {
                Detrend::Linear if cycles.len() >= 2 => (mean_x - slope * mean_t, slope),
                _ => (mean_x, 0.0),
            };
            self.offset_sigma = self.noise / total.sqrt();
        }
        if !whole {
            self.warnings.push(Warning::NoWholeCycle);
            self.offset_sigma = self.noise / (n as f64).sqrt();
        }
        self.offset = line.0;
        self.drift = line.1;
        for i in 0..n {
            self.signal[i] -= line.0 + line.1 * (self.time[i] - t0);
        }
    }

    /// The hysteresis band of crossings and the prominence floor of peaks: 5 noise levels
    /// (and never below 1e-9 of the record's range, for noise-free records).
    pub(crate) fn hysteresis(&self) -> f64 {
        let (lo, hi) = self
            .signal
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        (5.0 * self.noise).max(1e-9 * (hi - lo))
    }
}

/// The samples `i` where the signal has gone from above `h` to below `-h`: the first
/// sample below `-h` after one above `h`.
pub(crate) fn downward_crossing_samples(x: &[f64], h: f64) -> Vec<usize> {
    let mut high = false;
    let mut out = Vec::new();
    for (i, &v) in x.iter().enumerate() {
        if v > h {
            high = true;
        } else if v < -h && high {
            high = false;
            out.push(i);
        }
    }
    out
}

/// Linear interpolation onto `n` evenly spaced times over the same span.
fn resample(time: &[f64], signal: &[f64]) -> (Vec<f64>, Vec<f64>, Option<String>) {
    let n = time.len();
    let (t0, t1) = (time[0], time[n - 1]);
    let step = (t1 - t0) / (n - 1) as f64;
    let mut j = 0;
    let mut t = Vec::with_capacity(n);
    let mut x = Vec::with_capacity(n);
    for i in 0..n {
        let s = if i == n - 1 { t1 } else { t0 + step * i as f64 };
        while j + 2 < n && time[j + 1] < s {
            j += 1;
        }
        let u = ((s - time[j]) / (time[j + 1] - time[j])).clamp(0.0, 1.0);
        t.push(s);
        x.push(signal[j] + u * (signal[j + 1] - signal[j]));
    }
    let how = format!(
        "linear interpolation onto {n} evenly spaced times {} s apart",
        num(step)
    );
    (t, x, Some(how))
}

/// The noise's standard deviation and the frequency of the largest bin (rad/s), from the
/// Hann-windowed spectrum of `x`: white noise of variance s² gives every bin a power of
/// mean `s² Σ w²`, exponentially distributed, so `s² = median / (ln 2 Σ w²)` over the bins
/// above four times the peak (above twice, with `false`, when too few are there).
fn noise_and_peak(x: &[f64], step: f64) -> Result<(f64, f64, bool)> {
    let n = x.len();
    let w: Vec<f64> = (0..n)
        .map(|j| 0.5 - 0.5 * (2.0 * PI * j as f64 / n as f64).cos())
        .collect();
    let mut buffer: Vec<Complex<f64>> = x
        .iter()
        .zip(&w)
        .map(|(x, w)| Complex::new(x * w, 0.0))
        .collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buffer);
    let power: Vec<f64> = buffer[..n / 2 + 1].iter().map(|c| c.norm_sqr()).collect();
    // The peak from the record itself, unwindowed: a decay that has died out early
    // would be lost under the window's taper.
    let mut plain: Vec<Complex<f64>> = x.iter().map(|&x| Complex::new(x, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut plain);
    let peak = (1..n / 2 + 1)
        .reduce(|b, k| {
            if plain[k].norm_sqr() > plain[b].norm_sqr() {
                k
            } else {
                b
            }
        })
        .unwrap_or(1);
    let sum_w2: f64 = w.iter().map(|w| w * w).sum();
    let band = |from: usize| -> Vec<f64> { power[from.min(power.len())..].to_vec() };
    let (mut tail, mut resolved) = (band(4 * peak), true);
    if tail.len() < 8 {
        tail = band(2 * peak + 2);
        resolved = false;
    }
    if tail.is_empty() {
        return Err(Error::TooFewFeatures {
            what: "the noise level of a measured record",
            feature: "spectrum bins above twice the oscillation's frequency",
            found: 0,
            needed: 1,
            hint: "sample faster: give at least 8 samples per cycle",
        });
    }
    tail.sort_by(f64::total_cmp);
    let median = tail[tail.len() / 2];
    let noise = (median / (std::f64::consts::LN_2 * sum_w2)).sqrt();
    let frequency = 2.0 * PI * peak as f64 / (n as f64 * step);
    Ok((noise, frequency, resolved))
}

/// A warning if 3 or more samples in a row sit at the largest or the smallest value.
fn clipping(x: &[f64]) -> Option<Warning> {
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let tolerance = 1e-12 * (hi - lo).max(f64::MIN_POSITIVE);
    for value in [hi, lo] {
        let (mut run, mut longest) = (0usize, 0usize);
        for &v in x {
            run = if (v - value).abs() <= tolerance {
                run + 1
            } else {
                0
            };
            longest = longest.max(run);
        }
        if longest >= 3 {
            return Some(Warning::Clipped {
                value,
                samples: longest,
            });
        }
    }
    None
}
