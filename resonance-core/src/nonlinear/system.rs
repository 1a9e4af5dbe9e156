//! The behaviour every nonlinear system shares: equations, friction, events, solver
//! settings and the free response.

use std::sync::Arc;

use super::equations::{
    explicit_from_fn, explicit_generic, mass_from_fn, mass_generic, Equations, Fatal, Form,
    FrictionRun, LevelsFn, MassMatrixEquations, Model, EQUATIONS,
};
use super::events::{
    ActionKind, Crossing, Driver, EventAction, EventFn, EventRecord, EventRun, ResolvedAction,
};
use super::linearize::{self, Linearization};
use super::ode::{integrate, OdeProblem, Solver};
use crate::error::{finite, Error, Result};
use crate::parameters::{Group, Parameters, Slot};
use crate::response::{assemble, column_count, StateHistory};
use crate::sampling::Sampling;
use crate::system::System;
use crate::trajectory::Trajectory;

#[derive(Clone)]
struct FrictionDef {
    speed: String,
    label: String,
    levels: LevelsFn,
}

#[derive(Clone)]
struct EventDef {
    name: String,
    label: String,
    g: EventFn,
    direction: Crossing,
    action: ActionKind,
}

/// Counts of the latest run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RunStats {
    /// Every evaluation of the equations: integration, event location and the
    /// acceleration columns.
    pub evaluations: usize,
    /// Accepted integration steps.
    pub accepted_steps: usize,
    /// Rejected integration steps.
    pub rejected_steps: usize,
    /// Events and friction switches.
    pub events: usize,
}

/// The state shared by [`SingleDoFNonLinearSystem`](super::SingleDoFNonLinearSystem) and
/// [`MultiDoFNonLinearSystem`](super::MultiDoFNonLinearSystem).
#[derive(Clone)]
pub struct NonlinearCore {
    pub(crate) type_name: String,
    pub(crate) parameters: Parameters,
    form: Option<Form>,
    frictions: Vec<FrictionDef>,
    events: Vec<EventDef>,
    solver: Solver,
    result: Option<Arc<Trajectory>>,
    log: Vec<EventRecord>,
    stats: Option<RunStats>,
}

impl NonlinearCore {
    pub(crate) fn new(type_name: &str, parameters: Parameters) -> Self {
        Self {
            type_name: type_name.to_string(),
            parameters,
            form: None,
            frictions: Vec::new(),
            events: Vec::new(),
            solver: Solver::default(),
            result: None,
            log: Vec::new(),
            stats: None,
        }
    }

    pub(crate) fn result(&self) -> Option<Arc<Trajectory>> {
        self.result.clone()
    }

    pub(crate) fn has_equations(&self) -> bool {
        self.form.is_some()
    }

    pub(crate) fn form(&self) -> Result<&Form> {
        self.form.as_ref().ok_or(Error::MissingEquations)
    }

    fn states(&self) -> usize {
        2 * self.parameters.count(Group::Coordinate)
    }

    fn state_names(&self) -> Vec<String> {
        let p = &self.parameters;
        p.names(Group::Coordinate)
            .chain(p.names(Group::Speed))
            .map(str::to_string)
            .collect()
    }

    /// `name = value, ...` of a state vector, for messages.
    pub(crate) fn describe(&self, y: &[f64]) -> String {
        self.state_names()
            .iter()
            .zip(y)
            .map(|(n, v)| format!("{n} = {v}"))
            .collect::<Vec<_>>()
            .join(", ")
    }

    pub(crate) fn check_count(&self, form: &Form) -> Result<()> {
        let expected = self.states();
        if form.outputs() != expected {
            let names = self.state_names();
            return Err(match form {
                Form::Explicit { outputs, .. } => Error::DerivativeCount {
                    got: *outputs,
                    expected,
                    states: resonance_sym::names::list(&names),
                },
                Form::MassMatrix { dof, .. } => Error::MassMatrixSize {
                    got: *dof,
                    expected: expected / 2,
                    coordinates: resonance_sym::names::list(
                        self.parameters
                            .names(Group::Coordinate)
                            .map(str::to_string)
                            .collect::<Vec<_>>(),
                    ),
                },
            });
        }
        Ok(())
    }

    fn attach(&mut self, arguments: &[&str], form: Form) -> Result<()> {
        let slots = self
            .parameters
            .resolve(&format!("the {EQUATIONS}"), arguments)?;
        self.check_count(&form)?;
        self.parameters.bind(EQUATIONS, slots);
        self.form = Some(form);
        Ok(())
    }

    /// Attaches mass-matrix equations of any size (for systems derived symbolically,
    /// whose argument count is known only at run time).
    pub(crate) fn attach_mass_matrix(
        &mut self,
        arguments: &[&str],
        dof: usize,
        f: super::equations::MassFn<f64>,
        dual: Option<super::equations::MassFn<num_dual::Dual64>>,
    ) -> Result<()> {
        self.attach(arguments, Form::MassMatrix { f, dual, dof })
    }

    /// The slots of the equations, resolved when they were attached (and kept right when
    /// other names are removed).
    pub(crate) fn slots(&self) -> Vec<Slot> {
        self.parameters
            .binding(EQUATIONS)
            .map(<[Slot]>::to_vec)
            .unwrap_or_default()
    }

    fn speed_index(&self, name: &str, context: &str) -> Result<usize> {
        match self.parameters.find(name) {
            Some((Group::Speed, i)) => Ok(i),
            Some((group, _)) => Err(Error::WrongGroup {
                name: name.to_string(),
                group: group.word(),
                context: context.to_string(),
                needed: "speed",
            }),
            None => Err(self.unknown(name, context, Group::Speed)),
        }
    }

    fn unknown(&self, name: &str, context: &str, group: Group) -> Error {
        let available: Vec<String> = self.parameters.names(group).map(str::to_string).collect();
        Error::UnknownName {
            name: name.to_string(),
            context: context.to_string(),
            suggestion: resonance_sym::names::closest(name, available.iter().map(String::as_str))
                .map(str::to_string),
            available,
        }
    }

    fn state_index(&self, name: &str, context: &str) -> Result<usize> {
        let n = self.parameters.count(Group::Coordinate);
        match self.parameters.find(name) {
            Some((Group::Coordinate, i)) => Ok(i),
            Some((Group::Speed, i)) => Ok(n + i),
            Some((group, _)) => Err(Error::WrongGroup {
                name: name.to_string(),
                group: group.word(),
                context: context.to_string(),
                needed: "coordinate or speed",
            }),
            None => {
                let p = &self.parameters;
                let available: Vec<String> = p
                    .names(Group::Coordinate)
                    .chain(p.names(Group::Speed))
                    .map(str::to_string)
                    .collect();
                Err(Error::UnknownName {
                    name: name.to_string(),
                    context: context.to_string(),
                    suggestion: resonance_sym::names::closest(
                        name,
                        available.iter().map(String::as_str),
                    )
                    .map(str::to_string),
                    available,
                })
            }
        }
    }

    fn resolve_action(&self, event: &EventDef) -> Result<ResolvedAction> {
        let context = format!("the event '{}'", event.name);
        Ok(match &event.action {
            ActionKind::Record => ResolvedAction::Record,
            ActionKind::Stop => ResolvedAction::Stop,
            ActionKind::Reflect { speed, restitution } => ResolvedAction::Reflect {
                state: self.parameters.count(Group::Coordinate)
                    + self.speed_index(speed, &context)?,
                restitution: *restitution,
            },
            ActionKind::Switch { constant, value } => match self.parameters.find(constant) {
                Some((Group::Constant, i)) => ResolvedAction::Switch {
                    constant: i,
                    value: *value,
                },
                Some((group, _)) => {
                    return Err(Error::WrongGroup {
                        name: constant.clone(),
                        group: group.word(),
                        context,
                        needed: "constant",
                    })
                }
                None => return Err(self.unknown(constant, &context, Group::Constant)),
            },
            ActionKind::Jump {
                targets,
                arguments,
                f,
            } => {
                let targets = targets
                    .iter()
                    .map(|t| self.state_index(t, &context))
                    .collect::<Result<Vec<_>>>()?;
                let arguments: Vec<&str> = arguments.iter().map(String::as_str).collect();
                ResolvedAction::Jump {
                    targets,
                    slots: self.parameters.resolve(&context, &arguments)?,
                    f: Arc::clone(f),
                }
            }
        })
    }

    fn run(&mut self, sampling: Sampling) -> Result<Arc<Trajectory>> {
        let form = self.form()?.clone();
        let p = &self.parameters;
        let n = p.count(Group::Coordinate);
        if n == 0 {
            return Err(Error::NoCoordinates);
        }
        let (coordinates, speeds) = (n, p.count(Group::Speed));
        if coordinates != speeds {
            return Err(Error::SpeedCountMismatch {
                coordinates,
                speeds,
            });
        }
        self.check_count(&form)?;
        self.solver.check()?;
        sampling.check_size(column_count(p))?;
        let times = sampling.times()?;
        // An element whose levels are constant zeros (a frictionless clock) is left out,
        // so that its speed's zero crossings do not restart the integration.
        let zero_levels = |f: &FrictionDef| {
            let slots = p.binding(&f.label).unwrap_or_default();
            if slots.iter().any(|&s| p.varies(s)) {
                return false;
            }
            let (q, u) = p.state_values();
            let m = p.values(Group::Measurement);
            let frame = crate::parameters::Frame {
                time: 0.0,
                coordinates: &q,
                speeds: &u,
                measurements: &m,
            };
            let mut args = Vec::new();
            p.gather(slots, &frame, &mut args);
            let (fk, fs) = (f.levels)(&args);
            fk == 0.0 && (fs == 0.0 || fs.is_nan())
        };
        let kept: Vec<&FrictionDef> = self.frictions.iter().filter(|f| !zero_levels(f)).collect();
        let frictions = kept
            .iter()
            .map(|f| {
                Ok(FrictionRun {
                    speed: self.speed_index(&f.speed, "a friction element")?,
                    slots: p
                        .binding(&f.label)
                        .map(<[Slot]>::to_vec)
                        .unwrap_or_default(),
                    levels: Arc::clone(&f.levels),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let events = self
            .events
            .iter()
            .map(|e| {
                Ok(EventRun {
                    name: e.name.clone(),
                    slots: p
                        .binding(&e.label)
                        .map(<[Slot]>::to_vec)
                        .unwrap_or_default(),
                    g: Arc::clone(&e.g),
                    direction: e.direction,
                    action: self.resolve_action(e)?,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let friction_names = kept.iter().map(|f| f.speed.clone()).collect();
        let model = Model::new(p.clone(), &form, self.slots(), frictions);
        let mut driver = Driver::new(&model, events, &times, friction_names);
        let (q0, u0) = p.state_values();
        let mut y0: Vec<f64> = q0.into_iter().chain(u0).collect();
        let t0 = times[0];
        driver.start(t0, &mut y0);
        let problem = Problem(&model);
        let interval = if times.len() > 1 {
            times[1] - times[0]
        } else {
            1.0
        };
        let mut stats = None;
        if model.fatal.borrow().is_none() {
            driver.output(t0, &y0);
            driver.next = 1;
            if times.len() > 1 {
                let tf = times[times.len() - 1];
                stats = Some(
                    integrate(&self.solver, &problem, t0, tf, &y0, interval, &mut driver)
                        .map_err(|e| self.name_state(e))?,
                );
            }
        }
        if let Some(fatal) = model.fatal.borrow().clone() {
            return Err(self.fatal_error(fatal));
        }
        if let Some((time, count)) = driver.too_many {
            return Err(Error::TooManyEvents { count, time });
        }
        let kept = driver.next;
        let mut states = std::mem::take(&mut driver.states);
        let mut rates = std::mem::take(&mut driver.rates);
        let log = std::mem::take(&mut driver.log);
        drop(driver);
        let speeds = states.split_off(n);
        let accelerations = rates.split_off(n);
        let history = StateHistory {
            times: times[..kept].to_vec(),
            coordinates: states,
            speeds,
            accelerations,
        };
        let trajectory = Arc::new(assemble(&self.parameters, history)?);
        let s = stats.unwrap_or_default();
        self.stats = Some(RunStats {
            evaluations: model.evaluations.get(),
            accepted_steps: s.accepted,
            rejected_steps: s.rejected,
            events: log.len(),
        });
        self.log = log;
        self.result = Some(Arc::clone(&trajectory));
        Ok(trajectory)
    }

    fn name_state(&self, e: Error) -> Error {
        match e {
            Error::IntegrationFailed {
                method,
                time,
                state,
                reason,
                hint,
            } => {
                let values: Vec<f64> = state.split(", ").filter_map(|v| v.parse().ok()).collect();
                Error::IntegrationFailed {
                    method,
                    time,
                    state: self.describe(&values),
                    reason,
                    hint,
                }
            }
            other => other,
        }
    }

    fn fatal_error(&self, fatal: Fatal) -> Error {
        match fatal {
            Fatal::NonFinite {
                time,
                state,
                index,
                value,
            } => Error::NonFiniteDerivative {
                of: self.state_names()[index].clone(),
                value,
                time,
                state: self.describe(&state),
            },
            Fatal::Singular { time, state, ratio } => Error::SingularMassAt {
                ratio,
                time,
                state: self.describe(&state),
            },
            Fatal::BadFriction {
                time,
                state,
                kinetic,
                ..
            } => Error::BadFrictionLevel {
                value: kinetic,
                time,
                state: self.describe(&state),
            },
        }
    }
}

struct Problem<'m, 'a>(&'m Model<'a>);

impl OdeProblem for Problem<'_, '_> {
    fn dim(&self) -> usize {
        2 * self.0.n
    }
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.0.eval(t, y, dy);
    }
}

/// A system whose equations of motion are nonlinear, integrated numerically.
///
/// Implemented by [`SingleDoFNonLinearSystem`](super::SingleDoFNonLinearSystem) and
/// [`MultiDoFNonLinearSystem`](super::MultiDoFNonLinearSystem); the prelude brings it
/// in scope.
pub trait NonlinearSystem: System {
    /// The shared state (equations, friction, events, solver).
    fn core(&self) -> &NonlinearCore;

    /// The shared state, for changing it.
    fn core_mut(&mut self) -> &mut NonlinearCore;

    /// Sets the equations as explicit state derivatives: `f` returns the derivative of
    /// every state, in state order (coordinates, then speeds), from the named
    /// `arguments` (constants, coordinates, speeds, measurements, `time`).
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// sys.set_constant("g", 9.81)?;
    /// sys.set_constant("l", 1.0)?;
    /// sys.set_coordinate("theta", 0.5)?;
    /// sys.set_speed("omega", 0.0)?;
    /// sys.set_equations(["g", "l", "theta", "omega"], |[g, l, theta, omega]| {
    ///     [omega, -g / l * theta.sin()]
    /// })?;
    /// let t = sys.free_response(2.0)?;
    /// assert_eq!(t.column_names(), ["theta", "theta_acc", "omega"]);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn set_equations<const N: usize, const S: usize, F>(
        &mut self,
        arguments: [&str; N],
        f: F,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> [f64; S] + Send + Sync + 'static,
    {
        let form = Form::Explicit {
            f: explicit_from_fn(f),
            dual: None,
            outputs: S,
        };
        self.core_mut().attach(&arguments, form)
    }

    /// Sets explicit equations written generically ([`Equations`]), so that
    /// [`linearize`](NonlinearSystem::linearize) differentiates them exactly.
    fn set_differentiable_equations<const N: usize, const S: usize, E>(
        &mut self,
        arguments: [&str; N],
        equations: E,
    ) -> Result<()>
    where
        Self: Sized,
        E: Equations<N, S>,
    {
        let (f, dual) = explicit_generic(equations);
        let form = Form::Explicit {
            f,
            dual: Some(dual),
            outputs: S,
        };
        self.core_mut().attach(&arguments, form)
    }

    /// Sets the equations in mass matrix form `M(q, t) v' = f(q, v, t)` (with `q' = v`):
    /// `f` returns `(M, f)` for the `D` coordinates. M is solved for every evaluation,
    /// so it may depend on the coordinates.
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// sys.set_constant("m", 2.0)?;
    /// sys.set_constant("k", 8.0)?;
    /// sys.set_coordinate("x", 1.0)?;
    /// sys.set_speed("v", 0.0)?;
    /// sys.set_mass_matrix_equations(["m", "k", "x"], |[m, k, x]| ([[m]], [-k * x]))?;
    /// let t = sys.free_response(Sampling::until(1.0).at_rate(1.0))?;
    /// assert!((t.column("x")?[1] - 2.0_f64.cos()).abs() < 1e-9); // wn = 2 rad/s
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn set_mass_matrix_equations<const N: usize, const D: usize, F>(
        &mut self,
        arguments: [&str; N],
        f: F,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> ([[f64; D]; D], [f64; D]) + Send + Sync + 'static,
    {
        let form = Form::MassMatrix {
            f: mass_from_fn(f),
            dual: None,
            dof: D,
        };
        self.core_mut().attach(&arguments, form)
    }

    /// Sets mass matrix equations written generically ([`MassMatrixEquations`]), so
    /// that [`linearize`](NonlinearSystem::linearize) differentiates them exactly.
    fn set_differentiable_mass_matrix_equations<const N: usize, const D: usize, E>(
        &mut self,
        arguments: [&str; N],
        equations: E,
    ) -> Result<()>
    where
        Self: Sized,
        E: MassMatrixEquations<N, D>,
    {
        let (f, dual) = mass_generic(equations);
        let form = Form::MassMatrix {
            f,
            dual: Some(dual),
            dof: D,
        };
        self.core_mut().attach(&arguments, form)
    }

    /// Adds Coulomb friction on `speed` with one level (static = kinetic), computed by
    /// `level` from the named `arguments`: a force of that size opposing the speed while
    /// it slips, and whatever force holds it at rest while the other forces stay within
    /// the level. In mass matrix form the level is a generalized force; in explicit form
    /// it is the deceleration it causes (force over inertia).
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// for (name, value) in [("m", 1.0), ("k", 100.0), ("F", 3.0)] {
    ///     sys.set_constant(name, value)?;
    /// }
    /// sys.set_coordinate("x", 0.1)?;
    /// sys.set_speed("v", 0.0)?;
    /// sys.set_mass_matrix_equations(["m", "k", "x"], |[m, k, x]| ([[m]], [-k * x]))?;
    /// sys.add_coulomb_friction("v", ["F"], |[f]| f)?;
    /// let t = sys.free_response(2.0)?;
    /// // 0.1 -> -0.04 -> -0.02, and there |k x| = 2 N no longer beats the 3 N friction.
    /// assert!((t.column("x")?[200] + 0.02).abs() < 1e-9);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn add_coulomb_friction<const N: usize, F>(
        &mut self,
        speed: &str,
        arguments: [&str; N],
        level: F,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        self.add_stick_slip_friction(speed, arguments, move |a| {
            let l = level(a);
            (l, l)
        })
    }

    /// Adds Coulomb friction on `speed` with separate `(kinetic, static)` levels: it
    /// sticks while the other forces stay within the static level and slips against the
    /// kinetic level otherwise.
    fn add_stick_slip_friction<const N: usize, F>(
        &mut self,
        speed: &str,
        arguments: [&str; N],
        levels: F,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> (f64, f64) + Send + Sync + 'static,
    {
        let core = self.core_mut();
        let label = format!("friction on '{speed}'");
        core.speed_index(speed, &label)?;
        if core.frictions.iter().any(|f| f.speed == speed) {
            return Err(Error::NameTaken {
                name: speed.to_string(),
                existing: "speed with friction",
            });
        }
        let slots = core
            .parameters
            .resolve(&format!("the {label}"), &arguments)?;
        core.parameters.bind(&label, slots);
        core.frictions.push(FrictionDef {
            speed: speed.to_string(),
            label,
            levels: Arc::new(move |args: &[f64]| {
                let mut a = [0.0; N];
                a.copy_from_slice(args);
                levels(a)
            }),
        });
        Ok(())
    }

    /// Adds event `name`: when `g` of the named `arguments` crosses zero in `direction`,
    /// the run locates the time to machine precision and applies `action`.
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut ball = SingleDoFNonLinearSystem::new();
    /// ball.set_constant("g", 9.81)?;
    /// ball.set_coordinate("y", 1.0)?;
    /// ball.set_speed("v", 0.0)?;
    /// ball.set_equations(["v", "g"], |[v, g]| [v, -g])?;
    /// ball.add_event("bounce", ["y"], |[y]| y, Crossing::Falling, EventAction::reflect("v", 0.8))?;
    /// ball.free_response(1.0)?;
    /// let first = &ball.events()[0];
    /// assert!((first.time - (2.0 / 9.81_f64).sqrt()).abs() < 1e-12);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn add_event<const N: usize, F>(
        &mut self,
        name: &str,
        arguments: [&str; N],
        g: F,
        direction: Crossing,
        action: EventAction,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        let core = self.core_mut();
        resonance_sym::names::check_name(name, "event")?;
        if core.events.iter().any(|e| e.name == name) {
            return Err(Error::NameTaken {
                name: name.to_string(),
                existing: "event",
            });
        }
        let label = format!("event '{name}'");
        let slots = core
            .parameters
            .resolve(&format!("the {label}"), &arguments)?;
        match &action.0 {
            ActionKind::Reflect { restitution, .. } if !(0.0..=1.0).contains(restitution) => {
                return Err(Error::BadRestitution {
                    value: *restitution,
                });
            }
            ActionKind::Switch { constant, value } => {
                finite(
                    || format!("the value event '{name}' gives '{constant}'"),
                    *value,
                )?;
            }
            _ => {}
        }
        let def = EventDef {
            name: name.to_string(),
            label: label.clone(),
            g: Arc::new(move |args: &[f64]| {
                let mut a = [0.0; N];
                a.copy_from_slice(args);
                g(a)
            }),
            direction,
            action: action.0,
        };
        core.resolve_action(&def)?;
        core.parameters.bind(&label, slots);
        core.events.push(def);
        Ok(())
    }

    /// Sets the method, tolerances and step limits (see [`Solver`] for the defaults).
    fn set_solver(&mut self, solver: Solver) -> Result<()> {
        solver.check()?;
        self.core_mut().solver = solver;
        Ok(())
    }

    /// The current solver settings.
    fn solver(&self) -> Solver {
        self.core().solver
    }

    /// Integrates the equations from the current coordinates and speeds, which hold at
    /// the initial time, sampling exactly at the grid times. Columns:
    /// `x1, x1_acc, ..., v1, ..., measurements`. The system's values are left as they
    /// were; the trajectory is also kept as [`System::result`].
    fn free_response(&mut self, sampling: impl Into<Sampling>) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        self.core_mut().run(sampling.into())
    }

    /// The period of the free motion from the current state: the time between the first
    /// and third zero crossings of the first speed (turning points come twice a period),
    /// located to machine precision on the dense output. `longest` bounds the search in
    /// seconds. The latest trajectory and events are left as they were.
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// sys.set_constant("g", 9.81)?;
    /// sys.set_coordinate("theta", 0.01)?;
    /// sys.set_speed("omega", 0.0)?;
    /// sys.set_equations(["g", "theta", "omega"], |[g, theta, omega]| [omega, -g * theta.sin()])?;
    /// // Small swings: nearly 2 pi / sqrt(g), longer by theta0^2 / 16.
    /// let small = 2.0 * PI / 9.81_f64.sqrt() * (1.0 + 0.01_f64.powi(2) / 16.0);
    /// assert!((sys.period(10.0)? - small).abs() < 1e-8);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn period(&self, longest: f64) -> Result<f64> {
        let mut core = self.core().clone();
        let speed = core
            .parameters
            .names(Group::Speed)
            .next()
            .map(str::to_string)
            .ok_or(Error::NoCoordinates)?;
        let label = "the period's speed crossing".to_string();
        let slots = core.parameters.resolve(&label, &[speed.as_str()])?;
        core.parameters.bind(&label, slots);
        core.events.push(EventDef {
            name: "turning point".to_string(),
            label,
            g: Arc::new(|args: &[f64]| args[0]),
            direction: Crossing::Either,
            action: ActionKind::Record,
        });
        core.run(Sampling::until(longest).at_rate(1.0 / longest.abs().max(1e-300)))?;
        let turns: Vec<f64> = core
            .log
            .iter()
            .filter(|e| e.name == "turning point")
            .map(|e| e.time)
            .collect();
        match turns.as_slice() {
            [first, _, third, ..] => Ok(third - first),
            _ => Err(Error::Undefined {
                what: "the period",
                why: format!(
                    "the speed '{speed}' did not pass through zero three times within {longest} s, so the motion does not oscillate there (friction may have stopped it); search longer, or check the initial state"
                ),
            }),
        }
    }

    /// The events and friction switches of the latest run, in time order.
    fn events(&self) -> &[EventRecord] {
        &self.core().log
    }

    /// The counts of the latest run.
    fn run_stats(&self) -> Option<RunStats> {
        self.core().stats
    }

    /// The state derivatives at the current state and `time` (friction left out).
    fn derivatives(&self, time: f64) -> Result<Vec<f64>> {
        let core = self.core();
        let form = core.form()?;
        core.check_count(form)?;
        let (q, u) = core.parameters.state_values();
        let y: Vec<f64> = q.into_iter().chain(u).collect();
        let model = Model::new(core.parameters.clone(), form, core.slots(), Vec::new());
        let mut dy = vec![0.0; y.len()];
        model.eval(time, &y, &mut dy);
        if let Some(fatal) = model.fatal.borrow().clone() {
            return Err(core.fatal_error(fatal));
        }
        Ok(dy)
    }

    /// Finds an equilibrium (zero speeds, zero accelerations at `time = 0`) by Newton's
    /// method from the current coordinates; returns its coordinates.
    fn equilibrium(&self) -> Result<Vec<f64>> {
        linearize::equilibrium(self.core())
    }

    /// Linearizes about the equilibrium at `coordinates` (zero speeds, `time = 0`) into
    /// `M x'' + C x' + K x = 0`, exactly (dual numbers) when the equations were set with
    /// a `set_differentiable_*` method, else by checked finite differences. Friction
    /// elements are left out (Coulomb friction has no linearization).
    fn linearize(&self, coordinates: &[f64]) -> Result<Linearization> {
        linearize::linearize(self.core(), coordinates)
    }
}
