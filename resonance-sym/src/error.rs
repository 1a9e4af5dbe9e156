//! The one error type of `resonance-sym`.

use thiserror::Error;

use crate::names::with_article;

/// What can go wrong in the symbolic crate. Messages name the offending item and the fix.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A name that is not an ASCII identifier.
    #[error("'{name}' is not a valid {what} name: use ASCII letters, digits and '_', starting with a letter or '_' (for example '{}')", suggest_identifier(.name))]
    InvalidName {
        /// The refused name.
        name: String,
        /// What it was to name: "constant", "coordinate", ...
        what: &'static str,
    },
    /// `time`, in any case, is the simulation time.
    #[error("'{name}' cannot be {} name: 'time' (in any case) is reserved for the simulation time; choose another name such as 't0' or 'duration'", with_article(.what))]
    ReservedTime {
        /// The refused name.
        name: String,
        /// What it was to name.
        what: &'static str,
    },
    /// A name ending in a suffix the library appends itself.
    #[error("'{name}' cannot be {} name: the suffix '{suffix}' is reserved (the library adds _acc, __hist and __futr to names itself); choose another name", with_article(.what))]
    ReservedSuffix {
        /// The refused name.
        name: String,
        /// What it was to name.
        what: &'static str,
        /// The reserved suffix it ends with.
        suffix: &'static str,
    },
    /// A name that a response uses for one of its columns.
    #[error("'{name}' cannot be {} name: it is the name of a response column; choose another name", with_article(.what))]
    ReservedColumn {
        /// The refused name.
        name: String,
        /// What it was to name.
        what: &'static str,
    },
    /// `pi` names the built-in constant π.
    #[error(
        "'{name}' cannot be {} name: it is the built-in constant π; choose another name",
        with_article(.what)
    )]
    BuiltinName {
        /// The refused name.
        name: String,
        /// What it was to name.
        what: &'static str,
    },
    /// `t`, which expressions read as time.
    #[error("'t' cannot be {} name: `t` means time in expressions (cos(w*t) is cos(w*time)); name the {what} 'thickness' or 't0'", with_article(.what))]
    TimeAlias {
        /// What it was to name.
        what: &'static str,
    },
    /// A name declared twice (or a coordinate and its speed sharing one name).
    #[error("'{name}' is declared twice; each name may name one quantity only")]
    Redeclared {
        /// The repeated name.
        name: String,
    },
    /// A rational with a zero denominator.
    #[error("the rational {num}/0 has a zero denominator")]
    ZeroDenominator {
        /// The numerator given.
        num: i64,
    },
    /// NaN or an infinity where a finite number is needed.
    #[error("{value} is not a finite number; expressions hold finite numbers only")]
    NotFinite {
        /// The refused value, as text (`NaN`, `inf`).
        value: String,
    },
    /// Differentiation with respect to something that is not a variable.
    #[error("cannot differentiate with respect to '{what}': it is not a variable (a constant, time, a coordinate or one of its time derivatives)")]
    NotAVariable {
        /// The expression given as the variable.
        what: String,
    },
    /// A time derivative of order above 255.
    #[error("the time derivative of '{name}' of order above 255 is not supported")]
    DerivativeOrder {
        /// The coordinate.
        name: String,
    },
    /// Text that does not follow the grammar.
    #[error("column {column}: expected {expected}, found {found}")]
    Syntax {
        /// 1-based column (in characters) of the offending spot.
        column: usize,
        /// What would have been accepted there.
        expected: String,
        /// What was there, quoted, or "the end of the text".
        found: String,
    },
    /// A name that is not declared.
    #[error("column {column}: unknown name '{name}'{}; declared names: {declared}", did_you_mean(.suggestion))]
    UnknownName {
        /// 1-based column of the name.
        column: usize,
        /// The unknown name.
        name: String,
        /// The closest declared name, if one is close.
        suggestion: Option<String>,
        /// The declared names, in declaration order.
        declared: String,
    },
    /// A function that does not exist.
    #[error("column {column}: unknown function '{name}'{}; functions: sin, cos, tan, exp, ln, log, sqrt, abs, sign, sinh, cosh, tanh, asin, acos, atan, atan2", did_you_mean(.suggestion))]
    UnknownFunction {
        /// 1-based column of the name.
        column: usize,
        /// The unknown function name.
        name: String,
        /// The closest function name, if one is close.
        suggestion: Option<String>,
    },
    /// A `'` (time derivative) after something that is not a coordinate or a speed.
    #[error("column {column}: ' (time derivative) follows '{name}', which is {kind}; only a coordinate or one of its derivatives takes '")]
    NotDifferentiable {
        /// 1-based column of the `'`.
        column: usize,
        /// The name before it.
        name: String,
        /// What that name is ("a constant", "time").
        kind: &'static str,
    },
    /// Text a student often writes that means something else here (`np.sin`, `e^x`,
    /// `xdot`, `//`, a decimal comma, an unmatched `)`), with what to write instead.
    #[error("column {column}: {found}; {instead}")]
    Notation {
        /// 1-based column (in characters) of the offending spot.
        column: usize,
        /// What was written, and why it does not mean what it seems to.
        found: String,
        /// What to write instead.
        instead: String,
    },
    /// A division by an exact zero (or zero to a negative power).
    #[error("column {column}: division by zero")]
    DivisionByZero {
        /// 1-based column of the operator.
        column: usize,
    },
    /// An operation of the text whose numeric result is not a finite float.
    #[error("column {column}: the result of this operation is not a finite number")]
    NotFiniteResult {
        /// 1-based column of the operator or function.
        column: usize,
    },
    /// Text nested too deeply to parse safely.
    #[error("column {column}: the expression nests deeper than {limit} levels")]
    TooDeep {
        /// 1-based column where the limit was passed.
        column: usize,
        /// The nesting limit.
        limit: usize,
    },
    /// An input of a compiled program that is not a variable, or given twice.
    #[error("input '{what}' of the program is {problem}; inputs are distinct variables (constants, time, coordinates and their derivatives)")]
    BadInput {
        /// The input.
        what: String,
        /// "not a variable" or "given twice".
        problem: &'static str,
    },
    /// A variable of a compiled expression that is not among the inputs.
    #[error("the expressions use '{name}', which is not among the inputs{}; inputs: {inputs}", did_you_mean(.suggestion))]
    Unbound {
        /// The variable.
        name: String,
        /// The closest input, if one is close.
        suggestion: Option<String>,
        /// The inputs, in order.
        inputs: String,
    },
    /// A slice of the wrong length.
    #[error("{what} has length {found}, expected {expected}")]
    Length {
        /// Which argument.
        what: &'static str,
        /// The length needed.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// Text of an input that failed, with where it was given.
    #[error("in the {place}: {error}")]
    In {
        /// Which input: "kinetic energy", "generalized force on 'x'", ...
        place: String,
        /// What went wrong there.
        error: Box<Error>,
    },
    /// An input of Lagrange's method that uses a name it does not know.
    #[error("the {place} uses '{name}', which is not declared{}; declared names: {declared}", did_you_mean(&.suggestion.as_deref().map(str::to_string)))]
    Undeclared {
        /// The name.
        name: String,
        /// Where it appears (boxed, like `declared`, to keep the error small: results of
        /// the recursive parser carry it).
        place: Box<str>,
        /// The closest declared name, if one is close.
        suggestion: Option<Box<str>>,
        /// The names that may be used there.
        declared: Box<str>,
    },
    /// A speed where a coordinate is needed.
    #[error("'{name}' is the speed of the coordinate '{coordinate}', but {place} needs a coordinate; use '{coordinate}'")]
    SpeedAsCoordinate {
        /// The speed given.
        name: String,
        /// Its coordinate.
        coordinate: String,
        /// Where it was given.
        place: String,
    },
    /// A name of the wrong kind.
    #[error("'{name}' is {kind}, but {place} needs {needed}")]
    WrongKind {
        /// The name given.
        name: String,
        /// What it is.
        kind: &'static str,
        /// Where it was given.
        place: Box<str>,
        /// What is needed there.
        needed: &'static str,
    },
    /// An acceleration in an energy, the dissipation function or a generalized force.
    #[error("the {place} uses the acceleration '{name}'; energies, the dissipation function and generalized forces may use the coordinates, their speeds, constants and time, but not accelerations")]
    AccelerationInInput {
        /// The acceleration.
        name: String,
        /// Where it appears.
        place: String,
    },
    /// A speed in the potential energy.
    #[error("the potential energy uses the speed '{name}', but a potential energy depends only on the coordinates, constants and time; put terms with speeds in the kinetic energy, or in the dissipation function if they dissipate energy")]
    SpeedInPotential {
        /// The speed.
        name: String,
    },
    /// Lagrange's method without coordinates.
    #[error("Lagrange's method needs at least one generalized coordinate; declare one in the scope, for example `s.coordinate_with_speed(\"theta\", \"omega\")`")]
    NoCoordinates,
    /// A speed the kinetic energy does not depend on.
    #[error("the kinetic energy does not depend on the speed '{speed}', so row '{speed}' of the mass matrix is zero and its acceleration cannot be found: every coordinate needs inertia; check the kinetic energy for a missing term")]
    MassMatrixZeroRow {
        /// The speed.
        speed: String,
    },
    /// A mass matrix singular at every point tried.
    #[error("the mass matrix is singular (smallest to largest pivot {ratio} at generic states): the accelerations cannot be found; check the kinetic energy for two coordinates that describe the same motion")]
    SingularMassMatrix {
        /// The smallest over the largest pivot of the elimination, as text (`0e0`).
        ratio: String,
    },
    /// A name given twice in a list that takes each once.
    #[error("'{name}' is given twice in {place}; give each once")]
    Repeated {
        /// The repeated name.
        name: String,
        /// Where: "the operating point", "the list of generalized coordinates".
        place: &'static str,
    },
    /// A value in an operating point that uses something other than the constants.
    #[error("the value of '{name}' in the operating point uses {kind} '{uses}', but a value there may use only the constants ({constants}); give the number or an expression of the constants")]
    PointValue {
        /// The coordinate or speed whose value it is (boxed, like the others, to keep the
        /// error small).
        name: Box<str>,
        /// The name it uses.
        uses: Box<str>,
        /// What that is: "the coordinate", "the speed", "time".
        kind: &'static str,
        /// The constants.
        constants: Box<str>,
    },
    /// A term of Rayleigh's dissipation function without a speed.
    #[error("the dissipation function has the term {term}, which uses no speed: Rayleigh's dissipation function is a function of the speeds (c*{speed}^2/2 gives the damping force c*{speed}); write the term with a speed, or put a force of the coordinates in the potential energy or a generalized force")]
    DissipationWithoutSpeed {
        /// The term.
        term: String,
        /// A speed, for the example.
        speed: String,
    },
    /// A diagonal entry of the mass matrix that no positive constants make positive.
    #[error("the kinetic energy gives the speed '{speed}' the inertia {entry} (its diagonal entry of the mass matrix), which is negative or zero for every positive value of the constants: a kinetic energy is positive for every motion; check the signs of the terms of the kinetic energy with '{speed}' (a mass m at speed v has m*v^2/2)")]
    NegativeInertia {
        /// The speed.
        speed: String,
        /// The diagonal entry.
        entry: String,
    },
    /// A mass matrix singular at the operating point of a linearization.
    #[error("the mass matrix is singular at the operating point {point} (smallest to largest pivot {ratio} for generic positive constants): the accelerations there cannot be found from the kinetic energy, so no linear system describes the motion near it; choose another operating point, or coordinates that are not singular there (a spherical pendulum at its pole, for example)")]
    SingularMassMatrixAt {
        /// The operating point, `q = value, ...`.
        point: String,
        /// The smallest over the largest pivot, as text.
        ratio: String,
    },
    /// An operating point that is not an equilibrium.
    #[error("the operating point {point} is not an equilibrium: the generalized forces there do not vanish ({residual}); choose an equilibrium, or call linearize_anyway to linearize about it all the same")]
    NotAnEquilibrium {
        /// The operating point, `q = value, ...`.
        point: String,
        /// The remaining forces, `on q: force, ...`.
        residual: String,
    },
}

/// A valid identifier close to `name`, for the example in the message.
fn suggest_identifier(name: &str) -> String {
    let mut out: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, '_');
    }
    out
}

/// `; did you mean 'x'?` or nothing.
fn did_you_mean(suggestion: &Option<String>) -> String {
    match suggestion {
        Some(s) => format!("; did you mean '{s}'?"),
        None => String::new(),
    }
}
