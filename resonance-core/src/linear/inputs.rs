//! Forcing inputs: the time functions that push on a coordinate of a linear system.
//!
//! Every input is realised inside the response as a small linear *generator* (a system
//! `z' = S z` whose output is the force, built in `generator`), so the forced response is the free response of
//! the augmented state `(x, v, z)` and one matrix exponential per step length gives it:
//!
//! - exact (to rounding): constants, polynomials, steps, ramps, impulses, sinusoids and
//!   Fourier series;
//! - exact for the data given: sampled data, since a linear interpolant is what a
//!   first-order hold reproduces exactly when every data time is a step boundary;
//! - first-order hold (FOH) of a closure of time: the closure is sampled on a grid of at
//!   least 20 points per shortest period (the system's shortest natural period, or the
//!   one declared with [`Forcing::with_shortest_period`]) and the response to the linear
//!   interpolant is exact. The interpolant differs from F by at most `h² max|F''| / 8`
//!   (step h), so the response error is at most that times `∫₀^∞ |h_ij(s)| ds` (the
//!   integral of the impulse response); for a harmonic component of angular frequency w
//!   the amplitude is low by the factor `sinc²(w h / 2) ≈ 1 - (w h)² / 12`, i.e. 0.8 % at
//!   20 points per period, 0.03 % at 100.

use std::sync::Arc;

use super::harmonic::{Cosine, Fourier, Harmonic, Sine, Sinusoid};
use crate::binding::ByName;
use crate::error::{count, Error, Result};
use crate::parameters::{Parameters, ScalarFn, Slot};

/// A force (or moment) as a function of time, to attach to one coordinate.
///
/// Time is absolute: a sinusoid is `cos(w t)` with t the simulation time, whatever the
/// initial time. Constructors do not fail; the values are checked when the forcing is
/// attached or used.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let gravity = Forcing::constant(-9.81 * 2.0);                // N, for a 2 kg mass
/// let push = Forcing::step(10.0, 0.5);                         // 10 N from t = 0.5 s
/// let hammer = Forcing::impulse(0.2, 1.0);                     // 0.2 N s at t = 1 s
/// let shaker = Forcing::from(Sine { amplitude: 100.0, frequency: 2.0 }); // 100 sin(2 t) N
/// let record = Forcing::sampled(vec![0.0, 1.0, 2.0], vec![0.0, 5.0, 0.0]);
/// let gust = Forcing::function(by_name(["amplitude", "time"], |[a, t]| a * (-t).exp()));
/// # let _ = (gravity, push, hammer, shaker, record, gust);
/// ```
#[derive(Clone)]
pub struct Forcing {
    pub(crate) kind: Kind,
}

#[derive(Clone)]
pub(crate) enum Kind {
    /// `sum c_j t^j`.
    Polynomial(Vec<f64>),
    /// `magnitude` for `t >= time`, 0 before.
    Step { magnitude: f64, time: f64 },
    /// `slope (t - time)` for `t >= time`, 0 before.
    Ramp { slope: f64, time: f64 },
    /// A Dirac impulse of `magnitude` (N s) at `time`.
    Impulse { magnitude: f64, time: f64 },
    /// `a0 / 2 + sum a_n cos(n w t) + b_n sin(n w t)`.
    Fourier {
        twice_avg: f64,
        cos: Vec<f64>,
        sin: Vec<f64>,
        frequency: f64,
    },
    /// Linear interpolation of (times, values), the end values held outside.
    Sampled { times: Vec<f64>, values: Vec<f64> },
    /// A closure of named constants, time-only measurements and `time`.
    Function {
        arguments: Vec<String>,
        func: ScalarFn,
        shortest_period: Option<f64>,
    },
}

impl Forcing {
    /// A constant force, e.g. the weight of a hanging mass (a preload).
    pub fn constant(value: f64) -> Self {
        Self::polynomial(vec![value])
    }

    /// `coefficients[0] + coefficients[1] t + coefficients[2] t² + ...`, exactly.
    pub fn polynomial(coefficients: impl Into<Vec<f64>>) -> Self {
        Self {
            kind: Kind::Polynomial(coefficients.into()),
        }
    }

    /// `magnitude` from `time` on (0 before): the response is the step response.
    pub fn step(magnitude: f64, time: f64) -> Self {
        Self {
            kind: Kind::Step { magnitude, time },
        }
    }

    /// `slope · (t - time)` from `time` on (0 before).
    pub fn ramp(slope: f64, time: f64) -> Self {
        Self {
            kind: Kind::Ramp { slope, time },
        }
    }

    /// A Dirac impulse of `magnitude` (N s): the speeds jump by `M⁻¹ e_i magnitude` at
    /// `time`. The sample at `time` shows the state just after the impulse; an impulse
    /// before the initial time is already in the initial conditions and is ignored. A
    /// Dirac has no finite value, so the forcing column shows 0 for it.
    pub fn impulse(magnitude: f64, time: f64) -> Self {
        Self {
            kind: Kind::Impulse { magnitude, time },
        }
    }

    /// Measured data: `values[i]` at `times[i]` (strictly increasing), linearly
    /// interpolated, the first and last value held before and after the data.
    pub fn sampled(times: impl Into<Vec<f64>>, values: impl Into<Vec<f64>>) -> Self {
        Self {
            kind: Kind::Sampled {
                times: times.into(),
                values: values.into(),
            },
        }
    }

    /// A closure of named constants, measurements of constants and time, and `time`,
    /// resolved once when attached. It may not read a coordinate or a speed: a force that
    /// depends on the motion is a damping or stiffness term (put it in C or K), or makes
    /// the system nonlinear. It is followed by a first-order hold (see the module notes
    /// for the error bound).
    pub fn function<const N: usize, F>(f: ByName<N, F>) -> Self
    where
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        let (arguments, f) = f.into_parts();
        let func: ScalarFn = Arc::new(move |args: &[f64]| f(crate::parameters::array(args)));
        Self {
            kind: Kind::Function {
                arguments,
                func,
                shortest_period: None,
            },
        }
    }

    /// A closure of the named `arguments` known only at run time (a force given as an
    /// expression), followed by a first-order hold as [`Forcing::function`] is.
    pub(crate) fn from_arguments(arguments: Vec<String>, func: ScalarFn) -> Self {
        Self {
            kind: Kind::Function {
                arguments,
                func,
                shortest_period: None,
            },
        }
    }

    /// Declares the shortest period (s) present in a closure forcing, so the hold grid
    /// takes at least 20 points per that period too (it always does per the system's
    /// shortest natural period). No effect on other inputs, which are exact.
    pub fn with_shortest_period(mut self, seconds: f64) -> Self {
        if let Kind::Function {
            shortest_period, ..
        } = &mut self.kind
        {
            *shortest_period = Some(seconds);
        }
        self
    }

    /// The same input times `factor` (e.g. `-m` to turn a ground acceleration record
    /// into the force on a mass in relative coordinates).
    pub fn scaled(self, factor: f64) -> Self {
        let scale = |v: Vec<f64>| v.into_iter().map(|x| x * factor).collect::<Vec<_>>();
        let kind = match self.kind {
            Kind::Polynomial(c) => Kind::Polynomial(scale(c)),
            Kind::Step { magnitude, time } => Kind::Step {
                magnitude: magnitude * factor,
                time,
            },
            Kind::Ramp { slope, time } => Kind::Ramp {
                slope: slope * factor,
                time,
            },
            Kind::Impulse { magnitude, time } => Kind::Impulse {
                magnitude: magnitude * factor,
                time,
            },
            Kind::Fourier {
                twice_avg,
                cos,
                sin,
                frequency,
            } => Kind::Fourier {
                twice_avg: twice_avg * factor,
                cos: scale(cos),
                sin: scale(sin),
                frequency,
            },
            Kind::Sampled { times, values } => Kind::Sampled {
                times,
                values: scale(values),
            },
            Kind::Function {
                arguments,
                func,
                shortest_period,
            } => Kind::Function {
                arguments,
                func: Arc::new(move |a: &[f64]| factor * func(a)),
                shortest_period,
            },
        };
        Self { kind }
    }

    /// The value at time `t` for the exact inputs (an impulse counts 0); `None` for a
    /// closure, whose value needs the system's constants.
    pub fn value(&self, t: f64) -> Option<f64> {
        Some(match &self.kind {
            Kind::Polynomial(c) => c.iter().rev().fold(0.0, |acc, &cj| acc * t + cj),
            Kind::Step { magnitude, time } => {
                if t >= *time {
                    *magnitude
                } else {
                    0.0
                }
            }
            Kind::Ramp { slope, time } => {
                if t >= *time {
                    slope * (t - time)
                } else {
                    0.0
                }
            }
            Kind::Impulse { .. } => 0.0,
            Kind::Fourier {
                twice_avg,
                cos,
                sin,
                frequency,
            } => {
                let mut sum = twice_avg / 2.0;
                for (j, (a, b)) in cos.iter().zip(sin).enumerate() {
                    let (s, c) = ((j + 1) as f64 * frequency * t).sin_cos();
                    sum += a * c + b * s;
                }
                sum
            }
            Kind::Sampled { times, values } => interpolate(times, values, t),
            Kind::Function { .. } => return None,
        })
    }

    /// Checks the numbers of this input; `on` names the coordinate in messages.
    pub(crate) fn check(&self, on: &str) -> Result<()> {
        let finite = |what: &str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(Error::NonFinite {
                    what: format!("the {what} of the forcing on '{on}'"),
                    value: v,
                })
            }
        };
        match &self.kind {
            Kind::Polynomial(c) => c.iter().try_for_each(|&v| finite("coefficient", v)),
            Kind::Step { magnitude, time } | Kind::Impulse { magnitude, time } => {
                finite("magnitude", *magnitude)?;
                finite("time", *time)
            }
            Kind::Ramp { slope, time } => {
                finite("slope", *slope)?;
                finite("time", *time)
            }
            Kind::Fourier {
                twice_avg,
                cos,
                sin,
                frequency,
            } => {
                if cos.len() != sin.len() {
                    return Err(Error::FourierLengths {
                        on: Some(on.to_string()),
                        cosine: cos.len(),
                        sine: sin.len(),
                    });
                }
                finite("average", *twice_avg)?;
                finite("frequency", *frequency)?;
                cos.iter()
                    .chain(sin)
                    .try_for_each(|&v| finite("Fourier coefficient", v))
            }
            Kind::Sampled { times, values } => {
                let bad = |why: String| Error::BadForcingData {
                    coordinate: on.to_string(),
                    why,
                };
                if times.len() != values.len() {
                    return Err(bad(format!(
                        "has {} but {}",
                        count(&times.len(), "time", "times"),
                        count(&values.len(), "value", "values")
                    )));
                }
                if times.is_empty() {
                    return Err(bad("is empty".to_string()));
                }
                if let Some(i) = times.iter().chain(values).position(|v| !v.is_finite()) {
                    let (what, j) = if i < times.len() {
                        ("time", i)
                    } else {
                        ("value", i - times.len())
                    };
                    let v = if i < times.len() { times[j] } else { values[j] };
                    return Err(bad(format!("has the {what} {v} at position {j}")));
                }
                if let Some(i) = times.windows(2).position(|w| w[1] <= w[0]) {
                    return Err(bad(format!(
                        "has the time {} at position {} after {} at position {i}",
                        times[i + 1],
                        i + 1,
                        times[i]
                    )));
                }
                Ok(())
            }
            Kind::Function {
                shortest_period, ..
            } => match shortest_period {
                Some(p) if !(p.is_finite() && *p > 0.0) => Err(Error::BadPeriod {
                    coordinate: on.to_string(),
                    value: *p,
                }),
                _ => Ok(()),
            },
        }
    }
}

impl Forcing {
    /// The series `twice_avg / 2 + sum cos_n cos(n w t) + sin_n sin(n w t)`.
    fn series(twice_avg: f64, cos: Vec<f64>, sin: Vec<f64>, frequency: f64) -> Self {
        Self {
            kind: Kind::Fourier {
                twice_avg,
                cos,
                sin,
                frequency,
            },
        }
    }
}

impl From<Harmonic> for Forcing {
    /// `cosine cos(frequency t) + sine sin(frequency t)`; at 0 rad/s the constant `cosine`.
    fn from(h: Harmonic) -> Self {
        if h.frequency == 0.0 {
            return Self::constant(h.cosine);
        }
        Self::series(0.0, vec![h.cosine], vec![h.sine], h.frequency)
    }
}

impl From<Cosine> for Forcing {
    /// `amplitude cos(frequency t)`.
    fn from(c: Cosine) -> Self {
        Harmonic::from(c).into()
    }
}

impl From<Sine> for Forcing {
    /// `amplitude sin(frequency t)`.
    fn from(s: Sine) -> Self {
        Harmonic::from(s).into()
    }
}

impl From<Sinusoid> for Forcing {
    /// `amplitude cos(frequency t - lag)`.
    fn from(s: Sinusoid) -> Self {
        Harmonic::from(s).into()
    }
}

impl From<Fourier> for Forcing {
    /// The series `a0 / 2 + sum a_n cos(n w t) + b_n sin(n w t)` (both lists the same length,
    /// checked when attached).
    fn from(f: Fourier) -> Self {
        Self::series(f.a0, f.a, f.b, f.frequency)
    }
}

/// Linear interpolation in strictly increasing `times`, holding the end values outside.
pub(crate) fn interpolate(times: &[f64], values: &[f64], t: f64) -> f64 {
    let n = times.len();
    if t <= times[0] {
        return values[0];
    }
    if t >= times[n - 1] {
        return values[n - 1];
    }
    let i = times.partition_point(|&x| x <= t) - 1;
    let (t0, t1) = (times[i], times[i + 1]);
    values[i] + (values[i + 1] - values[i]) * (t - t0) / (t1 - t0)
}

/// Resolves the arguments of a closure forcing on `coordinate`, refusing the state: a
/// forcing is a function of time, so the response can treat it as an input.
pub(super) fn closure_slots(
    p: &Parameters,
    coordinate: &str,
    arguments: &[String],
) -> Result<Vec<Slot>> {
    let names: Vec<&str> = arguments.iter().map(String::as_str).collect();
    let slots = p.resolve(&format!("the forcing on '{coordinate}'"), &names)?;
    for (name, &slot) in names.iter().zip(&slots) {
        let group = match slot {
            Slot::Coordinate(_) => Some("coordinate"),
            Slot::Speed(_) => Some("speed"),
            s if p.reads_state(s) => Some("measurement of the state"),
            _ => None,
        };
        if let Some(group) = group {
            return Err(Error::ForcingReadsState {
                coordinate: coordinate.to_string(),
                name: name.to_string(),
                group,
            });
        }
    }
    Ok(slots)
}

impl std::fmt::Debug for Forcing {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.kind {
            Kind::Polynomial(c) => write!(f, "Forcing::polynomial({c:?})"),
            Kind::Step { magnitude, time } => write!(f, "Forcing::step({magnitude}, {time})"),
            Kind::Ramp { slope, time } => write!(f, "Forcing::ramp({slope}, {time})"),
            Kind::Impulse { magnitude, time } => {
                write!(f, "Forcing::impulse({magnitude}, {time})")
            }
            Kind::Fourier {
                twice_avg,
                cos,
                sin,
                frequency,
            } => write!(
                f,
                "Forcing::from(Fourier {{ a0: {twice_avg}, a: {cos:?}, b: {sin:?}, frequency: {frequency} }})"
            ),
            Kind::Sampled { times, .. } => {
                write!(f, "Forcing::sampled(<{} samples>)", times.len())
            }
            Kind::Function { arguments, .. } => write!(f, "Forcing::function({arguments:?})"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values() {
        assert_eq!(
            Forcing::polynomial(vec![1.0, 2.0, 3.0]).value(2.0),
            Some(17.0)
        );
        assert_eq!(Forcing::step(2.0, 1.0).value(0.999), Some(0.0));
        assert_eq!(Forcing::step(2.0, 1.0).value(1.0), Some(2.0));
        assert_eq!(Forcing::ramp(2.0, 1.0).value(3.0), Some(4.0));
        let s = Forcing::from(Sinusoid {
            amplitude: 2.0,
            frequency: 3.0,
            lag: 0.5,
        })
        .value(0.7)
        .unwrap();
        assert!((s - 2.0 * (3.0 * 0.7 - 0.5f64).cos()).abs() < 1e-15);
        assert_eq!(
            Forcing::sampled(vec![0.0, 2.0], vec![1.0, 3.0]).value(0.5),
            Some(1.5)
        );
        assert_eq!(
            Forcing::sampled(vec![0.0, 2.0], vec![1.0, 3.0]).value(9.0),
            Some(3.0)
        );
        assert_eq!(
            Forcing::from(Sine {
                amplitude: 2.0,
                frequency: 1.0
            })
            .scaled(-3.0)
            .value(PI_2),
            Some(-6.0)
        );
    }
    const PI_2: f64 = std::f64::consts::FRAC_PI_2;

    #[test]
    fn refusals() {
        let e = |f: Forcing| f.check("x1").unwrap_err().to_string();
        assert_eq!(
            e(Forcing::from(Fourier { a0: 0.0, a: vec![1.0, 2.0], b: vec![1.0], frequency: 1.0 })),
            "the Fourier series forcing on 'x1' has 2 cosine coefficients (`a`) but 1 sine coefficient (`b`); give one of each per harmonic, padding the shorter list with zeros"
        );
        assert_eq!(
            e(Forcing::sampled(vec![0.0, 1.0, 1.0], vec![0.0; 3])),
            "the sampled forcing on 'x1' has the time 1 at position 2 after 1 at position 1; give at least one (time, value) pair, the same number of times and values, strictly increasing times and finite numbers"
        );
        assert_eq!(
            e(Forcing::sampled(vec![0.0, 1.0], vec![0.0])),
            "the sampled forcing on 'x1' has 2 times but 1 value; give at least one (time, value) pair, the same number of times and values, strictly increasing times and finite numbers"
        );
        assert_eq!(
            e(Forcing::sampled(vec![0.0, 1.0], vec![0.0, f64::NAN])),
            "the sampled forcing on 'x1' has the value NaN at position 1; give at least one (time, value) pair, the same number of times and values, strictly increasing times and finite numbers"
        );
        assert_eq!(
            e(Forcing::function(crate::binding::by_name(["time"], |[t]| t)).with_shortest_period(-1.0)),
            "the shortest period declared for the forcing on 'x1' is -1 s, but it must be a positive number of seconds"
        );
        assert_eq!(
            e(Forcing::step(f64::INFINITY, 0.0)),
            "the magnitude of the forcing on 'x1' is inf, but it must be a finite number; check for a division by zero or an overflow"
        );
    }
}
