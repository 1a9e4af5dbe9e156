//! Model files: a system's constants, coordinates, energies, dissipation, generalized
//! forces and measurements in a small TOML file, read and checked
//! ([`ModelFile::read`]), derived by Lagrange's method ([`ModelFile::derive`]: the
//! equations of motion, their linearization, JSON and textbook LaTeX) and simulated
//! ([`ModelFile::system`], a [`LagrangianSystem`]).
//!
//! The format (a contract: these keys, exactly):
//!
//! ```toml
//! name = "sprung-pendulum"
//! description = "pendulum with a torsional spring at the pivot"
//! constants = [
//!   { name = "m", value = 1.0, unit = "kg", doc = "bob mass" },
//!   { name = "l", value = 1.0, unit = "m" },
//!   { name = "g", value = 9.81, unit = "m/s^2" },
//!   { name = "k", value = 2.0, unit = "N m/rad" },
//! ]
//! coordinates = [ { name = "theta", value = 0.1, unit = "rad", speed = "omega", speed_value = 0.0 } ]
//! kinetic = "m*l^2*omega^2/2"                 # `^` and `**` both accepted
//! potential = "m*g*l*(1 - cos(theta)) + k*theta^2/2"
//! dissipation = "0.1*omega^2/2"               # optional Rayleigh function
//! forces = { theta = "0.5*cos(3*time)" }      # optional generalized force per coordinate
//! measurements = [ { name = "bob_x", expr = "l*sin(theta)", unit = "m" } ]
//! ```
//!
//! Only `name`, `constants`, `coordinates`, `kinetic` and `potential` are required; a
//! constant needs `name` and `value`, a coordinate `name`, `value` and `speed`. Arrays keep
//! their order (coordinate order is state order). Every error names the file, line and
//! column; an unknown key lists the valid keys and suggests the closest; an expression's
//! error points at the character inside the string, with the parser's did-you-mean.
//!
//! ```
//! # extern crate resonance_core as resonance;
//! use resonance::model_file::{DeriveOptions, ModelFile};
//!
//! let text = r#"
//! name = "pendulum"
//! constants = [ { name = "m", value = 1.0 }, { name = "l", value = 2.0 }, { name = "g", value = 9.81 } ]
//! coordinates = [ { name = "theta", value = 0.0, speed = "omega" } ]
//! kinetic = "m*l^2*omega^2/2"
//! potential = "-m*g*l*cos(theta)"
//! "#;
//! let model = ModelFile::parse(text, "pendulum.toml")?;
//! let derived = model.derive(&DeriveOptions::default())?;
//! assert_eq!(derived.mass_matrix, [["l^2*m"]]);
//! assert_eq!(derived.linear.stiffness, [[9.81 * 2.0]]);
//!
//! let typo = text.replace("omega^2", "omgea^2");
//! let err = ModelFile::parse(&typo, "pendulum.toml").unwrap_err();
//! assert_eq!(err.to_string(), "pendulum.toml:5:18: in 'kinetic', column 7: unknown name \
//!     'omgea'; did you mean 'omega'?; declared names: m, l, g, theta, omega");
//! # Ok::<(), resonance::Error>(())
//! ```
//!
//! Files: this one ([`ModelFile`] and the checks of names and expressions), `reader`
//! (the TOML walked with the place of every key), `derivation` ([`Derivation`], its
//! JSON, text and LaTeX), `generate` ([`n_link_pendulum`]) and `generated_crate`
//! ([`generate_crate`]: a standalone crate of the model as plain Rust).

mod derivation;
mod generate;
mod generated_crate;
mod reader;

pub use derivation::{About, Derivation, DeriveOptions, LinearPart};
pub use generate::{n_link_pendulum, MAX_LINKS};
pub use generated_crate::{generate_crate, CrateOptions, GeneratedCrate, ResonanceDependency};

use std::collections::HashMap;
use std::ops::Range;
use std::path::Path;

use resonance_sym::{EquationsOfMotion, Expr, Lagrange, Scope};

use crate::derived::{ExpressionMeasurements, LagrangianSystem};
use crate::error::{Error, Result};
use crate::system::System;
use reader::{Source, Table, Text};

/// The keys of the model, of a constant, a coordinate and a measurement.
const MODEL_KEYS: [&str; 9] = [
    "name",
    "description",
    "constants",
    "coordinates",
    "kinetic",
    "potential",
    "dissipation",
    "forces",
    "measurements",
];
const CONSTANT_KEYS: [&str; 4] = ["name", "value", "unit", "doc"];
const COORDINATE_KEYS: [&str; 5] = ["name", "value", "unit", "speed", "speed_value"];
const MEASUREMENT_KEYS: [&str; 3] = ["name", "expr", "unit"];

const MODEL_HINT: &str = "a model file needs name, constants, coordinates, kinetic and potential \
    (description, dissipation, forces and measurements are optional)";
const CONSTANT_HINT: &str = "a constant needs name and value (unit and doc are optional), \
    for example { name = \"m\", value = 1.0, unit = \"kg\" }";
const COORDINATE_HINT: &str = "a coordinate needs name, value and speed (unit and speed_value \
    are optional), for example { name = \"theta\", value = 0.1, unit = \"rad\", speed = \"omega\" }";
const MEASUREMENT_HINT: &str = "a measurement needs name and expr (unit is optional), \
    for example { name = \"bob_x\", expr = \"l*sin(theta)\", unit = \"m\" }";

/// A named constant of a model file.
#[derive(Clone, Debug, PartialEq)]
pub struct Constant {
    /// Its name.
    pub name: String,
    /// Its value.
    pub value: f64,
    /// Its unit, if given.
    pub unit: Option<String>,
    /// What it is, if given.
    pub doc: Option<String>,
}

/// A generalized coordinate of a model file, with its speed.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordinate {
    /// Its name.
    pub name: String,
    /// Its initial value (and the default operating point of the linearization).
    pub value: f64,
    /// Its unit, if given (the speed's is this unit per second).
    pub unit: Option<String>,
    /// The name of its speed.
    pub speed: String,
    /// The speed's initial value (0 unless given).
    pub speed_value: f64,
}

/// A measurement of a model file: an expression of the constants, coordinates, speeds,
/// earlier measurements and `time`.
#[derive(Clone, Debug, PartialEq)]
pub struct Measurement {
    /// Its name.
    pub name: String,
    /// The expression, as written.
    pub expr: String,
    /// Its unit, if given.
    pub unit: Option<String>,
}

/// A model file, read and checked: its names and values, its energies as written and the
/// equations of motion they give.
#[derive(Clone, Debug)]
pub struct ModelFile {
    file: String,
    name: String,
    description: Option<String>,
    constants: Vec<Constant>,
    coordinates: Vec<Coordinate>,
    measurements: Vec<Measurement>,
    kinetic: String,
    potential: String,
    dissipation: Option<String>,
    forces: Vec<(String, String)>,
    equations: EquationsOfMotion,
}

/// Where a name was declared, for the message of a second declaration.
struct Declared {
    kind: &'static str,
    line: usize,
}

impl ModelFile {
    /// Reads and checks the model file at `path` (see the [module](self) for the format).
    pub fn read(path: impl AsRef<Path>) -> Result<ModelFile> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| Error::ModelFileRead {
            path: path.display().to_string(),
            source,
        })?;
        ModelFile::parse(&text, &path.display().to_string())
    }

    /// Reads and checks the model in `text`; `file` names it in messages.
    pub fn parse(text: &str, file: &str) -> Result<ModelFile> {
        let source = Source { file, text };
        let document = toml::de::DeTable::parse(text).map_err(|e| {
            let start = e.span().map_or(0, |s| s.start);
            source.error_at(start, format!("this is not valid TOML: {}", e.message()))
        })?;
        let top = Table::new(
            &source,
            "the model".into(),
            (document.get_ref(), document.span()),
            &MODEL_KEYS,
            MODEL_HINT,
        )?;
        Reading::new(&source).read(&top)
    }

    /// The file name the model was read from (as given to [`parse`](Self::parse)).
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The model's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The model's description, if it has one.
    pub fn description(&self) -> Option<&str> {
        self.description.as_deref()
    }

    /// The constants, in the file's order.
    pub fn constants(&self) -> &[Constant] {
        &self.constants
    }

    /// The coordinates with their speeds, in the file's order (the order of the state).
    pub fn coordinates(&self) -> &[Coordinate] {
        &self.coordinates
    }

    /// The measurements, in the file's order.
    pub fn measurements(&self) -> &[Measurement] {
        &self.measurements
    }

    /// The kinetic energy, potential energy and dissipation function as written.
    pub fn energies(&self) -> (&str, &str, Option<&str>) {
        (&self.kinetic, &self.potential, self.dissipation.as_deref())
    }

    /// The generalized forces as written, by coordinate.
    pub fn forces(&self) -> &[(String, String)] {
        &self.forces
    }

    /// The equations of motion `M(q, t) q̈ = f(q, q̇, t)` by Lagrange's method.
    pub fn equations_of_motion(&self) -> &EquationsOfMotion {
        &self.equations
    }

    /// Changes the value of a constant, or the initial value of a coordinate or speed
    /// (also the operating point of [`derive`](Self::derive) for a coordinate). An unknown
    /// name is an error with the closest name.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// # let text = "name = \"x\"\nconstants = [{ name = \"m\", value = 1.0 }]\n\
    /// #     coordinates = [{ name = \"x\", value = 0.0, speed = \"v\" }]\n\
    /// #     kinetic = \"m*v^2/2\"\npotential = \"x^2/2\"\n";
    /// let mut model = resonance::model_file::ModelFile::parse(text, "x.toml")?;
    /// model.set("m", 2.0)?;
    /// assert_eq!(model.constants()[0].value, 2.0);
    /// assert_eq!(model.set("M", 2.0).unwrap_err().to_string(),
    ///     "unknown name 'M' in the model file x.toml (did you mean 'm'?); \
    ///      the system has: m, x, v");
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn set(&mut self, name: &str, value: f64) -> Result<()> {
        if !value.is_finite() {
            return Err(Error::NonFinite {
                what: format!("the value of '{name}'"),
                value,
            });
        }
        if let Some(c) = self.constants.iter_mut().find(|c| c.name == name) {
            c.value = value;
            return Ok(());
        }
        for q in &mut self.coordinates {
            if q.name == name {
                q.value = value;
                return Ok(());
            }
            if q.speed == name {
                q.speed_value = value;
                return Ok(());
            }
        }
        Err(Error::unknown_name(
            name,
            format!("the model file {}", self.file),
            self.state_names(),
        ))
    }

    /// The constants, coordinates and speeds, in that order.
    fn state_names(&self) -> Vec<String> {
        let mut names: Vec<String> = self.constants.iter().map(|c| c.name.clone()).collect();
        for q in &self.coordinates {
            names.push(q.name.clone());
            names.push(q.speed.clone());
        }
        names
    }

    /// The nonlinear system of the equations of motion: the constants at their values
    /// and with their units, the coordinates and speeds at their initial values, the
    /// measurements; every response, analysis and plot of a nonlinear system works on it,
    /// and [`LagrangianSystem::linear_system`] gives its linearization.
    pub fn system(&self) -> Result<LagrangianSystem> {
        self.system_inner().map_err(|e| self.located(e))
    }

    fn system_inner(&self) -> Result<LagrangianSystem> {
        let values: Vec<(&str, f64)> = self
            .constants
            .iter()
            .map(|c| (c.name.as_str(), c.value))
            .collect();
        let mut sys = LagrangianSystem::new(self.equations.clone(), &values)?;
        for c in &self.constants {
            if let Some(unit) = &c.unit {
                sys.set_unit(&c.name, unit)?;
            }
        }
        for q in &self.coordinates {
            sys.set_coordinate(&q.name, q.value)?;
            sys.set_speed(&q.speed, q.speed_value)?;
            if let Some(unit) = &q.unit {
                sys.set_unit(&q.name, unit)?;
                sys.set_unit(&q.speed, &format!("{unit}/s"))?;
            }
        }
        for m in &self.measurements {
            sys.add_measurement_expression(&m.name, m.expr.as_str())?;
            if let Some(unit) = &m.unit {
                sys.set_unit(&m.name, unit)?;
            }
        }
        Ok(sys)
    }

    /// `error` with this file's name in front.
    fn located(&self, error: Error) -> Error {
        match error {
            e @ (Error::ModelFile { .. } | Error::InModelFile { .. }) => e,
            e => Error::InModelFile {
                file: self.file.clone(),
                error: Box::new(e),
            },
        }
    }
}

/// The state of reading one file: the source, the names declared so far and the scope.
struct Reading<'s, 'a> {
    source: &'s Source<'a>,
    declared: HashMap<String, Declared>,
    scope: Scope,
}

impl<'s, 'a> Reading<'s, 'a> {
    fn new(source: &'s Source<'a>) -> Self {
        Reading {
            source,
            declared: HashMap::new(),
            scope: Scope::new(),
        }
    }

    fn read(mut self, top: &Table) -> Result<ModelFile> {
        let source = self.source;
        let name = top.required_string("name")?.value;
        let description = top.string("description")?.map(|t| t.value);
        let constant_tables = top
            .tables("constants", "constant", "{ name = \"m\", value = 1.0 }")?
            .ok_or_else(|| top.missing("constants"))?;
        let mut constants = Vec::new();
        for (i, t) in constant_tables.into_iter().enumerate() {
            let mut entry = Table::new(
                source,
                format!("constant {}", i + 1),
                t,
                &CONSTANT_KEYS,
                CONSTANT_HINT,
            )?;
            let name = entry.required_string("name")?;
            entry.rename(format!("constant {} ('{}')", i + 1, name.value));
            let value = entry.required_number("value")?;
            self.declare(&name, "a constant")?;
            self.scope
                .constant(&name.value)
                .map_err(|e| source.error(&name.span, e.to_string()))?;
            constants.push(Constant {
                name: name.value,
                value,
                unit: entry.string("unit")?.map(|t| t.value),
                doc: entry.string("doc")?.map(|t| t.value),
            });
        }
        let coordinate_tables = top
            .tables(
                "coordinates",
                "coordinate",
                "{ name = \"theta\", value = 0.1, speed = \"omega\" }",
            )?
            .ok_or_else(|| top.missing("coordinates"))?;
        if coordinate_tables.is_empty() {
            let span = top.get("coordinates").map_or(0..0, |v| v.span());
            return Err(source.error(
                &span,
                format!("'coordinates' is empty, but Lagrange's method needs at least one generalized coordinate; {COORDINATE_HINT}"),
            ));
        }
        let mut coordinates = Vec::new();
        for (i, t) in coordinate_tables.into_iter().enumerate() {
            let mut entry = Table::new(
                source,
                format!("coordinate {}", i + 1),
                t,
                &COORDINATE_KEYS,
                COORDINATE_HINT,
            )?;
            let name = match (entry.string("name")?, entry.string("speed")?) {
                (Some(name), _) => name,
                (None, Some(speed)) => {
                    return Err(source.error(
                        &speed.span,
                        format!(
                            "{} has the speed '{}' but no coordinate name: a speed belongs to the coordinate declared with it; add name, for example {{ name = \"theta\", value = 0.1, speed = \"{}\" }}",
                            entry.what(),
                            speed.value,
                            speed.value
                        ),
                    ))
                }
                (None, None) => return Err(entry.missing("name")),
            };
            entry.rename(format!("coordinate {} ('{}')", i + 1, name.value));
            let speed = entry.required_string("speed")?;
            let value = entry.required_number("value")?;
            self.declare(&name, "a coordinate")?;
            self.declare(&speed, "a speed")?;
            self.scope
                .coordinate_with_speed(&name.value, &speed.value)
                .map_err(|e| source.error(&name.span, e.to_string()))?;
            coordinates.push(Coordinate {
                name: name.value,
                value,
                unit: entry.string("unit")?.map(|t| t.value),
                speed: speed.value,
                speed_value: entry.number("speed_value")?.unwrap_or(0.0),
            });
        }
        let kinetic = top.required_string("kinetic")?;
        let potential = top.required_string("potential")?;
        let dissipation = top.string("dissipation")?;
        let forces = top.string_table("forces", "{ theta = \"T0*cos(w*time)\" }")?;
        let measurements = self.measurements(top)?;
        let equations = self.derive(&kinetic, &potential, dissipation.as_ref(), &forces)?;
        Ok(ModelFile {
            file: source.file.to_string(),
            name,
            description,
            constants,
            coordinates,
            measurements,
            kinetic: kinetic.value,
            potential: potential.value,
            dissipation: dissipation.map(|t| t.value),
            forces: forces
                .into_iter()
                .map(|(k, v)| (k.value, v.value))
                .collect(),
            equations,
        })
    }

    /// Records the declaration of `name` as `kind`, refusing a second one.
    fn declare(&mut self, name: &Text, kind: &'static str) -> Result<()> {
        let (line, _) = self.source.position(name.span.start);
        if let Some(first) = self.declared.get(&name.value) {
            let again = if first.kind == kind {
                "again".to_string()
            } else {
                format!("and as {kind}")
            };
            return Err(self.source.error(
                &name.span,
                format!(
                    "'{}' is declared twice: as {} on line {} {again} here; each name names one quantity, so rename one of them",
                    name.value, first.kind, first.line
                ),
            ));
        }
        self.declared
            .insert(name.value.clone(), Declared { kind, line });
        Ok(())
    }

    fn measurements(&mut self, top: &Table) -> Result<Vec<Measurement>> {
        let source = self.source;
        let tables = top
            .tables(
                "measurements",
                "measurement",
                "{ name = \"bob_x\", expr = \"l*sin(theta)\" }",
            )?
            .unwrap_or_default();
        // A measurement may read earlier ones, which its scope holds as constants.
        let mut scope = self.scope.clone();
        let mut out = Vec::new();
        for (i, t) in tables.into_iter().enumerate() {
            let mut entry = Table::new(
                source,
                format!("measurement {}", i + 1),
                t,
                &MEASUREMENT_KEYS,
                MEASUREMENT_HINT,
            )?;
            let name = entry.required_string("name")?;
            entry.rename(format!("measurement {} ('{}')", i + 1, name.value));
            let expr = entry.required_string("expr")?;
            self.declare(&name, "a measurement")?;
            resonance_sym::names::check_name(&name.value, "measurement")
                .map_err(|e| source.error(&name.span, e.to_string()))?;
            self.expression(&scope, &expr, &format!("'expr' of {}", entry.what()))?;
            scope
                .constant(&name.value)
                .map_err(|e| source.error(&name.span, e.to_string()))?;
            out.push(Measurement {
                name: name.value,
                expr: expr.value,
                unit: entry.string("unit")?.map(|t| t.value),
            });
        }
        Ok(out)
    }

    /// Parses `text` with `scope`; a parse error points at its column inside the string.
    fn expression(&self, scope: &Scope, text: &Text, place: &str) -> Result<Expr> {
        scope.parse(&text.value).map_err(|e| {
            let at = parse_column(&e)
                .and_then(|c| self.source.offset_in_string(&text.span, &text.value, c))
                .unwrap_or(text.span.start);
            self.source.error_at(at, format!("in {place}, {e}"))
        })
    }

    /// The equations of motion of the energies, dissipation and forces.
    fn derive(
        &self,
        kinetic: &Text,
        potential: &Text,
        dissipation: Option<&Text>,
        forces: &[(Text, Text)],
    ) -> Result<EquationsOfMotion> {
        let source = self.source;
        let scope = &self.scope;
        let mut lm = Lagrange::new(scope).map_err(|e| source.error_at(0, e.to_string()))?;
        let t = self.expression(scope, kinetic, "'kinetic'")?;
        lm.kinetic_energy(t)
            .map_err(at(source, &kinetic.span, "'kinetic'"))?;
        let v = self.expression(scope, potential, "'potential'")?;
        lm.potential_energy(v)
            .map_err(at(source, &potential.span, "'potential'"))?;
        if let Some(r) = dissipation {
            let e = self.expression(scope, r, "'dissipation'")?;
            lm.dissipation(e)
                .map_err(at(source, &r.span, "'dissipation'"))?;
        }
        for (coordinate, force) in forces {
            let place = format!("'forces.{}'", coordinate.value);
            let is_coordinate = scope
                .get(&coordinate.value)
                .is_some_and(|e| e.derivative_order() == Some(0));
            if !is_coordinate {
                // The symbolic layer's message says what the name is and what to use.
                let e = lm
                    .generalized_force(&coordinate.value, "0")
                    .err()
                    .map(unwrap_in)
                    .map_or_else(String::new, |e| e.to_string());
                return Err(source.error(&coordinate.span, format!("in 'forces': {e}")));
            }
            let q = self.expression(scope, force, &place)?;
            lm.generalized_force(&coordinate.value, q)
                .map_err(at(source, &force.span, &place))?;
        }
        lm.equations_of_motion()
            .map_err(at(source, &kinetic.span, "the equations of motion"))
    }
}

/// The symbolic layer's error about the string at `span` (written as `place`).
fn at<'x>(
    source: &'x Source,
    span: &'x Range<usize>,
    place: &'x str,
) -> impl FnOnce(resonance_sym::Error) -> Error + 'x {
    move |e| source.error(span, format!("in {place}: {}", unwrap_in(e)))
}

/// The error inside the symbolic layer's "in the kinetic energy: ..." wrapper.
fn unwrap_in(e: resonance_sym::Error) -> resonance_sym::Error {
    match e {
        resonance_sym::Error::In { error, .. } => unwrap_in(*error),
        e => e,
    }
}

/// The 1-based column of a parser error, if it has one.
fn parse_column(e: &resonance_sym::Error) -> Option<usize> {
    use resonance_sym::Error as E;
    match e {
        E::Syntax { column, .. }
        | E::UnknownName { column, .. }
        | E::UnknownFunction { column, .. }
        | E::NotDifferentiable { column, .. }
        | E::Notation { column, .. }
        | E::DivisionByZero { column }
        | E::NotFiniteResult { column }
        | E::TooDeep { column, .. } => Some(*column),
        E::In { error, .. } => parse_column(error),
        _ => None,
    }
}
