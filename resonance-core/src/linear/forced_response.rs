//! Forced responses of linear systems: forces on coordinates and ground motion.
//!
//! Each input is a small generator `z' = S z` (see [`Forcing`]); the system and all the
//! generators form one linear autonomous system `w' = A_aug w` with
//! `w = (x, v, z)`, so the response over a step h is exactly `e^(A_aug h) w`. Steps start
//! at every sample time, at every step, ramp and impulse time and, for sampled data, at
//! every data time, so the only approximation is the first-order hold of closures. One
//! matrix exponential is computed per distinct step length, so a uniform grid costs one.
//! When no closure is held and every event falls on a sample, the samples between events
//! are read out in blocks of precomputed transitions (`exact::transition_readout`), a
//! vectorized product instead of one matrix-vector step per sample.

use std::collections::HashMap;
use std::sync::Arc;

use nalgebra::{DMatrix, DVector};

use super::forcing::{interpolate, Forcing, Kind};
use super::{CanonicalMatrices, LinearSystem};
use crate::error::{Error, Result};
use crate::model::{Attached, Model, Role};
use crate::parameters::{Frame, Group, Parameters, ScalarFn, Slot};
use crate::response::{assemble, column_count, StateHistory};
use crate::sampling::{Sampling, MAX_CELLS};
use crate::trajectory::Trajectory;

/// Points per shortest period on the hold grid of closure forcings.
pub const HOLD_POINTS_PER_PERIOD: f64 = 20.0;

/// Motion `y(t)` of the ground under a structure whose coordinates are absolute
/// displacements (the building's floors, a chain of masses).
///
/// With influence vector r (coordinate i moves by `r_i y` when the whole structure rides
/// rigidly on the ground; all ones by default), the springs and dampers to the ground
/// push with `F = K r y + C r y'`, which is how the equations `M x'' + C x' + K x = F`
/// see the ground. A step in y with dampers to the ground gives the Dirac `C r Δy δ(t)`,
/// applied as a jump of the speeds.
///
/// ```
/// use resonance_core::prelude::*;
/// use resonance_core::linear::{Forcing, GroundMotion};
/// let mut building = resonance_core::systems::four_story_building();
/// for i in 1..=4 {
///     building.set_coordinate(&format!("x{i}"), 0.0)?;
/// }
/// // The ground shakes 1 cm at 1.1 rad/s, the building's second natural frequency.
/// let quake = GroundMotion::new(Sine { amplitude: 0.01, frequency: 1.118 }.into());
/// let t = building.ground_excitation_response(quake, 60.0)?;
/// assert_eq!(t.column_names()[12..], ["forcing_function_x1", "displacing_function"]);
/// # Ok::<(), resonance_core::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct GroundMotion {
    displacement: Forcing,
    influence: Option<Vec<f64>>,
    /// Whether `displacement` is the ground acceleration, to be integrated twice.
    acceleration: bool,
}

impl GroundMotion {
    /// The ground moves with `displacement` (any [`Forcing`] but an impulse), every
    /// coordinate riding with it.
    pub fn new(displacement: Forcing) -> Self {
        Self {
            displacement,
            influence: None,
            acceleration: false,
        }
    }

    /// The ground moves with acceleration `acceleration` (m/s², e.g. a sampled
    /// accelerogram) from rest at the initial time: y and y' are its exact double
    /// integral (of the linear interpolant, for samples), so a record with a nonzero mean
    /// drifts, as integrated records do; `displacing_function` shows y.
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// use resonance_core::linear::{Forcing, GroundMotion};
    /// let mut building = resonance_core::systems::four_story_building();
    /// let record = Forcing::sampled(vec![0.0, 0.5, 1.0, 1.5], vec![0.0, 2.0, -2.0, 0.0]);
    /// let t = building.ground_excitation_response(GroundMotion::from_acceleration(record), 5.0)?;
    /// let y = t.column("displacing_function")?;
    /// assert!((y[50] - 4.0 * 0.5f64.powi(3) / 6.0).abs() < 1e-15); // a = 4 t, y = 4 t³/6
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    pub fn from_acceleration(acceleration: Forcing) -> Self {
        Self {
            displacement: acceleration,
            influence: None,
            acceleration: true,
        }
    }

    /// Sets the influence vector r: `r_i` is how far coordinate i moves per unit of
    /// ground motion when the structure moves rigidly (0 for a rotation, say).
    pub fn with_influence(self, influence: impl Into<Vec<f64>>) -> Self {
        Self {
            influence: Some(influence.into()),
            ..self
        }
    }
}

/// The exact response of any linear system to forces on its coordinates, from the
/// current coordinates and speeds at the initial time. Usable for one degree of freedom
/// too; adds a column `forcing_function_<coordinate>` per forced coordinate.
///
/// ```
/// use resonance_core::prelude::*;
/// use resonance_core::linear::{forced_response, Forcing};
/// let sys = resonance_core::systems::mass_spring_damper(); // m = 1, k = 100
/// let t = forced_response(&sys, &[("position", Forcing::step(100.0, 0.0))], 0.5.into())?;
/// // Undamped step response: x = F/k (1 - cos(wn t)), so x(pi/10) = 2 F/k.
/// let x = t.column("position")?;
/// assert!((x[31] - (1.0 - (10.0f64 * 0.31).cos())).abs() < 1e-12);
/// # Ok::<(), resonance_core::Error>(())
/// ```
pub fn forced_response<S: LinearSystem + ?Sized>(
    sys: &S,
    forcing: &[(&str, Forcing)],
    sampling: Sampling,
) -> Result<Trajectory> {
    if forcing.is_empty() {
        return Err(Error::NoForcing);
    }
    let list: Vec<(&str, &Forcing)> = forcing.iter().map(|(c, f)| (*c, f)).collect();
    respond(sys.model(), &list, None, sampling)
}

/// The exact response of a linear system to ground motion (and to any `forcing` on its
/// coordinates besides), with columns `forcing_function_<coordinate>` for the
/// coordinates the ground pushes and `displacing_function` for y(t).
pub fn ground_excitation_response<S: LinearSystem + ?Sized>(
    sys: &S,
    ground: &GroundMotion,
    forcing: &[(&str, Forcing)],
    sampling: Sampling,
) -> Result<Trajectory> {
    let list: Vec<(&str, &Forcing)> = forcing.iter().map(|(c, f)| (*c, f)).collect();
    respond(sys.model(), &list, Some(ground), sampling)
}

/// Attaches `forcing` to `coordinate` of a linear model (see [`LinearSystem::add_forcing`]).
pub(crate) fn add_forcing(model: &mut Model, coordinate: &str, forcing: Forcing) -> Result<()> {
    let p = model.parameters();
    let i = coordinate_index(p, coordinate, "add_forcing")?;
    forcing.check(coordinate)?;
    let slots = match &forcing.kind {
        Kind::Function { arguments, .. } => closure_slots(p, coordinate, arguments)?,
        _ => Vec::new(),
    };
    let mut attached = Attached::new(Role::Forcing(forcing), slots);
    attached.targets = vec![Slot::Coordinate(i)];
    model.attach(attached, |_| false);
    Ok(())
}

/// The forcing attached to a model, as (coordinate, input) pairs in the order added.
pub(crate) fn attached_forcing(model: &Model) -> Vec<(String, Forcing)> {
    let p = model.parameters();
    model
        .functions
        .iter()
        .filter_map(|f| match (&f.role, f.targets.first()) {
            (Role::Forcing(forcing), Some(Slot::Coordinate(i))) => {
                let name = p.names(Group::Coordinate).nth(*i).unwrap_or_default();
                Some((name.to_string(), forcing.clone()))
            }
            _ => None,
        })
        .collect()
}

/// The response of a model to its attached forcing, and to `ground` if given; kept as
/// its latest result.
pub(crate) fn respond_attached(
    model: &mut Model,
    ground: Option<&GroundMotion>,
    sampling: Sampling,
) -> Result<Arc<Trajectory>> {
    let attached = attached_forcing(model);
    if attached.is_empty() && ground.is_none() {
        return Err(Error::NoForcing);
    }
    let list: Vec<(&str, &Forcing)> = attached.iter().map(|(c, f)| (c.as_str(), f)).collect();
    let trajectory = respond(model, &list, ground, sampling)?;
    Ok(model.keep(trajectory))
}

fn coordinate_index(p: &Parameters, coordinate: &str, context: &str) -> Result<usize> {
    match p.find(coordinate) {
        Some((Group::Coordinate, i)) => Ok(i),
        Some((group, _)) => Err(Error::WrongGroup {
            name: coordinate.to_string(),
            group: group.word(),
            context: context.to_string(),
            needed: "coordinate (a forcing pushes on a coordinate)",
        }),
        None => Err(Error::unknown_name(
            coordinate,
            format!("the coordinates {context} can push"),
            p.names(Group::Coordinate),
        )),
    }
}

/// Resolves a closure's arguments, refusing the state.
fn closure_slots(p: &Parameters, coordinate: &str, arguments: &[String]) -> Result<Vec<Slot>> {
    let names: Vec<&str> = arguments.iter().map(String::as_str).collect();
    let slots = p.resolve(&format!("the forcing on '{coordinate}'"), &names)?;
    for (name, &slot) in names.iter().zip(&slots) {
        let group = match slot {
            Slot::Coordinate(_) => Some("coordinate"),
            Slot::Speed(_) => Some("speed"),
            s if p.reads_state(s) => Some("measurement of the state"),
            _ => None,
        };
        if let Some(group) = group {
            return Err(Error::ForcingReadsState {
                coordinate: coordinate.to_string(),
                name: name.to_string(),
                group,
            });
        }
    }
    Ok(slots)
}

/// Where a generator's output pushes.
enum Target {
    Coordinate(usize),
    /// Force per unit of ground displacement (K r) and of ground speed (C r).
    Ground {
        stiffness: DVector<f64>,
        damping: DVector<f64>,
    },
}

/// A closure or samples followed by a first-order hold.
enum Hold<'a> {
    Samples(&'a [f64], &'a [f64]),
    Closure {
        func: &'a ScalarFn,
        slots: Vec<Slot>,
        coordinate: &'a str,
    },
}

/// The generator of one input: `z' = s z`, output `c . z`, state `z0` at the initial time
/// (steps and ramps begun before it already on), plus its discontinuities.
struct Generator<'a> {
    s: DMatrix<f64>,
    c: Vec<f64>,
    z0: Vec<f64>,
    /// (time, new generator state) at step and ramp starts.
    sets: Vec<(f64, Vec<f64>)>,
    /// (time, jump of the output) at steps.
    jumps: Vec<(f64, f64)>,
    /// (time, Dirac magnitude) of impulses.
    impulses: Vec<(f64, f64)>,
    hold: Option<Hold<'a>>,
    /// Offset of the hold's (value, slope) pair inside the generator state.
    hold_offset: usize,
}

/// The generator of the double integral y of the generator `g` (y'' = output of g), from
/// y = y' = 0: states (y, y', z). Jumps of g are no Dirac in y'.
fn integrate_twice(g: Generator<'_>) -> Generator<'_> {
    let d = g.c.len();
    let mut s = DMatrix::zeros(d + 2, d + 2);
    s[(0, 1)] = 1.0;
    for (j, &cj) in g.c.iter().enumerate() {
        s[(1, 2 + j)] = cj;
    }
    s.view_mut((2, 2), (d, d)).copy_from(&g.s);
    let mut z0 = vec![0.0, 0.0];
    z0.extend(&g.z0);
    Generator {
        s,
        c: unit(d + 2, 0),
        z0,
        sets: g
            .sets
            .into_iter()
            .map(|(t, z)| {
                let mut full = vec![f64::NAN, f64::NAN];
                full.extend(z);
                (t, full)
            })
            .collect(),
        jumps: Vec::new(),
        impulses: g.impulses,
        hold: g.hold,
        hold_offset: g.hold_offset + 2,
    }
}

fn realize<'a>(
    forcing: &'a Forcing,
    coordinate: &'a str,
    p: &Parameters,
    t0: f64,
    tol: f64,
) -> Result<Generator<'a>> {
    let mut g = Generator {
        s: DMatrix::zeros(0, 0),
        c: Vec::new(),
        z0: Vec::new(),
        sets: Vec::new(),
        jumps: Vec::new(),
        impulses: Vec::new(),
        hold: None,
        hold_offset: 0,
    };
    let before = |time: f64| time < t0 - tol;
    match &forcing.kind {
        Kind::Polynomial(coefficients) => {
            let mut c: Vec<f64> = coefficients.clone();
            while c.len() > 1 && c[c.len() - 1] == 0.0 {
                c.pop();
            }
            if c.is_empty() {
                c.push(0.0);
            }
            let d = c.len();
            g.s = DMatrix::zeros(d, d);
            for j in 0..d - 1 {
                g.s[(j, j + 1)] = 1.0;
            }
            // z_j = p^(j)(t0) by repeated differentiation of the coefficients.
            let mut poly = c;
            for _ in 0..d {
                g.z0.push(poly.iter().rev().fold(0.0, |acc, &cj| acc * t0 + cj));
                poly = poly
                    .iter()
                    .enumerate()
                    .skip(1)
                    .map(|(k, &ck)| k as f64 * ck)
                    .collect();
            }
            g.c = unit(d, 0);
        }
        Kind::Step { magnitude, time } => {
            g.s = DMatrix::zeros(1, 1);
            g.c = vec![1.0];
            if before(*time) {
                g.z0 = vec![*magnitude];
            } else {
                g.z0 = vec![0.0];
                g.sets.push((*time, vec![*magnitude]));
                g.jumps.push((*time, *magnitude));
            }
        }
        Kind::Ramp { slope, time } => {
            g.s = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
            g.c = vec![1.0, 0.0];
            if before(*time) {
                g.z0 = vec![slope * (t0 - time), *slope];
            } else {
                g.z0 = vec![0.0, 0.0];
                g.sets.push((*time, vec![0.0, *slope]));
            }
        }
        Kind::Impulse { magnitude, time } => {
            g.s = DMatrix::zeros(0, 0);
            if !before(*time) {
                g.impulses.push((*time, *magnitude));
            }
        }
        Kind::Fourier {
            twice_avg,
            cos,
            sin,
            frequency,
        } => {
            let harmonics: Vec<(f64, f64, f64)> = cos
                .iter()
                .zip(sin)
                .enumerate()
                .filter(|(_, (a, b))| **a != 0.0 || **b != 0.0)
                .map(|(j, (&a, &b))| ((j + 1) as f64 * frequency, a, b))
                .collect();
            let d = usize::from(*twice_avg != 0.0) + 2 * harmonics.len();
            g.s = DMatrix::zeros(d, d);
            let mut o = 0;
            if *twice_avg != 0.0 {
                g.c.push(1.0);
                g.z0.push(twice_avg / 2.0);
                o = 1;
            }
            for (w, a, b) in harmonics {
                // z = (a cos wt + b sin wt, a sin wt - b cos wt): a rotation at w.
                let (s, c) = (w * t0).sin_cos();
                g.z0.push(a * c + b * s);
                g.z0.push(a * s - b * c);
                g.c.extend([1.0, 0.0]);
                g.s[(o, o + 1)] = -w;
                g.s[(o + 1, o)] = w;
                o += 2;
            }
        }
        Kind::Sampled { times, values } => {
            g.s = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
            g.c = vec![1.0, 0.0];
            g.z0 = vec![0.0, 0.0];
            g.hold = Some(Hold::Samples(times, values));
        }
        Kind::Function {
            arguments, func, ..
        } => {
            g.s = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
            g.c = vec![1.0, 0.0];
            g.z0 = vec![0.0, 0.0];
            g.hold = Some(Hold::Closure {
                func,
                slots: closure_slots(p, coordinate, arguments)?,
                coordinate,
            });
        }
    }
    Ok(g)
}

fn unit(d: usize, i: usize) -> Vec<f64> {
    let mut v = vec![0.0; d];
    v[i] = 1.0;
    v
}

/// What happens at an event time.
enum Action {
    /// Overwrite the generator state at `offset`.
    Set(usize, Vec<f64>),
    /// Add `amount` times speed-jump vector `gain` to the speeds.
    Kick(usize, f64),
}

/// Evaluates the closures and samples of the holds at one time.
struct Evaluator<'p> {
    p: &'p Parameters,
    q0: Vec<f64>,
    u0: Vec<f64>,
    measurements: Vec<f64>,
    scratch: Vec<f64>,
    args: Vec<f64>,
}

impl Evaluator<'_> {
    fn value(&mut self, hold: &Hold<'_>, t: f64) -> Result<f64> {
        match hold {
            Hold::Samples(times, values) => Ok(interpolate(times, values, t)),
            Hold::Closure {
                func,
                slots,
                coordinate,
            } => {
                if slots.iter().any(|s| matches!(s, Slot::Measurement(_))) {
                    self.p.measure(
                        t,
                        &self.q0,
                        &self.u0,
                        &mut self.measurements,
                        &mut self.scratch,
                    );
                }
                let frame = Frame {
                    time: t,
                    coordinates: &self.q0,
                    speeds: &self.u0,
                    measurements: &self.measurements,
                };
                self.p.gather(slots, &frame, &mut self.args);
                let v = func(&self.args);
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(Error::NonFinite {
                        what: format!("the forcing on '{coordinate}' at t = {t} s"),
                        value: v,
                    })
                }
            }
        }
    }
}

/// Matrix exponentials e^(A h), one per distinct step length, as row-major slices for
/// the hot loop.
struct Transitions<'a> {
    a: &'a DMatrix<f64>,
    resolution: f64,
    index: HashMap<i64, usize>,
    cache: Vec<Vec<f64>>,
    last: Option<(i64, usize)>,
}

impl<'a> Transitions<'a> {
    fn new(a: &'a DMatrix<f64>, resolution: f64) -> Self {
        Self {
            a,
            resolution,
            index: HashMap::new(),
            cache: Vec::new(),
            last: None,
        }
    }

    fn get(&mut self, h: f64) -> &[f64] {
        // Steps are positive; `as` truncates, so + 0.5 rounds without a libm call.
        let key = (h / self.resolution + 0.5) as i64;
        let i = match self.last {
            Some((last, i)) if last == key => i,
            _ => {
                let i = match self.index.get(&key) {
                    Some(&i) => i,
                    None => {
                        let phi = (self.a * h).exp();
                        self.cache.push(phi.transpose().as_slice().to_vec());
                        self.index.insert(key, self.cache.len() - 1);
                        self.cache.len() - 1
                    }
                };
                self.last = Some((key, i));
                i
            }
        };
        &self.cache[i]
    }
}

/// `out = m x` for the row-major `m` (measured faster than column sweeps at these sizes:
/// the rows' dot products are independent chains the CPU overlaps).
fn matvec(m: &[f64], x: &[f64], out: &mut [f64]) {
    for (row, o) in m.chunks_exact(x.len()).zip(out.iter_mut()) {
        *o = row.iter().zip(x).map(|(a, b)| a * b).sum();
    }
}

/// Applies an event to the augmented state `w` of a system with `n` coordinates.
fn apply(action: &Action, kicks: &[DVector<f64>], n: usize, w: &mut [f64]) {
    match action {
        Action::Set(o, z) => {
            // NaN marks a state the event leaves alone (the double integrals).
            for (l, &v) in z.iter().enumerate().filter(|(_, v)| !v.is_nan()) {
                w[o + l] = v;
            }
        }
        Action::Kick(g, amount) => {
            for r in 0..n {
                w[n + r] += kicks[*g][r] * amount;
            }
        }
    }
}

fn respond(
    model: &Model,
    forcing: &[(&str, &Forcing)],
    ground: Option<&GroundMotion>,
    sampling: Sampling,
) -> Result<Trajectory> {
    let p = model.parameters();
    let n = p.count(Group::Coordinate);
    if n == 0 {
        return Err(Error::NoCoordinates);
    }
    let matrices = model.canonical_matrices()?;
    let times = sampling.times()?;
    let (t0, tf) = (sampling.initial_time, sampling.final_time);
    let samples = times.len();
    let h_out = if samples > 1 {
        (tf - t0) / (samples - 1) as f64
    } else {
        0.0
    };
    let tol = 1e-9 * h_out;

    let mut targets: Vec<(Target, &str, &Forcing)> = Vec::new();
    for &(coordinate, f) in forcing {
        let i = coordinate_index(p, coordinate, "the forcing")?;
        f.check(coordinate)?;
        targets.push((Target::Coordinate(i), coordinate, f));
    }
    if let Some(g) = ground {
        if matches!(g.displacement.kind, Kind::Impulse { .. }) {
            return Err(Error::GroundImpulse);
        }
        g.displacement.check("the ground")?;
        let r = match &g.influence {
            Some(r) if r.len() != n => return Err(Error::InfluenceLength { got: r.len(), n }),
            Some(r) => {
                for (i, &v) in r.iter().enumerate() {
                    crate::error::finite(|| format!("entry {i} of the influence vector"), v)?;
                }
                DVector::from_column_slice(r)
            }
            None => DVector::from_element(n, 1.0),
        };
        targets.push((
            Target::Ground {
                stiffness: &matrices.stiffness * &r,
                damping: &matrices.damping * &r,
            },
            "the ground",
            &g.displacement,
        ));
    }
    let forced: Vec<bool> = (0..n)
        .map(|i| {
            targets.iter().any(|(t, _, _)| match t {
                Target::Coordinate(j) => *j == i,
                Target::Ground { stiffness, damping } => stiffness[i] != 0.0 || damping[i] != 0.0,
            })
        })
        .collect();
    let extra_columns = forced.iter().filter(|&&f| f).count() + usize::from(ground.is_some());
    sampling.check_size(column_count(p) + extra_columns)?;

    let twice = ground.is_some_and(|g| g.acceleration);
    let generators: Vec<Generator<'_>> = targets
        .iter()
        .map(|(target, coordinate, f)| {
            let g = realize(f, coordinate, p, t0, tol)?;
            Ok(match target {
                Target::Ground { .. } if twice => integrate_twice(g),
                _ => g,
            })
        })
        .collect::<Result<_>>()?;
    let size = 2 * n + generators.iter().map(|g| g.c.len()).sum::<usize>();

    // The augmented matrix, the force readout and the speed jumps.
    let a = matrices.state_matrix();
    let minv = minv(&matrices);
    let mut a_aug = DMatrix::zeros(size, size);
    a_aug.view_mut((0, 0), (2 * n, 2 * n)).copy_from(&a);
    let mut force_rows = DMatrix::zeros(n, size);
    let mut displacing = vec![0.0; size];
    let mut kicks: Vec<DVector<f64>> = Vec::new();
    let mut events: Vec<(f64, Action)> = Vec::new();
    let mut holds: Vec<(usize, &Hold<'_>)> = Vec::new();
    let mut w = vec![0.0; size];
    let (x0, v0) = p.state_values();
    w[..n].copy_from_slice(&x0);
    w[n..2 * n].copy_from_slice(&v0);
    let mut offset = 2 * n;
    for ((target, _, _), g) in targets.iter().zip(&generators) {
        let d = g.c.len();
        a_aug.view_mut((offset, offset), (d, d)).copy_from(&g.s);
        for (j, &z) in g.z0.iter().enumerate() {
            w[offset + j] = z;
        }
        // c S: the output's derivative (the ground speed).
        let cs: Vec<f64> = (0..d)
            .map(|j| (0..d).map(|l| g.c[l] * g.s[(l, j)]).sum())
            .collect();
        let (force_y, force_dy) = match target {
            Target::Coordinate(i) => {
                let mut e = DVector::zeros(n);
                e[*i] = 1.0;
                (e, DVector::zeros(n))
            }
            Target::Ground { stiffness, damping } => (stiffness.clone(), damping.clone()),
        };
        let (acc_y, acc_dy) = (&minv * &force_y, &minv * &force_dy);
        for j in 0..d {
            for r in 0..n {
                a_aug[(n + r, offset + j)] += acc_y[r] * g.c[j] + acc_dy[r] * cs[j];
                force_rows[(r, offset + j)] += force_y[r] * g.c[j] + force_dy[r] * cs[j];
            }
            if matches!(target, Target::Ground { .. }) {
                displacing[offset + j] += g.c[j];
            }
        }
        for (time, z) in &g.sets {
            events.push((*time, Action::Set(offset, z.clone())));
        }
        // A force impulse kicks through M^-1 e_i; a ground step through M^-1 C r.
        if !g.impulses.is_empty() {
            kicks.push(acc_y.clone());
            for &(time, j) in &g.impulses {
                events.push((time, Action::Kick(kicks.len() - 1, j)));
            }
        }
        if matches!(target, Target::Ground { .. }) && !g.jumps.is_empty() {
            kicks.push(acc_dy.clone());
            for &(time, jump) in &g.jumps {
                events.push((time, Action::Kick(kicks.len() - 1, jump)));
            }
        }
        if let Some(hold) = &g.hold {
            holds.push((offset + g.hold_offset, hold));
        }
        offset += d;
    }
    events.retain(|(t, _)| *t <= tf + tol);
    events.sort_by(|x, y| x.0.total_cmp(&y.0));

    // The step boundaries: samples, events, data times and the hold grid of closures.
    let closure_period = targets
        .iter()
        .filter_map(|(_, _, f)| match &f.kind {
            Kind::Function {
                shortest_period, ..
            } => Some(shortest_period.unwrap_or(f64::INFINITY)),
            _ => None,
        })
        .reduce(f64::min);
    let subdivisions = match closure_period {
        Some(period) if samples > 1 => {
            let fastest = a
                .complex_eigenvalues()
                .iter()
                .map(|l| l.norm())
                .fold(0.0, f64::max);
            let period = if fastest > 0.0 {
                period.min(2.0 * std::f64::consts::PI / fastest)
            } else {
                period
            };
            let m = (h_out * HOLD_POINTS_PER_PERIOD / period).ceil().max(1.0);
            if m * samples as f64 > MAX_CELLS {
                return Err(Error::TooLarge {
                    samples: m * samples as f64,
                    columns: 1,
                    cells: m * samples as f64,
                });
            }
            m as usize
        }
        _ => 1,
    };
    let mut grid: Vec<(f64, Option<usize>)> = Vec::with_capacity(samples * subdivisions);
    for (k, &t) in times.iter().enumerate() {
        grid.push((t, Some(k)));
        if k + 1 < samples {
            let step = (times[k + 1] - t) / subdivisions as f64;
            for j in 1..subdivisions {
                grid.push((t + step * j as f64, None));
            }
        }
    }
    let mut extra: Vec<f64> = events
        .iter()
        .map(|(t, _)| *t)
        .filter(|&t| t > t0 + tol)
        .collect();
    for (_, hold) in &holds {
        if let Hold::Samples(data_times, _) = hold {
            extra.extend(data_times.iter().filter(|&&t| t > t0 + tol && t < tf - tol));
        }
    }
    if !extra.is_empty() {
        grid.extend(extra.into_iter().map(|t| (t, None)));
        grid.sort_by(|x, y| x.0.total_cmp(&y.0).then(y.1.is_some().cmp(&x.1.is_some())));
        let mut merged: Vec<(f64, Option<usize>)> = Vec::with_capacity(grid.len());
        for (t, k) in grid {
            match merged.last_mut() {
                Some(last) if t - last.0 <= tol => {
                    if last.1.is_none() && k.is_some() {
                        *last = (t, k);
                    }
                }
                _ => merged.push((t, k)),
            }
        }
        grid = merged;
    }

    // Step through the grid.
    let row_major = |m: DMatrix<f64>| m.transpose().as_slice().to_vec();
    let acc_rows = row_major(a_aug.rows(n, n).into_owned());
    let mut evaluator = Evaluator {
        p,
        q0: x0.clone(),
        u0: v0.clone(),
        measurements: vec![0.0; p.count(Group::Measurement)],
        scratch: Vec::new(),
        args: Vec::new(),
    };
    let mut hold_values: Vec<f64> = holds
        .iter()
        .map(|(_, h)| evaluator.value(h, grid[0].0))
        .collect::<Result<_>>()?;
    let forced_index: Vec<usize> = (0..n).filter(|&i| forced[i]).collect();
    let (coordinates, speeds, accelerations, forces, ground_values) = if holds.is_empty()
        && grid.len() == samples
    {
        // Every step is a sample step and every event falls on a sample: between events
        // the augmented system is autonomous on a uniform grid, so every output is a
        // readout of one blocked transition (see `exact::transition_readout`), restarted
        // from the exact state after each event.
        let f = forced_index.len();
        let g = usize::from(ground.is_some());
        let mut readout = DMatrix::zeros(3 * n + f + g, size);
        readout
            .view_mut((0, 0), (2 * n, 2 * n))
            .fill_with_identity();
        readout
            .view_mut((2 * n, 0), (n, size))
            .copy_from(&a_aug.rows(n, n));
        for (r, &i) in forced_index.iter().enumerate() {
            readout.row_mut(3 * n + r).copy_from(&force_rows.row(i));
        }
        if g == 1 {
            for (c, &d) in displacing.iter().enumerate() {
                readout[(3 * n + f, c)] = d;
            }
        }
        let blocked = super::exact::Blocked::new(&a_aug, &readout, h_out, samples);
        let mut outputs: Vec<Vec<f64>> = (0..readout.nrows())
            .map(|_| Vec::with_capacity(samples))
            .collect();
        let (mut start, mut pending) = (0, 0);
        while start < samples {
            while pending < events.len() && events[pending].0 <= times[start] + tol {
                apply(&events[pending].1, &kicks, n, &mut w);
                pending += 1;
            }
            let end = match events.get(pending) {
                Some(&(time, _)) => times.partition_point(|&t| t + tol < time),
                None => samples,
            }
            .max(start + 1);
            w = blocked.run(&w, &mut outputs, end - start);
            start = end;
        }
        let ground_values = if g == 1 {
            outputs.pop().unwrap_or_default()
        } else {
            Vec::new()
        };
        let forces = outputs.split_off(3 * n);
        let accelerations = outputs.split_off(2 * n);
        let speeds = outputs.split_off(n);
        (outputs, speeds, accelerations, forces, ground_values)
    } else {
        // Built one by one: `vec![v; n]` clones `v`, and a clone does not keep its capacity.
        let reserved = |count: usize| -> Vec<Vec<f64>> {
            (0..count).map(|_| Vec::with_capacity(samples)).collect()
        };
        let mut coordinates = reserved(n);
        let mut speeds = reserved(n);
        let mut accelerations = reserved(n);
        let mut forces = reserved(forced_index.len());
        let force_rows = row_major(DMatrix::from_fn(forced_index.len(), size, |r, c| {
            force_rows[(forced_index[r], c)]
        }));
        let mut ground_values = Vec::with_capacity(if ground.is_some() { samples } else { 0 });
        let resolution = (h_out / subdivisions as f64).max(f64::MIN_POSITIVE) * 1e-10;
        let mut transitions = Transitions::new(&a_aug, resolution);
        let mut next = vec![0.0; size];
        let mut acc = vec![0.0; n];
        let mut force = vec![0.0; forced_index.len()];
        let mut pending = 0;
        for j in 0..grid.len() {
            let (t, output) = grid[j];
            if j > 0 {
                matvec(transitions.get(t - grid[j - 1].0), &w, &mut next);
                std::mem::swap(&mut w, &mut next);
            }
            while pending < events.len() && events[pending].0 <= t + tol {
                apply(&events[pending].1, &kicks, n, &mut w);
                pending += 1;
            }
            if let Some(&(t_next, _)) = grid.get(j + 1) {
                for (h, (o, hold)) in holds.iter().enumerate() {
                    let now = hold_values[h];
                    let then = evaluator.value(hold, t_next)?;
                    w[*o] = now;
                    w[o + 1] = (then - now) / (t_next - t);
                    hold_values[h] = then;
                }
            } else {
                for (h, (o, _)) in holds.iter().enumerate() {
                    w[*o] = hold_values[h];
                }
            }
            if output.is_some() {
                matvec(&acc_rows, &w, &mut acc);
                matvec(&force_rows, &w, &mut force);
                for i in 0..n {
                    coordinates[i].push(w[i]);
                    speeds[i].push(w[n + i]);
                    accelerations[i].push(acc[i]);
                }
                for (column, &f) in forces.iter_mut().zip(&force) {
                    column.push(f);
                }
                if ground.is_some() {
                    ground_values.push(displacing.iter().zip(w.iter()).map(|(d, x)| d * x).sum());
                }
            }
        }
        (coordinates, speeds, accelerations, forces, ground_values)
    };

    let names: Vec<String> = p.names(Group::Coordinate).map(str::to_string).collect();
    let mut table = assemble(
        p,
        StateHistory {
            times,
            coordinates,
            speeds,
            accelerations,
        },
    )?;
    for (column, &i) in forces.into_iter().zip(&forced_index) {
        table.push_column(&format!("forcing_function_{}", names[i]), None, column)?;
    }
    if ground.is_some() {
        let unit = p.coordinate_unit(0);
        table.push_column("displacing_function", unit.as_deref(), ground_values)?;
    }
    Ok(table)
}

/// M⁻¹ of checked (well-conditioned) canonical matrices.
pub(crate) fn minv(m: &CanonicalMatrices) -> DMatrix<f64> {
    let n = m.dof();
    m.mass
        .clone()
        .lu()
        .try_inverse()
        .unwrap_or_else(|| DMatrix::zeros(n, n))
}
