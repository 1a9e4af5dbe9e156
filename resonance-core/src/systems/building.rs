use nalgebra::{DMatrix, Matrix4};

use crate::binding::by_name;
use crate::error::Result;
use crate::linear::{LinearSystem, MultiDoFLinearSystem};
use crate::system::System;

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
    let mut sys = MultiDoFLinearSystem::named("FourStoryBuildingSystem");
    for i in 1..=4 {
        sys.add_constant(&format!("m{i}"), 4000.0)?;
        sys.set_unit(&format!("m{i}"), "kg")?;
    }
    for i in 1..=4 {
        sys.add_constant(&format!("k{i}"), 5000.0)?;
        sys.set_unit(&format!("k{i}"), "N/m")?;
    }
    for (i, x0) in [0.001, 0.010, 0.020, 0.025].into_iter().enumerate() {
        let (x, v) = (format!("x{}", i + 1), format!("v{}", i + 1));
        sys.add_coordinate_with_speed(&x, x0, &v, 0.0)?;
        sys.set_unit(&x, "m")?;
    }
    sys.set_canonical_matrices(by_name(
        ["m1", "m2", "m3", "m4", "k1", "k2", "k3", "k4"],
        |[m1, m2, m3, m4, k1, k2, k3, k4]| {
            let mass = DMatrix::from_diagonal(&nalgebra::dvector![m1, m2, m3, m4]);
            let stiffness = Matrix4::new(
                k1 + k2,
                -k2,
                0.0,
                0.0, //
                -k2,
                k2 + k3,
                -k3,
                0.0, //
                0.0,
                -k3,
                k3 + k4,
                -k4, //
                0.0,
                0.0,
                -k4,
                k4,
            );
            (
                mass,
                DMatrix::zeros(4, 4),
                DMatrix::from_iterator(4, 4, stiffness.iter().copied()),
            )
        },
    ))?;
    crate::plot::builtin::draw_four_story_building(&mut sys)?;
    Ok(sys)
}
