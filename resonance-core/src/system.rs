//! The `System` trait every system implements.

use std::sync::Arc;

use crate::error::Result;
use crate::model::{ByName, Family, Model, States};
use crate::parameters::{Group, Slot};
use crate::sampling::Sampling;
use crate::trajectory::Trajectory;

/// A system: named constants, coordinates, speeds (speed i is the time derivative of
/// coordinate i) and measurements, plus a model of its motion, all held in one [`Model`].
///
/// Implementers hand out their model; everything a student calls is provided on top of
/// it, so systems written by hand, by the `#[system]` macro, derived from energies or
/// defined in another crate behave alike. Names come with two verbs: `add_*` adds (an
/// existing name is an error), `set_*` changes (an unknown name is an error that suggests
/// the closest one), so a typo never creates a new quantity.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut sys = resonance::systems::mass_spring_damper();
/// let err = sys.set_constant("dampng", 2.0).unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "there is no constant 'dampng' to set (did you mean 'damping'?); the constants are: mass, damping, stiffness; to add a new one, use add_constant"
/// );
/// ```
pub trait System {
    /// The model: names, values, attached functions and the latest result.
    fn model(&self) -> &Model;

    /// The model, for changing it.
    fn model_mut(&mut self) -> &mut Model;

    /// The type name shown when printing, e.g. `SingleDoFLinearSystem`.
    fn type_name(&self) -> &str {
        self.model().type_name()
    }

    /// The latest trajectory a response computed, shared rather than copied.
    fn result(&self) -> Option<Arc<Trajectory>> {
        self.model().result()
    }

    /// Adds the constant `name`; an existing name is an error.
    fn add_constant(&mut self, name: &str, value: f64) -> Result<()> {
        self.model_mut().add_constant(name, value)
    }

    /// Adds the coordinate `coordinate` (initial value `x0`) together with its speed
    /// `speed` (its time derivative, initial value `v0`).
    fn add_coordinate_with_speed(
        &mut self,
        coordinate: &str,
        x0: f64,
        speed: &str,
        v0: f64,
    ) -> Result<()> {
        self.model_mut()
            .add_coordinate_with_speed(coordinate, x0, speed, v0)
    }

    /// Changes the existing constant `name`; an unknown name is an error naming the
    /// constants and the closest one.
    fn set_constant(&mut self, name: &str, value: f64) -> Result<()> {
        self.model_mut().set_constant(name, value)
    }

    /// Changes the initial value of the existing coordinate `name`.
    fn set_coordinate(&mut self, name: &str, value: f64) -> Result<()> {
        self.model_mut().set_coordinate(name, value)
    }

    /// Changes the initial value of the existing speed `name`.
    fn set_speed(&mut self, name: &str, value: f64) -> Result<()> {
        self.model_mut().set_speed(name, value)
    }

    /// Gives `name` a unit (`"kg"`, `"rad"`, ...). A speed without one uses its
    /// coordinate's unit per second; an acceleration column its coordinate's per second².
    fn set_unit(&mut self, name: &str, unit: &str) -> Result<()> {
        self.model_mut().set_unit(name, unit)
    }

    /// The value of constant `name`.
    fn constant(&self, name: &str) -> Result<f64> {
        self.model().parameters().constant(name)
    }

    /// The initial value of coordinate `name`.
    fn coordinate(&self, name: &str) -> Result<f64> {
        self.model().parameters().coordinate(name)
    }

    /// The initial value of speed `name`.
    fn speed(&self, name: &str) -> Result<f64> {
        self.model().parameters().speed(name)
    }

    /// Measurement `name`, computed afresh at the current state and `time = 0`.
    fn measurement(&self, name: &str) -> Result<f64> {
        self.model().parameters().measurement(name)
    }

    /// The states: the coordinates, then the speeds, with their current values (read
    /// only; change them with `set_coordinate` and `set_speed`).
    fn states(&self) -> States<'_> {
        self.model().states()
    }

    /// The system with every coordinate and speed set to 0, for a forced run from rest
    /// (some built-in systems start displaced or moving, as the original's do).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let building = resonance::systems::four_story_building().at_rest();
    /// assert_eq!(building.coordinate("x4")?, 0.0);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn at_rest(mut self) -> Self
    where
        Self: Sized,
    {
        self.set_at_rest();
        self
    }

    /// Sets every coordinate and speed to 0, in place (what [`System::at_rest`] does, on a
    /// `dyn System`).
    fn set_at_rest(&mut self) {
        let p = self.model().parameters();
        let (coordinates, speeds) = (p.count(Group::Coordinate), p.count(Group::Speed));
        let slots = (0..coordinates)
            .map(Slot::Coordinate)
            .chain((0..speeds).map(Slot::Speed));
        for slot in slots {
            // Zero is finite and the slots exist, so setting cannot fail.
            let _ = self.model_mut().set_value(slot, 0.0);
        }
    }

    /// Adds measurement `name`, computed by `f` from the names it was given (constants,
    /// coordinates, speeds, measurements added earlier, and `time`). The names are
    /// resolved now, once; responses then add it as a column.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = SingleDoFLinearSystem::new();
    /// sys.add_constant("m", 2.0)?;
    /// sys.add_coordinate_with_speed("x", 0.0, "v", 3.0)?;
    /// sys.add_measurement("KE", by_name(["m", "v"], |[m, v]| m * v * v / 2.0))?;
    /// assert_eq!(sys.measurement("KE")?, 9.0);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn add_measurement<const N: usize, F>(&mut self, name: &str, f: ByName<N, F>) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        self.model_mut().add_measurement(name, f)
    }

    /// Removes the constant, coordinate (with its speed) or measurement `name`, unless a
    /// function or measurement reads it.
    fn remove(&mut self, name: &str) -> Result<()> {
        self.model_mut().remove(name)
    }

    /// The free response from the current coordinates and speeds, which hold at the
    /// initial time: exact for a linear system (closed forms, the matrix exponential),
    /// integrated for a nonlinear one. Columns: `x1, x1_acc, ..., v1, ...`, then the
    /// measurements. The trajectory is also kept as [`System::result`].
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// let t = sys.free_response(5.0)?;
    /// assert_eq!(t.len(), 501);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn free_response(&mut self, sampling: impl Into<Sampling>) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        self.free_response_on(sampling.into())
    }

    /// [`free_response`](System::free_response) on a [`Sampling`] grid, callable on a
    /// `dyn System`.
    fn free_response_on(&mut self, sampling: Sampling) -> Result<Arc<Trajectory>> {
        let model = self.model_mut();
        match model.family() {
            Family::Linear => {
                let trajectory = crate::linear::free_response_of(model, sampling)?;
                Ok(model.keep(trajectory))
            }
            Family::NonLinear => model.run(sampling),
        }
    }
}

/// Implements `Display` and `Debug` as the model's printed form, for the system types
/// whose printed form is exactly that.
macro_rules! printed_as_system {
    ($t:ty) => {
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                std::fmt::Display::fmt($crate::system::System::model(self), f)
            }
        }

        impl std::fmt::Debug for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                std::fmt::Display::fmt($crate::system::System::model(self), f)
            }
        }
    };
}
pub(crate) use printed_as_system;
