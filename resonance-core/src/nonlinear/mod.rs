//! Nonlinear systems, integrated numerically, with friction that sticks and impacts that
//! bounce.
//!
//! - [`SingleDoFNonLinearSystem`], [`MultiDoFNonLinearSystem`] (and any type holding a
//!   nonlinear [`Model`](crate::Model)): equations as explicit
//!   state derivatives ([`NonLinearSystem::set_equations`]) or in mass matrix form
//!   `M(q, t) v' = f(q, v, t)` ([`NonLinearSystem::set_mass_matrix_equations`]).
//! - [`Solver`], [`Method`]: DOP853 by default (rtol 1e-10, atol 1e-12), DOPRI5, Radau5
//!   for stiff problems (all from the `differential-equations` crate, behind our
//!   [`OdeProblem`]/[`StepObserver`] interface), and the course's fixed-step RK4.
//!   Samples are taken from the dense output exactly at the grid times.
//! - Declared switching instead of `sign(v)`: [`NonLinearSystem::add_coulomb_friction`]
//!   (sticks and slips, switch times located exactly) and [`NonLinearSystem::add_event`]
//!   with an [`EventAction`] (stop, reflect, switch a constant, jump the state).
//! - [`NonLinearSystem::linearize`]: M, C, K about an equilibrium, exact with dual
//!   numbers ([`Equations`], [`MassMatrixEquations`]).
//!
//! Files: `system` (the trait), `attach` (equations, friction and events attached to the
//! model), `run` (one integration and its results), `equations` (the right-hand side and
//! friction modes), `events` (locating and applying events), `ode` and `rk4` (the solvers),
//! `linearize`, and `single` and `multi` (the two system types).

mod attach;
mod equations;
mod events;
mod linearize;
mod multi;
mod ode;
mod right_hand_side;
mod rk4;
mod run;
mod single;
mod system;

pub use equations::{Equations, MassMatrixEquations};
pub(crate) use equations::{Form, LevelsFn, MassFn, EQUATIONS};
pub(crate) use events::{ActionKind, EventFn};
pub use events::{Crossing, EventAction, EventRecord, MAX_EVENTS};
pub use linearize::Linearization;
pub(crate) use linearize::{equilibrium, linearize};
pub use multi::MultiDoFNonLinearSystem;
/// The number trait generic equations are written over (from `num-dual`).
pub use num_dual::DualNum;
pub use ode::{integrate, Control, IntegrationStats, Method, OdeProblem, Solver, StepObserver};
pub use right_hand_side::RightHandSide;
pub use run::RunStats;
pub use single::SingleDoFNonLinearSystem;
pub use system::NonLinearSystem;
