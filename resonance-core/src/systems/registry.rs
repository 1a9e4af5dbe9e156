//! The registry: every built-in system by its kebab-case name, with a one-line
//! description and a constructor, so a tool (the command line, the tour, a notebook) can
//! build, simulate, analyse and draw any of them without naming its Rust type.

use std::sync::Arc;

use crate::error::{Error, Result};
use crate::linear::{LinearSystem, SingleDoFLinear};
use crate::nonlinear::NonLinearSystem;
use crate::sampling::Sampling;
use crate::system::System;
use crate::trajectory::Trajectory;

/// One built-in system of the registry: its name, what it is, and how to build it.
#[derive(Clone, Copy)]
pub struct Entry {
    /// The kebab-case name [`by_name`] takes, e.g. `"mass-spring-damper"`.
    pub name: &'static str,
    /// One line saying what the system is.
    pub description: &'static str,
    type_name: &'static str,
    kind: Kind,
    own_input: bool,
    build: fn() -> BuiltIn,
}

/// Which variant of [`BuiltIn`] an entry builds, known without building it.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    SingleDoF,
    ManyDoF,
    NonLinear,
}

impl Entry {
    /// A fresh system with the built-in defaults.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// let entry = &resonance::systems::list()[0];
    /// assert_eq!(entry.build().name(), entry.name);
    /// ```
    pub fn build(&self) -> BuiltIn {
        (self.build)()
    }

    /// Whether the system carries an input of its own (the automobile's steering), which
    /// [`BuiltIn::own_input_response`] applies.
    pub fn has_own_input(&self) -> bool {
        self.own_input
    }
}

impl std::fmt::Debug for Entry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Entry")
            .field("name", &self.name)
            .field("description", &self.description)
            .finish()
    }
}

/// A built-in system as a trait object of its family, so that any tool can run it: one
/// degree of freedom linear, many degrees of freedom linear, or nonlinear.
pub enum BuiltIn {
    /// A linear system of one degree of freedom (natural frequency, period, sinusoidal
    /// and base responses in closed form).
    SingleDoF(Box<dyn SingleDoFLinear>),
    /// A linear system of several degrees of freedom (modes, receptance, forcing).
    ManyDoF(Box<dyn LinearSystem>),
    /// A nonlinear system (an ODE solver, events and friction, linearization).
    NonLinear(Box<dyn NonLinearSystem>),
}

macro_rules! entry {
    ($name:literal, $type_name:literal, $own:literal, $variant:ident, $build:path, $description:literal) => {
        Entry {
            name: $name,
            description: $description,
            type_name: $type_name,
            kind: Kind::$variant,
            own_input: $own,
            build: || BuiltIn::$variant(Box::new($build())),
        }
    };
}

/// Every built-in system, in the course's order (as `list()` returns them).
static ENTRIES: &[Entry] = &[
    entry!(
        "book-on-cup",
        "BookOnCupSystem",
        false,
        SingleDoF,
        super::book_on_cup,
        "a book rocking without slipping on a cup"
    ),
    entry!(
        "torsional-pendulum",
        "TorsionalPendulumSystem",
        false,
        SingleDoF,
        super::torsional_pendulum,
        "a disc twisting on a torsion wire, with damping"
    ),
    entry!(
        "compound-pendulum",
        "CompoundPendulumSystem",
        false,
        SingleDoF,
        super::compound_pendulum,
        "a rigid rod swinging about a joint, by small angles"
    ),
    entry!(
        "simple-pendulum",
        "SimplePendulumSystem",
        false,
        SingleDoF,
        super::simple_pendulum,
        "a point mass on a massless rod, by small angles"
    ),
    entry!(
        "clock-pendulum",
        "ClockPendulumSystem",
        false,
        SingleDoF,
        super::clock_pendulum,
        "a clock's rod-and-bob pendulum by small angles, with viscous damping"
    ),
    entry!(
        "clock-pendulum-nonlinear",
        "ClockPendulumSystem",
        false,
        NonLinear,
        super::clock_pendulum_nonlinear,
        "a clock's rod-and-bob pendulum, swinging at any angle, with stick-slip joint friction"
    ),
    entry!(
        "mass-spring-damper",
        "MassSpringDamperSystem",
        false,
        SingleDoF,
        super::mass_spring_damper,
        "a mass on a spring and a viscous damper"
    ),
    entry!(
        "base-excitation",
        "BaseExcitationSystem",
        false,
        SingleDoF,
        super::base_excitation,
        "a mass on a spring and a damper riding on a moving base"
    ),
    entry!(
        "quarter-car",
        "SimpleQuarterCarSystem",
        false,
        SingleDoF,
        super::quarter_car,
        "a quarter car on its suspension, driven over a road"
    ),
    entry!(
        "ball-channel-pendulum",
        "BallChannelPendulumSystem",
        false,
        ManyDoF,
        super::ball_channel_pendulum,
        "a ball in a circular channel at the end of a pendulum, by small angles"
    ),
    entry!(
        "ball-channel-pendulum-nonlinear",
        "BallChannelPendulumSystem",
        false,
        NonLinear,
        super::ball_channel_pendulum_nonlinear,
        "a ball in a circular channel at the end of a pendulum, at any angles"
    ),
    entry!(
        "four-story-building",
        "FourStoryBuildingSystem",
        false,
        ManyDoF,
        super::four_story_building,
        "a four-story shear-frame building swaying sideways"
    ),
    entry!(
        "bicycle",
        "BicycleSystem",
        false,
        ManyDoF,
        super::bicycle,
        "the Whipple bicycle's lean and steer, linearized about upright running (Meijaard 2007)"
    ),
    entry!(
        "automobile-lateral",
        "AutomobileLateralSystem",
        true,
        ManyDoF,
        super::automobile_lateral,
        "a car's lateral and yaw motion at 20 m/s, with its own steering input"
    ),
];

/// Every built-in system, in the course's order.
///
/// ```
/// # extern crate resonance_core as resonance;
/// for entry in resonance::systems::list() {
///     println!("{:32} {}", entry.name, entry.description);
/// }
/// assert!(resonance::systems::list().iter().any(|e| e.name == "bicycle"));
/// ```
pub fn list() -> &'static [Entry] {
    ENTRIES
}

/// The built-in system called `name` (kebab case, as [`list`] gives them), with its
/// defaults; an unknown name is refused with the closest one and the whole list.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// use resonance::systems::BuiltIn;
/// let BuiltIn::SingleDoF(sys) = resonance::systems::by_name("mass-spring-damper")? else {
///     unreachable!("one degree of freedom")
/// };
/// assert_eq!(sys.natural_frequency()?, 10.0);
/// let err = resonance::systems::by_name("mass-sprung-damper").unwrap_err();
/// assert!(err.to_string().contains("did you mean 'mass-spring-damper'?"));
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn by_name(name: &str) -> Result<BuiltIn> {
    entry(name).map(Entry::build)
}

/// The registry entry called `name`, or the error [`by_name`] gives.
fn entry(name: &str) -> Result<&'static Entry> {
    ENTRIES.iter().find(|e| e.name == name).ok_or_else(|| {
        let available = ENTRIES.iter().map(|e| e.name);
        // Rust spells the constructors in snake case: suggest the registry's spelling.
        let kebab = name.replace('_', "-");
        let suggestion = resonance_sym::names::closest(&kebab, available.clone());
        Error::UnknownSystem {
            name: name.to_string(),
            suggestion: suggestion.map(str::to_string),
            available: available.map(str::to_string).collect(),
        }
    })
}

impl BuiltIn {
    /// The registry name (`"bicycle"`, ...); empty for a system that did not come from
    /// the registry.
    pub fn name(&self) -> &'static str {
        self.entry().map_or("", |e| e.name)
    }

    /// The registry entry this system was built from, found by its type name and family.
    fn entry(&self) -> Option<&'static Entry> {
        let kind = match self {
            BuiltIn::SingleDoF(_) => Kind::SingleDoF,
            BuiltIn::ManyDoF(_) => Kind::ManyDoF,
            BuiltIn::NonLinear(_) => Kind::NonLinear,
        };
        let type_name = self.as_system().type_name();
        ENTRIES
            .iter()
            .find(|e| e.kind == kind && e.type_name == type_name)
    }

    /// The system, for what every system has (names, values, free response, drawing).
    pub fn as_system(&self) -> &dyn System {
        match self {
            BuiltIn::SingleDoF(s) => s.as_ref(),
            BuiltIn::ManyDoF(s) => s.as_ref(),
            BuiltIn::NonLinear(s) => s.as_ref(),
        }
    }

    /// The system, for changing it.
    pub fn as_system_mut(&mut self) -> &mut dyn System {
        match self {
            BuiltIn::SingleDoF(s) => s.as_mut(),
            BuiltIn::ManyDoF(s) => s.as_mut(),
            BuiltIn::NonLinear(s) => s.as_mut(),
        }
    }

    /// The linear system, one degree of freedom or many; `None` for a nonlinear one.
    pub fn as_linear_mut(&mut self) -> Option<&mut dyn LinearSystem> {
        match self {
            BuiltIn::SingleDoF(s) => Some(s.as_mut()),
            BuiltIn::ManyDoF(s) => Some(s.as_mut()),
            BuiltIn::NonLinear(_) => None,
        }
    }

    /// The system with every coordinate and speed set to 0 (see [`System::at_rest`]).
    pub fn at_rest(mut self) -> Self {
        self.as_system_mut().set_at_rest();
        self
    }

    /// Whether the system carries an input of its own (the automobile's steering).
    pub fn has_own_input(&self) -> bool {
        self.entry().is_some_and(Entry::has_own_input)
    }

    /// The response to the system's own input (the automobile's built-in steering is
    /// its forced response); a system without one is refused, naming those that have
    /// one.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// let mut building = resonance::systems::by_name("four-story-building")?;
    /// assert!(!building.has_own_input());
    /// assert!(building.own_input_response(1.0).is_err());
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn own_input_response(&mut self, sampling: impl Into<Sampling>) -> Result<Arc<Trajectory>> {
        let (name, own) = (self.name(), self.has_own_input());
        match self.as_linear_mut() {
            Some(linear) if own => linear.forced_response_on(sampling.into()),
            _ => Err(Error::NoOwnInput {
                system: name.to_string(),
                with_input: ENTRIES
                    .iter()
                    .filter(|e| e.own_input)
                    .map(|e| e.name.to_string())
                    .collect(),
            }),
        }
    }
}

impl std::fmt::Display for BuiltIn {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(self.as_system().model(), f)
    }
}

impl std::fmt::Debug for BuiltIn {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(self, f)
    }
}
