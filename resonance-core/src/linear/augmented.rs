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
//! vectorized product instead of one matrix-vector step per sample, or for large systems
//! stepped in strides of matrix products in bounded memory (`stepped`).

use std::collections::HashMap;
use std::sync::Arc;

use nalgebra::{DMatrix, DVector};

use super::canonical::CanonicalMatrices;
use super::expm::expm;
use super::generator::{integrate_twice, realize, Generator, Hold};
use super::inputs::{closure_slots, interpolate, Forcing, Kind};
use super::stepped::{Strategy, Transition};
use super::system::LinearSystem;
use crate::error::{finite, Error, Result};
use crate::model::{Attached, Model, Role};
use crate::parameters::{Frame, Group, Parameters, Slot};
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
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// use resonance::linear::{Forcing, GroundMotion};
/// let mut building = resonance::systems::four_story_building();
/// for i in 1..=4 {
///     building.set_coordinate(&format!("x{i}"), 0.0)?;
/// }
/// // The ground shakes 1 cm at 1.1 rad/s, the building's second natural frequency.
/// let quake = GroundMotion::new(Sine { amplitude: 0.01, frequency: 1.118 }.into());
/// let t = building.ground_excitation_response(quake, 60.0)?;
/// assert_eq!(t.column_names()[12..], ["forcing_function_x1", "displacing_function"]);
/// # Ok::<(), resonance::Error>(())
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
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// use resonance::linear::{Forcing, GroundMotion};
    /// let mut building = resonance::systems::four_story_building();
    /// let record = Forcing::sampled(vec![0.0, 0.5, 1.0, 1.5], vec![0.0, 2.0, -2.0, 0.0]);
    /// let t = building.ground_excitation_response(GroundMotion::from_acceleration(record), 5.0)?;
    /// let y = t.column("displacing_function")?;
    /// assert!((y[50] - 4.0 * 0.5f64.powi(3) / 6.0).abs() < 1e-15); // a = 4 t, y = 4 t³/6
    /// # Ok::<(), resonance::Error>(())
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
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// use resonance::linear::{forced_response, Forcing};
/// let sys = resonance::systems::mass_spring_damper(); // m = 1, k = 100
/// let t = forced_response(&sys, &[("position", Forcing::step(100.0, 0.0))], 0.5.into())?;
/// // Undamped step response: x = F/k (1 - cos(wn t)), so x(pi/10) = 2 F/k.
/// let x = t.column("position")?;
/// assert!((x[31] - (1.0 - (10.0f64 * 0.31).cos())).abs() < 1e-12);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn forced_response<S: LinearSystem + ?Sized>(
    sys: &S,
    forcing: &[(&str, Forcing)],
    sampling: Sampling,
) -> Result<Trajectory> {
    if forcing.is_empty() {
        return Err(Error::NoForcing);
    }
    forced_response_with(sys, forcing, sampling, Strategy::Automatic)
}

/// [`forced_response`] by the propagation `strategy`, for comparing the routes (`Modal`
/// steps as `Automatic`).
#[doc(hidden)]
pub fn forced_response_with<S: LinearSystem + ?Sized>(
    sys: &S,
    forcing: &[(&str, Forcing)],
    sampling: Sampling,
    strategy: Strategy,
) -> Result<Trajectory> {
    if forcing.is_empty() {
        return Err(Error::NoForcing);
    }
    let list: Vec<(&str, &Forcing)> = forcing.iter().map(|(c, f)| (*c, f)).collect();
    respond(sys.model(), &list, None, sampling, strategy)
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
    respond(
        sys.model(),
        &list,
        Some(ground),
        sampling,
        Strategy::Automatic,
    )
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
    let trajectory = respond(model, &list, ground, sampling, Strategy::Automatic)?;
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

/// Where a generator's output pushes.
enum Target {
    Coordinate(usize),
    /// Force per unit of ground displacement (K r) and of ground speed (C r).
    Ground {
        stiffness: DVector<f64>,
        damping: DVector<f64>,
    },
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
                        let phi = expm(&(self.a * h));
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

/// The sample times of a response and the tolerances their spacing sets.
struct Span {
    times: Vec<f64>,
    t0: f64,
    tf: f64,
    /// The sample step (0 for a single sample).
    h_out: f64,
    /// Times closer than this are one time.
    tol: f64,
}

impl Span {
    fn new(sampling: &Sampling) -> Result<Self> {
        let times = sampling.times()?;
        let (t0, tf) = (sampling.initial_time, sampling.final_time);
        let samples = times.len();
        let h_out = if samples > 1 {
            (tf - t0) / (samples - 1) as f64
        } else {
            0.0
        };
        Ok(Span {
            times,
            t0,
            tf,
            h_out,
            tol: 1e-9 * h_out,
        })
    }
}

/// The system and every input's generator as one autonomous system `w' = A_aug w` with
/// `w = (x, v, z)`, what is read out of it, and what happens at the events.
struct Augmented<'a> {
    /// The number of coordinates.
    n: usize,
    a_aug: DMatrix<f64>,
    /// Row i: the force on coordinate i as a readout of `w`.
    force_rows: DMatrix<f64>,
    /// The forced coordinates, in order: one `forcing_function_` column each.
    forced: Vec<usize>,
    /// Whether the ground moves, read out of `w` by `displacing`.
    ground: bool,
    displacing: Vec<f64>,
    /// The speed jumps `M⁻¹ e_i` (impulses) and `M⁻¹ C r` (ground steps).
    kicks: Vec<DVector<f64>>,
    /// Sorted by time; none after the final time.
    events: Vec<(f64, Action)>,
    /// The offset in `w` of each hold's (value, slope) pair, and the hold.
    holds: Vec<(usize, &'a Hold<'a>)>,
}

/// The sampled columns of a response.
struct Outputs {
    coordinates: Vec<Vec<f64>>,
    speeds: Vec<Vec<f64>>,
    accelerations: Vec<Vec<f64>>,
    /// One per forced coordinate.
    forces: Vec<Vec<f64>>,
    /// The ground displacement y, empty without ground motion.
    ground: Vec<f64>,
}

/// The exact response of `model` to `forcing` (and `ground`), from its current state.
///
/// Every step is exact for the augmented system; the two paths differ only in speed:
/// without holds and with every event on a sample, the samples are blocked readouts,
/// otherwise the grid is stepped one transition at a time.
fn respond(
    model: &Model,
    forcing: &[(&str, &Forcing)],
    ground: Option<&GroundMotion>,
    sampling: Sampling,
    strategy: Strategy,
) -> Result<Trajectory> {
    let p = model.parameters();
    let n = p.count(Group::Coordinate);
    if n == 0 {
        return Err(Error::NoCoordinates);
    }
    let matrices = model.canonical_matrices()?;
    let span = Span::new(&sampling)?;
    let targets = gather_targets(p, &matrices, forcing, ground)?;
    let forced = forced_coordinates(n, &targets);
    check_column_names(p, &forced)?;
    let extra_columns = forced.len() + usize::from(ground.is_some());
    sampling.check_size(column_count(p) + extra_columns)?;

    let twice = ground.is_some_and(|g| g.acceleration);
    let generators: Vec<Generator<'_>> = targets
        .iter()
        .map(|(target, coordinate, f)| {
            let g = realize(f, coordinate, p, span.t0, span.tol)?;
            Ok(match target {
                Target::Ground { .. } if twice => integrate_twice(g),
                _ => g,
            })
        })
        .collect::<Result<_>>()?;
    let a = matrices.state_matrix();
    let aug = Augmented::new(&matrices, &a, &targets, &generators, forced, &span);
    let w = initial_state(p, &generators, aug.a_aug.ncols());
    let subdivisions = hold_subdivisions(&targets, &a, &span)?;
    let subdivisions = refine_for_closures(&aug, &span, p, subdivisions)?;
    let grid = step_grid(&span, subdivisions, &aug);
    let outputs = if aug.holds.is_empty() && grid.len() == span.times.len() {
        blocked_readout(&aug, w, &span, strategy)
    } else {
        step_by_step(&aug, w, &span, &grid, subdivisions, p)?
    };
    assemble_columns(p, span.times, outputs, &aug.forced, aug.ground)
}

/// Where each input pushes, checked: the forces on coordinates, then the ground.
fn gather_targets<'f>(
    p: &Parameters,
    matrices: &CanonicalMatrices,
    forcing: &[(&'f str, &'f Forcing)],
    ground: Option<&'f GroundMotion>,
) -> Result<Vec<(Target, &'f str, &'f Forcing)>> {
    let n = matrices.dof();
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
                    finite(|| format!("entry {i} of the influence vector"), v)?;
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
    Ok(targets)
}

/// The coordinates some input pushes, in order: a force on them, or a spring or damper
/// to the moving ground.
fn forced_coordinates(n: usize, targets: &[(Target, &str, &Forcing)]) -> Vec<usize> {
    (0..n)
        .filter(|&i| {
            targets.iter().any(|(t, _, _)| match t {
                Target::Coordinate(j) => *j == i,
                Target::Ground { stiffness, damping } => stiffness[i] != 0.0 || damping[i] != 0.0,
            })
        })
        .collect()
}

impl<'a> Augmented<'a> {
    /// Stacks the generators below the system's state matrix `a`, each pushing on its
    /// target through M⁻¹.
    fn new(
        matrices: &CanonicalMatrices,
        a: &DMatrix<f64>,
        targets: &[(Target, &str, &Forcing)],
        generators: &'a [Generator<'a>],
        forced: Vec<usize>,
        span: &Span,
    ) -> Self {
        let n = matrices.dof();
        let size = 2 * n + generators.iter().map(|g| g.c.len()).sum::<usize>();
        let mut a_aug = DMatrix::zeros(size, size);
        a_aug.view_mut((0, 0), (2 * n, 2 * n)).copy_from(a);
        let mut aug = Augmented {
            n,
            a_aug,
            force_rows: DMatrix::zeros(n, size),
            forced,
            ground: targets
                .iter()
                .any(|(t, _, _)| matches!(t, Target::Ground { .. })),
            displacing: vec![0.0; size],
            kicks: Vec::new(),
            events: Vec::new(),
            holds: Vec::new(),
        };
        let minv = matrices.mass_inverse();
        let mut offset = 2 * n;
        for ((target, _, _), g) in targets.iter().zip(generators) {
            aug.add_input(target, g, offset, &minv);
            offset += g.c.len();
        }
        aug.events.retain(|(t, _)| *t <= span.tf + span.tol);
        aug.events.sort_by(|x, y| x.0.total_cmp(&y.0));
        aug
    }

    /// Places generator `g` at `offset`: its dynamics, how its output (and, for the
    /// ground, the output's derivative) accelerates the coordinates, its force readout,
    /// its events and its hold.
    fn add_input(
        &mut self,
        target: &Target,
        g: &'a Generator<'a>,
        offset: usize,
        minv: &DMatrix<f64>,
    ) {
        let (n, d) = (self.n, g.c.len());
        self.a_aug
            .view_mut((offset, offset), (d, d))
            .copy_from(&g.s);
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
        let is_ground = matches!(target, Target::Ground { .. });
        let (acc_y, acc_dy) = (minv * &force_y, minv * &force_dy);
        for (j, (&c, &cs)) in g.c.iter().zip(&cs).enumerate() {
            for r in 0..n {
                self.a_aug[(n + r, offset + j)] += acc_y[r] * c + acc_dy[r] * cs;
                self.force_rows[(r, offset + j)] += force_y[r] * c + force_dy[r] * cs;
            }
            if is_ground {
                self.displacing[offset + j] += c;
            }
        }
        for (time, z) in &g.sets {
            self.events.push((*time, Action::Set(offset, z.clone())));
        }
        // A force impulse kicks through M^-1 e_i; a ground step through M^-1 C r.
        if !g.impulses.is_empty() {
            self.kicks.push(acc_y);
            for &(time, j) in &g.impulses {
                self.events
                    .push((time, Action::Kick(self.kicks.len() - 1, j)));
            }
        }
        if is_ground && !g.jumps.is_empty() {
            self.kicks.push(acc_dy);
            for &(time, jump) in &g.jumps {
                self.events
                    .push((time, Action::Kick(self.kicks.len() - 1, jump)));
            }
        }
        if let Some(hold) = &g.hold {
            self.holds.push((offset + g.hold_offset, hold));
        }
    }
}

/// The augmented state at the initial time: the current coordinates and speeds, then
/// each generator's state.
fn initial_state(p: &Parameters, generators: &[Generator<'_>], size: usize) -> Vec<f64> {
    let n = p.count(Group::Coordinate);
    let (x0, v0) = p.state_values();
    let mut w = vec![0.0; size];
    w[..n].copy_from_slice(&x0);
    w[n..2 * n].copy_from_slice(&v0);
    let mut offset = 2 * n;
    for g in generators {
        w[offset..offset + g.z0.len()].copy_from_slice(&g.z0);
        offset += g.c.len();
    }
    w
}

/// How many steps each sample step is cut into for the holds of closures: at least
/// [`HOLD_POINTS_PER_PERIOD`] per shortest period (declared, or the system's fastest).
fn hold_subdivisions(
    targets: &[(Target, &str, &Forcing)],
    a: &DMatrix<f64>,
    span: &Span,
) -> Result<usize> {
    let samples = span.times.len();
    let closure_period = targets
        .iter()
        .filter_map(|(_, _, f)| match &f.kind {
            Kind::Function {
                shortest_period, ..
            } => Some(shortest_period.unwrap_or(f64::INFINITY)),
            _ => None,
        })
        .reduce(f64::min);
    Ok(match closure_period {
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
            let m = (span.h_out * HOLD_POINTS_PER_PERIOD / period)
                .ceil()
                .max(1.0);
            let declared = period < f64::INFINITY
                && period <= 2.0 * std::f64::consts::PI / fastest.max(f64::MIN_POSITIVE);
            if m * samples as f64 > MAX_CELLS && declared {
                return Err(Error::DeclaredPeriodTooShort {
                    period,
                    points: m * samples as f64,
                });
            }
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
    })
}

/// The largest first-order-hold error accepted at the midpoints of the hold grid, as a
/// fraction of the closure's largest value: a sinusoid held at 20 points per period
/// (`(w h)^2 / 8` with `w h = 2 pi / 20`).
const HOLD_TOLERANCE: f64 = 0.0124;
/// How many times the hold grid may be halved for a closure before it is refused.
const MAX_REFINEMENTS: usize = 8;

/// Halves the hold grid until every closure's first-order hold is within
/// [`HOLD_TOLERANCE`] of its largest value at the midpoints of the grid, so a closure
/// faster than the system's own periods is resolved too; a closure that still is not
/// after [`MAX_REFINEMENTS`] halvings (a jump, or content far faster) is refused.
fn refine_for_closures(
    aug: &Augmented<'_>,
    span: &Span,
    p: &Parameters,
    mut subdivisions: usize,
) -> Result<usize> {
    let closures: Vec<&Hold<'_>> = aug
        .holds
        .iter()
        .map(|(_, hold)| *hold)
        .filter(|hold| matches!(hold, Hold::Closure { .. }))
        .collect();
    let samples = span.times.len();
    if closures.is_empty() || samples < 2 {
        return Ok(subdivisions);
    }
    let (q0, u0) = p.state_values();
    let mut evaluator = Evaluator {
        p,
        q0,
        u0,
        measurements: vec![0.0; p.count(Group::Measurement)],
        scratch: Vec::new(),
        args: Vec::new(),
    };
    for refinement in 0..=MAX_REFINEMENTS {
        let steps = subdivisions * (samples - 1);
        let h = (span.tf - span.t0) / steps as f64;
        let mut worst: Option<(&str, f64, f64)> = None;
        for hold in &closures {
            let Hold::Closure { coordinate, .. } = hold else {
                continue;
            };
            let (mut largest, mut error, mut at) = (0.0_f64, 0.0_f64, span.t0);
            let mut left = evaluator.value(hold, span.t0)?;
            for j in 0..steps {
                let t = span.t0 + j as f64 * h;
                let right = evaluator.value(hold, t + h)?;
                let mid = evaluator.value(hold, t + 0.5 * h)?;
                largest = largest.max(left.abs()).max(mid.abs());
                let e = (mid - 0.5 * (left + right)).abs();
                if e > error {
                    (error, at) = (e, t + 0.5 * h);
                }
                left = right;
            }
            if error > HOLD_TOLERANCE * largest {
                worst = Some((coordinate, error / largest, at));
            }
        }
        let Some((coordinate, ratio, at)) = worst else {
            return Ok(subdivisions);
        };
        let next = 2 * subdivisions;
        if refinement == MAX_REFINEMENTS || (next * samples) as f64 > MAX_CELLS {
            return Err(Error::ForcingTooFast {
                coordinate: coordinate.to_string(),
                ratio,
                time: at,
                step: h,
            });
        }
        subdivisions = next;
    }
    Ok(subdivisions)
}

/// The step boundaries, each with its sample index if it is a sample: the samples, the
/// hold points between them, the events and the data times of sampled inputs, merged
/// where closer than the tolerance (a sample absorbing the others).
fn step_grid(span: &Span, subdivisions: usize, aug: &Augmented<'_>) -> Vec<(f64, Option<usize>)> {
    let (times, samples, tol) = (&span.times, span.times.len(), span.tol);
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
    let mut extra: Vec<f64> = aug
        .events
        .iter()
        .map(|(t, _)| *t)
        .filter(|&t| t > span.t0 + tol)
        .collect();
    for (_, hold) in &aug.holds {
        if let Hold::Samples(data_times, _) = hold {
            extra.extend(
                data_times
                    .iter()
                    .filter(|&&t| t > span.t0 + tol && t < span.tf - tol),
            );
        }
    }
    if extra.is_empty() {
        return grid;
    }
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
    merged
}

/// The outputs when every step is a sample step and every event falls on a sample:
/// between events the augmented system is autonomous on a uniform grid, so every output
/// is a readout of one blocked transition (see `exact::transition_readout`), restarted
/// from the exact state after each event.
fn blocked_readout(
    aug: &Augmented<'_>,
    mut w: Vec<f64>,
    span: &Span,
    strategy: Strategy,
) -> Outputs {
    let (n, size, samples, tol) = (aug.n, aug.a_aug.ncols(), span.times.len(), span.tol);
    let f = aug.forced.len();
    let g = usize::from(aug.ground);
    let mut readout = DMatrix::zeros(3 * n + f + g, size);
    readout
        .view_mut((0, 0), (2 * n, 2 * n))
        .fill_with_identity();
    readout
        .view_mut((2 * n, 0), (n, size))
        .copy_from(&aug.a_aug.rows(n, n));
    for (r, &i) in aug.forced.iter().enumerate() {
        readout.row_mut(3 * n + r).copy_from(&aug.force_rows.row(i));
    }
    if g == 1 {
        for (c, &d) in aug.displacing.iter().enumerate() {
            readout[(3 * n + f, c)] = d;
        }
    }
    let rows = readout.nrows();
    let blocked = Transition::new(aug.a_aug.clone(), readout, span.h_out, samples, strategy);
    let mut outputs: Vec<Vec<f64>> = (0..rows).map(|_| Vec::with_capacity(samples)).collect();
    let (mut start, mut pending) = (0, 0);
    while start < samples {
        while pending < aug.events.len() && aug.events[pending].0 <= span.times[start] + tol {
            apply(&aug.events[pending].1, &aug.kicks, n, &mut w);
            pending += 1;
        }
        let end = match aug.events.get(pending) {
            Some(&(time, _)) => span.times.partition_point(|&t| t + tol < time),
            None => samples,
        }
        .max(start + 1);
        w = blocked.run(&w, &mut outputs, end - start);
        start = end;
    }
    let ground = if g == 1 {
        outputs.pop().unwrap_or_default()
    } else {
        Vec::new()
    };
    let forces = outputs.split_off(3 * n);
    let accelerations = outputs.split_off(2 * n);
    let speeds = outputs.split_off(n);
    Outputs {
        coordinates: outputs,
        speeds,
        accelerations,
        forces,
        ground,
    }
}

/// The outputs stepped through `grid` one transition at a time, applying the events and
/// refreshing each hold's (value, slope) at every step boundary.
fn step_by_step(
    aug: &Augmented<'_>,
    mut w: Vec<f64>,
    span: &Span,
    grid: &[(f64, Option<usize>)],
    subdivisions: usize,
    p: &Parameters,
) -> Result<Outputs> {
    let (n, size, samples, tol) = (aug.n, aug.a_aug.ncols(), span.times.len(), span.tol);
    let (x0, v0) = p.state_values();
    let mut evaluator = Evaluator {
        p,
        q0: x0,
        u0: v0,
        measurements: vec![0.0; p.count(Group::Measurement)],
        scratch: Vec::new(),
        args: Vec::new(),
    };
    let mut hold_values: Vec<f64> = aug
        .holds
        .iter()
        .map(|(_, h)| evaluator.value(h, grid[0].0))
        .collect::<Result<_>>()?;
    let mut out = Outputs::reserved(n, aug.forced.len(), aug.ground, samples);
    let row_major = |m: DMatrix<f64>| m.transpose().as_slice().to_vec();
    let acc_rows = row_major(aug.a_aug.rows(n, n).into_owned());
    let force_rows = row_major(DMatrix::from_fn(aug.forced.len(), size, |r, c| {
        aug.force_rows[(aug.forced[r], c)]
    }));
    let resolution = (span.h_out / subdivisions as f64).max(f64::MIN_POSITIVE) * 1e-10;
    let mut transitions = Transitions::new(&aug.a_aug, resolution);
    let mut next = vec![0.0; size];
    let mut acc = vec![0.0; n];
    let mut force = vec![0.0; aug.forced.len()];
    let mut pending = 0;
    for j in 0..grid.len() {
        let (t, output) = grid[j];
        if j > 0 {
            matvec(transitions.get(t - grid[j - 1].0), &w, &mut next);
            std::mem::swap(&mut w, &mut next);
        }
        while pending < aug.events.len() && aug.events[pending].0 <= t + tol {
            apply(&aug.events[pending].1, &aug.kicks, n, &mut w);
            pending += 1;
        }
        if let Some(&(t_next, _)) = grid.get(j + 1) {
            for (h, (o, hold)) in aug.holds.iter().enumerate() {
                let now = hold_values[h];
                let then = evaluator.value(hold, t_next)?;
                w[*o] = now;
                w[o + 1] = (then - now) / (t_next - t);
                hold_values[h] = then;
            }
        } else {
            for (h, (o, _)) in aug.holds.iter().enumerate() {
                w[*o] = hold_values[h];
            }
        }
        if output.is_some() {
            matvec(&acc_rows, &w, &mut acc);
            matvec(&force_rows, &w, &mut force);
            out.record(aug, &w, &acc, &force);
        }
    }
    Ok(out)
}

impl Outputs {
    /// Empty columns with room for `samples` values each.
    fn reserved(n: usize, forced: usize, ground: bool, samples: usize) -> Self {
        // Built one by one: `vec![v; n]` clones `v`, and a clone does not keep its capacity.
        let reserved = |count: usize| -> Vec<Vec<f64>> {
            (0..count).map(|_| Vec::with_capacity(samples)).collect()
        };
        Outputs {
            coordinates: reserved(n),
            speeds: reserved(n),
            accelerations: reserved(n),
            forces: reserved(forced),
            ground: Vec::with_capacity(if ground { samples } else { 0 }),
        }
    }

    /// Appends one sample: the state `w`, the accelerations `acc` and forces `force`
    /// read out of it, and the ground displacement.
    fn record(&mut self, aug: &Augmented<'_>, w: &[f64], acc: &[f64], force: &[f64]) {
        let n = aug.n;
        for i in 0..n {
            self.coordinates[i].push(w[i]);
            self.speeds[i].push(w[n + i]);
            self.accelerations[i].push(acc[i]);
        }
        for (column, &f) in self.forces.iter_mut().zip(force) {
            column.push(f);
        }
        if aug.ground {
            self.ground.push(
                aug.displacing
                    .iter()
                    .zip(w.iter())
                    .map(|(d, x)| d * x)
                    .sum(),
            );
        }
    }
}

/// Refuses a measurement named like a forcing column of this response
/// (`forcing_function_<coordinate>`), before anything is computed.
fn check_column_names(p: &Parameters, forced: &[usize]) -> Result<()> {
    for &i in forced {
        let coordinate = p.names(Group::Coordinate).nth(i).unwrap_or_default();
        let column = format!("forcing_function_{coordinate}");
        if let Some((Group::Measurement, _)) = p.find(&column) {
            return Err(Error::MeasurementNamedLikeForcing {
                measurement: column,
                coordinate: coordinate.to_string(),
            });
        }
    }
    Ok(())
}

/// The trajectory: the state columns and measurements, then `forcing_function_<name>`
/// per forced coordinate and `displacing_function` for the ground.
fn assemble_columns(
    p: &Parameters,
    times: Vec<f64>,
    out: Outputs,
    forced: &[usize],
    ground: bool,
) -> Result<Trajectory> {
    let names: Vec<String> = p.names(Group::Coordinate).map(str::to_string).collect();
    let mut table = assemble(
        p,
        StateHistory {
            times,
            coordinates: out.coordinates,
            speeds: out.speeds,
            accelerations: out.accelerations,
        },
    )?;
    for (column, &i) in out.forces.into_iter().zip(forced) {
        table.push_column(&format!("forcing_function_{}", names[i]), None, column)?;
    }
    if ground {
        let unit = p.coordinate_unit(0);
        table.push_column("displacing_function", unit.as_deref(), out.ground)?;
    }
    Ok(table)
}
