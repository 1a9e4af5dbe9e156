//! `MultiDoFLinearSystem`: `M v' + C v + K x = F(t)` with matrices.

use super::system::LinearSystem;
use crate::model::Model;
use crate::system::System;

/// A linear system of many degrees of freedom `M v' + C v + K x = F(t)`; coordinate i
/// has speed i. M, C and K may be of any form (non-symmetric too, as in the bicycle);
/// M must be invertible.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
///
/// let mut sys = MultiDoFLinearSystem::new();
/// sys.add_constant("m", 1.0)?;
/// sys.add_constant("k", 10.0)?;
/// sys.add_coordinate_with_speed("x1", 0.1, "v1", 0.0)?;
/// sys.add_coordinate_with_speed("x2", 0.2, "v2", 0.0)?;
/// sys.set_canonical_matrices(by_name(["m", "k"], |[m, k]| {
///     let mass = DMatrix::from_diagonal_element(2, 2, m);
///     let damping = DMatrix::zeros(2, 2);
///     let stiffness = dmatrix![2.0 * k, -k; -k, k];
///     (mass, damping, stiffness)
/// }))?;
/// let trajectory = sys.free_response(2.0)?;
/// assert_eq!(trajectory.column_names(), ["x1", "x1_acc", "x2", "x2_acc", "v1", "v2"]);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone)]
pub struct MultiDoFLinearSystem {
    model: Model,
}

impl Default for MultiDoFLinearSystem {
    fn default() -> Self {
        Self::new()
    }
}

impl MultiDoFLinearSystem {
    /// An empty system: add constants, coordinates with their speeds, and the matrices.
    pub fn new() -> Self {
        Self::named("MultiDoFLinearSystem")
    }

    /// An empty system printed under another type name (for built-in systems).
    pub fn named(type_name: &str) -> Self {
        Self {
            model: Model::multi_dof_linear(type_name),
        }
    }
}

impl System for MultiDoFLinearSystem {
    fn model(&self) -> &Model {
        &self.model
    }
    fn model_mut(&mut self) -> &mut Model {
        &mut self.model
    }
}

impl LinearSystem for MultiDoFLinearSystem {}

crate::system::printed_as_system!(MultiDoFLinearSystem);
