//! The one error type of `resonance-core`.
//!
//! Every variant carries the offending name or value, and every message says how to fix
//! the mistake, because the people reading them are students in the middle of a homework.
//! The variants are grouped by the part of the crate that raises them, one `// ---`
//! section each, so a new variant goes to its section.

use thiserror::Error;

use resonance_sym::names::with_article;

use crate::regime::DampingRegime;

/// The result type of this crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// What can go wrong when building, simulating or reading a system.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum Error {
    // --- Names and values ---
    /// A name broke the naming rules (see [`resonance::sym::names::check_name`](resonance_sym::names::check_name)).
    #[error(transparent)]
    Name(#[from] resonance_sym::Error),

    /// A function, measurement or lookup asked for a name the system does not have.
    #[error("unknown name '{name}' in {context}{}; the system has: {}{note}", did_you_mean(.suggestion), resonance_sym::names::list(.available))]
    UnknownName {
        /// The name that was asked for.
        name: String,
        /// Where it was asked for ("the canonical coefficients function", ...).
        context: String,
        /// The closest existing name, if one is close.
        suggestion: Option<String>,
        /// Every name that would have been accepted there.
        available: Vec<String>,
        /// What may be read there, when that is narrower than it looks ("; a measurement
        /// may read only ..."), or empty.
        note: &'static str,
    },

    /// `set_constant`, `set_coordinate` or `set_speed` of a name the system does not have
    /// in that group (a typo, or a new name that should be added instead).
    #[error("there is no {group} '{name}' to set{}; the {group}s are: {}; to add a new one, use {adder}", did_you_mean(.suggestion), list_or_none(.available))]
    NothingToSet {
        /// The name that was given.
        name: String,
        /// "constant", "coordinate" or "speed".
        group: &'static str,
        /// The closest name of that group, if one is close.
        suggestion: Option<String>,
        /// The names of that group.
        available: Vec<String>,
        /// The method that adds one: `add_constant` or `add_coordinate_with_speed`.
        adder: &'static str,
    },

    /// A name of another group was given to a setter (`set_constant("position", ..)`).
    #[error("'{name}' is {}, not {}; change it with {setter}", with_article(.group), with_article(.wanted))]
    SetterGroup {
        /// The name.
        name: String,
        /// What it is.
        group: &'static str,
        /// What the setter sets.
        wanted: &'static str,
        /// The setter for what it is (`set_coordinate`, ...), or how measurements change.
        setter: &'static str,
    },

    /// A reader (`constant`, `coordinate`, `speed`, `measurement`) was given a name of
    /// another group.
    #[error("'{name}' is {}, not {}; read it with {reader}", with_article(.group), with_article(.wanted))]
    ReaderGroup {
        /// The name.
        name: String,
        /// What it is.
        group: &'static str,
        /// What the reader reads.
        wanted: &'static str,
        /// The reader for what it is.
        reader: &'static str,
    },

    /// A name of the wrong kind where a particular kind is needed.
    #[error("'{name}' is {}, but {context} needs {}", with_article(.group), with_article(.needed))]
    WrongGroup {
        /// The name.
        name: String,
        /// What it is.
        group: &'static str,
        /// Who asked ("the event 'bounce'", ...).
        context: String,
        /// What was needed.
        needed: &'static str,
    },

    /// A coordinate and its speed were given the same name.
    #[error("the coordinate and its speed are both called '{name}'; give the speed a name of its own (for example '{name}_dot')")]
    SpeedNamedLikeCoordinate {
        /// The name.
        name: String,
    },

    /// A speed was to be removed on its own.
    #[error("the speed '{speed}' belongs to the coordinate '{coordinate}' and cannot be removed alone; remove '{coordinate}', which removes both")]
    SpeedRemovedAlone {
        /// The speed.
        speed: String,
        /// Its coordinate.
        coordinate: String,
    },

    /// A single-DoF system was given a second coordinate or speed.
    #[error("this single degree of freedom system already has the {what} '{existing}'; it can have only one, so remove '{existing}' before adding '{name}', or use a multi-DoF system (MultiDoFLinearSystem or MultiDoFNonLinearSystem)")]
    SecondCoordinate {
        /// "coordinate" or "speed".
        what: &'static str,
        /// The one it already has.
        existing: String,
        /// The one that was refused.
        name: String,
    },

    /// The coordinates and speeds are not paired one to one.
    #[error("the system has {} and {}; there must be one speed for each coordinate (speed i is the time derivative of coordinate i), so add the missing ones", count(.coordinates, "coordinate", "coordinates"), count(.speeds, "speed", "speeds"))]
    SpeedCountMismatch {
        /// How many coordinates.
        coordinates: usize,
        /// How many speeds.
        speeds: usize,
    },

    /// A name is already used by another constant, coordinate, speed or measurement.
    #[error("'{name}' is already {}: names must be unique across constants, coordinates, speeds and measurements; choose another name, or remove the {existing} first", with_article(.existing))]
    NameTaken {
        /// The name that clashed.
        name: String,
        /// What the name already is ("constant", ...).
        existing: &'static str,
    },

    /// A name cannot be removed while a function reads it.
    #[error("'{name}' cannot be removed: {user} reads it; remove or replace that first")]
    InUse {
        /// The name that was to be removed.
        name: String,
        /// Who reads it, for example "the measurement 'KE'".
        user: String,
    },

    /// A measurement that reads itself.
    #[error("the measurement '{name}' reads itself; a measurement may read only constants, coordinates, speeds, time and measurements added before it")]
    MeasurementCycle {
        /// The measurement.
        name: String,
    },

    /// A value was read or written through a slot that does not exist in the model.
    #[error("the model has no {what} at position {index} (it has {count}); slots come from Model::slot and stay valid until a name is removed")]
    NoSuchSlot {
        /// "constant", "coordinate", "speed" or "measurement".
        what: &'static str,
        /// The position asked for.
        index: usize,
        /// How many there are.
        count: usize,
    },

    /// A slot that cannot be written (a measurement, or `time`).
    #[error("{what} cannot be set: it is computed (a measurement from its function, time by the simulation)")]
    NotSettable {
        /// "a measurement" or "time".
        what: &'static str,
    },

    /// A value given or computed is NaN or infinite.
    #[error("{what} is {}, but it must be a finite number; check for a division by zero or an overflow", crate::error::num(*value))]
    NonFinite {
        /// What was not finite, for example "constant 'm'".
        what: String,
        /// The value.
        value: f64,
    },

    /// A list of values has the wrong length.
    #[error("{what} has {}, but it needs {expected}: one per {per_one}, in the system's order", count(.got, "value", "values"))]
    WrongLength {
        /// What was given ("the equilibrium coordinates").
        what: &'static str,
        /// How many were given.
        got: usize,
        /// How many are needed.
        expected: usize,
        /// What each is for ("coordinate").
        per_one: &'static str,
    },

    /// A positive number of seconds was needed.
    #[error("the argument `{argument}` is {} s, but it must be a positive, finite number of seconds ({meaning})", crate::error::num(*value))]
    BadDuration {
        /// The argument.
        argument: &'static str,
        /// The value.
        value: f64,
        /// What it is for.
        meaning: &'static str,
    },

    /// A frequency or ratio was asked of a system that does not have one.
    #[error("{what} is undefined: {why}")]
    Undefined {
        /// What was asked for.
        what: &'static str,
        /// Why it does not exist.
        why: String,
    },

    /// A name declared in a `#[system]` definition was to be removed.
    #[error("'{name}' is declared in the #[system] definition of {system}, so it cannot be removed: its accessors and functions read it; change its value with set_{name}, or take it out of the definition")]
    DeclaredName {
        /// The name.
        name: String,
        /// The system's type name.
        system: String,
    },

    // --- Sampling and trajectories ---
    /// The final time is before the initial time.
    #[error("the final time {final_time} s is before the initial time {initial_time} s; give a final time at or after the initial time")]
    FinalBeforeInitial {
        /// The initial time.
        initial_time: f64,
        /// The final time.
        final_time: f64,
    },

    /// A time is not finite.
    #[error("the {which} time is {}, but it must be a finite number of seconds", crate::error::num(*value))]
    BadTime {
        /// "initial" or "final".
        which: &'static str,
        /// The value.
        value: f64,
    },

    /// The sample rate is not a positive finite number.
    #[error("the sample rate is {rate} Hz, but it must be a positive finite number of samples per second (the default is 100)")]
    BadSampleRate {
        /// The value.
        rate: f64,
    },

    /// A trajectory would be too large to hold.
    #[error("this trajectory would have {samples} samples of {columns} columns ({cells:e} values), more than the limit of 2e8; lower the sample rate or shorten the time span")]
    TooLarge {
        /// Number of samples.
        samples: f64,
        /// Number of columns.
        columns: usize,
        /// samples x columns.
        cells: f64,
    },

    /// A response grew past what a float can hold, or a measurement gave NaN.
    #[error("the {what} became {} at t = {} s; the response grows without bound (an unstable system) or a function divides by zero there, so check the equations or simulate a shorter time span", crate::error::num(*value), crate::error::num(*time))]
    Overflow {
        /// Which quantity.
        what: String,
        /// The value.
        value: f64,
        /// When.
        time: f64,
    },

    /// A system without coordinates was simulated.
    #[error(
        "the system has no coordinates; add one, with its speed, using add_coordinate_with_speed"
    )]
    NoCoordinates,

    /// A column asked of a trajectory does not exist.
    #[error("the trajectory has no column '{name}'{}; its columns are: {}", did_you_mean(.suggestion), resonance_sym::names::list(.available))]
    UnknownColumn {
        /// The name asked for.
        name: String,
        /// The closest column, if one is close.
        suggestion: Option<String>,
        /// Every column.
        available: Vec<String>,
    },

    /// A column named like the time index.
    #[error("a trajectory column cannot be called '{name}': the time index is the first column of every trajectory already; choose another name")]
    TimeColumn {
        /// The name.
        name: String,
    },

    /// A time span that ends before it starts.
    #[error("the time span from {} s to {} s {}", num(*start), num(*end), if start.is_nan() || end.is_nan() { "has a bound that is not a number; give two times in seconds" } else { "ends before it starts; give the earlier time first" })]
    BadTimeSpan {
        /// Its start, in seconds.
        start: f64,
        /// Its end, in seconds.
        end: f64,
    },

    /// A trajectory column of that name exists already.
    #[error("the trajectory already has a column '{name}'; give the new column another name")]
    ColumnTaken {
        /// The name.
        name: String,
    },

    /// A column's length does not match the time index.
    #[error("the column '{name}' has {}, but the trajectory has {}", count(.got, "value", "values"), count(.expected, "sample time", "sample times"))]
    ColumnLength {
        /// The name.
        name: String,
        /// Its length.
        got: usize,
        /// The number of samples.
        expected: usize,
    },

    // --- Linear responses ---
    /// A linear system was simulated before its equations were given.
    #[error("no canonical coefficients function is set; attach one with set_canonical_coefficients (for example `sys.set_canonical_coefficients(by_name([\"m\", \"c\", \"k\"], |[m, c, k]| (m, c, k)))`)")]
    MissingCoefficients,

    /// A many-DoF linear system was simulated before its matrices were given.
    #[error("no canonical matrices function is set; attach one with set_canonical_matrices (for example `sys.set_canonical_matrices(by_name([\"m\", \"k\"], |[m, k]| (mass, damping, stiffness)))` with the three n x n matrices built from the constants)")]
    MissingMatrices,

    /// A measurement that is not a finite number at the current state.
    #[error("the measurement '{name}' is {} at the current state and time 0; check its function and the values it reads (a division by zero, or the square root or logarithm of a negative number)", crate::error::num(*value))]
    MeasurementNotFinite {
        /// The measurement.
        name: String,
        /// Its value.
        value: f64,
    },

    /// A canonical coefficients function read a name that changes with time.
    #[error("the canonical coefficients function reads the {group} '{name}', but coefficients may depend only on constants and on measurements of constants; the state and time enter through the equation itself, so use a nonlinear system if a coefficient must vary")]
    NotAConstant {
        /// The name that was refused.
        name: String,
        /// What it is: "coordinate", "speed", "time" or "measurement of the state".
        group: &'static str,
    },

    /// A matrix has the wrong shape.
    #[error("the {matrix} matrix is {rows}x{cols}, but it must be {n}x{n} (a row and a column for {})", each_of(.n, "coordinate", "coordinates"))]
    Shape {
        /// "mass", "damping" or "stiffness".
        matrix: &'static str,
        /// Its rows.
        rows: usize,
        /// Its columns.
        cols: usize,
        /// The number of coordinates.
        n: usize,
    },

    /// A mass (or a diagonal entry of the mass matrix) is zero or negative.
    #[error("the mass{} is {}, but it must be positive; check the mass constant and the canonical coefficients function", row_text(.row), num(*value))]
    NonPositiveMass {
        /// The value.
        value: f64,
        /// The row of the mass matrix, for many degrees of freedom.
        row: Option<usize>,
    },

    /// The mass matrix cannot be inverted reliably.
    #[error("the mass matrix is singular or ill-conditioned (reciprocal condition number {rcond:e}, below 1e-12): every coordinate needs inertia; check for a zero row, a missing mass or two coordinates that describe the same motion")]
    SingularMass {
        /// The reciprocal condition number (smallest over largest singular value).
        rcond: f64,
    },

    /// A physical argument (mass, eccentricity, damping ratio) is negative.
    #[error("the argument `{argument}` is {}, but it must be zero or positive ({meaning})", crate::error::num(*value))]
    NegativeArgument {
        /// The argument.
        argument: &'static str,
        /// The value.
        value: f64,
        /// What it is, for example "a mass in kg".
        meaning: &'static str,
    },

    /// A period was asked of a motion that does not oscillate.
    #[error("the free response does not oscillate ({regime}), so it has no period{hint}")]
    NoPeriod {
        /// The damping regime.
        regime: DampingRegime,
        /// What to do about it.
        hint: &'static str,
    },

    // --- Frequency domain ---
    /// A frequency (or frequency ratio) argument is negative, or zero where a period is
    /// needed.
    #[error("the argument `{argument}` is {}{unit}, but it must be {requirement}", crate::error::num(*value))]
    BadFrequency {
        /// The argument, for example `frequency` or `frequencies[3]`.
        argument: String,
        /// The value.
        value: f64,
        /// " rad/s", or "" for a frequency ratio.
        unit: &'static str,
        /// What it must be, for example "positive (the fundamental of the Fourier series)".
        requirement: &'static str,
    },

    /// An undamped system forced at its natural frequency has no steady-state amplitude.
    #[error("the steady-state {quantity} at {} is unbounded: the system is undamped and this is its natural frequency, where the response grows as t sin(w t) without limit; add damping, or leave this frequency out (sinusoidal_forcing_response shows the growth)", resonance_text(.frequency, .frequency_ratio))]
    UndampedResonance {
        /// "amplitude", "displacement transmissibility", ...
        quantity: &'static str,
        /// The forcing frequency in rad/s, when known.
        frequency: Option<f64>,
        /// The frequency ratio w / wn, when that is what was given.
        frequency_ratio: Option<f64>,
    },

    /// A constant force on a system without stiffness has no steady-state amplitude.
    #[error("the steady-state {quantity} at 0 rad/s is unbounded: without stiffness a constant force keeps moving the mass; give the system a stiffness, or leave 0 rad/s out")]
    UnboundedStatic {
        /// "amplitude", ...
        quantity: &'static str,
    },

    /// An unstable system never settles to a steady state.
    #[error("the system is unstable (c = {damping}, k = {stiffness}), so its response to a sinusoid grows without bound instead of settling to a steady-state amplitude and phase; a frequency response needs non-negative damping and stiffness (the forced time responses still work)")]
    NoSteadyState {
        /// The damping coefficient c.
        damping: f64,
        /// The stiffness k.
        stiffness: f64,
    },

    /// The dynamic stiffness matrix is singular at a frequency.
    #[error("at w = {} rad/s the dynamic stiffness K - w^2 M + i w C is singular, so the receptance is infinite there (w is an undamped natural frequency, or 0 for a system that can drift away); add damping or leave that frequency out", num(*frequency))]
    SingularDynamicStiffness {
        /// The frequency in rad/s.
        frequency: f64,
    },

    // --- Modal analysis ---
    /// The undamped modes need symmetric M and K.
    #[error("the {matrix} matrix is not symmetric (entry ({row}, {col}) is {} but entry ({col}, {row}) is {mirror}), so the undamped modes of the symmetric eigenproblem K u = w^2 M u do not exist; use damped_modes(), which handles any M, C and K", crate::error::num(*value))]
    NonSymmetric {
        /// "mass" or "stiffness".
        matrix: &'static str,
        /// Row of the entry.
        row: usize,
        /// Column of the entry.
        col: usize,
        /// Entry (row, col).
        value: f64,
        /// Entry (col, row).
        mirror: f64,
    },

    /// The mass matrix is symmetric but not positive definite.
    #[error("the mass matrix is not positive definite (its Cholesky factorization fails), so it does not describe a kinetic energy; check its entries, or use damped_modes(), which needs only an invertible M")]
    MassNotPositiveDefinite,

    /// An eigenvalue computation did not converge.
    #[error("the eigenvalues of the {what} did not converge; check the matrices for huge or tiny entries (rescale the units) and try again")]
    NoConvergence {
        /// Which matrix.
        what: &'static str,
    },

    /// An initial state handed to modal superposition has the wrong length.
    #[error("the initial state has {} and {}, but the modes belong to a system of {}; give {n} of each, in the system's order", count(.coordinates, "coordinate", "coordinates"), count(.speeds, "speed", "speeds"), count(.n, "coordinate", "coordinates"))]
    StateLength {
        /// Coordinates given.
        coordinates: usize,
        /// Speeds given.
        speeds: usize,
        /// Coordinates of the system.
        n: usize,
    },

    /// Modal superposition needs a full set of independent modes.
    #[error("the modes do not form a basis (a repeated eigenvalue without enough independent eigenvectors, e.g. critical damping), so modal superposition cannot represent every motion; use free_response, which handles every case exactly")]
    DefectiveModes,

    // --- Forcing ---
    /// A measurement with the name of a forcing column of the response.
    #[error("the measurement '{measurement}' has the name of the column the forced response gives the force on '{coordinate}'; rename the measurement (a forcing column needs that name)")]
    MeasurementNamedLikeForcing {
        /// The measurement.
        measurement: String,
        /// The forced coordinate.
        coordinate: String,
    },

    /// A declared shortest period so short that the hold grid cannot be made.
    #[error("the shortest period declared for a closure forcing is {} s, which needs {} hold points at 20 per period, more than can be computed; with_shortest_period takes seconds, so check its unit (a millisecond is 0.001)", crate::error::num(*period), crate::error::num(*points))]
    DeclaredPeriodTooShort {
        /// The declared period, in seconds.
        period: f64,
        /// The hold points it needs.
        points: f64,
    },

    /// A closure forcing that the first-order hold cannot follow.
    #[error("the forcing on '{coordinate}' changes faster than its hold grid can follow even at a step of {} s: between two grid points near t = {} s it departs from the straight line by {} of its largest value (more than 1.24 %); a jump belongs in Forcing::step, measured data in Forcing::sampled, and a sinusoid in Sine or Cosine (exact); or declare the forcing's shortest period with with_shortest_period", crate::error::num(*step), crate::error::num(*time), crate::error::num(*ratio))]
    ForcingTooFast {
        /// The coordinate the forcing pushes.
        coordinate: String,
        /// The largest midpoint error over the largest value.
        ratio: f64,
        /// Where it is largest, in seconds.
        time: f64,
        /// The finest hold step tried, in seconds.
        step: f64,
    },

    /// A forced response was asked of a system with no forcing attached.
    #[error("forced_response needs a forcing, and none is attached; attach one with add_forcing (for example `sys.add_forcing(\"x1\", Sine {{ amplitude: 1.0, frequency: 2.0 }}.into())`), or call free_response for the unforced motion")]
    NoForcing,

    /// A forcing closure reads a coordinate, a speed or a measurement of them.
    #[error("the forcing on '{coordinate}' reads the {group} '{name}', but a forcing may depend only on time, constants and measurements of time and constants; a force that depends on the motion belongs in the damping matrix C or the stiffness matrix K, or, if it is nonlinear, in a nonlinear system")]
    ForcingReadsState {
        /// The coordinate the forcing pushes.
        coordinate: String,
        /// The argument that was refused.
        name: String,
        /// "coordinate", "speed" or "measurement of the state".
        group: &'static str,
    },

    /// Fourier coefficients that do not pair up: a cosine and a sine list of different
    /// lengths, given to a one-DoF response or to a forcing on a coordinate.
    #[error("the Fourier series{} has {} (`a`) but {} (`b`); give one of each per harmonic, padding the shorter list with zeros", forcing_text(.on), count(.cosine, "cosine coefficient", "cosine coefficients"), count(.sine, "sine coefficient", "sine coefficients"))]
    FourierLengths {
        /// The coordinate the forcing pushes, when the series is a forcing.
        on: Option<String>,
        /// How many cosine coefficients `a`.
        cosine: usize,
        /// How many sine coefficients `b`.
        sine: usize,
    },

    /// Sampled forcing data that cannot be interpolated.
    #[error("the sampled forcing on '{coordinate}' {why}; give at least one (time, value) pair, the same number of times and values, strictly increasing times and finite numbers")]
    BadForcingData {
        /// The coordinate the forcing pushes.
        coordinate: String,
        /// What is wrong.
        why: String,
    },

    /// A closure forcing declared a shortest period that is not a positive number.
    #[error("the shortest period declared for the forcing on '{coordinate}' is {} s, but it must be a positive number of seconds", crate::error::num(*value))]
    BadPeriod {
        /// The coordinate the forcing pushes.
        coordinate: String,
        /// The value.
        value: f64,
    },

    /// An impulse was given as the ground motion.
    #[error("an impulse cannot describe the ground motion (the ground would have to move infinitely fast); give the ground displacement or acceleration as a step, ramp, sinusoid, Fourier series, polynomial, samples or closure, or apply an impulse force to a coordinate with add_forcing")]
    GroundImpulse,

    /// The ground influence vector has the wrong length.
    #[error("the ground influence vector has {}, but the system has {}; give one entry per coordinate (1 for a coordinate that moves with the ground, 0 for one that does not)", count(.got, "entry", "entries"), count(.n, "coordinate", "coordinates"))]
    InfluenceLength {
        /// Its length.
        got: usize,
        /// The number of coordinates.
        n: usize,
    },

    // --- Nonlinear systems and the ODE solvers ---
    /// Explicit equations whose first derivatives are not the speeds.
    #[error("the equations give d({coordinate})/dt = {} at {state}, but d({coordinate})/dt is the speed {speed} = {}; return the derivatives in state order: first every speed, then the accelerations (for example `[omega, -g / l * theta.sin()]`)", num(*got), num(*expected))]
    DerivativeNotSpeed {
        /// The coordinate.
        coordinate: String,
        /// Its speed.
        speed: String,
        /// What the equations gave.
        got: f64,
        /// The speed's value.
        expected: f64,
        /// The state, `name = value, ...`.
        state: String,
    },

    /// A nonlinear system was simulated before its equations were given.
    #[error("no equations of motion are set; attach them with set_equations (for example `sys.set_equations(by_name([\"g\", \"l\", \"theta\", \"omega\"], |[g, l, theta, omega]| [omega, -g / l * theta.sin()]))`) or with set_mass_matrix_equations")]
    MissingEquations,

    /// Explicit equations return the wrong number of derivatives.
    #[error("the equations return {}, but the system has {} ({states}); return one derivative per state, in state order: the derivatives of the coordinates first, then those of the speeds", count(.got, "value", "values"), count(.expected, "state", "states"))]
    DerivativeCount {
        /// How many values the equations return.
        got: usize,
        /// How many states there are.
        expected: usize,
        /// The state names.
        states: String,
    },

    /// Mass matrix equations for the wrong number of coordinates.
    #[error("the mass matrix equations are for {}, but the system has {expected} ({coordinates}); return a {expected}x{expected} mass matrix and {}", count(.got, "coordinate", "coordinates"), count(.expected, "force", "forces"))]
    MassMatrixSize {
        /// The size the equations give.
        got: usize,
        /// The number of coordinates.
        expected: usize,
        /// The coordinate names.
        coordinates: String,
    },

    /// The equations gave NaN or infinity.
    #[error("the equations gave {} for the derivative of '{of}' at t = {} s (state: {state}); check for a division by zero, a square root or logarithm of a negative number, or an overflow at that state", crate::error::num(*value), crate::error::num(*time))]
    NonFiniteDerivative {
        /// The state whose derivative was not finite.
        of: String,
        /// The value.
        value: f64,
        /// When.
        time: f64,
        /// The state, `name = value, ...`.
        state: String,
    },

    /// The fixed-step RK4 blew up: the state grew without bound until a derivative
    /// overflowed, which with a fixed step most likely means the step is too long.
    #[error("the RK4 solution blew up: the equations gave {} for the derivative of '{of}' at t = {} s (state: {state}); the fixed step h = {} s is probably too long for the system's fastest rate |λ| (RK4 is stable only while h |λ| is below about 2.8, and a mass m on a spring k has |λ| = sqrt(k/m)), so shorten it with Solver::new(Method::Rk4).rk4_substeps(n), which makes h = {} s / n, or with a higher sample rate, or let Method::Dop853 (the default) choose its own step; if a step well below 2.8 / |λ| fails the same way, the system itself is unstable", crate::error::num(*value), crate::error::num(*time), crate::error::num(*step), crate::error::num(*step))]
    Rk4Unstable {
        /// The state whose derivative was not finite.
        of: String,
        /// The value.
        value: f64,
        /// When.
        time: f64,
        /// The state, `name = value, ...`.
        state: String,
        /// The RK4 step in seconds: the sample interval over `Solver::rk4_substeps`.
        step: f64,
    },

    /// The mass matrix could not be solved at some state.
    #[error("the mass matrix is singular at t = {} s (state: {state}; smallest to largest pivot {ratio:e}, below 1e-12): every coordinate needs inertia at every state, so check the mass matrix for a zero row or a configuration where two coordinates describe the same motion", crate::error::num(*time))]
    SingularMassAt {
        /// Smallest over largest pivot magnitude.
        ratio: f64,
        /// When.
        time: f64,
        /// The state.
        state: String,
    },

    /// The integrator gave up.
    #[error("the {method} solver failed at t = {} s (state: {state}): {reason}; {hint}", crate::error::num(*time))]
    IntegrationFailed {
        /// The method's name.
        method: &'static str,
        /// Where it stopped.
        time: f64,
        /// The state there.
        state: String,
        /// What happened.
        reason: String,
        /// What to try.
        hint: String,
    },

    /// A method name that does not exist.
    #[error("unknown integration method '{name}'{}; the methods are: {}", did_you_mean(.suggestion), resonance_sym::names::list(.available))]
    UnknownMethod {
        /// The name given.
        name: String,
        /// The closest method name, if one is close.
        suggestion: Option<String>,
        /// Every method name.
        available: Vec<String>,
    },

    /// A solver setting out of range.
    #[error("the {what} is {}, but it must be a positive number (the defaults: rtol 1e-10, atol 1e-12, no maximum step, 1e7 steps, 1 RK4 step per sample)", crate::error::num(*value))]
    BadSolverSetting {
        /// Which setting.
        what: &'static str,
        /// The value.
        value: f64,
    },

    /// A method that cannot handle a system this large.
    #[error("the {method} method handles at most {limit} states here, but the system has {states}; use Method::Dop853, Method::Dopri5 or Method::Rk4, which handle any number")]
    MethodTooSmall {
        /// The method's name.
        method: &'static str,
        /// The largest number of states it handles.
        limit: usize,
        /// The system's number of states.
        states: usize,
    },

    /// Newton's method found no equilibrium.
    #[error("no equilibrium was found near the current coordinates (the forces stay at {residual:e} at {state}); start from coordinates closer to one, or give the equilibrium to linearize directly")]
    NoEquilibrium {
        /// The largest remaining force.
        residual: f64,
        /// Where Newton's method ended.
        state: String,
    },

    /// An operating point that is not an equilibrium, given to linearize (or to a derived
    /// system's `linear_system`); built with `Error::not_an_equilibrium`.
    #[error("the operating point {point} is not an equilibrium for the current constants: the generalized forces there do not vanish ({residual}); {hint}")]
    NotAnEquilibrium {
        /// The operating point, `q = value, ...` (speeds included).
        point: String,
        /// The remaining forces, `on q: force, ...`.
        residual: String,
        /// What to do instead.
        hint: &'static str,
    },

    // --- Events and friction ---
    /// An event function that is zero at the initial time and moves in its direction.
    #[error("the event '{name}' is zero at the initial time {} s ({state}) and moves on in its direction from there, so its crossing would be missed (a crossing needs a value of the other sign before it); start where the event function is not zero, for example a small distance above the floor", crate::error::num(*time))]
    EventAtStart {
        /// The event.
        name: String,
        /// The initial time, in seconds.
        time: f64,
        /// The initial state, `name = value, ...`.
        state: String,
    },

    /// A friction level that is negative or not finite.
    #[error("the friction level is {} at t = {} s (state: {state}), but it must be a finite number at or above zero; check the friction function", crate::error::num(*value), crate::error::num(*time))]
    BadFrictionLevel {
        /// The level.
        value: f64,
        /// When.
        time: f64,
        /// The state.
        state: String,
    },

    /// A coefficient of restitution outside [0, 1].
    #[error("the coefficient of restitution is {}, but it must be between 0 (a dead stop) and 1 (a perfectly elastic bounce)", crate::error::num(*value))]
    BadRestitution {
        /// The value.
        value: f64,
    },

    /// A second event of a name already attached (events are never replaced).
    #[error("the event '{name}' is already attached, and an event cannot be replaced or removed; give this one another name")]
    EventTaken {
        /// The name.
        name: String,
    },

    /// A second friction element on a speed that has one.
    #[error("the speed '{speed}' already has a friction element, and a speed can have only one; give its kinetic and static levels together in one add_stick_slip_friction call (or add the levels of several contacts in one function)")]
    FrictionTaken {
        /// The speed.
        speed: String,
    },

    /// Events came without end (impacts accumulating in finite time, say).
    #[error("the run had {count} events by t = {} s and was stopped: events that come ever faster (a ball bouncing with restitution below 1 makes infinitely many impacts in a finite time) never let it finish; end the run earlier, or add an event with EventAction::stop()", crate::error::num(*time))]
    TooManyEvents {
        /// How many events there were.
        count: usize,
        /// When the run was stopped.
        time: f64,
    },

    // --- Symbolic and derived systems ---
    /// Derived equations whose constants were not all given values.
    #[error("no value was given for the constants {}; the equations of motion use them, so give each a value (for example `(\"{}\", 1.0)`)", resonance_sym::names::list(.names), .names.first().map(String::as_str).unwrap_or(""))]
    MissingConstants {
        /// The constants without a value, in declaration order.
        names: Vec<String>,
    },

    /// A linearization whose matrices depend on time.
    #[error("entry ({row}, {col}) of the linearized {matrix} matrix depends on time ({entry}), so the linear system would have time-varying coefficients, which a MultiDoFLinearSystem cannot hold; simulate the nonlinear system, or keep the time dependence in generalized forces that do not depend on the coordinates")]
    TimeVaryingLinearization {
        /// Which matrix: "mass", "damping" or "stiffness".
        matrix: &'static str,
        /// 0-based row.
        row: usize,
        /// 0-based column.
        col: usize,
        /// The entry, as text.
        entry: String,
    },

    /// Equations that change with time at one state, asked for an equilibrium.
    #[error("the equations of motion change with time at the state {state} ({change}): a time-dependent input was found, and equilibrium() and linearize() need equations that do not depend on time (read at t = 0 it would be a static load); leave the input out of the equations, linearize, and give it to the linear system as forcing, for example `linear.system.add_forcing(\"{coordinate}\", Cosine {{ amplitude, frequency }}.into())`")]
    TimeDependentEquations {
        /// The state, `q = value, ...`.
        state: String,
        /// What changed: the forces on each coordinate at 0 s and 1 s, or the mass matrix.
        change: String,
        /// A coordinate, for the example.
        coordinate: String,
    },

    /// A derived system whose mass matrix is not positive definite.
    #[error("the kinetic energy is not positive for every motion at {state}: its mass matrix there is not positive definite ({detail}), so the accelerations cannot be found (or the motion is not physical); check the kinetic energy's terms and the constants' values (masses and inertias positive), or choose coordinates that are not singular there")]
    KineticEnergyNotPositive {
        /// Where: the constants and coordinates it was evaluated at.
        state: String,
        /// The matrix or what failed.
        detail: String,
    },

    // --- Plots ---
    /// A plot was asked to draw no columns.
    #[error("no columns were given to plot; name at least one, for example `trajectory.plot_columns(\"x.png\", &[\"x\"])`, or call `trajectory.plot(\"all.png\")` to draw every column")]
    NoColumnsToPlot,

    /// A picture file name whose extension is not a picture format we write.
    #[error("cannot tell which picture format to write for '{path}': the file name must end in .png (a bitmap) or .svg (a vector drawing)")]
    UnknownImageFormat {
        /// The file name.
        path: String,
    },

    /// A picture size that is too small to read or too large to hold.
    #[error("the picture size {width}x{height} pixels is not allowed: each side must be from 100 to 10000 pixels (the default is 1000x700)")]
    PictureSize {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },

    /// Data given to a plot cannot be drawn.
    #[error("cannot draw the {what}: {why}")]
    PlotData {
        /// Which plot ("frequency response plot", ...).
        what: &'static str,
        /// What is wrong and how to fix it.
        why: String,
    },

    /// The drawing library failed (for example while rasterizing).
    #[error("drawing the picture failed: {reason}")]
    Plot {
        /// What the drawing library reported.
        reason: String,
    },

    /// A configuration plot was asked of a system without a drawing function.
    #[error("no configuration drawing function is set; attach one with set_configuration_drawing (for example `sys.set_configuration_drawing(drawing_by_name([\"x\"], |[x], canvas| {{ canvas.rectangle((*x, 0.0), 1.0, 1.0, 0.0); }}))`)")]
    NoConfigurationDrawing,

    /// A drawing at a time of the trajectory was asked before any response was computed.
    #[error("no trajectory has been computed yet, so there is no state at a time to draw; run a response first (for example `sys.free_response(5.0)`), or use plot_configuration to draw the current state")]
    NoTrajectory,

    /// A drawing was asked at a time outside the computed trajectory.
    #[error("the time {} s is outside the trajectory, which runs from {} s to {} s; pick a time in that span", crate::error::num(*time), crate::error::num(*start), crate::error::num(*end))]
    TimeOutsideTrajectory {
        /// The time asked for.
        time: f64,
        /// The first sample time.
        start: f64,
        /// The last sample time.
        end: f64,
    },

    // --- Built-in systems ---
    /// `systems::by_name` of a name that is not a built-in system.
    #[error("there is no built-in system '{name}'{}; the built-in systems are: {}", did_you_mean(.suggestion), resonance_sym::names::list(.available))]
    UnknownSystem {
        /// The name that was given.
        name: String,
        /// The closest built-in name, if one is close.
        suggestion: Option<String>,
        /// Every built-in system's name, in the registry's order.
        available: Vec<String>,
    },

    /// The response to its own input was asked of a built-in system that has none.
    #[error("the built-in system '{system}' has no input of its own (only {}); attach one with add_forcing and call forced_response, or use a base or forcing response", resonance_sym::names::list(.with_input))]
    NoOwnInput {
        /// The system's registry name.
        system: String,
        /// The registry names of the systems that have one.
        with_input: Vec<String>,
    },

    // --- Measured data ---
    /// A CSV source without a header line.
    #[error("{source_name} is empty: a time series CSV needs a header line (for example `time,x`) and one row of numbers per sample")]
    CsvEmpty {
        /// The file (`'data.csv'`) or `the CSV text`.
        source_name: String,
    },

    /// A CSV source without the time column asked for.
    #[error("{source_name} has no column '{time}'{}; its columns are: {}; name the time column '{time}' in the header, or give its name with read_csv_with_time", did_you_mean(.suggestion), list_or_none(.columns))]
    CsvNoTimeColumn {
        /// The file or `the CSV text`.
        source_name: String,
        /// The time column's name that was looked for.
        time: String,
        /// The closest column name, if one is close.
        suggestion: Option<String>,
        /// The header's column names.
        columns: Vec<String>,
    },

    /// A CSV time column in another unit than seconds.
    #[error("the time column of {source_name} is in '{unit}', but times are read in seconds; convert the column to seconds and head it `time [s]` (or `time`)")]
    CsvTimeUnit {
        /// The file or `the CSV text`.
        source_name: String,
        /// The unit in the header.
        unit: String,
    },

    /// A CSV header with a repeated column name.
    #[error(
        "{source_name} has two columns named '{name}'; give each column its own name in the header"
    )]
    CsvDuplicateColumn {
        /// The file or `the CSV text`.
        source_name: String,
        /// The repeated name.
        name: String,
    },

    /// A CSV row with more or fewer fields than the header.
    #[error("line {line} of {source_name} has {}, but the header has {expected} ({}); give every row one value per column", count(.got, "field", "fields"), resonance_sym::names::list(.header))]
    CsvRagged {
        /// The file or `the CSV text`.
        source_name: String,
        /// The 1-based line number.
        line: u64,
        /// The fields on that line.
        got: usize,
        /// The header's number of columns.
        expected: usize,
        /// The header's column names.
        header: Vec<String>,
    },

    /// A CSV cell that is not a finite number.
    #[error("line {line} of {source_name}, column '{column}', holds '{text}', which {}", if *.finite_only { "is not a finite number; remove the row or fill in the measurement" } else { "is not a number; give a plain number in every cell (a decimal point, not a comma, and no unit)" })]
    CsvNotANumber {
        /// The file or `the CSV text`.
        source_name: String,
        /// The 1-based line number.
        line: u64,
        /// The column's name.
        column: String,
        /// The cell's text.
        text: String,
        /// Whether it parsed, but as NaN or infinity.
        finite_only: bool,
    },

    /// A CSV file that is not valid CSV text (invalid UTF-8, an unclosed quote).
    #[error("line {line} of {source_name} cannot be read as CSV: {reason}")]
    CsvMalformed {
        /// The file or `the CSV text`.
        source_name: String,
        /// The 1-based line number.
        line: u64,
        /// What the CSV reader reported.
        reason: String,
    },

    /// Sample times that do not increase.
    #[error("{where_} is {} s, which is not after the time before it, {} s; sample times must increase from one sample to the next (sort the rows, or remove the repeated sample)", num(*time), num(*previous))]
    TimeNotIncreasing {
        /// Where: `the time on line 5 of 'data.csv'` or `sample time 4`.
        where_: String,
        /// The time there.
        time: f64,
        /// The time before it.
        previous: f64,
    },

    /// A signal whose length differs from its time index.
    #[error("the signal has {}, but there are {}; give one value per sample time", count(.signal, "value", "values"), count(.time, "sample time", "sample times"))]
    SignalLength {
        /// The number of sample times.
        time: usize,
        /// The number of values.
        signal: usize,
    },

    /// Samples that are not evenly spaced where a constant sample rate is needed.
    #[error("the samples are not evenly spaced: the step before sample {index} is {} s, but the mean step is {} s; {what} needs a constant sample rate, so resample the signal (for example with Trajectory::value_at) first", num(*step), num(*expected))]
    UnevenSampling {
        /// What needed it ("the spectrum").
        what: &'static str,
        /// The 0-based sample after the uneven step.
        index: usize,
        /// That step, in seconds.
        step: f64,
        /// The mean step, in seconds.
        expected: f64,
    },

    /// A signal with too few features (crossings, peaks, samples) for an estimate.
    #[error("{what} needs at least {needed} {feature}, and the signal has {found}; {hint}")]
    TooFewFeatures {
        /// The estimate ("estimate_period").
        what: &'static str,
        /// The features counted ("downward zero crossings").
        feature: &'static str,
        /// How many were found.
        found: usize,
        /// How many are needed.
        needed: usize,
        /// What to do.
        hint: &'static str,
    },

    /// Features (peaks, crossings) that are not one period apart: noise or an offset.
    #[error("{what} found {found} {feature}, but their spacings range from {} s to {} s, more than 10 % from their median, so some come from noise or an offset, not the oscillation; for a measured record use Record::log_decrement or Record::period_from_crossings (resonance::measured), which survive noise and report their uncertainty", num(*smallest), num(*largest))]
    IrregularFeatures {
        /// The estimate.
        what: &'static str,
        /// The features ("peaks").
        feature: &'static str,
        /// How many were found.
        found: usize,
        /// The smallest spacing, in seconds.
        smallest: f64,
        /// The largest spacing, in seconds.
        largest: f64,
    },

    /// A least-squares fit that did not reach a minimum.
    #[error("the {what} fit did not converge: {why}")]
    FitFailed {
        /// Which fit ("damped sinusoid").
        what: &'static str,
        /// What went wrong and what to try.
        why: String,
    },

    /// A frequency response without a half-power point on one side of its peak.
    #[error("the frequency response has no {side} half-power point: {why}")]
    NoHalfPower {
        /// "lower" or "upper".
        side: &'static str,
        /// Why, and how to fix it.
        why: String,
    },

    /// A count argument out of range (Fourier terms, samples per period).
    #[error("the argument `{argument}` is {value}, but it must be {requirement}")]
    BadCount {
        /// The argument.
        argument: &'static str,
        /// Its value.
        value: usize,
        /// What it must be.
        requirement: &'static str,
    },

    /// An animation file name whose extension is not an animation format we write.
    #[error("cannot tell which animation format to write for '{path}': the file name must end in .gif (an image that plays anywhere) or .html (a player with play, pause, a time slider and speed control)")]
    UnknownAnimationFormat {
        /// The file name.
        path: String,
    },

    /// A GIF asked to play faster than 50 frames per second.
    #[error("a GIF cannot play {} frames per second: its delays are whole hundredths of a second and browsers slow down delays shorter than 2/100 s, so a GIF plays at most 50 frames per second; {hint}", crate::error::num(*fps))]
    GifFrameRate {
        /// The frame rate asked for (the fastest, for uneven frames), in frames per second.
        fps: f64,
        /// What to do instead.
        hint: String,
    },

    // --- Model files ---
    /// A model file that breaks the format, or whose names or expressions are wrong: the
    /// place in the file and what to change.
    #[error("{file}:{line}:{column}: {message}")]
    ModelFile {
        /// The file, as given.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column, in characters.
        column: usize,
        /// What is wrong there and how to fix it.
        message: String,
    },

    /// A model file that could not be read.
    #[error("could not read the model file {path}: {source}")]
    ModelFileRead {
        /// The file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },

    /// An error of the system a model file describes (an operating point that is not an
    /// equilibrium, a value refused), with the file named.
    #[error("{file}: {error}")]
    InModelFile {
        /// The file.
        file: String,
        /// The error.
        error: Box<Error>,
    },

    /// An n-link pendulum of no links, or of more than the generator writes.
    #[error("an n-link pendulum needs 1 to {max} links, but {n} were asked for")]
    LinkCount {
        /// The number asked for.
        n: usize,
        /// The most the generator writes.
        max: usize,
    },

    /// A name that cannot name the generated crate.
    #[error("'{name}' cannot name the generated crate: {why}; choose a name of ASCII letters, digits, '-' and '_' that starts with a letter, for example 'double-pendulum'")]
    CrateName {
        /// The name asked for.
        name: String,
        /// What is wrong with it.
        why: &'static str,
    },

    /// The folder a crate is to be generated into holds something else.
    #[error("the crate cannot be written into {path}: {why}")]
    CrateFolder {
        /// The folder.
        path: String,
        /// What is there, and what to do.
        why: String,
    },

    /// The resonance-core a generated crate is to depend on cannot be used.
    #[error("the generated crate cannot depend on resonance-core {given}: {why}")]
    CoreDependency {
        /// The path or version given.
        given: String,
        /// What is wrong, and what to give instead.
        why: String,
    },

    // --- I/O ---
    /// Reading a file failed.
    #[error("could not read {path}: {source}; check the path (a relative path starts from the directory the program runs in)")]
    ReadFile {
        /// The file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },

    /// Writing a file failed.
    #[error("could not write {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },

    /// Writing CSV failed.
    #[error("could not write CSV: {0}")]
    Csv(#[from] csv::Error),
}

impl Error {
    /// The one constructor of [`Error::UnknownName`]: `name` was asked for in `context`
    /// where `available` are the accepted names; the closest one is suggested.
    pub fn unknown_name<S: AsRef<str>>(
        name: &str,
        context: impl Into<String>,
        available: impl IntoIterator<Item = S>,
    ) -> Self {
        let available: Vec<String> = available
            .into_iter()
            .map(|s| s.as_ref().to_string())
            .collect();
        let suggestion = resonance_sym::names::closest(name, available.iter().map(String::as_str))
            .map(str::to_string);
        Error::UnknownName {
            name: name.to_string(),
            context: context.into(),
            suggestion,
            available,
            note: "",
        }
    }

    /// The same error with `note` (starting with "; ") after an unknown name's list of
    /// names; any other error is returned as it is.
    pub(crate) fn with_note(self, note: &'static str) -> Self {
        match self {
            Error::UnknownName {
                name,
                context,
                suggestion,
                available,
                ..
            } => Error::UnknownName {
                name,
                context,
                suggestion,
                available,
                note,
            },
            other => other,
        }
    }

    /// The one constructor of [`Error::NotAnEquilibrium`]: `point` is described as
    /// `q = value, ...`, `forces` are the generalized forces left on each coordinate (the
    /// zero ones are left out), `hint` says what to do instead.
    pub(crate) fn not_an_equilibrium<S: std::fmt::Display>(
        point: String,
        forces: impl IntoIterator<Item = (S, f64)>,
        hint: &'static str,
    ) -> Self {
        let residual: Vec<String> = forces
            .into_iter()
            .filter(|(_, force)| *force != 0.0)
            .map(|(q, force)| format!("on {q}: {force}"))
            .collect();
        Error::NotAnEquilibrium {
            point,
            residual: residual.join(", "),
            hint,
        }
    }
}

/// `n` and its noun, singular or plural: `1 value`, `2 values`.
pub(crate) fn count(n: &usize, one: &str, many: &str) -> String {
    format!("{n} {}", if *n == 1 { one } else { many })
}

/// `the 1 coordinate` or `each of the 3 coordinates`.
fn each_of(n: &usize, one: &str, many: &str) -> String {
    if *n == 1 {
        format!("the 1 {one}")
    } else {
        format!("each of the {n} {many}")
    }
}

/// A number as messages show it: the shortest form that reads back to the same value,
/// or 6 significant digits in scientific notation when |x| >= 1e6 or 0 < |x| < 1e-4 (so a
/// runaway state reads `1.00000e300`, not 301 digits).
pub(crate) fn num(x: f64) -> String {
    let a = x.abs();
    if x.is_finite() && (a >= 1e6 || (a > 0.0 && a < 1e-4)) {
        format!("{x:.5e}")
    } else {
        format!("{x}")
    }
}

fn list_or_none(names: &[String]) -> String {
    if names.is_empty() {
        "none".to_string()
    } else {
        resonance_sym::names::list(names)
    }
}

fn did_you_mean(suggestion: &Option<String>) -> String {
    match suggestion {
        Some(s) => format!(" (did you mean '{s}'?)"),
        None => String::new(),
    }
}

fn forcing_text(on: &Option<String>) -> String {
    match on {
        Some(coordinate) => format!(" forcing on '{coordinate}'"),
        None => String::new(),
    }
}

fn resonance_text(frequency: &Option<f64>, ratio: &Option<f64>) -> String {
    match (frequency, ratio) {
        (Some(w), _) => format!("{w} rad/s"),
        (None, Some(r)) => format!("the frequency ratio {r}"),
        (None, None) => "the natural frequency".to_string(),
    }
}

fn row_text(row: &Option<usize>) -> String {
    match row {
        Some(r) => format!(" in row {r} of the mass matrix"),
        None => String::new(),
    }
}

/// Checks that `value` is finite, naming it as `what` otherwise.
pub(crate) fn finite(what: impl FnOnce() -> String, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NonFinite {
            what: what(),
            value,
        })
    }
}

#[cfg(test)]
mod number_tests {
    use super::*;

    /// Ordinary numbers keep their shortest round-trip form; runaway and tiny ones are
    /// shown with 6 significant digits instead of hundreds.
    #[test]
    fn messages_show_numbers_readably() {
        assert_eq!(num(0.5), "0.5");
        assert_eq!(num(-123456.5), "-123456.5");
        assert_eq!(num(0.0001), "0.0001");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(1e300), "1.00000e300");
        assert_eq!(num(-2.5e-300), "-2.50000e-300");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(f64::INFINITY), "inf");
        let e = Error::TimeOutsideTrajectory {
            time: 1e-300,
            start: 0.5,
            end: 1e7,
        };
        assert_eq!(
            e.to_string(),
            "the time 1.00000e-300 s is outside the trajectory, which runs from 0.5 s to 1.00000e7 s; pick a time in that span"
        );
    }
}
