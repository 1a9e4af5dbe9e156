//! Functions in canonical form: values at numbers, exact sin and cos at multiples of π/2,
//! odd/even symmetry, and the inverse pairs of real arguments (`ln(exp x) = x`).

use super::negation::{neg, reads_negative};
use super::products::mul;
use crate::expr::{split_coeff, Expr, Func, Node};
use crate::number::Number;

/// Exact values of sin and cos at rational multiples of π that are multiples of π/2.
fn trig_at_pi(f: Func, x: &Expr) -> Option<Expr> {
    let (c, rest) = split_coeff(x);
    let c = match (c, rest) {
        (c, [p]) if matches!(p.node(), Node::Pi) => c,
        _ => return None,
    };
    let twice = (c * Number::int(2)).as_integer()?;
    let quarter = twice.rem_euclid(4); // angle = quarter * π/2 (mod 2π)
    let value = match (f, quarter) {
        (Func::Sin, 0 | 2) | (Func::Cos, 1 | 3) | (Func::Tan, 0 | 2) => 0,
        (Func::Sin, 1) | (Func::Cos, 0) => 1,
        (Func::Sin, 3) | (Func::Cos, 2) => -1,
        _ => return None,
    };
    Some(Expr::int(value))
}

/// `f(x)` in canonical form.
pub(crate) fn function(f: Func, x: &Expr) -> Expr {
    if let Some(n) = x.as_number() {
        if let Some(v) = function_of_number(f, n) {
            return v;
        }
    }
    if matches!(f, Func::Sin | Func::Cos | Func::Tan) {
        if let Some(v) = trig_at_pi(f, x) {
            return v;
        }
    }
    let negative = reads_negative(x);
    match (f, x.node()) {
        (Func::Sin | Func::Tan | Func::Sign, _) if negative => return neg(&function(f, &neg(x))),
        (Func::Cos | Func::Abs, _) if negative => return function(f, &neg(x)),
        (Func::Exp, Node::Function(Func::Ln, y)) => return y.clone(),
        (Func::Ln, Node::Function(Func::Exp, y)) => return y.clone(),
        (Func::Abs, Node::Function(Func::Abs | Func::Exp, _)) => return x.clone(),
        (Func::Abs, Node::Pow(_, e))
            if e.as_number()
                .and_then(Number::as_integer)
                .is_some_and(|k| k % 2 == 0) =>
        {
            return x.clone()
        }
        (Func::Sign, Node::Function(Func::Sign, _)) => return x.clone(),
        (Func::Sign, Node::Function(Func::Exp, _)) => return Expr::int(1),
        (Func::Abs | Func::Sign, Node::Mul(_)) => {
            // The coefficient is positive here (a negative one was handled above).
            let (c, rest) = split_coeff(x);
            if !c.is_one() {
                let inner = function(f, &mul(rest.to_vec()));
                let outer = if f == Func::Abs { c } else { Number::ONE };
                return mul(vec![Expr::number(outer), inner]);
            }
        }
        _ => {}
    }
    Expr::intern(Node::Function(f, x.clone()))
}

fn function_of_number(f: Func, n: Number) -> Option<Expr> {
    let exact = |v: i64| Some(Expr::int(v));
    match (f, n) {
        (Func::Sin | Func::Tan, _) if n.is_zero() => exact(0),
        (Func::Cos | Func::Exp, _) if n.is_zero() => exact(1),
        (Func::Ln, _) if n.is_one() => exact(0),
        (Func::Abs, Number::Rational(..)) => {
            Some(Expr::number(if n.is_negative() { -n } else { n }))
        }
        (Func::Sign, Number::Rational(..)) => exact(if n.is_zero() {
            0
        } else if n.is_negative() {
            -1
        } else {
            1
        }),
        (Func::Ln, Number::Float(x)) if x <= 0.0 => None,
        (_, Number::Float(x)) => Some(Expr::number(Number::float(f.apply(x)))),
        _ => None,
    }
}
