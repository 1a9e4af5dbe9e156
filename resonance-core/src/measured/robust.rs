//! Estimators that survive noise, on a prepared [`Record`]: the period from the spectrum
//! and from zero crossings with hysteresis, peaks by prominence and spacing, the
//! logarithmic decrement from those peaks, the damping from the spectrum's half-power
//! width; each with its standard deviation from the record's noise level.
//!
//! Every uncertainty is a first-order propagation of the record's white noise (its level
//! estimated from the spectrum above the oscillation) through the estimator; where the
//! estimator's own scatter (a regression's residuals) is larger than the noise explains,
//! the larger is reported and a warning says so.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Vector3};
use rustfft::num_complex::Complex;

use super::fit::{
    fit_damped_sinusoid, fit_damped_sinusoid_from, DampedSinusoid, DampedSinusoidFit,
};
use super::record::{Preparation, Record, Warning};
use super::roots::brent;
use crate::error::{Error, Result};

/// Which estimator a [`DecayEstimate`] comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The least-squares fit of a damped sinusoid.
    Fit,
    /// The logarithmic decrement of the robust peaks.
    LogDecrement,
    /// The spectrum's peak and half-power width.
    Spectrum,
}

/// A period with its standard deviation, from zero crossings or the spectrum.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodEstimate {
    /// The (damped) period, in seconds.
    pub period: f64,
    /// Its standard deviation, in seconds.
    pub period_sigma: f64,
    /// The crossing times used (empty for the spectrum), in seconds.
    pub crossings: Vec<f64>,
    /// What to read the number with.
    pub warnings: Vec<Warning>,
}

/// The damped period, natural frequency and damping ratio of a free decay from one
/// estimator, each with its standard deviation, and the warnings on it.
#[derive(Clone, Debug, PartialEq)]
pub struct DecayEstimate {
    /// The estimator.
    pub method: Method,
    /// The damped period `Td`, in seconds.
    pub damped_period: f64,
    /// Its standard deviation.
    pub damped_period_sigma: f64,
    /// The undamped natural frequency ωn, in rad/s (the damped one when
    /// `damping_ratio` is `None`).
    pub natural_frequency: f64,
    /// Its standard deviation, in rad/s.
    pub natural_frequency_sigma: f64,
    /// The damping ratio ζ, if the estimator could measure it.
    pub damping_ratio: Option<f64>,
    /// Its standard deviation.
    pub damping_ratio_sigma: Option<f64>,
    /// The peaks used (the log decrement's), else empty.
    pub peaks: Vec<PeakEstimate>,
    /// What to read the numbers with.
    pub warnings: Vec<Warning>,
}

impl DecayEstimate {
    /// The natural frequency in Hz.
    pub fn natural_frequency_hz(&self) -> f64 {
        self.natural_frequency / (2.0 * PI)
    }

    /// Its standard deviation in Hz.
    pub fn natural_frequency_hz_sigma(&self) -> f64 {
        self.natural_frequency_sigma / (2.0 * PI)
    }

    /// From the damped frequency ωd and the decay rate σ = ζ ωn (1/s) with their
    /// variances and covariance.
    fn from_rates(method: Method, wd: f64, sigma: f64, v: [f64; 3], damping: bool) -> Self {
        let [v_wd, v_s, c] = v;
        let wn = wd.hypot(sigma);
        let (dn_dwd, dn_ds) = (wd / wn, sigma / wn);
        let (dz_dwd, dz_ds) = (-sigma * wd / wn.powi(3), wd * wd / wn.powi(3));
        let var = |a: f64, b: f64| (a * a * v_wd + b * b * v_s + 2.0 * a * b * c).max(0.0);
        DecayEstimate {
            method,
            damped_period: 2.0 * PI / wd,
            damped_period_sigma: 2.0 * PI / (wd * wd) * v_wd.max(0.0).sqrt(),
            natural_frequency: if damping { wn } else { wd },
            natural_frequency_sigma: if damping {
                var(dn_dwd, dn_ds).sqrt()
            } else {
                v_wd.max(0.0).sqrt()
            },
            damping_ratio: damping.then_some(sigma / wn),
            damping_ratio_sigma: damping.then(|| var(dz_dwd, dz_ds).sqrt()),
            peaks: Vec::new(),
            warnings: Vec::new(),
        }
    }
}

/// A peak located by a local fit, with its standard deviations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeakEstimate {
    /// The time of the peak, in seconds.
    pub time: f64,
    /// Its standard deviation.
    pub time_sigma: f64,
    /// The signal's value there.
    pub value: f64,
    /// The height above the local mean (the value less the fitted constant), which the
    /// logarithmic decrement uses.
    pub height: f64,
    /// The standard deviation of the height (and of the value).
    pub height_sigma: f64,
    /// The prominence of the largest sample: its height above the higher of the lowest
    /// points on either side before a higher sample.
    pub prominence: f64,
    /// The index of the largest sample.
    pub index: usize,
}

/// `e^(-σ τ) (a cos ωτ + b sin ωτ) + c` fitted by linear least squares over a window,
/// `τ = t - centre`.
struct Local {
    a: f64,
    b: f64,
    c: f64,
    /// The covariance of (a, b, c) for a noise of standard deviation 1.
    cov: Matrix3<f64>,
}

impl Local {
    fn fit(t: &[f64], x: &[f64], centre: f64, half: f64, omega: f64, sigma: f64) -> Option<Local> {
        let from = t.partition_point(|&s| s < centre - half);
        let to = t.partition_point(|&s| s <= centre + half);
        if to < from + 5 || (half.is_finite() && t[to - 1] - t[from] < 1.5 * half) {
            return None;
        }
        let mut h = Matrix3::zeros();
        let mut g = Vector3::zeros();
        for i in from..to {
            let tau = t[i] - centre;
            let e = (-sigma * tau).exp();
            let (s, c) = (omega * tau).sin_cos();
            let basis = Vector3::new(e * c, e * s, 1.0);
            h += basis * basis.transpose();
            g += basis * x[i];
        }
        let cov = h.try_inverse()?;
        let p = cov * g;
        Some(Local {
            a: p[0],
            b: p[1],
            c: p[2],
            cov,
        })
    }

    fn amplitude(&self) -> f64 {
        self.a.hypot(self.b)
    }

    /// The phase φ of `R cos(ωτ - φ)`.
    fn phase(&self) -> f64 {
        self.b.atan2(self.a)
    }

    /// The variances of the amplitude and the phase for unit noise.
    fn variances(&self) -> (f64, f64) {
        let (a, b, r2) = (self.a, self.b, self.a * self.a + self.b * self.b);
        let (vaa, vbb, vab) = (self.cov[(0, 0)], self.cov[(1, 1)], self.cov[(0, 1)]);
        (
            ((a * a * vaa + b * b * vbb + 2.0 * a * b * vab) / r2).max(0.0),
            ((b * b * vaa + a * a * vbb - 2.0 * a * b * vab) / (r2 * r2)).max(0.0),
        )
    }
}

/// A weighted least-squares line `y = α + β x` with known variances: (α, β, var β, the
/// reduced χ² of the residuals).
fn weighted_line(x: &[f64], y: &[f64], var: &[f64]) -> (f64, f64, f64, f64) {
    let w: Vec<f64> = var.iter().map(|v| 1.0 / v.max(f64::MIN_POSITIVE)).collect();
    let sw: f64 = w.iter().sum();
    let mx = x.iter().zip(&w).map(|(x, w)| x * w).sum::<f64>() / sw;
    let my = y.iter().zip(&w).map(|(y, w)| y * w).sum::<f64>() / sw;
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for i in 0..x.len() {
        sxx += w[i] * (x[i] - mx).powi(2);
        sxy += w[i] * (x[i] - mx) * (y[i] - my);
    }
    let beta = sxy / sxx;
    let alpha = my - beta * mx;
    let chi2: f64 = (0..x.len())
        .map(|i| w[i] * (y[i] - alpha - beta * x[i]).powi(2))
        .sum();
    let dof = x.len().saturating_sub(2).max(1) as f64;
    (alpha, beta, 1.0 / sxx, chi2 / dof)
}

/// The inflation of a regression's variance when its residuals scatter more than the
/// noise explains: the reduced χ² when above 1 (with 3 or more points), and a warning
/// when it is above 4 (twice the noise's scatter).
fn inflation(chi2: f64, points: usize, warnings: &mut Vec<Warning>) -> f64 {
    if points < 3 || chi2 <= 1.0 {
        return 1.0;
    }
    if chi2 > 4.0
        && !warnings
            .iter()
            .any(|w| matches!(w, Warning::NotExponential { .. }))
    {
        warnings.push(Warning::NotExponential { ratio: chi2.sqrt() });
    }
    chi2
}

/// The transform `X(ω) = Σ w_j x_j e^(-i ω τ_j)` of the record (trapezoidal weights, τ
/// from the first sample) and its first two derivatives in ω.
struct Dtft<'a> {
    tau: Vec<f64>,
    weight: f64,
    x: &'a [f64],
}

impl<'a> Dtft<'a> {
    fn new(t: &[f64], x: &'a [f64]) -> Self {
        let t0 = t[0];
        Dtft {
            tau: t.iter().map(|t| t - t0).collect(),
            weight: t[1] - t[0],
            x,
        }
    }

    fn w(&self, j: usize) -> f64 {
        if j == 0 || j + 1 == self.x.len() {
            0.5 * self.weight
        } else {
            self.weight
        }
    }

    /// `e^(-i ω τ_j)` for every sample, by the recurrence of an even grid (the record is
    /// evenly spaced), restarted from `sin_cos` every 64 samples to hold rounding down.
    fn phasors(&self, omega: f64) -> impl Iterator<Item = Complex<f64>> + '_ {
        let (s, c) = (omega * self.weight).sin_cos();
        let z = Complex::new(c, -s);
        let mut p = Complex::new(1.0, 0.0);
        self.tau.iter().enumerate().map(move |(j, &tau)| {
            if j % 64 == 0 {
                let (s, c) = (omega * tau).sin_cos();
                p = Complex::new(c, -s);
            }
            let out = p;
            p *= z;
            out
        })
    }

    /// (X, X', X'') at ω.
    fn eval(&self, omega: f64) -> [Complex<f64>; 3] {
        let mut out = [Complex::new(0.0, 0.0); 3];
        for (j, e) in self.phasors(omega).enumerate() {
            let tau = self.tau[j];
            let e = e * (self.w(j) * self.x[j]);
            out[0] += e;
            out[1] += e * Complex::new(0.0, -tau);
            out[2] += e * (-tau * tau);
        }
        out
    }

    fn power(&self, omega: f64) -> f64 {
        let mut x = Complex::new(0.0, 0.0);
        for (j, e) in self.phasors(omega).enumerate() {
            x += e * (self.w(j) * self.x[j]);
        }
        x.norm_sqr()
    }

    /// dP/dω, P = |X|².
    fn slope(&self, omega: f64) -> f64 {
        let [x, d, _] = self.eval(omega);
        2.0 * (x.conj() * d).re
    }

    /// ∂P(ω)/∂x_j for every sample.
    fn power_gradient(&self, omega: f64) -> Vec<f64> {
        let x = self.eval(omega)[0];
        self.phasors(omega)
            .enumerate()
            .map(|(j, e)| 2.0 * self.w(j) * (x.conj() * e).re)
            .collect()
    }

    /// ∂P'(ω)/∂x_j for every sample, and P''(ω).
    fn slope_gradient(&self, omega: f64) -> (Vec<f64>, f64) {
        let [x, d, d2] = self.eval(omega);
        let g = self
            .phasors(omega)
            .enumerate()
            .map(|(j, e)| {
                let e = e * self.w(j);
                2.0 * (e.conj() * d + x.conj() * e * Complex::new(0.0, -self.tau[j])).re
            })
            .collect();
        (g, 2.0 * (d.norm_sqr() + (x.conj() * d2).re))
    }
}

/// The spectrum's peak ωp and half-power points of `x`, searched near `guess` (rad/s)
/// with bins `bin` apart; the points are `None` when the power does not fall to half
/// within 0.5 ωp to 1.5 ωp.
fn spectral_points(
    d: &Dtft,
    guess: f64,
    bin: f64,
    reach: i32,
) -> Result<(f64, Option<(f64, f64)>)> {
    // The largest power on a grid of a tenth of a bin within `reach` tenths of the
    // guess, then the zero of the slope between its neighbours.
    let grid: Vec<f64> = (-reach..=reach)
        .map(|k| guess + 0.1 * bin * k as f64)
        .filter(|&w| w > 0.0)
        .collect();
    if grid.len() < 3 {
        return Err(Error::TooFewFeatures {
            what: "the spectrum's period",
            feature: "cycles",
            found: 0,
            needed: 2,
            hint: "record a longer stretch of the oscillation",
        });
    }
    let best = (0..grid.len())
        .map(|k| (k, d.power(grid[k])))
        .reduce(|a, b| if b.1 > a.1 { b } else { a })
        .map_or(0, |b| b.0);
    let (lo, hi) = (
        grid[best.saturating_sub(1)],
        grid[(best + 1).min(grid.len() - 1)],
    );
    let (sl, sh) = (d.slope(lo), d.slope(hi));
    if !(sl > 0.0 && sh < 0.0) {
        return Err(Error::TooFewFeatures {
            what: "the spectrum's period",
            feature: "clear peaks in the spectrum",
            found: 0,
            needed: 1,
            hint: "the record shows no dominant oscillation; check its plot, and record at least two cycles",
        });
    }
    let peak = brent(|w| Ok(d.slope(w)), (lo, sl), (hi, sh))?;
    let half = d.power(peak) / 2.0;
    let edge = |direction: f64| -> Result<Option<f64>> {
        let mut step = 0.25 * bin * direction;
        let mut inner = peak;
        loop {
            let outer = inner + step;
            step *= 1.5;
            if outer <= 0.5 * peak || outer >= 1.5 * peak {
                return Ok(None);
            }
            let p = d.power(outer);
            if p < half {
                let f = |w: f64| Ok(d.power(w) - half);
                return brent(f, (inner, d.power(inner) - half), (outer, p - half)).map(Some);
            }
            inner = outer;
        }
    };
    Ok((peak, edge(-1.0)?.zip(edge(1.0)?)))
}

impl Record {
    /// The damped period from the spectrum: the peak of `|X(ω)|²`, the transform of the
    /// whole record, located by root finding between the bins around the largest one
    /// (so to rounding, not to a bin), with its standard deviation from the noise.
    ///
    /// The spectrum's leakage from negative frequencies and from the record's ends is
    /// corrected by running the same search on the damped sinusoid it implies: noise-free,
    /// within 1e-6 of the damped period when the damping is resolved (see
    /// [`decay_from_spectrum`](Self::decay_from_spectrum)); otherwise the unknown decay's
    /// effect is part of the reported standard deviation.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::measured::{Noise, Preparation, Record};
    /// let t: Vec<f64> = (0..400).map(|i| i as f64 / 40.0).collect();
    /// let mut x: Vec<f64> = t.iter().map(|t| (-0.1 * t).exp() * (6.0 * t).cos()).collect();
    /// Noise::seeded(5).add_gaussian(&mut x, 0.05)?;
    /// let p = Record::prepare(&t, &x, &Preparation::default())?.period_from_spectrum()?;
    /// let truth = 2.0 * std::f64::consts::PI / 6.0;
    /// assert!((p.period - truth).abs() < 3.0 * p.period_sigma);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn period_from_spectrum(&self) -> Result<PeriodEstimate> {
        let s = self.spectrum_estimate()?;
        Ok(PeriodEstimate {
            period: s.damped_period,
            period_sigma: s.damped_period_sigma,
            crossings: Vec::new(),
            warnings: s.warnings,
        })
    }

    /// Refines the offset removed by the constant of the least-squares damped sinusoid
    /// (at the spectrum's frequency and decay) over the whole record: the mean of whole
    /// cycles is off by about ζ times the amplitude for a decay.
    pub(crate) fn refine_offset(&mut self) {
        self.spectrum = None;
        // The log decrement is the same before and after a constant is removed (its local
        // fits have a constant of their own), so it is kept.
        self.decay = self.log_decrement().ok();
        let Ok(s) = self
            .decay
            .clone()
            .ok_or(())
            .or_else(|_| self.spectrum_estimate().map_err(|_| ()))
        else {
            return;
        };
        let wd = 2.0 * PI / s.damped_period;
        let sigma = s.damping_ratio.map_or(0.0, |z| z * s.natural_frequency);
        let Some(model) = Local::fit(
            &self.time,
            &self.signal,
            self.time[0],
            f64::INFINITY,
            wd,
            sigma,
        ) else {
            return;
        };
        if !(model.c.is_finite() && wd.is_finite() && sigma.is_finite()) {
            self.spectrum = self.compute_spectrum().ok();
            return;
        }
        self.check_drift(&s, wd, sigma);
        self.offset += model.c;
        self.offset_sigma = self.noise * model.cov[(2, 2)].max(0.0).sqrt();
        for x in &mut self.signal {
            *x -= model.c;
        }
        if let Some(d) = &mut self.decay {
            for p in &mut d.peaks {
                p.value -= model.c;
            }
        }
        self.spectrum = self.compute_spectrum().ok();
    }

    /// A [`Warning::Drift`] when the local means at the peaks (the constants of the local
    /// fits, which a decay does not bias) change along the record by more than 4 of their
    /// standard deviations and more than 2 % of the largest amplitude.
    fn check_drift(&mut self, s: &DecayEstimate, wd: f64, sigma: f64) {
        if s.peaks.len() < 4 || self.drift != 0.0 {
            return;
        }
        let (t, x) = (&self.time[..], &self.signal[..]);
        let (mut times, mut means, mut var) = (Vec::new(), Vec::new(), Vec::new());
        for p in &s.peaks {
            if let Some(local) = Local::fit(t, x, p.time, PI / wd, wd, sigma) {
                times.push(p.time);
                means.push(local.c);
                var.push((self.noise * self.noise * local.cov[(2, 2)]).max(1e-300));
            }
        }
        if times.len() < 4 {
            return;
        }
        let (_, slope, v, chi2) = weighted_line(&times, &means, &var);
        let v = v * chi2.max(1.0);
        let amplitude = x.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let change = slope * self.span();
        if slope.abs() > 4.0 * v.sqrt() && change.abs() > 0.02 * amplitude {
            self.warnings.push(Warning::Drift {
                change,
                fraction: change.abs() / amplitude,
            });
        }
    }

    fn span(&self) -> f64 {
        self.time[self.len() - 1] - self.time[0]
    }

    /// The damped frequency and decay rate from the spectrum (see
    /// [`Record::decay_from_spectrum`]).
    fn spectrum_estimate(&self) -> Result<DecayEstimate> {
        match &self.spectrum {
            Some(s) => Ok(s.clone()),
            None => self.compute_spectrum(),
        }
    }

    /// The samples worth a spectrum: up to one period after the last period whose RMS
    /// exceeds 3 noise levels (beyond, a decay has died out and noise alone is left,
    /// which would only blur the peak).
    fn useful(&self) -> usize {
        let n = self.len();
        let m = ((2.0 * PI / self.coarse_frequency / self.step).round() as usize).clamp(2, n);
        let mut prefix = vec![0.0; n + 1];
        for i in 0..n {
            prefix[i + 1] = prefix[i] + self.signal[i] * self.signal[i];
        }
        let level = 9.0 * self.noise * self.noise;
        let last = (m..=n)
            .rev()
            .find(|&j| (prefix[j] - prefix[j - m]) / m as f64 > level)
            .unwrap_or(n);
        (last + m).min(n).max(8.min(n))
    }

    pub(crate) fn compute_spectrum(&self) -> Result<DecayEstimate> {
        let end = self.useful();
        let (t, x) = (&self.time[..end], &self.signal[..end]);
        if self.coarse_frequency * (t[end - 1] - t[0]) < 2.0 * 2.0 * PI {
            return Err(too_few_cycles("the spectrum's estimate", self, 2));
        }
        let d = Dtft::new(t, x);
        let bin = 2.0 * PI / (end as f64 * self.step);
        let (peak, points) = spectral_points(&d, self.coarse_frequency, bin, 10)?;
        let raw_sigma = points.map(|(a, b)| (b - a) / 2.0);
        let decays_to = raw_sigma.map_or(1.0, |s| (-s * (t[end - 1] - t[0])).exp());
        let damping = decays_to <= 0.05;
        // Without a correction, the bias is up to a fraction of a bin.
        let uncorrected = (0.25 * bin).powi(2);
        let (wd, sigma, extra, jacobian) = if damping {
            let (wd, sigma, j, ok) = unbias(t, x, bin, peak, raw_sigma, raw_sigma.unwrap_or(0.0));
            (wd, sigma, if ok { 0.0 } else { uncorrected }, j)
        } else {
            // The decay rate is unknown below the peak's width: the correction for no
            // decay and for the widest decay it allows, their midpoint and half their
            // difference as a further uncertainty.
            let (a, _, j, ok_a) = unbias(t, x, bin, peak, None, 0.0);
            let (b, _, _, ok_b) = unbias(t, x, bin, peak, None, raw_sigma.unwrap_or(0.5 * bin));
            let extra = ((a - b) / 2.0).powi(2) + if ok_a && ok_b { 0.0 } else { uncorrected };
            ((a + b) / 2.0, 0.0, extra, j)
        };
        // The noise propagated through the peak and the half-power points.
        let n2 = self.noise * self.noise;
        let (gs, curvature) = d.slope_gradient(peak);
        let g_wd: Vec<f64> = gs.iter().map(|g| -g / curvature).collect();
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(a, b)| a * b).sum::<f64>();
        let mut v = [n2 * dot(&g_wd, &g_wd), 0.0, 0.0];
        if let (true, Some((w1, w2))) = (damping, points) {
            let gp = d.power_gradient(peak);
            let edge = |w: f64| -> Vec<f64> {
                let slope = d.slope(w);
                d.power_gradient(w)
                    .iter()
                    .zip(&gp)
                    .map(|(g, p)| -(g - 0.5 * p) / slope)
                    .collect()
            };
            let (g1, g2) = (edge(w1), edge(w2));
            let g_s: Vec<f64> = g1.iter().zip(&g2).map(|(a, b)| (b - a) / 2.0).collect();
            v[1] = n2 * dot(&g_s, &g_s);
            v[2] = n2 * dot(&g_wd, &g_s);
        }
        // Through the correction: d(ωd, σ) = J⁻¹ d(peak, width).
        let v = if damping {
            let [[a, b], [c, dd]] = jacobian;
            let det = a * dd - b * c;
            let inv = [[dd / det, -b / det], [-c / det, a / det]];
            let cov = [[v[0], v[2]], [v[2], v[1]]];
            let mut out = [[0.0; 2]; 2];
            for (r, row) in out.iter_mut().enumerate() {
                for (k, cell) in row.iter_mut().enumerate() {
                    for p in 0..2 {
                        for q in 0..2 {
                            *cell += inv[r][p] * cov[p][q] * inv[k][q];
                        }
                    }
                }
            }
            [out[0][0] + extra, out[1][1] + extra, out[0][1]]
        } else {
            [v[0] / jacobian[0][0].powi(2) + extra, 0.0, 0.0]
        };
        let mut estimate = DecayEstimate::from_rates(Method::Spectrum, wd, sigma, v, damping);
        estimate.warnings = self.warnings.clone();
        if !damping {
            estimate
                .warnings
                .push(Warning::DampingUnresolved { decays_to });
        }
        Ok(estimate)
    }

    /// The damped period, natural frequency and damping ratio from the spectrum: the
    /// damped frequency at the peak of `|X(ω)|²` and the decay rate σ = ζ ωn as half the
    /// width between its half-power points (where `|X|²` of a decay is a Lorentzian
    /// `1 / (σ² + (ω - ωd)²)`), corrected for the method's own bias by running it on the
    /// damped sinusoid it implies, with standard deviations propagated from the noise.
    ///
    /// The damping is measured only when the oscillation decays to 5 % within the record
    /// (otherwise the peak's width is the record's, and a warning says so: ζ is `None`
    /// and the natural frequency the damped one). Noise-free, within 1e-6 relative.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::measured::{Preparation, Record};
    /// let t: Vec<f64> = (0..1000).map(|i| i as f64 / 40.0).collect();
    /// let x: Vec<f64> = t.iter().map(|t| (-0.3 * t).exp() * (6.0 * t).cos()).collect();
    /// let s = Record::prepare(&t, &x, &Preparation::default())?.decay_from_spectrum()?;
    /// let zeta = 0.3 / 0.3f64.hypot(6.0);
    /// assert!((s.damping_ratio.unwrap() - zeta).abs() < 1e-6 * zeta);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn decay_from_spectrum(&self) -> Result<DecayEstimate> {
        self.spectrum_estimate()
    }

    /// The downward zero crossings with hysteresis and the damped period from them: a
    /// crossing counts once the signal has gone from above `+h` to below `-h`, with `h`
    /// five noise levels, and is located where the least-squares line through the
    /// samples between those two lies on zero. The period is the weighted least-squares
    /// slope of the crossing times against their cycle number, so a crossing lost in the
    /// noise leaves a gap, not a wrong period.
    ///
    /// At least 3 crossings (two cycles) above the noise are needed. Noise-free, the
    /// period is within about `|x''/x'|·dt²·/8 / (n - 1)` of the truth (as
    /// [`estimate_period_interpolated`](crate::measured::estimate_period_interpolated));
    /// for a damped sinusoid it is exact to third order.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::measured::{Noise, Preparation, Record};
    /// let t: Vec<f64> = (0..400).map(|i| i as f64 / 40.0).collect();
    /// let mut x: Vec<f64> = t.iter().map(|t| (-0.1 * t).exp() * (6.0 * t).cos()).collect();
    /// Noise::seeded(5).add_gaussian(&mut x, 0.05)?;
    /// let p = Record::prepare(&t, &x, &Preparation::default())?.period_from_crossings()?;
    /// assert!((p.period - 2.0 * std::f64::consts::PI / 6.0).abs() < 3.0 * p.period_sigma);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn period_from_crossings(&self) -> Result<PeriodEstimate> {
        let (t, x) = (&self.time[..], &self.signal[..]);
        let h = self.hysteresis();
        let guess = 2.0 * PI / self.coarse_frequency;
        let mut high: Option<usize> = None; // the last sample above +h
        let mut found: Vec<(f64, f64)> = Vec::new(); // (time, variance)
        for i in 0..x.len() {
            if x[i] > h {
                high = Some(i);
            } else if x[i] < -h
                && let Some(k) = high.take()
            {
                let (time, v, slope) = crossing(t, x, k, i, self.noise);
                // The offset's uncertainty moves the crossing by offset / slope.
                found.push((time, v + (self.offset_sigma / slope).powi(2)));
            }
        }
        let mut warnings = self.warnings.clone();
        if found.len() < 3 {
            return Err(Error::TooFewFeatures {
                what: "the period from zero crossings",
                feature: "downward crossings standing out of the noise",
                found: found.len(),
                needed: 3,
                hint: "record at least two cycles whose swings exceed five times the noise level",
            });
        }
        let first = found[0].0;
        let cycle: Vec<f64> = found
            .iter()
            .map(|(s, _)| ((s - first) / guess).round())
            .collect();
        let times: Vec<f64> = found.iter().map(|c| c.0).collect();
        let var: Vec<f64> = found.iter().map(|c| c.1).collect();
        let (_, period, v, chi2) = weighted_line(&cycle, &times, &var);
        let v = v * inflation(chi2, found.len(), &mut warnings);
        Ok(PeriodEstimate {
            period,
            period_sigma: v.sqrt(),
            crossings: times,
            warnings,
        })
    }

    /// The peaks of the record: local maxima whose prominence is at least five noise
    /// levels, at least 0.7 of the spectrum's period apart (the highest kept first), each
    /// located by a least-squares fit of a damped cosine (with a constant) over the
    /// period around it, at the fit's maximum. Noise cannot add a peak (its prominence
    /// would have to exceed five noise levels, and then stand out of the local fit), and noise-free records give the peaks of a
    /// damped sinusoid to 1e-9 relative.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::measured::{Noise, Preparation, Record};
    /// let t: Vec<f64> = (0..400).map(|i| i as f64 / 40.0).collect();
    /// let mut x: Vec<f64> = t.iter().map(|t| (-0.1 * t).exp() * (6.0 * t).cos()).collect();
    /// Noise::seeded(5).add_gaussian(&mut x, 0.05)?;
    /// let peaks = Record::prepare(&t, &x, &Preparation::default())?.peaks()?;
    /// assert!(peaks.len() >= 8 && peaks.len() <= 10); // 9.5 cycles; the first at t = 0
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn peaks(&self) -> Result<Vec<PeakEstimate>> {
        let s = self.spectrum_estimate()?;
        let wd = 2.0 * PI / s.damped_period;
        let sigma = s.damping_ratio.map_or(0.0, |z| z * s.natural_frequency);
        Ok(self.peaks_with(wd, sigma))
    }

    fn peaks_with(&self, wd: f64, sigma: f64) -> Vec<PeakEstimate> {
        let (t, x) = (&self.time[..], &self.signal[..]);
        let n = x.len();
        let floor = self.hysteresis();
        let spacing = 0.7 * 2.0 * PI / wd;
        let mut candidates: Vec<(usize, f64)> = (1..n - 1)
            .filter(|&i| x[i] > x[i - 1] && x[i] >= x[i + 1])
            .map(|i| (i, prominence(x, i)))
            .filter(|&(_, p)| p >= floor)
            .collect();
        candidates.sort_by(|a, b| x[b.0].total_cmp(&x[a.0]));
        let mut kept: Vec<(usize, f64)> = Vec::new();
        for c in candidates {
            if kept.iter().all(|k| (t[k.0] - t[c.0]).abs() >= spacing) {
                kept.push(c);
            }
        }
        kept.sort_by_key(|k| k.0);
        kept.iter()
            .filter_map(|&(i, p)| self.refine(i, p, wd, sigma))
            .collect()
    }

    /// A peak near sample `i`: the damped cosine fitted over the period around it, moved
    /// to centre on its crest and fitted again, then its maximum.
    fn refine(&self, i: usize, prominence: f64, wd: f64, sigma: f64) -> Option<PeakEstimate> {
        let (t, x) = (&self.time[..], &self.signal[..]);
        let half = PI / wd;
        let mut centre = t[i];
        let mut local = Local::fit(t, x, centre, half, wd, sigma)?;
        for _ in 0..2 {
            let shift = local.phase() / wd;
            if shift.abs() > half {
                return None;
            }
            centre += shift;
            local = Local::fit(t, x, centre, half, wd, sigma)?;
        }
        let r = local.amplitude();
        let (v_r, v_phase) = local.variances();
        let tau = (local.phase() - (sigma / wd).atan()) / wd;
        let height = r * (-sigma * tau).exp() * wd / wd.hypot(sigma);
        let n2 = self.noise * self.noise;
        Some(PeakEstimate {
            time: centre + tau,
            time_sigma: (n2 * v_phase).sqrt() / wd,
            value: height + local.c,
            height,
            height_sigma: height / r * (n2 * v_r).sqrt(),
            prominence,
            index: i,
        })
    }

    /// The logarithmic decrement over the record's cycles, from its [peaks](Self::peaks):
    /// the decay rate σ = ζ ωn is the weighted least-squares slope of the logarithm of the
    /// peak heights (above the fitted local mean, so an offset left in the record
    /// cancels) against the peak times, each weighted by its variance from the noise,
    /// and the damped period the weighted slope of the peak times against their cycle
    /// number; the decrement over n cycles is `δ = σ Td`, ζ = δ / sqrt(4π² + δ²). The
    /// peaks are refitted with the estimate until it settles.
    ///
    /// Uncertainty: the two regressions' standard errors from the noise, widened by the
    /// residual scatter when that is larger (with a warning when it is more than twice);
    /// propagated to ωn and ζ to first order. Peaks whose height is below 5 standard
    /// deviations are left out; 3 peaks (two cycles) are needed, or it is refused.
    /// Noise-free, ζ to 1e-6.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::measured::{Noise, Preparation, Record};
    /// // zeta = 0.03, 10 cycles, 20 samples a cycle, a 10 % offset, 5 % noise.
    /// let (wn, zeta) = (12.0, 0.03);
    /// let wd = wn * (1.0f64 - zeta * zeta).sqrt();
    /// let dt = 2.0 * std::f64::consts::PI / wd / 20.0;
    /// let t: Vec<f64> = (0..200).map(|i| i as f64 * dt).collect();
    /// let mut x: Vec<f64> = t.iter().map(|t| 0.1 + (-zeta * wn * t).exp() * (wd * t).cos()).collect();
    /// Noise::seeded(31).add_gaussian(&mut x, 0.05)?;
    /// let d = Record::prepare(&t, &x, &Preparation::default())?.log_decrement()?;
    /// let z = d.damping_ratio.unwrap();
    /// assert!((z - zeta).abs() < 3.0 * d.damping_ratio_sigma.unwrap());
    /// assert!((z - zeta).abs() < 0.1 * zeta);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn log_decrement(&self) -> Result<DecayEstimate> {
        if let Some(d) = &self.decay {
            return Ok(d.clone());
        }
        let s = self.spectrum_estimate()?;
        let mut wd = 2.0 * PI / s.damped_period;
        let mut sigma = s.damping_ratio.map_or(0.0, |z| z * s.natural_frequency);
        let mut result = None;
        for _ in 0..6 {
            let peaks: Vec<PeakEstimate> = self
                .peaks_with(wd, sigma)
                .into_iter()
                .filter(|p| p.height > 5.0 * p.height_sigma)
                .collect();
            if peaks.len() < 3 {
                return Err(Error::TooFewFeatures {
                    what: "the logarithmic decrement",
                    feature: "peaks standing five standard deviations above the noise",
                    found: peaks.len(),
                    needed: 3,
                    hint: "record at least two cycles whose swings are well above the noise (the noise level is estimated from the record's spectrum)",
                });
            }
            let mut warnings = self.warnings.clone();
            let times: Vec<f64> = peaks.iter().map(|p| p.time).collect();
            let logs: Vec<f64> = peaks.iter().map(|p| p.height.ln()).collect();
            let v_log: Vec<f64> = peaks
                .iter()
                .map(|p| (p.height_sigma / p.height).powi(2).max(1e-30))
                .collect();
            let (_, slope, v_slope, chi_a) = weighted_line(&times, &logs, &v_log);
            let v_slope = v_slope * inflation(chi_a, peaks.len(), &mut warnings);
            let cycle: Vec<f64> = times
                .iter()
                .map(|s| ((s - times[0]) * wd / (2.0 * PI)).round())
                .collect();
            let v_t: Vec<f64> = peaks
                .iter()
                .map(|p| p.time_sigma.powi(2).max(1e-30))
                .collect();
            let (_, td, v_td, chi_t) = weighted_line(&cycle, &times, &v_t);
            let v_td = v_td * inflation(chi_t, peaks.len(), &mut warnings);
            if !(td.is_finite() && td > 0.0 && slope.is_finite() && v_td.is_finite()) {
                return Err(Error::TooFewFeatures {
                    what: "the logarithmic decrement",
                    feature: "peaks one period apart",
                    found: 0,
                    needed: 3,
                    hint: "the peaks found are not a decaying oscillation; check the record's plot",
                });
            }
            let (new_wd, new_sigma) = (2.0 * PI / td, -slope);
            let v_wd = (2.0 * PI / (td * td)).powi(2) * v_td;
            let settled =
                (new_wd - wd).abs() <= 1e-13 * wd && (new_sigma - sigma).abs() <= 1e-13 * wd;
            (wd, sigma) = (new_wd, new_sigma);
            let mut e = DecayEstimate::from_rates(
                Method::LogDecrement,
                wd,
                sigma,
                [v_wd, v_slope, 0.0],
                true,
            );
            e.peaks = peaks;
            e.warnings = warnings;
            result = Some(e);
            if settled {
                break;
            }
        }
        Ok(result.expect("at least one pass"))
    }

    /// The damped-sinusoid fit of the record (less its offset), from the first guess of
    /// the log decrement (or the spectrum) when it has one, as a [`DecayEstimate`] with
    /// the fit's standard errors; the fit itself is returned beside it.
    pub fn fit(&self) -> Result<(DecayEstimate, DampedSinusoidFit)> {
        let (t, x) = (&self.time[..], &self.signal[..]);
        let guess = self
            .log_decrement()
            .or_else(|_| self.spectrum_estimate())
            .ok();
        let fit = match guess {
            Some(g) => fit_damped_sinusoid_from(
                t,
                x,
                &DampedSinusoid {
                    amplitude: 1.0,
                    natural_frequency: g.natural_frequency,
                    damping_ratio: g.damping_ratio.unwrap_or(0.0),
                    phase: 0.0,
                    offset: 0.0,
                    start: t[0],
                },
            )?,
            None => fit_damped_sinusoid(t, x)?,
        };
        let p = &fit.parameters;
        let (wn, z) = (p.natural_frequency, p.damping_ratio);
        let c = &fit.covariance;
        let (v_wn, v_z, c_nz) = (c[(1, 1)], c[(2, 2)], c[(1, 2)]);
        let root = (1.0 - z * z).sqrt();
        let td = 2.0 * PI / (wn * root);
        // dTd/dωn = -Td/ωn, dTd/dζ = Td ζ / (1 - ζ²).
        let (a, b) = (-td / wn, td * z / (root * root));
        let v_td = (a * a * v_wn + b * b * v_z + 2.0 * a * b * c_nz).max(0.0);
        let mut warnings = self.warnings.clone();
        warnings.retain(|w| !matches!(w, Warning::NotExponential { .. }));
        let e = DecayEstimate {
            method: Method::Fit,
            damped_period: td,
            damped_period_sigma: v_td.sqrt(),
            natural_frequency: wn,
            natural_frequency_sigma: fit.standard_errors.natural_frequency,
            damping_ratio: Some(z),
            damping_ratio_sigma: Some(fit.standard_errors.damping_ratio),
            peaks: Vec::new(),
            warnings,
        };
        Ok((e, fit))
    }
}

/// The peak and half-power half-width the spectrum search finds on the damped sinusoid
/// `(ωd, σ)` whose amplitude, phase and constant fit `x` best (linear least squares).
fn synthetic(t: &[f64], x: &[f64], bin: f64, wd: f64, sigma: f64) -> Option<(f64, Option<f64>)> {
    let model = Local::fit(t, x, t[0], f64::INFINITY, wd, sigma)?;
    let values: Vec<f64> = t
        .iter()
        .map(|&s| {
            let tau = s - t[0];
            let (sn, cs) = (wd * tau).sin_cos();
            (-sigma * tau).exp() * (model.a * cs + model.b * sn) + model.c
        })
        .collect();
    let (p, points) = spectral_points(&Dtft::new(t, &values), wd, bin, 3).ok()?;
    Some((p, points.map(|(a, b)| (b - a) / 2.0)))
}

/// The spectrum's damped frequency and decay rate corrected for the method's own bias
/// (leakage from negative frequencies, the record's ends, sampling): the `(ωd, σ)` whose
/// damped sinusoid gives the spectrum search the peak and half-width measured, by
/// Newton's method with a finite-difference Jacobian. `raw_sigma` is the half-width
/// measured (`None` when the damping is not resolved; `sigma` is then held). Returns
/// the estimate, the Jacobian of the search at it, `∂(peak, width) / ∂(ωd, σ)`, and
/// whether the correction succeeded (else the uncorrected estimate).
fn unbias(
    t: &[f64],
    x: &[f64],
    bin: f64,
    peak: f64,
    raw_sigma: Option<f64>,
    sigma: f64,
) -> (f64, f64, [[f64; 2]; 2], bool) {
    let (mut wd, mut sigma) = (peak, sigma);
    let mut jacobian = [[1.0, 0.0], [0.0, 1.0]];
    let both = raw_sigma.is_some();
    for _ in 0..6 {
        let Some((p0, w0)) = synthetic(t, x, bin, wd, sigma) else {
            break;
        };
        let h = 1e-5 * wd;
        let Some((p1, w1)) = synthetic(t, x, bin, wd + h, sigma) else {
            break;
        };
        jacobian[0][0] = (p1 - p0) / h;
        let f0 = p0 - peak;
        let (step_wd, step_sigma) = match (both, raw_sigma, w0, w1) {
            (true, Some(raw), Some(w0), Some(w1)) => {
                let Some((p2, Some(w2))) = synthetic(t, x, bin, wd, sigma + h) else {
                    break;
                };
                jacobian = [
                    [(p1 - p0) / h, (p2 - p0) / h],
                    [(w1 - w0) / h, (w2 - w0) / h],
                ];
                let f1 = w0 - raw;
                let [[a, b], [c, d]] = jacobian;
                let det = a * d - b * c;
                if det == 0.0 {
                    break;
                }
                ((d * f0 - b * f1) / det, (a * f1 - c * f0) / det)
            }
            _ => (f0 / jacobian[0][0], 0.0),
        };
        // A correction is a fraction of a bin; larger steps mean the search has lost the
        // peak (keep the uncorrected estimate then, at a cost in its uncertainty).
        let limit = 0.5 * bin;
        wd -= step_wd.clamp(-limit, limit);
        sigma -= step_sigma.clamp(-limit, limit);
        if !(wd.is_finite() && sigma.is_finite()) || (wd - peak).abs() > 2.0 * bin {
            return (
                peak,
                raw_sigma.unwrap_or(0.0),
                [[1.0, 0.0], [0.0, 1.0]],
                false,
            );
        }
        if step_wd.abs() <= 1e-11 * wd && step_sigma.abs() <= 1e-11 * wd {
            break;
        }
    }
    (wd, sigma, jacobian, true)
}

fn too_few_cycles(what: &'static str, record: &Record, needed: usize) -> Error {
    let cycles = record.coarse_frequency * record.span() / (2.0 * PI);
    Error::TooFewFeatures {
        what,
        feature: "cycles",
        found: cycles.floor() as usize,
        needed,
        hint: "record a longer stretch of the oscillation",
    }
}

/// The crossing between sample `k` (above the band) and `i` (below it): the zero of the
/// least-squares line through samples `k..=i`, its variance for the noise `noise`, and
/// the line's slope.
fn crossing(t: &[f64], x: &[f64], k: usize, i: usize, noise: f64) -> (f64, f64, f64) {
    let m = (i - k + 1) as f64;
    let mt = t[k..=i].iter().sum::<f64>() / m;
    let mx = x[k..=i].iter().sum::<f64>() / m;
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for j in k..=i {
        sxx += (t[j] - mt).powi(2);
        sxy += (t[j] - mt) * (x[j] - mx);
    }
    let slope = sxy / sxx;
    let root = (mt - mx / slope).clamp(t[k], t[i]);
    // var(root) = (var(mean) + (root - mt)² var(slope)) / slope².
    let v = noise * noise * (1.0 / m + (root - mt).powi(2) / sxx) / (slope * slope);
    // A straight line through a curve: off by up to |x''| L² / 8 / |x'| over the span L
    // (at least one step), counted as a uniform error of that half-width.
    let (a, b) = (k.max(1) - 1, (i + 1).min(x.len() - 1));
    let dt = (t[b] - t[a]) / (b - a) as f64;
    let curvature = if b >= a + 2 {
        ((x[b] - x[b - 1]) - (x[a + 1] - x[a])) / ((b - a - 1) as f64 * dt * dt)
    } else {
        0.0
    };
    let span = (t[i] - t[k]).max(dt);
    let bound = curvature.abs() * span * span / 8.0 / slope.abs();
    (root, v + bound * bound / 3.0, slope)
}

/// The prominence of the local maximum at `i`: its height above the higher of the lowest
/// samples on either side before a sample higher than it (or the record's end).
fn prominence(x: &[f64], i: usize) -> f64 {
    let mut left = x[i];
    for j in (0..i).rev() {
        if x[j] > x[i] {
            break;
        }
        left = left.min(x[j]);
    }
    let mut right = x[i];
    for &v in &x[i + 1..] {
        if v > x[i] {
            break;
        }
        right = right.min(v);
    }
    x[i] - left.max(right)
}

/// Every estimate of a free decay, side by side: what `resonance fit` prints.
#[derive(Debug)]
pub struct Analysis {
    /// The prepared record (its offset, drift, noise level and warnings).
    pub record: Record,
    /// The damped-sinusoid fit, or why it was refused.
    pub fit: Result<DecayEstimate>,
    /// The fitted curve, for plotting (on the record less its offset and drift).
    pub fitted: Option<DampedSinusoidFit>,
    /// The logarithmic decrement, or why it was refused.
    pub log_decrement: Result<DecayEstimate>,
    /// The spectrum's estimate, or why it was refused.
    pub spectrum: Result<DecayEstimate>,
    /// The period from zero crossings with hysteresis, or why it was refused.
    pub crossings: Result<PeriodEstimate>,
}

/// Every estimate of the free decay `(time, signal)`, prepared as `preparation` says:
/// the fit, the logarithmic decrement, the spectrum and the crossings, each with its
/// uncertainty or the reason it was refused. The record itself must be usable (8 samples,
/// evenly spaced or resampled), or the error says why.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::{analyse, read_csv, Preparation};
/// let data = read_csv(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/data/pendulum_decay.csv"))?;
/// let a = analyse(data.time(), data.column("angle")?, &Preparation::default())?;
/// let fit = a.fit?;
/// assert!((fit.damping_ratio.unwrap() - 0.03).abs() < 3.0 * fit.damping_ratio_sigma.unwrap());
/// assert!((a.record.offset - 0.01).abs() < 0.005);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn analyse(time: &[f64], signal: &[f64], preparation: &Preparation) -> Result<Analysis> {
    let record = Record::prepare(time, signal, preparation)?;
    let (fit, fitted) = match record.fit() {
        Ok((e, f)) => (Ok(e), Some(f)),
        Err(e) => (Err(e), None),
    };
    Ok(Analysis {
        log_decrement: record.log_decrement(),
        spectrum: record.spectrum_estimate(),
        crossings: record.period_from_crossings(),
        fit,
        fitted,
        record,
    })
}
