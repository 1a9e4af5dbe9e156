//! Systems derived symbolically: equations of motion from Lagrange's method
//! ([`resonance_sym::Lagrange`]) as a nonlinear system of the core, and their
//! linearization as a [`MultiDoFLinearSystem`], so every response, modal tool and plot
//! works on them unchanged; and measurements given as expressions.
//!
//! The equations are compiled once ([`resonance_sym::Program`]: a flat instruction list,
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

use std::fmt;
use std::sync::{Arc, Mutex, OnceLock, PoisonError};

use nalgebra::DMatrix;
use num_dual::Dual64;
use resonance_sym::{EquationsOfMotion, Expr, Linearization, Node, Program, Scope, Term};

use crate::error::{Error, Result};
use crate::linear::{LinearSystem, MultiDoFLinearSystem};
use crate::model::{is_coefficients, Attached, MatricesFn, Model, Role, COEFFICIENTS};
use crate::nonlinear::{MultiDoFNonLinearSystem, NonLinearSystem};
use crate::parameters::Group;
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

/// The equations of motion from Lagrange's method as a nonlinear system of the core:
/// `M(q, t) q̈ = f(q, q̇, t)` compiled, integrated by the solvers of
/// [`NonLinearSystem`], with the symbolic linearization about an operating point as a
/// [`MultiDoFLinearSystem`].
///
/// Its coordinates and speeds are those of the equations (initially 0; a speed without a
/// name of its own is called `<coordinate>_dot`), its constants those of the scope.
#[derive(Clone)]
pub struct LagrangianSystem {
    inner: MultiDoFNonLinearSystem,
    equations: EquationsOfMotion,
}

impl LagrangianSystem {
    /// The system of `equations` with the constants' values (every constant of the
    /// scope needs one).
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
        let mut outputs: Vec<Expr> = equations.mass_matrix().iter().flatten().cloned().collect();
        outputs.extend(equations.forcing().iter().cloned());
        let program = Shared::new(Program::compile(&outputs, &inputs)?);
        let n = equations.coordinates().len();
        let arguments: Vec<String> = inputs.iter().map(parameter_name).collect();
        let f = Arc::new(move |args: &[f64], m: &mut [f64], rhs: &mut [f64]| {
            program.eval(args, |out| {
                m.copy_from_slice(&out[..n * n]);
                rhs.copy_from_slice(&out[n * n..]);
            })
        });
        // Dual numbers for the core's exact linearization and equilibrium search: the
        // values and their directional derivatives (symbolic, compiled on first use).
        let tangent_program: Arc<OnceLock<Option<Shared>>> = Arc::new(OnceLock::new());
        let dual = Arc::new(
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
        inner
            .model_mut()
            .attach_mass_matrix(&arguments, n, f, Some(dual))?;
        Ok(Self { inner, equations })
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
    /// accelerations taken zero there); the remaining forces are left out of the linear
    /// system, which has no constant forcing.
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
        let point = lin.operating_point();
        let n = lin.coordinates().len();
        let mut deviations = Vec::with_capacity(2 * n);
        for (i, v) in lin.coordinates().iter().chain(lin.speeds()).enumerate() {
            let name = parameter_name(v);
            let at = point[i].1.eval(self.equations.constants(), constants)?;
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
        Ok(sys)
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

impl NonLinearSystem for LagrangianSystem {}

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

/// Measurements given as expressions (text or [`Expr`]) of a system's constants,
/// coordinates, speeds, earlier measurements and `time`; compiled once.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// use resonance::derived::ExpressionMeasurements;
/// let mut sys = MultiDoFLinearSystem::new();
/// sys.add_constant("l", 2.0)?;
/// sys.add_coordinate_with_speed("theta", 0.5, "omega", 0.0)?;
/// sys.add_measurement_expression("x", "l*sin(theta)")?;
/// assert_eq!(sys.measurement("x")?, 2.0 * 0.5_f64.sin());
/// # Ok::<(), resonance::Error>(())
/// ```
pub trait ExpressionMeasurements: System {
    /// Adds measurement `name`, the value of `expression`.
    fn add_measurement_expression(&mut self, name: &str, expression: impl Term) -> Result<()>
    where
        Self: Sized,
    {
        let p = self.model().parameters();
        let mut scope = Scope::new();
        for c in p.names(Group::Constant).chain(p.names(Group::Measurement)) {
            scope.constant(c)?;
        }
        let coordinates: Vec<&str> = p.names(Group::Coordinate).collect();
        let speeds: Vec<&str> = p.names(Group::Speed).collect();
        for (i, q) in coordinates.iter().enumerate() {
            match speeds.get(i) {
                Some(u) => scope.coordinate_with_speed(q, u)?,
                None => scope.coordinate(q)?,
            };
        }
        let e = expression.to_expr(&scope)?;
        let inputs = e.variables();
        let arguments: Vec<String> = inputs.iter().map(parameter_name).collect();
        let program = Shared::new(Program::compile(std::slice::from_ref(&e), &inputs)?);
        self.model_mut().add_measurement_function(
            name,
            &arguments,
            Arc::new(move |args: &[f64]| program.eval(args, |out| out[0])),
        )
    }
}

impl<S: System> ExpressionMeasurements for S {}
