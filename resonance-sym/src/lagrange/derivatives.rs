//! Derivatives and substitutions over many expressions at once, sharing one memo table.

use crate::calculus::{derive, subs};
use crate::expr::{Expr, FastMap};
use crate::Error;

/// The directional derivatives `Σⱼ ∂e/∂xⱼ tⱼ` of several expressions along the
/// `tangents` (any expressions, usually fresh constants), in one pass with a shared memo
/// table: what forward-mode automatic differentiation (dual numbers) of the compiled
/// expressions computes, as expressions.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::{lagrange::directional_derivatives, Expr, Scope};
/// let mut s = Scope::new();
/// let x = s.coordinate("x")?;
/// let t = Expr::constant("t_x")?;
/// let d = directional_derivatives(&[s.parse("x^3")?], &[x], &[t])?;
/// assert_eq!(d[0].to_string(), "3*t_x*x^2");
/// # Ok::<(), resonance::sym::Error>(())
/// ```
pub fn directional_derivatives(
    exprs: &[Expr],
    vars: &[Expr],
    tangents: &[Expr],
) -> Result<Vec<Expr>, Error> {
    if vars.len() != tangents.len() {
        return Err(Error::Length {
            what: "tangents",
            expected: vars.len(),
            found: tangents.len(),
        });
    }
    let atom = |a: &Expr| {
        Ok(match vars.iter().position(|v| v == a) {
            Some(j) => tangents[j].clone(),
            None => Expr::int(0),
        })
    };
    let mut memo = FastMap::default();
    exprs.iter().map(|e| derive(e, &atom, &mut memo)).collect()
}

/// `out[j][k] = ∂exprs[k]/∂vars[j]`, one pass per variable over all the expressions with
/// a shared memo table.
pub(super) fn diff_all(exprs: &[Expr], vars: &[Expr]) -> Vec<Vec<Expr>> {
    vars.iter()
        .map(|var| {
            let atom = |a: &Expr| Ok(Expr::int(i64::from(a == var)));
            let mut memo = FastMap::default();
            exprs
                .iter()
                .map(|e| derive(e, &atom, &mut memo).unwrap_or_else(|_| Expr::int(0)))
                .collect()
        })
        .collect()
}

/// Substitutes `pairs` into every expression, sharing the work.
pub(super) fn subs_all<'a>(
    exprs: impl IntoIterator<Item = &'a Expr>,
    pairs: &[(Expr, Expr)],
    memo: &mut FastMap<usize, Expr>,
) -> Vec<Expr> {
    let map: FastMap<usize, Expr> = pairs.iter().map(|(f, t)| (f.id(), t.clone())).collect();
    exprs.into_iter().map(|e| subs(e, &map, memo)).collect()
}
