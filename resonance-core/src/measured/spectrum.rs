//! The amplitude spectrum of an evenly sampled signal, by the FFT.

use std::f64::consts::PI;

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

use super::signal;
use crate::error::Result;
use crate::table::Table;

/// The one-sided amplitude spectrum of a record of N evenly spaced samples: at each
/// frequency `ω_k = 2 π k / (N dt)`, k = 0 ..= N/2, the amplitude and phase lag of the
/// sinusoid `A_k cos(ω_k τ - φ_k)` (τ from the first sample) that the record holds.
///
/// A sinusoid with a whole number of periods in the record falls on one bin with its
/// amplitude and phase; any other leaks into its neighbours (no window is applied, so
/// amplitudes are the record's own).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::Spectrum;
/// // 3 Hz, amplitude 0.5, over 2 s at 100 Hz: 6 whole periods.
/// let t: Vec<f64> = (0..200).map(|i| i as f64 / 100.0).collect();
/// let x: Vec<f64> = t.iter().map(|t| 0.5 * (2.0 * std::f64::consts::PI * 3.0 * t).cos()).collect();
/// let s = Spectrum::of(&t, &x)?;
/// let (f, a) = s.peak_hz().unwrap();
/// assert!((f - 3.0).abs() < 1e-12 && (a - 0.5).abs() < 1e-12);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// The frequencies in rad/s, from 0 to the Nyquist frequency `π / dt`.
    pub frequencies: Vec<f64>,
    /// The amplitudes, in the signal's unit.
    pub amplitudes: Vec<f64>,
    /// The phase lags in radians, in (-π, π].
    pub phases: Vec<f64>,
}

impl Spectrum {
    /// The spectrum of `signal` sampled at `time`, which must be evenly spaced (to 0.1 %
    /// of the step) with at least 2 samples.
    pub fn of(time: &[f64], signal: &[f64]) -> Result<Spectrum> {
        signal::check(time, signal)?;
        signal::at_least("the spectrum", signal.len(), 2)?;
        let dt = signal::uniform_step("the spectrum", time)?;
        let n = signal.len();
        let mut buffer: Vec<Complex<f64>> = signal.iter().map(|&x| Complex::new(x, 0.0)).collect();
        FftPlanner::new().plan_fft_forward(n).process(&mut buffer);
        let bins = n / 2 + 1;
        let mut out = Spectrum {
            frequencies: Vec::with_capacity(bins),
            amplitudes: Vec::with_capacity(bins),
            phases: Vec::with_capacity(bins),
        };
        for (k, x) in buffer.iter().take(bins).enumerate() {
            // Bins 0 and N/2 (N even) have no mirror image among the negative frequencies.
            let one_sided = if k == 0 || 2 * k == n { 1.0 } else { 2.0 };
            out.frequencies.push(2.0 * PI * k as f64 / (n as f64 * dt));
            out.amplitudes.push(one_sided * x.norm() / n as f64);
            out.phases.push(-x.arg() + 0.0);
        }
        Ok(out)
    }

    /// The frequencies in Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.frequencies.iter().map(|w| w / (2.0 * PI)).collect()
    }

    /// The number of frequencies.
    pub fn len(&self) -> usize {
        self.frequencies.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.frequencies.is_empty()
    }

    /// The frequency (rad/s) and amplitude of the largest amplitude above 0 rad/s (the
    /// mean is left out), if there is such a bin.
    pub fn peak(&self) -> Option<(f64, f64)> {
        (1..self.len())
            .reduce(|b, k| {
                if self.amplitudes[k] > self.amplitudes[b] {
                    k
                } else {
                    b
                }
            })
            .map(|k| (self.frequencies[k], self.amplitudes[k]))
    }

    /// [`peak`](Self::peak) with the frequency in Hz.
    pub fn peak_hz(&self) -> Option<(f64, f64)> {
        self.peak().map(|(w, a)| (w / (2.0 * PI), a))
    }
}

/// CSV with a `frequency,frequency_hz,amplitude,phase` header (rad/s, Hz, the signal's
/// unit, the lag in rad).
impl Table for Spectrum {
    fn header(&self) -> Vec<String> {
        ["frequency", "frequency_hz", "amplitude", "phase"]
            .map(String::from)
            .to_vec()
    }

    fn for_each_row(&self, row: &mut dyn FnMut(&[f64]) -> Result<()>) -> Result<()> {
        for k in 0..self.len() {
            let w = self.frequencies[k];
            row(&[w, w / (2.0 * PI), self.amplitudes[k], self.phases[k]])?;
        }
        Ok(())
    }
}
