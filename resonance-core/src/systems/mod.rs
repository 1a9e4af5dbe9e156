//! Built-in systems of the course, with the original's defaults and units.
//!
//! Each is a function returning a ready system with its constants, coordinates, speeds,
//! measurements and equations set, as a user would set them:
//!
//! - [`base_excitation`]: a mass on a spring and a damper riding on a moving base (single
//!   DoF, linear).
//! - [`bicycle`]: the Whipple bicycle's benchmark lean and steer model (two DoF, linear),
//!   from the [`BenchmarkParameters`] through [`benchmark_par_to_canonical`].
//! - [`four_story_building`]: a four-story shear-frame building, with a drawing (four DoF,
//!   linear).
//! - [`mass_spring_damper`]: a mass on a spring and a viscous damper, with a drawing
//!   (single DoF, linear).
//! - [`nonlinear_ball_channel_pendulum`]: a ball rolling in a circular channel at
//!   the end of a pendulum (two DoF, nonlinear, mass matrix form).
//! - [`nonlinear_clock_pendulum`]: a clock's rod-and-bob pendulum with
//!   stick-slip joint friction (single DoF, nonlinear).

mod ball_channel;
mod base_excitation;
mod bicycle;
mod building;
mod clock_pendulum;
mod mass_spring_damper;
mod registry;

pub use ball_channel::ball_channel_pendulum_nonlinear;
#[doc(hidden)]
pub use ball_channel::ball_channel_pendulum_nonlinear as nonlinear_ball_channel_pendulum;
pub use base_excitation::base_excitation;
pub use bicycle::{benchmark_par_to_canonical, bicycle, BenchmarkMatrices, BenchmarkParameters};
pub use building::four_story_building;
pub use clock_pendulum::clock_pendulum_nonlinear;
#[doc(hidden)]
pub use clock_pendulum::clock_pendulum_nonlinear as nonlinear_clock_pendulum;
pub use mass_spring_damper::mass_spring_damper;
pub use registry::{by_name, list, BuiltIn, Entry};
