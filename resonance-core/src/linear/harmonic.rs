//! Forced responses of one degree of freedom to sums of sinusoids, exact in every regime:
//! sinusoidal and periodic (Fourier series) forcing, base excitation, rotating unbalance.
//!
//! ```text
//! m x'' + c x' + k x = F(t),    F(t) = sum_j (A_j cos(w_j t) + B_j sin(w_j t))
//! base excitation:  m x'' + c (x' - y') + k (x - y) = 0,  i.e.  F = c y' + k y
//! ```
//!
//! The forcing is evaluated at the absolute time `t`; the initial conditions hold at the
//! first sample time. Each harmonic contributes its steady state (the particular solution
//! `Re(X e^(i w t))`, `X = F / (k - m w^2 + i c w)`) and the free response
//! ([`super::exact::sdof_state`]) carries the initial conditions minus those steady states.
//! A harmonic whose frequency is within `1 / duration` of a characteristic root (an
//! undamped or lightly damped resonance, or a constant force with little or no stiffness)
//! has a huge or infinite particular solution; it is instead summed from rest through the
//! divided difference `e^(z tau)[i w, r1, r2]`, which is the `t sin(w t)` growth at an
//! exact undamped resonance, the `F t / c` creep without stiffness, and `F t^2 / 2m`
//! for a free mass, with no cancellation nearby.
//!
//! Contents: the inputs [`Cosine`], [`Sine`], [`Sinusoid`], [`Fourier`] and [`Harmonic`]
//! (one sinusoid), [`ForcingOptions`] (sampling and column names), [`sdof_forced`] (the
//! closed form over `(m, c, k)`), [`fourier_harmonics`] and [`base_forcing`], and the
//! responses behind the forced-response methods of [`SingleDoFLinear`](super::SingleDoFLinear).

use std::sync::Arc;

use nalgebra::Complex;
use resonance_sym::names;

use super::divided::{dd1, dd2, Node};
use super::exact::{sdof_free, sdof_state};
use crate::error::{finite, Error, Result};
use crate::model::Model;
use crate::parameters::Group;
use crate::response::{assemble, column_count, StateHistory};
use crate::sampling::Sampling;
use crate::trajectory::Trajectory;

type C = Complex<f64>;

/// The default name of the forcing column.
pub const FORCING_COLUMN: &str = "forcing_function";
/// The default name of the base displacement column.
pub const DISPLACING_COLUMN: &str = "displacing_function";

/// One sinusoidal term `cosine cos(frequency t) + sine sin(frequency t)`; a frequency of 0
/// is a constant `cosine`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Harmonic {
    /// The angular frequency in rad/s (zero or positive).
    pub frequency: f64,
    /// The coefficient of `cos(frequency t)`, in the forcing's unit (N, N m or m).
    pub cosine: f64,
    /// The coefficient of `sin(frequency t)`, in the forcing's unit.
    pub sine: f64,
}

impl Harmonic {
    /// `cosine cos(frequency t) + sine sin(frequency t)`.
    pub(crate) fn of(frequency: f64, cosine: f64, sine: f64) -> Self {
        Self {
            frequency,
            cosine,
            sine,
        }
    }

    /// The constant `value`.
    pub fn constant(value: f64) -> Self {
        Self::of(0.0, value, 0.0)
    }

    /// The value at time `t` (seconds).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::linear::Harmonic;
    /// let h = Harmonic { frequency: 2.0, cosine: 3.0, sine: 0.0 };
    /// assert_eq!(h.value(0.0), 3.0);
    /// assert_eq!(Harmonic::constant(1.5).value(7.0), 1.5);
    /// ```
    pub fn value(&self, t: f64) -> f64 {
        if self.frequency == 0.0 {
            return self.cosine;
        }
        let (s, c) = (self.frequency * t).sin_cos();
        self.cosine * c + self.sine * s
    }

    /// The time derivative at `t`.
    pub fn rate(&self, t: f64) -> f64 {
        let (s, c) = (self.frequency * t).sin_cos();
        self.frequency * (self.sine * c - self.cosine * s)
    }

    fn is_zero(&self) -> bool {
        self.cosine == 0.0 && self.sine == 0.0
    }
}

/// `amplitude cos(frequency t)`, frequency in rad/s: the original's sinusoidal forcing.
///
/// Named fields and no `Default`, so that neither can be left out or swapped; it converts
/// into a [`Harmonic`] and a [`Forcing`](super::Forcing), for one and many degrees of
/// freedom alike.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let h = Harmonic::from(Cosine { amplitude: 23.0, frequency: 20.0 });
/// assert_eq!((h.frequency, h.cosine, h.sine), (20.0, 23.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cosine {
    /// The amplitude, in the forcing's unit (N, N m or m).
    pub amplitude: f64,
    /// The angular frequency in rad/s.
    pub frequency: f64,
}

/// `amplitude sin(frequency t)`, frequency in rad/s (the original's base motion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sine {
    /// The amplitude, in the forcing's unit (N, N m or m).
    pub amplitude: f64,
    /// The angular frequency in rad/s.
    pub frequency: f64,
}

/// `amplitude cos(frequency t - lag)`: a cosine lagging by `lag` radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sinusoid {
    /// The amplitude, in the forcing's unit.
    pub amplitude: f64,
    /// The angular frequency in rad/s.
    pub frequency: f64,
    /// The lag behind `cos(frequency t)`, in radians.
    pub lag: f64,
}

/// The Fourier series `a0 / 2 + sum_n (a[n-1] cos(n w t) + b[n-1] sin(n w t))`, n = 1..N,
/// with fundamental `frequency` w in rad/s (the original's periodic forcing convention:
/// `a0` is twice the mean). `a` and `b` have one entry per harmonic.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let square = Fourier { a0: 0.0, a: vec![0.0; 3], b: vec![1.0, 0.0, 1.0 / 3.0], frequency: 2.0 };
/// assert_eq!(square.b.len(), 3);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Fourier {
    /// Twice the mean value.
    pub a0: f64,
    /// The cosine coefficients, first harmonic first.
    pub a: Vec<f64>,
    /// The sine coefficients, first harmonic first.
    pub b: Vec<f64>,
    /// The fundamental angular frequency in rad/s.
    pub frequency: f64,
}

impl From<Cosine> for Harmonic {
    fn from(c: Cosine) -> Self {
        Harmonic::of(c.frequency, c.amplitude, 0.0)
    }
}

impl From<Sine> for Harmonic {
    fn from(s: Sine) -> Self {
        Harmonic::of(s.frequency, 0.0, s.amplitude)
    }
}

impl From<Sinusoid> for Harmonic {
    fn from(s: Sinusoid) -> Self {
        let (sin, cos) = s.lag.sin_cos();
        Harmonic::of(s.frequency, s.amplitude * cos, s.amplitude * sin)
    }
}

/// When to sample a forced response and what to call its extra columns.
///
/// A number or a [`Sampling`] converts into it, so the common call stays short:
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::linear::ForcingOptions;
/// use resonance::prelude::*;
/// let mut sys = resonance::systems::mass_spring_damper();
/// let t = sys.sinusoidal_forcing_response(Cosine { amplitude: 1.0, frequency: 5.0 }, 2.0)?;
/// assert_eq!(t.column_names(), ["position", "position_acc", "velocity", "forcing_function"]);
/// let options = ForcingOptions::new(Sampling::until(2.0).at_rate(50.0)).forcing_column("F");
/// let t = sys.sinusoidal_forcing_response(Cosine { amplitude: 1.0, frequency: 5.0 }, options)?;
/// assert_eq!((t.len(), t.column("F")?[0]), (101, 1.0));
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ForcingOptions {
    /// The time grid; the initial conditions hold at its initial time.
    pub sampling: Sampling,
    /// The name of the forcing column (default `forcing_function`).
    pub forcing_column: String,
    /// The name of the base displacement column (default `displacing_function`).
    pub displacing_column: String,
}

impl ForcingOptions {
    /// The default column names on `sampling`.
    pub fn new(sampling: impl Into<Sampling>) -> Self {
        Self {
            sampling: sampling.into(),
            forcing_column: FORCING_COLUMN.to_string(),
            displacing_column: DISPLACING_COLUMN.to_string(),
        }
    }

    /// Names the forcing column `name` (checked when the response runs).
    pub fn forcing_column(mut self, name: &str) -> Self {
        self.forcing_column = name.to_string();
        self
    }

    /// Names the base displacement column `name` (checked when the response runs).
    pub fn displacing_column(mut self, name: &str) -> Self {
        self.displacing_column = name.to_string();
        self
    }
}

impl From<f64> for ForcingOptions {
    fn from(final_time: f64) -> Self {
        Self::new(final_time)
    }
}

impl From<Sampling> for ForcingOptions {
    fn from(sampling: Sampling) -> Self {
        Self::new(sampling)
    }
}

/// A forced motion sampled on a time grid.
#[derive(Clone, Debug, PartialEq)]
pub struct ForcedMotion {
    /// Positions x (the coordinate's unit).
    pub positions: Vec<f64>,
    /// Speeds x' (per second).
    pub speeds: Vec<f64>,
    /// Accelerations x'' (per second squared).
    pub accelerations: Vec<f64>,
    /// The force F(t) (the forcing's unit).
    pub forces: Vec<f64>,
}

/// A [`Fourier`] series as harmonics, checked: `frequency` (w, rad/s) positive and
/// finite, coefficients finite and paired.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::linear::{fourier_harmonics, Fourier, Harmonic};
/// let h = fourier_harmonics(&Fourier { a0: 2.0, a: vec![1.0, 0.0], b: vec![0.0, 3.0], frequency: 5.0 })?;
/// assert_eq!(h, [
///     Harmonic::constant(1.0),
///     Harmonic { frequency: 5.0, cosine: 1.0, sine: 0.0 },
///     Harmonic { frequency: 10.0, cosine: 0.0, sine: 3.0 },
/// ]);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn fourier_harmonics(series: &Fourier) -> Result<Vec<Harmonic>> {
    let Fourier {
        a0,
        a: an,
        b: bn,
        frequency,
    } = series;
    let (a0, frequency) = (*a0, *frequency);
    finite(|| "the argument `a0`".to_string(), a0)?;
    for (name, list) in [("a", an), ("b", bn)] {
        for (i, &v) in list.iter().enumerate() {
            finite(|| format!("the argument `{name}` (element {i})"), v)?;
        }
    }
    positive_frequency("frequency", frequency)?;
    if an.len() != bn.len() {
        return Err(Error::FourierLengths {
            on: None,
            cosine: an.len(),
            sine: bn.len(),
        });
    }
    let mut out = Vec::with_capacity(an.len() + 1);
    if a0 != 0.0 {
        out.push(Harmonic::constant(a0 / 2.0));
    }
    for (n, (&a, &b)) in an.iter().zip(bn).enumerate() {
        out.push(Harmonic::of((n + 1) as f64 * frequency, a, b));
    }
    Ok(out)
}

/// The force `c y' + k y` that a base motion `y = sum of harmonics` applies through a
/// spring `k` and damper `c` in parallel: each `A cos + B sin` of the base becomes
/// `(k A + c w B) cos + (k B - c w A) sin`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::linear::{base_forcing, Harmonic};
/// // y = 0.05 sin(3 t) through c = 10, k = 1000: F = 1.5 cos(3 t) + 50 sin(3 t).
/// let f = base_forcing(10.0, 1000.0, &[Harmonic { frequency: 3.0, cosine: 0.0, sine: 0.05 }]);
/// assert!((f[0].cosine - 1.5).abs() < 1e-15 && (f[0].sine - 50.0).abs() < 1e-12);
/// ```
pub fn base_forcing(c: f64, k: f64, base: &[Harmonic]) -> Vec<Harmonic> {
    base.iter()
        .map(|h| {
            let cw = c * h.frequency;
            Harmonic::of(
                h.frequency,
                k * h.cosine + cw * h.sine,
                k * h.sine - cw * h.cosine,
            )
        })
        .collect()
}

/// The exact response of `m x'' + c x' + k x = sum of harmonics` on `times`, with
/// x = x0 and x' = v0 at `times[0]`, in any regime (c and k of any sign).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::linear::{sdof_forced, Harmonic};
/// // Undamped resonance from rest: x = F0 / (2 m w) t sin(w t).
/// let times: Vec<f64> = (0..=1000).map(|i| i as f64 * 0.01).collect();
/// let f = sdof_forced(1.0, 0.0, 100.0, 0.0, 0.0, &[Harmonic { frequency: 10.0, cosine: 2.0, sine: 0.0 }], &times)?;
/// let t = times[1000];
/// assert!((f.positions[1000] - 0.1 * t * (10.0 * t).sin()).abs() < 1e-14);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn sdof_forced(
    m: f64,
    c: f64,
    k: f64,
    x0: f64,
    v0: f64,
    harmonics: &[Harmonic],
    times: &[f64],
) -> Result<ForcedMotion> {
    check_coefficients(m, c, k)?;
    finite(|| "the initial position".to_string(), x0)?;
    finite(|| "the initial speed".to_string(), v0)?;
    for (i, h) in harmonics.iter().enumerate() {
        finite(
            || format!("the cosine coefficient of harmonic {i}"),
            h.cosine,
        )?;
        finite(|| format!("the sine coefficient of harmonic {i}"), h.sine)?;
        non_negative_frequency(&format!("harmonics[{i}].frequency"), h.frequency)?;
    }
    for &t in times {
        finite(|| "a sample time".to_string(), t)?;
    }
    let (sigma, kappa) = (c / (2.0 * m), k / m);
    let (r1, r2) = roots(sigma, kappa);
    let t0 = times.first().copied().unwrap_or(0.0);
    let span = times.iter().fold(0.0_f64, |s, &t| s.max((t - t0).abs()));

    // Steady states (x amplitude X) and from-rest resonant terms (g = F e^(i w t0) / m).
    let mut steady: Vec<(Harmonic, C)> = Vec::new();
    let mut resonant: Vec<(Harmonic, C)> = Vec::new();
    let (mut xh0, mut vh0) = (x0, v0);
    for h in harmonics.iter().filter(|h| !h.is_zero()) {
        let w = h.frequency;
        let force = C::new(h.cosine, -h.sine); // A cos + B sin = Re(F e^(i w t))
        let iw = C::new(0.0, w);
        let closeness = (iw - r1).norm().min((iw - r2).norm()) * span;
        if closeness > 1.0 {
            let x = force / C::new(k - m * w * w, c * w);
            let e = phasor(w, t0);
            xh0 -= (x * e).re;
            vh0 -= (iw * x * e).re;
            steady.push((*h, x));
        } else {
            resonant.push((*h, force * phasor(w, t0) / m));
        }
    }

    let n = times.len();
    // The free part carries the initial conditions minus the steady states; on an even
    // grid it comes from the blocked closed form, elsewhere sample by sample.
    let uniform = is_uniform(times);
    let (mut positions, mut speeds) = if uniform {
        let [x, v, _] = sdof_free(m, c, k, xh0, vh0, times);
        (x, v)
    } else {
        times
            .iter()
            .map(|&t| sdof_state(sigma, kappa, xh0, vh0, t - t0))
            .unzip()
    };
    // The force column is evaluated directly, so it is F(t) to the last bit.
    let mut forces: Vec<f64> = times
        .iter()
        .map(|&t| steady.iter().map(|(h, _)| h.value(t)).sum())
        .collect();
    for (h, amplitude) in &steady {
        for_each_phasor(h.frequency, times, uniform, |i, e| {
            let xe = amplitude * e;
            positions[i] += xe.re;
            speeds[i] -= h.frequency * xe.im;
        });
    }
    if !resonant.is_empty() {
        for (i, &t) in times.iter().enumerate() {
            let tau = t - t0;
            // The roots' nodes, shared by every resonant term (a complex pair's second
            // exponential is the conjugate of the first), and the impulse response
            // e^(z tau)[r1, r2].
            let n1 = Node::new(r1 * tau);
            let n2 = if r1.im != 0.0 && r2 == r1.conj() {
                Node {
                    w: r2 * tau,
                    e: n1.e.conj(),
                }
            } else {
                Node::new(r2 * tau)
            };
            let impulse = (dd1(&n1, &n2) * tau).re;
            for (h, g) in &resonant {
                let iw = C::new(0.0, h.frequency);
                let forcing_node = Node {
                    w: iw * tau,
                    e: phasor(h.frequency, tau),
                };
                let e2 = dd2(&forcing_node, &n1, &n2) * (tau * tau);
                positions[i] += (g * e2).re;
                speeds[i] += (g * (iw * e2 + impulse)).re;
                let e = phasor(h.frequency, t);
                forces[i] += h.cosine * e.re + h.sine * e.im;
            }
        }
    }
    let accelerations = (0..n)
        .map(|i| forces[i] / m - 2.0 * sigma * speeds[i] - kappa * positions[i])
        .collect();
    let out = ForcedMotion {
        positions,
        speeds,
        accelerations,
        forces,
    };
    for (what, values) in [
        ("position", &out.positions),
        ("speed", &out.speeds),
        ("acceleration", &out.accelerations),
    ] {
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(Error::Overflow {
                what: what.to_string(),
                value: values[i],
                time: times[i],
            });
        }
    }
    Ok(out)
}

/// Samples per block of the phasor recurrence (as in [`super::exact::sdof_free`]).
const BLOCK: usize = 64;

/// Whether `times` are evenly spaced to rounding, so block recurrences apply.
fn is_uniform(times: &[f64]) -> bool {
    let n = times.len();
    if n < 3 {
        return true;
    }
    let (t0, h) = (times[0], (times[n - 1] - times[0]) / (n - 1) as f64);
    let tolerance = 1e-12 * (t0.abs() + times[n - 1].abs() + h.abs());
    times
        .iter()
        .enumerate()
        .all(|(i, &t)| (t - (t0 + h * i as f64)).abs() <= tolerance)
}

/// Calls `f(i, e^(i w t_i))` for every sample. On an even grid each block of samples
/// starts from the phasor at its own time and multiplies by e^(i w j h), computed once,
/// so no rounding is carried from block to block and most samples cost one complex
/// product instead of a sine and a cosine.
fn for_each_phasor(w: f64, times: &[f64], uniform: bool, mut f: impl FnMut(usize, C)) {
    let n = times.len();
    if !uniform || n < 2 {
        for (i, &t) in times.iter().enumerate() {
            f(i, phasor(w, t));
        }
        return;
    }
    let h = (times[n - 1] - times[0]) / (n - 1) as f64;
    let steps: Vec<C> = (0..BLOCK.min(n)).map(|j| phasor(w, j as f64 * h)).collect();
    for start in (0..n).step_by(BLOCK) {
        let anchor = phasor(w, times[start]);
        for (j, step) in steps[..BLOCK.min(n - start)].iter().enumerate() {
            f(start + j, anchor * step);
        }
    }
}

/// `e^(i w t)`, exactly 1 for a constant term.
fn phasor(w: f64, t: f64) -> C {
    if w == 0.0 {
        return C::new(1.0, 0.0);
    }
    let (s, c) = (w * t).sin_cos();
    C::new(c, s)
}

/// The roots r1, r2 of `r^2 + 2 sigma r + kappa = 0`, the one that would cancel formed
/// from the product `kappa`.
fn roots(sigma: f64, kappa: f64) -> (C, C) {
    let d = kappa - sigma * sigma;
    if d > 0.0 {
        let w = d.sqrt();
        return (C::new(-sigma, w), C::new(-sigma, -w));
    }
    let w = (-d).sqrt();
    let big = if sigma > 0.0 { -sigma - w } else { -sigma + w };
    let small = if big == 0.0 { 0.0 } else { kappa / big };
    (C::new(small, 0.0), C::new(big, 0.0))
}

pub(crate) fn check_coefficients(m: f64, c: f64, k: f64) -> Result<()> {
    finite(|| "the mass".to_string(), m)?;
    finite(|| "the damping".to_string(), c)?;
    finite(|| "the stiffness".to_string(), k)?;
    if m <= 0.0 {
        return Err(Error::NonPositiveMass {
            value: m,
            row: None,
        });
    }
    Ok(())
}

pub(crate) fn positive_frequency(argument: &str, value: f64) -> Result<f64> {
    finite(|| format!("the argument `{argument}`"), value)?;
    if value <= 0.0 {
        return Err(Error::BadFrequency {
            argument: argument.to_string(),
            value,
            unit: " rad/s",
            requirement: "positive: it is the fundamental angular frequency, whose period 2 pi / w the series repeats with",
        });
    }
    Ok(value)
}

pub(crate) fn non_negative_frequency(argument: &str, value: f64) -> Result<f64> {
    finite(|| format!("the argument `{argument}`"), value)?;
    if value < 0.0 {
        return Err(Error::BadFrequency {
            argument: argument.to_string(),
            value,
            unit: " rad/s",
            requirement:
                "zero or positive (an angular frequency; cos(-w t) = cos(w t), so drop the sign)",
        });
    }
    Ok(value)
}

pub(crate) fn non_negative(
    argument: &'static str,
    value: f64,
    meaning: &'static str,
) -> Result<f64> {
    finite(|| format!("the argument `{argument}`"), value)?;
    if value < 0.0 {
        return Err(Error::NegativeArgument {
            argument,
            value,
            meaning,
        });
    }
    Ok(value)
}

/// What a forced response adds besides the force column.
pub(crate) enum Extra<'a> {
    Force,
    /// The base motion, shown as the displacing column.
    Base(&'a [Harmonic]),
}

/// Checks a single sinusoid given by a student (its amplitude and frequency).
pub(crate) fn check_sinusoid(h: &Harmonic, positive: bool) -> Result<()> {
    finite(|| "the argument `amplitude`".to_string(), h.cosine)?;
    finite(|| "the argument `amplitude`".to_string(), h.sine)?;
    if positive {
        positive_frequency("frequency", h.frequency)?;
    } else {
        non_negative_frequency("frequency", h.frequency)?;
    }
    Ok(())
}

/// The rotating unbalance force `m0 e w^2 cos(w t)`, checked.
pub(crate) fn unbalance(
    unbalance_mass: f64,
    eccentricity: f64,
    frequency: f64,
) -> Result<Harmonic> {
    non_negative("unbalance_mass", unbalance_mass, "a mass in kg")?;
    non_negative("eccentricity", eccentricity, "a distance in m")?;
    non_negative_frequency("frequency", frequency)?;
    let amplitude = unbalance_mass * eccentricity * frequency * frequency;
    Ok(Harmonic::of(frequency, amplitude, 0.0))
}

/// The response of a one-DoF model to the base motion `base` through its spring and damper.
pub(crate) fn base_response(
    model: &mut Model,
    base: &[Harmonic],
    options: ForcingOptions,
) -> Result<Arc<Trajectory>> {
    let (_, c, k) = super::single::coefficients(model)?.as_tuple();
    let force = base_forcing(c, k, base);
    forced(model, &force, Extra::Base(base), options)
}

/// The response of a one-DoF model to the sum of `force`, kept as its latest result.
pub(crate) fn forced(
    model: &mut Model,
    force: &[Harmonic],
    extra: Extra<'_>,
    options: ForcingOptions,
) -> Result<Arc<Trajectory>> {
    let (m, c, k) = super::single::coefficients(model)?.as_tuple();
    let p = model.parameters();
    if p.count(Group::Coordinate) == 0 {
        return Err(Error::NoCoordinates);
    }
    let mut taken: Vec<String> = Vec::new();
    for name in p.names(Group::Coordinate) {
        taken.push(name.to_string());
        taken.push(format!("{name}_acc"));
    }
    taken.extend(p.names(Group::Speed).map(str::to_string));
    taken.extend(p.names(Group::Measurement).map(str::to_string));
    check_column(&options.forcing_column, "forcing column", &taken)?;
    let mut extra_columns = 1;
    if let Extra::Base(_) = extra {
        taken.push(options.forcing_column.clone());
        check_column(&options.displacing_column, "displacing column", &taken)?;
        extra_columns += 1;
    }
    options
        .sampling
        .check_size(column_count(p) + extra_columns)?;
    let times = options.sampling.times()?;
    let (x0, v0) = p.state_values();
    let motion = sdof_forced(m, c, k, x0[0], v0[0], force, &times)?;
    let displacement = match extra {
        Extra::Force => None,
        Extra::Base(base) => Some(
            times
                .iter()
                .map(|&t| base.iter().map(|h| h.value(t)).sum())
                .collect::<Vec<f64>>(),
        ),
    };
    let unit = p.coordinate_unit(0);
    let history = StateHistory {
        times,
        coordinates: vec![motion.positions],
        speeds: vec![motion.speeds],
        accelerations: vec![motion.accelerations],
    };
    let mut trajectory = assemble(p, history)?;
    trajectory.push_column(&options.forcing_column, None, motion.forces)?;
    if let Some(y) = displacement {
        trajectory.push_column(&options.displacing_column, unit.as_deref(), y)?;
    }
    Ok(model.keep(trajectory))
}

/// A forcing or displacing column name: an identifier, not `time` nor a reserved suffix,
/// and not the name of another column.
fn check_column(name: &str, what: &'static str, taken: &[String]) -> Result<()> {
    if !names::RESERVED_COLUMNS.contains(&name) {
        names::check_name(name, what)?;
    }
    if taken.iter().any(|t| t == name) {
        return Err(Error::ColumnTaken {
            name: name.to_string(),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_in_every_regime() {
        assert_eq!(roots(0.0, 0.0), (C::new(0.0, 0.0), C::new(0.0, 0.0)));
        assert_eq!(roots(1.0, 0.0), (C::new(0.0, 0.0), C::new(-2.0, 0.0)));
        assert_eq!(roots(-1.0, 0.0), (C::new(0.0, 0.0), C::new(2.0, 0.0)));
        assert_eq!(roots(1.0, 1.0), (C::new(-1.0, 0.0), C::new(-1.0, 0.0)));
        assert_eq!(roots(0.0, 4.0), (C::new(0.0, 2.0), C::new(0.0, -2.0)));
        let (a, b) = roots(0.0, -4.0);
        assert_eq!((a.re * b.re, a.re + b.re), (-4.0, 0.0));
        // Heavily overdamped: the slow root without cancellation.
        let (slow, _) = roots(1e8, 1.0);
        assert!((slow.re + 0.5e-8).abs() < 1e-24);
    }

    #[test]
    fn harmonic_value_and_rate() {
        let h = Harmonic::of(3.0, 0.7, -0.2);
        let (t, dt) = (1.3, 1e-6);
        let numeric = (h.value(t + dt) - h.value(t - dt)) / (2.0 * dt);
        assert!((h.rate(t) - numeric).abs() < 1e-8);
        assert_eq!(Harmonic::constant(2.0).rate(5.0), 0.0);
    }

    #[test]
    fn zero_forcing_is_the_free_response() {
        // The original returns NaN here (spec 2.7): Fo = 0, x0 = 0, damped.
        let times: Vec<f64> = (0..100).map(|i| i as f64 * 0.01).collect();
        let f = sdof_forced(
            1.0,
            1.0,
            100.0,
            0.0,
            0.0,
            &[Harmonic::of(3.0, 0.0, 0.0)],
            &times,
        )
        .unwrap();
        assert!(f.positions.iter().all(|&x| x == 0.0));
        assert!(f.forces.iter().all(|&x| x == 0.0));
    }

    #[test]
    fn free_mass_and_no_stiffness_closed_forms() {
        let times: Vec<f64> = (0..=500).map(|i| i as f64 * 0.01).collect();
        // m x'' = F0: x = F0 t^2 / 2m.
        let f = sdof_forced(2.0, 0.0, 0.0, 0.0, 0.0, &[Harmonic::constant(3.0)], &times).unwrap();
        for (x, t) in f.positions.iter().zip(&times) {
            assert!((x - 0.75 * t * t).abs() < 1e-14 * (1.0 + t * t));
        }
        // m x'' + c x' = F0 from rest: x = (F0/c)(t - (1 - e^(-c t/m)) m/c).
        let (m, c, f0) = (2.0, 4.0, 3.0);
        let f = sdof_forced(m, c, 0.0, 0.0, 0.0, &[Harmonic::constant(f0)], &times).unwrap();
        for (i, t) in times.iter().enumerate() {
            let x = f0 / c * (t - (1.0 - (-c * t / m).exp()) * m / c);
            assert!((f.positions[i] - x).abs() < 1e-14, "{t}");
            assert!((f.speeds[i] - f0 / c * (1.0 - (-c * t / m).exp())).abs() < 1e-14);
        }
    }

    fn series(a: &[f64], b: &[f64], frequency: f64) -> Fourier {
        Fourier {
            a0: 0.0,
            a: a.to_vec(),
            b: b.to_vec(),
            frequency,
        }
    }

    #[test]
    fn refusals() {
        let e = |r: Result<ForcedMotion>| r.unwrap_err().to_string();
        let t = [0.0, 1.0];
        assert_eq!(
            e(sdof_forced(0.0, 0.0, 1.0, 0.0, 0.0, &[], &t)),
            "the mass is 0, but it must be positive; check the mass constant and the canonical coefficients function"
        );
        assert_eq!(
            e(sdof_forced(1.0, 0.0, 1.0, 0.0, 0.0, &[Harmonic::of(-1.0, 1.0, 0.0)], &t)),
            "the argument `harmonics[0].frequency` is -1 rad/s, but it must be zero or positive (an angular frequency; cos(-w t) = cos(w t), so drop the sign)"
        );
        assert_eq!(
            fourier_harmonics(&series(&[1.0], &[1.0, 2.0], 1.0)).unwrap_err().to_string(),
            "the Fourier series has 1 cosine coefficient (`a`) but 2 sine coefficients (`b`); give one of each per harmonic, padding the shorter list with zeros"
        );
        assert_eq!(
            fourier_harmonics(&series(&[1.0], &[1.0], 0.0)).unwrap_err().to_string(),
            "the argument `frequency` is 0 rad/s, but it must be positive: it is the fundamental angular frequency, whose period 2 pi / w the series repeats with"
        );
        assert_eq!(
            fourier_harmonics(&series(&[1.0, f64::NAN], &[1.0, 2.0], 1.0))
                .unwrap_err()
                .to_string(),
            "the argument `a` (element 1) is NaN, but it must be a finite number; check for a division by zero or an overflow"
        );
    }
}
