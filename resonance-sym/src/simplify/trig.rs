//! The trigonometric contractions inside sums (sin² + cos² = 1, the angle sums).
//!
//! The terms of a sum that differ only by trigonometric factors form groups, and each group
//! is rewritten to a normal form that depends only on the group's value, not on how the
//! sum was built: so `(cc + ss) - 3 cc` and `-2 cc + ss` give the same node.
//!
//! * angle groups, for two angles a < b and a common rest M: the coefficients p of
//!   `M cos a cos b` and r of `M sin a sin b`, where `cos(a - b)` counts as (1, 1) and
//!   `cos(a + b)` as (1, -1). Normal form: `p M cos(a - b)` when p = r, `p M cos(a + b)`
//!   when p = -r, else the two products. Likewise x of `M sin a cos b` and y of
//!   `M cos a sin b`, with `sin(a + b)` as (1, 1) and `sin(a - b)` as (1, -1).
//! * square groups, for an angle x and a rest M: a `M sin²x` + b `M cos²x` + c `M`, rewritten
//!   to the form with the fewest terms (sin² + cos² = 1); when that does not make it
//!   shorter the group is left as written.

use super::functions::function;
use super::negation::{neg, reads_negative};
use super::powers::pow;
use super::products::mul;
use super::sums::add;
use crate::expr::{base_exp, split_coeff, Expr, FastMap, Func, Node};
use crate::number::Number;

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
pub(super) fn contract_trig(terms: &[Expr]) -> Option<Vec<Expr>> {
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
            .filter(|&(_, &u)| !u)
            .map(|(t, _)| t.clone()),
    );
    Some(out)
}
