//! [`RightHandSide`]: a nonlinear system's equations as an [`OdeProblem`], evaluated as a
//! run evaluates them, for a student's own integrator and for measuring their cost.

use super::equations::Rhs;
use super::ode::OdeProblem;
use crate::error::{Error, Result};
use crate::model::Model;

/// The state derivatives `y' = f(t, y)` of a nonlinear system at its current constants
/// (friction left out), by the same evaluation a run uses: arguments read from their
/// slots, mass matrix equations solved for the accelerations. Made by
/// [`NonLinearSystem::right_hand_side`](super::NonLinearSystem::right_hand_side).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// use resonance::nonlinear::OdeProblem;
/// let mut sys = SingleDoFNonLinearSystem::new();
/// sys.add_constant("g", 9.81)?;
/// sys.add_coordinate_with_speed("theta", 0.0, "omega", 0.0)?;
/// sys.set_equations(by_name(["g", "theta", "omega"], |[g, theta, omega]| {
///     [omega, -g * theta.sin()]
/// }))?;
/// let rhs = sys.right_hand_side()?;
/// let mut dy = [0.0; 2];
/// rhs.rhs(0.0, &[PI / 2.0, 3.0], &mut dy);
/// assert_eq!(dy, [3.0, -9.81]);
/// assert_eq!(rhs.dim(), 2);
/// # Ok::<(), resonance::Error>(())
/// ```
pub struct RightHandSide<'m> {
    rhs: Rhs<'m>,
    model: &'m Model,
}

impl<'m> RightHandSide<'m> {
    pub(super) fn new(model: &'m Model) -> Result<Self> {
        let (form, slots) = model.equations()?;
        model.check_count(form)?;
        let rhs = Rhs::new(&model.parameters, form, slots.to_vec(), Vec::new());
        Ok(Self { rhs, model })
    }

    /// Why the latest evaluations gave zeros instead of derivatives (a value that is not
    /// finite, a singular mass matrix), if one did.
    pub fn error(&self) -> Option<Error> {
        let fatal = self.rhs.fatal.borrow().clone()?;
        Some(self.model.fatal_error(fatal, None))
    }
}

impl OdeProblem for RightHandSide<'_> {
    fn dim(&self) -> usize {
        2 * self.rhs.n
    }

    /// Writes the derivatives into `dy`; on a value that is not finite or a singular mass
    /// matrix it writes zeros and keeps the reason for [`RightHandSide::error`].
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.rhs.eval(t, y, dy);
    }
}
