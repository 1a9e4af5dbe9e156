//! Products in canonical form: flattened, like powers collected by base, exact
//! coefficients multiplied, sum factors made primitive, and an exact coefficient
//! distributed over a lone sum.

use super::content::primitive_part;
use super::powers::pow;
use super::sums::{add, LINEAR};
use crate::expr::{base_exp, Expr, FastMap, Node};
use crate::number::Number;

/// A product in canonical form.
pub(crate) fn mul(factors: Vec<Expr>) -> Expr {
    let mut coeff = Number::ONE;
    let mut index: FastMap<Expr, usize> = FastMap::default();
    // (the first factor with this base, the exponents of later ones)
    let mut powers: Vec<(Expr, Vec<Expr>)> = Vec::new();
    let mut stack: Vec<Expr> = factors;
    stack.reverse();
    while let Some(f) = stack.pop() {
        match f.node() {
            Node::Number(n) => coeff = coeff * *n,
            Node::Mul(v) => stack.extend(v.iter().rev().cloned()),
            _ => {
                // A sum factor is primitive: its numeric content goes to the coefficient
                // and it never reads negative (-g*(m1 + m2), not g*(-m1 - m2)). This keeps
                // products associative: (2*(x + y))*z and 2*((x + y)*z) are one node.
                let f = match f.node() {
                    Node::Add(_) => {
                        let (content, primitive) = primitive_part(&f);
                        coeff = coeff * content;
                        primitive
                    }
                    Node::Pow(b, x) if matches!(b.node(), Node::Add(_)) => {
                        match x.as_number().and_then(Number::as_integer) {
                            Some(k) => {
                                let (content, primitive) = primitive_part(b);
                                match content.powi(k) {
                                    Some(c) if !content.is_one() => {
                                        coeff = coeff * c;
                                        pow(&primitive, x)
                                    }
                                    _ => f,
                                }
                            }
                            None => f,
                        }
                    }
                    _ => f,
                };
                let (b, e) = base_exp(&f);
                let found = if powers.len() > LINEAR {
                    index.get(b).copied()
                } else {
                    powers.iter().position(|(u, _)| base_exp(u).0 == b)
                };
                match found {
                    Some(i) => powers[i].1.push(e.clone()),
                    None => {
                        if powers.len() >= LINEAR {
                            if index.is_empty() {
                                for (j, (u, _)) in powers.iter().enumerate() {
                                    index.insert(base_exp(u).0.clone(), j);
                                }
                            }
                            index.insert(b.clone(), powers.len());
                        }
                        powers.push((f.clone(), Vec::new()));
                    }
                }
            }
        }
    }
    if coeff.to_f64().is_nan() {
        return Expr::undefined();
    }
    if coeff.is_zero() {
        return Expr::number(Number::ZERO);
    }
    let mut out = Vec::with_capacity(powers.len() + 1);
    let mut again = false;
    for (first, mut more) in powers {
        let p = if more.is_empty() {
            first
        } else {
            let (b, e) = base_exp(&first);
            more.push(e.clone());
            pow(b, &add(more))
        };
        match p.node() {
            Node::Number(n) => coeff = coeff * *n,
            Node::Mul(_) => {
                again = true;
                out.push(p);
            }
            _ => out.push(p),
        }
    }
    if again {
        out.push(Expr::number(coeff));
        return mul(out);
    }
    if coeff.is_zero() {
        return Expr::number(Number::ZERO);
    }
    out.sort();
    if out.is_empty() {
        return Expr::number(coeff);
    }
    if coeff.is_one() && out.len() == 1 {
        return out.pop().unwrap_or_else(|| Expr::int(1));
    }
    if out.len() == 1 && !coeff.is_float() {
        // Only exact numbers distribute: a float coefficient times a sum stays a product,
        // so that float products stay associative (0.5*(x + y)/z reads back the same).
        if let Node::Add(terms) = out[0].node() {
            let c = Expr::number(coeff);
            return add(terms
                .iter()
                .map(|t| mul(vec![c.clone(), t.clone()]))
                .collect());
        }
    }
    if !coeff.is_one() {
        out.insert(0, Expr::number(coeff));
    }
    Expr::intern(Node::Mul(out))
}
