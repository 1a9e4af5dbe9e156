//! Nonlinear systems, integrated numerically, with friction that sticks and impacts that
//! bounce.
//!
//! - [`SingleDoFNonLinearSystem`], [`MultiDoFNonLinearSystem`]: equations as explicit
//!   state derivatives ([`NonlinearSystem::set_equations`]) or in mass matrix form
//!   `M(q, t) v' = f(q, v, t)` ([`NonlinearSystem::set_mass_matrix_equations`]).
//! - [`Solver`], [`Method`]: DOP853 by default (rtol 1e-10, atol 1e-12), DOPRI5, Radau5
//!   for stiff problems (all from the `differential-equations` crate, behind our
//!   [`OdeProblem`]/[`StepObserver`] interface), and the course's fixed-step RK4.
//!   Samples are taken from the dense output exactly at the grid times.
//! - Declared switching instead of `sign(v)`: [`NonlinearSystem::add_coulomb_friction`]
//!   (sticks and slips, switch times located exactly) and [`NonlinearSystem::add_event`]
//!   with an [`EventAction`] (stop, reflect, switch a constant, jump the state).
//! - [`NonlinearSystem::linearize`]: M, C, K about an equilibrium, exact with dual
//!   numbers ([`Equations`], [`MassMatrixEquations`]).

mod equations;
mod events;
mod linearize;
mod multi;
mod ode;
mod rk4;
mod single;
mod system;

pub use equations::{Equations, MassMatrixEquations};
pub use events::{Crossing, EventAction, EventRecord, MAX_EVENTS};
pub use linearize::Linearization;
pub use multi::MultiDoFNonLinearSystem;
/// The number trait generic equations are written over (from `num-dual`).
pub use num_dual::DualNum;
pub use ode::{integrate, Control, IntegrationStats, Method, OdeProblem, Solver, StepObserver};
pub use single::SingleDoFNonLinearSystem;
pub use system::{NonlinearCore, NonlinearSystem, RunStats};
