//! Linearization about an equilibrium into `M x'' + C x' + K x = 0`.
//!
//! With equations written generically (dual numbers) every partial derivative is exact.
//! Plain `f64` closures are differentiated by central differences with one Richardson
//! extrapolation; the difference between the two last estimates is reported as the
//! error estimate, and a derivative whose estimate is not small is refused.
//!
//! Both read the equations at `time = 0`. Equations that change with time at the same
//! state (a driving force written into them) have no equilibrium to speak of: they are
//! refused, with how to give the input as forcing instead, rather than read as a static
//! load frozen at its value at t = 0.

use nalgebra::DMatrix;
use num_dual::Dual64;

use super::equations::Form;
use crate::error::{num, Error, Result};
use crate::linear::{CanonicalMatrices, LinearSystem, MultiDoFLinearSystem};
use crate::model::{by_name, Model};
use crate::parameters::{Frame, Group, Slot};
use crate::system::System;

/// The result of [`NonLinearSystem::linearize`](super::NonLinearSystem::linearize).
#[derive(Clone, Debug)]
pub struct Linearization {
    /// The checked M, C and K about the equilibrium.
    pub matrices: CanonicalMatrices,
    /// The equilibrium coordinates.
    pub equilibrium: Vec<f64>,
    /// Whether the derivatives are exact (dual numbers) rather than finite differences.
    pub exact: bool,
    /// The largest estimated error of a matrix entry (0 when exact).
    pub error_estimate: f64,
    /// A linear system with these matrices, whose coordinates are the deviations from
    /// the equilibrium (initially the current coordinates minus the equilibrium) and
    /// whose speeds are the current speeds.
    pub system: MultiDoFLinearSystem,
}

/// The generalized forces `r(q, v)` whose zeros at `v = 0` are the equilibria, with the
/// mass matrix: `M(q) v' = r(q, v)` (M = I for explicit equations).
struct Forces<'a> {
    core: &'a Model,
    form: &'a Form,
    slots: Vec<Slot>,
    n: usize,
}

impl Forces<'_> {
    fn args(&self, q: &[f64], v: &[f64]) -> Vec<f64> {
        self.args_at(0.0, q, v)
    }

    fn args_at(&self, time: f64, q: &[f64], v: &[f64]) -> Vec<f64> {
        let p = &self.core.parameters;
        let mut m = vec![0.0; p.count(Group::Measurement)];
        p.measure(time, q, v, &mut m, &mut Vec::new());
        let frame = Frame {
            time,
            coordinates: q,
            speeds: v,
            measurements: &m,
        };
        let mut out = Vec::new();
        p.gather(&self.slots, &frame, &mut out);
        out
    }

    /// `(M, r)` at a state.
    fn eval(&self, q: &[f64], v: &[f64]) -> (Vec<f64>, Vec<f64>) {
        self.eval_at(0.0, q, v)
    }

    /// `(M, r)` at a state and time.
    fn eval_at(&self, time: f64, q: &[f64], v: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = self.n;
        let args = self.args_at(time, q, v);
        match self.form {
            Form::Explicit { f, .. } => {
                let mut dy = vec![0.0; 2 * n];
                f(&args, &mut dy);
                let mut eye = vec![0.0; n * n];
                (0..n).for_each(|i| eye[i * n + i] = 1.0);
                (eye, dy[n..].to_vec())
            }
            Form::MassMatrix { f, .. } => {
                let (mut m, mut r) = (vec![0.0; n * n], vec![0.0; n]);
                f(&args, &mut m, &mut r);
                (m, r)
            }
        }
    }

    /// Whether exact derivatives are available: a dual version, and no argument that is
    /// a measurement of the state (measurements are plain `f64` functions).
    fn exact(&self) -> bool {
        let dual = match self.form {
            Form::Explicit { dual, .. } => dual.is_some(),
            Form::MassMatrix { dual, .. } => dual.is_some(),
        };
        dual && !self
            .slots
            .iter()
            .any(|&s| matches!(s, Slot::Measurement(_)) && self.core.parameters.varies(s))
    }

    /// Column `j` of d r / d(state) (`j < n`: coordinate, else speed), exactly.
    fn dual_column(&self, q: &[f64], v: &[f64], j: usize) -> Vec<f64> {
        let n = self.n;
        let args = self.args(q, v);
        let duals: Vec<Dual64> = self
            .slots
            .iter()
            .zip(&args)
            .map(|(&s, &a)| {
                let seed = match s {
                    Slot::Coordinate(i) => i == j,
                    Slot::Speed(i) => n + i == j,
                    _ => false,
                };
                Dual64::new(a, if seed { 1.0 } else { 0.0 })
            })
            .collect();
        match self.form {
            Form::Explicit { dual: Some(f), .. } => {
                let mut dy = vec![Dual64::from(0.0); 2 * n];
                f(&duals, &mut dy);
                dy[n..].iter().map(|d| d.eps).collect()
            }
            Form::MassMatrix { dual: Some(f), .. } => {
                let mut m = vec![Dual64::from(0.0); n * n];
                let mut r = vec![Dual64::from(0.0); n];
                f(&duals, &mut m, &mut r);
                r.iter().map(|d| d.eps).collect()
            }
            _ => vec![f64::NAN; n],
        }
    }

    /// Column `j` by Richardson-extrapolated central differences, with an error bound.
    fn difference_column(&self, q: &[f64], v: &[f64], j: usize) -> (Vec<f64>, f64) {
        let n = self.n;
        let x = if j < n { q[j] } else { v[j - n] };
        let central = |h: f64| -> Vec<f64> {
            let shifted = |dx: f64| {
                let (mut qs, mut vs) = (q.to_vec(), v.to_vec());
                if j < n {
                    qs[j] = x + dx;
                } else {
                    vs[j - n] = x + dx;
                }
                self.eval(&qs, &vs).1
            };
            let (plus, minus) = (shifted(h), shifted(-h));
            plus.iter()
                .zip(&minus)
                .map(|(a, b)| (a - b) / (2.0 * h))
                .collect()
        };
        // Three central differences, extrapolated twice (errors h^2, then h^4, then
        // h^6); the last correction is the error estimate.
        let h = 1e-2 * x.abs().max(1.0);
        let d = [central(h), central(h / 2.0), central(h / 4.0)];
        let mut error = 0.0_f64;
        let column = (0..n)
            .map(|r| {
                let r1 = (4.0 * d[1][r] - d[0][r]) / 3.0;
                let r2 = (4.0 * d[2][r] - d[1][r]) / 3.0;
                let best = (16.0 * r2 - r1) / 15.0;
                error = error.max((best - r2).abs());
                best
            })
            .collect();
        (column, error)
    }

    /// The Jacobian of r with respect to the coordinates (`speeds = false`) or speeds.
    fn jacobian(&self, q: &[f64], v: &[f64], speeds: bool) -> (DMatrix<f64>, f64) {
        let n = self.n;
        let exact = self.exact();
        let mut jac = DMatrix::zeros(n, n);
        let mut error = 0.0_f64;
        for c in 0..n {
            let j = if speeds { n + c } else { c };
            let column = if exact {
                self.dual_column(q, v, j)
            } else {
                let (column, e) = self.difference_column(q, v, j);
                error = error.max(e);
                column
            };
            for (r, value) in column.into_iter().enumerate() {
                jac[(r, c)] = value;
            }
        }
        (jac, error)
    }
}

/// Refuses equations that change between t = 0 and t = 1 s at rest at `q`: a
/// time-dependent input written into them, which no equilibrium holds.
fn time_independent(f: &Forces<'_>, q: &[f64]) -> Result<()> {
    let zero = vec![0.0; f.n];
    let (m0, r0) = f.eval_at(0.0, q, &zero);
    let (m1, r1) = f.eval_at(1.0, q, &zero);
    let scale = max_abs(&m0).max(max_abs(&r0)).max(1.0);
    let changed = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .any(|(x, y)| (x - y).abs() > 1e-12 * scale || x.is_nan() != y.is_nan())
    };
    if !changed(&m0, &m1) && !changed(&r0, &r1) {
        return Ok(());
    }
    let p = &f.core.parameters;
    let forces: Vec<String> = p
        .names(Group::Coordinate)
        .zip(r0.iter().zip(&r1))
        .filter(|(_, (a, b))| a != b)
        .map(|(name, (a, b))| format!("on {name}: {} at 0 s, {} at 1 s", num(*a), num(*b)))
        .collect();
    let coordinate = p.names(Group::Coordinate).next().unwrap_or("x").to_string();
    Err(Error::TimeDependentEquations {
        state: f
            .core
            .describe(&q.iter().copied().chain(zero).collect::<Vec<_>>()),
        change: if forces.is_empty() {
            "the mass matrix".to_string()
        } else {
            format!("the generalized forces {}", forces.join(", "))
        },
        coordinate,
    })
}

fn forces(core: &Model) -> Result<Forces<'_>> {
    let (form, slots) = core.equations()?;
    let n = core.parameters.count(Group::Coordinate);
    if n == 0 {
        return Err(Error::NoCoordinates);
    }
    let speeds = core.parameters.count(Group::Speed);
    if speeds != n {
        return Err(Error::SpeedCountMismatch {
            coordinates: n,
            speeds,
        });
    }
    core.check_count(form)?;
    Ok(Forces {
        core,
        form,
        slots: slots.to_vec(),
        n,
    })
}

fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

pub(crate) fn equilibrium(core: &Model) -> Result<Vec<f64>> {
    let f = forces(core)?;
    let n = f.n;
    let (mut q, _) = core.parameters.state_values();
    time_independent(&f, &q)?;
    let zero = vec![0.0; n];
    let mut residual = f.eval(&q, &zero).1;
    for _ in 0..100 {
        if max_abs(&residual) <= 1e-12 {
            return Ok(q);
        }
        let (jac, _) = f.jacobian(&q, &zero, false);
        let rhs = nalgebra::DVector::from_iterator(n, residual.iter().map(|r| -r));
        let Some(step) = jac.lu().solve(&rhs) else {
            break;
        };
        for i in 0..n {
            q[i] += step[i];
        }
        residual = f.eval(&q, &zero).1;
        if max_abs(step.as_slice()) <= 1e-15 * max_abs(&q).max(1.0) {
            break;
        }
    }
    if max_abs(&residual) <= 1e-9 {
        return Ok(q);
    }
    Err(Error::NoEquilibrium {
        residual: max_abs(&residual),
        state: core.describe(&q.iter().copied().chain(zero).collect::<Vec<_>>()),
    })
}

pub(crate) fn linearize(core: &Model, coordinates: &[f64]) -> Result<Linearization> {
    let f = forces(core)?;
    let n = f.n;
    if coordinates.len() != n {
        return Err(Error::WrongLength {
            what: "the equilibrium given to linearize",
            got: coordinates.len(),
            expected: n,
            per_one: "coordinate",
        });
    }
    time_independent(&f, coordinates)?;
    let zero = vec![0.0; n];
    let (m, r) = f.eval(coordinates, &zero);
    let (dq, e_q) = f.jacobian(coordinates, &zero, false);
    let (dv, e_v) = f.jacobian(coordinates, &zero, true);
    let size = max_abs(dq.as_slice()).max(max_abs(&m)).max(1.0);
    if max_abs(&r) > 1e-8 * size {
        let state: Vec<f64> = coordinates.iter().copied().chain(zero).collect();
        return Err(Error::not_an_equilibrium(
            core.describe(&state),
            core.parameters.names(Group::Coordinate).zip(r),
            "linearize about an equilibrium, for example the one `equilibrium()` finds",
        ));
    }
    let error_estimate = e_q.max(e_v);
    let mass = DMatrix::from_row_slice(n, n, &m);
    let matrices = CanonicalMatrices::new(mass, -dv, -dq, n)?;
    let mut system = MultiDoFLinearSystem::named(&format!("Linearized{}", core.type_name()));
    let p = &core.parameters;
    let (q, u) = p.state_values();
    let names: Vec<String> = p.names(Group::Coordinate).map(str::to_string).collect();
    let speeds: Vec<String> = p.names(Group::Speed).map(str::to_string).collect();
    for i in 0..n {
        system.add_coordinate_with_speed(&names[i], q[i] - coordinates[i], &speeds[i], u[i])?;
        if let Some(unit) = p.unit(&names[i])? {
            system.set_unit(&names[i], &unit)?;
        }
        if let Some(unit) = p.unit(&speeds[i])? {
            system.set_unit(&speeds[i], &unit)?;
        }
    }
    let (mm, cc, kk) = (
        matrices.mass.clone(),
        matrices.damping.clone(),
        matrices.stiffness.clone(),
    );
    system.set_canonical_matrices(by_name([], move |[]: [f64; 0]| {
        (mm.clone(), cc.clone(), kk.clone())
    }))?;
    Ok(Linearization {
        matrices,
        equilibrium: coordinates.to_vec(),
        exact: f.exact(),
        error_estimate,
        system,
    })
}
