//! The torsional pendulum, written with `#[system]`.

use crate::error::Result;
use crate::linear::SingleDoFLinearSystem;

/// The torsional pendulum's declaration: `I θ'' + C θ' + K θ = 0`.
#[resonance_macros::system(name = "TorsionalPendulumSystem")]
mod declared {
    /// Rotational inertia of the disc about the wire.
    #[constant(unit = "kg m^2")]
    const rotational_inertia: f64 = 2.0;
    /// Damping of the twist.
    #[constant(unit = "N m s/rad")]
    const torsional_damping: f64 = 1.0;
    /// Torsional stiffness of the wire.
    #[constant(unit = "N m/rad")]
    const torsional_stiffness: f64 = 8.0;
    /// Angle the disc is twisted by.
    #[coordinate(unit = "rad", speed = torsion_angle_vel)]
    const torsion_angle: f64 = 0.0;
    /// Rate of twist.
    #[speed]
    const torsion_angle_vel: f64 = 0.0;

    #[canonical_coefficients]
    fn coefficients(
        rotational_inertia: f64,
        torsional_damping: f64,
        torsional_stiffness: f64,
    ) -> (f64, f64, f64) {
        (rotational_inertia, torsional_damping, torsional_stiffness)
    }
}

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
    let mut sys = super::from_macro::<declared::TorsionalPendulumSystem, _>();
    crate::plot::builtin::draw_torsional_pendulum(&mut sys)?;
    Ok(sys)
}
