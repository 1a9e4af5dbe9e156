//! The numeric content of a sum (gcd of the numerators over the lcm of the denominators)
//! and its primitive part: what keeps `-g*(m1 + m2)` and `2*z*(x + y)` canonical.

use super::negation::reads_negative;
use super::sums::{add, with_coeff_slice};
use crate::expr::{split_coeff, Expr, Node};
use crate::number::Number;

/// The numeric content of a sum (gcd of the numerators over the lcm of the denominators,
/// signed so that the rest does not read negative) and the primitive sum left. Sums with a
/// float coefficient only have their sign taken out.
pub(super) fn primitive_part(sum: &Expr) -> (Number, Expr) {
    let Node::Add(terms) = sum.node() else {
        return (Number::ONE, sum.clone());
    };
    if sum.is_primitive_sum() {
        return (Number::ONE, sum.clone());
    }
    let mut content = rational_content(terms).unwrap_or(Number::ONE);
    if reads_negative(sum) {
        content = -content;
    }
    if content.is_one() {
        return (content, sum.clone());
    }
    let inv = content.recip().unwrap_or(Number::ONE);
    let scaled = terms
        .iter()
        .map(|t| {
            let (c, rest) = split_coeff(t);
            let c = c * inv;
            if rest.is_empty() {
                Expr::number(c)
            } else {
                with_coeff_slice(c, rest)
            }
        })
        .collect();
    // Dividing every term by the same number keeps them distinct, sorted and canonical,
    // except that the contractions may now apply: build through `add`.
    (content, add(scaled))
}

/// Whether the sum of these (canonical) terms is primitive: content 1, first term not
/// negative. Computed once per sum node, when it is interned.
pub(crate) fn is_primitive(terms: &[Expr]) -> bool {
    terms.first().is_none_or(|t| !reads_negative(t))
        && rational_content(terms).unwrap_or(Number::ONE).is_one()
}

/// gcd(numerators) / lcm(denominators) of the coefficients, when all are rational.
pub(super) fn rational_content(terms: &[Expr]) -> Option<Number> {
    let (mut g, mut l) = (0i64, 1i64);
    for t in terms {
        match split_coeff(t).0 {
            Number::Rational(n, d) => {
                g = gcd_i64(g, n);
                l = (l / gcd_i64(l, d)).checked_mul(d)?;
            }
            Number::Float(_) => return None,
        }
    }
    Number::rational(g.max(1), l)
}

fn gcd_i64(a: i64, b: i64) -> i64 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    i64::try_from(a).unwrap_or(1)
}
