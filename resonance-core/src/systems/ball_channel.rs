use num_dual::DualNum;

use nalgebra::{dmatrix, DMatrix};

use crate::binding::{by_name, ByName};
use crate::error::Result;
use crate::linear::{LinearSystem, MultiDoFLinearSystem};
use crate::nonlinear::{MassMatrixEquations, MultiDoFNonLinearSystem, NonLinearSystem};
use crate::system::System;

/// The ball in a channel on a pendulum by small angles (the original's linear
/// `BallChannelPendulumSystem`, with the equations its notebooks give it): the constants,
/// coordinates, speeds and measurements of [`ball_channel_pendulum_nonlinear`], and
///
/// ```text
///   M = [[mp l² + mb r², −mb r²], [−mb r², mb r²]],  C = 0,
///   K = [[g l mp, g mb r], [g mb r, g mb r]]
/// ```
///
/// (the exact linearization of the nonlinear equations at θ = φ = 0), with undamped
/// natural frequencies 5.43672938835891 and 11.79200358538593 rad/s.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let sys = resonance::systems::ball_channel_pendulum();
/// let w = sys.undamped_modes()?.frequencies().to_vec();
/// assert!((w[0] - 5.43672938835891).abs() < 1e-12);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn ball_channel_pendulum() -> MultiDoFLinearSystem {
    build_linear().expect("the built-in defaults are valid")
}

fn build_linear() -> Result<MultiDoFLinearSystem> {
    let mut sys = MultiDoFLinearSystem::named("BallChannelPendulumSystem");
    add_names(&mut sys)?;
    sys.set_canonical_matrices(by_name(["mp", "mb", "r", "l", "g"], |[mp, mb, r, l, g]| {
        let r2 = r * r;
        (
            dmatrix![mp * l * l + mb * r2, -mb * r2; -mb * r2, mb * r2],
            DMatrix::zeros(2, 2),
            dmatrix![g * l * mp, g * mb * r; g * mb * r, g * mb * r],
        )
    }))?;
    add_measurements(&mut sys)?;
    crate::plot::builtin::draw_ball_channel_pendulum(&mut sys)?;
    Ok(sys)
}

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

/// A ball sliding (without rotational inertia) in a circular channel of radius `r`
/// 0.1 m at the end of a pendulum of length `l` 0.2 m (the original's nonlinear
/// `BallChannelPendulumSystem`, which had no equations): pendulum mass `mp` 0.012 kg,
/// ball mass `mb` 0.0035 kg, `g` 9.81 m/s². Coordinates `theta` +10° (the pendulum)
/// and `phi` −10° (the ball relative to the channel), speeds `alpha` and `beta`;
/// measurements `pend_x`, `pend_y`, `ball_x`, `ball_y`, `trough_x`, `trough_y` (m).
///
/// ```text
///        \__o__/   channel of radius r, ball mb at phi in it
///           |       pivot at height l
///           |\
///           | \  pendulum l, mass mp at theta
///          -+--O
/// ```
///
/// The original has no equations; these are Lagrange's from its notebook's energies:
/// `M(φ) [θ'', φ'']ᵀ = −rest`, `M = [[mp l² + mb r², −mb r² cos φ], [−mb r² cos φ, mb r²]]`,
/// `rest = [mb r² sin φ φ'² + g l mp sin θ + g mb r sin(θ+φ) − g mb r sin θ,
/// g mb r sin(θ+φ)]`.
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
    add_names(&mut sys)?;
    sys.set_differentiable_mass_matrix_equations(ByName::new(
        ["mp", "mb", "r", "l", "g", "theta", "phi", "beta"],
        BallChannelEquations,
    ))?;
    add_measurements(&mut sys)?;
    crate::plot::builtin::draw_ball_channel_pendulum(&mut sys)?;
    Ok(sys)
}

/// The constants, coordinates and speeds both ball-channel systems have.
fn add_names<S: System>(sys: &mut S) -> Result<()> {
    super::add_constants(
        sys,
        &[
            ("mp", 0.012, "kg"),
            ("mb", 0.0035, "kg"),
            ("r", 0.1, "m"),
            ("l", 0.2, "m"),
            ("g", 9.81, "m/s^2"),
        ],
    )?;
    sys.add_coordinate_with_speed("theta", 10.0_f64.to_radians(), "alpha", 0.0)?;
    sys.add_coordinate_with_speed("phi", -10.0_f64.to_radians(), "beta", 0.0)?;
    sys.set_unit("theta", "rad")?;
    sys.set_unit("phi", "rad")
}

/// The positions of the pendulum bob, the ball and the channel's centre (m).
fn add_measurements<S: System>(sys: &mut S) -> Result<()> {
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
    Ok(())
}
