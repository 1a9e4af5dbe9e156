//! The run: integrating the attached equations with their friction and events on a
//! sampling grid, keeping the trajectory, the event log and the counts.

use std::sync::Arc;

use super::equations::{Fatal, Form, FrictionRun, LevelsFn, Rhs};
use super::events::{ActionKind, Driver, EventRun, ResolvedAction};
use super::ode::{integrate, Method, OdeProblem};
use crate::error::{Error, Result};
use crate::model::{Model, Role};
use crate::parameters::{Group, Slot};
use crate::response::{assemble, column_count, StateHistory};
use crate::sampling::Sampling;
use crate::trajectory::Trajectory;

/// A state this large has grown without bound: no vibration problem reaches it, while a
/// fixed step too long for the system's fastest rate multiplies the state every step.
const BLOWN_UP: f64 = 1e100;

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
    /// Refuses explicit equations whose first n derivatives are not the speeds (the
    /// derivatives returned out of state order), checked at the initial state and at a
    /// state with every value moved by 1e-3 (1 + |value|), to a relative 1e-12; a state
    /// where the equations are not finite is left to the run to report.
    fn check_speeds_first(&self, form: &Form, slots: &[Slot], t0: f64) -> Result<()> {
        if !matches!(form, Form::Explicit { .. }) {
            return Ok(());
        }
        let p = &self.parameters;
        let n = p.count(Group::Coordinate);
        let rhs = Rhs::new(p, form, slots.to_vec(), Vec::new());
        let (q, u) = p.state_values();
        let start: Vec<f64> = q.into_iter().chain(u).collect();
        let moved: Vec<f64> = start.iter().map(|v| v + 1e-3 * (1.0 + v.abs())).collect();
        let mut dy = vec![0.0; 2 * n];
        for y in [start, moved] {
            if !rhs.eval(t0, &y, &mut dy) {
                return Ok(());
            }
            for i in 0..n {
                let (got, speed) = (dy[i], y[n + i]);
                if (got - speed).abs() > 1e-12 * got.abs().max(speed.abs()) {
                    let names = self.state_names();
                    return Err(Error::DerivativeNotSpeed {
                        coordinate: names[i].clone(),
                        speed: names[n + i].clone(),
                        got,
                        expected: speed,
                        state: self.describe(&y),
                    });
                }
            }
        }
        Ok(())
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
        self.check_speeds_first(&form, &slots, times[0])?;
        // An element whose levels are constant zeros (a frictionless clock) is left out,
        // so that its speed's zero crossings do not restart the integration.
        let zero_levels = |slots: &[Slot], levels: &LevelsFn| {
            if slots.iter().any(|&s| p.varies(s)) {
                return false;
            }
            let args = p.constant_arguments(slots);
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
        let model = Rhs::new(p, &form, slots, frictions);
        let mut driver = Driver::new(&model, events, &times, friction_names);
        let (q0, u0) = p.state_values();
        let mut y0: Vec<f64> = q0.into_iter().chain(u0).collect();
        let t0 = times[0];
        driver.start(t0, &mut y0);
        let interval = if times.len() > 1 {
            times[1] - times[0]
        } else {
            1.0
        };
        if let Some(k) = driver.leaving_zero_at_start(t0, &y0, 1e-6 * interval) {
            let name = driver.events[k].name.clone();
            return Err(Error::EventAtStart {
                name,
                time: t0,
                state: self.describe(&y0),
            });
        }
        let problem = Problem(&model);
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
            let rk4_step = (self.solver.method == Method::Rk4)
                .then(|| interval / self.solver.rk4_substeps as f64);
            return Err(self.fatal_error(fatal, rk4_step));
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
        let mut times = times;
        times.truncate(kept);
        let history = StateHistory {
            times,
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

    /// The error a fatal evaluation stands for, with the states named; `rk4_step` is the
    /// step of a fixed-step RK4 run, whose overflow from a huge state is blamed on it.
    pub(super) fn fatal_error(&self, fatal: Fatal, rk4_step: Option<f64>) -> Error {
        match fatal {
            Fatal::NonFinite {
                time,
                state,
                index,
                value,
            } => match rk4_step {
                Some(step) if state.iter().any(|v| v.is_nan() || v.abs() >= BLOWN_UP) => {
                    Error::Rk4Unstable {
                        of: self.state_names()[index].clone(),
                        value,
                        time,
                        state: self.describe(&state),
                        step,
                    }
                }
                _ => Error::NonFiniteDerivative {
                    of: self.state_names()[index].clone(),
                    value,
                    time,
                    state: self.describe(&state),
                },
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
