use crate::binding::by_name;
use crate::error::Result;
use crate::linear::{SingleDoFLinear, SingleDoFLinearSystem};

/// A point mass on a massless rod, linearized (the original's `SimplePendulumSystem`):
/// `pendulum_mass` m 1 kg, `pendulum_length` l 1 m, `acc_due_to_gravity` g 9.81 m/s²;
/// coordinate `angle` 0 rad, speed `angle_vel` 0 rad/s.
///
/// ```text
///     --o--  pivot
///        \
///         \  l
///          O  m
/// ```
///
/// `m l² θ'' + m g l θ = 0`, period 2π √(l/g) = 2.006066680710647 s. The original's
/// defaults are all zero (a division by zero); these are its test's values.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let pendulum = resonance::systems::simple_pendulum();
/// assert!((pendulum.period()? - 2.006066680710647).abs() < 1e-14);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn simple_pendulum() -> SingleDoFLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<SingleDoFLinearSystem> {
    let mut sys = SingleDoFLinearSystem::named("SimplePendulumSystem");
    super::add_constants(
        &mut sys,
        &[
            ("pendulum_mass", 1.0, "kg"),
            ("pendulum_length", 1.0, "m"),
            ("acc_due_to_gravity", 9.81, "m/s^2"),
        ],
    )?;
    super::add_angle(&mut sys, "angle", "angle_vel")?;
    sys.set_canonical_coefficients(by_name(
        ["pendulum_mass", "pendulum_length", "acc_due_to_gravity"],
        |[m, l, g]| (m * l * l, 0.0, m * g * l),
    ))?;
    crate::plot::builtin::draw_simple_pendulum(&mut sys)?;
    Ok(sys)
}
