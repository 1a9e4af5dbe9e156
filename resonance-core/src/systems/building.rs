//! The four-story building, written with `#[system]`.

use crate::error::Result;
use crate::linear::MultiDoFLinearSystem;

/// The building's declaration: `M x'' + K x = 0` for the shear-frame chain.
#[resonance_macros::system(name = "FourStoryBuildingSystem")]
mod declared {
    #[constant(unit = "kg")]
    const m1: f64 = 4000.0;
    #[constant(unit = "kg")]
    const m2: f64 = 4000.0;
    #[constant(unit = "kg")]
    const m3: f64 = 4000.0;
    #[constant(unit = "kg")]
    const m4: f64 = 4000.0;
    #[constant(unit = "N/m")]
    const k1: f64 = 5000.0;
    #[constant(unit = "N/m")]
    const k2: f64 = 5000.0;
    #[constant(unit = "N/m")]
    const k3: f64 = 5000.0;
    #[constant(unit = "N/m")]
    const k4: f64 = 5000.0;
    #[coordinate(unit = "m", speed = v1)]
    const x1: f64 = 0.001;
    #[coordinate(unit = "m", speed = v2)]
    const x2: f64 = 0.010;
    #[coordinate(unit = "m", speed = v3)]
    const x3: f64 = 0.020;
    #[coordinate(unit = "m", speed = v4)]
    const x4: f64 = 0.025;
    #[speed]
    const v1: f64 = 0.0;
    #[speed]
    const v2: f64 = 0.0;
    #[speed]
    const v3: f64 = 0.0;
    #[speed]
    const v4: f64 = 0.0;

    #[canonical_matrices]
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn matrices(
        m1: f64,
        m2: f64,
        m3: f64,
        m4: f64,
        k1: f64,
        k2: f64,
        k3: f64,
        k4: f64,
    ) -> ([[f64; 4]; 4], [[f64; 4]; 4], [[f64; 4]; 4]) {
        let mass = [
            [m1, 0.0, 0.0, 0.0],
            [0.0, m2, 0.0, 0.0],
            [0.0, 0.0, m3, 0.0],
            [0.0, 0.0, 0.0, m4],
        ];
        let stiffness = [
            [k1 + k2, -k2, 0.0, 0.0],
            [-k2, k2 + k3, -k3, 0.0],
            [0.0, -k3, k3 + k4, -k4],
            [0.0, 0.0, -k4, k4],
        ];
        (mass, [[0.0; 4]; 4], stiffness)
    }
}

/// A four-story building as a shear-frame chain: floor masses `m1..m4` 4000 kg, story
/// stiffnesses `k1..k4` 5000 N/m, no damping, floor displacements `x1..x4` (m, absolute)
/// and speeds `v1..v4` (the original's `FourStoryBuildingSystem`).
///
/// It starts displaced, as the original does: x = 0.001, 0.010, 0.020, 0.025 m, so a
/// forced or ground-shaken run "from rest" needs [`at_rest()`](crate::System::at_rest)
/// first.
///
/// ```text
///     |====|  x4, m4
///     |    |  k4
///     |====|  x3, m3
///     |    |  k3
///     |====|  x2, m2
///     |    |  k2
///     |====|  x1, m1
///     |    |  k1
///    ///////  ground
/// ```
///
/// `M = diag(m1..m4)`, `C = 0`, `K` the chain's tridiagonal
/// `[[k1+k2, −k2, 0, 0], [−k2, k2+k3, −k3, 0], [0, −k3, k3+k4, −k4], [0, 0, −k4, k4]]`;
/// undamped natural frequencies 0.38828912943221683, 1.1180339887498947,
/// 1.7129274486000057 and 2.101216578032223 rad/s.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut building = resonance::systems::four_story_building();
/// let t = building.free_response(10.0)?;
/// assert_eq!(t.column("x4")?[0], 0.025);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn four_story_building() -> MultiDoFLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<MultiDoFLinearSystem> {
    let mut sys = super::from_macro::<declared::FourStoryBuildingSystem, _>();
    crate::plot::builtin::draw_four_story_building(&mut sys)?;
    Ok(sys)
}
