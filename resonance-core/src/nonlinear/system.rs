//! The behaviour every nonlinear system shares: equations, friction, events, solver
//! settings and the free response.

use std::sync::Arc;

use super::equations::{
    explicit_from_fn, explicit_generic, mass_from_fn, mass_generic, Equations, Fatal, Form,
    FrictionRun, LevelsFn, MassMatrixEquations, Rhs, EQUATIONS,
};
use super::events::{
    ActionKind, Crossing, Driver, EventAction, EventFn, EventRecord, EventRun, ResolvedAction,
};
use super::linearize::{self, Linearization};
use super::ode::{integrate, OdeProblem, Solver};
use crate::error::{finite, Error, Result};
use crate::model::{Attached, ByName, Model, Role};
use crate::parameters::{Group, Slot};
use crate::response::{assemble, column_count, StateHistory};
use crate::sampling::Sampling;
use crate::system::System;
use crate::trajectory::Trajectory;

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

impl Model {
    /// The attached equations with their slots.
    pub(crate) fn equations(&self) -> Result<(&Form, &[Slot])> {
        match self.find(|r| matches!(r, Role::Equations(_))) {
            Some(Attached {
                role: Role::Equations(form),
                slots,
                ..
            }) => Ok((form, slots)),
            _ => Err(Error::MissingEquations),
        }
    }

    fn state_count(&self) -> usize {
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
        let expected = self.state_count();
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

    fn attach_equations(&mut self, arguments: &[String], form: Form) -> Result<()> {
        let slots = self.resolve(&format!("the {EQUATIONS}"), arguments)?;
        self.check_count(&form)?;
        let equations = |r: &Role| matches!(r, Role::Equations(_));
        self.attach(Attached::new(Role::Equations(form), slots), equations);
        Ok(())
    }

    /// Attaches mass-matrix equations of any size (for systems derived symbolically,
    /// whose argument count is known only at run time).
    pub(crate) fn attach_mass_matrix(
        &mut self,
        arguments: &[String],
        dof: usize,
        f: super::equations::MassFn<f64>,
        dual: Option<super::equations::MassFn<num_dual::Dual64>>,
    ) -> Result<()> {
        self.attach_equations(arguments, Form::MassMatrix { f, dual, dof })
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
        Error::unknown_name(name, context, self.parameters.names(group))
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
                let available = p.names(Group::Coordinate).chain(p.names(Group::Speed));
                Err(Error::unknown_name(name, context, available))
            }
        }
    }

    /// Resolves the names an event's action acts on (`targets`) and reads (`extra`).
    fn action_slots(&self, name: &str, action: &ActionKind) -> Result<(Vec<Slot>, Vec<Slot>)> {
        let context = format!("the event '{name}'");
        Ok(match action {
            ActionKind::Record | ActionKind::Stop => (Vec::new(), Vec::new()),
            ActionKind::Reflect { speed, .. } => (
                vec![Slot::Speed(self.speed_index(speed, &context)?)],
                Vec::new(),
            ),
            ActionKind::Switch { constant, .. } => match self.parameters.find(constant) {
                Some((Group::Constant, i)) => (vec![Slot::Constant(i)], Vec::new()),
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
                targets, arguments, ..
            } => {
                let n = self.parameters.count(Group::Coordinate);
                let targets = targets
                    .iter()
                    .map(|t| {
                        let i = self.state_index(t, &context)?;
                        Ok(if i < n {
                            Slot::Coordinate(i)
                        } else {
                            Slot::Speed(i - n)
                        })
                    })
                    .collect::<Result<Vec<_>>>()?;
                (targets, self.resolve(&context, arguments)?)
            }
        })
    }

    /// Integrates the equations on `sampling`; the trajectory, event log and counts are
    /// kept as the latest result.
    pub(crate) fn run(&mut self, sampling: Sampling) -> Result<Arc<Trajectory>> {
        let (form, slots) = self.equations()?;
        let (form, slots) = (form.clone(), slots.to_vec());
        let p = &self.parameters;
        let n = p.count(Group::Coordinate);
        if n == 0 {
            return Err(Error::NoCoordinates);
        }
        self.check_count(&form)?;
        self.solver.check()?;
        sampling.check_size(column_count(p))?;
        let times = sampling.times()?;
        // An element whose levels are constant zeros (a frictionless clock) is left out,
        // so that its speed's zero crossings do not restart the integration.
        let zero_levels = |slots: &[Slot], levels: &LevelsFn| {
            if slots.iter().any(|&s| p.varies(s)) {
                return false;
            }
            let args = crate::linear::constant_arguments(p, slots);
            let (fk, fs) = levels(&args);
            fk == 0.0 && (fs == 0.0 || fs.is_nan())
        };
        let mut frictions = Vec::new();
        let mut friction_names = Vec::new();
        let mut events = Vec::new();
        for f in &self.functions {
            match (&f.role, f.targets.first()) {
                (Role::Friction(levels), Some(&Slot::Speed(speed))) => {
                    if zero_levels(&f.slots, levels) {
                        continue;
                    }
                    frictions.push(FrictionRun {
                        speed,
                        slots: f.slots.clone(),
                        levels: Arc::clone(levels),
                    });
                    let name = p.names(Group::Speed).nth(speed).unwrap_or_default();
                    friction_names.push(name.to_string());
                }
                (
                    Role::Event {
                        name,
                        g,
                        direction,
                        action,
                    },
                    _,
                ) => events.push(EventRun {
                    name: name.clone(),
                    slots: f.slots.clone(),
                    g: Arc::clone(g),
                    direction: *direction,
                    action: resolved_action(action, &f.targets, &f.extra, n),
                }),
                _ => {}
            }
        }
        let model = Rhs::new(p.clone(), &form, slots, frictions);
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
        let trajectory = assemble(&self.parameters, history)?;
        let s = stats.unwrap_or_default();
        self.stats = Some(RunStats {
            evaluations: model.evaluations.get(),
            accepted_steps: s.accepted,
            rejected_steps: s.rejected,
            events: log.len(),
        });
        self.log = log;
        Ok(self.keep(trajectory))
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

impl Model {
    /// Attaches Coulomb friction levels on `speed` (one element per speed).
    pub(crate) fn attach_friction(
        &mut self,
        speed: &str,
        names: &[String],
        levels: LevelsFn,
    ) -> Result<()> {
        let context = format!("friction on '{speed}'");
        let i = self.speed_index(speed, &context)?;
        let taken = self
            .functions
            .iter()
            .any(|f| matches!(f.role, Role::Friction(_)) && f.targets == [Slot::Speed(i)]);
        if taken {
            return Err(Error::NameTaken {
                name: speed.to_string(),
                existing: "speed with friction",
            });
        }
        let slots = self.resolve(&format!("the {context}"), names)?;
        let mut attached = Attached::new(Role::Friction(levels), slots);
        attached.targets = vec![Slot::Speed(i)];
        self.attach(attached, |_| false);
        Ok(())
    }

    /// Attaches the event `name`.
    pub(crate) fn attach_event(
        &mut self,
        name: &str,
        names: &[String],
        g: EventFn,
        direction: Crossing,
        action: EventAction,
    ) -> Result<()> {
        resonance_sym::names::check_name(name, "event")?;
        let taken = self
            .functions
            .iter()
            .any(|f| matches!(&f.role, Role::Event { name: n, .. } if n == name));
        if taken {
            return Err(Error::NameTaken {
                name: name.to_string(),
                existing: "event",
            });
        }
        let slots = self.resolve(&format!("the event '{name}'"), names)?;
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
        let (targets, extra) = self.action_slots(name, &action.0)?;
        let role = Role::Event {
            name: name.to_string(),
            g,
            direction,
            action: action.0,
        };
        self.attach(
            Attached {
                role,
                slots,
                extra,
                targets,
            },
            |_| false,
        );
        Ok(())
    }
}

/// An event's action with its names resolved to state positions and slots.
fn resolved_action(
    action: &ActionKind,
    targets: &[Slot],
    extra: &[Slot],
    n: usize,
) -> ResolvedAction {
    let state = |s: &Slot| match *s {
        Slot::Coordinate(i) => i,
        Slot::Speed(i) => n + i,
        _ => 0,
    };
    match action {
        ActionKind::Record => ResolvedAction::Record,
        ActionKind::Stop => ResolvedAction::Stop,
        ActionKind::Reflect { restitution, .. } => ResolvedAction::Reflect {
            state: targets.first().map_or(n, state),
            restitution: *restitution,
        },
        ActionKind::Switch { value, .. } => ResolvedAction::Switch {
            constant: match targets.first() {
                Some(Slot::Constant(i)) => *i,
                _ => 0,
            },
            value: *value,
        },
        ActionKind::Jump { f, .. } => ResolvedAction::Jump {
            targets: targets.iter().map(state).collect(),
            slots: extra.to_vec(),
            f: Arc::clone(f),
        },
    }
}

struct Problem<'m, 'a>(&'m Rhs<'a>);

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
/// Implemented by [`SingleDoFNonLinearSystem`](super::SingleDoFNonLinearSystem),
/// [`MultiDoFNonLinearSystem`](super::MultiDoFNonLinearSystem) and any type holding a
/// nonlinear [`Model`]; the prelude brings it in scope. The free response is
/// [`System::free_response`].
pub trait NonLinearSystem: System {
    /// Sets the equations as explicit state derivatives: `f` returns the derivative of
    /// every state, in state order (coordinates, then speeds), from the named
    /// `arguments` (constants, coordinates, speeds, measurements, `time`).
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// sys.add_constant("g", 9.81)?;
    /// sys.add_constant("l", 1.0)?;
    /// sys.add_coordinate_with_speed("theta", 0.5, "omega", 0.0)?;
    /// sys.set_equations(by_name(["g", "l", "theta", "omega"], |[g, l, theta, omega]| {
    ///     [omega, -g / l * theta.sin()]
    /// }))?;
    /// let t = sys.free_response(2.0)?;
    /// assert_eq!(t.column_names(), ["theta", "theta_acc", "omega"]);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn set_equations<const N: usize, const S: usize, F>(&mut self, f: ByName<N, F>) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> [f64; S] + Send + Sync + 'static,
    {
        let (arguments, f) = f.into_parts();
        let form = Form::Explicit {
            f: explicit_from_fn(f),
            dual: None,
            outputs: S,
        };
        self.model_mut().attach_equations(&arguments, form)
    }

    /// Sets explicit equations written generically ([`Equations`]), so that
    /// [`linearize`](NonLinearSystem::linearize) differentiates them exactly.
    fn set_differentiable_equations<const N: usize, const S: usize, E>(
        &mut self,
        equations: ByName<N, E>,
    ) -> Result<()>
    where
        Self: Sized,
        E: Equations<N, S>,
    {
        let (arguments, equations) = equations.into_parts();
        let (f, dual) = explicit_generic(equations);
        let form = Form::Explicit {
            f,
            dual: Some(dual),
            outputs: S,
        };
        self.model_mut().attach_equations(&arguments, form)
    }

    /// Sets the equations in mass matrix form `M(q, t) v' = f(q, v, t)` (with `q' = v`):
    /// `f` returns `(M, f)` for the `D` coordinates. M is solved for every evaluation,
    /// so it may depend on the coordinates.
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// sys.add_constant("m", 2.0)?;
    /// sys.add_constant("k", 8.0)?;
    /// sys.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
    /// sys.set_mass_matrix_equations(by_name(["m", "k", "x"], |[m, k, x]| ([[m]], [-k * x])))?;
    /// let t = sys.free_response(Sampling::until(1.0).at_rate(1.0))?;
    /// assert!((t.column("x")?[1] - 2.0_f64.cos()).abs() < 1e-9); // wn = 2 rad/s
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn set_mass_matrix_equations<const N: usize, const D: usize, F>(
        &mut self,
        f: ByName<N, F>,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> ([[f64; D]; D], [f64; D]) + Send + Sync + 'static,
    {
        let (arguments, f) = f.into_parts();
        let form = Form::MassMatrix {
            f: mass_from_fn(f),
            dual: None,
            dof: D,
        };
        self.model_mut().attach_equations(&arguments, form)
    }

    /// Sets mass matrix equations written generically ([`MassMatrixEquations`]), so
    /// that [`linearize`](NonLinearSystem::linearize) differentiates them exactly.
    fn set_differentiable_mass_matrix_equations<const N: usize, const D: usize, E>(
        &mut self,
        equations: ByName<N, E>,
    ) -> Result<()>
    where
        Self: Sized,
        E: MassMatrixEquations<N, D>,
    {
        let (arguments, equations) = equations.into_parts();
        let (f, dual) = mass_generic(equations);
        let form = Form::MassMatrix {
            f,
            dual: Some(dual),
            dof: D,
        };
        self.model_mut().attach_equations(&arguments, form)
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
    ///     sys.add_constant(name, value)?;
    /// }
    /// sys.add_coordinate_with_speed("x", 0.1, "v", 0.0)?;
    /// sys.set_mass_matrix_equations(by_name(["m", "k", "x"], |[m, k, x]| ([[m]], [-k * x])))?;
    /// sys.add_coulomb_friction("v", by_name(["F"], |[f]| f))?;
    /// let t = sys.free_response(2.0)?;
    /// // 0.1 -> -0.04 -> -0.02, and there |k x| = 2 N no longer beats the 3 N friction.
    /// assert!((t.column("x")?[200] + 0.02).abs() < 1e-9);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn add_coulomb_friction<const N: usize, F>(
        &mut self,
        speed: &str,
        level: ByName<N, F>,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        let (names, level) = level.into_parts();
        let levels: LevelsFn = Arc::new(move |args: &[f64]| {
            let l = level(std::array::from_fn(|i| args[i]));
            (l, l)
        });
        self.model_mut().attach_friction(speed, &names, levels)
    }

    /// Adds Coulomb friction on `speed` with separate `(kinetic, static)` levels: it
    /// sticks while the other forces stay within the static level and slips against the
    /// kinetic level otherwise.
    fn add_stick_slip_friction<const N: usize, F>(
        &mut self,
        speed: &str,
        levels: ByName<N, F>,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> (f64, f64) + Send + Sync + 'static,
    {
        let (names, levels) = levels.into_parts();
        let levels: LevelsFn =
            Arc::new(move |args: &[f64]| levels(std::array::from_fn(|i| args[i])));
        self.model_mut().attach_friction(speed, &names, levels)
    }

    /// Adds event `name`: when `g` of the named `arguments` crosses zero in `direction`,
    /// the run locates the time to machine precision and applies `action`.
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut ball = SingleDoFNonLinearSystem::new();
    /// ball.add_constant("g", 9.81)?;
    /// ball.add_coordinate_with_speed("y", 1.0, "v", 0.0)?;
    /// ball.set_equations(by_name(["v", "g"], |[v, g]| [v, -g]))?;
    /// let floor = by_name(["y"], |[y]| y);
    /// ball.add_event("bounce", floor, Crossing::Falling, EventAction::reflect("v", 0.8))?;
    /// ball.free_response(1.0)?;
    /// let first = &ball.events()[0];
    /// assert!((first.time - (2.0 / 9.81_f64).sqrt()).abs() < 1e-12);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn add_event<const N: usize, F>(
        &mut self,
        name: &str,
        g: ByName<N, F>,
        direction: Crossing,
        action: EventAction,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        let (names, g) = g.into_parts();
        let g: EventFn = Arc::new(move |args: &[f64]| g(std::array::from_fn(|i| args[i])));
        self.model_mut()
            .attach_event(name, &names, g, direction, action)
    }

    /// Sets the method, tolerances and step limits (see [`Solver`] for the defaults).
    fn set_solver(&mut self, solver: Solver) -> Result<()> {
        solver.check()?;
        self.model_mut().solver = solver;
        Ok(())
    }

    /// The current solver settings.
    fn solver(&self) -> Solver {
        self.model().solver
    }

    /// The period of the free motion from the current state: the time between the first
    /// and third zero crossings of the first speed (turning points come twice a period),
    /// located to machine precision on the dense output. `longest` bounds the search in
    /// seconds. The latest trajectory and events are left as they were.
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// sys.add_constant("g", 9.81)?;
    /// sys.add_coordinate_with_speed("theta", 0.01, "omega", 0.0)?;
    /// sys.set_equations(by_name(["g", "theta", "omega"], |[g, theta, omega]| {
    ///     [omega, -g * theta.sin()]
    /// }))?;
    /// // Small swings: nearly 2 pi / sqrt(g), longer by theta0^2 / 16.
    /// let small = 2.0 * PI / 9.81_f64.sqrt() * (1.0 + 0.01_f64.powi(2) / 16.0);
    /// assert!((sys.period(10.0)? - small).abs() < 1e-8);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn period(&self, longest: f64) -> Result<f64> {
        if !(longest.is_finite() && longest > 0.0) {
            return Err(Error::BadDuration {
                argument: "longest",
                value: longest,
                meaning: "how long to search for three turning points",
            });
        }
        let mut model = self.model().clone();
        let speed = model
            .parameters
            .names(Group::Speed)
            .next()
            .map(str::to_string)
            .ok_or(Error::NoCoordinates)?;
        let slots = model.resolve("the period's speed crossing", std::slice::from_ref(&speed))?;
        let turning = Role::Event {
            name: "turning point".to_string(),
            g: Arc::new(|args: &[f64]| args[0]),
            direction: Crossing::Either,
            action: ActionKind::Record,
        };
        model.attach(Attached::new(turning, slots), |_| false);
        model.run(Sampling::until(longest).at_rate(1.0 / longest.abs().max(1e-300)))?;
        let turns: Vec<f64> = model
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
        &self.model().log
    }

    /// The counts of the latest run.
    fn run_stats(&self) -> Option<RunStats> {
        self.model().stats
    }

    /// The state derivatives at the current state and `time` (friction left out).
    fn derivatives(&self, time: f64) -> Result<Vec<f64>> {
        let model = self.model();
        let (form, slots) = model.equations()?;
        model.check_count(form)?;
        let (q, u) = model.parameters.state_values();
        let y: Vec<f64> = q.into_iter().chain(u).collect();
        let rhs = Rhs::new(model.parameters.clone(), form, slots.to_vec(), Vec::new());
        let mut dy = vec![0.0; y.len()];
        rhs.eval(time, &y, &mut dy);
        if let Some(fatal) = rhs.fatal.borrow().clone() {
            return Err(model.fatal_error(fatal));
        }
        Ok(dy)
    }

    /// Finds an equilibrium (zero speeds, zero accelerations at `time = 0`) by Newton's
    /// method from the current coordinates; returns its coordinates.
    fn equilibrium(&self) -> Result<Vec<f64>> {
        linearize::equilibrium(self.model())
    }

    /// Linearizes about the equilibrium at `coordinates` (zero speeds, `time = 0`) into
    /// `M x'' + C x' + K x = 0`, exactly (dual numbers) when the equations were set with
    /// a `set_differentiable_*` method, else by checked finite differences. Friction
    /// elements are left out (Coulomb friction has no linearization).
    fn linearize(&self, coordinates: &[f64]) -> Result<Linearization> {
        linearize::linearize(self.model(), coordinates)
    }
}
