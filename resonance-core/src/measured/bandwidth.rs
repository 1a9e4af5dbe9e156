//! The half-power bandwidth of a resonance peak, and the damping it implies.
//!
//! The half-power points ω1 < ωp < ω2 are where the amplitude is the peak's over √2.
//! For the receptance of one degree of freedom, `|H|⁻² ∝ (1 - r²)² + (2 ζ r)²` gives
//! `ω2² - ω1² = 4 ζ sqrt(1 - ζ²) ωn²` and `ω1² + ω2² = 2 (1 - 2 ζ²) ωn²`, which we solve
//! exactly for ζ and ωn; the textbook `ζ ≈ (ω2 - ω1) / (2 ωp)` is kept beside them.
//! The edges are roots of `|H(ω)| - |H|max / √2`, located by Brent's method between the
//! grid points around them, and the peak by golden-section search, so the result does
//! not depend on where the grid points fall (except through the function itself when
//! that is interpolated from data).

use std::f64::consts::{PI, SQRT_2};

use super::roots::{brent, golden_max};
use super::signal;
use crate::error::{Error, Result};
use crate::linear::FrequencyResponse;

/// The half-power points of a resonance peak.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfPower {
    /// The frequency of the peak amplitude, in rad/s.
    pub peak_frequency: f64,
    /// The peak amplitude.
    pub peak_amplitude: f64,
    /// The lower half-power frequency ω1, in rad/s.
    pub lower: f64,
    /// The upper half-power frequency ω2, in rad/s.
    pub upper: f64,
}

impl HalfPower {
    /// The bandwidth `ω2 - ω1` in rad/s.
    pub fn bandwidth(&self) -> f64 {
        self.upper - self.lower
    }

    /// The bandwidth in Hz.
    pub fn bandwidth_hz(&self) -> f64 {
        self.bandwidth() / (2.0 * PI)
    }

    /// `ζ² = (1 - 1 / sqrt(1 + 4 q)) / 2` with `q = (d / s)²`, `d = (ω2² - ω1²) / 4`,
    /// `s = (ω1² + ω2²) / 2`.
    fn zeta_squared(&self) -> f64 {
        let (w1, w2) = (self.lower, self.upper);
        let d = (w2 - w1) * (w2 + w1) / 4.0;
        let s = (w1 * w1 + w2 * w2) / 2.0;
        let q = (d / s).powi(2);
        // 1 - 1/sqrt(1 + 4q) without cancellation for small q.
        let root = (1.0 + 4.0 * q).sqrt();
        2.0 * q / (root * (1.0 + root))
    }

    /// The damping ratio of one degree of freedom with these half-power points, exact for
    /// the receptance `x / F` of `m x'' + c x' + k x = F` at any damping that has both.
    pub fn damping_ratio(&self) -> f64 {
        self.zeta_squared().sqrt()
    }

    /// The undamped natural frequency of that one degree of freedom, in rad/s.
    pub fn natural_frequency(&self) -> f64 {
        let s = (self.lower.powi(2) + self.upper.powi(2)) / 2.0;
        (s / (1.0 - 2.0 * self.zeta_squared())).sqrt()
    }

    /// The textbook estimate `(ω2 - ω1) / (2 ωp)`, good to first order in ζ.
    pub fn approximate_damping_ratio(&self) -> f64 {
        self.bandwidth() / (2.0 * self.peak_frequency)
    }
}

/// The half-power points of the highest peak of `amplitude(ω)`, searched on the
/// increasing frequency grid `frequencies` (rad/s): the grid brackets the peak and the
/// edges, root finding and golden-section search locate them.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::half_power_bandwidth;
/// let (wn, zeta) = (10.0, 0.02);
/// let amplitude = |w: f64| Ok(1.0 / ((wn * wn - w * w).powi(2) + (2.0 * zeta * wn * w).powi(2)).sqrt());
/// let grid: Vec<f64> = (1..200).map(|i| 0.1 * i as f64).collect();
/// let h = half_power_bandwidth(amplitude, &grid)?;
/// assert!((h.damping_ratio() - zeta).abs() < 1e-12);
/// assert!((h.natural_frequency() - wn).abs() < 1e-11);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn half_power_bandwidth(
    mut amplitude: impl FnMut(f64) -> Result<f64>,
    frequencies: &[f64],
) -> Result<HalfPower> {
    if frequencies.len() < 3 {
        return Err(Error::TooFewFeatures {
            what: "the half-power bandwidth",
            feature: "frequencies",
            found: frequencies.len(),
            needed: 3,
            hint: "give a grid of frequencies around the resonance",
        });
    }
    signal::increasing_frequencies(frequencies)?;
    let values: Vec<f64> = frequencies
        .iter()
        .map(|&w| amplitude(w))
        .collect::<Result<_>>()?;
    let k = (0..values.len())
        .reduce(|b, i| if values[i] > values[b] { i } else { b })
        .unwrap_or(0);
    let last = frequencies.len() - 1;
    if k == 0 || k == last {
        return Err(Error::NoHalfPower {
            side: if k == 0 { "lower" } else { "upper" },
            why: format!(
                "the largest amplitude is at the {} of the grid ({} rad/s), so the grid holds no peak; extend the grid past it",
                if k == 0 { "start" } else { "end" },
                crate::error::num(frequencies[k])
            ),
        });
    }
    let (peak_frequency, peak_amplitude) =
        golden_max(&mut amplitude, (frequencies[k - 1], frequencies[k + 1]))?;
    let (peak_frequency, peak_amplitude) = if peak_amplitude >= values[k] {
        (peak_frequency, peak_amplitude)
    } else {
        (frequencies[k], values[k])
    };
    let level = peak_amplitude / SQRT_2;
    let below = (0..k).rev().find(|&i| values[i] < level);
    let above = (k + 1..=last).find(|&i| values[i] < level);
    let (Some(i), Some(j)) = (below, above) else {
        let side = if below.is_none() { "lower" } else { "upper" };
        let end = if below.is_none() { 0 } else { last };
        return Err(Error::NoHalfPower {
            side,
            why: format!(
                "the amplitude stays above the peak's over √2 ({}) down to the {} of the grid at {} rad/s; extend the grid {} (or the damping is too high for a half-power point on that side)",
                crate::error::num(level),
                if end == 0 { "start" } else { "end" },
                crate::error::num(frequencies[end]),
                if end == 0 { "to lower frequencies" } else { "to higher frequencies" }
            ),
        });
    };
    let mut edge = |a: usize, b: usize| {
        let f = |w: f64| amplitude(w).map(|v| v - level);
        brent(
            f,
            (frequencies[a], values[a] - level),
            (frequencies[b], values[b] - level),
        )
    };
    let lower = edge(i, i + 1)?;
    let upper = edge(j - 1, j)?;
    Ok(HalfPower {
        peak_frequency,
        peak_amplitude,
        lower,
        upper,
    })
}

impl FrequencyResponse {
    /// The half-power points of the highest peak of these amplitudes, with the amplitude
    /// between frequencies interpolated by the cubic through the four nearest points: for
    /// measured responses. The error of the interpolant, so of the edges, is fourth order
    /// in the grid spacing; for a computed response prefer
    /// [`SingleDoFLinear::half_power_bandwidth`](crate::SingleDoFLinear::half_power_bandwidth),
    /// which evaluates the response itself between the grid points.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper(); // wn = 10 rad/s
    /// sys.set_constant("damping", 0.4)?; // zeta = 0.02
    /// let w: Vec<f64> = (0..800).map(|i| 5.0 + 0.0125 * i as f64).collect();
    /// let h = sys.frequency_response(&w, 1.0)?.half_power_bandwidth()?;
    /// assert!((h.damping_ratio() - 0.02).abs() < 1e-6);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn half_power_bandwidth(&self) -> Result<HalfPower> {
        let w = &self.frequencies;
        let a = &self.amplitudes;
        let n = w.len();
        let cubic = |x: f64| -> Result<f64> {
            let i = w.partition_point(|&v| v <= x).clamp(2, n.max(4) - 2) - 2;
            let idx = [i, i + 1, i + 2, i + 3].map(|k| k.min(n - 1));
            let mut sum = 0.0;
            for (p, &ip) in idx.iter().enumerate() {
                let mut basis = 1.0;
                for (q, &iq) in idx.iter().enumerate() {
                    if p != q {
                        basis *= (x - w[iq]) / (w[ip] - w[iq]);
                    }
                }
                sum += a[ip] * basis;
            }
            Ok(sum)
        };
        if n < 4 {
            return Err(Error::TooFewFeatures {
                what: "the half-power bandwidth of a frequency response",
                feature: "frequencies",
                found: n,
                needed: 4,
                hint: "compute the response on a grid of frequencies around the resonance",
            });
        }
        half_power_bandwidth(cubic, w)
    }
}
