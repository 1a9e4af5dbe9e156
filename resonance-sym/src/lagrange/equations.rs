//! The equations of motion in mass-matrix form, how Lagrange's method builds them, and
//! the check that their mass matrix is invertible.

use super::builder::Lagrange;
use super::derivatives::diff_all;
use super::sign::sign;
use crate::expr::Expr;
use crate::simplify::{add, mul};
use crate::Error;

impl Lagrange {
    /// The equations of motion in mass-matrix form `M(q, t) q̈ = f(q, q̇, t)`.
    ///
    /// `M` is the Hessian of T by the speeds; it must be invertible, which is checked at
    /// two generic points (a speed T does not depend on, or two coordinates describing one
    /// motion, are refused).
    pub fn equations_of_motion(&self) -> Result<EquationsOfMotion, Error> {
        // T is read as a quadratic form in the speeds (the usual case), else
        // differentiated as it is.
        let (mass, inertia) = match self.polynomial(&self.kinetic) {
            Some(parts) => self.inertia_quadratic(parts),
            // Expanded, T is a sum of monomials, which the canonical form contracts.
            None => self.inertia_general(&self.kinetic.expand())?,
        };
        for (k, row) in mass.iter().enumerate() {
            if row.iter().all(Expr::is_zero) {
                return Err(Error::MassMatrixZeroRow {
                    speed: self.speeds[k].to_string(),
                });
            }
        }
        for (k, row) in mass.iter().enumerate() {
            if sign(&row[k]).never_positive() {
                return Err(Error::NegativeInertia {
                    speed: self.speeds[k].to_string(),
                    entry: row[k].to_string(),
                });
            }
        }
        let dv = diff_all(std::slice::from_ref(&self.potential), &self.coordinates);
        let dr = diff_all(std::slice::from_ref(&self.dissipation), &self.speeds);
        let forcing: Vec<Expr> = (0..self.coordinates.len())
            .map(|k| {
                add(vec![
                    inertia[k].clone(),
                    mul(vec![Expr::int(-1), dv[k][0].clone()]),
                    mul(vec![Expr::int(-1), dr[k][0].clone()]),
                    self.forces[k].clone(),
                ])
            })
            .collect();
        let eom = EquationsOfMotion {
            coordinates: self.coordinates.clone(),
            speeds: self.speeds.clone(),
            constants: self.constants.clone(),
            mass,
            forcing,
        };
        eom.check_mass_matrix()?;
        Ok(eom)
    }
}

/// The equations of motion `M(q, t) q̈ = f(q, q̇, t)` from [`Lagrange`].
///
/// Row k is Lagrange's equation of coordinate k. `f` is what SymPy calls the forcing:
/// everything but the inertia terms, moved to the right-hand side.
#[derive(Clone, Debug, PartialEq)]
pub struct EquationsOfMotion {
    pub(super) coordinates: Vec<Expr>,
    pub(super) speeds: Vec<Expr>,
    pub(super) constants: Vec<Expr>,
    pub(super) mass: Vec<Vec<Expr>>,
    pub(super) forcing: Vec<Expr>,
}

impl EquationsOfMotion {
    /// The generalized coordinates, in order.
    pub fn coordinates(&self) -> &[Expr] {
        &self.coordinates
    }

    /// Their speeds, in order.
    pub fn speeds(&self) -> &[Expr] {
        &self.speeds
    }

    /// The constants of the scope, in declaration order.
    pub fn constants(&self) -> &[Expr] {
        &self.constants
    }

    /// The mass matrix M(q, t), symmetric.
    pub fn mass_matrix(&self) -> &[Vec<Expr>] {
        &self.mass
    }

    /// The right-hand side f(q, q̇, t): the generalized forces, less the velocity terms of
    /// the inertia (centripetal and Coriolis), the damping and the conservative forces.
    pub fn forcing(&self) -> &[Expr] {
        &self.forcing
    }

    /// The equations without the terms of f that depend on time, and those terms (one
    /// per coordinate, 0 where there are none): the system at rest, whose equilibria and
    /// Jacobians a linearization reads, and the input that drives it.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Lagrange, Scope};
    /// let mut s = Scope::new();
    /// s.constants(["m", "k", "F", "w"])?;
    /// s.coordinate_with_speed("x", "v")?;
    /// let mut lm = Lagrange::new(&s)?;
    /// lm.kinetic_energy("m*v^2/2")?.potential_energy("k*x^2/2")?;
    /// lm.generalized_force("x", "F*cos(w*time)")?;
    /// let (at_rest, driving) = lm.equations_of_motion()?.split_time();
    /// assert_eq!(at_rest.forcing()[0].to_string(), "-k*x");
    /// assert_eq!(driving[0].to_string(), "F*cos(w*time)");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn split_time(&self) -> (EquationsOfMotion, Vec<Expr>) {
        let (fixed, varying): (Vec<Expr>, Vec<Expr>) = self
            .forcing
            .iter()
            .map(super::linearization::split_time)
            .unzip();
        let at_rest = EquationsOfMotion {
            forcing: fixed,
            ..self.clone()
        };
        (at_rest, varying)
    }

    /// The equations as expressions that vanish along a motion: `M q̈ − f`.
    pub fn equations(&self) -> Vec<Expr> {
        let accelerations: Vec<Expr> = self.speeds.iter().filter_map(|u| u.dt().ok()).collect();
        self.mass
            .iter()
            .zip(&self.forcing)
            .map(|(row, f)| {
                let mut terms: Vec<Expr> =
                    row.iter().zip(&accelerations).map(|(m, a)| m * a).collect();
                terms.push(-f);
                add(terms)
            })
            .collect()
    }

    /// Checks M at two generic points (made-up positive constants, coordinates and speeds
    /// away from special angles): singular at both means singular everywhere that matters.
    fn check_mass_matrix(&self) -> Result<(), Error> {
        match generic_pivot_ratio(&self.mass, self) {
            Some(best) if best < 1e-12 => Err(Error::SingularMassMatrix {
                ratio: format!("{best:e}"),
            }),
            _ => Ok(()),
        }
    }
}

/// The better pivot ratio of `mass` (a matrix of the variables of `eom`) at two generic
/// points (made-up positive constants, coordinates and speeds away from special angles):
/// under 1e-12 at both means singular everywhere that matters. `None` when it cannot be
/// evaluated there.
pub(super) fn generic_pivot_ratio(mass: &[Vec<Expr>], eom: &EquationsOfMotion) -> Option<f64> {
    let n = mass.len();
    let mut vars: Vec<Expr> = eom.constants.clone();
    vars.extend(eom.coordinates.iter().cloned());
    vars.extend(eom.speeds.iter().cloned());
    vars.push(Expr::time());
    let flat: Vec<Expr> = mass.iter().flatten().cloned().collect();
    let mut program = crate::Program::compile(&flat, &vars).ok()?;
    let mut best: f64 = 0.0;
    for seed in [0.37_f64, 0.71] {
        let values: Vec<f64> = (0..vars.len())
            .map(|i| 0.8 + ((i as f64 + 1.0) * seed * 7.3).sin().abs())
            .collect();
        let mut m = vec![0.0; n * n];
        program.eval(&values, &mut m).ok()?;
        best = best.max(pivot_ratio(&mut m, n));
    }
    best.is_finite().then_some(best)
}

/// Gaussian elimination with partial pivoting: the smallest over the largest pivot (0 for
/// a singular matrix). `m` is overwritten.
fn pivot_ratio(m: &mut [f64], n: usize) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for c in 0..n {
        let p = (c..n)
            .max_by(|&a, &b| m[a * n + c].abs().total_cmp(&m[b * n + c].abs()))
            .unwrap_or(c);
        for j in 0..n {
            m.swap(c * n + j, p * n + j);
        }
        let pivot = m[c * n + c];
        lo = lo.min(pivot.abs());
        hi = hi.max(pivot.abs());
        if pivot == 0.0 {
            return 0.0;
        }
        for r in c + 1..n {
            let factor = m[r * n + c] / pivot;
            for j in c..n {
                m[r * n + j] -= factor * m[c * n + j];
            }
        }
    }
    if hi == 0.0 {
        0.0
    } else {
        lo / hi
    }
}
