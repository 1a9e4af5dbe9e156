//! Powers in canonical form: exact numeric powers and roots, `(a*b)^n = a^n b^n`,
//! `(x^a)^n = x^(a n)` and `|x|^(2k) = x^(2k)` for integer exponents.

use super::content::primitive_part;
use super::products::mul;
use crate::expr::{Expr, Func, Node};
use crate::number::Number;

/// `base ^ exp` in canonical form.
pub(crate) fn pow(base: &Expr, exp: &Expr) -> Expr {
    if let Some(e) = exp.as_number() {
        if e.is_zero() {
            return Expr::int(1);
        }
        if e.is_one() {
            return base.clone();
        }
        if let Some(b) = base.as_number()
            && let Some(v) = pow_numbers(b, e)
        {
            return v;
        }
        if let Some(k) = e.as_integer() {
            match base.node() {
                Node::Add(_) => {
                    let (content, primitive) = primitive_part(base);
                    if !content.is_one() {
                        let c = content.powi(k).map_or_else(Expr::undefined, Expr::number);
                        return mul(vec![c, pow(&primitive, exp)]);
                    }
                }
                Node::Pow(b, x) => return pow(b, &mul(vec![x.clone(), exp.clone()])),
                Node::Mul(v) => return mul(v.iter().map(|f| pow(f, exp)).collect()),
                Node::Function(Func::Abs, x) if k % 2 == 0 => return pow(x, exp),
                Node::Function(Func::Exp, x) => {
                    return Expr::function(Func::Exp, &mul(vec![x.clone(), exp.clone()]))
                }
                _ => {}
            }
        }
    }
    if base.is_one() {
        return Expr::int(1);
    }
    Expr::intern(Node::Pow(base.clone(), exp.clone()))
}

/// Numeric powers that have a numeric value; `None` keeps the power symbolic (`sqrt(2)`).
fn pow_numbers(b: Number, e: Number) -> Option<Expr> {
    if b.is_zero() {
        return Some(if e.is_negative() {
            Expr::undefined()
        } else {
            Expr::int(0)
        });
    }
    if b.is_one() {
        return Some(Expr::int(1));
    }
    if let Some(k) = e.as_integer() {
        return Some(b.powi(k).map_or_else(Expr::undefined, Expr::number));
    }
    match (b, e) {
        (Number::Rational(..), Number::Rational(p, q)) => {
            let root = b.exact_root(q)?;
            Some(root.powi(p).map_or_else(Expr::undefined, Expr::number))
        }
        _ if !b.is_negative() || e.to_f64().fract() == 0.0 => {
            Some(Expr::number(Number::float(b.to_f64().powf(e.to_f64()))))
        }
        _ => None,
    }
}
