//! The equations of motion of a nonlinear system, and their evaluation in a friction mode.
//!
//! Two forms: explicit state derivatives `y' = f(names...)` in state order, or the mass
//! matrix form `M(q, t) v' = f(q, v, t)` with `q' = v`. Either may be written once,
//! generically over the number type ([`Equations`], [`MassMatrixEquations`]), which gives
//! the linearization exact derivatives through dual numbers.

use std::borrow::Cow;
use std::cell::RefCell;
use std::sync::Arc;

use num_dual::{Dual64, DualNum};

use crate::parameters::{array, Arguments, Frame, Group, Measurer, Parameters, Slot};

/// The label under which the equations register their arguments.
pub(crate) const EQUATIONS: &str = "equations of motion";

pub(crate) type ExplicitFn<T> = Arc<dyn Fn(&[T], &mut [T]) + Send + Sync>;
/// Arguments, then M (row-major, `dof * dof`) and f (`dof`) to fill.
pub(crate) type MassFn<T> = Arc<dyn Fn(&[T], &mut [T], &mut [T]) + Send + Sync>;

/// Explicit state derivatives written once for any number type, so that the
/// linearization can differentiate them exactly (with dual numbers).
///
/// `N` is the number of named arguments, `S` the number of states. Constants in the
/// formula are written as `x * 2.0` (number on the right) or `D::from(2.0)`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::nonlinear::Equations;
/// use resonance::nonlinear::DualNum;
///
/// struct Pendulum;
/// impl Equations<4, 2> for Pendulum {
///     fn derivatives<D: DualNum<Primitive = f64> + Copy>(&self, [g, l, theta, omega]: [D; 4]) -> [D; 2] {
///         [omega, -g / l * theta.sin()]
///     }
/// }
/// assert_eq!(Pendulum.derivatives([9.81, 1.0, 0.0, 2.0]), [2.0, -0.0]);
/// ```
pub trait Equations<const N: usize, const S: usize>: Send + Sync + 'static {
    /// The derivatives of the states, in state order (coordinates, then speeds).
    fn derivatives<D: DualNum<Primitive = f64> + Copy>(&self, arguments: [D; N]) -> [D; S];
}

/// Mass matrix form `M(q, t) v' = f(q, v, t)` written once for any number type.
///
/// `N` is the number of named arguments and `DOF` the number of coordinates; the
/// derivatives of the coordinates are the speeds.
pub trait MassMatrixEquations<const N: usize, const DOF: usize>: Send + Sync + 'static {
    /// The mass matrix and the right-hand side forces.
    #[allow(clippy::type_complexity)]
    fn mass_and_forces<D: DualNum<Primitive = f64> + Copy>(
        &self,
        arguments: [D; N],
    ) -> ([[D; DOF]; DOF], [D; DOF]);
}

pub(crate) fn explicit_from_fn<const N: usize, const S: usize, F>(f: F) -> ExplicitFn<f64>
where
    F: Fn([f64; N]) -> [f64; S] + Send + Sync + 'static,
{
    Arc::new(move |args: &[f64], out: &mut [f64]| {
        let mut a = [0.0; N];
        a.copy_from_slice(args);
        out.copy_from_slice(&f(a));
    })
}

pub(crate) fn mass_from_fn<const N: usize, const D: usize, F>(f: F) -> MassFn<f64>
where
    F: Fn([f64; N]) -> ([[f64; D]; D], [f64; D]) + Send + Sync + 'static,
{
    Arc::new(move |args: &[f64], m: &mut [f64], rhs: &mut [f64]| {
        let mut a = [0.0; N];
        a.copy_from_slice(args);
        let (mass, forces) = f(a);
        for (i, row) in mass.iter().enumerate() {
            m[i * D..(i + 1) * D].copy_from_slice(row);
        }
        rhs.copy_from_slice(&forces);
    })
}

pub(crate) fn explicit_generic<const N: usize, const S: usize, E: Equations<N, S>>(
    e: E,
) -> (ExplicitFn<f64>, ExplicitFn<Dual64>) {
    let e = Arc::new(e);
    let e2 = Arc::clone(&e);
    (
        Arc::new(move |args: &[f64], out: &mut [f64]| {
            out.copy_from_slice(&e.derivatives(array::<f64, N>(args)))
        }),
        Arc::new(move |args: &[Dual64], out: &mut [Dual64]| {
            out.copy_from_slice(&e2.derivatives(array::<Dual64, N>(args)))
        }),
    )
}

pub(crate) fn mass_generic<const N: usize, const D: usize, E: MassMatrixEquations<N, D>>(
    e: E,
) -> (MassFn<f64>, MassFn<Dual64>) {
    fn fill<T: Copy, const D: usize>(
        (mass, forces): ([[T; D]; D], [T; D]),
        m: &mut [T],
        rhs: &mut [T],
    ) {
        for (i, row) in mass.iter().enumerate() {
            m[i * D..(i + 1) * D].copy_from_slice(row);
        }
        rhs.copy_from_slice(&forces);
    }
    let e = Arc::new(e);
    let e2 = Arc::clone(&e);
    (
        Arc::new(move |args: &[f64], m: &mut [f64], rhs: &mut [f64]| {
            fill(e.mass_and_forces(array::<f64, N>(args)), m, rhs)
        }),
        Arc::new(
            move |args: &[Dual64], m: &mut [Dual64], rhs: &mut [Dual64]| {
                fill(e2.mass_and_forces(array::<Dual64, N>(args)), m, rhs)
            },
        ),
    )
}

/// The attached equations.
#[derive(Clone)]
pub(crate) enum Form {
    /// `y' = f`, `outputs` values in state order.
    Explicit {
        f: ExplicitFn<f64>,
        dual: Option<ExplicitFn<Dual64>>,
        outputs: usize,
    },
    /// `M v' = f`, `dof` coordinates.
    MassMatrix {
        f: MassFn<f64>,
        dual: Option<MassFn<Dual64>>,
        dof: usize,
    },
}

impl Form {
    /// How many values the equations give for the state derivatives.
    pub(crate) fn outputs(&self) -> usize {
        match self {
            Form::Explicit { outputs, .. } => *outputs,
            Form::MassMatrix { dof, .. } => 2 * dof,
        }
    }
}

/// Friction levels `(kinetic, static)` from resolved arguments.
pub(crate) type LevelsFn = Arc<dyn Fn(&[f64]) -> (f64, f64) + Send + Sync>;

/// Whether a Coulomb friction element slips (with the sign of its speed) or sticks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Mode {
    Slip(f64),
    Stick,
}

/// A friction element resolved for one run.
#[derive(Clone)]
pub(crate) struct FrictionRun {
    pub speed: usize,
    pub slots: Vec<Slot>,
    pub levels: LevelsFn,
}

/// Why an evaluation could not give finite derivatives.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Fatal {
    NonFinite {
        time: f64,
        state: Vec<f64>,
        index: usize,
        value: f64,
    },
    Singular {
        time: f64,
        state: Vec<f64>,
        ratio: f64,
    },
    BadFriction {
        time: f64,
        state: Vec<f64>,
        kinetic: f64,
        fixed: f64,
    },
}

#[derive(Default)]
struct Scratch {
    /// The equations' arguments, constants filled in once per run (or constant switch).
    args: Arguments,
    /// The same for each friction element's levels.
    levels: Vec<Arguments>,
    measurer: Measurer,
    measurements: Vec<f64>,
    mass: Vec<f64>,
    forces: Vec<f64>,
    lu: Vec<f64>,
    piv: Vec<usize>,
    unit: Vec<f64>,
    columns: Vec<f64>,
    kinetic: Vec<f64>,
    stuck: Vec<usize>,
}

/// The equations bound to one run's parameters, evaluated in the current friction modes.
pub(crate) struct Rhs<'a> {
    /// The system's parameters, borrowed; copied only when an event switches a constant
    /// (a copy per run was most of a short run's set-up).
    pub params: RefCell<Cow<'a, Parameters>>,
    pub form: &'a Form,
    pub slots: Vec<Slot>,
    pub frictions: Vec<FrictionRun>,
    pub modes: RefCell<Vec<Mode>>,
    /// The force each sticking element needs to hold (per element; 0 when slipping).
    pub holding: RefCell<Vec<f64>>,
    pub n: usize,
    reads_measurements: bool,
    scratch: RefCell<Scratch>,
    pub fatal: RefCell<Option<Fatal>>,
    pub evaluations: std::cell::Cell<usize>,
}

impl<'a> Rhs<'a> {
    pub(crate) fn new(
        params: &'a Parameters,
        form: &'a Form,
        slots: Vec<Slot>,
        frictions: Vec<FrictionRun>,
    ) -> Self {
        let n = params.count(Group::Coordinate);
        let reads_measurements = slots.iter().any(|s| matches!(s, Slot::Measurement(_)))
            || frictions
                .iter()
                .any(|f| f.slots.iter().any(|s| matches!(s, Slot::Measurement(_))));
        let k = frictions.len();
        let model = Self {
            params: RefCell::new(Cow::Borrowed(params)),
            form,
            slots,
            modes: RefCell::new(vec![Mode::Slip(0.0); k]),
            holding: RefCell::new(vec![0.0; k]),
            frictions,
            n,
            reads_measurements,
            scratch: RefCell::new(Scratch::default()),
            fatal: RefCell::new(None),
            evaluations: std::cell::Cell::new(0),
        };
        model.refresh();
        model
    }

    /// Gathers the constants into the argument lists again; needed after a constant
    /// changed (an event's switch), since evaluations copy only the varying values.
    pub(crate) fn refresh(&self) {
        let params = self.params.borrow();
        let mut s = self.scratch.borrow_mut();
        s.args = params.arguments(&self.slots);
        s.levels = self
            .frictions
            .iter()
            .map(|f| params.arguments(&f.slots))
            .collect();
        s.measurer = params.measurer();
        s.measurements.resize(params.count(Group::Measurement), 0.0);
    }

    /// Evaluates the derivatives in the current modes, returning false (and recording
    /// why) when they are not finite.
    pub(crate) fn eval(&self, t: f64, y: &[f64], dy: &mut [f64]) -> bool {
        self.evaluations.set(self.evaluations.get() + 1);
        let n = self.n;
        let params = self.params.borrow();
        let mut s = self.scratch.borrow_mut();
        let s = &mut *s;
        let (q, u) = y.split_at(n);
        if self.reads_measurements {
            params.measure_with(&mut s.measurer, t, q, u, &mut s.measurements);
        }
        let frame = Frame {
            time: t,
            coordinates: q,
            speeds: u,
            measurements: &s.measurements,
        };
        let args = s.args.at(&frame);
        if self.frictions.is_empty() {
            // The common case, without the friction bookkeeping below (same results).
            match self.form {
                Form::Explicit { f, .. } => {
                    f(args, dy);
                    return self.check_finite(t, y, dy);
                }
                Form::MassMatrix { f, .. } if n == 1 => {
                    s.mass.resize(1, 0.0);
                    s.forces.resize(1, 0.0);
                    f(args, &mut s.mass, &mut s.forces);
                    let m = s.mass[0];
                    if m == 0.0 || !m.is_finite() {
                        self.record(Fatal::Singular {
                            time: t,
                            state: y.to_vec(),
                            ratio: 0.0,
                        });
                        dy.fill(0.0);
                        return false;
                    }
                    dy[0] = u[0];
                    dy[1] = s.forces[0] / m;
                    if !dy[1].is_finite() {
                        self.record(Fatal::NonFinite {
                            time: t,
                            state: y.to_vec(),
                            index: 1,
                            value: dy[1],
                        });
                        dy.fill(0.0);
                        return false;
                    }
                    return true;
                }
                Form::MassMatrix { .. } => {}
            }
        }
        let modes = self.modes.borrow();
        let mut holding = self.holding.borrow_mut();
        // Friction levels (kinetic) of the slipping elements.
        let mut kinetic = std::mem::take(&mut s.kinetic);
        kinetic.clear();
        for (j, fr) in self.frictions.iter().enumerate() {
            let level = match modes[j] {
                Mode::Slip(sign) => {
                    let (fk, _) = (fr.levels)(s.levels[j].at(&frame));
                    if !(fk.is_finite() && fk >= 0.0) {
                        self.record(Fatal::BadFriction {
                            time: t,
                            state: y.to_vec(),
                            kinetic: fk,
                            fixed: 0.0,
                        });
                        dy.fill(0.0);
                        return false;
                    }
                    sign * fk
                }
                Mode::Stick => 0.0,
            };
            kinetic.push(level);
        }
        let mut stuck = std::mem::take(&mut s.stuck);
        stuck.clear();
        stuck.extend((0..modes.len()).filter(|&j| modes[j] == Mode::Stick));
        match self.form {
            Form::Explicit { f, .. } => {
                f(args, dy);
                for (j, fr) in self.frictions.iter().enumerate() {
                    let a = &mut dy[n + fr.speed];
                    match modes[j] {
                        Mode::Slip(_) => {
                            *a -= kinetic[j];
                            holding[j] = 0.0;
                        }
                        Mode::Stick => {
                            holding[j] = -*a;
                            *a = 0.0;
                        }
                    }
                }
            }
            Form::MassMatrix { f, .. } => {
                s.mass.resize(n * n, 0.0);
                s.forces.resize(n, 0.0);
                f(args, &mut s.mass, &mut s.forces);
                for (j, fr) in self.frictions.iter().enumerate() {
                    s.forces[fr.speed] -= kinetic[j];
                }
                dy[..n].copy_from_slice(u);
                if n == 1 {
                    // One coordinate: a division, no factorization.
                    let m = s.mass[0];
                    if m == 0.0 || !m.is_finite() {
                        self.record(Fatal::Singular {
                            time: t,
                            state: y.to_vec(),
                            ratio: 0.0,
                        });
                        dy.fill(0.0);
                        s.kinetic = kinetic;
                        s.stuck = stuck;
                        return false;
                    }
                    dy[1] = s.forces[0] / m;
                    holding.iter_mut().for_each(|h| *h = 0.0);
                    if let Some(&j) = stuck.first() {
                        // Held at rest: the joint carries the whole force.
                        holding[j] = -s.forces[0];
                        dy[0] = 0.0;
                        dy[1] = 0.0;
                    }
                    if !dy[1].is_finite() {
                        self.record(Fatal::NonFinite {
                            time: t,
                            state: y.to_vec(),
                            index: 1,
                            value: dy[1],
                        });
                        dy.fill(0.0);
                        s.kinetic = kinetic;
                        s.stuck = stuck;
                        return false;
                    }
                    s.kinetic = kinetic;
                    s.stuck = stuck;
                    return true;
                }
                s.lu.clone_from(&s.mass);
                let ratio = lu_factor(&mut s.lu, &mut s.piv, n);
                if ratio.is_nan() || ratio < 1e-12 {
                    self.record(Fatal::Singular {
                        time: t,
                        state: y.to_vec(),
                        ratio,
                    });
                    dy.fill(0.0);
                    return false;
                }
                let acc = &mut dy[n..];
                acc.copy_from_slice(&s.forces);
                lu_solve(&s.lu, &s.piv, n, acc);
                for j in 0..holding.len() {
                    holding[j] = 0.0;
                }
                if !stuck.is_empty() {
                    // a = a0 + sum_j lambda_j M^-1 e_j with a_j = 0 for every stuck j.
                    let k = stuck.len();
                    s.columns.resize(k * n, 0.0);
                    for (c, &j) in stuck.iter().enumerate() {
                        s.unit.clear();
                        s.unit.resize(n, 0.0);
                        s.unit[self.frictions[j].speed] = 1.0;
                        lu_solve(&s.lu, &s.piv, n, &mut s.unit);
                        s.columns[c * n..(c + 1) * n].copy_from_slice(&s.unit);
                    }
                    let mut w = vec![0.0; k * k];
                    let mut rhs = vec![0.0; k];
                    for (r, &jr) in stuck.iter().enumerate() {
                        let row = self.frictions[jr].speed;
                        rhs[r] = -acc[row];
                        for c in 0..k {
                            w[r * k + c] = s.columns[c * n + row];
                        }
                    }
                    let mut piv = Vec::new();
                    if lu_factor(&mut w, &mut piv, k) > 0.0 {
                        lu_solve(&w, &piv, k, &mut rhs);
                        for (c, &j) in stuck.iter().enumerate() {
                            holding[j] = rhs[c];
                            for (a, m) in acc.iter_mut().zip(&s.columns[c * n..(c + 1) * n]) {
                                *a += rhs[c] * m;
                            }
                        }
                    }
                    for &j in &stuck {
                        acc[self.frictions[j].speed] = 0.0;
                    }
                }
            }
        }
        for &j in &stuck {
            dy[self.frictions[j].speed] = 0.0;
        }
        s.kinetic = kinetic;
        s.stuck = stuck;
        self.check_finite(t, y, dy)
    }

    /// Whether every derivative is finite; if not, records the first that is not.
    fn check_finite(&self, t: f64, y: &[f64], dy: &mut [f64]) -> bool {
        if let Some(i) = dy.iter().position(|v| !v.is_finite()) {
            self.record(Fatal::NonFinite {
                time: t,
                state: y.to_vec(),
                index: i,
                value: dy[i],
            });
            dy.fill(0.0);
            return false;
        }
        true
    }

    fn record(&self, fatal: Fatal) {
        let mut slot = self.fatal.borrow_mut();
        if slot.is_none() {
            *slot = Some(fatal);
        }
    }

    /// The (kinetic, static) levels of friction element `j` at a state.
    pub(crate) fn levels(&self, j: usize, t: f64, y: &[f64]) -> (f64, f64) {
        let params = self.params.borrow();
        let mut s = self.scratch.borrow_mut();
        let s = &mut *s;
        let (q, u) = y.split_at(self.n);
        if self.reads_measurements {
            params.measure_with(&mut s.measurer, t, q, u, &mut s.measurements);
        }
        let frame = Frame {
            time: t,
            coordinates: q,
            speeds: u,
            measurements: &s.measurements,
        };
        (self.frictions[j].levels)(s.levels[j].at(&frame))
    }
}

/// LU with partial pivoting in place (row-major `n x n`); returns the ratio of the
/// smallest to the largest pivot magnitude (0 when singular).
pub(crate) fn lu_factor(a: &mut [f64], piv: &mut Vec<usize>, n: usize) -> f64 {
    piv.clear();
    piv.extend(0..n);
    let (mut smallest, mut largest) = (f64::INFINITY, 0.0_f64);
    for k in 0..n {
        let p = (k..n)
            .max_by(|&i, &j| a[i * n + k].abs().total_cmp(&a[j * n + k].abs()))
            .unwrap_or(k);
        if p != k {
            for c in 0..n {
                a.swap(k * n + c, p * n + c);
            }
            piv.swap(k, p);
        }
        let pivot = a[k * n + k];
        smallest = smallest.min(pivot.abs());
        largest = largest.max(pivot.abs());
        if pivot == 0.0 || !pivot.is_finite() {
            return 0.0;
        }
        for i in k + 1..n {
            let factor = a[i * n + k] / pivot;
            a[i * n + k] = factor;
            for c in k + 1..n {
                a[i * n + c] -= factor * a[k * n + c];
            }
        }
    }
    if n == 0 {
        1.0
    } else {
        smallest / largest
    }
}

/// Solves with the factors of [`lu_factor`], in place.
pub(crate) fn lu_solve(lu: &[f64], piv: &[usize], n: usize, b: &mut [f64]) {
    let permuted: Vec<f64> = piv.iter().map(|&p| b[p]).collect();
    b.copy_from_slice(&permuted);
    for i in 0..n {
        for c in 0..i {
            b[i] -= lu[i * n + c] * b[c];
        }
    }
    for i in (0..n).rev() {
        for c in i + 1..n {
            b[i] -= lu[i * n + c] * b[c];
        }
        b[i] /= lu[i * n + i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lu_solves_with_pivoting_and_flags_singular_matrices() {
        // A zero leading entry needs a row swap; the solution is (1, 2, 3).
        let a = [0.0, 2.0, 1.0, 1.0, 1.0, 1.0, 2.0, 0.0, 5.0];
        let mut lu = a.to_vec();
        let mut piv = Vec::new();
        assert!(lu_factor(&mut lu, &mut piv, 3) > 0.1);
        let mut b = [2.0 * 2.0 + 3.0, 1.0 + 2.0 + 3.0, 2.0 + 15.0];
        lu_solve(&lu, &piv, 3, &mut b);
        for (x, expected) in b.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - expected).abs() < 1e-14, "{b:?}");
        }
        let mut singular = vec![1.0, 2.0, 2.0, 4.0];
        assert!(lu_factor(&mut singular, &mut piv, 2) < 1e-12);
    }
}
