//! Sums in canonical form: flattened, like terms collected by their non-numeric factors,
//! exact constants summed, terms sorted as the book writes them, then the trigonometric
//! contractions until none applies.

use super::trig::contract_trig;
use crate::expr::{base_exp, split_coeff, Expr, FastMap, Node};
use crate::number::Number;

/// Small inputs are grouped by linear scan; larger ones through a hash of the key.
pub(super) const LINEAR: usize = 12;

/// Combined hash of a slice of interned expressions (their cached hashes).
fn slice_hash(v: &[Expr]) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = crate::expr::FxHasher::default();
    v.hash(&mut h);
    h.finish()
}

/// A sum in canonical form.
pub(crate) fn add(terms: Vec<Expr>) -> Expr {
    add_rounds(terms, 8)
}

/// A sum, with at most `rounds` more passes of the trigonometric contractions (a bound
/// that keeps the rewriting finite whatever the input).
fn add_rounds(terms: Vec<Expr>, rounds: u8) -> Expr {
    let mut flat = Vec::with_capacity(terms.len());
    for t in terms {
        match t.node() {
            Node::Add(v) => flat.extend(v.iter().cloned()),
            _ => flat.push(t),
        }
    }
    let mut constant = Number::ZERO;
    // (a term with this rest, the summed coefficient, whether the coefficient changed)
    let mut collected: Vec<(Expr, Number, bool)> = Vec::with_capacity(flat.len());
    let mut index: FastMap<u64, Vec<usize>> = FastMap::default();
    let hashed = flat.len() > LINEAR;
    for t in flat {
        if let Some(n) = t.as_number() {
            constant = constant + n;
            continue;
        }
        let (c, rest) = split_coeff(&t);
        let key = if hashed { slice_hash(rest) } else { 0 };
        let found = if hashed {
            index.get(&key).and_then(|candidates| {
                candidates
                    .iter()
                    .copied()
                    .find(|&i| split_coeff(&collected[i].0).1 == rest)
            })
        } else {
            collected
                .iter()
                .position(|(u, _, _)| split_coeff(u).1 == rest)
        };
        match found {
            Some(i) => {
                collected[i].1 = collected[i].1 + c;
                collected[i].2 = true;
            }
            None => {
                if hashed {
                    index.entry(key).or_default().push(collected.len());
                }
                collected.push((t.clone(), c, false));
            }
        }
    }
    // Undefined (NaN) absorbs everything: x + 0/0 is undefined, not a sum.
    if constant.to_f64().is_nan() || collected.iter().any(|(_, c, _)| c.to_f64().is_nan()) {
        return Expr::undefined();
    }
    let mut out: Vec<Expr> = collected
        .into_iter()
        .filter(|(_, c, _)| !c.is_zero())
        .map(|(t, c, changed)| {
            if changed {
                with_coeff_slice(c, split_coeff(&t).1)
            } else {
                t
            }
        })
        .collect();
    if !constant.is_zero() {
        out.push(Expr::number(constant));
    }
    out.sort_by(term_order);
    if out.len() >= 2
        && rounds > 0
        && let Some(rewritten) = contract_trig(&out)
    {
        return add_rounds(rewritten, rounds - 1);
    }
    match out.len() {
        0 => Expr::number(Number::ZERO),
        1 => out.pop().unwrap_or_else(|| Expr::int(0)),
        _ => Expr::intern(Node::Add(out)),
    }
}

/// The order of the terms of a sum: by the highest time derivative of a coordinate among
/// the term's factors, highest first; then by the degree in the coordinates and their
/// derivatives, highest first; then canonically. Equations of motion then read as the book
/// writes them, accelerations first (`l^2*m*theta'' + g*l*m*sin(theta)`), and polynomials
/// by falling degree (`x^3 + 3*x^2 + 3*x + 1`).
pub(crate) fn term_order(a: &Expr, b: &Expr) -> std::cmp::Ordering {
    fn key(t: &Expr) -> (i16, i64) {
        let mut highest = -1;
        let mut degree: i64 = 0;
        for f in split_coeff(t).1 {
            let (base, exp) = base_exp(f);
            if let Some(order) = base.derivative_order() {
                highest = highest.max(i16::from(order));
                let k = exp.as_number().and_then(Number::as_integer).unwrap_or(1);
                degree = degree.saturating_add(k);
            }
        }
        (highest, degree)
    }
    key(b).cmp(&key(a)).then_with(|| a.cmp(b))
}

/// `c * f1 * f2 * ...` for canonical, sorted factors without coefficient.
pub(super) fn with_coeff_slice(c: Number, rest: &[Expr]) -> Expr {
    match (c.is_one(), rest.len()) {
        (true, 1) => rest[0].clone(),
        (true, _) => Expr::intern(Node::Mul(rest.to_vec())),
        _ => {
            let mut v = Vec::with_capacity(rest.len() + 1);
            v.push(Expr::number(c));
            v.extend(rest.iter().cloned());
            Expr::intern(Node::Mul(v))
        }
    }
}
