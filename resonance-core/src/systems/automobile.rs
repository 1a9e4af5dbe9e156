use nalgebra::dmatrix;

use crate::binding::by_name;
use crate::error::Result;
use crate::linear::{Forcing, LinearSystem, MultiDoFLinearSystem};
use crate::system::System;

/// The steering's amplitude (8°) and frequency (π/8 rad/s), as the original's.
const STEER_AMPLITUDE_DEG: f64 = 8.0;
const STEER_FREQUENCY: f64 = std::f64::consts::PI / 8.0;

/// A car's lateral and yaw motion at constant forward speed, the two-dimensional
/// "bicycle model" (the original's `AutomobileLateralSystem`): speed `U` 20 m/s, `m`
/// 1249.1743119266057 kg, CoM to front axle `a` 0.54 m and to rear axle `b` 2.16 m, yaw
/// inertia `I` 1005.7518776758411 kg m², cornering stiffnesses `Cf` 50553.02883348836 and
/// `Cr` 33702.01922232558 N/rad; coordinates lateral position `y` (m) and heading `psi`
/// (rad), speeds `ydot` and `psidot`, all 0; measurements the steer angles `deltaf` =
/// 8° cos(π/8 t) and `deltar` = 0 (rad).
///
/// ```text
///        front  [=]-------------[=]  rear      y ^
///         a ->  [=]------x------[=]  <- b        +--> U t
///                        CoM, heading psi
/// ```
///
/// `M = diag(m, I)`, `C = [[Cf + Cr, a Cf − b Cr], [a Cf − b Cr, a² Cf + b² Cr]] / U`,
/// `K = [[0, −(Cf + Cr)], [0, −(a Cf − b Cr)]]`, forced by the tyres' steer forces
/// `(Cf δf + Cr δr, a Cf δf − b Cr δr)`. The steering is attached as the system's forcing,
/// so `free_response` is the unforced motion and `forced_response` applies the built-in
/// steering (as [`BuiltIn::own_input_response`](super::BuiltIn::own_input_response) does).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut car = resonance::systems::automobile_lateral();
/// assert!(car.free_response(2.0)?.column("y")?.iter().all(|&y| y == 0.0));
/// let t = car.forced_response(2.0)?;
/// assert!(t.column("psi")?[200] > 0.1); // turning left
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn automobile_lateral() -> MultiDoFLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<MultiDoFLinearSystem> {
    let mut sys = MultiDoFLinearSystem::named("AutomobileLateralSystem");
    let (length, width) = (2.7, 1.54);
    let mass = 2760.0 * 4.44 / 9.81;
    let inertia = mass / 12.0 * (length * length + width * width);
    let com_ratio = 0.2;
    let (a, b) = (com_ratio * length, (1.0 - com_ratio) * length);
    let friction_slope = 0.6 / 5f64.to_radians();
    let normal_force = mass * 9.81;
    super::add_constants(
        &mut sys,
        &[
            ("U", 20.0, "m/s"),
            ("m", mass, "kg"),
            ("a", a, "m"),
            ("b", b, "m"),
            ("I", inertia, "kg m^2"),
            ("Cf", 0.6 * friction_slope * normal_force, "N/rad"),
            ("Cr", 0.4 * friction_slope * normal_force, "N/rad"),
        ],
    )?;
    sys.add_coordinate_with_speed("y", 0.0, "ydot", 0.0)?;
    sys.set_unit("y", "m")?;
    sys.add_coordinate_with_speed("psi", 0.0, "psidot", 0.0)?;
    sys.set_unit("psi", "rad")?;
    sys.set_canonical_matrices(by_name(
        ["U", "m", "a", "b", "I", "Cf", "Cr"],
        |[u, m, a, b, i, cf, cr]| {
            let cross = a * cf - b * cr;
            (
                dmatrix![m, 0.0; 0.0, i],
                dmatrix![(cf + cr) / u, cross / u; cross / u, (a * a * cf + b * b * cr) / u],
                dmatrix![0.0, -(cf + cr); 0.0, -cross],
            )
        },
    ))?;
    sys.add_measurement(
        "deltaf",
        by_name(["time"], |[t]| {
            STEER_AMPLITUDE_DEG.to_radians() * (STEER_FREQUENCY * t).cos()
        }),
    )?;
    sys.add_measurement("deltar", by_name(["deltaf"], |[d]| 0.0 * d))?;
    sys.set_unit("deltaf", "rad")?;
    sys.set_unit("deltar", "rad")?;
    let steer_period = 2.0 * std::f64::consts::PI / STEER_FREQUENCY;
    sys.add_forcing(
        "y",
        Forcing::function(by_name(
            ["Cf", "Cr", "deltaf", "deltar"],
            |[cf, cr, f, r]| cf * f + cr * r,
        ))
        .with_shortest_period(steer_period),
    )?;
    sys.add_forcing(
        "psi",
        Forcing::function(by_name(
            ["a", "b", "Cf", "Cr", "deltaf", "deltar"],
            |[a, b, cf, cr, f, r]| a * cf * f - b * cr * r,
        ))
        .with_shortest_period(steer_period),
    )?;
    crate::plot::builtin::draw_automobile_lateral(&mut sys)?;
    Ok(sys)
}
