//! Our small integrator interface: the method ([`Solver`]), the problem ([`OdeProblem`])
//! and the output ([`StepObserver`]) kept apart, with adapters to the
//! `differential-equations` crate (DOP853, DOPRI5, Radau5) and our own fixed-step RK4.

use std::fmt;
use std::str::FromStr;

use differential_equations::control::ControlFlag;
use differential_equations::error::Error as DeError;
use differential_equations::interpolate::Interpolation;
use differential_equations::methods::{ExplicitRungeKutta, ImplicitRungeKutta};
use differential_equations::ode::{solve_ode, OrdinaryNumericalMethod, ODE};
use differential_equations::solout::Solout;
use differential_equations::solution::Solution;

use crate::error::{Error, Result};

/// The integration methods a nonlinear system can use.
///
/// Chosen in code (`Method::Radau5`) or by name, for example from a command line:
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::nonlinear::Method;
/// assert_eq!("dop853".parse::<Method>()?, Method::Dop853);
/// assert_eq!("rungakutta4".parse::<Method>()?, Method::Rk4); // the original's name
/// assert_eq!(
///     "radua5".parse::<Method>().unwrap_err().to_string(),
///     "unknown integration method 'radua5' (did you mean 'radau5'?); the methods are: dop853, dopri5, radau5, rk4"
/// );
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Method {
    /// Dormand–Prince 8(5,3), adaptive, with 7th-order dense output: the default, for
    /// non-stiff problems (nearly every vibration problem).
    #[default]
    Dop853,
    /// Dormand–Prince 5(4), adaptive, with 4th-order dense output: cheaper per step, for
    /// loose tolerances.
    Dopri5,
    /// Radau IIA of order 5, implicit, adaptive: for stiff problems (very stiff springs,
    /// fast dampers next to slow motion).
    Radau5,
    /// The classic fixed-step Runge–Kutta of order 4 the course uses: one step per sample
    /// interval unless [`Solver::rk4_substeps`] asks for more; every stage at its correct
    /// time (the original evaluated them one step late).
    Rk4,
}

impl Method {
    /// Every method, in the order the messages list them.
    pub const ALL: [Method; 4] = [Method::Dop853, Method::Dopri5, Method::Radau5, Method::Rk4];

    /// The method's name, as `FromStr` reads it.
    pub fn name(self) -> &'static str {
        match self {
            Method::Dop853 => "dop853",
            Method::Dopri5 => "dopri5",
            Method::Radau5 => "radau5",
            Method::Rk4 => "rk4",
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Method {
    type Err = Error;

    /// Reads a method name in any case; the original's `rungakutta4` means RK4 and its
    /// `lsoda` means the default adaptive method (DOP853).
    fn from_str(s: &str) -> Result<Self> {
        let lower = s.trim().to_ascii_lowercase();
        let found = match lower.as_str() {
            "rungakutta4" | "rungekutta4" | "runge-kutta4" => Some(Method::Rk4),
            "lsoda" => Some(Method::Dop853),
            other => Method::ALL.into_iter().find(|m| m.name() == other),
        };
        found.ok_or_else(|| {
            let available: Vec<String> = Method::ALL.iter().map(|m| m.name().to_string()).collect();
            Error::UnknownMethod {
                name: s.to_string(),
                suggestion: resonance_sym::names::closest(
                    &lower,
                    available.iter().map(String::as_str),
                )
                .map(str::to_string),
                available,
            }
        })
    }
}

/// How a nonlinear system is integrated: method, tolerances and step limits.
///
/// Defaults: DOP853, `rtol = 1e-10`, `atol = 1e-12`, no maximum step, at most 10^7 steps,
/// one RK4 step per sample interval. The error of an adaptive step is kept below
/// `atol + rtol * |y|` per state.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::nonlinear::{Method, Solver};
/// let solver = Solver::new(Method::Radau5).tolerances(1e-8, 1e-10).max_step(0.01);
/// assert_eq!(solver.rtol, 1e-8);
/// assert_eq!(Solver::default().method, Method::Dop853);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solver {
    /// The integration method.
    pub method: Method,
    /// Relative tolerance of the adaptive methods.
    pub rtol: f64,
    /// Absolute tolerance of the adaptive methods.
    pub atol: f64,
    /// The largest step an adaptive method may take, in seconds (infinite by default).
    /// Lower it if an event function can cross zero and back within one step.
    pub max_step: f64,
    /// The most steps a run may take before giving up.
    pub max_steps: usize,
    /// RK4 steps per sample interval (1, the course's choice, by default).
    pub rk4_substeps: usize,
}

impl Default for Solver {
    fn default() -> Self {
        Self::new(Method::Dop853)
    }
}

impl Solver {
    /// The default settings with another method.
    pub fn new(method: Method) -> Self {
        Self {
            method,
            rtol: 1e-10,
            atol: 1e-12,
            max_step: f64::INFINITY,
            max_steps: 10_000_000,
            rk4_substeps: 1,
        }
    }

    /// The same settings with relative and absolute tolerances `rtol` and `atol`.
    pub fn tolerances(self, rtol: f64, atol: f64) -> Self {
        Self { rtol, atol, ..self }
    }

    /// The same settings with a maximum step in seconds.
    pub fn max_step(self, max_step: f64) -> Self {
        Self { max_step, ..self }
    }

    /// The same settings with at most `max_steps` steps.
    pub fn max_steps(self, max_steps: usize) -> Self {
        Self { max_steps, ..self }
    }

    /// The same settings with `substeps` RK4 steps per sample interval.
    pub fn rk4_substeps(self, substeps: usize) -> Self {
        Self {
            rk4_substeps: substeps,
            ..self
        }
    }

    /// Checks the settings, naming the bad one.
    pub fn check(&self) -> Result<()> {
        let positive = |v: f64| v.is_finite() && v > 0.0;
        if !positive(self.rtol) {
            return Err(Error::BadSolverSetting {
                what: "relative tolerance rtol",
                value: self.rtol,
            });
        }
        if !positive(self.atol) {
            return Err(Error::BadSolverSetting {
                what: "absolute tolerance atol",
                value: self.atol,
            });
        }
        if self.max_step.is_nan() || self.max_step <= 0.0 {
            return Err(Error::BadSolverSetting {
                what: "maximum step",
                value: self.max_step,
            });
        }
        if self.max_steps == 0 {
            return Err(Error::BadSolverSetting {
                what: "maximum number of steps",
                value: 0.0,
            });
        }
        if self.rk4_substeps == 0 {
            return Err(Error::BadSolverSetting {
                what: "number of RK4 substeps",
                value: 0.0,
            });
        }
        Ok(())
    }
}

/// A first-order system `y' = f(t, y)`.
pub trait OdeProblem {
    /// The number of states.
    fn dim(&self) -> usize;
    /// Writes `f(t, y)` into `dy`.
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]);
}

/// What the observer wants after a step.
#[derive(Clone, Debug, PartialEq)]
pub enum Control {
    /// Go on.
    Continue,
    /// Start again at this time from this state (after an event changed it).
    Restart(f64, Vec<f64>),
    /// End the integration here.
    Stop,
}

/// Receives every accepted step with a dense interpolant over it.
pub trait StepObserver {
    /// Called after the step from `t_prev` to `t` ended in state `y`; `dense(s, out)`
    /// writes the state at any `s` in `[t_prev, t]` into `out`.
    fn step(
        &mut self,
        t_prev: f64,
        t: f64,
        y: &[f64],
        dense: &mut dyn FnMut(f64, &mut [f64]),
    ) -> Control;
}

/// Counts of one integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct IntegrationStats {
    /// Right-hand side evaluations by the integrator (not counting events and output).
    pub evaluations: usize,
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Restarts after events.
    pub restarts: usize,
}

/// Integrates `problem` from `(t0, y0)` to `tf`, reporting steps to `observer`.
/// `sample_interval` sets the RK4 step.
pub fn integrate(
    solver: &Solver,
    problem: &dyn OdeProblem,
    t0: f64,
    tf: f64,
    y0: &[f64],
    sample_interval: f64,
    observer: &mut dyn StepObserver,
) -> Result<IntegrationStats> {
    solver.check()?;
    match solver.method {
        Method::Rk4 => super::rk4::integrate(
            problem,
            t0,
            tf,
            y0,
            sample_interval / solver.rk4_substeps as f64,
            solver.max_steps,
            observer,
        ),
        Method::Dop853 => {
            // Small systems run on arrays: no allocation inside the crate's steps.
            macro_rules! dop853 {
                ($($n:literal)*) => {
                    match problem.dim() {
                        $($n => {
                            let mut m = ExplicitRungeKutta::dop853()
                                .rtol(solver.rtol)
                                .atol(solver.atol)
                                .h_max(solver.max_step)
                                .max_steps(solver.max_steps);
                            segments::<_, [f64; $n]>(
                                &mut m, solver, problem, t0, tf, y0, observer, true,
                                |m, h| m.h0 = h,
                            )
                        })*
                        _ => {
                            let mut m = ExplicitRungeKutta::dop853()
                                .rtol(solver.rtol)
                                .atol(solver.atol)
                                .h_max(solver.max_step)
                                .max_steps(solver.max_steps);
                            segments::<_, Vec<f64>>(
                                &mut m, solver, problem, t0, tf, y0, observer, true,
                                |m, h| m.h0 = h,
                            )
                        }
                    }
                };
            }
            dop853!(2 4 6 8)
        }
        Method::Dopri5 => {
            let mut m = ExplicitRungeKutta::dopri5()
                .rtol(solver.rtol)
                .atol(solver.atol)
                .h_max(solver.max_step)
                .max_steps(solver.max_steps);
            segments::<_, Vec<f64>>(
                &mut m,
                solver,
                problem,
                t0,
                tf,
                y0,
                observer,
                false,
                |m, h| m.h0 = h,
            )
        }
        Method::Radau5 => {
            // The crate's Radau5 sizes its work vectors from `Y::zeros()`, which is empty
            // for `Vec`, so it runs on fixed-size arrays. Its error estimate is
            // optimistic at tight tolerances (3e-6 instead of 1e-10 on a pendulum over
            // 2 s), and its dense output is the order-3 collocation polynomial, so its
            // step is capped at the sample interval, which restores the accuracy.
            let h_max = solver.max_step.min(sample_interval);
            macro_rules! radau {
                ($($n:literal)*) => {
                    match problem.dim() {
                        $($n => {
                            let mut m = ImplicitRungeKutta::radau5()
                                .rtol(solver.rtol)
                                .atol(solver.atol)
                                .h_max(h_max)
                                .max_steps(solver.max_steps);
                            segments::<_, [f64; $n]>(
                                &mut m, solver, problem, t0, tf, y0, observer, false,
                                |m, h| m.h0 = h,
                            )
                        })*
                        states => Err(Error::MethodTooSmall {
                            method: "radau5",
                            limit: 12,
                            states,
                        }),
                    }
                };
            }
            radau!(2 4 6 8 10 12)
        }
    }
}

/// A state type the crate's methods can run on, seen as a slice.
trait Buffer: differential_equations::traits::State<f64> {
    fn from_slice(values: &[f64]) -> Self;
    fn slice(&self) -> &[f64];
    fn slice_mut(&mut self) -> &mut [f64];
}

impl Buffer for Vec<f64> {
    fn from_slice(values: &[f64]) -> Self {
        values.to_vec()
    }
    fn slice(&self) -> &[f64] {
        self
    }
    fn slice_mut(&mut self) -> &mut [f64] {
        self
    }
}

impl<const N: usize> Buffer for [f64; N] {
    fn from_slice(values: &[f64]) -> Self {
        std::array::from_fn(|i| values[i])
    }
    fn slice(&self) -> &[f64] {
        self
    }
    fn slice_mut(&mut self) -> &mut [f64] {
        self
    }
}

struct Adapter<'a>(&'a dyn OdeProblem);

impl<Y: Buffer> ODE<f64, Y> for Adapter<'_> {
    fn diff(&self, t: f64, y: &Y, dydt: &mut Y) {
        self.0.rhs(t, y.slice(), dydt.slice_mut());
    }
}

/// Forwards the crate's per-step callback to our observer; a restart ends the crate's
/// run so that the next segment starts with a fresh method (the crate's own state
/// modification keeps a stale initial step).
struct Forward<'a> {
    observer: &'a mut dyn StepObserver,
    problem: &'a dyn OdeProblem,
    control: Control,
    /// Correct the crate's DOP853 interpolant (see [`Forward::dop853`]).
    fix_dop853: bool,
    /// The derivative at the start of the current step (DOP853 correction).
    slope: Vec<f64>,
    /// A buffer for the next step's end derivative.
    spare: Vec<f64>,
    evaluations: usize,
}

/// `differential-equations` 0.7 evaluates the inner factor of DOP853's 7th-order
/// interpolant with `s` and `1 - s` swapped (its dense output is then only about
/// 4th-order accurate: 5e-7 at rtol 1e-10). With Hairer's form
/// `P(s) = A(s) + s²(1-s)² Q(s)`, the crate gives `A(s) + s²(1-s)² Q(1-s)`, so
/// `P(s) = crate(1-s) + A(s) - A(1-s)`, and
/// `A(s) - A(1-s) = (2s-1) (Δy + s(1-s)(2Δy - h(f0 + f1)))`.
#[allow(clippy::too_many_arguments)]
fn dop853(
    s: f64,
    h: f64,
    y0: &[f64],
    y1: &[f64],
    f0: &[f64],
    f1: &[f64],
    mirrored: &[f64],
    out: &mut [f64],
) {
    let (s1, odd) = (1.0 - s, 2.0 * s - 1.0);
    // Zipped, so that the loop has no bounds checks (it runs once per sample).
    let inputs = y0.iter().zip(y1).zip(f0.iter().zip(f1)).zip(mirrored);
    for (o, (((a, b), (fa, fb)), m)) in out.iter_mut().zip(inputs) {
        let dy = b - a;
        let c3 = 2.0 * dy - h * (fa + fb);
        *o = m + odd * (dy + s * s1 * c3);
    }
}

impl<Y: Buffer> Solout<f64, Y> for Forward<'_> {
    fn solout<I>(
        &mut self,
        t_curr: f64,
        t_prev: f64,
        y_curr: &Y,
        y_prev: &Y,
        interpolator: &mut I,
        _solution: &mut Solution<f64, Y>,
    ) -> ControlFlag<f64, Y>
    where
        I: Interpolation<f64, Y> + ?Sized,
    {
        let n = y_curr.slice().len();
        if t_curr == t_prev {
            if self.fix_dop853 {
                self.slope = vec![0.0; n];
                self.problem.rhs(t_curr, y_curr.slice(), &mut self.slope);
                self.evaluations += 1;
            }
            return ControlFlag::Continue; // the call at the initial point
        }
        let mut end_slope = std::mem::take(&mut self.spare);
        if self.fix_dop853 {
            end_slope.resize(n, 0.0);
            self.problem.rhs(t_curr, y_curr.slice(), &mut end_slope);
            self.evaluations += 1;
        }
        let h = t_curr - t_prev;
        let (yc, yp) = (y_curr.slice(), y_prev.slice());
        let slope = std::mem::take(&mut self.slope);
        let fix = self.fix_dop853;
        let mut dense = |s: f64, out: &mut [f64]| {
            let s = s.clamp(t_prev, t_curr);
            if s == t_curr {
                out.copy_from_slice(yc);
                return;
            }
            if s == t_prev {
                out.copy_from_slice(yp);
                return;
            }
            if fix {
                let theta = (s - t_prev) / h;
                let mirror = (t_prev + (1.0 - theta) * h).clamp(t_prev, t_curr);
                match interpolator.interpolate(mirror) {
                    Ok(m) => dop853(theta, h, yp, yc, &slope, &end_slope, m.slice(), out),
                    Err(_) => out.copy_from_slice(yc),
                }
                return;
            }
            match interpolator.interpolate(s) {
                Ok(y) => out.copy_from_slice(y.slice()),
                Err(_) => out.copy_from_slice(yc),
            }
        };
        let control = self.observer.step(t_prev, t_curr, yc, &mut dense);
        self.spare = slope;
        self.slope = end_slope;
        match control {
            Control::Continue => ControlFlag::Continue,
            other => {
                self.control = other;
                ControlFlag::Terminate
            }
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn segments<M, Y>(
    method: &mut M,
    solver: &Solver,
    problem: &dyn OdeProblem,
    mut t0: f64,
    tf: f64,
    y0: &[f64],
    observer: &mut dyn StepObserver,
    fix_dop853: bool,
    set_h0: impl Fn(&mut M, f64),
) -> Result<IntegrationStats>
where
    Y: Buffer,
    M: OrdinaryNumericalMethod<f64, Y> + Interpolation<f64, Y>,
{
    let ode = Adapter(problem);
    let mut y = Y::from_slice(y0);
    let mut stats = IntegrationStats::default();
    while tf - t0 > 4.0 * f64::EPSILON * tf.abs().max(1.0) {
        let mut forward = Forward {
            observer: &mut *observer,
            problem,
            control: Control::Continue,
            fix_dop853,
            slope: Vec::new(),
            spare: Vec::new(),
            evaluations: 0,
        };
        let solution = solve_ode(method, &ode, t0, tf, &y, &mut forward);
        let control = std::mem::replace(&mut forward.control, Control::Continue);
        stats.evaluations += forward.evaluations;
        match solution {
            Ok(s) => {
                stats.evaluations += s.evals.function;
                stats.accepted += s.steps.accepted;
                stats.rejected += s.steps.rejected;
            }
            Err(e) => return Err(crate_error(solver, e, t0, tf)),
        }
        match control {
            Control::Restart(t, state) => {
                stats.restarts += 1;
                let h = method.h().abs().min(tf - t);
                if h > 0.0 {
                    set_h0(method, h);
                }
                t0 = t;
                y = Y::from_slice(&state);
            }
            Control::Stop | Control::Continue => break,
        }
    }
    Ok(stats)
}

fn crate_error<Y: Buffer>(solver: &Solver, e: DeError<f64, Y>, t0: f64, tf: f64) -> Error {
    let method = solver.method.name();
    let (time, state, reason, hint) = match e {
        DeError::MaxSteps { t, y } => {
            let reach = solver.max_step * solver.max_steps as f64;
            let hint = if reach <= (tf - t0).abs() {
                // The step cap, not the equations, ran out the steps.
                format!(
                    "the largest step allowed, Solver::max_step = {} s, times Solver::max_steps = {} covers only {} s of the {} s to go; raise max_step (by default it has no limit) or max_steps",
                    crate::error::num(solver.max_step),
                    solver.max_steps,
                    crate::error::num(reach),
                    crate::error::num((tf - t0).abs())
                )
            } else {
                "the equations may be stiff (try Method::Radau5) or the time span very long; raise Solver::max_steps if the steps are needed".to_string()
            };
            (
                t,
                y.slice().to_vec(),
                format!(
                    "it took more than {}",
                    crate::error::count(&solver.max_steps, "step", "steps")
                ),
                hint,
            )
        }
        DeError::StepSize { t, y } => (
            t,
            y.slice().to_vec(),
            "its step size fell below what it can resolve, so it cannot meet the tolerance".to_string(),
            "the equations may jump there (declare friction with add_coulomb_friction and impacts with add_event instead of sign() or if/else), be stiff (try Method::Radau5), or the tolerance may be too tight (keep rtol above about 1e-14)".to_string(),
        ),
        DeError::Stiffness { t, y } => (
            t,
            y.slice().to_vec(),
            "the problem is stiff there".to_string(),
            "use Method::Radau5".to_string(),
        ),
        DeError::LinearAlgebra { t, y, msg } => (
            t,
            y.slice().to_vec(),
            format!("a linear solve failed ({msg})"),
            "the equations may be singular there; check them, or try Method::Dop853".to_string(),
        ),
        other => (
            f64::NAN,
            Vec::new(),
            format!("{other:?}"),
            "check the equations and the solver settings".to_string(),
        ),
    };
    Error::IntegrationFailed {
        method,
        time,
        state: state
            .iter()
            .map(|v| format!("{v:e}"))
            .collect::<Vec<_>>()
            .join(", "),
        reason,
        hint,
    }
}
