use num_dual::DualNum;

use crate::binding::{by_name, ByName};
use crate::error::Result;
use crate::linear::SingleDoFLinearSystem;
use crate::nonlinear::{MassMatrixEquations, NonLinearSystem, SingleDoFNonLinearSystem};
use crate::system::System;

/// A clock's pendulum swinging by small angles (the original's linear
/// `ClockPendulumSystem`): a rod of `rod_mass` 0.1 kg and `rod_length` L 0.2799 m carrying
/// a disc bob of `bob_mass` 0.1 kg and `bob_radius` 0.03 m, with `viscous_damping` c 0
/// N s/m at the bob and `acc_due_to_gravity` 9.81 m/s². Coordinate `angle` 0 rad, speed
/// `angle_vel` 0 rad/s; measurements `bob_height` = −L cos(angle) and `bob_sway` =
/// L sin(angle) (m).
///
/// ```text
///     --o--  pivot
///       |    rod, m_r and L
///       |
///      (O)   disc bob, m_b and r
/// ```
///
/// `I θ'' + c L² θ' + g L (m_b + m_r / 2) θ = 0` with `I = m_r L² / 3 + m_b r² / 2 +
/// m_b L²`: period 1.002776152425384 s at the defaults.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let clock = resonance::systems::clock_pendulum();
/// assert!((clock.period()? - 1.002776152425384).abs() < 1e-14);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn clock_pendulum() -> SingleDoFLinearSystem {
    build_linear().expect("the built-in defaults are valid")
}

fn build_linear() -> Result<SingleDoFLinearSystem> {
    let mut sys = super::from_macro::<linear::ClockPendulumSystem, _>();
    crate::plot::builtin::draw_clock_pendulum(&mut sys)?;
    Ok(sys)
}

/// The linear clock pendulum's declaration: `I θ'' + c L² θ' + g L (m_b + m_r / 2) θ = 0`.
/// Its measurements are the nonlinear clock's too.
#[resonance_macros::system(name = "ClockPendulumSystem")]
mod linear {
    #[constant(unit = "kg")]
    const bob_mass: f64 = 0.1;
    #[constant(unit = "m")]
    const bob_radius: f64 = 0.03;
    #[constant(unit = "kg")]
    const rod_mass: f64 = 0.1;
    #[constant(unit = "m")]
    const rod_length: f64 = 0.2799;
    #[constant(unit = "N s/m")]
    const viscous_damping: f64 = 0.0;
    #[constant(unit = "m/s^2")]
    const acc_due_to_gravity: f64 = 9.81;
    #[coordinate(unit = "rad", speed = angle_vel)]
    const angle: f64 = 0.0;
    #[speed]
    const angle_vel: f64 = 0.0;

    #[canonical_coefficients]
    fn coefficients(
        bob_mass: f64,
        bob_radius: f64,
        rod_mass: f64,
        rod_length: f64,
        viscous_damping: f64,
        acc_due_to_gravity: f64,
    ) -> (f64, f64, f64) {
        let (mb, r, mr, l, c, g) = (
            bob_mass,
            bob_radius,
            rod_mass,
            rod_length,
            viscous_damping,
            acc_due_to_gravity,
        );
        let inertia = mr * l * l / 3.0 + mb * r * r / 2.0 + mb * l * l;
        (inertia, c * l * l, g * l * (mb + mr / 2.0))
    }

    /// Height of the bob's centre below the pivot (negative).
    #[measurement(unit = "m")]
    pub(super) fn bob_height(rod_length: f64, angle: f64) -> f64 {
        -rod_length * angle.cos()
    }

    /// Sideways position of the bob's centre.
    #[measurement(unit = "m")]
    pub(super) fn bob_sway(rod_length: f64, angle: f64) -> f64 {
        rod_length * angle.sin()
    }
}

/// The measurements `bob_height` and `bob_sway` (m) of the linear clock, for the
/// nonlinear one.
fn add_bob_position<S: System>(sys: &mut S) -> Result<()> {
    let names = ["rod_length", "angle"];
    sys.add_measurement(
        "bob_height",
        by_name(names, |[l, a]| linear::bob_height(l, a)),
    )?;
    sys.add_measurement("bob_sway", by_name(names, |[l, a]| linear::bob_sway(l, a)))?;
    sys.set_unit("bob_height", "m")?;
    sys.set_unit("bob_sway", "m")
}

/// The clock pendulum's equation `I angle'' = -g L (m_b + m_r/2) sin(angle)`, written
/// once for any number type so that its linearization is exact.
struct ClockEquations;

impl MassMatrixEquations<6, 1> for ClockEquations {
    fn mass_and_forces<D: DualNum<Primitive = f64> + Copy>(
        &self,
        [mb, rb, mr, l, g, angle]: [D; 6],
    ) -> ([[D; 1]; 1], [D; 1]) {
        let inertia = mr * l * l / 3.0 + mb * rb * rb / 2.0 + mb * l * l;
        ([[inertia]], [-(g * l * (mb + mr / 2.0)) * angle.sin()])
    }
}

/// The clock pendulum at any angle, with Coulomb friction in its joint (the original's
/// nonlinear `ClockPendulumSystem`; [`clock_pendulum`] is its linearization): a rod of `rod_mass` 0.1 kg and `rod_length`
/// 0.2799 m carrying a disc bob of `bob_mass` 0.1 kg and `bob_radius` 0.03 m, under
/// `acc_due_to_gravity` 9.81 m/s². The joint is clamped with `joint_clamp_force` 1 N on
/// a `joint_friction_radius` of 0.03 m with `coeff_of_friction` 0, giving a friction
/// torque of `2/3 R mu F_N` that sticks and slips (declared, not `sign(angle_vel)`).
/// Coordinate `angle` 0 rad, speed `angle_vel` 0 rad/s; measurements `bob_height`,
/// `bob_sway`, `kinetic_energy`, `potential_energy`, `total_energy`.
///
/// `I θ'' = −g L (m_b + m_r / 2) sin θ − T_f` with `I` as in [`clock_pendulum`].
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut clock = resonance::systems::clock_pendulum_nonlinear();
/// clock.set_coordinate("angle", 5.0_f64.to_radians())?;
/// clock.set_constant("coeff_of_friction", 0.1)?;
/// let t = clock.free_response(10.0)?;
/// // The friction torque (2 mN m) beats gravity's pull within 0.29 degrees of vertical.
/// assert!(t.column("angle")?[1000].abs() < 0.29_f64.to_radians());
/// # Ok::<(), resonance::Error>(())
/// ```
#[doc(alias = "nonlinear_clock_pendulum")]
pub fn clock_pendulum_nonlinear() -> SingleDoFNonLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<SingleDoFNonLinearSystem> {
    let mut sys = SingleDoFNonLinearSystem::named("ClockPendulumSystem");
    for (name, value, unit) in [
        ("bob_mass", 0.1, "kg"),
        ("bob_radius", 0.03, "m"),
        ("rod_mass", 0.1, "kg"),
        ("rod_length", 0.2799, "m"),
        ("coeff_of_friction", 0.0, "1"),
        ("joint_friction_radius", 0.03, "m"),
        ("joint_clamp_force", 1.0, "N"),
        ("acc_due_to_gravity", 9.81, "m/s^2"),
    ] {
        sys.add_constant(name, value)?;
        sys.set_unit(name, unit)?;
    }
    sys.add_coordinate_with_speed("angle", 0.0, "angle_vel", 0.0)?;
    sys.set_unit("angle", "rad")?;
    sys.set_differentiable_mass_matrix_equations(ByName::new(
        [
            "bob_mass",
            "bob_radius",
            "rod_mass",
            "rod_length",
            "acc_due_to_gravity",
            "angle",
        ],
        ClockEquations,
    ))?;
    let names = [
        "joint_friction_radius",
        "coeff_of_friction",
        "joint_clamp_force",
    ];
    sys.add_coulomb_friction(
        "angle_vel",
        by_name(names, |[r, mu, n]| 2.0 / 3.0 * r * mu * n),
    )?;
    add_bob_position(&mut sys)?;
    let names = [
        "bob_mass",
        "bob_radius",
        "rod_mass",
        "rod_length",
        "angle_vel",
    ];
    sys.add_measurement(
        "kinetic_energy",
        by_name(names, |[mb, r, mr, l, w]| {
            mr * (l * w / 2.0).powi(2) / 2.0
                + (mr * l * l / 12.0) * w * w / 2.0
                + mb * (l * w).powi(2) / 2.0
                + (mb * r * r / 2.0) * w * w / 2.0
        }),
    )?;
    let names = [
        "bob_mass",
        "rod_mass",
        "rod_length",
        "acc_due_to_gravity",
        "angle",
    ];
    sys.add_measurement(
        "potential_energy",
        by_name(names, |[mb, mr, l, g, a]| {
            mb * g * (l - l * a.cos()) + mr * g * (l / 2.0 - l / 2.0 * a.cos())
        }),
    )?;
    sys.add_measurement(
        "total_energy",
        by_name(["kinetic_energy", "potential_energy"], |[k, p]| k + p),
    )?;
    for (name, unit) in [
        ("kinetic_energy", "J"),
        ("potential_energy", "J"),
        ("total_energy", "J"),
    ] {
        sys.set_unit(name, unit)?;
    }
    crate::plot::builtin::draw_clock_pendulum(&mut sys)?;
    Ok(sys)
}
