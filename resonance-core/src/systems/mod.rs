//! Built-in systems of the course, with the original's defaults and units.
//!
//! Each is a function returning a ready system with its constants, coordinates, speeds,
//! measurements, equations and configuration drawing set, as a user would set them; the
//! [`list`] and [`by_name`] registry names them in kebab case (`"book-on-cup"`) for tools.
//! In the course's order:
//!
//! - [`book_on_cup`]: a book rocking on a cup (one DoF, linear).
//! - [`torsional_pendulum`]: a disc on a torsion wire (one DoF, linear).
//! - [`compound_pendulum`]: a rigid rod swinging about a joint (one DoF, linear).
//! - [`simple_pendulum`]: a point mass on a massless rod (one DoF, linear).
//! - [`clock_pendulum`]: a clock's rod-and-bob pendulum by small angles (one DoF,
//!   linear).
//! - [`clock_pendulum_nonlinear`]: the clock pendulum at any angle, with stick-slip joint
//!   friction (one DoF, nonlinear).
//! - [`mass_spring_damper`]: a mass on a spring and a viscous damper (one DoF, linear).
//! - [`base_excitation`]: a mass on a spring and a damper riding on a moving base (one
//!   DoF, linear).
//! - [`quarter_car`]: a quarter car on its suspension over a road (one DoF, linear).
//! - [`ball_channel_pendulum`]: a ball in a channel at the end of a pendulum by small
//!   angles (two DoF, linear).
//! - [`ball_channel_pendulum_nonlinear`]: the same at any angles (two DoF, nonlinear,
//!   mass matrix form).
//! - [`four_story_building`]: a four-story shear-frame building (four DoF, linear).
//! - [`bicycle`]: the Whipple bicycle's benchmark lean and steer model (two DoF, linear),
//!   from the [`BenchmarkParameters`] through [`benchmark_par_to_canonical`].
//! - [`automobile_lateral`]: a car's lateral and yaw motion with its own steering input
//!   (two DoF, linear).
//!
//! Where the original's defaults cannot be used, these are: the torsional pendulum
//! I = 2 kg m², C = 1 N m s/rad, K = 8 N m/rad (the original's test values; its defaults
//! are zero); the compound pendulum m = 1.55 kg, l = 0.296 m, g = 9.81 m/s² and
//! i = 4/3 m l² = 0.18107306666666664 kg m² (a uniform 0.592 m rod; zeros in the original);
//! the simple pendulum m = 1 kg, l = 1 m, g = 9.81 m/s² (zeros in the original); the two
//! ball-channel systems get equations (the original has none). Every other default,
//! initial coordinates and speeds included, is the original's; [`System::at_rest`] sets
//! every coordinate and speed to 0 for a run from rest.

mod automobile;
mod ball_channel;
mod base_excitation;
mod bicycle;
mod book_on_cup;
mod building;
mod clock_pendulum;
mod compound_pendulum;
mod mass_spring_damper;
mod quarter_car;
mod registry;
mod simple_pendulum;
mod torsional_pendulum;

pub use automobile::automobile_lateral;
pub use ball_channel::{ball_channel_pendulum, ball_channel_pendulum_nonlinear};
pub use base_excitation::base_excitation;
pub use bicycle::{benchmark_par_to_canonical, bicycle, BenchmarkMatrices, BenchmarkParameters};
pub use book_on_cup::book_on_cup;
pub use building::four_story_building;
pub use clock_pendulum::{clock_pendulum, clock_pendulum_nonlinear};
pub use compound_pendulum::compound_pendulum;
pub use mass_spring_damper::mass_spring_damper;
pub use quarter_car::{quarter_car, SimpleQuarterCarSystem, ROAD_HEIGHT};
pub use registry::{by_name, list, BuiltIn, Entry};
pub use simple_pendulum::simple_pendulum;
pub use torsional_pendulum::torsional_pendulum;

// The names before the registry's spelling, kept working (search either in the docs).
#[doc(hidden)]
pub use ball_channel::ball_channel_pendulum_nonlinear as nonlinear_ball_channel_pendulum;
#[doc(hidden)]
pub use clock_pendulum::clock_pendulum_nonlinear as nonlinear_clock_pendulum;

use crate::error::Result;
use crate::system::System;

/// Adds each `(name, value, unit)` as a constant, in order.
fn add_constants<S: crate::system::System>(
    sys: &mut S,
    constants: &[(&str, f64, &str)],
) -> Result<()> {
    for &(name, value, unit) in constants {
        sys.add_constant(name, value)?;
        sys.set_unit(name, unit)?;
    }
    Ok(())
}

/// Adds the angle `coordinate` (rad) with its rate `speed`, both starting at 0.
fn add_angle<S: crate::system::System>(sys: &mut S, coordinate: &str, speed: &str) -> Result<()> {
    sys.add_coordinate_with_speed(coordinate, 0.0, speed, 0.0)?;
    sys.set_unit(coordinate, "rad")
}

/// A built-in declared with `#[system]` (`T`), as the type its constructor returns (`S`):
/// the model the declaration built moves into it, so both are the same system.
fn from_macro<T: System + Default, S: System + Default>() -> S {
    let mut sys = S::default();
    std::mem::swap(sys.model_mut(), T::default().model_mut());
    sys
}
