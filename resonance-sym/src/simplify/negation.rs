//! Signs: whether an expression reads as negative, and negation that stays canonical.

use super::products::mul;
use super::sums::add;
use crate::expr::{split_coeff, Expr, Node};

/// Whether `e` reads as negative: a negative number, a product with a negative coefficient,
/// or a sum whose first term reads as negative. Negating flips the answer (except for
/// zero), which makes `sin(-x) = -sin(x)` and `-g*l*m*(1 - cos(theta))` canonical.
pub(crate) fn reads_negative(e: &Expr) -> bool {
    match e.node() {
        Node::Number(n) => n.is_negative(),
        Node::Mul(_) => split_coeff(e).0.is_negative(),
        Node::Add(v) => reads_negative(&v[0]),
        _ => false,
    }
}

pub(super) fn neg(e: &Expr) -> Expr {
    match e.node() {
        // Term by term, so that `mul` may call this on a sum factor without recursing.
        Node::Add(terms) => add(terms
            .iter()
            .map(|t| mul(vec![Expr::int(-1), t.clone()]))
            .collect()),
        _ => mul(vec![Expr::int(-1), e.clone()]),
    }
}
