//! `MultiDoFLinearSystem`: `M v' + C v + K x = F(t)` with matrices.

use std::sync::Arc;

use nalgebra::DMatrix;

use super::{constant_arguments, free_response, CanonicalMatrices, LinearSystem, COEFFICIENTS};
use crate::error::{Error, Result};
use crate::parameters::{Group, Parameters};
use crate::sampling::Sampling;
use crate::system::System;
use crate::trajectory::Trajectory;

pub(crate) type MatricesFn =
    Arc<dyn Fn(&[f64]) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) + Send + Sync>;

/// A linear system of many degrees of freedom `M v' + C v + K x = F(t)`; coordinate i
/// has speed i. M, C and K may be of any form (non-symmetric too, as in the bicycle);
/// M must be invertible.
///
/// ```
/// use resonance_core::prelude::*;
///
/// let mut sys = MultiDoFLinearSystem::new();
/// sys.set_constant("m", 1.0)?;
/// sys.set_constant("k", 10.0)?;
/// for (x, v, x0) in [("x1", "v1", 0.1), ("x2", "v2", 0.2)] {
///     sys.set_coordinate(x, x0)?;
///     sys.set_speed(v, 0.0)?;
/// }
/// sys.set_canonical_matrices(["m", "k"], |[m, k]| {
///     let mass = DMatrix::from_diagonal_element(2, 2, m);
///     let damping = DMatrix::zeros(2, 2);
///     let stiffness = dmatrix![2.0 * k, -k; -k, k];
///     (mass, damping, stiffness)
/// })?;
/// let trajectory = sys.free_response(2.0)?;
/// assert_eq!(trajectory.column_names(), ["x1", "x1_acc", "x2", "x2_acc", "v1", "v2"]);
/// # Ok::<(), resonance_core::Error>(())
/// ```
#[derive(Clone)]
pub struct MultiDoFLinearSystem {
    type_name: String,
    parameters: Parameters,
    matrices: Option<MatricesFn>,
    pub(crate) result: Option<Arc<Trajectory>>,
    /// The attached forcing (issue 4), as (coordinate, input) pairs.
    pub(crate) forcing: Vec<(String, super::forcing::Forcing)>,
}

impl Default for MultiDoFLinearSystem {
    fn default() -> Self {
        Self::new()
    }
}

impl MultiDoFLinearSystem {
    /// An empty system: add constants, coordinates, speeds and the matrices.
    pub fn new() -> Self {
        Self::named("MultiDoFLinearSystem")
    }

    /// An empty system printed under another type name (for built-in systems).
    pub fn named(type_name: &str) -> Self {
        Self {
            type_name: type_name.to_string(),
            parameters: Parameters::new(),
            matrices: None,
            result: None,
            forcing: Vec::new(),
        }
    }

    /// Sets the function that computes `(M, C, K)` from the named constants (or
    /// measurements of constants); the names are checked now, the shapes when used.
    pub fn set_canonical_matrices<const N: usize, F>(
        &mut self,
        arguments: [&str; N],
        f: F,
    ) -> Result<()>
    where
        F: Fn([f64; N]) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) + Send + Sync + 'static,
    {
        self.parameters.bind_constants(COEFFICIENTS, &arguments)?;
        self.matrices = Some(Arc::new(move |args: &[f64]| {
            let mut a = [0.0; N];
            a.copy_from_slice(args);
            f(a)
        }));
        Ok(())
    }

    /// Sets the matrices function with arguments known only at run time (for systems
    /// derived symbolically).
    pub(crate) fn set_matrices_function(
        &mut self,
        arguments: &[&str],
        f: MatricesFn,
    ) -> Result<()> {
        self.parameters.bind_constants(COEFFICIENTS, arguments)?;
        self.matrices = Some(f);
        Ok(())
    }

    /// The state matrix A of x' = A x for the state (coordinates, speeds).
    pub fn state_matrix(&self) -> Result<DMatrix<f64>> {
        Ok(self.canonical_matrices()?.state_matrix())
    }

    /// The exact free response (matrix exponential) from the current coordinates and
    /// speeds, which hold at the initial time. Columns: `x1, x1_acc, ..., v1, ...`, then
    /// the measurements.
    pub fn free_response(&mut self, sampling: impl Into<Sampling>) -> Result<Arc<Trajectory>> {
        let trajectory = Arc::new(free_response(self, sampling.into())?);
        self.result = Some(Arc::clone(&trajectory));
        Ok(trajectory)
    }
}

impl System for MultiDoFLinearSystem {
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
            ("Canonical coefficients", self.matrices.is_some()),
            (
                "Configuration plot",
                self.parameters.has_configuration_drawing(),
            ),
            ("Configuration update", false),
        ]
    }
}

impl LinearSystem for MultiDoFLinearSystem {
    fn canonical_matrices(&self) -> Result<CanonicalMatrices> {
        let f = self.matrices.as_ref().ok_or(Error::MissingCoefficients)?;
        let (m, c, k) = f(&constant_arguments(&self.parameters, COEFFICIENTS));
        CanonicalMatrices::new(m, c, k, self.parameters.count(Group::Coordinate))
    }
}

crate::system::printed_as_system!(MultiDoFLinearSystem);
