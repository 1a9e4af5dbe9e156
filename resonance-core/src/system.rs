//! The `System` trait every system implements, and how a system prints.

use std::fmt;
use std::sync::Arc;

use crate::error::{Error, Result};
use crate::parameters::{Group, Parameters};
use crate::trajectory::Trajectory;

/// A system: named constants, coordinates, speeds (speed i is the time derivative of
/// coordinate i) and measurements, plus a model of its motion.
///
/// Implementers provide the four required methods; everything a student calls to set up a
/// system (`set_constant`, `add_measurement`, ...) is provided on top of them, so systems
/// written by hand, by the `#[system]` macro or derived from energies behave alike.
pub trait System {
    /// The type name shown when printing, e.g. `SingleDoFLinearSystem`.
    fn type_name(&self) -> &str;

    /// The named quantities.
    fn parameters(&self) -> &Parameters;

    /// The named quantities, for changing them.
    fn parameters_mut(&mut self) -> &mut Parameters;

    /// The latest trajectory a response computed, shared rather than copied.
    fn result(&self) -> Option<Arc<Trajectory>>;

    /// The "... function defined: True|False" lines of the printed form, in order.
    fn defined_functions(&self) -> Vec<(&'static str, bool)>;

    /// Sets constant `name` to `value`, adding it if new.
    fn set_constant(&mut self, name: &str, value: f64) -> Result<()> {
        self.parameters_mut().set_constant(name, value)
    }

    /// Sets coordinate `name` to its initial value, adding it if new.
    fn set_coordinate(&mut self, name: &str, value: f64) -> Result<()> {
        self.parameters_mut().set_coordinate(name, value)
    }

    /// Sets speed `name` to its initial value, adding it if new.
    fn set_speed(&mut self, name: &str, value: f64) -> Result<()> {
        self.parameters_mut().set_speed(name, value)
    }

    /// Gives `name` a unit (`"kg"`, `"rad"`, ...). A speed without one uses its
    /// coordinate's unit per second; an acceleration column its coordinate's per second².
    fn set_unit(&mut self, name: &str, unit: &str) -> Result<()> {
        self.parameters_mut().set_unit(name, unit)
    }

    /// The value of constant `name`.
    fn constant(&self, name: &str) -> Result<f64> {
        self.parameters().constant(name)
    }

    /// The initial value of coordinate `name`.
    fn coordinate(&self, name: &str) -> Result<f64> {
        self.parameters().coordinate(name)
    }

    /// The initial value of speed `name`.
    fn speed(&self, name: &str) -> Result<f64> {
        self.parameters().speed(name)
    }

    /// Measurement `name`, computed afresh at the current state and `time = 0`.
    fn measurement(&self, name: &str) -> Result<f64> {
        self.parameters().measurement(name)
    }

    /// The states: the coordinates, then the speeds, with their current values.
    fn states(&self) -> Vec<(&str, f64)> {
        self.parameters().states()
    }

    /// Adds measurement `name`, computed by `f` from the named `arguments` (constants,
    /// coordinates, speeds, measurements added earlier, and `time`). The names are
    /// resolved now, once; responses then add it as a column.
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut sys = SingleDoFLinearSystem::new();
    /// sys.set_constant("m", 2.0)?;
    /// sys.set_coordinate("x", 0.0)?;
    /// sys.set_speed("v", 3.0)?;
    /// sys.add_measurement("KE", ["m", "v"], |[m, v]| m * v * v / 2.0)?;
    /// assert_eq!(sys.measurement("KE")?, 9.0);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn add_measurement<const N: usize, F>(
        &mut self,
        name: &str,
        arguments: [&str; N],
        f: F,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        self.parameters_mut().add_measurement(name, arguments, f)
    }

    /// Removes the constant, coordinate, speed or measurement `name`, unless a function
    /// or measurement reads it.
    fn remove(&mut self, name: &str) -> Result<()> {
        self.parameters_mut().remove(name)
    }

    /// Checks that every coordinate has its speed.
    fn check_speeds(&self) -> Result<()> {
        let p = self.parameters();
        let (coordinates, speeds) = (p.count(Group::Coordinate), p.count(Group::Speed));
        if coordinates != speeds {
            return Err(Error::SpeedCountMismatch {
                coordinates,
                speeds,
            });
        }
        Ok(())
    }
}

/// Writes the printed form of a system (the original's layout, units appended).
///
/// ```text
/// System name: SingleDoFLinearSystem
///
/// Canonical coefficients function defined: True
/// Configuration plot function defined: False
/// Configuration update function defined: False
///
/// Constants
/// =========
/// m = 1.00000 [kg]
/// ...
/// ```
pub fn write_system<S: System + ?Sized>(sys: &S, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    let yes_no = |b: bool| if b { "True" } else { "False" };
    writeln!(f, "System name: {}", sys.type_name())?;
    writeln!(f)?;
    for (label, defined) in sys.defined_functions() {
        writeln!(f, "{label} function defined: {}", yes_no(defined))?;
    }
    let p = sys.parameters();
    for (title, group) in [
        ("Constants", Group::Constant),
        ("Coordinates", Group::Coordinate),
        ("Speeds", Group::Speed),
        ("Measurements", Group::Measurement),
    ] {
        writeln!(f)?;
        writeln!(f, "{title}")?;
        writeln!(f, "{}", "=".repeat(title.len()))?;
        for line in p.display_lines(group) {
            writeln!(f, "{line}")?;
        }
    }
    Ok(())
}

/// Implements `Display` and `Debug` as the printed form of [`write_system`], for the
/// system types whose printed form is exactly that.
macro_rules! printed_as_system {
    ($t:ty) => {
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                $crate::system::write_system(self, f)
            }
        }

        impl std::fmt::Debug for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                $crate::system::write_system(self, f)
            }
        }
    };
}
pub(crate) use printed_as_system;
