//! Built-in systems of the course, with the original's defaults and units.

mod building;
mod mass_spring_damper;

pub use building::four_story_building;
pub use mass_spring_damper::mass_spring_damper;
mod base_excitation;
pub use base_excitation::base_excitation;
mod ball_channel;
mod clock_pendulum;
pub use ball_channel::nonlinear_ball_channel_pendulum;
pub use clock_pendulum::nonlinear_clock_pendulum;
mod bicycle;
pub use bicycle::{benchmark_par_to_canonical, bicycle, BenchmarkMatrices, BenchmarkParameters};
