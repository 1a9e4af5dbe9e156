use crate::binding::by_name;
use crate::error::Result;
use crate::linear::{SingleDoFLinear, SingleDoFLinearSystem};

/// A disc hanging from a torsion wire (the original's `TorsionalPendulumSystem`):
/// `rotational_inertia` I 2 kg m², `torsional_damping` C 1 N m s/rad,
/// `torsional_stiffness` K 8 N m/rad, coordinate `torsion_angle` 0 rad, speed
/// `torsion_angle_vel` 0 rad/s.
///
/// ```text
///        ===== ceiling
///          |   wire, stiffness K, damping C
///       ___|___
///      (___o___)  disc of inertia I, twisted by torsion_angle
/// ```
///
/// `I θ'' + C θ' + K θ = 0`. The original's defaults are all zero, which leaves every
/// analysis a division by zero; these are the values of its own tests (natural
/// frequency 2 rad/s, damping ratio 0.125).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let disc = resonance::systems::torsional_pendulum();
/// assert_eq!(disc.natural_frequency()?, 2.0);
/// assert_eq!(disc.damping_ratio()?, 0.125);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn torsional_pendulum() -> SingleDoFLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<SingleDoFLinearSystem> {
    let mut sys = SingleDoFLinearSystem::named("TorsionalPendulumSystem");
    super::add_constants(
        &mut sys,
        &[
            ("rotational_inertia", 2.0, "kg m^2"),
            ("torsional_damping", 1.0, "N m s/rad"),
            ("torsional_stiffness", 8.0, "N m/rad"),
        ],
    )?;
    super::add_angle(&mut sys, "torsion_angle", "torsion_angle_vel")?;
    sys.set_canonical_coefficients(by_name(
        [
            "rotational_inertia",
            "torsional_damping",
            "torsional_stiffness",
        ],
        |[i, c, k]| (i, c, k),
    ))?;
    crate::plot::builtin::draw_torsional_pendulum(&mut sys)?;
    Ok(sys)
}
