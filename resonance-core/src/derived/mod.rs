//! Systems derived symbolically: equations of motion from Lagrange's method
//! ([`resonance::sym::Lagrange`](resonance_sym::Lagrange)) as a nonlinear system of the core, and their
//! linearization as a [`MultiDoFLinearSystem`], so every response, modal tool and plot
//! works on them unchanged; and measurements given as expressions.
//!
//! The equations are compiled once ([`resonance::sym::Program`](resonance_sym::Program): a flat instruction list,
//! common subexpressions shared) and read their constants from the system's
//! [`Model`] through slots resolved once, so constants stay
//! settable by name afterwards. The equations also come with dual numbers (their
//! directional derivatives, compiled on first use), so [`NonLinearSystem::linearize`] and
//! [`NonLinearSystem::equilibrium`] are exact on them.
//!
//! ```
//! # extern crate resonance_core as resonance;
//! use resonance::prelude::*; // Scope, Lagrange and LagrangianSystem included
//!
//! let mut s = Scope::new();
//! s.constants(["m", "g", "l"])?;
//! s.coordinate_with_speed("theta", "omega")?;
//! let mut lm = Lagrange::new(&s)?;
//! lm.kinetic_energy("m*l^2*omega^2/2")?.potential_energy("-m*g*l*cos(theta)")?;
//! let mut sys = LagrangianSystem::new(
//!     lm.equations_of_motion()?,
//!     &[("m", 1.0), ("g", 9.81), ("l", 1.0)],
//! )?;
//! sys.set_coordinate("theta", 0.1)?;
//! let linear = sys.linear_system(&[])?; // about theta = 0
//! assert!((linear.canonical_matrices()?.stiffness[(0, 0)] - 9.81).abs() < 1e-12);
//! sys.set_constant("l", 4.0)?; // still settable by name
//! let t = sys.free_response(1.0)?;
//! assert_eq!(t.column_names(), ["theta", "theta_acc", "omega"]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Files: this one ([`LagrangianSystem`], the compiled programs), `forcing` (the
//! time-dependent generalized forces as the linear system's forcing) and `measurements`
//! ([`ExpressionMeasurements`]).

mod forcing;
mod measurements;

pub use measurements::ExpressionMeasurements;

use std::fmt;
use std::sync::{Arc, Mutex, OnceLock, PoisonError};

use nalgebra::DMatrix;
use num_dual::Dual64;
use resonance_sym::{EquationsOfMotion, Expr, Linearization, Node, Program};

use crate::error::{num, Error, Result};
use crate::linear::{LinearSystem, MultiDoFLinearSystem};
use crate::model::{is_coefficients, Attached, MatricesFn, Model, Role, COEFFICIENTS};
use crate::nonlinear::{self, MassFn, MultiDoFNonLinearSystem, NonLinearSystem};
use crate::parameters::{Group, Slot};
use crate::system::System;

/// A compiled program shared by a system's clones and threads: each evaluation takes a
/// copy from a pool (making one the first time a thread needs it) and puts it back, so
/// evaluations never wait for each other and allocate nothing once warm.
#[derive(Clone)]
struct Shared {
    template: Arc<Program>,
    pool: Arc<Mutex<Vec<Instance>>>,
}

/// A program with its output buffer.
type Instance = (Program, Vec<f64>);

impl Shared {
    fn new(program: Program) -> Self {
        let out = vec![0.0; program.n_outputs()];
        Shared {
            template: Arc::new(program.clone()),
            pool: Arc::new(Mutex::new(vec![(program, out)])),
        }
    }

    /// Evaluates at `inputs` and hands the outputs to `with`. The inputs always match the
    /// compiled ones (the slots were resolved from them), so the evaluation cannot fail;
    /// were it to, the outputs are NaN and the integrator reports a non-finite value.
    fn eval<R>(&self, inputs: &[f64], with: impl FnOnce(&[f64]) -> R) -> R {
        let taken = self
            .pool
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .pop();
        let (mut program, mut out) = taken.unwrap_or_else(|| {
            let program = (*self.template).clone();
            let out = vec![0.0; program.n_outputs()];
            (program, out)
        });
        if program.eval(inputs, &mut out).is_err() {
            out.fill(f64::NAN);
        }
        let result = with(&out);
        self.pool
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .push((program, out));
        result
    }
}

/// `outputs` and their directional derivatives along fresh tangent constants, compiled
/// with the inputs followed by the tangents.
fn tangents(outputs: &[Expr], inputs: &[Expr]) -> Option<Shared> {
    let names: Vec<String> = inputs.iter().map(parameter_name).collect();
    let mut prefix = "tangent".to_string();
    while names.iter().any(|n| n.starts_with(&prefix)) {
        prefix.push('_');
    }
    let tangents: Vec<Expr> = (0..inputs.len())
        .map(|j| Expr::constant(&format!("{prefix}{j}")))
        .collect::<std::result::Result<_, _>>()
        .ok()?;
    let d = resonance_sym::lagrange::directional_derivatives(outputs, inputs, &tangents).ok()?;
    let all: Vec<Expr> = outputs.iter().cloned().chain(d).collect();
    let vars: Vec<Expr> = inputs.iter().cloned().chain(tangents).collect();
    Program::compile(&all, &vars).ok().map(Shared::new)
}

/// The parameter name of a variable: a constant's or coordinate's own name, a speed's
/// name (or `<coordinate>_dot` when it has none), `time`.
fn parameter_name(v: &Expr) -> String {
    match v.node() {
        Node::Coordinate {
            name,
            speed,
            order: 1,
        } => match speed {
            Some(s) => s.to_string(),
            None => format!("{name}_dot"),
        },
        _ => v
            .name()
            .map(str::to_string)
            .unwrap_or_else(|| v.to_string()),
    }
}

/// The mass matrix and right-hand side `(M, f)` of `outputs` (M flattened, then f)
/// compiled over `inputs`, with their dual-number version for exact derivatives (the
/// directional derivatives compiled on first use).
fn mass_matrix_functions(
    outputs: Vec<Expr>,
    inputs: Vec<Expr>,
    n: usize,
) -> Result<(MassFn<f64>, MassFn<Dual64>)> {
    let program = Shared::new(Program::compile(&outputs, &inputs)?);
    let f: MassFn<f64> = Arc::new(move |args: &[f64], m: &mut [f64], rhs: &mut [f64]| {
        program.eval(args, |out| {
            m.copy_from_slice(&out[..n * n]);
            rhs.copy_from_slice(&out[n * n..]);
        })
    });
    let tangent_program: Arc<OnceLock<Option<Shared>>> = Arc::new(OnceLock::new());
    let dual: MassFn<Dual64> = Arc::new(
        move |args: &[Dual64], m: &mut [Dual64], rhs: &mut [Dual64]| {
            let program = tangent_program.get_or_init(|| tangents(&outputs, &inputs));
            let Some(program) = program else {
                m.fill(Dual64::from(f64::NAN));
                rhs.fill(Dual64::from(f64::NAN));
                return;
            };
            let x: Vec<f64> = args
                .iter()
                .map(|a| a.re)
                .chain(args.iter().map(|a| a.eps))
                .collect();
            program.eval(&x, |out| {
                let k = n * n + n;
                for (i, d) in m.iter_mut().chain(rhs.iter_mut()).enumerate() {
                    *d = Dual64::new(out[i], out[k + i]);
                }
            })
        },
    );
    Ok((f, dual))
}

/// The equations of motion from Lagrange's method as a nonlinear system of the core:
/// `M(q, t) q̈ = f(q, q̇, t)` compiled, integrated by the solvers of
/// [`NonLinearSystem`], with the symbolic linearization about an operating point as a
/// [`MultiDoFLinearSystem`].
///
/// Its coordinates and speeds are those of the equations (initially 0; a speed without a
/// name of its own is called `<coordinate>_dot`, which the parser reads as `<coordinate>'`),
/// its constants those of the scope.
///
/// The terms of f that depend on time (a driving force `T0*cos(w*time)`) are the input:
/// [`equilibrium`](NonLinearSystem::equilibrium) and
/// [`linearize`](NonLinearSystem::linearize) leave them out (they are not a static load),
/// and [`linear_system`](Self::linear_system) gives them to the linear system as its
/// forcing.
#[derive(Clone)]
pub struct LagrangianSystem {
    inner: MultiDoFNonLinearSystem,
    equations: EquationsOfMotion,
    /// The argument names of the compiled equations.
    arguments: Vec<String>,
    /// The equations without their time-dependent terms, when they have some.
    at_rest: Option<(MassFn<f64>, MassFn<Dual64>)>,
}

impl LagrangianSystem {
    /// The system of `equations` with the constants' values (every constant of the
    /// scope needs one). The mass matrix must be positive definite at these values (it
    /// is checked by Cholesky factorization at generic coordinates), as the mass matrix
    /// of a kinetic energy is.
    pub fn new(equations: EquationsOfMotion, constants: &[(&str, f64)]) -> Result<Self> {
        let mut inner = MultiDoFNonLinearSystem::named("LagrangianSystem");
        let names: Vec<String> = equations.constants().iter().map(parameter_name).collect();
        for (name, _) in constants {
            if !names.iter().any(|n| n == name) {
                return Err(Error::unknown_name(
                    name,
                    "the constants of the equations of motion",
                    names,
                ));
            }
        }
        let missing: Vec<String> = names
            .iter()
            .filter(|n| !constants.iter().any(|(c, _)| c == n))
            .cloned()
            .collect();
        if !missing.is_empty() {
            return Err(Error::MissingConstants { names: missing });
        }
        for name in &names {
            if let Some((_, value)) = constants.iter().find(|(c, _)| c == name) {
                inner.add_constant(name, *value)?;
            }
        }
        for (q, u) in equations.coordinates().iter().zip(equations.speeds()) {
            inner.add_coordinate_with_speed(&parameter_name(q), 0.0, &parameter_name(u), 0.0)?;
        }
        let mut inputs: Vec<Expr> = equations.constants().to_vec();
        inputs.extend(equations.coordinates().iter().cloned());
        inputs.extend(equations.speeds().iter().cloned());
        inputs.push(Expr::time());
        let mass: Vec<Expr> = equations.mass_matrix().iter().flatten().cloned().collect();
        let mut outputs = mass.clone();
        outputs.extend(equations.forcing().iter().cloned());
        let n = equations.coordinates().len();
        let arguments: Vec<String> = inputs.iter().map(parameter_name).collect();
        let (f, dual) = mass_matrix_functions(outputs, inputs.clone(), n)?;
        inner
            .model_mut()
            .attach_mass_matrix(&arguments, n, f, Some(dual))?;
        let time = Expr::time();
        let at_rest = if equations.forcing().iter().any(|f| f.depends_on(&time)) {
            let mut outputs = mass;
            outputs.extend(equations.split_time().0.forcing().iter().cloned());
            Some(mass_matrix_functions(outputs, inputs, n)?)
        } else {
            None
        };
        let sys = Self {
            inner,
            equations,
            arguments,
            at_rest,
        };
        sys.check_inertia(None)?;
        Ok(sys)
    }

    /// Refuses a mass matrix that is not positive definite at the current constants and
    /// `coordinates` (generic ones when `None`: away from the points where a kinetic energy
    /// may be singular, such as a spherical pendulum's pole).
    fn check_inertia(&self, coordinates: Option<&[f64]>) -> Result<()> {
        let n = self.equations.coordinates().len();
        let constants = self.constant_values();
        let q: Vec<f64> = match coordinates {
            Some(q) => q.to_vec(),
            None => (0..n).map(|i| 0.4 + 0.37 * (i as f64 + 1.0)).collect(),
        };
        let mut inputs: Vec<Expr> = self.equations.constants().to_vec();
        inputs.extend(self.equations.coordinates().iter().cloned());
        inputs.push(Expr::time());
        let flat: Vec<Expr> = self
            .equations
            .mass_matrix()
            .iter()
            .flatten()
            .cloned()
            .collect();
        // The mass matrix of a kinetic energy does not depend on the speeds.
        let Ok(mut program) = Program::compile(&flat, &inputs) else {
            return Ok(());
        };
        let values: Vec<f64> = constants.iter().chain(&q).copied().chain([0.0]).collect();
        let mut m = vec![0.0; n * n];
        program.eval(&values, &mut m)?;
        let matrix = DMatrix::from_row_slice(n, n, &m);
        let positive = m.iter().all(|x| x.is_finite())
            && nalgebra::Cholesky::new(matrix.clone())
                .is_some_and(|c| c.l().diagonal().iter().all(|d| *d > 1e-12 * matrix.norm()));
        if positive {
            return Ok(());
        }
        let p = self.inner.model().parameters();
        let mut state: Vec<String> = p
            .names(Group::Constant)
            .zip(&constants)
            .map(|(c, v)| format!("{c} = {}", num(*v)))
            .collect();
        let coordinates: Vec<String> = p
            .names(Group::Coordinate)
            .zip(&q)
            .map(|(c, v)| format!("{c} = {}", num(*v)))
            .collect();
        state.extend(coordinates);
        let rows: Vec<String> = (0..n)
            .map(|r| {
                let row: Vec<String> = (0..n).map(|c| num(m[r * n + c])).collect();
                format!("[{}]", row.join(", "))
            })
            .collect();
        Err(Error::KineticEnergyNotPositive {
            state: state.join(", "),
            detail: format!("M = [{}]", rows.join(", ")),
        })
    }

    /// The model with the time-dependent terms left out of the equations: what an
    /// equilibrium and a linearization read.
    fn model_at_rest(&self) -> Result<Model> {
        let mut model = self.inner.model().clone();
        if let Some((f, dual)) = &self.at_rest {
            let n = self.equations.coordinates().len();
            model.attach_mass_matrix(&self.arguments, n, f.clone(), Some(dual.clone()))?;
        }
        Ok(model)
    }

    /// The symbolic equations of motion.
    pub fn equations(&self) -> &EquationsOfMotion {
        &self.equations
    }

    /// The linear system about the equilibrium `point` (coordinates and speeds not named
    /// are 0; see [`EquationsOfMotion::linearize`]), with this system's current
    /// constants. Its coordinates and speeds are the deviations from the operating point,
    /// initially the current values minus the point's. A point that is not an equilibrium
    /// for the current constants is refused with the forces that remain.
    ///
    /// The time-dependent generalized forces become its forcing, exactly where a term is
    /// `c tᵏ` or `A cos(w t + φ)` / `A sin(w t + φ)` (polynomial and harmonic inputs),
    /// through a compiled closure of the constants and `time` otherwise; the measurements
    /// carry over, evaluated at the operating point plus the deviations.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut s = Scope::new();
    /// s.constants(["m", "l", "g", "T0", "w"])?;
    /// s.coordinate_with_speed("theta", "omega")?;
    /// let mut lm = Lagrange::new(&s)?;
    /// lm.kinetic_energy("m*l^2*omega^2/2")?.potential_energy("-m*g*l*cos(theta)")?;
    /// lm.generalized_force("theta", "T0*cos(w*time)")?;
    /// let sys = LagrangianSystem::new(
    ///     lm.equations_of_motion()?,
    ///     &[("m", 1.0), ("l", 1.0), ("g", 9.81), ("T0", 0.1), ("w", 2.0)],
    /// )?;
    /// let mut linear = sys.linear_system(&[])?;
    /// let forcing = linear.forcing();
    /// assert_eq!(forcing[0].1.value(0.5), Some(0.1 * 1.0_f64.cos()));
    /// let t = linear.forced_response(5.0)?;
    /// // From rest, l²m θ'' + g l m θ = T0 cos(w t): θ = T0 (cos w t − cos ωn t) / (ωn² − w²).
    /// let wn2: f64 = 9.81;
    /// let exact = 0.1 * ((2.0 * 5.0_f64).cos() - (wn2.sqrt() * 5.0).cos()) / (wn2 - 4.0);
    /// assert!((t.column("theta")?.last().unwrap() - exact).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn linear_system(&self, point: &[(&str, Expr)]) -> Result<MultiDoFLinearSystem> {
        let named = self.point(point);
        let named: Vec<(&str, Expr)> = named.iter().map(|(n, v)| (n.as_str(), v.clone())).collect();
        let lin = self.equations.linearize_anyway(&named)?;
        let constants = self.constant_values();
        let residual: Vec<f64> = lin
            .residual()
            .iter()
            .map(|r| r.eval(self.equations.constants(), &constants))
            .collect::<std::result::Result<_, _>>()?;
        let scale = lin
            .stiffness()
            .iter()
            .flatten()
            .chain(lin.mass().iter().flatten())
            .filter_map(|e| e.eval(self.equations.constants(), &constants).ok())
            .fold(0.0_f64, |m, x| m.max(x.abs()));
        if residual.iter().any(|r| r.abs() > 1e-12 * scale.max(1.0)) {
            let point: Vec<String> = lin
                .operating_point()
                .iter()
                .map(|(v, x)| format!("{v} = {x}"))
                .collect();
            return Err(Error::not_an_equilibrium(
                point.join(", "),
                self.equations.coordinates().iter().zip(residual),
                "choose an equilibrium, or call linear_system_anyway to linearize about it all the same",
            ));
        }
        self.build_linear(&lin, &constants)
    }

    /// As [`linear_system`](Self::linear_system), about any operating point (the
    /// accelerations taken zero there); the remaining constant forces are left out of the
    /// linear system, whose forcing is the time-dependent part only.
    pub fn linear_system_anyway(&self, point: &[(&str, Expr)]) -> Result<MultiDoFLinearSystem> {
        let named = self.point(point);
        let named: Vec<(&str, Expr)> = named.iter().map(|(n, v)| (n.as_str(), v.clone())).collect();
        let lin = self.equations.linearize_anyway(&named)?;
        self.build_linear(&lin, &self.constant_values())
    }

    /// The operating point with the system's names of speeds (`q_dot`) read as the
    /// equations' (`q'`).
    fn point(&self, point: &[(&str, Expr)]) -> Vec<(String, Expr)> {
        point
            .iter()
            .map(|(name, value)| {
                let symbolic = self
                    .equations
                    .speeds()
                    .iter()
                    .find(|u| parameter_name(u) == *name)
                    .map_or_else(|| name.to_string(), Expr::to_string);
                (symbolic, value.clone())
            })
            .collect()
    }

    fn constant_values(&self) -> Vec<f64> {
        self.equations
            .constants()
            .iter()
            .map(|c| self.inner.constant(&parameter_name(c)).unwrap_or(f64::NAN))
            .collect()
    }

    fn build_linear(&self, lin: &Linearization, constants: &[f64]) -> Result<MultiDoFLinearSystem> {
        for (matrix, m) in [
            ("mass", lin.mass()),
            ("damping", lin.damping()),
            ("stiffness", lin.stiffness()),
        ] {
            for (row, entries) in m.iter().enumerate() {
                if let Some(col) = entries.iter().position(|e| e.depends_on(&Expr::time())) {
                    return Err(Error::TimeVaryingLinearization {
                        matrix,
                        row,
                        col,
                        entry: entries[col].to_string(),
                    });
                }
            }
        }
        let point = lin.operating_point();
        let n = lin.coordinates().len();
        let at: Vec<f64> = point
            .iter()
            .map(|(_, x)| x.eval(self.equations.constants(), constants))
            .collect::<std::result::Result<_, _>>()?;
        self.check_inertia(Some(&at[..n]))?;
        let mut sys = MultiDoFLinearSystem::new();
        let names: Vec<String> = self
            .equations
            .constants()
            .iter()
            .map(parameter_name)
            .collect();
        let p = self.inner.model().parameters();
        for name in &names {
            sys.add_constant(name, p.constant(name)?)?;
            if let Ok(Some(unit)) = p.unit(name) {
                sys.set_unit(name, &unit)?;
            }
        }
        let mut deviations = Vec::with_capacity(2 * n);
        for (i, v) in lin.coordinates().iter().chain(lin.speeds()).enumerate() {
            let name = parameter_name(v);
            let at = at[i];
            let current = if i < n {
                p.coordinate(&name)?
            } else {
                p.speed(&name)?
            };
            deviations.push((name, current - at));
        }
        for i in 0..n {
            let ((q, x), (u, v)) = (&deviations[i], &deviations[n + i]);
            sys.add_coordinate_with_speed(q, *x, u, *v)?;
            // A deviation has the unit of what it deviates from.
            for name in [q, u] {
                if let Ok(Some(unit)) = p.unit(name) {
                    sys.set_unit(name, &unit)?;
                }
            }
        }
        let outputs: Vec<Expr> = [lin.mass(), lin.damping(), lin.stiffness()]
            .iter()
            .flat_map(|m| m.iter().flatten().cloned())
            .collect();
        let program = Shared::new(Program::compile(&outputs, self.equations.constants())?);
        let f: MatricesFn = Arc::new(move |args: &[f64]| {
            program.eval(args, |out| {
                let m = |k: usize| DMatrix::from_row_slice(n, n, &out[k * n * n..(k + 1) * n * n]);
                (m(0), m(1), m(2))
            })
        });
        let model = sys.model_mut();
        let slots = model.resolve_constants(COEFFICIENTS, &names)?;
        model.attach(Attached::new(Role::Matrices(f), slots), is_coefficients);
        // The checks of the canonical matrices (square, finite, M invertible) run now.
        sys.canonical_matrices()?;
        for (q, force) in lin.coordinates().iter().zip(lin.time_forcing()) {
            let name = parameter_name(q);
            for input in forcing::forcing_of(force, self.equations.constants(), constants)? {
                sys.add_forcing(&name, input)?;
            }
        }
        self.copy_measurements(&mut sys, &at)?;
        Ok(sys)
    }

    /// Adds this system's measurements to `linear`, whose coordinates and speeds are the
    /// deviations from `at` (coordinates, then speeds): each reads `at` plus them.
    fn copy_measurements(&self, linear: &mut MultiDoFLinearSystem, at: &[f64]) -> Result<()> {
        let p = self.inner.model().parameters();
        let n = at.len() / 2;
        for i in 0..p.count(Group::Measurement) {
            let (name, slots, func) = p.measurement_parts(i);
            let mut arguments = Vec::with_capacity(slots.len());
            let mut offsets = Vec::new();
            for (k, slot) in slots.iter().enumerate() {
                let offset = match *slot {
                    Slot::Coordinate(j) => at[j],
                    Slot::Speed(j) => at[n + j],
                    _ => 0.0,
                };
                if offset != 0.0 {
                    offsets.push((k, offset));
                }
                arguments.push(match slot.group() {
                    Some((group, j)) => p.names(group).nth(j).unwrap_or_default().to_string(),
                    None => "time".to_string(),
                });
            }
            let func = func.clone();
            let shifted: crate::parameters::ScalarFn = if offsets.is_empty() {
                func
            } else {
                Arc::new(move |args: &[f64]| {
                    let mut a = args.to_vec();
                    for &(k, offset) in &offsets {
                        a[k] += offset;
                    }
                    func(&a)
                })
            };
            let model = linear.model_mut();
            model.add_measurement_function(name, &arguments, shifted)?;
            if let Some(unit) = p.measurement_unit(i) {
                model.set_unit(name, &unit)?;
            }
        }
        Ok(())
    }
}

impl System for LagrangianSystem {
    fn model(&self) -> &Model {
        self.inner.model()
    }
    fn model_mut(&mut self) -> &mut Model {
        self.inner.model_mut()
    }
}

impl NonLinearSystem for LagrangianSystem {
    /// As for any nonlinear system, with the time-dependent terms of the equations left
    /// out: they are the input, not a static load.
    fn equilibrium(&self) -> Result<Vec<f64>> {
        nonlinear::equilibrium(&self.model_at_rest()?)
    }

    /// As for any nonlinear system, with the time-dependent terms left out (give them to
    /// the linear system as forcing, or use [`LagrangianSystem::linear_system`], which
    /// does), after checking that the mass matrix is positive definite there.
    fn linearize(&self, coordinates: &[f64]) -> Result<nonlinear::Linearization> {
        if coordinates.len() == self.equations.coordinates().len() {
            self.check_inertia(Some(coordinates))?;
        }
        nonlinear::linearize(&self.model_at_rest()?, coordinates)
    }
}

impl fmt::Display for LagrangianSystem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self.model(), f)?;
        writeln!(f)?;
        writeln!(f, "Equations of motion")?;
        writeln!(f, "===================")?;
        writeln!(f, "{}", self.equations)
    }
}

impl fmt::Debug for LagrangianSystem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}
