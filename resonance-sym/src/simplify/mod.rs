//! The canonical form, applied by every constructor, and the opt-in rewrites.
//!
//! Automatic (cheap, always safe for real arguments): flattening, exact arithmetic,
//! like-term and like-power collection, a numeric coefficient distributed over a single sum
//! (`2*(x + y)` is `2*x + 2*y`, as in SymPy; a sum beside other factors is kept primitive
//! instead, `2*z*(x + y)`, which keeps products associative), `(a*b)^n = a^n b^n` and
//! `(x^a)^n = x^(a n)` for integer `n`, odd/even symmetry of the functions, exact values at
//! multiples of π/2, and the textbook trigonometric contractions inside sums, for any
//! common product `M`:
//!
//! * `M sin²x + M cos²x = M`, and generally the shortest of the equivalent forms of
//!   `a M sin²x + b M cos²x + c M` (`1 - cos²x` is `sin²x`);
//! * `M (cos a cos b + sin a sin b) = M cos(a − b)`, `M (cos a cos b − sin a sin b) =
//!   M cos(a + b)`, and the same for `sin(a ± b)`.
//!
//! The terms that share `M` and the angles form a group whose form depends only on its
//! value (so `cos(q1 − q2) − 3 cos q1 cos q2` and `sin q1 sin q2 − 2 cos q1 cos q2` are one
//! node): a single `cos(a ∓ b)` or `sin(a ± b)` when the coefficients allow it, else the
//! plain products. Sums are therefore the same whatever order they are built in, except
//! when one term belongs to two groups at once (`cos²q1 cos²q3` beside both `cos²q1` and
//! `cos²q3`), where the group met first wins.
//!
//! Expressions are real: `ln(exp x) = x`, `|x|² = x²`.
//!
//! Opt-in: [`Expr::expand`](crate::Expr::expand),
//! [`Expr::factor_terms`](crate::Expr::factor_terms), [`Expr::collect`](crate::Expr::collect).
//!
//! The files: `sums`, `products`, `powers` and `functions` build each kind of node, with
//! `content` (the primitive part of a sum) and `negation` (signs) beside them; `trig` holds
//! the contractions; `constructors` and `operators` are the public building API; `expand`
//! and `factor` the opt-in rewrites.

mod constructors;
mod content;
mod expand;
mod factor;
mod functions;
mod negation;
mod operators;
mod powers;
mod products;
mod sums;
mod trig;

pub(crate) use content::is_primitive;
pub(crate) use functions::{atan2, function};
pub(crate) use negation::reads_negative;
pub(crate) use powers::pow;
pub(crate) use products::mul;
pub(crate) use sums::add;
