//! Linearization of the equations of motion about an operating point, and what it gives:
//! `M δq̈ + C δq̇ + K δq = F(t)`.

use super::derivatives::{diff_all, subs_all};
use super::equations::{generic_pivot_ratio, EquationsOfMotion};
use crate::expr::{Expr, FastMap, Node};
use crate::names::{closest, list};
use crate::simplify::add;
use crate::Error;

impl EquationsOfMotion {
    /// The operating point as substitution pairs: named coordinates and speeds take their
    /// values, the others zero; accelerations are zero.
    fn operating_point(&self, point: &[(&str, Expr)]) -> Result<Vec<(Expr, Expr)>, Error> {
        let n = self.coordinates.len();
        let mut values: Vec<Option<Expr>> = vec![None; 2 * n];
        for (name, value) in point {
            let Some(i) = self.state_index(name)? else {
                let declared: Vec<String> = self
                    .coordinates
                    .iter()
                    .chain(&self.speeds)
                    .map(Expr::to_string)
                    .collect();
                return Err(Error::Undeclared {
                    name: name.to_string(),
                    place: "operating point".into(),
                    suggestion: closest(name, declared.iter().map(String::as_str)).map(Into::into),
                    declared: list(&declared).into(),
                });
            };
            let state = if i < n {
                &self.coordinates[i]
            } else {
                &self.speeds[i - n]
            };
            if values[i].is_some() {
                return Err(Error::Repeated {
                    name: state.to_string(),
                    place: "the operating point",
                });
            }
            for v in value.variables() {
                let kind = match v.node() {
                    Node::Constant(_) if self.constants.contains(&v) => continue,
                    Node::Constant(_) => {
                        let constants: Vec<String> =
                            self.constants.iter().map(Expr::to_string).collect();
                        return Err(Error::Undeclared {
                            name: v.to_string(),
                            place: format!("value of '{name}' in the operating point").into(),
                            suggestion: closest(
                                &v.to_string(),
                                constants.iter().map(String::as_str),
                            )
                            .map(Into::into),
                            declared: list(&constants).into(),
                        });
                    }
                    Node::Time => "time",
                    Node::Coordinate { order: 0, .. } => "the coordinate",
                    Node::Coordinate { order: 1, .. } => "the speed",
                    _ => "the acceleration",
                };
                return Err(Error::PointValue {
                    name: (*name).into(),
                    uses: v.to_string().into(),
                    kind,
                    constants: list(self.constants.iter().map(Expr::to_string)).into(),
                });
            }
            values[i] = Some(value.clone());
        }
        let mut pairs: Vec<(Expr, Expr)> = self
            .coordinates
            .iter()
            .chain(&self.speeds)
            .zip(values)
            .map(|(v, x)| (v.clone(), x.unwrap_or_else(|| Expr::int(0))))
            .collect();
        for u in &self.speeds {
            pairs.push((u.dt()?, Expr::int(0)));
        }
        Ok(pairs)
    }

    /// The place of a coordinate or speed in the state (coordinates, then speeds), by any
    /// name it parses as (`omega`, `theta'`, `theta_dot`); an acceleration is refused.
    fn state_index(&self, name: &str) -> Result<Option<usize>, Error> {
        let n = self.coordinates.len();
        for (k, (q, u)) in self.coordinates.iter().zip(&self.speeds).enumerate() {
            let base = q.to_string();
            if name == base {
                return Ok(Some(k));
            }
            if name == u.to_string() || name == format!("{base}'") || name == format!("{base}_dot")
            {
                return Ok(Some(n + k));
            }
            if name == format!("{u}'") || name == format!("{base}''") {
                return Err(Error::WrongKind {
                    name: name.to_string(),
                    kind: "an acceleration",
                    place: "the operating point".into(),
                    needed: "coordinates and speeds (its accelerations are zero)",
                });
            }
        }
        Ok(None)
    }

    /// What keeps the operating point from being an equilibrium: the time-independent part
    /// of f there (zero at an equilibrium), one entry per coordinate. Coordinates and speeds
    /// not named are zero; values may use the constants (`("x", m*g/k)`).
    pub fn equilibrium_residual(&self, point: &[(&str, Expr)]) -> Result<Vec<Expr>, Error> {
        let pairs = self.operating_point(point)?;
        let f0 = subs_all(&self.forcing, &pairs, &mut FastMap::default());
        Ok(f0.iter().map(|f| split_time(f).0).collect())
    }

    /// Linearizes about an equilibrium: `M δq̈ + C δq̇ + K δq = F(t)` with
    /// `K = −∂f/∂q`, `C = −∂f/∂q̇` and M at the operating point, and F(t) the
    /// time-dependent part of f there. Coordinates and speeds not named in `point` are
    /// zero. An operating point that is not an equilibrium is refused, naming the forces
    /// that remain; [`linearize_anyway`](Self::linearize_anyway) linearizes about it all
    /// the same.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Expr, Lagrange, Scope};
    /// let mut s = Scope::new();
    /// s.constants(["m", "g", "l"])?;
    /// s.coordinate_with_speed("theta", "omega")?;
    /// let mut lm = Lagrange::new(&s)?;
    /// lm.kinetic_energy("m*l^2*omega^2/2")?.potential_energy("-m*g*l*cos(theta)")?;
    /// let eom = lm.equations_of_motion()?;
    /// // Upside down is an (unstable) equilibrium: K < 0.
    /// assert_eq!(eom.linearize(&[("theta", Expr::pi())])?.stiffness()[0][0].to_string(),
    ///     "-g*l*m");
    /// let err = eom.linearize(&[("theta", Expr::rational(1, 2)?)]).unwrap_err();
    /// assert_eq!(err.to_string(), "the operating point theta = 1/2, omega = 0 is not an \
    ///     equilibrium: the generalized forces there do not vanish (on theta: \
    ///     -g*l*m*sin(1/2)); choose an equilibrium, or call linearize_anyway to \
    ///     linearize about it all the same");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn linearize(&self, point: &[(&str, Expr)]) -> Result<Linearization, Error> {
        let lin = self.linearize_anyway(point)?;
        if !lin.is_equilibrium() {
            let forces: Vec<String> = self
                .coordinates
                .iter()
                .zip(&lin.residual)
                .filter(|(_, r)| !r.is_zero())
                .map(|(q, r)| format!("on {q}: {r}"))
                .collect();
            return Err(Error::NotAnEquilibrium {
                point: lin.describe_point(),
                residual: forces.join(", "),
            });
        }
        Ok(lin)
    }

    /// Linearizes about any operating point (accelerations taken zero there): as
    /// [`linearize`](Self::linearize), with the constant remaining forces (the
    /// [residual](Linearization::residual)) added to the forcing.
    pub fn linearize_anyway(&self, point: &[(&str, Expr)]) -> Result<Linearization, Error> {
        let pairs = self.operating_point(point)?;
        let n = self.coordinates.len();
        // ∂/∂q commutes with setting the speeds (and ∂/∂q̇ with setting the coordinates),
        // so each Jacobian differentiates f with the other half of the point put in
        // first: far smaller expressions (the velocity terms vanish at rest).
        let (at_coordinates, at_speeds) = pairs.split_at(n); // speeds, then accelerations
        let f_u = subs_all(&self.forcing, at_speeds, &mut FastMap::default());
        let f_q = subs_all(&self.forcing, at_coordinates, &mut FastMap::default());
        let dq = diff_all(&f_u, &self.coordinates);
        let du = diff_all(&f_q, &self.speeds);
        let mut memo = FastMap::default();
        let neg = |rows: Vec<Vec<Expr>>, memo: &mut FastMap<usize, Expr>| {
            // rows[j][k] = ∂f_k/∂x_j; the matrix entry (k, j) is −that at the point.
            let mut out = vec![vec![Expr::int(0); n]; n];
            for (j, column) in rows.iter().enumerate() {
                for (k, e) in subs_all(column, &pairs, memo).into_iter().enumerate() {
                    out[k][j] = (-e).factor_terms();
                }
            }
            out
        };
        let stiffness = neg(dq, &mut memo);
        let damping = neg(du, &mut memo);
        let mass: Vec<Vec<Expr>> = self
            .mass
            .iter()
            .map(|row| subs_all(row, &pairs, &mut memo))
            .collect();
        if let Some(ratio) = generic_pivot_ratio(&mass, self).filter(|r| *r < 1e-12) {
            let point: Vec<String> = pairs[..2 * n]
                .iter()
                .map(|(v, x)| format!("{v} = {x}"))
                .collect();
            return Err(Error::SingularMassMatrixAt {
                point: point.join(", "),
                ratio: format!("{ratio:e}"),
            });
        }
        let f0 = subs_all(&self.forcing, &pairs, &mut memo);
        let (residual, varying): (Vec<Expr>, Vec<Expr>) = f0.iter().map(split_time).unzip();
        Ok(Linearization {
            coordinates: self.coordinates.clone(),
            speeds: self.speeds.clone(),
            point: pairs[..2 * n].to_vec(),
            mass,
            damping,
            stiffness,
            forcing: f0,
            time_forcing: varying,
            residual,
        })
    }
}

/// Splits a sum into its terms that do not depend on time and those that do.
pub(super) fn split_time(e: &Expr) -> (Expr, Expr) {
    let time = Expr::time();
    match e.node() {
        Node::Add(terms) => {
            let (varying, fixed): (Vec<Expr>, Vec<Expr>) =
                terms.iter().cloned().partition(|t| t.depends_on(&time));
            (add(fixed), add(varying))
        }
        _ if e.depends_on(&time) => (Expr::int(0), e.clone()),
        _ => (e.clone(), Expr::int(0)),
    }
}

/// The linearized equations `M δq̈ + C δq̇ + K δq = F(t)` about an operating point, from
/// [`EquationsOfMotion::linearize`]. The matrices are expressions of the constants.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearization {
    coordinates: Vec<Expr>,
    speeds: Vec<Expr>,
    point: Vec<(Expr, Expr)>,
    pub(super) mass: Vec<Vec<Expr>>,
    pub(super) damping: Vec<Vec<Expr>>,
    pub(super) stiffness: Vec<Vec<Expr>>,
    pub(super) forcing: Vec<Expr>,
    time_forcing: Vec<Expr>,
    residual: Vec<Expr>,
}

impl Linearization {
    /// The generalized coordinates, in order (δq are their deviations).
    pub fn coordinates(&self) -> &[Expr] {
        &self.coordinates
    }

    /// Their speeds.
    pub fn speeds(&self) -> &[Expr] {
        &self.speeds
    }

    /// The operating point: each coordinate and speed with its value.
    pub fn operating_point(&self) -> &[(Expr, Expr)] {
        &self.point
    }

    /// The mass matrix M at the operating point.
    pub fn mass(&self) -> &[Vec<Expr>] {
        &self.mass
    }

    /// The damping matrix C = −∂f/∂q̇ at the operating point (it also holds gyroscopic
    /// terms when the operating point moves).
    pub fn damping(&self) -> &[Vec<Expr>] {
        &self.damping
    }

    /// The stiffness matrix K = −∂f/∂q at the operating point.
    pub fn stiffness(&self) -> &[Vec<Expr>] {
        &self.stiffness
    }

    /// The forcing F(t) of the linear equations: f at the operating point (its
    /// time-dependent part, plus the residual when linearized anyway).
    pub fn forcing(&self) -> &[Expr] {
        &self.forcing
    }

    /// The time-dependent part of the forcing.
    pub fn time_forcing(&self) -> &[Expr] {
        &self.time_forcing
    }

    /// The constant forces that remain at the operating point: all zero at an equilibrium.
    pub fn residual(&self) -> &[Expr] {
        &self.residual
    }

    /// Whether the operating point is an equilibrium (the residual is identically zero).
    pub fn is_equilibrium(&self) -> bool {
        self.residual.iter().all(Expr::is_zero)
    }

    /// Whether M, C or K depend on time (a parametrically excited system).
    pub fn is_time_varying(&self) -> bool {
        let time = Expr::time();
        [&self.mass, &self.damping, &self.stiffness]
            .iter()
            .any(|m| m.iter().flatten().any(|e| e.depends_on(&time)))
    }

    fn describe_point(&self) -> String {
        self.point
            .iter()
            .map(|(v, x)| format!("{v} = {x}"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}
