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
//! Opt-in: [`Expr::expand`], [`Expr::factor_terms`], [`Expr::collect`].

use std::ops;

use crate::expr::{base_exp, split_coeff, Expr, FastMap, Func, Node};
use crate::number::Number;

/// Small inputs are grouped by linear scan; larger ones through a hash of the key.
const LINEAR: usize = 12;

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
    if out.len() >= 2 && rounds > 0 {
        if let Some(rewritten) = contract_trig(&out) {
            return add_rounds(rewritten, rounds - 1);
        }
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
fn with_coeff_slice(c: Number, rest: &[Expr]) -> Expr {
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

/// The numeric content of a sum (gcd of the numerators over the lcm of the denominators,
/// signed so that the rest does not read negative) and the primitive sum left. Sums with a
/// float coefficient only have their sign taken out.
fn primitive_part(sum: &Expr) -> (Number, Expr) {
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
fn rational_content(terms: &[Expr]) -> Option<Number> {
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

/// `base ^ exp` in canonical form.
pub(crate) fn pow(base: &Expr, exp: &Expr) -> Expr {
    if let Some(e) = exp.as_number() {
        if e.is_zero() {
            return Expr::int(1);
        }
        if e.is_one() {
            return base.clone();
        }
        if let Some(b) = base.as_number() {
            if let Some(v) = pow_numbers(b, e) {
                return v;
            }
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

fn neg(e: &Expr) -> Expr {
    match e.node() {
        // Term by term, so that `mul` may call this on a sum factor without recursing.
        Node::Add(terms) => add(terms
            .iter()
            .map(|t| mul(vec![Expr::int(-1), t.clone()]))
            .collect()),
        _ => mul(vec![Expr::int(-1), e.clone()]),
    }
}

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

// --- trigonometric contraction -------------------------------------------------------
//
// The terms of a sum that differ only by trigonometric factors form groups, and each group
// is rewritten to a normal form that depends only on the group's value, not on how the
// sum was built: so `(cc + ss) - 3 cc` and `-2 cc + ss` give the same node.
//
// * angle groups, for two angles a < b and a common rest M: the coefficients p of
//   `M cos a cos b` and r of `M sin a sin b`, where `cos(a - b)` counts as (1, 1) and
//   `cos(a + b)` as (1, -1). Normal form: `p M cos(a - b)` when p = r, `p M cos(a + b)`
//   when p = -r, else the two products. Likewise x of `M sin a cos b` and y of
//   `M cos a sin b`, with `sin(a + b)` as (1, 1) and `sin(a - b)` as (1, -1).
// * square groups, for an angle x and a rest M: a `M sin²x` + b `M cos²x` + c `M`, rewritten
//   to the form with the fewest terms (sin² + cos² = 1); when that does not make it
//   shorter the group is left as written.

#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
enum Kind {
    /// M sin²x
    Sin2,
    /// M cos²x
    Cos2,
    /// M cos a cos b
    CosCos,
    /// M sin a sin b
    SinSin,
    /// M cos(a - b)
    CosDiff,
    /// M cos(a + b)
    CosSum,
    /// M sin a cos b
    SinCos,
    /// M cos a sin b
    CosSin,
    /// M sin(a + b)
    SinSum,
    /// M sin(a - b)
    SinDiff,
}

/// Which family a group belongs to (part of its key).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
enum Family {
    Squares,
    Cosines,
    Sines,
}

type GroupKey = (Family, usize, usize, Vec<usize>);

/// One way to read a term as a member of a group.
struct Reading {
    key: GroupKey,
    kind: Kind,
    /// +1 or -1: `sin(b - a)` is read as `-sin(a - b)`.
    sign: i64,
    a: Expr,
    b: Expr,
    rest: Vec<Expr>,
}

fn trig_factor(e: &Expr) -> Option<(Func, &Expr, i64)> {
    let (b, x) = base_exp(e);
    let k = x.as_number()?.as_integer()?;
    match b.node() {
        Node::Function(f @ (Func::Sin | Func::Cos), a) => Some((*f, a, k)),
        _ => None,
    }
}

/// `(a, b)` in canonical order, and whether they were swapped.
fn oriented<'a>(u: &'a Expr, v: &'a Expr) -> (&'a Expr, &'a Expr, bool) {
    if u <= v {
        (u, v, false)
    } else {
        (v, u, true)
    }
}

fn readings(term: &Expr) -> Vec<Reading> {
    let (_, factors) = split_coeff(term);
    let trig: Vec<(usize, Func, &Expr, i64)> = factors
        .iter()
        .enumerate()
        .filter_map(|(i, f)| trig_factor(f).map(|(g, a, k)| (i, g, a, k)))
        .collect();
    let mut out = Vec::new();
    if trig.is_empty() {
        return out;
    }
    let rest_without = |skip: &[usize]| -> Vec<Expr> {
        factors
            .iter()
            .enumerate()
            .filter(|(i, _)| !skip.contains(i))
            .map(|(_, f)| f.clone())
            .collect()
    };
    let mut push = |family: Family, kind: Kind, sign: i64, a: &Expr, b: &Expr, rest: Vec<Expr>| {
        let key = (family, a.id(), b.id(), rest.iter().map(Expr::id).collect());
        out.push(Reading {
            key,
            kind,
            sign,
            a: a.clone(),
            b: b.clone(),
            rest,
        });
    };
    for &(i, f, x, k) in &trig {
        // A rest with a sine or cosine of the same angle would merge with the rewritten
        // square (sin x cos²x is not read as a square group).
        let same_angle = trig.iter().filter(|t| t.2 == x).count() > 1;
        if k == 2 && !same_angle {
            let kind = if f == Func::Sin {
                Kind::Sin2
            } else {
                Kind::Cos2
            };
            push(Family::Squares, kind, 1, x, x, rest_without(&[i]));
        }
    }
    for (n, &(i, f, u, k)) in trig.iter().enumerate() {
        for &(j, g, v, l) in &trig[n + 1..] {
            if k != 1 || l != 1 || u == v {
                continue;
            }
            let (a, b, swapped) = oriented(u, v);
            let rest = rest_without(&[i, j]);
            match (f, g) {
                (Func::Cos, Func::Cos) => push(Family::Cosines, Kind::CosCos, 1, a, b, rest),
                (Func::Sin, Func::Sin) => push(Family::Cosines, Kind::SinSin, 1, a, b, rest),
                // sin u cos v: sin a cos b, or (swapped) cos a sin b.
                (Func::Sin, _) => {
                    let kind = if swapped { Kind::CosSin } else { Kind::SinCos };
                    push(Family::Sines, kind, 1, a, b, rest)
                }
                _ => {
                    let kind = if swapped { Kind::SinCos } else { Kind::CosSin };
                    push(Family::Sines, kind, 1, a, b, rest)
                }
            }
        }
    }
    // cos(u ± v) and sin(u ± v) of a two-term argument.
    for &(i, f, x, k) in &trig {
        let Node::Add(parts) = x.node() else { continue };
        if k != 1 || parts.len() != 2 {
            continue;
        }
        let (u, t) = (&parts[0], &parts[1]);
        let difference = reads_negative(t);
        let v = if difference { neg(t) } else { t.clone() };
        if *u == v {
            continue;
        }
        let (a, b, swapped) = oriented(u, &v);
        let rest = rest_without(&[i]);
        match (f, difference) {
            (Func::Cos, true) => push(Family::Cosines, Kind::CosDiff, 1, a, b, rest),
            (Func::Cos, false) => push(Family::Cosines, Kind::CosSum, 1, a, b, rest),
            (_, false) => push(Family::Sines, Kind::SinSum, 1, a, b, rest),
            // sin(u - v) with u, v swapped is -sin(a - b).
            (_, true) => {
                let sign = if swapped { -1 } else { 1 };
                push(Family::Sines, Kind::SinDiff, sign, a, b, rest)
            }
        }
    }
    out
}

/// `c * rest * extra` in canonical form (nothing for a zero coefficient).
fn group_term(c: Number, rest: &[Expr], extra: Option<Expr>) -> Option<Expr> {
    if c.is_zero() {
        return None;
    }
    let mut v = Vec::with_capacity(rest.len() + 2);
    v.push(Expr::number(c));
    v.extend(rest.iter().cloned());
    v.extend(extra);
    Some(mul(v))
}

/// The normal form of one group; `None` when it is already in normal form.
fn normal_form(
    family: Family,
    members: &[(usize, Kind, i64, Number)],
    one: Option<(usize, Number)>,
    r: &Reading,
    terms: &[Expr],
) -> Option<Vec<Expr>> {
    let (a, b, rest) = (&r.a, &r.b, &r.rest[..]);
    let diff = || add(vec![a.clone(), neg(b)]);
    let sum = || add(vec![a.clone(), b.clone()]);
    let out: Vec<Expr> = match family {
        Family::Cosines | Family::Sines => {
            // (p, r) or (x, y): the coefficients in the plain-product basis.
            let (mut p, mut q) = (Number::ZERO, Number::ZERO);
            for &(_, kind, sign, c) in members {
                let c = c * Number::int(sign);
                match kind {
                    Kind::CosCos | Kind::SinCos => p = p + c,
                    Kind::SinSin | Kind::CosSin => q = q + c,
                    Kind::CosDiff | Kind::SinSum => {
                        p = p + c;
                        q = q + c;
                    }
                    Kind::CosSum | Kind::SinDiff => {
                        p = p + c;
                        q = q - c;
                    }
                    Kind::Sin2 | Kind::Cos2 => {}
                }
            }
            let (same, opposite) = if family == Family::Cosines {
                (Func::Cos, Func::Cos)
            } else {
                (Func::Sin, Func::Sin)
            };
            if p == q {
                let angle = if family == Family::Cosines {
                    diff()
                } else {
                    sum()
                };
                group_term(p, rest, Some(function(same, &angle)))
                    .into_iter()
                    .collect()
            } else if p == -q {
                let angle = if family == Family::Cosines {
                    sum()
                } else {
                    diff()
                };
                group_term(p, rest, Some(function(opposite, &angle)))
                    .into_iter()
                    .collect()
            } else if family == Family::Cosines {
                let cc = mul(vec![function(Func::Cos, a), function(Func::Cos, b)]);
                let ss = mul(vec![function(Func::Sin, a), function(Func::Sin, b)]);
                [group_term(p, rest, Some(cc)), group_term(q, rest, Some(ss))]
                    .into_iter()
                    .flatten()
                    .collect()
            } else {
                let sc = mul(vec![function(Func::Sin, a), function(Func::Cos, b)]);
                let cs = mul(vec![function(Func::Cos, a), function(Func::Sin, b)]);
                [group_term(p, rest, Some(sc)), group_term(q, rest, Some(cs))]
                    .into_iter()
                    .flatten()
                    .collect()
            }
        }
        Family::Squares => {
            let (mut s2, mut c2) = (Number::ZERO, Number::ZERO);
            for &(_, kind, _, c) in members {
                match kind {
                    Kind::Sin2 => s2 = s2 + c,
                    _ => c2 = c2 + c,
                }
            }
            let c1 = one.map_or(Number::ZERO, |(_, c)| c);
            let count = |v: &[Number; 3]| v.iter().filter(|c| !c.is_zero()).count();
            // sin² + cos² = 1: the same value with the cosines, the sines or the bare rest
            // removed. The shortest wins; among equally short ones the first (the one that
            // keeps the sines). The choice depends only on the value, never on how it was
            // written, which is what makes the result independent of the building order.
            let candidates = [
                [s2 - c2, Number::ZERO, c1 + c2],
                [Number::ZERO, c2 - s2, c1 + s2],
                [s2 + c1, c2 + c1, Number::ZERO],
            ];
            let best = candidates.iter().min_by_key(|v| count(v))?;
            let sin2 = pow(&function(Func::Sin, a), &Expr::int(2));
            let cos2 = pow(&function(Func::Cos, a), &Expr::int(2));
            [
                group_term(best[0], rest, Some(sin2)),
                group_term(best[1], rest, Some(cos2)),
                group_term(best[2], rest, None),
            ]
            .into_iter()
            .flatten()
            .collect()
        }
    };
    // Already in normal form: nothing to do (this also keeps the rewriting finite).
    let mut current: Vec<&Expr> = members.iter().map(|m| &terms[m.0]).collect();
    current.extend(one.map(|(i, _)| &terms[i]));
    if out.len() == current.len() && out.iter().all(|t| current.contains(&t)) {
        return None;
    }
    Some(out)
}

/// One pass of the contractions over a sorted list of terms; `None` when nothing applies.
fn contract_trig(terms: &[Expr]) -> Option<Vec<Expr>> {
    // Cheap test first: most sums have fewer than two terms with a sine or cosine.
    let with_trig = terms
        .iter()
        .filter(|t| split_coeff(t).1.iter().any(|f| trig_factor(f).is_some()))
        .count();
    let has_square = || {
        terms.iter().any(|t| {
            split_coeff(t)
                .1
                .iter()
                .any(|f| trig_factor(f).is_some_and(|(_, _, k)| k == 2))
        })
    };
    // A lone trigonometric term only matters beside its bare rest (1 - cos² = sin²).
    if with_trig == 0 || (with_trig == 1 && !has_square()) {
        return None;
    }
    let all: Vec<Vec<Reading>> = terms.iter().map(readings).collect();
    // Groups in order of first appearance (terms are sorted, so this is deterministic).
    let mut order: Vec<GroupKey> = Vec::new();
    let mut groups: FastMap<GroupKey, Vec<(usize, usize)>> = FastMap::default();
    for (t, rs) in all.iter().enumerate() {
        for (r, reading) in rs.iter().enumerate() {
            let entry = groups.entry(reading.key.clone()).or_default();
            if entry.is_empty() {
                order.push(reading.key.clone());
            }
            entry.push((t, r));
        }
    }
    // The terms that are a bare rest (the `M` of sin² + cos² = 1), by their factors.
    let mut bare: FastMap<Vec<usize>, usize> = FastMap::default();
    for (t, term) in terms.iter().enumerate() {
        bare.insert(split_coeff(term).1.iter().map(Expr::id).collect(), t);
    }
    let mut used = vec![false; terms.len()];
    let mut out = Vec::new();
    for key in &order {
        let entries = &groups[key];
        let members: Vec<(usize, Kind, i64, Number)> = entries
            .iter()
            .filter(|&&(t, _)| !used[t])
            .map(|&(t, r)| (t, all[t][r].kind, all[t][r].sign, split_coeff(&terms[t]).0))
            .collect();
        let one = if key.0 == Family::Squares {
            bare.get(&key.3)
                .copied()
                .filter(|&t| !used[t])
                .map(|t| (t, split_coeff(&terms[t]).0))
        } else {
            None
        };
        if members.len() + usize::from(one.is_some()) < 2 {
            continue;
        }
        let (t0, r0) = entries[0];
        let reading = &all[t0][r0];
        if let Some(replacement) = normal_form(key.0, &members, one, reading, terms) {
            for m in &members {
                used[m.0] = true;
            }
            if let Some((t, _)) = one {
                used[t] = true;
            }
            out.extend(replacement);
        }
    }
    if !used.iter().any(|&u| u) {
        return None;
    }
    out.extend(
        terms
            .iter()
            .zip(&used)
            .filter(|(_, &u)| !u)
            .map(|(t, _)| t.clone()),
    );
    Some(out)
}

// --- public building API --------------------------------------------------------------

impl Expr {
    /// The sum of the terms (0 for none).
    ///
    /// ```
    /// use resonance_sym::Expr;
    /// let x = Expr::constant("x")?;
    /// assert_eq!(Expr::sum([x.clone(), Expr::int(1), x.clone()]).to_string(), "1 + 2*x");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn sum<I: IntoIterator<Item = Expr>>(terms: I) -> Expr {
        add(terms.into_iter().collect())
    }

    /// The product of the factors (1 for none).
    pub fn product<I: IntoIterator<Item = Expr>>(factors: I) -> Expr {
        mul(factors.into_iter().collect())
    }

    /// `self ^ exp`; `exp` may be any expression or an `i64`.
    ///
    /// ```
    /// use resonance_sym::Expr;
    /// let x = Expr::constant("x")?;
    /// assert_eq!(x.pow(2).pow(3).to_string(), "x^6");
    /// assert_eq!(Expr::int(8).pow(Expr::rational(2, 3)?).to_string(), "4");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn pow<E: Into<Expr>>(&self, exp: E) -> Expr {
        pow(self, &exp.into())
    }

    /// The square root, `self ^ (1/2)`.
    pub fn sqrt(&self) -> Expr {
        pow(self, &Expr::number(Number::Rational(1, 2)))
    }

    /// `f(x)` for any of the functions (the named methods below are shorthands).
    pub fn function(f: Func, x: &Expr) -> Expr {
        function(f, x)
    }

    /// Sine.
    ///
    /// ```
    /// use resonance_sym::Expr;
    /// let x = Expr::constant("x")?;
    /// assert_eq!((-&x).sin().to_string(), "-sin(x)");
    /// assert_eq!((x.sin().pow(2) + x.cos().pow(2)).to_string(), "1");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn sin(&self) -> Expr {
        function(Func::Sin, self)
    }

    /// Cosine.
    pub fn cos(&self) -> Expr {
        function(Func::Cos, self)
    }

    /// Tangent.
    pub fn tan(&self) -> Expr {
        function(Func::Tan, self)
    }

    /// Exponential.
    pub fn exp(&self) -> Expr {
        function(Func::Exp, self)
    }

    /// Natural logarithm.
    pub fn ln(&self) -> Expr {
        function(Func::Ln, self)
    }

    /// Absolute value.
    pub fn abs(&self) -> Expr {
        function(Func::Abs, self)
    }

    /// Sign (-1, 0 or 1).
    pub fn sign(&self) -> Expr {
        function(Func::Sign, self)
    }

    /// Multiplies out products and integer powers of sums (the trigonometric contractions
    /// then apply to the expanded sum). Opt-in because it can grow an expression a lot.
    ///
    /// ```
    /// use resonance_sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["l1", "l2"])?;
    /// s.coordinates(["q1", "q2"])?;
    /// let e = s.parse("(l1*cos(q1) + l2*cos(q2))^2 + (l1*sin(q1) + l2*sin(q2))^2")?;
    /// assert_eq!(e.expand().to_string(), "l1^2 + l2^2 + 2*l1*l2*cos(q1 - q2)");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn expand(&self) -> Expr {
        let mut memo = FastMap::default();
        expand(self, &mut memo)
    }

    /// Pulls the common numeric content and common factors out of every sum, as SymPy's
    /// `factor_terms` does: `m*g*l - m*g*l*cos(theta)` becomes `g*l*m*(1 - cos(theta))`.
    ///
    /// ```
    /// use resonance_sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["m", "g", "l"])?;
    /// s.coordinate("theta")?;
    /// let e = s.parse("m*g*l - m*g*l*cos(theta)")?;
    /// assert_eq!(e.factor_terms().to_string(), "g*l*m*(1 - cos(theta))");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn factor_terms(&self) -> Expr {
        let mut memo = FastMap::default();
        factor_terms(self, &mut memo)
    }

    /// Groups the terms of a sum by the powers of `var`: `a*x + b*x + c` becomes
    /// `c + (a + b)*x`. Useful to read the coefficients of the accelerations.
    ///
    /// ```
    /// use resonance_sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["a", "b", "c"])?;
    /// let x = s.coordinate("x")?;
    /// let e = s.parse("a*x'' + b*x'' + c*x''^2 + c")?;
    /// assert_eq!(e.collect(&x.dt()?.dt()?).to_string(), "c*x''^2 + x''*(a + b) + c");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn collect(&self, var: &Expr) -> Expr {
        let Node::Add(terms) = self.node() else {
            return self.clone();
        };
        let mut groups: Vec<(Expr, Vec<Expr>)> = Vec::new();
        let mut other = Vec::new();
        for t in terms {
            let (c, factors) = split_coeff(t);
            let found = factors.iter().position(|f| base_exp(f).0 == var);
            match found {
                Some(i) => {
                    let exp = base_exp(&factors[i]).1.clone();
                    let mut rest: Vec<Expr> = vec![Expr::number(c)];
                    rest.extend(
                        factors
                            .iter()
                            .enumerate()
                            .filter(|(j, _)| *j != i)
                            .map(|(_, f)| f.clone()),
                    );
                    let coeff = mul(rest);
                    match groups.iter_mut().find(|(e, _)| *e == exp) {
                        Some(g) => g.1.push(coeff),
                        None => groups.push((exp, vec![coeff])),
                    }
                }
                None => other.push(t.clone()),
            }
        }
        for (exp, coeffs) in groups {
            let c = add(coeffs);
            // Keep the sum as a factor: a Mul holding a sum and a non-number is canonical.
            other.push(mul(vec![c, pow(var, &exp)]));
        }
        add(other)
    }
}

fn expand(e: &Expr, memo: &mut FastMap<usize, Expr>) -> Expr {
    if let Some(v) = memo.get(&e.id()) {
        return v.clone();
    }
    let out = match e.node() {
        Node::Add(v) => add(v.iter().map(|t| expand(t, memo)).collect()),
        Node::Mul(v) => {
            let factors: Vec<Expr> = v.iter().map(|f| expand(f, memo)).collect();
            distribute(&factors)
        }
        Node::Pow(b, x) => {
            let b = expand(b, memo);
            let x = expand(x, memo);
            match (b.node(), x.as_number().and_then(Number::as_integer)) {
                (Node::Add(_), Some(k)) if (2..=64).contains(&k) => {
                    let mut acc = b.clone();
                    for _ in 1..k {
                        acc = distribute(&[acc, b.clone()]);
                    }
                    acc
                }
                (Node::Add(_), Some(k)) if (-64..=-2).contains(&k) => {
                    let mut acc = b.clone();
                    for _ in 1..-k {
                        acc = distribute(&[acc, b.clone()]);
                    }
                    pow(&acc, &Expr::int(-1))
                }
                _ => pow(&b, &x),
            }
        }
        Node::Function(f, x) => function(*f, &expand(x, memo)),
        _ => e.clone(),
    };
    memo.insert(e.id(), out.clone());
    out
}

/// The product of expanded factors, multiplied out over the sums among them.
fn distribute(factors: &[Expr]) -> Expr {
    let mut terms: Vec<Expr> = vec![Expr::int(1)];
    for f in factors {
        match f.node() {
            Node::Add(v) => {
                terms = terms
                    .iter()
                    .flat_map(|t| v.iter().map(move |u| mul(vec![t.clone(), u.clone()])))
                    .collect();
            }
            _ => {
                for t in &mut terms {
                    *t = mul(vec![t.clone(), f.clone()]);
                }
            }
        }
    }
    add(terms)
}

fn factor_terms(e: &Expr, memo: &mut FastMap<usize, Expr>) -> Expr {
    if let Some(v) = memo.get(&e.id()) {
        return v.clone();
    }
    let out = match e.node() {
        Node::Add(v) => {
            let terms: Vec<Expr> = v.iter().map(|t| factor_terms(t, memo)).collect();
            pull_common(&terms)
        }
        Node::Mul(v) => mul(v.iter().map(|f| factor_terms(f, memo)).collect()),
        Node::Pow(b, x) => pow(&factor_terms(b, memo), &factor_terms(x, memo)),
        Node::Function(f, x) => function(*f, &factor_terms(x, memo)),
        _ => e.clone(),
    };
    memo.insert(e.id(), out.clone());
    out
}

fn gcd_i64(a: i64, b: i64) -> i64 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    i64::try_from(a).unwrap_or(1)
}

fn pull_common(terms: &[Expr]) -> Expr {
    let content = rational_content(terms).unwrap_or(Number::ONE);
    // Common bases with rational exponents: the smallest exponent of each.
    let (_, first) = split_coeff(&terms[0]);
    let mut common: Vec<(Expr, Number)> = Vec::new();
    for f in first {
        let (b, x) = base_exp(f);
        let Some(mut lowest) = x.as_number().filter(|n| !n.is_float()) else {
            continue;
        };
        let mut everywhere = true;
        for t in &terms[1..] {
            let found = split_coeff(t).1.iter().find_map(|g| {
                let (c, y) = base_exp(g);
                (c == b).then(|| y.as_number()).flatten()
            });
            match found {
                Some(y) if !y.is_float() => {
                    if y.total_cmp(lowest).is_lt() {
                        lowest = y;
                    }
                }
                _ => {
                    everywhere = false;
                    break;
                }
            }
        }
        if everywhere {
            common.push((b.clone(), lowest));
        }
    }
    if content.is_one() && common.is_empty() {
        return add(terms.to_vec());
    }
    let mut divisor = vec![Expr::number(content)];
    divisor.extend(common.iter().map(|(b, x)| pow(b, &Expr::number(*x))));
    let divisor = mul(divisor);
    let inv = pow(&divisor, &Expr::int(-1));
    let inner = add(terms
        .iter()
        .map(|t| mul(vec![t.clone(), inv.clone()]))
        .collect());
    let mut out = vec![inner];
    out.extend(common.iter().map(|(b, x)| pow(b, &Expr::number(*x))));
    // The numeric content stays outside the sum only beside other factors (canonical form
    // distributes a lone number over a sum).
    out.push(Expr::number(content));
    mul(out)
}

// --- operators ------------------------------------------------------------------------

impl From<i64> for Expr {
    fn from(n: i64) -> Expr {
        Expr::int(n)
    }
}

impl From<i32> for Expr {
    fn from(n: i32) -> Expr {
        Expr::int(n.into())
    }
}

impl From<Number> for Expr {
    fn from(n: Number) -> Expr {
        Expr::number(n)
    }
}

impl From<&Expr> for Expr {
    fn from(e: &Expr) -> Expr {
        e.clone()
    }
}

macro_rules! binary {
    ($trait:ident, $method:ident, $f:expr) => {
        impl ops::$trait<Expr> for Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                $f(&self, &rhs)
            }
        }
        impl ops::$trait<&Expr> for Expr {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                $f(&self, rhs)
            }
        }
        impl ops::$trait<Expr> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                $f(self, &rhs)
            }
        }
        impl ops::$trait<&Expr> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                $f(self, rhs)
            }
        }
        impl ops::$trait<i64> for Expr {
            type Output = Expr;
            fn $method(self, rhs: i64) -> Expr {
                $f(&self, &Expr::int(rhs))
            }
        }
        impl ops::$trait<i64> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: i64) -> Expr {
                $f(self, &Expr::int(rhs))
            }
        }
        impl ops::$trait<Expr> for i64 {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                $f(&Expr::int(self), &rhs)
            }
        }
        impl ops::$trait<&Expr> for i64 {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                $f(&Expr::int(self), rhs)
            }
        }
    };
}

fn add2(a: &Expr, b: &Expr) -> Expr {
    add(vec![a.clone(), b.clone()])
}
fn sub2(a: &Expr, b: &Expr) -> Expr {
    add(vec![a.clone(), neg(b)])
}
fn mul2(a: &Expr, b: &Expr) -> Expr {
    mul(vec![a.clone(), b.clone()])
}
/// Division; dividing by an exact zero gives the undefined value (a NaN float).
fn div2(a: &Expr, b: &Expr) -> Expr {
    mul(vec![a.clone(), pow(b, &Expr::int(-1))])
}

binary!(Add, add, add2);
binary!(Sub, sub, sub2);
binary!(Mul, mul, mul2);
binary!(Div, div, div2);

impl ops::Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        neg(&self)
    }
}

impl ops::Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        neg(self)
    }
}
