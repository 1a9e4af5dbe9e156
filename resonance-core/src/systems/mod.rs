//! Built-in systems of the course, with the original's defaults and units.

mod building;
mod mass_spring_damper;

pub use building::four_story_building;
pub use mass_spring_damper::mass_spring_damper;
// issue 4: the Meijaard 2007 benchmark bicycle.
mod bicycle;
pub use bicycle::{benchmark_par_to_canonical, bicycle, BenchmarkMatrices, BenchmarkParameters};
