//! `resonance-sym`: the symbolic engine of resonance, written for mechanics.
//!
//! * [`Expr`]: hash-consed canonical expressions over constants, `time`, generalized
//!   coordinates and their time derivatives, exact rationals and floats, `+ - * / ^`, and
//!   sin cos tan exp ln sqrt abs sign.
//! * Canonical form on construction, with the textbook trigonometric contractions
//!   ([`simplify`]); [`Expr::expand`], [`Expr::factor_terms`], [`Expr::collect`] on demand.
//! * Calculus: [`Expr::diff`], the total time derivative [`Expr::dt`], [`Expr::subs`],
//!   [`Expr::linearize`] (first-order Taylor), [`jacobian`], [`Expr::hessian`],
//!   [`hessians`], [`dt_all`].
//! * [`Scope`] parses text such as `m*l^2*omega^2/2 - m*g*l*(1 - cos(theta))`.
//! * [`Program`] compiles an expression vector to a flat, allocation-free evaluator.
//! * Printing: `Display` (parseable text), [`Expr::to_unicode`], [`Expr::to_latex`].
//!
//! Limits: expressions are real (`ln(exp x) = x`, `|x|² = x²`); building, measuring and
//! freeing are iterative, but printing, differentiating and evaluating recurse, so an
//! expression nested tens of thousands of levels deep (built by hand; the parser stops at
//! [`parse::MAX_DEPTH`]) can exhaust the stack there; float arithmetic is not associative, so
//! float coefficients may differ in the last bit with the order of construction.
//!
//! The crate is pure Rust and light, because the `#[system]` macro depends on it and every
//! user compiles it. Everything is deterministic: equal expressions are one node, and the
//! canonical order is structural, so output does not depend on construction order.
//!
//! Programs reach this crate through the `resonance` facade as `resonance::sym`, with
//! [`Scope`], [`Lagrange`] and [`Expr`] also in `resonance::prelude`; the example is written
//! with those paths.
//!
//! ```
//! # mod resonance { pub mod sym { pub use resonance_sym::*; } }
//! use resonance::sym::Scope;
//!
//! let mut s = Scope::new();
//! s.constants(["m", "g", "l"])?;
//! let theta = s.coordinate_with_speed("theta", "omega")?;
//! let lagrangian = s.parse("m*l^2*omega^2/2 - m*g*l*(1 - cos(theta))")?;
//! let p = lagrangian.diff(&theta.dt()?)?;              // ∂L/∂θ̇
//! let eom = p.dt()? - lagrangian.diff(&theta)?;        // d/dt ∂L/∂θ̇ − ∂L/∂θ
//! assert_eq!(eom.to_string(), "l^2*m*omega' + g*l*m*sin(theta)");
//! assert_eq!(eom.to_latex(), r"l^{2} m \dot{\omega} + g l m \sin\left(\theta\right)");
//! # Ok::<(), resonance::sym::Error>(())
//! ```

#![warn(missing_docs)]

pub mod calculus;
pub mod emit;
pub mod error;
pub mod eval;
pub mod expr;
pub mod lagrange;
pub mod names;
pub mod number;
pub mod parse;
pub mod print;
pub mod simplify;

pub use calculus::{dt_all, hessians, jacobian};
pub use error::Error;
pub use eval::Program;
pub use expr::{Expr, Func, Node};
pub use lagrange::{EquationsOfMotion, Lagrange, Linearization, Term};
pub use number::Number;
pub use parse::Scope;
pub use print::{latex_matrix, textbook_matrix, Textbook};

/// The README section's examples run as doc tests, so the text cannot go stale.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
