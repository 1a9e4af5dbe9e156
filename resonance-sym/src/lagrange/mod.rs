//! Lagrange's method: from the kinetic energy T, the potential energy V, Rayleigh's
//! dissipation function R and the generalized forces Q to the equations of motion
//!
//! ```text
//! d/dt ∂L/∂q̇ₖ − ∂L/∂qₖ + ∂R/∂q̇ₖ = Qₖ,   L = T − V,
//! ```
//!
//! in mass-matrix form `M(q) q̈ = f(q, q̇, t)`, and their linearization about an operating
//! point to `M δq̈ + C δq̇ + K δq = F(t)`.
//!
//! Why this route is fast: T is read off its structure as the quadratic form
//! `½ q̇ᵀ M q̇ + bᵀ q̇ + T₀` (no expansion), so M comes without differentiating, and the
//! velocity terms of f come from the Christoffel symbols of M, whose entries are small
//! products: the accelerations are never created, and the three parts of each symbol
//! cancel before anything is multiplied by the speeds. A kinetic energy that is not
//! quadratic in the speeds is differentiated as it is. The linearization differentiates f
//! with the other half of the operating point put in first (at rest the velocity terms
//! vanish), each variable over all the equations with one shared memo table. M is never
//! inverted symbolically.
//!
//! ```
//! # mod resonance { pub mod sym { pub use resonance_sym::*; } }
//! use resonance::sym::{Lagrange, Scope};
//! let mut s = Scope::new();
//! s.constants(["m", "g", "l"])?;
//! s.coordinate_with_speed("theta", "omega")?;
//! let mut pendulum = Lagrange::new(&s)?;
//! pendulum
//!     .kinetic_energy("m*l^2*omega^2/2")?
//!     .potential_energy("-m*g*l*cos(theta)")?;
//! let eom = pendulum.equations_of_motion()?;
//! assert_eq!(eom.mass_matrix()[0][0].to_string(), "l^2*m");
//! assert_eq!(eom.forcing()[0].to_string(), "-g*l*m*sin(theta)");
//! let lin = eom.linearize(&[("theta", 0.into())])?;
//! assert_eq!(lin.stiffness()[0][0].to_string(), "g*l*m");
//! # Ok::<(), resonance::sym::Error>(())
//! ```
//!
//! The files: `term` (what inputs accept), `builder` ([`Lagrange`]), `quadratic` and
//! `inertia` (the route through the quadratic form of T), `equations`
//! ([`EquationsOfMotion`]), `linearization` ([`Linearization`]), `derivatives` (shared
//! passes over many expressions, [`directional_derivatives`]), `sign` (the sign of an
//! inertia for positive constants) and `display` (printing).

mod builder;
mod derivatives;
mod display;
mod equations;
mod inertia;
mod linearization;
mod quadratic;
mod sign;
mod term;

pub use builder::Lagrange;
pub use derivatives::directional_derivatives;
pub use equations::EquationsOfMotion;
pub use linearization::Linearization;
pub use term::Term;
