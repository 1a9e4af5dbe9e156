//! Declared switching: events `g(t, state) = 0` with an action, and Coulomb friction that
//! sticks. The integrator never sees a discontinuity: each smooth piece is integrated on
//! its own, and the switch times are located on the dense output to machine precision.

use std::sync::Arc;

use super::equations::{Mode, Rhs};
use super::ode::{Control, StepObserver};
use crate::binding::ByName;
use crate::parameters::{Frame, Group, Slot};

/// Which zero crossings of an event function count.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Crossing {
    /// From negative to zero or positive.
    Rising,
    /// From positive to zero or negative (a height reaching the ground).
    Falling,
    /// Either way.
    #[default]
    Either,
}

impl Crossing {
    fn crossed(self, before: f64, after: f64) -> bool {
        let rising = before < 0.0 && after >= 0.0;
        let falling = before > 0.0 && after <= 0.0;
        match self {
            Crossing::Rising => rising,
            Crossing::Falling => falling,
            Crossing::Either => rising || falling,
        }
    }
}

/// An event function of resolved arguments.
pub(crate) type EventFn = Arc<dyn Fn(&[f64]) -> f64 + Send + Sync>;

type JumpFn = Arc<dyn Fn(&[f64], &mut [f64]) + Send + Sync>;

#[derive(Clone)]
pub(crate) enum ActionKind {
    Record,
    Stop,
    Reflect {
        speed: String,
        restitution: f64,
    },
    Switch {
        constant: String,
        value: f64,
    },
    Jump {
        targets: Vec<String>,
        arguments: Vec<String>,
        f: JumpFn,
    },
}

/// What happens when an event occurs. Every event is logged (see
/// `NonLinearSystem::events`), whatever its action.
#[derive(Clone)]
pub struct EventAction(pub(crate) ActionKind);

impl EventAction {
    /// Only log the time and state (to measure a period, say).
    pub fn record() -> Self {
        Self(ActionKind::Record)
    }

    /// End the simulation: the trajectory ends at the last sample before the event.
    pub fn stop() -> Self {
        Self(ActionKind::Stop)
    }

    /// An impact: `speed` becomes `-restitution * speed` (0 <= restitution <= 1).
    pub fn reflect(speed: &str, restitution: f64) -> Self {
        Self(ActionKind::Reflect {
            speed: speed.to_string(),
            restitution,
        })
    }

    /// Switch a mode: set `constant` to `value` for the rest of the run (the system's
    /// own constant is left as it was).
    pub fn switch(constant: &str, value: f64) -> Self {
        Self(ActionKind::Switch {
            constant: constant.to_string(),
            value,
        })
    }

    /// Jump the state: the coordinates or speeds `targets` get the values `f` computes
    /// from the named `arguments` just before the event.
    pub fn jump<const K: usize, const N: usize, F>(targets: [&str; K], f: ByName<N, F>) -> Self
    where
        F: Fn([f64; N]) -> [f64; K] + Send + Sync + 'static,
    {
        let (arguments, f) = f.into_parts();
        Self(ActionKind::Jump {
            targets: targets.iter().map(|s| s.to_string()).collect(),
            arguments,
            f: Arc::new(move |args: &[f64], out: &mut [f64]| {
                out.copy_from_slice(&f(crate::parameters::array(args)));
            }),
        })
    }
}

/// One logged event.
#[derive(Clone, Debug, PartialEq)]
pub struct EventRecord {
    /// The event's name; for friction `"<speed> sticks"` (comes to rest and holds),
    /// `"<speed> reverses"` (comes to rest and slips back) or `"<speed> slips"` (breaks away).
    pub name: String,
    /// When it occurred, in seconds.
    pub time: f64,
    /// The states (coordinates, then speeds) just before the action.
    pub state: Vec<f64>,
}

/// A user event resolved for one run.
#[derive(Clone)]
pub(crate) struct EventRun {
    pub name: String,
    pub slots: Vec<Slot>,
    pub g: EventFn,
    pub direction: Crossing,
    pub action: ResolvedAction,
}

#[derive(Clone)]
pub(crate) enum ResolvedAction {
    Record,
    Stop,
    Reflect {
        state: usize,
        restitution: f64,
    },
    Switch {
        constant: usize,
        value: f64,
    },
    Jump {
        targets: Vec<usize>,
        slots: Vec<Slot>,
        f: JumpFn,
    },
}

/// Interior points per step at which the switching functions are checked.
const SUBDIVISIONS: usize = 8;

/// The most events one run may have before it is taken for an endless cascade.
pub const MAX_EVENTS: usize = 100_000;

/// Collects the samples and handles events and friction switches during one run.
pub(crate) struct Driver<'m, 'a> {
    pub model: &'m Rhs<'a>,
    pub events: Vec<EventRun>,
    pub times: &'m [f64],
    pub next: usize,
    pub states: Vec<Vec<f64>>,
    pub rates: Vec<Vec<f64>>,
    pub log: Vec<EventRecord>,
    pub friction_names: Vec<String>,
    pub too_many: Option<(f64, usize)>,
    /// Event function values at the start of the current step.
    before: Vec<f64>,
    dy: Vec<f64>,
    /// A buffer for one sample.
    sample: Vec<f64>,
    /// Buffers reused every step (no allocation per step): a state on the dense output,
    /// switching function values, the nodes' times and their values (node-major), and
    /// the measurements and arguments of the event functions.
    point: Vec<f64>,
    after: Vec<f64>,
    node_times: Vec<f64>,
    node_values: Vec<f64>,
    measurements: Vec<f64>,
    args: Vec<f64>,
    /// The switching function values during root location.
    probe: Vec<f64>,
    /// When each switching function last triggered.
    last: std::collections::HashMap<usize, f64>,
}

/// The dense output at `t` as a new vector.
fn at(dense: &mut dyn FnMut(f64, &mut [f64]), t: f64, dim: usize) -> Vec<f64> {
    let mut out = vec![0.0; dim];
    dense(t, &mut out);
    out
}

/// Which function crossed: a user event or a friction element.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Source {
    User(usize),
    Friction(usize),
}

impl<'m, 'a> Driver<'m, 'a> {
    pub(crate) fn new(
        model: &'m Rhs<'a>,
        events: Vec<EventRun>,
        times: &'m [f64],
        friction_names: Vec<String>,
    ) -> Self {
        let dim = 2 * model.n;
        Self {
            model,
            events,
            times,
            next: 0,
            // Not `vec![v; dim]`: cloning a vector drops its capacity.
            states: (0..dim).map(|_| Vec::with_capacity(times.len())).collect(),
            rates: (0..dim).map(|_| Vec::with_capacity(times.len())).collect(),
            log: Vec::new(),
            friction_names,
            too_many: None,
            before: Vec::new(),
            dy: vec![0.0; dim],
            last: std::collections::HashMap::new(),
            sample: Vec::new(),
            point: vec![0.0; dim],
            after: Vec::new(),
            node_times: Vec::new(),
            node_values: Vec::new(),
            measurements: Vec::new(),
            args: Vec::new(),
            probe: Vec::new(),
        }
    }

    /// Sets the friction modes for a state (at the start, or after a jump) and records
    /// the event function values there.
    pub(crate) fn start(&mut self, t: f64, y: &mut [f64]) {
        for j in 0..self.model.frictions.len() {
            let speed = self.model.n + self.model.frictions[j].speed;
            if y[speed] != 0.0 {
                self.model.modes.borrow_mut()[j] = Mode::Slip(y[speed].signum());
            } else {
                self.settle(j, t, y);
            }
        }
        self.before = self.values(t, y);
    }

    /// The first user event with an action whose function is zero at the start and moves
    /// from there in its direction (a ball released on the floor): it would be missed, since a crossing
    /// needs a value of the other sign before it. The motion is probed with two explicit
    /// Euler steps of `h`, which also see a start from rest (the second-order term).
    pub(crate) fn leaving_zero_at_start(&mut self, t: f64, y: &[f64], h: f64) -> Option<usize> {
        // Only events that act: a missed record changes no motion (the period search
        // starts at a turning point on purpose).
        let zero: Vec<usize> = (0..self.events.len())
            .filter(|&k| self.before[k] == 0.0)
            .filter(|&k| !matches!(self.events[k].action, ResolvedAction::Record))
            .collect();
        if zero.is_empty() {
            return None;
        }
        let mut probe = y.to_vec();
        for step in 0..2 {
            self.model.eval(t + step as f64 * h, &probe, &mut self.dy);
            for (p, d) in probe.iter_mut().zip(&self.dy) {
                *p += h * d;
            }
        }
        let after = self.values(t + 2.0 * h, &probe);
        zero.into_iter().find(|&k| match self.events[k].direction {
            Crossing::Falling => after[k] < 0.0,
            Crossing::Rising => after[k] > 0.0,
            Crossing::Either => after[k] != 0.0,
        })
    }

    /// Decides whether element `j`, at rest, sticks or slips (and which way).
    fn settle(&mut self, j: usize, t: f64, y: &mut [f64]) {
        let speed = self.model.n + self.model.frictions[j].speed;
        y[speed] = 0.0;
        self.model.modes.borrow_mut()[j] = Mode::Stick;
        self.model.eval(t, y, &mut self.dy);
        let hold = self.model.holding.borrow()[j];
        let (fk, fs) = self.model.levels(j, t, y);
        let fs = if fs.is_nan() { fk } else { fs };
        if hold.abs() > fs {
            self.model.modes.borrow_mut()[j] = Mode::Slip(-hold.signum());
        }
    }

    /// The values of every switching function at a state, in the current modes: the
    /// user events, then per friction element `sign * v` (slipping) or
    /// `|holding force| - static level` (sticking).
    fn values(&mut self, t: f64, y: &[f64]) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.events.len() + self.model.frictions.len());
        self.values_into(t, y, &mut out);
        out
    }

    /// [`Driver::values`] appended to `out`, without allocating.
    fn values_into(&mut self, t: f64, y: &[f64], out: &mut Vec<f64>) {
        if !self.events.is_empty() {
            let params = self.model.params.borrow();
            let n = self.model.n;
            let (q, u) = y.split_at(n);
            self.measurements
                .resize(params.count(Group::Measurement), 0.0);
            params.measure(t, q, u, &mut self.measurements, &mut self.args);
            let frame = Frame {
                time: t,
                coordinates: q,
                speeds: u,
                measurements: &self.measurements,
            };
            for e in &self.events {
                params.gather(&e.slots, &frame, &mut self.args);
                out.push((e.g)(&self.args));
            }
        }
        let k = self.model.frictions.len();
        if k > 0 {
            let need_eval = self.model.modes.borrow().contains(&Mode::Stick);
            if need_eval {
                self.model.eval(t, y, &mut self.dy);
            }
            for j in 0..k {
                let mode = self.model.modes.borrow()[j];
                let speed = self.model.n + self.model.frictions[j].speed;
                out.push(match mode {
                    Mode::Slip(sign) => sign * y[speed],
                    Mode::Stick => {
                        let hold = self.model.holding.borrow()[j];
                        let (fk, fs) = self.model.levels(j, t, y);
                        let fs = if fs.is_nan() { fk } else { fs };
                        hold.abs() - fs
                    }
                });
            }
        }
    }

    fn direction(&self, source: Source) -> Crossing {
        match source {
            Source::User(i) => self.events[i].direction,
            Source::Friction(j) => match self.model.modes.borrow()[j] {
                Mode::Slip(_) => Crossing::Falling,
                Mode::Stick => Crossing::Rising,
            },
        }
    }

    fn source(&self, k: usize) -> Source {
        if k < self.events.len() {
            Source::User(k)
        } else {
            Source::Friction(k - self.events.len())
        }
    }

    pub(crate) fn output(&mut self, t: f64, y: &[f64]) {
        self.model.eval(t, y, &mut self.dy);
        for (i, &v) in y.iter().enumerate() {
            self.states[i].push(v);
            self.rates[i].push(self.dy[i]);
        }
    }

    /// Outputs the samples of the step ending at `(t, y)`: those before `event` when one
    /// occurs in the step, else all up to `t`.
    fn samples(
        &mut self,
        t: f64,
        y: &[f64],
        event: Option<f64>,
        dense: &mut dyn FnMut(f64, &mut [f64]),
    ) {
        let mut ys = std::mem::take(&mut self.sample);
        ys.resize(y.len(), 0.0);
        while self.next < self.times.len() {
            let ts = self.times[self.next];
            let inside = match event {
                Some(te) => ts < te,
                None => ts <= t,
            };
            if !inside {
                break;
            }
            if ts == t {
                ys.copy_from_slice(y);
            } else {
                dense(ts, &mut ys);
            }
            self.output(ts, &ys);
            self.next += 1;
        }
        self.sample = ys;
    }

    /// Locates the root of switching function `k` in `[a, b]` on the dense output.
    fn locate(
        &mut self,
        k: usize,
        (mut a, mut ga): (f64, f64),
        (mut b, mut gb): (f64, f64),
        dense: &mut dyn FnMut(f64, &mut [f64]),
    ) -> f64 {
        // Illinois false position: superlinear, and it keeps the bracket.
        let mut side = 0;
        for _ in 0..200 {
            if (b - a).abs() <= 2.0 * f64::EPSILON * b.abs().max(1.0) {
                break;
            }
            let mut c = (a * gb - b * ga) / (gb - ga);
            if !(c > a && c < b) {
                c = 0.5 * (a + b);
            }
            let mut yc = std::mem::take(&mut self.point);
            dense(c, &mut yc);
            let mut g = std::mem::take(&mut self.probe);
            g.clear();
            self.values_into(c, &yc, &mut g);
            let gc = g[k];
            self.point = yc;
            self.probe = g;
            if gc == 0.0 {
                return c;
            }
            if (gc > 0.0) == (gb > 0.0) {
                b = c;
                gb = gc;
                if side == 1 {
                    ga *= 0.5;
                }
                side = 1;
            } else {
                a = c;
                ga = gc;
                if side == -1 {
                    gb *= 0.5;
                }
                side = -1;
            }
        }
        b
    }
}

impl StepObserver for Driver<'_, '_> {
    fn step(
        &mut self,
        t_prev: f64,
        t: f64,
        y: &[f64],
        dense: &mut dyn FnMut(f64, &mut [f64]),
    ) -> Control {
        let dim = y.len();
        if self.model.fatal.borrow().is_some() {
            return Control::Stop;
        }
        if self.events.is_empty() && self.model.frictions.is_empty() {
            // Nothing can switch: only the samples of this step.
            self.samples(t, y, None, dense);
            return Control::Continue;
        }
        let mut after = std::mem::take(&mut self.after);
        after.clear();
        self.values_into(t, y, &mut after);
        let m = after.len();
        // The switching functions are checked at interior points too, so that a function
        // that crosses zero and back within one long step (a ball's whole flight, when
        // the motion is a polynomial the method integrates exactly) is not missed.
        let mut times = std::mem::take(&mut self.node_times);
        let mut values = std::mem::take(&mut self.node_values);
        times.clear();
        values.clear();
        times.push(t_prev);
        values.extend_from_slice(&self.before);
        if m > 0 {
            let mut yi = std::mem::take(&mut self.point);
            yi.resize(dim, 0.0);
            for i in 1..SUBDIVISIONS {
                let ti = t_prev + (t - t_prev) * i as f64 / SUBDIVISIONS as f64;
                dense(ti, &mut yi);
                times.push(ti);
                self.values_into(ti, &yi, &mut values);
            }
            self.point = yi;
        }
        times.push(t);
        values.extend_from_slice(&after);
        // The earliest crossing in this step.
        let mut first: Option<(f64, usize)> = None;
        let mut records: Vec<(f64, usize)> = Vec::new();
        for k in 0..after.len() {
            let source = self.source(k);
            let direction = self.direction(source);
            let passive = matches!(source, Source::User(i) if matches!(self.events[i].action, ResolvedAction::Record));
            for w in 0..times.len() - 1 {
                let (a, ga) = (times[w], values[w * m + k]);
                let (b, gb) = (times[w + 1], values[(w + 1) * m + k]);
                if !direction.crossed(ga, gb) {
                    continue;
                }
                let tk = self.locate(k, (a, ga), (b, gb), dense);
                if passive {
                    records.push((tk, k));
                } else {
                    if first.is_none_or(|(tf, _)| tk < tf) {
                        first = Some((tk, k));
                    }
                    break;
                }
            }
        }
        self.node_times = times;
        self.node_values = values;
        let limit = first.map_or(t, |(te, _)| te);
        records.sort_by(|a, b| a.0.total_cmp(&b.0));
        for &(tr, k) in records.iter().filter(|r| r.0 <= limit) {
            let state = at(dense, tr, dim);
            self.log.push(EventRecord {
                name: self.events[k].name.clone(),
                time: tr,
                state,
            });
        }
        self.samples(t, y, first.map(|(te, _)| te), dense);
        let Some((te, k)) = first else {
            // The old values' buffer serves the next step.
            self.after = std::mem::replace(&mut self.before, after);
            return Control::Continue;
        };
        // An endless cascade: too many events, or the same one again after a vanishing
        // interval (impacts accumulating in finite time).
        let previous = self.last.insert(k, te);
        let vanishing =
            previous.is_some_and(|tp| te - tp < 1e-8 * te.abs().max(1.0)) && k < self.events.len();
        if self.log.len() >= MAX_EVENTS || vanishing {
            self.too_many = Some((te, self.log.len()));
            return Control::Stop;
        }
        let mut ye = at(dense, te, dim);
        let n = self.model.n;
        let index = self.log.len();
        self.log.push(EventRecord {
            name: match self.source(k) {
                Source::User(i) => self.events[i].name.clone(),
                Source::Friction(j) => self.friction_names[j].clone(),
            },
            time: te,
            state: ye.clone(),
        });
        match self.source(k) {
            Source::Friction(j) => {
                let stuck = self.model.modes.borrow()[j] == Mode::Stick;
                let what = if stuck {
                    // Break away in the direction the other forces push.
                    self.model.eval(te, &ye, &mut self.dy);
                    let hold = self.model.holding.borrow()[j];
                    self.model.modes.borrow_mut()[j] = Mode::Slip(-hold.signum());
                    "slips"
                } else {
                    self.settle(j, te, &mut ye);
                    if self.model.modes.borrow()[j] == Mode::Stick {
                        "sticks"
                    } else {
                        "reverses"
                    }
                };
                self.log[index].name = format!("{} {what}", self.friction_names[j]);
            }
            Source::User(i) => match self.events[i].action.clone() {
                ResolvedAction::Record => {}
                ResolvedAction::Stop => {
                    // Samples after the event are not reached; the trajectory ends here.
                    return Control::Stop;
                }
                ResolvedAction::Reflect { state, restitution } => {
                    ye[state] *= -restitution;
                }
                ResolvedAction::Switch { constant, value } => {
                    let mut params = self.model.params.borrow_mut();
                    // The value was checked finite when the event was added.
                    let _ = params
                        .to_mut()
                        .set_value_at(Slot::Constant(constant), value);
                    drop(params);
                    self.model.refresh();
                }
                ResolvedAction::Jump { targets, slots, f } => {
                    let params = self.model.params.borrow();
                    let (q, u) = ye.split_at(n);
                    let mut m = vec![0.0; params.count(Group::Measurement)];
                    params.measure(te, q, u, &mut m, &mut Vec::new());
                    let frame = Frame {
                        time: te,
                        coordinates: q,
                        speeds: u,
                        measurements: &m,
                    };
                    let mut args = Vec::new();
                    params.gather(&slots, &frame, &mut args);
                    let mut out = vec![0.0; targets.len()];
                    f(&args, &mut out);
                    drop(params);
                    for (&target, v) in targets.iter().zip(out) {
                        ye[target] = v;
                    }
                }
            },
        }
        // Friction elements whose speed an action changed take their new mode.
        if matches!(self.source(k), Source::User(_)) {
            let mut fresh = ye.clone();
            self.start(te, &mut fresh);
            ye = fresh;
        } else {
            self.before = self.values(te, &ye);
        }
        // The function that fired is zero here; its sign is the one it takes just after
        // (a bounced ball is above the floor), so that a crossing early in the next
        // step, even within its first subinterval, is seen.
        let delta = 1e-9 * te.abs().max(1.0);
        self.model.eval(te, &ye, &mut self.dy);
        let ahead: Vec<f64> = ye
            .iter()
            .zip(&self.dy)
            .map(|(y, d)| y + delta * d)
            .collect();
        let nudged = self.values(te + delta, &ahead);
        self.before[k] = nudged[k];
        Control::Restart(te, ye)
    }
}
