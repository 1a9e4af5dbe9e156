//! `MultiDoFNonLinearSystem`: any number of coordinates, nonlinear equations.

use std::sync::Arc;

use super::system::{NonlinearCore, NonlinearSystem};
use crate::parameters::Parameters;
use crate::system::System;
use crate::trajectory::Trajectory;

/// A nonlinear system of any number of degrees of freedom, integrated numerically; coordinate i has speed i.
///
/// ```
/// use resonance_core::prelude::*;
/// // Two pendulums of length l coupled by a spring k at the bobs, in mass matrix form.
/// let mut sys = MultiDoFNonLinearSystem::new();
/// for (name, value) in [("m", 1.0), ("l", 1.0), ("g", 9.81), ("k", 2.0)] {
///     sys.set_constant(name, value)?;
/// }
/// sys.set_coordinate("a", 0.3)?;
/// sys.set_coordinate("b", 0.0)?;
/// sys.set_speed("wa", 0.0)?;
/// sys.set_speed("wb", 0.0)?;
/// sys.set_mass_matrix_equations(["m", "l", "g", "k", "a", "b"], |[m, l, g, k, a, b]| {
///     let spring = k * l * l * (b.sin() - a.sin());
///     let mass = [[m * l * l, 0.0], [0.0, m * l * l]];
///     (mass, [-m * g * l * a.sin() + spring * a.cos(), -m * g * l * b.sin() - spring * b.cos()])
/// })?;
/// let t = sys.free_response(10.0)?;
/// assert_eq!(t.column_names(), ["a", "a_acc", "b", "b_acc", "wa", "wb"]);
/// # Ok::<(), resonance_core::Error>(())
/// ```
#[derive(Clone)]
pub struct MultiDoFNonLinearSystem {
    core: NonlinearCore,
}

impl Default for MultiDoFNonLinearSystem {
    fn default() -> Self {
        Self::new()
    }
}

impl MultiDoFNonLinearSystem {
    /// An empty system: add constants, coordinates, speeds and the equations.
    pub fn new() -> Self {
        Self::named("MultiDoFNonLinearSystem")
    }

    /// An empty system printed under another type name (for built-in systems).
    pub fn named(type_name: &str) -> Self {
        Self {
            core: NonlinearCore::new(type_name, Parameters::new()),
        }
    }
}

impl NonlinearSystem for MultiDoFNonLinearSystem {
    fn core(&self) -> &NonlinearCore {
        &self.core
    }
    fn core_mut(&mut self) -> &mut NonlinearCore {
        &mut self.core
    }
}

impl System for MultiDoFNonLinearSystem {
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

crate::system::printed_as_system!(MultiDoFNonLinearSystem);
