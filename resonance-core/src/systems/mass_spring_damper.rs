//! The mass-spring-damper, written with `#[system]`; the base-excitation system is the same
//! declaration under its own name.

use crate::error::Result;
use crate::linear::SingleDoFLinearSystem;
use crate::system::System;

/// The mass-spring-damper's declaration: `m x'' + c x' + k x = 0`.
#[resonance_macros::system(name = "MassSpringDamperSystem")]
mod declared {
    /// Mass of the block.
    #[constant(unit = "kg")]
    const mass: f64 = 1.0;
    /// Viscous damping coefficient.
    #[constant(unit = "kg/s")]
    const damping: f64 = 0.0;
    /// Spring stiffness.
    #[constant(unit = "N/m")]
    const stiffness: f64 = 100.0;
    /// Position of the block.
    #[coordinate(unit = "m", speed = velocity)]
    const position: f64 = 0.0;
    /// Velocity of the block.
    #[speed]
    const velocity: f64 = 0.0;

    #[canonical_coefficients]
    fn coefficients(mass: f64, damping: f64, stiffness: f64) -> (f64, f64, f64) {
        (mass, damping, stiffness)
    }
}

/// A mass on a spring and a viscous damper: `mass` 1 kg, `damping` 0 kg/s, `stiffness`
/// 100 N/m, coordinate `position` 0 m and speed `velocity` 0 m/s (the original's
/// `MassSpringDamperSystem`).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let sys = resonance::systems::mass_spring_damper();
/// assert_eq!(sys.period().unwrap(), 0.6283185307179586);
/// ```
pub fn mass_spring_damper() -> SingleDoFLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<SingleDoFLinearSystem> {
    let mut sys = super::from_macro::<declared::MassSpringDamperSystem, _>();
    crate::plot::builtin::draw_mass_spring_damper(&mut sys)?;
    Ok(sys)
}

/// The mass-spring-damper's declaration printed as `type_name`: the base-excitation system
/// shares its constants, coordinate, speed and coefficients (their equations differ only
/// in the forcing).
pub(super) fn mass_on_spring_and_damper(type_name: &str) -> SingleDoFLinearSystem {
    let mut sys = super::from_macro::<declared::MassSpringDamperSystem, SingleDoFLinearSystem>();
    sys.model_mut().set_type_name(type_name);
    sys
}
