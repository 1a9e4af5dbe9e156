//! Functions in canonical form: values at numbers, exact sin and cos at multiples of π/2
//! and the inverse functions at 0, ±1 (`acos(0) = π/2`), odd/even symmetry
//! (`acos(−x) = π − acos x`), and the inverse pairs of real arguments (`ln(exp x) = x`,
//! `sin(asin x) = x`); `atan2(y, x)` with a positive number x is `atan(y/x)`.

use super::negation::{neg, reads_negative};
use super::powers::pow;
use super::products::mul;
use super::sums::add;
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
    if let Some(n) = x.as_number()
        && let Some(v) = function_of_number(f, n)
    {
        return v;
    }
    if matches!(f, Func::Sin | Func::Cos | Func::Tan)
        && let Some(v) = trig_at_pi(f, x)
    {
        return v;
    }
    let negative = reads_negative(x);
    match (f, x.node()) {
        (
            Func::Sin | Func::Tan | Func::Sign | Func::Sinh | Func::Tanh | Func::Asin | Func::Atan,
            _,
        ) if negative => return neg(&function(f, &neg(x))),
        (Func::Cos | Func::Abs | Func::Cosh, _) if negative => return function(f, &neg(x)),
        (Func::Acos, _) if negative => {
            return add(vec![Expr::pi(), neg(&function(f, &neg(x)))]);
        }
        (Func::Exp, Node::Function(Func::Ln, y)) => return y.clone(),
        (Func::Ln, Node::Function(Func::Exp, y)) => return y.clone(),
        (Func::Sin, Node::Function(Func::Asin, y))
        | (Func::Cos, Node::Function(Func::Acos, y))
        | (Func::Tan, Node::Function(Func::Atan, y)) => return y.clone(),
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
    let pi_over = |k: i64| Some(mul(vec![Expr::number(Number::Rational(1, k)), Expr::pi()]));
    match (f, n) {
        (Func::Sin | Func::Tan | Func::Sinh | Func::Tanh | Func::Asin | Func::Atan, _)
            if n.is_zero() =>
        {
            exact(0)
        }
        (Func::Cos | Func::Exp | Func::Cosh, _) if n.is_zero() => exact(1),
        (Func::Ln | Func::Acos, _) if n.is_one() => exact(0),
        (Func::Acos, _) if n.is_zero() => pi_over(2),
        (Func::Asin, _) if n.is_one() => pi_over(2),
        (Func::Atan, _) if n.is_one() => pi_over(4),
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
        // Outside the domain (asin(2.0)) the function stays, like ln of a negative.
        (Func::Asin | Func::Acos, Number::Float(x)) if x.abs() > 1.0 => None,
        (_, Number::Float(x)) => Some(Expr::number(Number::float(f.apply(x)))),
        _ => None,
    }
}

/// `atan2(y, x)` in canonical form: a float when both are numbers and one is a float; the
/// exact angle on the axes; `atan(y/x)` when x is a positive number.
pub(crate) fn atan2(y: &Expr, x: &Expr) -> Expr {
    if let (Some(a), Some(b)) = (y.as_number(), x.as_number()) {
        if matches!(a, Number::Float(_)) || matches!(b, Number::Float(_)) {
            let v = a.to_f64().atan2(b.to_f64());
            if v.is_finite() {
                return Expr::number(Number::float(v));
            }
        }
        let half_pi = || mul(vec![Expr::number(Number::Rational(1, 2)), Expr::pi()]);
        match (a.is_zero(), b.is_zero()) {
            (true, false) if b.is_negative() => return Expr::pi(),
            (false, true) if a.is_negative() => return neg(&half_pi()),
            (false, true) => return half_pi(),
            _ => {}
        }
    }
    if x.as_number()
        .is_some_and(|b| !b.is_zero() && !b.is_negative())
    {
        return function(Func::Atan, &mul(vec![y.clone(), pow(x, &Expr::int(-1))]));
    }
    Expr::intern(Node::Atan2(y.clone(), x.clone()))
}
