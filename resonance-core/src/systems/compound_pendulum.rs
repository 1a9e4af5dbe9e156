use crate::binding::by_name;
use crate::error::Result;
use crate::linear::{SingleDoFLinear, SingleDoFLinearSystem};

/// A rigid body swinging about a joint, linearized (the original's
/// `CompoundPendulumSystem`): `pendulum_mass` m 1.55 kg, `inertia_about_joint` i
/// 0.18107306666666664 kg m², `joint_to_mass_center` l 0.296 m, `acc_due_to_gravity` g
/// 9.81 m/s²; coordinate `angle` 0 rad, speed `angle_vel` 0 rad/s.
///
/// ```text
///     --o--  joint
///       |
///       |
///       x    mass centre, l below the joint
///       |
///       |
/// ```
///
/// `i θ'' + m g l θ = 0`. The original's defaults are all zero (a division by zero); these
/// are the course notebook's rod, a uniform 0.592 m rod pivoted at one end, so
/// i = 4/3 m l², with period 1.2602612661018087 s.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let rod = resonance::systems::compound_pendulum();
/// assert!((rod.period()? - 1.2602612661018087).abs() < 1e-14);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn compound_pendulum() -> SingleDoFLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<SingleDoFLinearSystem> {
    let mut sys = SingleDoFLinearSystem::named("CompoundPendulumSystem");
    let (m, l) = (1.55, 0.296);
    super::add_constants(
        &mut sys,
        &[
            ("pendulum_mass", m, "kg"),
            ("inertia_about_joint", 4.0 / 3.0 * m * l * l, "kg m^2"),
            ("joint_to_mass_center", l, "m"),
            ("acc_due_to_gravity", 9.81, "m/s^2"),
        ],
    )?;
    super::add_angle(&mut sys, "angle", "angle_vel")?;
    sys.set_canonical_coefficients(by_name(
        [
            "pendulum_mass",
            "inertia_about_joint",
            "joint_to_mass_center",
            "acc_due_to_gravity",
        ],
        |[m, i, l, g]| (i, 0.0, m * g * l),
    ))?;
    crate::plot::builtin::draw_compound_pendulum(&mut sys)?;
    Ok(sys)
}
