//! A least-squares fit of a damped sinusoid, `x(t) = A e^(-ζ ωn τ) cos(ωd τ - φ) + c`
//! with `τ = t - t0` from the first sample and `ωd = ωn sqrt(1 - ζ²)`, by
//! Levenberg-Marquardt, with standard errors.
//!
//! The fit works in the parameters `(a, b, σ, ωd, c)` of `e^(-σ τ) (a cos ωd τ + b sin
//! ωd τ) + c`, in which the model is smooth and has no phase wrap, and maps them (and
//! their covariance, through the Jacobian of the map) to amplitude, natural frequency,
//! damping ratio, phase and offset. A small solver of our own on nalgebra is enough for
//! five parameters with an analytic Jacobian and avoids a dependency; it is Marquardt's
//! scaled damping with Nielsen's update of the damping factor.
//!
//! The first guess comes from the signal: the offset from its mean, the damped frequency
//! from its interpolated zero crossings about the mean, σ from the logarithmic
//! decrement, and `a`, `b`, `c` by linear least squares for that frequency and decay.

use std::f64::consts::PI;

use nalgebra::{DMatrix, Matrix3, Matrix5, Vector3, Vector5};

use super::peaks::decrement_of_peaks;
use super::period::crossing_period;
use super::signal;
use crate::error::{Error, Result};

/// A damped sinusoid `x(t) = A e^(-ζ ωn (t - t0)) cos(ωd (t - t0) - φ) + c`,
/// `ωd = ωn sqrt(1 - ζ²)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DampedSinusoid {
    /// The amplitude A at `start`, in the signal's unit (zero or positive).
    pub amplitude: f64,
    /// The undamped natural frequency ωn in rad/s.
    pub natural_frequency: f64,
    /// The damping ratio ζ (below 1; negative for a growing oscillation).
    pub damping_ratio: f64,
    /// The phase lag φ in radians, in (-π, π].
    pub phase: f64,
    /// The offset c (the value the decay settles to), in the signal's unit.
    pub offset: f64,
    /// The time t0 the amplitude and phase refer to (the first sample), in seconds.
    pub start: f64,
}

impl DampedSinusoid {
    /// The damped natural frequency `ωd = ωn sqrt(1 - ζ²)` in rad/s.
    pub fn damped_natural_frequency(&self) -> f64 {
        self.natural_frequency * (1.0 - self.damping_ratio.powi(2)).sqrt()
    }

    /// The undamped natural frequency in Hz.
    pub fn natural_frequency_hz(&self) -> f64 {
        self.natural_frequency / (2.0 * PI)
    }

    /// The damped natural frequency in Hz.
    pub fn damped_natural_frequency_hz(&self) -> f64 {
        self.damped_natural_frequency() / (2.0 * PI)
    }

    /// The damped period `2 π / ωd` in seconds.
    pub fn damped_period(&self) -> f64 {
        2.0 * PI / self.damped_natural_frequency()
    }

    /// The value at time `t` (seconds).
    pub fn value(&self, t: f64) -> f64 {
        let tau = t - self.start;
        let sigma = self.damping_ratio * self.natural_frequency;
        self.amplitude
            * (-sigma * tau).exp()
            * (self.damped_natural_frequency() * tau - self.phase).cos()
            + self.offset
    }
}

/// The standard errors of the fitted parameters (one standard deviation each).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitErrors {
    /// Of the amplitude.
    pub amplitude: f64,
    /// Of the natural frequency, in rad/s.
    pub natural_frequency: f64,
    /// Of the damping ratio.
    pub damping_ratio: f64,
    /// Of the phase, in radians.
    pub phase: f64,
    /// Of the offset.
    pub offset: f64,
}

/// A fitted damped sinusoid with its standard errors.
#[derive(Clone, Debug, PartialEq)]
pub struct DampedSinusoidFit {
    /// The parameters that minimize the sum of squared residuals.
    pub parameters: DampedSinusoid,
    /// Their standard errors, from the covariance `s² (Jᵀ J)⁻¹` with the residual variance
    /// `s² = Σ r² / (n - 5)`: valid when the residuals are independent noise of constant
    /// variance and small against the signal.
    pub standard_errors: FitErrors,
    /// The covariance matrix of (amplitude, natural frequency, damping ratio, phase,
    /// offset), in that order.
    pub covariance: DMatrix<f64>,
    /// The root-mean-square residual, in the signal's unit.
    pub rms_residual: f64,
    /// The Levenberg-Marquardt iterations taken.
    pub iterations: usize,
}

impl std::fmt::Display for DampedSinusoidFit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (p, e) = (&self.parameters, &self.standard_errors);
        let tau = 2.0 * PI;
        writeln!(
            f,
            "damped sinusoid fit, x = A exp(-zeta wn (t - {})) cos(wd (t - {}) - phi) + c:",
            p.start, p.start
        )?;
        writeln!(f, "  A     = {:.6e} ± {:.2e}", p.amplitude, e.amplitude)?;
        writeln!(
            f,
            "  wn    = {:.6} ± {:.2e} rad/s  ({:.6} ± {:.2e} Hz)",
            p.natural_frequency,
            e.natural_frequency,
            p.natural_frequency / tau,
            e.natural_frequency / tau
        )?;
        writeln!(
            f,
            "  zeta  = {:.6} ± {:.2e}",
            p.damping_ratio, e.damping_ratio
        )?;
        writeln!(f, "  phi   = {:.6} ± {:.2e} rad", p.phase, e.phase)?;
        writeln!(f, "  c     = {:.6e} ± {:.2e}", p.offset, e.offset)?;
        write!(
            f,
            "  rms residual {:.3e}, {} iterations",
            self.rms_residual, self.iterations
        )
    }
}

/// Fits a damped sinusoid to `(time, signal)` by least squares, from a first guess taken
/// from the signal (see the module notes); the record needs at least two cycles.
///
/// Noise-free data of the model are fitted to rounding; with independent noise of
/// standard deviation s the standard errors shrink as `s / sqrt(n)`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::{fit_damped_sinusoid, Noise};
/// let t: Vec<f64> = (0..1000).map(|i| i as f64 / 200.0).collect();
/// let mut x: Vec<f64> = t.iter().map(|t| 2.0 * (-0.3 * t).exp() * (6.0 * t).cos() + 0.5).collect();
/// Noise::seeded(7).add_gaussian(&mut x, 0.01)?;
/// let fit = fit_damped_sinusoid(&t, &x)?;
/// let (p, e) = (fit.parameters, fit.standard_errors);
/// assert!((p.damped_natural_frequency() - 6.0).abs() < 3.0 * e.natural_frequency + 1e-3);
/// assert!((p.offset - 0.5).abs() < 3.0 * e.offset);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn fit_damped_sinusoid(time: &[f64], signal: &[f64]) -> Result<DampedSinusoidFit> {
    check(time, signal)?;
    let mean = signal.iter().sum::<f64>() / signal.len() as f64;
    let centred: Vec<f64> = signal.iter().map(|x| x - mean).collect();
    let Some(period) = crossing_period(time, &centred) else {
        return Err(Error::TooFewFeatures {
            what: "the damped-sinusoid fit's first guess",
            feature: "downward crossings of the mean",
            found: 0,
            needed: 2,
            hint: "record at least two cycles, or give a first guess with fit_damped_sinusoid_from",
        });
    };
    let sigma = decrement_of_peaks(time, &centred)
        .map(|d| d.decrement / period)
        .ok()
        .filter(|s| s.is_finite())
        .unwrap_or(0.0);
    fit_from(time, signal, sigma, 2.0 * PI / period)
}

/// [`fit_damped_sinusoid`] from the natural frequency and damping ratio of `guess` (its
/// amplitude, phase and offset follow by linear least squares), for a record too short
/// or too distorted for the automatic first guess.
pub fn fit_damped_sinusoid_from(
    time: &[f64],
    signal: &[f64],
    guess: &DampedSinusoid,
) -> Result<DampedSinusoidFit> {
    check(time, signal)?;
    let wd = guess.damped_natural_frequency();
    if !(wd.is_finite() && wd > 0.0) {
        return Err(Error::FitFailed {
            what: "damped sinusoid",
            why: format!("the first guess has no damped frequency (natural frequency {} rad/s, damping ratio {}); guess a positive natural frequency and a damping ratio below 1", guess.natural_frequency, guess.damping_ratio),
        });
    }
    fit_from(
        time,
        signal,
        guess.damping_ratio * guess.natural_frequency,
        wd,
    )
}

fn check(time: &[f64], signal: &[f64]) -> Result<()> {
    signal::check(time, signal)?;
    signal::at_least("the damped-sinusoid fit", signal.len(), 6)
}

/// The model and its Jacobian in `p = (a, b, σ, ωd, c)`. The normal equations are
/// accumulated row by row (5 x 5), never as an n x 5 matrix.
struct Model<'a> {
    tau: Vec<f64>,
    y: &'a [f64],
}

impl Model<'_> {
    /// Half the sum of squared residuals.
    fn cost(&self, p: &Vector5<f64>) -> f64 {
        let mut sum = 0.0;
        for (&t, &y) in self.tau.iter().zip(self.y) {
            let (s, c) = (p[3] * t).sin_cos();
            let r = (-p[2] * t).exp() * (p[0] * c + p[1] * s) + p[4] - y;
            sum += r * r;
        }
        0.5 * sum
    }

    /// `(Jᵀ J, Jᵀ r, cost)` at `p`.
    fn normal_equations(&self, p: &Vector5<f64>) -> (Matrix5<f64>, Vector5<f64>, f64) {
        let mut h = [[0.0f64; 5]; 5];
        let mut g = [0.0f64; 5];
        let mut sum = 0.0;
        for (&t, &y) in self.tau.iter().zip(self.y) {
            let e = (-p[2] * t).exp();
            let (s, c) = (p[3] * t).sin_cos();
            let oscillation = p[0] * c + p[1] * s;
            let r = e * oscillation + p[4] - y;
            let j = [
                e * c,
                e * s,
                -t * e * oscillation,
                t * e * (p[1] * c - p[0] * s),
                1.0,
            ];
            for a in 0..5 {
                g[a] += j[a] * r;
                for b in a..5 {
                    h[a][b] += j[a] * j[b];
                }
            }
            sum += r * r;
        }
        let h = Matrix5::from_fn(|a, b| if a <= b { h[a][b] } else { h[b][a] });
        (h, Vector5::from_column_slice(&g), 0.5 * sum)
    }

    /// `a`, `b`, `c` by linear least squares for fixed σ and ωd.
    fn linear_part(&self, sigma: f64, wd: f64) -> Option<Vector5<f64>> {
        let mut h = Matrix3::zeros();
        let mut g = Vector3::zeros();
        for (&t, &y) in self.tau.iter().zip(self.y) {
            let e = (-sigma * t).exp();
            let basis = Vector3::new(e * (wd * t).cos(), e * (wd * t).sin(), 1.0);
            h += basis * basis.transpose();
            g += basis * y;
        }
        let coefficients = h.lu().solve(&g)?;
        Some(Vector5::new(
            coefficients[0],
            coefficients[1],
            sigma,
            wd,
            coefficients[2],
        ))
    }
}

const MAX_ITERATIONS: usize = 500;

fn fit_from(time: &[f64], signal: &[f64], sigma: f64, wd: f64) -> Result<DampedSinusoidFit> {
    let start = time[0];
    let model = Model {
        tau: time.iter().map(|t| t - start).collect(),
        y: signal,
    };
    let failed = |why: String| Error::FitFailed {
        what: "damped sinusoid",
        why,
    };
    let mut p = model.linear_part(sigma, wd).ok_or_else(|| {
        failed("the first guess gives no linear least-squares solution; give a first guess with fit_damped_sinusoid_from".to_string())
    })?;
    let (p, iterations) = levenberg_marquardt(&model, &mut p)
        .ok_or_else(|| failed(format!("{MAX_ITERATIONS} Levenberg-Marquardt iterations did not settle; the signal may not be a damped sinusoid (check its plot), or give a first guess with fit_damped_sinusoid_from")))?;
    let mut p = p;
    if p[3] < 0.0 {
        // cos(-w t) = cos(w t), sin(-w t) = -sin(w t).
        p[3] = -p[3];
        p[1] = -p[1];
    }
    if p[3] == 0.0 {
        return Err(failed(
            "the best fit does not oscillate (its damped frequency is 0)".to_string(),
        ));
    }
    let (h, _, cost) = model.normal_equations(&p);
    let n = signal.len();
    let s2 = 2.0 * cost / (n - 5) as f64;
    let inverse = h.try_inverse().filter(|m| m.iter().all(|x| x.is_finite())).ok_or_else(|| {
        failed("the parameters are not all determined by the data (the record is too short, or the signal has no decay or offset to tell apart); record more cycles".to_string())
    })?;
    let (a, b, sigma, wd, c) = (p[0], p[1], p[2], p[3], p[4]);
    let amplitude = a.hypot(b);
    let wn = sigma.hypot(wd);
    // Rows: d(A, ωn, ζ, φ, c) / d(a, b, σ, ωd, c).
    let (a2, wn3) = (amplitude * amplitude, wn * wn * wn);
    #[rustfmt::skip]
    let g = Matrix5::new(
        a / amplitude, b / amplitude, 0.0, 0.0, 0.0,
        0.0, 0.0, sigma / wn, wd / wn, 0.0,
        0.0, 0.0, wd * wd / wn3, -sigma * wd / wn3, 0.0,
        -b / a2, a / a2, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 1.0,
    );
    let covariance = g * (inverse * s2) * g.transpose();
    let se = |k: usize| covariance[(k, k)].max(0.0).sqrt();
    Ok(DampedSinusoidFit {
        parameters: DampedSinusoid {
            amplitude,
            natural_frequency: wn,
            damping_ratio: sigma / wn,
            phase: b.atan2(a),
            offset: c,
            start,
        },
        standard_errors: FitErrors {
            amplitude: se(0),
            natural_frequency: se(1),
            damping_ratio: se(2),
            phase: se(3),
            offset: se(4),
        },
        covariance: DMatrix::from_fn(5, 5, |r, c| covariance[(r, c)]),
        rms_residual: (2.0 * cost / n as f64).sqrt(),
        iterations,
    })
}

/// Minimizes `|r(p)|² / 2` from `p`; `None` if it has not settled after
/// [`MAX_ITERATIONS`]. Settled means a step below 1e-14 of the parameters, a step that
/// lowers the cost by less than 1e-14 of it, or no step that lowers the cost even with a
/// huge damping factor (the minimum, to rounding).
fn levenberg_marquardt(model: &Model, p: &mut Vector5<f64>) -> Option<(Vector5<f64>, usize)> {
    let mut lambda = 1e-3;
    for iteration in 1..=MAX_ITERATIONS {
        let (h, g, cost) = model.normal_equations(p);
        let diagonal = Vector5::from_fn(|k, _| h[(k, k)].max(1e-300));
        let mut nu = 2.0;
        loop {
            let mut a = h;
            for k in 0..5 {
                a[(k, k)] += lambda * diagonal[k];
            }
            let step = match a.cholesky() {
                Some(ch) => -ch.solve(&g),
                None => {
                    lambda *= nu;
                    nu *= 2.0;
                    if lambda > 1e30 {
                        return Some((*p, iteration));
                    }
                    continue;
                }
            };
            let trial = *p + step;
            let cost_trial = model.cost(&trial);
            let predicted = 0.5 * step.dot(&(diagonal.component_mul(&step) * lambda - g));
            if cost_trial.is_finite() && cost_trial < cost && predicted > 0.0 {
                let rho = (cost - cost_trial) / predicted;
                lambda *= (1.0 - (2.0 * rho - 1.0).powi(3)).max(1.0 / 3.0);
                let small = step
                    .iter()
                    .zip(p.iter())
                    .all(|(d, x)| d.abs() <= 1e-14 * x.abs().max(1e-300));
                let settled = cost - cost_trial <= 1e-14 * cost;
                *p = trial;
                if small || settled || cost_trial == 0.0 {
                    return Some((*p, iteration));
                }
                break;
            }
            lambda *= nu;
            nu *= 2.0;
            if lambda > 1e30 {
                // No step lowers the cost: the minimum, to rounding.
                return Some((*p, iteration));
            }
        }
    }
    None
}
