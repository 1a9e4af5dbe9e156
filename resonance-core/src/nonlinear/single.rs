//! `SingleDoFNonLinearSystem`: one coordinate and its speed, nonlinear equations.

use std::sync::Arc;

use super::system::{NonlinearCore, NonlinearSystem};
use crate::parameters::Parameters;
use crate::system::System;
use crate::trajectory::Trajectory;

/// A nonlinear system of one degree of freedom, integrated numerically.
///
/// ```
/// use resonance_core::prelude::*;
/// let mut sys = SingleDoFNonLinearSystem::new();
/// sys.set_constant("g", 9.81)?;
/// sys.set_constant("l", 1.0)?;
/// sys.set_coordinate("theta", 170.0_f64.to_radians())?;
/// sys.set_speed("omega", 0.0)?;
/// sys.set_equations(["g", "l", "theta", "omega"], |[g, l, theta, omega]| {
///     [omega, -g / l * theta.sin()]
/// })?;
/// let t = sys.free_response(5.0)?;
/// assert_eq!(t.len(), 501);
/// # Ok::<(), resonance_core::Error>(())
/// ```
#[derive(Clone)]
pub struct SingleDoFNonLinearSystem {
    core: NonlinearCore,
}

impl Default for SingleDoFNonLinearSystem {
    fn default() -> Self {
        Self::new()
    }
}

impl SingleDoFNonLinearSystem {
    /// An empty system: add constants, a coordinate, a speed and the equations.
    pub fn new() -> Self {
        Self::named("SingleDoFNonLinearSystem")
    }

    /// An empty system printed under another type name (for built-in systems).
    pub fn named(type_name: &str) -> Self {
        Self {
            core: NonlinearCore::new(type_name, Parameters::with_max_coordinates(1)),
        }
    }
}

impl NonlinearSystem for SingleDoFNonLinearSystem {
    fn core(&self) -> &NonlinearCore {
        &self.core
    }
    fn core_mut(&mut self) -> &mut NonlinearCore {
        &mut self.core
    }
}

impl System for SingleDoFNonLinearSystem {
    fn type_name(&self) -> &str {
        &self.core.type_name
    }
    fn parameters(&self) -> &Parameters {
        &self.core.parameters
    }
    fn parameters_mut(&mut self) -> &mut Parameters {
        &mut self.core.parameters
    }
    fn result(&self) -> Option<Arc<Trajectory>> {
        self.core.result()
    }
    fn defined_functions(&self) -> Vec<(&'static str, bool)> {
        vec![
            ("Differential equations", self.core.has_equations()),
            (
                "Configuration plot",
                self.core.parameters.has_configuration_drawing(),
            ),
            ("Configuration update", false),
        ]
    }
}

crate::system::printed_as_system!(SingleDoFNonLinearSystem);
