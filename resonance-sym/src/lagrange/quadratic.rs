//! The kinetic energy read off its structure as the quadratic form
//! `½ q̇ᵀ M q̇ + bᵀ q̇ + T₀` in the speeds, without expanding it.

use super::builder::Lagrange;
use crate::expr::{Expr, FastMap, Node};
use crate::number::Number;
use crate::simplify::{add, mul};

impl Lagrange {
    /// T as `½ q̇ᵀ M q̇ + bᵀ q̇ + T₀` read off its structure, without expanding it:
    /// every node becomes a polynomial of degree ≤ 2 in the speeds whose coefficients are
    /// speed-free expressions (`None` when a speed sits inside a function, a division or
    /// a power other than a square, or the degree passes 2). Coefficients are summed
    /// before they are multiplied, so `cos a cos b + sin a sin b` meet in one sum and
    /// contract, as in the expanded form, at a fraction of the cost.
    pub(super) fn polynomial(&self, kinetic: &Expr) -> Option<Quadratic> {
        let n = self.coordinates.len();
        let mut memo: FastMap<usize, Poly> = FastMap::default();
        let p = self.poly(kinetic, &mut memo)?;
        let mut mass = vec![vec![Expr::int(0); n]; n];
        for ((i, j), parts) in p.c2 {
            let c = add(parts);
            if i == j {
                mass[i][i] = mul(vec![Expr::int(2), c]).factor_terms();
            } else {
                let c = c.factor_terms();
                mass[i][j] = c.clone();
                mass[j][i] = c;
            }
        }
        let mut linear = vec![Expr::int(0); n];
        for (j, parts) in p.c1 {
            linear[j] = add(parts);
        }
        Some(Quadratic {
            mass,
            linear,
            rest: add(p.c0),
        })
    }

    fn poly(&self, e: &Expr, memo: &mut FastMap<usize, Poly>) -> Option<Poly> {
        if let Some(p) = memo.get(&e.id()) {
            return Some(p.clone());
        }
        let constant = || Poly {
            c0: vec![e.clone()],
            ..Poly::default()
        };
        let p = match e.node() {
            Node::Coordinate { order: 1, .. } => match self.speeds.iter().position(|u| u == e) {
                Some(j) => Poly {
                    c1: vec![(j, vec![Expr::int(1)])],
                    ..Poly::default()
                },
                None => constant(),
            },
            Node::Coordinate { order, .. } if *order >= 2 => return None,
            Node::Add(terms) => {
                let mut out = Poly::default();
                let mut all_constant = true;
                for t in terms {
                    let p = self.poly(t, memo)?;
                    all_constant &= p.is_constant();
                    out.absorb(p);
                }
                if all_constant {
                    constant()
                } else {
                    out
                }
            }
            Node::Mul(factors) => {
                let polys = factors
                    .iter()
                    .map(|f| self.poly(f, memo))
                    .collect::<Option<Vec<Poly>>>()?;
                if polys.iter().all(Poly::is_constant) {
                    constant()
                } else {
                    // The speed-free factors as one coefficient, then the others.
                    let mut fixed = Vec::new();
                    let mut varying = Vec::new();
                    for (p, f) in polys.into_iter().zip(factors) {
                        if p.is_constant() {
                            fixed.push(f.clone());
                        } else {
                            varying.push(p);
                        }
                    }
                    let mut acc = Poly {
                        c0: vec![mul(fixed)],
                        ..Poly::default()
                    };
                    for p in &varying {
                        acc = acc.times(p)?;
                    }
                    acc
                }
            }
            Node::Pow(b, x) => {
                let pb = self.poly(b, memo)?;
                if pb.is_constant() {
                    if self.poly(x, memo)?.is_constant() {
                        constant()
                    } else {
                        return None;
                    }
                } else if x.as_number() == Some(Number::int(2)) {
                    pb.times(&pb)?
                } else {
                    return None;
                }
            }
            Node::Atan2(y, x) => {
                if self.poly(y, memo)?.is_constant() && self.poly(x, memo)?.is_constant() {
                    constant()
                } else {
                    return None;
                }
            }
            Node::Function(_, x) => {
                if self.poly(x, memo)?.is_constant() {
                    constant()
                } else {
                    return None;
                }
            }
            _ => constant(),
        };
        memo.insert(e.id(), p.clone());
        Some(p)
    }
}

/// A polynomial of degree ≤ 2 in the speeds: each coefficient is a list of speed-free
/// parts to be summed; `c1` is keyed by speed, `c2` by speed pairs `(i, j)` with `i ≤ j`.
#[derive(Clone, Default)]
struct Poly {
    c0: Vec<Expr>,
    c1: Vec<(usize, Vec<Expr>)>,
    c2: std::collections::BTreeMap<(usize, usize), Vec<Expr>>,
}

impl Poly {
    fn is_constant(&self) -> bool {
        self.c1.is_empty() && self.c2.is_empty()
    }

    fn degree(&self) -> usize {
        if !self.c2.is_empty() {
            2
        } else if !self.c1.is_empty() {
            1
        } else {
            0
        }
    }

    fn absorb(&mut self, other: Poly) {
        self.c0.extend(other.c0);
        for (j, parts) in other.c1 {
            match self.c1.iter_mut().find(|(i, _)| *i == j) {
                Some((_, mine)) => mine.extend(parts),
                None => self.c1.push((j, parts)),
            }
        }
        for (key, parts) in other.c2 {
            self.c2.entry(key).or_default().extend(parts);
        }
    }

    /// The product, or `None` past degree 2. Each coefficient is summed first.
    fn times(&self, other: &Poly) -> Option<Poly> {
        if self.degree() + other.degree() > 2 {
            return None;
        }
        let sum = |parts: &[Expr]| add(parts.to_vec());
        let (a0, b0) = (sum(&self.c0), sum(&other.c0));
        let mut out = Poly::default();
        if !a0.is_zero() && !b0.is_zero() {
            out.c0.push(mul(vec![a0.clone(), b0.clone()]));
        }
        for (x0, x1) in [(&a0, &other.c1), (&b0, &self.c1)] {
            if x0.is_zero() {
                continue;
            }
            for (j, parts) in x1 {
                let term = mul(vec![x0.clone(), sum(parts)]);
                match out.c1.iter_mut().find(|(i, _)| i == j) {
                    Some((_, mine)) => mine.push(term),
                    None => out.c1.push((*j, vec![term])),
                }
            }
        }
        for (i, pi) in &self.c1 {
            let ci = sum(pi);
            for (j, pj) in &other.c1 {
                let key = ((*i).min(*j), (*i).max(*j));
                out.c2
                    .entry(key)
                    .or_default()
                    .push(mul(vec![ci.clone(), sum(pj)]));
            }
        }
        for (x0, x2) in [(&a0, &other.c2), (&b0, &self.c2)] {
            if x0.is_zero() {
                continue;
            }
            for (key, parts) in x2 {
                out.c2
                    .entry(*key)
                    .or_default()
                    .push(mul(vec![x0.clone(), sum(parts)]));
            }
        }
        Some(out)
    }
}

/// A kinetic energy split as `½ q̇ᵀ M q̇ + bᵀ q̇ + T₀`.
pub(super) struct Quadratic {
    pub(super) mass: Vec<Vec<Expr>>,
    pub(super) linear: Vec<Expr>,
    pub(super) rest: Expr,
}
