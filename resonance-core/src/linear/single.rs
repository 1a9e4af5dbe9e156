//! `SingleDoFLinearSystem`: `m v' + c v + k x = F(t)`.

use std::f64::consts::PI;
use std::sync::Arc;

use nalgebra::DMatrix;

use super::{
    constant_arguments, free_response, CanonicalMatrices, DampingRegime, LinearSystem, COEFFICIENTS,
};
use crate::error::{finite, Error, Result};
use crate::parameters::Parameters;
use crate::sampling::Sampling;
use crate::system::System;
use crate::trajectory::Trajectory;

type CoefficientsFn = Arc<dyn Fn(&[f64]) -> (f64, f64, f64) + Send + Sync>;

/// A linear single degree of freedom system `m v' + c v + k x = F(t)`, with one
/// coordinate `x` and its speed `v = x'`.
///
/// The coefficients come from a function of the constants, so a student can describe the
/// system by whatever parameters the problem gives (here mass, natural frequency and
/// damping ratio, as in the course tutorial):
///
/// ```
/// use resonance_core::prelude::*;
/// use std::f64::consts::PI;
///
/// let mut sys = SingleDoFLinearSystem::new();
/// sys.set_constant("m", 1.0)?;
/// sys.set_constant("fn", 1.0)?;
/// sys.set_constant("zeta", 0.1)?;
/// sys.set_coordinate("x", 1.0)?;
/// sys.set_speed("v", 0.0)?;
/// sys.set_canonical_coefficients(["m", "fn", "zeta"], |[m, fn_, zeta]| {
///     let wn = 2.0 * PI * fn_;
///     (m, zeta * 2.0 * wn * m, m * wn * wn)
/// })?;
/// assert_eq!(sys.canonical_coefficients()?, (1.0, 1.2566370614359172, 39.47841760435743));
/// assert!((sys.period()? - 1.005037815259212).abs() < 1e-15);
/// let trajectory = sys.free_response(5.0)?;
/// assert_eq!(trajectory.len(), 501);
/// # Ok::<(), resonance_core::Error>(())
/// ```
#[derive(Clone)]
pub struct SingleDoFLinearSystem {
    type_name: String,
    parameters: Parameters,
    coefficients: Option<CoefficientsFn>,
    result: Option<Arc<Trajectory>>,
}

impl Default for SingleDoFLinearSystem {
    fn default() -> Self {
        Self::new()
    }
}

impl SingleDoFLinearSystem {
    /// An empty system: add constants, a coordinate, a speed and the coefficients.
    pub fn new() -> Self {
        Self::named("SingleDoFLinearSystem")
    }

    /// An empty system printed under another type name (for built-in systems).
    pub fn named(type_name: &str) -> Self {
        Self {
            type_name: type_name.to_string(),
            parameters: Parameters::with_max_coordinates(1),
            coefficients: None,
            result: None,
        }
    }

    /// Sets the function that computes `(m, c, k)` from the named constants (or
    /// measurements of constants). Names are checked now; a coordinate, speed or `time`
    /// is refused, since a coefficient that varies makes the system nonlinear.
    pub fn set_canonical_coefficients<const N: usize, F>(
        &mut self,
        arguments: [&str; N],
        f: F,
    ) -> Result<()>
    where
        F: Fn([f64; N]) -> (f64, f64, f64) + Send + Sync + 'static,
    {
        self.parameters.bind_constants(COEFFICIENTS, &arguments)?;
        self.coefficients = Some(Arc::new(move |args: &[f64]| {
            let mut a = [0.0; N];
            a.copy_from_slice(args);
            f(a)
        }));
        Ok(())
    }

    /// `(m, c, k)` at the current constants: finite, with a positive mass.
    pub fn canonical_coefficients(&self) -> Result<(f64, f64, f64)> {
        let f = self
            .coefficients
            .as_ref()
            .ok_or(Error::MissingCoefficients)?;
        let (m, c, k) = f(&constant_arguments(&self.parameters, COEFFICIENTS));
        let what = |name: &'static str| {
            move || format!("the {name} computed by the canonical coefficients function")
        };
        finite(what("mass"), m)?;
        finite(what("damping"), c)?;
        finite(what("stiffness"), k)?;
        if m <= 0.0 {
            return Err(Error::NonPositiveMass {
                value: m,
                row: None,
            });
        }
        Ok((m, c, k))
    }

    /// The damping regime at the current constants.
    pub fn damping_regime(&self) -> Result<DampingRegime> {
        let (m, c, k) = self.canonical_coefficients()?;
        Ok(DampingRegime::classify(m, c, k))
    }

    /// The undamped natural frequency `wn = sqrt(k/m)` in rad/s.
    pub fn natural_frequency(&self) -> Result<f64> {
        let (m, _, k) = self.canonical_coefficients()?;
        if k < 0.0 {
            return Err(Error::Undefined {
                what: "the natural frequency",
                why: format!("the stiffness k = {k} is negative, so the system diverges instead of oscillating"),
            });
        }
        Ok((k / m).sqrt())
    }

    /// The damping ratio `zeta = c / (2 sqrt(k m))`.
    pub fn damping_ratio(&self) -> Result<f64> {
        let (m, c, k) = self.canonical_coefficients()?;
        if k <= 0.0 {
            return Err(Error::Undefined {
                what: "the damping ratio",
                why: format!("zeta = c / (2 sqrt(k m)) needs a positive stiffness, and k = {k}"),
            });
        }
        Ok(c / (2.0 * (k * m).sqrt()))
    }

    /// The damped natural frequency `wd = sqrt(k/m - (c/2m)^2)` in rad/s, whenever the
    /// free response oscillates (also with negative damping).
    pub fn damped_natural_frequency(&self) -> Result<f64> {
        let (m, c, k) = self.canonical_coefficients()?;
        let d = k / m - (c / (2.0 * m)).powi(2);
        if d > 0.0 && DampingRegime::classify(m, c, k) != DampingRegime::CriticallyDamped {
            return Ok(d.sqrt());
        }
        let regime = DampingRegime::classify(m, c, k);
        Err(no_period(regime))
    }

    /// The period `2 pi / wd` of the free oscillation, in seconds.
    pub fn period(&self) -> Result<f64> {
        Ok(2.0 * PI / self.damped_natural_frequency()?)
    }

    /// The exact free response from the current coordinate and speed, which hold at the
    /// initial time. Columns: `x, x_acc, v`, then the measurements.
    pub fn free_response(&mut self, sampling: impl Into<Sampling>) -> Result<Arc<Trajectory>> {
        let trajectory = Arc::new(free_response(self, sampling.into())?);
        self.result = Some(Arc::clone(&trajectory));
        Ok(trajectory)
    }

    /// Keeps `trajectory` as the latest result (issue 3: the forced responses).
    pub(super) fn store_result(&mut self, trajectory: Trajectory) -> Arc<Trajectory> {
        let trajectory = Arc::new(trajectory);
        self.result = Some(Arc::clone(&trajectory));
        trajectory
    }
}

fn no_period(regime: DampingRegime) -> Error {
    let hint = match regime {
        DampingRegime::CriticallyDamped | DampingRegime::Overdamped => {
            "; it returns to rest without oscillating (lower the damping below critical to see oscillation)"
        }
        DampingRegime::NoStiffness => "; without stiffness there is no restoring force",
        _ => "; it diverges without oscillating",
    };
    Error::NoPeriod { regime, hint }
}

impl System for SingleDoFLinearSystem {
    fn type_name(&self) -> &str {
        &self.type_name
    }

    fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    fn parameters_mut(&mut self) -> &mut Parameters {
        &mut self.parameters
    }

    fn result(&self) -> Option<Arc<Trajectory>> {
        self.result.clone()
    }

    fn defined_functions(&self) -> Vec<(&'static str, bool)> {
        vec![
            ("Canonical coefficients", self.coefficients.is_some()),
            (
                "Configuration plot",
                self.parameters.has_configuration_drawing(),
            ),
            ("Configuration update", false),
        ]
    }
}

impl LinearSystem for SingleDoFLinearSystem {
    fn canonical_matrices(&self) -> Result<CanonicalMatrices> {
        let (m, c, k) = self.canonical_coefficients()?;
        let one = |v| DMatrix::from_element(1, 1, v);
        CanonicalMatrices::new(one(m), one(c), one(k), 1)
    }
}

crate::system::printed_as_system!(SingleDoFLinearSystem);
