//! The inertia part of the forcing, `∂T/∂q − d/dt ∂T/∂q̇` without the accelerations:
//! through the Christoffel symbols of M when T is a quadratic form in the speeds, else by
//! differentiating T as it is.

use super::builder::Lagrange;
use super::derivatives::diff_all;
use super::quadratic::Quadratic;
use crate::calculus::derive;
use crate::expr::{Expr, FastMap, Node};
use crate::simplify::{add, mul};
use crate::Error;

impl Lagrange {
    /// The time derivative along a motion with the accelerations zero: q → q̇, q̇ → 0,
    /// time → 1 (what d/dt ∂T/∂q̇ contributes to f).
    fn velocity_derivative(&self) -> impl Fn(&Expr) -> Result<Expr, Error> + '_ {
        move |a: &Expr| {
            Ok(match a.node() {
                Node::Time => Expr::int(1),
                Node::Coordinate { order: 0, .. } => {
                    match self.coordinates.iter().position(|q| q == a) {
                        Some(i) => self.speeds[i].clone(),
                        None => Expr::int(0),
                    }
                }
                _ => Expr::int(0),
            })
        }
    }

    /// M and the inertia part of f, `∂T/∂q − (d/dt ∂T/∂q̇ without the accelerations)`,
    /// from the quadratic form, through the Christoffel symbols
    /// `Γₖᵢⱼ = ½(∂Mₖᵢ/∂qⱼ + ∂Mₖⱼ/∂qᵢ − ∂Mᵢⱼ/∂qₖ)`: `−Σ Γₖᵢⱼ q̇ᵢ q̇ⱼ`, plus the gyroscopic
    /// terms of b and the explicit time derivatives. Only the small entries of M and b
    /// are differentiated, and the three parts of each symbol cancel before anything is
    /// multiplied by the speeds, so nothing needs expanding.
    pub(super) fn inertia_quadratic(&self, t: Quadratic) -> (Vec<Vec<Expr>>, Vec<Expr>) {
        let n = self.coordinates.len();
        let half = Expr::rational(1, 2).unwrap_or_else(|_| Expr::int(0));
        let time = Expr::time();
        let partial = |e: &Expr, var: &Expr| -> Expr {
            let atom = |a: &Expr| Ok(Expr::int(i64::from(a == var)));
            derive(e, &atom, &mut FastMap::default()).unwrap_or_else(|_| Expr::int(0))
        };
        // The coordinates an entry depends on, and whether it depends on time.
        let depends = |e: &Expr| -> (Vec<usize>, bool) {
            let vars = e.variables();
            let qs = vars
                .iter()
                .filter_map(|v| self.coordinates.iter().position(|q| q == v))
                .collect();
            (qs, vars.contains(&time))
        };
        // symbols[(k, i, j)] with i <= j collects the parts of Γₖᵢⱼ + Γₖⱼᵢ (i < j) or Γₖᵢᵢ.
        let mut symbols: std::collections::BTreeMap<(usize, usize, usize), Vec<Expr>> =
            std::collections::BTreeMap::new();
        let mut key = |k: usize, i: usize, j: usize, e: Expr| {
            symbols.entry((k, i.min(j), i.max(j))).or_default().push(e)
        };
        let mut inertia: Vec<Vec<Expr>> = vec![Vec::new(); n];
        for (a, row) in t.mass.iter().enumerate() {
            for (b, m) in row.iter().enumerate() {
                if m.is_zero() {
                    continue;
                }
                let (qs, timed) = depends(m);
                for c in qs {
                    let d = mul(vec![half.clone(), partial(m, &self.coordinates[c])]);
                    key(a, b, c, d.clone()); // ∂Mₖᵢ/∂qⱼ with k = a, i = b, j = c
                    key(a, c, b, d.clone()); // ∂Mₖⱼ/∂qᵢ with k = a, j = b, i = c
                    key(c, a, b, -d); // −∂Mᵢⱼ/∂qₖ with i = a, j = b, k = c
                }
                if timed {
                    // d/dt ∂T/∂q̇ₐ ⊃ ∂Mₐᵦ/∂t q̇ᵦ.
                    let d = partial(m, &time);
                    inertia[a].push(mul(vec![Expr::int(-1), d, self.speeds[b].clone()]));
                }
            }
        }
        for ((k, i, j), parts) in symbols {
            let gamma = add(parts);
            if !gamma.is_zero() {
                inertia[k].push(mul(vec![
                    Expr::int(-1),
                    gamma,
                    self.speeds[i].clone(),
                    self.speeds[j].clone(),
                ]));
            }
        }
        // Linear terms b: Σᵢ (∂bᵢ/∂qₖ − ∂bₖ/∂qᵢ) q̇ᵢ − ∂bₖ/∂t.
        let mut gyroscopic: Vec<Vec<Vec<Expr>>> = vec![vec![Vec::new(); n]; n];
        for (i, b) in t.linear.iter().enumerate() {
            if b.is_zero() {
                continue;
            }
            let (qs, timed) = depends(b);
            for k in qs {
                let d = partial(b, &self.coordinates[k]);
                gyroscopic[k][i].push(d.clone());
                gyroscopic[i][k].push(-d);
            }
            if timed {
                inertia[i].push(-partial(b, &time));
            }
        }
        for (k, row) in gyroscopic.into_iter().enumerate() {
            for (i, parts) in row.into_iter().enumerate() {
                let g = add(parts);
                if !g.is_zero() {
                    inertia[k].push(mul(vec![g, self.speeds[i].clone()]));
                }
            }
        }
        let (qs, _) = depends(&t.rest);
        for k in qs {
            inertia[k].push(partial(&t.rest, &self.coordinates[k]));
        }
        (t.mass, inertia.into_iter().map(add).collect())
    }

    /// M and the inertia part of f for any T, by differentiation.
    pub(super) fn inertia_general(
        &self,
        kinetic: &Expr,
    ) -> Result<(Vec<Vec<Expr>>, Vec<Expr>), Error> {
        let n = self.coordinates.len();
        // Momenta p_k = ∂T/∂q̇_k, then M[k][j] = ∂p_k/∂q̇_j, one pass per speed.
        let momenta = diff_all(std::slice::from_ref(kinetic), &self.speeds);
        let momenta: Vec<Expr> = momenta.into_iter().map(|mut v| v.remove(0)).collect();
        let columns = diff_all(&momenta, &self.speeds);
        let mut mass = vec![vec![Expr::int(0); n]; n];
        for (j, column) in columns.into_iter().enumerate() {
            for (k, e) in column.into_iter().enumerate() {
                mass[k][j] = e;
            }
        }
        let velocity = self.velocity_derivative();
        let mut memo = FastMap::default();
        let dt = diff_all(std::slice::from_ref(kinetic), &self.coordinates);
        let mut inertia = Vec::with_capacity(n);
        for (k, p) in momenta.iter().enumerate() {
            let dp = derive(p, &velocity, &mut memo)?;
            // Expanded so the products of the chain rule contract.
            inertia.push(add(vec![
                dt[k][0].clone(),
                mul(vec![Expr::int(-1), dp.expand()]),
            ]));
        }
        Ok((mass, inertia))
    }
}
