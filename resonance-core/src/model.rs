//! The one model every system holds: its names and values, each attached function with
//! its role, resolved slots and closure together, and the latest result.
//!
//! A system type is a [`Model`] plus whatever it wants to add; [`System`](crate::System)
//! asks only for access to the model, so every response, analysis and plot is written once,
//! against the model, and works on systems built by hand, by the `#[system]` macro, from
//! energies or in another crate alike.
//!
//! Functions are attached as a [`ByName`]: a closure together with the names of its
//! arguments, made by [`by_name`] (or [`drawing_by_name`] for drawings). The names are
//! resolved to [`Slot`]s once, when the function is attached, and the slots are kept with
//! the closure, so an evaluation copies numbers from known positions and never looks a
//! name up; removing a name that something reads is refused, and removing any other name
//! moves the slots with it.

use std::fmt;
use std::ops::Deref;
use std::sync::Arc;

pub use crate::binding::{by_name, drawing_by_name, ByName};
use crate::error::{Error, Result};
use nalgebra::DMatrix;

use crate::linear::{CanonicalCoefficients, Forcing};
use crate::nonlinear::{ActionKind, Crossing, EventFn, EventRecord, Form, LevelsFn, RunStats};
use crate::nonlinear::{Solver, EQUATIONS};
use crate::parameters::{Group, Parameters, ScalarFn, Slot};
use crate::plot::Drawing;
use crate::trajectory::Trajectory;

/// How messages name a linear system's coefficient function.
pub(crate) const COEFFICIENTS: &str = "canonical coefficients function";

/// `(m, c, k)` from the resolved constants.
pub(crate) type CoefficientsFn = Arc<dyn Fn(&[f64]) -> CanonicalCoefficients + Send + Sync>;
/// `(M, C, K)` from the resolved constants.
pub(crate) type MatricesFn =
    Arc<dyn Fn(&[f64]) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) + Send + Sync>;

/// Whether a role is the coefficients' (one replaces the other).
pub(crate) fn is_coefficients(role: &Role) -> bool {
    matches!(role, Role::Coefficients(_) | Role::Matrices(_))
}

/// Whether a model's equations are linear (canonical coefficients) or nonlinear
/// (a right-hand side integrated numerically).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// `M v' + C v + K x = F(t)`, solved exactly.
    Linear,
    /// Explicit or mass-matrix equations, integrated by an ODE solver.
    NonLinear,
}

/// What an attached function does, with what it needs besides its arguments.
#[derive(Clone)]
pub(crate) enum Role {
    /// `(m, c, k)` of one degree of freedom, from constants.
    Coefficients(CoefficientsFn),
    /// `(M, C, K)`, from constants.
    Matrices(MatricesFn),
    /// The equations of motion of a nonlinear system.
    Equations(Form),
    /// Coulomb friction levels on the speed `targets[0]`.
    Friction(LevelsFn),
    /// An event: `g` crossing zero, and what to do then (its names in `targets`, a jump's
    /// arguments in `extra`).
    Event {
        name: String,
        g: EventFn,
        direction: Crossing,
        action: ActionKind,
    },
    /// A force on the coordinate `targets[0]` (a closure's arguments in `slots`).
    Forcing(Forcing),
    /// The configuration drawing.
    Drawing(Drawing),
}

/// One attached function: its role, its resolved arguments and what it acts on.
#[derive(Clone)]
pub(crate) struct Attached {
    pub role: Role,
    /// The function's arguments.
    pub slots: Vec<Slot>,
    /// Further arguments (a jump action's).
    pub extra: Vec<Slot>,
    /// The names it acts on (a friction's speed, a forcing's coordinate, an event's targets).
    pub targets: Vec<Slot>,
}

impl Attached {
    pub(crate) fn new(role: Role, slots: Vec<Slot>) -> Self {
        Self {
            role,
            slots,
            extra: Vec::new(),
            targets: Vec::new(),
        }
    }

    fn all_slots(&self) -> impl Iterator<Item = &Slot> {
        self.slots.iter().chain(&self.extra).chain(&self.targets)
    }

    fn all_slots_mut(&mut self) -> impl Iterator<Item = &mut Slot> {
        self.slots
            .iter_mut()
            .chain(self.extra.iter_mut())
            .chain(self.targets.iter_mut())
    }

    /// How messages name it ("the canonical coefficients function", ...); `ordinal` is
    /// its place among the functions of its kind, counted from 1.
    fn label(&self, p: &Parameters, ordinal: usize) -> String {
        let target = |kind: Group| {
            self.targets
                .first()
                .and_then(|s| s.group())
                .and_then(|(g, i)| p.names(g).nth(i).filter(|_| g == kind))
                .unwrap_or("?")
                .to_string()
        };
        match &self.role {
            Role::Coefficients(_) | Role::Matrices(_) => {
                format!("the {COEFFICIENTS}")
            }
            Role::Equations(_) => format!("the {EQUATIONS}"),
            Role::Friction(_) => format!("the friction on '{}'", target(Group::Speed)),
            Role::Event { name, .. } => format!("the event '{name}'"),
            Role::Forcing(_) => format!(
                "the forcing function {ordinal} on '{}'",
                target(Group::Coordinate)
            ),
            Role::Drawing(_) => format!("the {}", crate::plot::DRAWING),
        }
    }
}

/// The states of a system (coordinates, then speeds, with their current values), read
/// only: change them with `set_coordinate` and `set_speed`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let sys = resonance::systems::mass_spring_damper();
/// assert_eq!(*sys.states(), [("position", 0.0), ("velocity", 0.0)]);
/// ```
///
/// Writing through it does not compile:
///
/// ```compile_fail
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut sys = resonance::systems::mass_spring_damper();
/// sys.states()[0].1 = 1.0;
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct States<'a>(Vec<(&'a str, f64)>);

impl<'a> Deref for States<'a> {
    type Target = [(&'a str, f64)];
    fn deref(&self) -> &Self::Target {
        &self.0
    }
}

/// The definition behind every system: type name, named quantities, attached functions,
/// solver settings and the latest result.
///
/// A system type holds one and implements [`System`](crate::System) by handing it out;
/// code that knows the names in advance (a generated system) reads and writes values
/// through [`Model::slot`], [`Model::value`] and [`Model::set_value`], by index.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut model = Model::single_dof_linear("Spring");
/// model.add_constant("k", 100.0)?;
/// let k = model.slot("k")?;
/// model.set_value(k, 250.0)?;
/// assert_eq!(model.value(k)?, 250.0);
/// assert_eq!(model.parameters().constant("k")?, 250.0);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone)]
pub struct Model {
    type_name: String,
    family: Family,
    pub(crate) parameters: Parameters,
    pub(crate) functions: Vec<Attached>,
    result: Option<Arc<Trajectory>>,
    pub(crate) solver: Solver,
    pub(crate) log: Vec<EventRecord>,
    pub(crate) stats: Option<RunStats>,
}

impl Model {
    fn new(type_name: &str, family: Family, parameters: Parameters) -> Self {
        Self {
            type_name: type_name.to_string(),
            family,
            parameters,
            functions: Vec::new(),
            result: None,
            solver: Solver::default(),
            log: Vec::new(),
            stats: None,
        }
    }

    /// An empty linear model of one coordinate, printed as `type_name`.
    pub fn single_dof_linear(type_name: &str) -> Self {
        Self::new(
            type_name,
            Family::Linear,
            Parameters::with_max_coordinates(1),
        )
    }

    /// An empty linear model of any number of coordinates.
    pub fn multi_dof_linear(type_name: &str) -> Self {
        Self::new(type_name, Family::Linear, Parameters::new())
    }

    /// An empty nonlinear model of one coordinate.
    pub fn single_dof_nonlinear(type_name: &str) -> Self {
        Self::new(
            type_name,
            Family::NonLinear,
            Parameters::with_max_coordinates(1),
        )
    }

    /// An empty nonlinear model of any number of coordinates.
    pub fn multi_dof_nonlinear(type_name: &str) -> Self {
        Self::new(type_name, Family::NonLinear, Parameters::new())
    }

    /// The type name shown when printing.
    pub fn type_name(&self) -> &str {
        &self.type_name
    }

    /// Prints the model as `type_name` from now on: for a built-in that shares another's
    /// declaration under its own name.
    pub(crate) fn set_type_name(&mut self, type_name: &str) {
        self.type_name = type_name.to_string();
    }

    /// Linear or nonlinear.
    pub fn family(&self) -> Family {
        self.family
    }

    /// The named quantities, to read.
    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    /// The latest trajectory a response computed, shared rather than copied.
    pub fn result(&self) -> Option<Arc<Trajectory>> {
        self.result.clone()
    }

    /// Keeps `trajectory` as the latest result and returns it shared.
    pub(crate) fn keep(&mut self, trajectory: Trajectory) -> Arc<Trajectory> {
        let trajectory = Arc::new(trajectory);
        self.result = Some(Arc::clone(&trajectory));
        trajectory
    }

    /// Adds the constant `name`; an existing name is refused.
    pub fn add_constant(&mut self, name: &str, value: f64) -> Result<()> {
        self.parameters.add(Group::Constant, name, value)
    }

    /// Adds the coordinate `coordinate` with initial value `x0` and its speed `speed`
    /// (the time derivative) with initial value `v0`.
    pub fn add_coordinate_with_speed(
        &mut self,
        coordinate: &str,
        x0: f64,
        speed: &str,
        v0: f64,
    ) -> Result<()> {
        if coordinate == speed {
            return Err(Error::SpeedNamedLikeCoordinate {
                name: speed.to_string(),
            });
        }
        resonance_sym::names::check_name(coordinate, "coordinate")?;
        self.parameters.check_room(Group::Coordinate, coordinate)?;
        // Check the speed before anything is added, so a refusal leaves the model as it was.
        if let Some((g, _)) = self.parameters.find(speed) {
            return Err(Error::NameTaken {
                name: speed.to_string(),
                existing: g.word(),
            });
        }
        resonance_sym::names::check_name(speed, "speed")?;
        crate::error::finite(|| format!("speed '{speed}'"), v0)?;
        self.parameters.add(Group::Coordinate, coordinate, x0)?;
        self.parameters.add(Group::Speed, speed, v0)
    }

    /// Changes the existing constant `name`.
    pub fn set_constant(&mut self, name: &str, value: f64) -> Result<()> {
        self.parameters.change(Group::Constant, name, value)
    }

    /// Changes the initial value of the existing coordinate `name`.
    pub fn set_coordinate(&mut self, name: &str, value: f64) -> Result<()> {
        self.parameters.change(Group::Coordinate, name, value)
    }

    /// Changes the initial value of the existing speed `name`.
    pub fn set_speed(&mut self, name: &str, value: f64) -> Result<()> {
        self.parameters.change(Group::Speed, name, value)
    }

    /// Gives `name` a unit.
    pub fn set_unit(&mut self, name: &str, unit: &str) -> Result<()> {
        self.parameters.set_unit(name, unit)
    }

    /// Adds measurement `name`, computed by `f` from the names it was given.
    pub fn add_measurement<const N: usize, F>(&mut self, name: &str, f: ByName<N, F>) -> Result<()>
    where
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        let (names, f) = f.into_parts();
        let func: ScalarFn = Arc::new(move |args: &[f64]| f(crate::parameters::array(args)));
        self.add_measurement_function(name, &names, func)
    }

    /// Adds measurement `name`, a function of arguments known only at run time.
    pub(crate) fn add_measurement_function<S: AsRef<str>>(
        &mut self,
        name: &str,
        arguments: &[S],
        func: ScalarFn,
    ) -> Result<()> {
        let arguments: Vec<&str> = arguments.iter().map(AsRef::as_ref).collect();
        self.parameters
            .add_measurement_function(name, &arguments, func)
    }

    /// Removes the constant, coordinate (with its speed) or measurement `name`, unless a
    /// measurement or an attached function reads it.
    pub fn remove(&mut self, name: &str) -> Result<()> {
        let p = &self.parameters;
        let Some((group, index)) = p.find(name) else {
            return Err(Error::unknown_name(name, "remove", p.all_names()));
        };
        if group == Group::Speed {
            return Err(Error::SpeedRemovedAlone {
                speed: name.to_string(),
                coordinate: p
                    .names(Group::Coordinate)
                    .nth(index)
                    .unwrap_or("?")
                    .to_string(),
            });
        }
        let mut doomed = vec![(group, index, name.to_string())];
        if group == Group::Coordinate
            && let Some(speed) = p.names(Group::Speed).nth(index)
        {
            doomed.push((Group::Speed, index, speed.to_string()));
        }
        for (g, i, n) in &doomed {
            if let Some(m) = p.measurement_reading(*g, *i) {
                return Err(Error::InUse {
                    name: n.clone(),
                    user: format!("the measurement '{m}'"),
                });
            }
            let reads = |f: &Attached| f.all_slots().any(|s| s.group() == Some((*g, *i)));
            if let Some(k) = self.functions.iter().position(reads) {
                let f = &self.functions[k];
                let kind = std::mem::discriminant(&f.role);
                let same_kind = |o: &&Attached| std::mem::discriminant(&o.role) == kind;
                let ordinal = 1 + self.functions[..k].iter().filter(same_kind).count();
                return Err(Error::InUse {
                    name: n.clone(),
                    user: f.label(p, ordinal),
                });
            }
        }
        // The speed first: its index is the coordinate's, unaffected by the removal below.
        for (g, i, _) in doomed.into_iter().rev() {
            let others = self.functions.iter_mut().flat_map(Attached::all_slots_mut);
            self.parameters.remove_at(g, i, others);
        }
        Ok(())
    }

    /// The slot of `name` (a constant, coordinate, speed, measurement or `time`), for
    /// reading and writing by index.
    pub fn slot(&self, name: &str) -> Result<Slot> {
        Ok(self.parameters.resolve("Model::slot", &[name])?[0])
    }

    /// The value at `slot`: a constant, a coordinate's or speed's initial value, or a
    /// measurement computed at the current state and `time = 0` (so `time` reads 0).
    pub fn value(&self, slot: Slot) -> Result<f64> {
        self.parameters.value_at(slot)
    }

    /// Sets the constant, coordinate or speed at `slot` (checked finite).
    pub fn set_value(&mut self, slot: Slot, value: f64) -> Result<()> {
        self.parameters.set_value_at(slot, value)
    }

    /// The states: every coordinate, then every speed, with their current values.
    pub fn states(&self) -> States<'_> {
        States(self.parameters.states())
    }

    /// Whether a configuration drawing function is attached.
    pub fn has_configuration_drawing(&self) -> bool {
        self.find(|r| matches!(r, Role::Drawing(_))).is_some()
    }

    /// The "... function defined: True|False" lines of the printed form, in order.
    pub fn defined_functions(&self) -> Vec<(&'static str, bool)> {
        let equations = match self.family {
            Family::Linear => (
                "Canonical coefficients",
                self.find(|r| matches!(r, Role::Coefficients(_) | Role::Matrices(_)))
                    .is_some(),
            ),
            Family::NonLinear => (
                "Differential equations",
                self.find(|r| matches!(r, Role::Equations(_))).is_some(),
            ),
        };
        vec![
            equations,
            ("Configuration plot", self.has_configuration_drawing()),
            ("Configuration update", false),
        ]
    }

    /// The first attached function whose role matches.
    pub(crate) fn find(&self, role: impl Fn(&Role) -> bool) -> Option<&Attached> {
        self.functions.iter().find(|f| role(&f.role))
    }

    /// Attaches `function`, replacing every attached function whose role `replaces`.
    pub(crate) fn attach(&mut self, function: Attached, replaces: impl Fn(&Role) -> bool) {
        self.functions.retain(|f| !replaces(&f.role));
        self.functions.push(function);
    }

    /// Resolves the names of a function of constants only (coefficients, matrices),
    /// refusing the state and time.
    pub(crate) fn resolve_constants(&self, label: &str, names: &[String]) -> Result<Vec<Slot>> {
        let p = &self.parameters;
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        let slots = p.resolve(&format!("the {label}"), &names)?;
        for (&name, &slot) in names.iter().zip(&slots) {
            let group = match slot {
                Slot::Coordinate(_) => Some("coordinate"),
                Slot::Speed(_) => Some("speed"),
                Slot::Time => Some("time"),
                s if p.varies(s) => Some("measurement of the state"),
                _ => None,
            };
            if let Some(group) = group {
                return Err(Error::NotAConstant {
                    name: name.to_string(),
                    group,
                });
            }
        }
        Ok(slots)
    }

    /// Resolves the names of any function.
    pub(crate) fn resolve(&self, context: &str, names: &[String]) -> Result<Vec<Slot>> {
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        self.parameters.resolve(context, &names)
    }
}

impl fmt::Display for Model {
    /// The printed form (the original's layout, units appended).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let yes_no = |b: bool| if b { "True" } else { "False" };
        writeln!(f, "System name: {}", self.type_name)?;
        writeln!(f)?;
        for (label, defined) in self.defined_functions() {
            writeln!(f, "{label} function defined: {}", yes_no(defined))?;
        }
        for (title, group) in [
            ("Constants", Group::Constant),
            ("Coordinates", Group::Coordinate),
            ("Speeds", Group::Speed),
            ("Measurements", Group::Measurement),
        ] {
            writeln!(f)?;
            writeln!(f, "{title}")?;
            writeln!(f, "{}", "=".repeat(title.len()))?;
            for line in self.parameters.display_lines(group) {
                writeln!(f, "{line}")?;
            }
        }
        Ok(())
    }
}

impl fmt::Debug for Model {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}
