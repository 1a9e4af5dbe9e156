use num_dual::DualNum;

use crate::binding::{by_name, ByName};
use crate::error::Result;
use crate::nonlinear::{MassMatrixEquations, MultiDoFNonLinearSystem, NonLinearSystem};
use crate::system::System;

/// The Lagrange equations of the ball in a channel on a pendulum (as the original derives them):
/// `M(phi) [alpha', beta'] = -rest`, written once for any number type.
struct BallChannelEquations;

impl MassMatrixEquations<8, 2> for BallChannelEquations {
    fn mass_and_forces<D: DualNum<Primitive = f64> + Copy>(
        &self,
        [mp, mb, r, l, g, theta, phi, beta]: [D; 8],
    ) -> ([[D; 2]; 2], [D; 2]) {
        let (r2, c) = (r * r, phi.cos());
        let mass = [
            [mp * l * l + mb * r2, -(mb * r2 * c)],
            [-(mb * r2 * c), mb * r2],
        ];
        let rest = [
            mb * r2 * phi.sin() * beta * beta
                + g * l * mp * theta.sin()
                + g * mb * r * (theta + phi).sin()
                - g * mb * r * theta.sin(),
            g * mb * r * (theta + phi).sin(),
        ];
        (mass, [-rest[0], -rest[1]])
    }
}

/// A ball rolling (without rotational inertia) in a circular channel of radius `r`
/// 0.1 m at the end of a pendulum of length `l` 0.2 m (the original's nonlinear
/// `BallChannelPendulumSystem`, which had no equations): pendulum mass `mp` 0.012 kg,
/// ball mass `mb` 0.0035 kg, `g` 9.81 m/s². Coordinates `theta` +10° (the pendulum)
/// and `phi` −10° (the ball relative to the channel), speeds `alpha` and `beta`;
/// measurements `pend_x`, `pend_y`, `ball_x`, `ball_y`, `trough_x`, `trough_y`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let sys = resonance::systems::ball_channel_pendulum_nonlinear();
/// let lin = sys.linearize(&[0.0, 0.0])?;
/// assert!(lin.exact);
/// let (mp, mb, r, l) = (0.012, 0.0035, 0.1, 0.2);
/// assert!((lin.matrices.mass[(0, 0)] - (mp * l * l + mb * r * r)).abs() < 1e-15);
/// # Ok::<(), resonance::Error>(())
/// ```
#[doc(alias = "nonlinear_ball_channel_pendulum")]
pub fn ball_channel_pendulum_nonlinear() -> MultiDoFNonLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<MultiDoFNonLinearSystem> {
    let mut sys = MultiDoFNonLinearSystem::named("BallChannelPendulumSystem");
    for (name, value, unit) in [
        ("mp", 0.012, "kg"),
        ("mb", 0.0035, "kg"),
        ("r", 0.1, "m"),
        ("l", 0.2, "m"),
        ("g", 9.81, "m/s^2"),
    ] {
        sys.add_constant(name, value)?;
        sys.set_unit(name, unit)?;
    }
    sys.add_coordinate_with_speed("theta", 10.0_f64.to_radians(), "alpha", 0.0)?;
    sys.add_coordinate_with_speed("phi", -10.0_f64.to_radians(), "beta", 0.0)?;
    sys.set_unit("theta", "rad")?;
    sys.set_unit("phi", "rad")?;
    sys.set_differentiable_mass_matrix_equations(ByName::new(
        ["mp", "mb", "r", "l", "g", "theta", "phi", "beta"],
        BallChannelEquations,
    ))?;
    sys.add_measurement("pend_x", by_name(["l", "theta"], |[l, t]| l * t.sin()))?;
    sys.add_measurement("pend_y", by_name(["l", "theta"], |[l, t]| l - l * t.cos()))?;
    sys.add_measurement(
        "ball_x",
        by_name(["r", "theta", "phi"], |[r, t, p]| {
            -r * t.sin() + r * (t + p).sin()
        }),
    )?;
    sys.add_measurement(
        "ball_y",
        by_name(["r", "l", "theta", "phi"], |[r, l, t, p]| {
            l + r * t.cos() - r * (t + p).cos()
        }),
    )?;
    sys.add_measurement("trough_x", by_name(["r", "theta"], |[r, t]| -r * t.sin()))?;
    sys.add_measurement(
        "trough_y",
        by_name(["r", "l", "theta"], |[r, l, t]| l + r * t.cos()),
    )?;
    for name in [
        "pend_x", "pend_y", "ball_x", "ball_y", "trough_x", "trough_y",
    ] {
        sys.set_unit(name, "m")?;
    }
    Ok(sys)
}
