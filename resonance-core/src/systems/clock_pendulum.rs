use num_dual::DualNum;

use crate::error::Result;
use crate::linear::SingleDoFLinearSystem;
use crate::nonlinear::SingleDoFNonLinearSystem;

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
        let (inertia, gravity) = super::inertia_and_gravity([mb, r, mr, l, g]);
        (inertia, c * l * l, gravity)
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

/// The moment of inertia about the pivot, `I = m_r L² / 3 + m_b r² / 2 + m_b L²`, and
/// gravity's restoring stiffness `g L (m_b + m_r / 2)`: the linear and the nonlinear clock
/// share them (written once for any number type, so the nonlinear one linearizes exactly).
fn inertia_and_gravity<D: DualNum<Primitive = f64> + Copy>([mb, r, mr, l, g]: [D; 5]) -> (D, D) {
    let inertia = mr * l * l / 3.0 + mb * r * r / 2.0 + mb * l * l;
    (inertia, g * l * (mb + mr / 2.0))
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
    let mut sys = super::from_macro::<nonlinear::ClockPendulumSystem, _>();
    crate::plot::builtin::draw_clock_pendulum(&mut sys)?;
    Ok(sys)
}

/// The nonlinear clock pendulum's declaration: `I θ'' = −g L (m_b + m_r / 2) sin θ`, with
/// the joint's Coulomb friction torque `2/3 R mu F_N` and the energies.
#[resonance_macros::system(name = "ClockPendulumSystem")]
mod nonlinear {
    #[constant(unit = "kg")]
    const bob_mass: f64 = 0.1;
    #[constant(unit = "m")]
    const bob_radius: f64 = 0.03;
    #[constant(unit = "kg")]
    const rod_mass: f64 = 0.1;
    #[constant(unit = "m")]
    const rod_length: f64 = 0.2799;
    #[constant(unit = "1")]
    const coeff_of_friction: f64 = 0.0;
    #[constant(unit = "m")]
    const joint_friction_radius: f64 = 0.03;
    #[constant(unit = "N")]
    const joint_clamp_force: f64 = 1.0;
    #[constant(unit = "m/s^2")]
    const acc_due_to_gravity: f64 = 9.81;
    #[coordinate(unit = "rad", speed = angle_vel)]
    const angle: f64 = 0.0;
    #[speed]
    const angle_vel: f64 = 0.0;

    /// Generic over the number type, so that `linearize` differentiates it exactly.
    #[mass_matrix_equations]
    fn equations<D: DualNum>(
        bob_mass: D,
        bob_radius: D,
        rod_mass: D,
        rod_length: D,
        acc_due_to_gravity: D,
        angle: D,
    ) -> ([[D; 1]; 1], [D; 1]) {
        let (inertia, gravity) = super::inertia_and_gravity([
            bob_mass,
            bob_radius,
            rod_mass,
            rod_length,
            acc_due_to_gravity,
        ]);
        ([[inertia]], [-gravity * angle.sin()])
    }

    /// The joint's friction torque: the clamp force spread over a disc of the friction
    /// radius.
    #[friction(speed = angle_vel)]
    fn joint(joint_friction_radius: f64, coeff_of_friction: f64, joint_clamp_force: f64) -> f64 {
        2.0 / 3.0 * joint_friction_radius * coeff_of_friction * joint_clamp_force
    }

    /// Height of the bob's centre below the pivot (negative).
    #[measurement(unit = "m")]
    fn bob_height(rod_length: f64, angle: f64) -> f64 {
        super::linear::bob_height(rod_length, angle)
    }

    /// Sideways position of the bob's centre.
    #[measurement(unit = "m")]
    fn bob_sway(rod_length: f64, angle: f64) -> f64 {
        super::linear::bob_sway(rod_length, angle)
    }

    /// The rod's and the bob's kinetic energy, each translating and spinning.
    #[measurement(unit = "J")]
    fn kinetic_energy(
        bob_mass: f64,
        bob_radius: f64,
        rod_mass: f64,
        rod_length: f64,
        angle_vel: f64,
    ) -> f64 {
        let (mb, r, mr, l, w) = (bob_mass, bob_radius, rod_mass, rod_length, angle_vel);
        mr * (l * w / 2.0).powi(2) / 2.0
            + (mr * l * l / 12.0) * w * w / 2.0
            + mb * (l * w).powi(2) / 2.0
            + (mb * r * r / 2.0) * w * w / 2.0
    }

    /// The rod's and the bob's potential energy above their lowest position.
    #[measurement(unit = "J")]
    fn potential_energy(
        bob_mass: f64,
        rod_mass: f64,
        rod_length: f64,
        acc_due_to_gravity: f64,
        angle: f64,
    ) -> f64 {
        let (mb, mr, l, g, a) = (bob_mass, rod_mass, rod_length, acc_due_to_gravity, angle);
        mb * g * (l - l * a.cos()) + mr * g * (l / 2.0 - l / 2.0 * a.cos())
    }

    #[measurement(unit = "J")]
    fn total_energy(kinetic_energy: f64, potential_energy: f64) -> f64 {
        kinetic_energy + potential_energy
    }
}
