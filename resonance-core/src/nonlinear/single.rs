//! `SingleDoFNonLinearSystem`: one coordinate and its speed, nonlinear equations.

use super::system::NonLinearSystem;
use crate::model::Model;
use crate::system::System;

/// A nonlinear system of one degree of freedom, integrated numerically.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut sys = SingleDoFNonLinearSystem::new();
/// sys.add_constant("g", 9.81)?;
/// sys.add_constant("l", 1.0)?;
/// sys.add_coordinate_with_speed("theta", 170.0_f64.to_radians(), "omega", 0.0)?;
/// sys.set_equations(by_name(["g", "l", "theta", "omega"], |[g, l, theta, omega]| {
///     [omega, -g / l * theta.sin()]
/// }))?;
/// let t = sys.free_response(5.0)?;
/// assert_eq!(t.len(), 501);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone)]
pub struct SingleDoFNonLinearSystem {
    model: Model,
}

impl Default for SingleDoFNonLinearSystem {
    fn default() -> Self {
        Self::new()
    }
}

impl SingleDoFNonLinearSystem {
    /// An empty system: add constants, coordinates with their speeds, and the equations.
    pub fn new() -> Self {
        Self::named("SingleDoFNonLinearSystem")
    }

    /// An empty system printed under another type name (for built-in systems).
    pub fn named(type_name: &str) -> Self {
        Self {
            model: Model::single_dof_nonlinear(type_name),
        }
    }
}

impl System for SingleDoFNonLinearSystem {
    fn model(&self) -> &Model {
        &self.model
    }
    fn model_mut(&mut self) -> &mut Model {
        &mut self.model
    }
}

impl NonLinearSystem for SingleDoFNonLinearSystem {}

crate::system::printed_as_system!(SingleDoFNonLinearSystem);
