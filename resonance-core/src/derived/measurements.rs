//! Measurements given as expressions of a system's names, compiled once.

use std::sync::Arc;

use resonance_sym::{Program, Scope, Term};

use super::{parameter_name, Shared};
use crate::error::Result;
use crate::parameters::Group;
use crate::system::System;

/// Measurements given as expressions (text or [`Expr`](resonance_sym::Expr)) of a system's constants,
/// coordinates, speeds, earlier measurements and `time`; compiled once.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// use resonance::derived::ExpressionMeasurements;
/// let mut sys = MultiDoFLinearSystem::new();
/// sys.add_constant("l", 2.0)?;
/// sys.add_coordinate_with_speed("theta", 0.5, "omega", 0.0)?;
/// sys.add_measurement_expression("x", "l*sin(theta)")?;
/// assert_eq!(sys.measurement("x")?, 2.0 * 0.5_f64.sin());
/// # Ok::<(), resonance::Error>(())
/// ```
pub trait ExpressionMeasurements: System {
    /// Adds measurement `name`, the value of `expression`.
    fn add_measurement_expression(&mut self, name: &str, expression: impl Term) -> Result<()>
    where
        Self: Sized,
    {
        let p = self.model().parameters();
        let mut scope = Scope::new();
        for c in p.names(Group::Constant).chain(p.names(Group::Measurement)) {
            scope.constant(c)?;
        }
        let coordinates: Vec<&str> = p.names(Group::Coordinate).collect();
        let speeds: Vec<&str> = p.names(Group::Speed).collect();
        for (i, q) in coordinates.iter().enumerate() {
            match speeds.get(i) {
                Some(u) => scope.coordinate_with_speed(q, u)?,
                None => scope.coordinate(q)?,
            };
        }
        let e = expression.to_expr(&scope)?;
        let inputs = e.variables();
        let arguments: Vec<String> = inputs.iter().map(parameter_name).collect();
        let program = Shared::new(Program::compile(std::slice::from_ref(&e), &inputs)?);
        self.model_mut().add_measurement_function(
            name,
            &arguments,
            Arc::new(move |args: &[f64]| program.eval(args, |out| out[0])),
        )
    }
}

impl<S: System> ExpressionMeasurements for S {}
