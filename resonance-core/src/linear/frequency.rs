//! Steady-state responses of one degree of freedom to sinusoids: the frequency response,
//! displacement and force transmissibility of base excitation, and rotating unbalance.
//!
//! ```text
//! m x'' + c x' + k x = F0 cos(w t)  ->  x_ss = X cos(w t - phase)
//! X = F0 / sqrt((k - m w^2)^2 + (c w)^2),   phase = atan2(c w, k - m w^2)
//! with r = w / wn and zeta = c / (2 sqrt(k m)):
//! X k / F0        = 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2)                   (magnification)
//! X / Y           = sqrt((1 + (2 zeta r)^2) / ((1 - r^2)^2 + (2 zeta r)^2))  (displacement transmissibility)
//! F_T / (k Y)     = r^2 X / Y                                             (force transmissibility)
//! m X / (m0 e)    = r^2 / sqrt((1 - r^2)^2 + (2 zeta r)^2)                 (rotating unbalance)
//! ```
//!
//! Frequencies are angular, in rad/s. Every phase is the lag of the output behind the
//! input in radians, from 0 to pi. Contents: [`FrequencyResponse`] and [`AmplitudePhase`];
//! the closed forms over `(m, c, k)` ([`sdof_frequency_response`] and friends) and over
//! `(r, zeta)` ([`magnification_factor`] and friends), behind the frequency-response
//! methods of [`SingleDoFLinear`](super::SingleDoFLinear).

use super::harmonic::{check_coefficients, non_negative, non_negative_frequency};
use crate::error::{finite, Error, Result};
use crate::table::Table;

/// Amplitudes and phase lags of the steady-state response, one per frequency.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut sys = resonance::systems::mass_spring_damper(); // m = 1, k = 100
/// sys.set_constant("damping", 2.0)?; // zeta = 0.1
/// let response = sys.frequency_response(&[0.0, 10.0, 100.0], 1.0)?;
/// assert!((response.amplitudes[0] - 0.01).abs() < 1e-17); // F0 / k
/// assert!((response.amplitudes[1] - 0.05).abs() < 1e-16); // F0 / (c wn)
/// assert!((response.phases[1] - PI / 2.0).abs() < 1e-15);
/// assert!(response.phases[2] > 3.1 && response.phases[2] < PI);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct FrequencyResponse {
    /// The forcing frequencies in rad/s.
    pub frequencies: Vec<f64>,
    /// The steady-state amplitudes: in the coordinate's unit for a force, dimensionless
    /// for a transmissibility.
    pub amplitudes: Vec<f64>,
    /// The lag of the output behind the input in radians, from 0 to pi.
    pub phases: Vec<f64>,
}

/// CSV with a `frequency,amplitude,phase` header (rad/s, the amplitude's unit, the lag
/// in rad).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let r = resonance::linear::frequency::sdof_frequency_response(1.0, 0.0, 4.0, &[0.0, 4.0], 2.0)?;
/// assert_eq!(r.to_csv_string()?, "frequency,amplitude,phase\n0,0.5,0\n4,0.16666666666666666,3.141592653589793\n");
/// # Ok::<(), resonance::Error>(())
/// ```
impl Table for FrequencyResponse {
    fn header(&self) -> Vec<String> {
        ["frequency", "amplitude", "phase"]
            .map(String::from)
            .to_vec()
    }

    fn for_each_row(&self, row: &mut dyn FnMut(&[f64]) -> Result<()>) -> Result<()> {
        self.iter()
            .try_for_each(|p| row(&[p.frequency, p.amplitude, p.phase]))
    }
}

impl FrequencyResponse {
    /// The number of frequencies.
    pub fn len(&self) -> usize {
        self.frequencies.len()
    }

    /// Whether there are no frequencies.
    pub fn is_empty(&self) -> bool {
        self.frequencies.is_empty()
    }

    /// The forcing frequencies in Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.frequencies
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect()
    }

    /// The phase lags in degrees, from 0 to 180.
    pub fn phases_in_degrees(&self) -> Vec<f64> {
        self.phases.iter().map(|p| p.to_degrees()).collect()
    }

    /// The response at frequency number `i`.
    pub fn get(&self, i: usize) -> Option<FrequencyPoint> {
        Some(FrequencyPoint {
            frequency: *self.frequencies.get(i)?,
            amplitude: self.amplitudes[i],
            phase: self.phases[i],
        })
    }

    /// Every frequency with its amplitude and phase, in order.
    pub fn iter(&self) -> impl Iterator<Item = FrequencyPoint> + '_ {
        (0..self.len()).filter_map(|i| self.get(i))
    }

    /// The point of largest amplitude (the first, if several tie), if any.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_constant("damping", 2.0)?;
    /// let w: Vec<f64> = (0..2000).map(|i| i as f64 * 0.01).collect();
    /// let peak = sys.frequency_response(&w, 1.0)?.peak().unwrap();
    /// assert!((peak.frequency - sys.resonant_frequency()?).abs() < 0.005);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn peak(&self) -> Option<FrequencyPoint> {
        self.iter().reduce(|best, p| {
            if p.amplitude > best.amplitude {
                p
            } else {
                best
            }
        })
    }
}

/// One frequency of a [`FrequencyResponse`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrequencyPoint {
    /// The frequency in rad/s.
    pub frequency: f64,
    /// The amplitude (or amplitude ratio).
    pub amplitude: f64,
    /// The lag of the output behind the input, radians.
    pub phase: f64,
}

/// A steady-state amplitude (or amplitude ratio) and its phase lag in radians (0 to pi).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AmplitudePhase {
    /// The amplitude or ratio.
    pub amplitude: f64,
    /// The lag of the output behind the input, radians.
    pub phase: f64,
}

/// `1 - r^2`, accurate near r = 1.
fn one_minus_square(r: f64) -> f64 {
    (1.0 - r) * (1.0 + r)
}

/// Whether `a - b` (a difference of two squares computed to rounding) is a rounding zero.
fn rounding_zero(difference: f64, scale: f64) -> bool {
    difference.abs() <= 8.0 * f64::EPSILON * scale.abs()
}

/// `sqrt(a^2 + b^2)` without overflow or underflow, fast in the common range.
fn norm(a: f64, b: f64) -> f64 {
    let s = a.mul_add(a, b * b);
    if s.is_normal() && s < 1e300 {
        s.sqrt()
    } else {
        a.hypot(b)
    }
}

fn check_system(m: f64, c: f64, k: f64) -> Result<()> {
    check_coefficients(m, c, k)?;
    if c < 0.0 || k < 0.0 {
        return Err(Error::NoSteadyState {
            damping: c,
            stiffness: k,
        });
    }
    Ok(())
}

/// The denominator `k - m w^2 + i c w` of the receptance, refusing a zero.
fn denominator(m: f64, c: f64, k: f64, w: f64, quantity: &'static str) -> Result<(f64, f64)> {
    let (re, im) = (k - m * w * w, c * w);
    if im == 0.0 && rounding_zero(re, k) {
        return Err(if w == 0.0 {
            Error::UnboundedStatic { quantity }
        } else {
            Error::UndampedResonance {
                quantity,
                frequency: Some(w),
                frequency_ratio: None,
            }
        });
    }
    Ok((re, im))
}

fn each(
    frequencies: &[f64],
    mut f: impl FnMut(f64) -> Result<(f64, f64)>,
) -> Result<FrequencyResponse> {
    let mut out = FrequencyResponse {
        frequencies: frequencies.to_vec(),
        amplitudes: Vec::with_capacity(frequencies.len()),
        phases: Vec::with_capacity(frequencies.len()),
    };
    for (i, &w) in frequencies.iter().enumerate() {
        if !(w >= 0.0 && w.is_finite()) {
            non_negative_frequency(&format!("frequencies[{i}]"), w)?;
        }
        let (amplitude, phase) = f(w)?;
        out.amplitudes.push(amplitude);
        out.phases.push(phase);
    }
    Ok(out)
}

/// The steady-state amplitude and phase lag of `m x'' + c x' + k x = amplitude cos(w t)`
/// at each frequency w (rad/s, zero or positive). A negative amplitude gives the same
/// amplitudes (its magnitude is used) and the same lags behind the (inverted) input.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::linear::frequency::sdof_frequency_response;
/// let r = sdof_frequency_response(1.0, 0.0, 100.0, &[20.0], 3.0)?;
/// assert_eq!((r.amplitudes[0], r.phases[0]), (0.01, std::f64::consts::PI));
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn sdof_frequency_response(
    m: f64,
    c: f64,
    k: f64,
    frequencies: &[f64],
    amplitude: f64,
) -> Result<FrequencyResponse> {
    check_system(m, c, k)?;
    let f0 = finite(|| "the argument `amplitude`".to_string(), amplitude)?.abs();
    let c = c + 0.0; // -0.0 becomes +0.0, so the lag above resonance is +pi
    each(frequencies, |w| {
        let (re, im) = denominator(m, c, k, w, "amplitude")?;
        Ok((f0 / norm(re, im), im.atan2(re)))
    })
}

/// The displacement transmissibility `X / Y` of base excitation, and the lag of the mass
/// behind the base, at each frequency (rad/s).
pub fn sdof_displacement_transmissibility(
    m: f64,
    c: f64,
    k: f64,
    frequencies: &[f64],
) -> Result<FrequencyResponse> {
    check_system(m, c, k)?;
    let c = c + 0.0;
    each(frequencies, |w| {
        let (re, im) = denominator(m, c, k, w, "displacement transmissibility")?;
        // (k + i c w) / (k - m w^2 + i c w); lag = arg(denominator conj(numerator)).
        let ratio = norm(k, c * w) / norm(re, im);
        let lag = (c * m * w * w * w).atan2(k * re + im * im);
        Ok((ratio, lag))
    })
}

/// The force transmissibility `F_T / (k Y)` of base excitation (the force through the
/// spring and damper over k times the base amplitude), and its lag behind the base, at
/// each frequency (rad/s). It needs a positive stiffness.
pub fn sdof_force_transmissibility(
    m: f64,
    c: f64,
    k: f64,
    frequencies: &[f64],
) -> Result<FrequencyResponse> {
    check_system(m, c, k)?;
    if k <= 0.0 {
        return Err(Error::Undefined {
            what: "the force transmissibility",
            why: format!("it is the transmitted force over k Y, and the stiffness k = {k}; use the displacement transmissibility"),
        });
    }
    let mut out = sdof_displacement_transmissibility(m, c, k, frequencies)?;
    for (amplitude, &w) in out.amplitudes.iter_mut().zip(frequencies) {
        // F_T = -m x'' = m w^2 X, in phase with x.
        *amplitude *= m * w * w / k;
    }
    Ok(out)
}

/// The steady-state amplitude `X` (the coordinate's unit) and lag behind the unbalance
/// force of `m x'' + c x' + k x = m0 e w^2 cos(w t)` at each frequency (rad/s).
pub fn sdof_rotating_unbalance_response(
    m: f64,
    c: f64,
    k: f64,
    frequencies: &[f64],
    unbalance_mass: f64,
    eccentricity: f64,
) -> Result<FrequencyResponse> {
    check_system(m, c, k)?;
    let m0e = non_negative("unbalance_mass", unbalance_mass, "a mass in kg")?
        * non_negative("eccentricity", eccentricity, "a distance in m")?;
    let c = c + 0.0;
    each(frequencies, |w| {
        if w == 0.0 {
            return Ok((0.0, 0.0));
        }
        let (re, im) = denominator(m, c, k, w, "rotating unbalance amplitude")?;
        Ok((m0e * w * w / norm(re, im), im.atan2(re)))
    })
}

fn check_ratios(r: f64, zeta: f64) -> Result<()> {
    finite(|| "the argument `frequency_ratio`".to_string(), r)?;
    if r < 0.0 {
        return Err(Error::BadFrequency {
            argument: "frequency_ratio".to_string(),
            value: r,
            unit: "",
            requirement: "zero or positive (the forcing frequency over the natural frequency)",
        });
    }
    non_negative("damping_ratio", zeta, "zeta = c / (2 sqrt(k m))")?;
    Ok(())
}

/// `1 - r^2` and `2 zeta r`, refusing the undamped resonance.
fn ratio_denominator(r: f64, zeta: f64, quantity: &'static str) -> Result<(f64, f64)> {
    check_ratios(r, zeta)?;
    let (re, im) = (one_minus_square(r), 2.0 * zeta * r);
    if im == 0.0 && rounding_zero(re, 1.0) {
        return Err(Error::UndampedResonance {
            quantity,
            frequency: None,
            frequency_ratio: Some(r),
        });
    }
    Ok((re, im))
}

/// The magnification factor `X k / F0` and its lag, at frequency ratio `r = w / wn` and
/// damping ratio `zeta`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::linear::frequency::magnification_factor;
/// let at_resonance = magnification_factor(1.0, 0.1)?;
/// assert!((at_resonance.amplitude - 5.0).abs() < 1e-14); // 1 / (2 zeta)
/// assert_eq!(at_resonance.phase, std::f64::consts::FRAC_PI_2);
/// assert!(magnification_factor(1.0, 0.0).is_err());
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn magnification_factor(frequency_ratio: f64, damping_ratio: f64) -> Result<AmplitudePhase> {
    let (re, im) = ratio_denominator(frequency_ratio, damping_ratio, "magnification factor")?;
    Ok(AmplitudePhase {
        amplitude: 1.0 / norm(re, im),
        phase: im.atan2(re),
    })
}

/// The displacement transmissibility `X / Y` and the lag of the mass behind the base, at
/// frequency ratio `r` and damping ratio `zeta`. It is 1 at r = sqrt(2) for every zeta.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::linear::frequency::displacement_transmissibility;
/// let t = displacement_transmissibility(2.0_f64.sqrt(), 0.3)?;
/// assert!((t.amplitude - 1.0).abs() < 1e-15);
/// // The original's test: zeta = 0.1, r = 1 gives 5.0990195.
/// assert!((displacement_transmissibility(1.0, 0.1)?.amplitude - 5.0990195135927845).abs() < 1e-15);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn displacement_transmissibility(
    frequency_ratio: f64,
    damping_ratio: f64,
) -> Result<AmplitudePhase> {
    let (re, im) = ratio_denominator(
        frequency_ratio,
        damping_ratio,
        "displacement transmissibility",
    )?;
    let r = frequency_ratio;
    Ok(AmplitudePhase {
        amplitude: norm(1.0, im) / norm(re, im),
        // arg((1 - r^2 + 2 i zeta r)(1 - 2 i zeta r)) = atan2(2 zeta r^3, 1 - r^2 + (2 zeta r)^2)
        phase: (im * r * r).atan2(re + im * im),
    })
}

/// The force transmissibility `F_T / (k Y) = r^2 X / Y` and its lag behind the base.
pub fn force_transmissibility(frequency_ratio: f64, damping_ratio: f64) -> Result<AmplitudePhase> {
    let d = displacement_transmissibility(frequency_ratio, damping_ratio).map_err(|e| match e {
        Error::UndampedResonance {
            frequency,
            frequency_ratio,
            ..
        } => Error::UndampedResonance {
            quantity: "force transmissibility",
            frequency,
            frequency_ratio,
        },
        e => e,
    })?;
    Ok(AmplitudePhase {
        amplitude: frequency_ratio * frequency_ratio * d.amplitude,
        phase: d.phase,
    })
}

/// The normalized rotating unbalance response `m X / (m0 e) = r^2 / sqrt((1 - r^2)^2 +
/// (2 zeta r)^2)` and its lag behind the unbalance force. It tends to 1 far above
/// resonance, where the mass spins about the common centre of mass.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::linear::frequency::rotating_unbalance_ratio;
/// assert!((rotating_unbalance_ratio(100.0, 0.05)?.amplitude - 1.0).abs() < 2e-4);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn rotating_unbalance_ratio(
    frequency_ratio: f64,
    damping_ratio: f64,
) -> Result<AmplitudePhase> {
    let (re, im) = ratio_denominator(
        frequency_ratio,
        damping_ratio,
        "rotating unbalance amplitude",
    )?;
    Ok(AmplitudePhase {
        amplitude: frequency_ratio * frequency_ratio / norm(re, im),
        phase: im.atan2(re),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn phases_span_zero_to_pi() {
        let w: Vec<f64> = (0..=200).map(|i| i as f64 * 0.25).collect();
        for c in [0.0, 0.1, 2.0, 20.0, 200.0] {
            let f = match sdof_frequency_response(1.0, c, 100.0, &w, 1.0) {
                Ok(f) => f,
                Err(_) => {
                    assert_eq!(c, 0.0);
                    let w: Vec<f64> = w.iter().copied().filter(|&w| w != 10.0).collect();
                    sdof_frequency_response(1.0, c, 100.0, &w, 1.0).unwrap()
                }
            };
            assert!(f.phases.iter().all(|&p| (0.0..=PI).contains(&p)));
            assert!(f.phases.windows(2).all(|p| p[1] >= p[0]));
            let t = sdof_displacement_transmissibility(1.0, c, 100.0, &f.frequencies).unwrap();
            assert!(t.phases.iter().all(|&p| (0.0..=PI).contains(&p)));
        }
    }

    #[test]
    fn ratio_and_system_forms_agree() {
        let (m, k) = (2.0_f64, 50.0_f64); // wn = 5
        for zeta in [0.05, 0.2, 0.7, 1.0, 2.0] {
            let c = 2.0 * zeta * (k * m).sqrt();
            let w = [0.0, 1.0, 4.9, 5.0, 7.07, 25.0];
            let f = sdof_frequency_response(m, c, k, &w, 1.0).unwrap();
            let d = sdof_displacement_transmissibility(m, c, k, &w).unwrap();
            let t = sdof_force_transmissibility(m, c, k, &w).unwrap();
            let u = sdof_rotating_unbalance_response(m, c, k, &w, 0.1, 0.2).unwrap();
            for (i, &w) in w.iter().enumerate() {
                let r = w / 5.0;
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * a.abs().max(1.0);
                let mag = magnification_factor(r, zeta).unwrap();
                assert!(close(f.amplitudes[i] * k, mag.amplitude));
                assert!(close(f.phases[i], mag.phase));
                let tr = displacement_transmissibility(r, zeta).unwrap();
                assert!(close(d.amplitudes[i], tr.amplitude) && close(d.phases[i], tr.phase));
                let ft = force_transmissibility(r, zeta).unwrap();
                assert!(close(t.amplitudes[i], ft.amplitude) && close(t.phases[i], ft.phase));
                let ub = rotating_unbalance_ratio(r, zeta).unwrap();
                assert!(close(u.amplitudes[i] * m / 0.02, ub.amplitude));
            }
        }
    }

    #[test]
    fn messages() {
        let e = |r: Result<FrequencyResponse>| r.unwrap_err().to_string();
        assert_eq!(
            e(sdof_frequency_response(1.0, 0.0, 100.0, &[3.0, 10.0], 1.0)),
            "the steady-state amplitude at 10 rad/s is unbounded: the system is undamped and this is its natural frequency, where the response grows as t sin(w t) without limit; add damping, or leave this frequency out (sinusoidal_forcing_response shows the growth)"
        );
        // sqrt(k/m) rounds; the resonance is still recognised.
        let wn = (1000.0_f64 / 7.0).sqrt();
        assert!(matches!(
            sdof_frequency_response(7.0, 0.0, 1000.0, &[wn], 1.0),
            Err(Error::UndampedResonance { frequency: Some(w), .. }) if w == wn
        ));
        assert_eq!(
            e(sdof_frequency_response(1.0, 1.0, 0.0, &[0.0], 1.0)),
            "the steady-state amplitude at 0 rad/s is unbounded: without stiffness a constant force keeps moving the mass; give the system a stiffness, or leave 0 rad/s out"
        );
        assert_eq!(
            e(sdof_frequency_response(1.0, -1.0, 100.0, &[1.0], 1.0)),
            "the system is unstable (c = -1, k = 100), so its response to a sinusoid grows without bound instead of settling to a steady-state amplitude and phase; a frequency response needs non-negative damping and stiffness (the forced time responses still work)"
        );
        assert_eq!(
            e(sdof_frequency_response(1.0, 1.0, 100.0, &[1.0, -2.0], 1.0)),
            "the argument `frequencies[1]` is -2 rad/s, but it must be zero or positive (an angular frequency; cos(-w t) = cos(w t), so drop the sign)"
        );
        assert_eq!(
            e(sdof_frequency_response(1.0, 1.0, 100.0, &[f64::INFINITY], 1.0)),
            "the argument `frequencies[0]` is inf, but it must be a finite number; check for a division by zero or an overflow"
        );
        assert_eq!(
            displacement_transmissibility(1.0, 0.0).unwrap_err().to_string(),
            "the steady-state displacement transmissibility at the frequency ratio 1 is unbounded: the system is undamped and this is its natural frequency, where the response grows as t sin(w t) without limit; add damping, or leave this frequency out (sinusoidal_forcing_response shows the growth)"
        );
        assert!(force_transmissibility(1.0, 0.0)
            .unwrap_err()
            .to_string()
            .starts_with("the steady-state force transmissibility at the frequency ratio 1"));
        assert_eq!(
            magnification_factor(-1.0, 0.1).unwrap_err().to_string(),
            "the argument `frequency_ratio` is -1, but it must be zero or positive (the forcing frequency over the natural frequency)"
        );
        assert_eq!(
            magnification_factor(1.0, -0.1).unwrap_err().to_string(),
            "the argument `damping_ratio` is -0.1, but it must be zero or positive (zeta = c / (2 sqrt(k m)))"
        );
        assert_eq!(
            e(sdof_force_transmissibility(1.0, 1.0, 0.0, &[1.0])),
            "the force transmissibility is undefined: it is the transmitted force over k Y, and the stiffness k = 0; use the displacement transmissibility"
        );
    }

    #[test]
    fn undamped_above_resonance_lags_by_pi() {
        let f = sdof_frequency_response(1.0, -0.0, 100.0, &[20.0], 1.0).unwrap();
        assert_eq!(f.phases[0], PI);
        let free_mass = sdof_frequency_response(2.0, 0.0, 0.0, &[2.0], 4.0).unwrap();
        assert_eq!((free_mass.amplitudes[0], free_mass.phases[0]), (0.5, PI));
    }
}
