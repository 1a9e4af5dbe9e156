//! `MultiDoFNonLinearSystem`: any number of coordinates, nonlinear equations.

use super::system::NonLinearSystem;
use crate::model::Model;
use crate::system::System;

/// A nonlinear system of any number of degrees of freedom, integrated numerically; coordinate i has speed i.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// // Two pendulums of length l coupled by a spring k at the bobs, in mass matrix form.
/// let mut sys = MultiDoFNonLinearSystem::new();
/// for (name, value) in [("m", 1.0), ("l", 1.0), ("g", 9.81), ("k", 2.0)] {
///     sys.add_constant(name, value)?;
/// }
/// sys.add_coordinate_with_speed("a", 0.3, "wa", 0.0)?;
/// sys.add_coordinate_with_speed("b", 0.0, "wb", 0.0)?;
/// let names = ["m", "l", "g", "k", "a", "b"];
/// sys.set_mass_matrix_equations(by_name(names, |[m, l, g, k, a, b]| {
///     let spring = k * l * l * (b.sin() - a.sin());
///     let mass = [[m * l * l, 0.0], [0.0, m * l * l]];
///     (mass, [-m * g * l * a.sin() + spring * a.cos(), -m * g * l * b.sin() - spring * b.cos()])
/// }))?;
/// let t = sys.free_response(10.0)?;
/// assert_eq!(t.column_names(), ["a", "a_acc", "b", "b_acc", "wa", "wb"]);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone)]
pub struct MultiDoFNonLinearSystem {
    model: Model,
}

impl Default for MultiDoFNonLinearSystem {
    fn default() -> Self {
        Self::new()
    }
}

impl MultiDoFNonLinearSystem {
    /// An empty system: add constants, coordinates with their speeds, and the equations.
    pub fn new() -> Self {
        Self::named("MultiDoFNonLinearSystem")
    }

    /// An empty system printed under another type name (for built-in systems).
    pub fn named(type_name: &str) -> Self {
        Self {
            model: Model::multi_dof_nonlinear(type_name),
        }
    }
}

impl System for MultiDoFNonLinearSystem {
    fn model(&self) -> &Model {
        &self.model
    }
    fn model_mut(&mut self) -> &mut Model {
        &mut self.model
    }
}

impl NonLinearSystem for MultiDoFNonLinearSystem {}

crate::system::printed_as_system!(MultiDoFNonLinearSystem);
