//! Random sequences of the public setters, attachments, removals and responses on every
//! family of system (hand-built single and multi DoF, linear and nonlinear, and
//! built-ins), with names drawn from a small pool (existing names, typos, names of other
//! groups, new and invalid names) and values including NaN, infinities, 0 and negatives.
//!
//! Asserted: nothing panics (every call returns Ok or Err), and a call that returns Err
//! leaves the system as it was (its printed form, attached forcing, latest result and
//! solver).

use std::sync::Arc;

use proptest::prelude::*;
use resonance::prelude::*;
use resonance::systems::{four_story_building, mass_spring_damper, nonlinear_clock_pendulum};
use resonance::Slot;

// ---------------------------------------------------------------------------------------
// Inputs.
// ---------------------------------------------------------------------------------------

/// Names of every starting system, typos of them, new names and invalid ones.
const NAMES: &[&str] = &[
    // Hand-built systems.
    "m",
    "c",
    "k",
    "g",
    "l",
    "x",
    "v",
    "x1",
    "v1",
    "x2",
    "v2",
    "theta",
    "omega",
    "a",
    "wa",
    "b",
    "wb",
    "KE",
    // Built-ins.
    "mass",
    "damping",
    "stiffness",
    "position",
    "velocity",
    "m1",
    "k4",
    "x4",
    "v4",
    "angle",
    "angle_vel",
    "coeff_of_friction",
    "bob_mass",
    "total_energy",
    // Typos and case changes.
    "dampng",
    "K",
    "X1",
    "thet",
    "omeg",
    "positon",
    // New names.
    "z",
    "vz",
    "q",
    "new",
    // Special or invalid.
    "time",
    "Time",
    "",
    "1x",
    "a b",
    "x__hist",
    "position__hist",
    "theta__futr",
    "sin",
];

/// A name of the system's own most of the time, else any name of the pool.
fn name(own: Pool) -> BoxedStrategy<&'static str> {
    prop_oneof![2 => prop::sample::select(own), 1 => prop::sample::select(NAMES)].boxed()
}

type Pool = &'static [&'static str];

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..10.0f64,
        3 => 0.1..20.0f64,
        1 => Just(0.0),
        1 => Just(-1.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e300),
        1 => Just(1e-300),
    ]
}

fn values(max: usize) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(value(), 0..=max)
}

/// A short grid, or a bad one.
#[derive(Clone, Copy, Debug)]
struct Grid {
    initial: f64,
    last: f64,
    rate: f64,
}

impl Grid {
    fn sampling(self) -> Sampling {
        Sampling::until(self.last)
            .starting_at(self.initial)
            .at_rate(self.rate)
    }
}

fn grid() -> BoxedStrategy<Grid> {
    let initial =
        prop_oneof![6 => Just(0.0), 1 => Just(0.01), 1 => Just(-0.02), 1 => Just(f64::NAN)];
    let last = prop_oneof![
        8 => Just(0.05),
        1 => Just(0.0),
        1 => Just(0.02),
        1 => Just(-0.05),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
    ];
    let rate = prop_oneof![
        8 => Just(100.0),
        1 => Just(40.0),
        1 => Just(0.0),
        1 => Just(-100.0),
        1 => Just(f64::NAN),
        1 => Just(1e300),
    ];
    (initial, last, rate)
        .prop_map(|(initial, last, rate)| Grid {
            initial,
            last,
            rate,
        })
        .boxed()
}

#[derive(Clone, Debug)]
enum ForcingSpec {
    Constant(f64),
    Polynomial(Vec<f64>),
    Step(f64, f64),
    Ramp(f64, f64),
    Impulse(f64, f64),
    Sampled(Vec<f64>, Vec<f64>),
    Function(&'static str, Option<f64>),
    Sine(f64, f64),
    Cosine(f64, f64),
    Sinusoid(f64, f64, f64),
    Fourier(f64, Vec<f64>, Vec<f64>, f64),
}

fn forcing_spec(own: Pool) -> BoxedStrategy<ForcingSpec> {
    prop_oneof![
        value().prop_map(ForcingSpec::Constant),
        values(3).prop_map(ForcingSpec::Polynomial),
        (value(), value()).prop_map(|(a, t)| ForcingSpec::Step(a, t)),
        (value(), value()).prop_map(|(a, t)| ForcingSpec::Ramp(a, t)),
        (value(), value()).prop_map(|(a, t)| ForcingSpec::Impulse(a, t)),
        (values(3), values(3)).prop_map(|(t, v)| ForcingSpec::Sampled(t, v)),
        (name(own), prop::option::of(value())).prop_map(|(n, p)| ForcingSpec::Function(n, p)),
        (value(), value()).prop_map(|(a, w)| ForcingSpec::Sine(a, w)),
        (value(), value()).prop_map(|(a, w)| ForcingSpec::Cosine(a, w)),
        (value(), value(), value()).prop_map(|(a, w, l)| ForcingSpec::Sinusoid(a, w, l)),
        (value(), values(2), values(2), value())
            .prop_map(|(a0, a, b, w)| ForcingSpec::Fourier(a0, a, b, w)),
    ]
    .boxed()
}

/// The forcing, scaled by `scale` when given.
fn forcing(spec: &ForcingSpec, scale: Option<f64>) -> Forcing {
    let f = match spec.clone() {
        ForcingSpec::Constant(v) => Forcing::constant(v),
        ForcingSpec::Polynomial(c) => Forcing::polynomial(c),
        ForcingSpec::Step(a, t) => Forcing::step(a, t),
        ForcingSpec::Ramp(a, t) => Forcing::ramp(a, t),
        ForcingSpec::Impulse(a, t) => Forcing::impulse(a, t),
        ForcingSpec::Sampled(t, v) => Forcing::sampled(t, v),
        ForcingSpec::Function(n, period) => {
            let f = Forcing::function(by_name([n, "time"], |[a, t]| a * t.sin()));
            match period {
                Some(p) => f.with_shortest_period(p),
                None => f,
            }
        }
        ForcingSpec::Sine(amplitude, frequency) => Sine {
            amplitude,
            frequency,
        }
        .into(),
        ForcingSpec::Cosine(amplitude, frequency) => Cosine {
            amplitude,
            frequency,
        }
        .into(),
        ForcingSpec::Sinusoid(amplitude, frequency, lag) => Sinusoid {
            amplitude,
            frequency,
            lag,
        }
        .into(),
        ForcingSpec::Fourier(a0, a, b, frequency) => Fourier {
            a0,
            a,
            b,
            frequency,
        }
        .into(),
    };
    match scale {
        Some(s) => f.scaled(s),
        None => f,
    }
}

#[derive(Clone, Debug)]
enum ActionSpec {
    Record,
    Stop,
    Reflect(&'static str, f64),
    Switch(&'static str, f64),
    Jump(&'static str, &'static str),
}

fn action_spec(own: Pool) -> BoxedStrategy<ActionSpec> {
    prop_oneof![
        Just(ActionSpec::Record),
        Just(ActionSpec::Stop),
        (
            name(own),
            prop_oneof![Just(0.8), Just(1.0), Just(0.0), value()]
        )
            .prop_map(|(s, r)| ActionSpec::Reflect(s, r)),
        (name(own), value()).prop_map(|(c, v)| ActionSpec::Switch(c, v)),
        (name(own), name(own)).prop_map(|(t, a)| ActionSpec::Jump(t, a)),
    ]
    .boxed()
}

fn action(spec: &ActionSpec) -> EventAction {
    match *spec {
        ActionSpec::Record => EventAction::record(),
        ActionSpec::Stop => EventAction::stop(),
        ActionSpec::Reflect(s, r) => EventAction::reflect(s, r),
        ActionSpec::Switch(c, v) => EventAction::switch(c, v),
        ActionSpec::Jump(t, a) => EventAction::jump([t], by_name([a], |[x]| [-x])),
    }
}

#[derive(Clone, Debug)]
enum Response {
    Free(Grid),
    Forced(Grid),
    Ground(ForcingSpec, Option<Vec<f64>>, bool, Grid),
    Receptance(Vec<f64>),
    UndampedModes,
    DampedModes,
    Modal(Grid),
    StateMatrix,
    #[cfg_attr(not(feature = "plot"), allow(dead_code))]
    Bode(&'static str, &'static str),
    Sinusoidal(f64, f64, Grid),
    Periodic(f64, Vec<f64>, Vec<f64>, f64, Grid),
    Harmonics(Vec<(f64, f64, f64)>, Grid),
    Unbalance(f64, f64, f64, Grid),
    Base(f64, f64, Grid),
    PeriodicBase(f64, Vec<f64>, Vec<f64>, f64, Grid),
    Frf(Vec<f64>, f64),
    Transmissibility(Vec<f64>),
    UnbalanceFrf(Vec<f64>, f64, f64),
    Scalars,
    #[cfg_attr(not(feature = "plot"), allow(dead_code))]
    FrequencyResponsePlot(f64),
    Period(f64),
    Derivatives(f64),
    Equilibrium,
    Linearize(Vec<f64>),
    Read(&'static str),
}

fn response(own: Pool) -> BoxedStrategy<Response> {
    let linear = prop_oneof![
        grid().prop_map(Response::Free),
        grid().prop_map(Response::Forced),
        (
            forcing_spec(own),
            prop::option::of(values(3)),
            any::<bool>(),
            grid()
        )
            .prop_map(|(f, r, a, g)| Response::Ground(f, r, a, g)),
        values(3).prop_map(Response::Receptance),
        Just(Response::UndampedModes),
        Just(Response::DampedModes),
        grid().prop_map(Response::Modal),
        Just(Response::StateMatrix),
        (name(own), name(own)).prop_map(|(o, i)| Response::Bode(o, i)),
    ];
    let single = prop_oneof![
        (value(), value(), grid()).prop_map(|(a, w, g)| Response::Sinusoidal(a, w, g)),
        (value(), values(2), values(2), value(), grid())
            .prop_map(|(a0, a, b, w, g)| Response::Periodic(a0, a, b, w, g)),
        (
            prop::collection::vec((value(), value(), value()), 0..3),
            grid()
        )
            .prop_map(|(h, g)| Response::Harmonics(h, g)),
        (value(), value(), value(), grid())
            .prop_map(|(m, e, w, g)| Response::Unbalance(m, e, w, g)),
        (value(), value(), grid()).prop_map(|(y, w, g)| Response::Base(y, w, g)),
        (value(), values(2), values(2), value(), grid())
            .prop_map(|(a0, a, b, w, g)| Response::PeriodicBase(a0, a, b, w, g)),
        (values(3), value()).prop_map(|(w, a)| Response::Frf(w, a)),
        values(3).prop_map(Response::Transmissibility),
        (values(3), value(), value()).prop_map(|(w, m, e)| Response::UnbalanceFrf(w, m, e)),
        Just(Response::Scalars),
        value().prop_map(Response::FrequencyResponsePlot),
    ];
    let nonlinear = prop_oneof![
        prop_oneof![
            4 => Just(0.05),
            1 => Just(0.3),
            1 => Just(0.0),
            1 => Just(-1.0),
            1 => Just(f64::NAN),
            1 => Just(f64::INFINITY),
        ]
        .prop_map(Response::Period),
        value().prop_map(Response::Derivatives),
        Just(Response::Equilibrium),
        values(3).prop_map(Response::Linearize),
    ];
    prop_oneof![
        3 => linear,
        3 => single,
        2 => nonlinear,
        1 => name(own).prop_map(Response::Read),
    ]
    .boxed()
}

#[derive(Clone, Debug)]
enum Op {
    AddConstant(&'static str, f64),
    SetConstant(&'static str, f64),
    SetCoordinate(&'static str, f64),
    SetSpeed(&'static str, f64),
    AddCoordinate(&'static str, f64, &'static str, f64),
    SetUnit(&'static str),
    Remove(&'static str),
    SetBySlot(&'static str, f64),
    SetByIndex(u8, usize, f64),
    Measurement(&'static str, [&'static str; 2], u8),
    Coefficients([&'static str; 3], u8),
    Matrices([&'static str; 2], usize, u8),
    Equations([&'static str; 3], bool),
    MassEquations([&'static str; 2], bool),
    Friction(&'static str, &'static str, bool),
    Event(&'static str, &'static str, u8, ActionSpec),
    AddForcing(&'static str, ForcingSpec, Option<f64>),
    ClearForcing,
    Drawing([&'static str; 2]),
    Draw(Option<f64>),
    Solver(u8, f64, usize, usize),
    Respond(Response),
}

fn op(own: Pool) -> BoxedStrategy<Op> {
    let names = prop_oneof![
        (name(own), value()).prop_map(|(n, v)| Op::AddConstant(n, v)),
        (name(own), value()).prop_map(|(n, v)| Op::SetConstant(n, v)),
        (name(own), value()).prop_map(|(n, v)| Op::SetCoordinate(n, v)),
        (name(own), value()).prop_map(|(n, v)| Op::SetSpeed(n, v)),
        (name(own), value(), name(own), value())
            .prop_map(|(c, x, s, v)| Op::AddCoordinate(c, x, s, v)),
        name(own).prop_map(Op::SetUnit),
        name(own).prop_map(Op::Remove),
        (name(own), value()).prop_map(|(n, v)| Op::SetBySlot(n, v)),
        (0..5u8, 0..4usize, value()).prop_map(|(g, i, v)| Op::SetByIndex(g, i, v)),
    ];
    let attachments = prop_oneof![
        (name(own), [name(own), name(own)], 0..3u8).prop_map(|(n, a, k)| Op::Measurement(n, a, k)),
        ([name(own), name(own), name(own)], 0..3u8).prop_map(|(a, k)| Op::Coefficients(a, k)),
        ([name(own), name(own)], 0..4usize, 0..3u8).prop_map(|(a, n, k)| Op::Matrices(a, n, k)),
        ([name(own), name(own), name(own)], any::<bool>()).prop_map(|(a, f)| Op::Equations(a, f)),
        ([name(own), name(own)], any::<bool>()).prop_map(|(a, t)| Op::MassEquations(a, t)),
        (name(own), name(own), any::<bool>()).prop_map(|(s, l, t)| Op::Friction(s, l, t)),
        (name(own), name(own), 0..3u8, action_spec(own))
            .prop_map(|(n, a, d, x)| Op::Event(n, a, d, x)),
        (name(own), forcing_spec(own), prop::option::of(value()))
            .prop_map(|(c, f, s)| Op::AddForcing(c, f, s)),
        Just(Op::ClearForcing),
        [name(own), name(own)].prop_map(Op::Drawing),
        prop::option::of(value()).prop_map(Op::Draw),
        (
            0..5u8,
            prop_oneof![Just(1e-8), Just(1e-3), value()],
            prop_oneof![Just(0usize), Just(1), Just(50), Just(2000)],
            0..4usize
        )
            .prop_map(|(m, r, s, k)| Op::Solver(m, r, s, k)),
    ];
    prop_oneof![
        4 => names,
        4 => attachments,
        3 => response(own).prop_map(Op::Respond),
    ]
    .boxed()
}

#[derive(Clone, Copy, Debug)]
enum Start {
    LinearOne,
    LinearMany,
    NonLinearOne,
    NonLinearMany,
    MassSpringDamper,
    Building,
    ClockPendulum,
}

/// The names each starting system has, some of its measurements included.
fn own_names(start: Start) -> Pool {
    match start {
        Start::LinearOne => &["m", "c", "k", "x", "v"],
        Start::LinearMany => &["m", "k", "x1", "v1", "x2", "v2"],
        Start::NonLinearOne => &["g", "l", "theta", "omega"],
        Start::NonLinearMany => &["g", "l", "k", "a", "wa", "b", "wb", "KE"],
        Start::MassSpringDamper => &["mass", "damping", "stiffness", "position", "velocity"],
        Start::Building => &["m1", "k4", "x1", "x4", "v1", "v4"],
        Start::ClockPendulum => &[
            "bob_mass",
            "coeff_of_friction",
            "joint_clamp_force",
            "angle",
            "angle_vel",
            "total_energy",
        ],
    }
}

// ---------------------------------------------------------------------------------------
// Systems.
// ---------------------------------------------------------------------------------------

enum Sys {
    LinearOne(SingleDoFLinearSystem),
    LinearMany(MultiDoFLinearSystem),
    NonLinearOne(SingleDoFNonLinearSystem),
    NonLinearMany(MultiDoFNonLinearSystem),
}

/// A bound on the integration work, so that a random stiff system fails fast.
fn quick_solver() -> Solver {
    Solver::default().max_steps(5000)
}

fn build(start: Start) -> Result<Sys, Error> {
    Ok(match start {
        Start::LinearOne => {
            let mut s = SingleDoFLinearSystem::new();
            s.add_constant("m", 1.0)?;
            s.add_constant("c", 0.1)?;
            s.add_constant("k", 100.0)?;
            s.add_coordinate_with_speed("x", 0.1, "v", 0.0)?;
            s.set_canonical_coefficients(by_name(["m", "c", "k"], |[m, c, k]| (m, c, k)))?;
            Sys::LinearOne(s)
        }
        Start::LinearMany => {
            let mut s = MultiDoFLinearSystem::new();
            s.add_constant("m", 1.0)?;
            s.add_constant("k", 10.0)?;
            s.add_coordinate_with_speed("x1", 0.1, "v1", 0.0)?;
            s.add_coordinate_with_speed("x2", 0.0, "v2", 0.1)?;
            s.set_canonical_matrices(by_name(["m", "k"], |[m, k]| {
                (
                    DMatrix::from_diagonal_element(2, 2, m),
                    DMatrix::zeros(2, 2),
                    dmatrix![2.0 * k, -k; -k, k],
                )
            }))?;
            Sys::LinearMany(s)
        }
        Start::NonLinearOne => {
            let mut s = SingleDoFNonLinearSystem::new();
            s.add_constant("g", 9.81)?;
            s.add_constant("l", 1.0)?;
            s.add_coordinate_with_speed("theta", 0.1, "omega", 0.0)?;
            s.set_equations(by_name(["g", "l", "theta", "omega"], |[g, l, th, om]| {
                [om, -g / l * th.sin()]
            }))?;
            s.set_solver(quick_solver())?;
            Sys::NonLinearOne(s)
        }
        Start::NonLinearMany => {
            let mut s = MultiDoFNonLinearSystem::new();
            s.add_constant("g", 9.81)?;
            s.add_constant("l", 1.0)?;
            s.add_constant("k", 2.0)?;
            s.add_coordinate_with_speed("a", 0.2, "wa", 0.0)?;
            s.add_coordinate_with_speed("b", 0.0, "wb", 0.0)?;
            s.set_mass_matrix_equations(by_name(["g", "l", "k", "a", "b"], |[g, l, k, a, b]| {
                let spring = k * l * l * (b.sin() - a.sin());
                (
                    [[l * l, 0.0], [0.0, l * l]],
                    [
                        -g * l * a.sin() + spring * a.cos(),
                        -g * l * b.sin() - spring * b.cos(),
                    ],
                )
            }))?;
            s.add_measurement(
                "KE",
                by_name(["l", "wa", "wb"], |[l, wa, wb]| {
                    l * l * (wa * wa + wb * wb) / 2.0
                }),
            )?;
            s.set_solver(quick_solver())?;
            Sys::NonLinearMany(s)
        }
        Start::MassSpringDamper => Sys::LinearOne(mass_spring_damper()),
        Start::Building => Sys::LinearMany(four_story_building()),
        Start::ClockPendulum => {
            let mut s = nonlinear_clock_pendulum();
            s.set_coordinate("angle", 0.1)?;
            s.set_solver(quick_solver())?;
            Sys::NonLinearOne(s)
        }
    })
}

type R = Result<(), Error>;

fn ok<T>(r: Result<T, Error>) -> R {
    r.map(|_| ())
}

/// A trajectory's table, written out, to exercise the CSV writer on what came back.
fn tabled(r: Result<Arc<Trajectory>, Error>) -> R {
    let t = r?;
    let csv = t.to_csv_string()?;
    assert!(
        csv.lines().count() == t.len() + 1,
        "one header and one line per sample"
    );
    Ok(())
}

/// What every system does: names, measurements, drawings, slots, reading.
fn common<S: System + ConfigurationDrawing>(s: &mut S, op: &Op) -> Option<R> {
    Some(match *op {
        Op::AddConstant(n, v) => s.add_constant(n, v),
        Op::SetConstant(n, v) => s.set_constant(n, v),
        Op::SetCoordinate(n, v) => s.set_coordinate(n, v),
        Op::SetSpeed(n, v) => s.set_speed(n, v),
        Op::AddCoordinate(c, x, sp, v) => s.add_coordinate_with_speed(c, x, sp, v),
        Op::SetUnit(n) => s.set_unit(n, "kg"),
        Op::Remove(n) => s.remove(n),
        Op::SetBySlot(n, v) => match s.model().slot(n) {
            Ok(slot) => s.model_mut().set_value(slot, v),
            Err(e) => Err(e),
        },
        Op::SetByIndex(g, i, v) => {
            let slot = match g {
                0 => Slot::Constant(i),
                1 => Slot::Coordinate(i),
                2 => Slot::Speed(i),
                3 => Slot::Measurement(i),
                _ => Slot::Time,
            };
            // Read, then write.
            let _ = s.model().value(slot);
            s.model_mut().set_value(slot, v)
        }
        Op::Measurement(n, [a, b], kind) => match kind {
            0 => s.add_measurement(n, by_name([a, b], |[a, b]| a + b)),
            1 => s.add_measurement(n, by_name([a, b], |[a, b]| a / b)),
            _ => s.add_measurement(n, by_name([a], |[a]| a.sqrt())),
        },
        Op::Drawing([a, b]) => {
            s.set_configuration_drawing(drawing_by_name([a, b], |[x, y], canvas| {
                canvas.line((*x, *y), (0.0, 1.0));
                canvas.text((x.values().len() as f64, 0.0), format!("{}", y.value()));
            }))
        }
        Op::Draw(None) => ok(s.configuration_drawing()),
        Op::Draw(Some(t)) => ok(s.configuration_drawing_at(t)),
        Op::Respond(Response::Free(g)) => tabled(s.free_response_on(g.sampling())),
        Op::Respond(Response::Read(n)) => {
            let _ = s.constant(n);
            let _ = s.coordinate(n);
            let _ = s.speed(n);
            let _ = s.model().parameters().unit(n);
            ok(s.measurement(n))
        }
        _ => return None,
    })
}

/// What every linear system does.
fn linear<S: LinearSystem>(s: &mut S, op: &Op) -> Option<R> {
    Some(match op {
        Op::Matrices([a, b], n, kind) => {
            let (n, kind) = (*n, *kind);
            s.set_canonical_matrices(by_name([*a, *b], move |[a, b]| {
                let mass = match kind {
                    0 => DMatrix::from_diagonal_element(n, n, a),
                    1 => DMatrix::from_element(n, n, a),
                    _ => DMatrix::from_diagonal_element(n, n, a.abs() + 1.0),
                };
                let stiffness = DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) {
                    0 => 2.0 * b,
                    1 => -b,
                    _ => 0.0,
                });
                let damping = if kind == 2 {
                    DMatrix::from_diagonal_element(n, n, 0.1 * b)
                } else {
                    DMatrix::zeros(n, n)
                };
                (mass, damping, stiffness)
            }))
        }
        Op::AddForcing(c, f, scale) => s.add_forcing(c, forcing(f, *scale)),
        Op::ClearForcing => {
            s.clear_forcing();
            Ok(())
        }
        Op::Respond(r) => match r {
            Response::Forced(g) => tabled(s.forced_response_on(g.sampling())),
            Response::Ground(f, influence, acceleration, g) => {
                let f = forcing(f, None);
                let mut ground = if *acceleration {
                    GroundMotion::from_acceleration(f)
                } else {
                    GroundMotion::new(f)
                };
                if let Some(r) = influence {
                    ground = ground.with_influence(r.clone());
                }
                tabled(s.ground_excitation_response_on(&ground, g.sampling()))
            }
            Response::Receptance(w) => s.receptance(w).and_then(|h| {
                let _ = h.to_csv_string()?;
                let _ = h.matrix(0);
                Ok(())
            }),
            Response::UndampedModes => s.undamped_modes().and_then(|m| {
                let _ = m.to_csv_string()?;
                let _ = m.shape(0);
                let _ = m.periods();
                Ok(())
            }),
            Response::DampedModes => s.damped_modes().and_then(|m| {
                let _ = m.to_csv_string()?;
                let _ = m.stability();
                Ok(())
            }),
            Response::Modal(g) => tabled(s.modal_free_response_on(g.sampling())),
            Response::StateMatrix => ok(s.state_matrix()),
            #[cfg(feature = "plot")]
            Response::Bode(o, i) => ok(s.bode_plot(o, i)),
            _ => return None,
        },
        _ => return None,
    })
}

/// What a linear system of one degree of freedom adds.
fn single<S: SingleDoFLinear>(s: &mut S, op: &Op) -> Option<R> {
    let options = |g: &Grid| ForcingOptions::new(g.sampling());
    Some(match op {
        Op::Coefficients(names, kind) => match kind {
            0 => s.set_canonical_coefficients(by_name(*names, |[a, b, c]| (a, b, c))),
            1 => s.set_canonical_coefficients(by_name(*names, |[a, b, c]| (a.abs() + 0.5, b, c))),
            _ => s.set_canonical_coefficients(by_name(*names, |[a, b, c]| CanonicalCoefficients {
                mass: 1.0 / a,
                damping: b.ln(),
                stiffness: c,
            })),
        },
        Op::Respond(r) => match r {
            Response::Sinusoidal(amplitude, frequency, g) => tabled(s.sinusoidal_forcing_response(
                Cosine {
                    amplitude: *amplitude,
                    frequency: *frequency,
                },
                options(g),
            )),
            Response::Periodic(a0, a, b, w, g) => tabled(s.periodic_forcing_response(
                Fourier {
                    a0: *a0,
                    a: a.clone(),
                    b: b.clone(),
                    frequency: *w,
                },
                options(g),
            )),
            Response::Harmonics(h, g) => {
                let h: Vec<Harmonic> = h
                    .iter()
                    .map(|&(frequency, cosine, sine)| Harmonic {
                        frequency,
                        cosine,
                        sine,
                    })
                    .collect();
                tabled(s.harmonic_forcing_response_on(&h, options(g)))
            }
            Response::Unbalance(m, e, w, g) => {
                tabled(s.rotating_unbalance_response(*m, *e, *w, options(g)))
            }
            Response::Base(y, w, g) => tabled(s.sinusoidal_base_displacing_response(
                Sine {
                    amplitude: *y,
                    frequency: *w,
                },
                options(g),
            )),
            Response::PeriodicBase(a0, a, b, w, g) => tabled(s.periodic_base_displacing_response(
                Fourier {
                    a0: *a0,
                    a: a.clone(),
                    b: b.clone(),
                    frequency: *w,
                },
                options(g),
            )),
            Response::Frf(w, a) => s.frequency_response(w, *a).and_then(|f| {
                let _ = f.to_csv_string()?;
                let _ = f.peak();
                Ok(())
            }),
            Response::Transmissibility(w) => {
                let d = s.displacement_transmissibility(w);
                let f = s.force_transmissibility(w);
                ok(d).and(ok(f))
            }
            Response::UnbalanceFrf(w, m, e) => {
                ok(s.rotating_unbalance_frequency_response(w, *m, *e))
            }
            Response::Scalars => {
                let _ = s.canonical_coefficients();
                let _ = s.damping_regime();
                let _ = s.natural_frequency();
                let _ = s.damping_ratio();
                let _ = s.damped_natural_frequency();
                let _ = s.resonant_frequency();
                ok(SingleDoFLinear::period(s))
            }
            #[cfg(feature = "plot")]
            Response::FrequencyResponsePlot(a) => ok(s.frequency_response_plot(*a)),
            _ => return None,
        },
        _ => return None,
    })
}

/// What every nonlinear system does.
fn nonlinear<S: NonLinearSystem>(s: &mut S, op: &Op) -> Option<R> {
    Some(match op {
        Op::Equations([a, b, c], four) => {
            if *four {
                s.set_equations(by_name([*a, *b, *c], |[a, b, c]| [b, c, -a, -b]))
            } else {
                s.set_equations(by_name([*a, *b, *c], |[a, b, c]| [b, -a * c]))
            }
        }
        Op::MassEquations([a, b], two) => {
            if *two {
                s.set_mass_matrix_equations(by_name([*a, *b], |[a, b]| {
                    ([[a, 0.0], [0.0, a]], [-b, b])
                }))
            } else {
                s.set_mass_matrix_equations(by_name([*a, *b], |[a, b]| ([[a]], [-b])))
            }
        }
        Op::Friction(speed, level, stick_slip) => {
            if *stick_slip {
                s.add_stick_slip_friction(speed, by_name([*level], |[f]| (f, 2.0 * f)))
            } else {
                s.add_coulomb_friction(speed, by_name([*level], |[f]| f))
            }
        }
        Op::Event(n, arg, direction, act) => {
            let direction = match direction {
                0 => Crossing::Rising,
                1 => Crossing::Falling,
                _ => Crossing::Either,
            };
            s.add_event(n, by_name([*arg], |[y]| y), direction, action(act))
        }
        Op::Solver(method, rtol, steps, substeps) => {
            let method = match method {
                0 => Method::Dop853,
                1 => Method::Dopri5,
                2 => Method::Radau5,
                _ => Method::Rk4,
            };
            s.set_solver(
                Solver::new(method)
                    .tolerances(*rtol, 1e-9)
                    .max_steps(*steps)
                    .rk4_substeps(*substeps),
            )
        }
        Op::Respond(r) => match r {
            Response::Period(longest) => ok(NonLinearSystem::period(s, *longest)),
            Response::Derivatives(t) => ok(s.derivatives(*t)),
            Response::Equilibrium => ok(s.equilibrium()),
            Response::Linearize(q) => ok(s.linearize(q)),
            _ => return None,
        },
        _ => return None,
    })
}

impl Sys {
    fn apply(&mut self, op: &Op) -> R {
        let r = match self {
            Sys::LinearOne(s) => common(s, op)
                .or_else(|| linear(s, op))
                .or_else(|| single(s, op)),
            Sys::LinearMany(s) => common(s, op).or_else(|| linear(s, op)),
            Sys::NonLinearOne(s) => common(s, op).or_else(|| nonlinear(s, op)),
            Sys::NonLinearMany(s) => common(s, op).or_else(|| nonlinear(s, op)),
        };
        // An operation the family does not have is a no-op.
        r.unwrap_or(Ok(()))
    }

    /// Everything a refused call must leave as it was.
    fn fingerprint(&self) -> (String, usize, Option<usize>, String) {
        let ptr = |r: Option<Arc<Trajectory>>| r.map(|t| Arc::as_ptr(&t) as usize);
        match self {
            Sys::LinearOne(s) => (
                s.to_string(),
                s.forcing().len(),
                ptr(s.result()),
                String::new(),
            ),
            Sys::LinearMany(s) => (
                s.to_string(),
                s.forcing().len(),
                ptr(s.result()),
                String::new(),
            ),
            Sys::NonLinearOne(s) => (
                s.to_string(),
                s.events().len(),
                ptr(s.result()),
                format!("{:?}", s.solver()),
            ),
            Sys::NonLinearMany(s) => (
                s.to_string(),
                s.events().len(),
                ptr(s.result()),
                format!("{:?}", s.solver()),
            ),
        }
    }
}

/// Runs `ops` on a fresh `start`, checking that every refusal leaves the system as it was.
fn check(start: Start, ops: &[Op]) -> Result<(), TestCaseError> {
    let mut sys = build(start).expect("the starting systems are valid");
    for (i, op) in ops.iter().enumerate() {
        let before = sys.fingerprint();
        if let Err(e) = sys.apply(op) {
            let message = e.to_string();
            prop_assert!(!message.is_empty());
            let after = sys.fingerprint();
            prop_assert_eq!(
                &after,
                &before,
                "op {} ({:?}) was refused with '{}' but changed the system",
                i,
                op,
                message
            );
        }
    }
    Ok(())
}

/// 1000 random sequences of at most 12 operations for each starting system.
macro_rules! family {
    ($($test:ident: $start:expr),* $(,)?) => {
        proptest! {
            #![proptest_config(ProptestConfig {
                // Failures are reported with their shrunk input; nothing is written next
                // to the tests.
                failure_persistence: None,
                ..ProptestConfig::with_cases(1000)
            })]
            $(
                #[test]
                fn $test(ops in prop::collection::vec(op(own_names($start)), 0..=12)) {
                    check($start, &ops)?;
                }
            )*
        }
    };
}

family! {
    single_dof_linear_never_panics: Start::LinearOne,
    multi_dof_linear_never_panics: Start::LinearMany,
    single_dof_nonlinear_never_panics: Start::NonLinearOne,
    multi_dof_nonlinear_never_panics: Start::NonLinearMany,
    mass_spring_damper_never_panics: Start::MassSpringDamper,
    building_never_panics: Start::Building,
    clock_pendulum_never_panics: Start::ClockPendulum,
}
