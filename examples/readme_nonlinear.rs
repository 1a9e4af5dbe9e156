//! The code of the README's nonlinear section, kept compiling and running.

use resonance::prelude::*;
use resonance::systems::nonlinear_clock_pendulum;

fn main() -> Result<(), Error> {
    // A pendulum released from 90 degrees: theta'' = -(g / l) sin(theta).
    let mut pendulum = SingleDoFNonLinearSystem::new();
    pendulum.set_constant("g", 9.81)?;
    pendulum.set_constant("l", 1.0)?;
    pendulum.set_coordinate("theta", 90.0_f64.to_radians())?;
    pendulum.set_speed("omega", 0.0)?;
    pendulum.set_equations(["g", "l", "theta", "omega"], |[g, l, theta, omega]| {
        [omega, -g / l * theta.sin()]
    })?;
    // Log each return to the release side: omega falls through zero once a period.
    pendulum.add_event(
        "back",
        ["omega"],
        |[w]| w,
        Crossing::Falling,
        EventAction::record(),
    )?;
    let swing = pendulum.free_response(10.0)?;
    println!("period {:.10} s", pendulum.events()[0].time); // 4 K(sin 45°) / wn = 2.3678419...
    println!("theta(10 s) = {:.6} rad", swing.column("theta")?[1000]);

    // Linearized about the bottom: M = 1, C = 0, K = g / l.
    let linear = pendulum.linearize(&[0.0])?;
    println!("K = {:.9}", linear.matrices.stiffness[(0, 0)]);

    // The clock pendulum with Coulomb friction in its joint, declared rather than
    // written as sign(angle_vel): it slips, comes to rest at an exactly located time,
    // and sticks once gravity no longer beats the friction torque.
    let mut clock = nonlinear_clock_pendulum();
    clock.set_coordinate("angle", 5.0_f64.to_radians())?;
    clock.set_constant("coeff_of_friction", 0.1)?;
    let t = clock.free_response(10.0)?;
    let rest = clock.events().iter().find(|e| e.name == "angle_vel sticks");
    println!(
        "at rest from t = {:.6} s at {:+.6} rad",
        rest.map_or(f64::NAN, |e| e.time),
        t.column("angle")?[1000]
    );
    Ok(())
}
