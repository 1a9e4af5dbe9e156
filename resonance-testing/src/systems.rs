//! The reference systems more than one test or benchmark starts from, built once here so
//! that a check and the benchmark timing the same case cannot drift apart.

use nalgebra::{DMatrix, DVector};
use resonance_core::linear::Forcing;
use resonance_core::prelude::*;
use resonance_core::systems::{four_story_building, mass_spring_damper};

/// The built-in four-story building's initial state: the floor displacements x1..x4 (m),
/// then the floor speeds v1..v4 (m/s).
pub const BUILDING_STATE: [f64; 8] = [0.001, 0.010, 0.020, 0.025, 0.0, 0.0, 0.0, 0.0];

/// [`BUILDING_STATE`] as the vector its state matrix multiplies.
pub fn building_state() -> DVector<f64> {
    DVector::from_row_slice(&BUILDING_STATE)
}

/// The four-story building with 100 N sin(2 t) on the top floor (`x4`): 0.025 m/s² on
/// its 4000 kg.
pub fn forced_building() -> MultiDoFLinearSystem {
    let mut building = four_story_building();
    building
        .add_forcing(
            "x4",
            Forcing::from(Sine {
                amplitude: 100.0,
                frequency: 2.0,
            }),
        )
        .unwrap();
    building
}

/// The course tutorial's system: the built-in mass-spring-damper (m = 1 kg, k = 100 N/m)
/// with c = 0.2 kg/s.
pub fn tutorial_msd() -> SingleDoFLinearSystem {
    let mut sys = mass_spring_damper();
    sys.set_constant("damping", 0.2).unwrap();
    sys
}

/// A mass-spring-damper defined as a user would: constants `m` (kg), `c` (kg/s) and `k`
/// (N/m), coordinate `x` (m) starting at `x0`, speed `v` starting at `v0`.
pub fn msd(m: f64, c: f64, k: f64, x0: f64, v0: f64) -> SingleDoFLinearSystem {
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("m", m).unwrap();
    sys.add_constant("c", c).unwrap();
    sys.add_constant("k", k).unwrap();
    sys.add_coordinate_with_speed("x", x0, "v", v0).unwrap();
    sys.set_unit("x", "m").unwrap();
    sys.set_canonical_coefficients(by_name(["m", "c", "k"], |[m, c, k]| (m, c, k)))
        .unwrap();
    sys
}

/// The many-DoF benchmark chain: `n` masses `m` = 1 kg joined by springs `k` = 1000 N/m,
/// fixed to the wall at the first mass and free at the last; damping `C = beta K`
/// (stiffness-proportional, `beta` in s) plus a damper `c_tip` (N s/m) from the tip to
/// the wall, which makes it non-proportional. Released from rest with the tip displaced
/// by 1 cm. Coordinates `x1..xn` (m), speeds `v1..vn`.
pub fn chain(n: usize, beta: f64, c_tip: f64) -> MultiDoFLinearSystem {
    let mut sys = MultiDoFLinearSystem::new();
    for (name, value) in [("m", 1.0), ("k", 1000.0), ("beta", beta), ("c_tip", c_tip)] {
        sys.add_constant(name, value).unwrap();
    }
    for i in 1..=n {
        let x0 = if i == n { 0.01 } else { 0.0 };
        sys.add_coordinate_with_speed(&format!("x{i}"), x0, &format!("v{i}"), 0.0)
            .unwrap();
    }
    sys.set_canonical_matrices(by_name(
        ["m", "k", "beta", "c_tip"],
        move |[m, k, beta, c_tip]| {
            let stiffness = DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) {
                0 if i + 1 < n => 2.0 * k,
                0 => k,
                1 => -k,
                _ => 0.0,
            });
            let mut damping = &stiffness * beta;
            damping[(n - 1, n - 1)] += c_tip;
            (DMatrix::from_diagonal_element(n, n, m), damping, stiffness)
        },
    ))
    .unwrap();
    sys
}
