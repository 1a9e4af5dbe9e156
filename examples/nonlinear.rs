//! A large-angle pendulum against its linearization, and the clock pendulum with Coulomb
//! friction in its joint that brings it to rest (the guide's nonlinear chapter, docs/guide/07-nonlinear.md).
//!
//! Run with `cargo run --release --example nonlinear`.

use resonance::prelude::*;
use resonance::systems::nonlinear_clock_pendulum;

fn main() -> Result<(), Error> {
    // A pendulum released from 90 degrees: theta'' = -(g / l) sin(theta).
    let mut pendulum = SingleDoFNonLinearSystem::new();
    pendulum.add_constant("g", 9.81)?;
    pendulum.add_constant("l", 1.0)?;
    pendulum.add_coordinate_with_speed("theta", 90.0_f64.to_radians(), "omega", 0.0)?;
    pendulum.set_unit("theta", "rad")?;
    pendulum.set_equations(args!(|g, l, theta, omega| [omega, -g / l * theta.sin()]))?;
    // Log each return to the release side: omega falls through zero once a period.
    pendulum.add_event(
        "back",
        args!(|omega| omega),
        Crossing::Falling,
        EventAction::record(),
    )?;
    let swing = pendulum.free_response(10.0)?;
    let period = pendulum.events()[0].time;
    println!(
        "large-angle period: {period:.10} s (small-angle: {:.10} s)",
        2.0 * PI / 9.81_f64.sqrt()
    );
    println!("theta(10 s) = {:.6} rad", swing.column("theta")?[1000]);

    // Its linearization about the bottom is M = 1, C = 0, K = g / l.
    let linear = pendulum.linearize(&[0.0])?;
    println!(
        "linearized K = {:.9} (error estimate {:.1e})",
        linear.matrices.stiffness[(0, 0)],
        linear.error_estimate
    );

    // The clock pendulum at 5 degrees, with and without joint friction.
    let mut clock = nonlinear_clock_pendulum();
    clock.set_coordinate("angle", 5.0_f64.to_radians())?;
    clock.set_solver(Solver::default().tolerances(1e-8, 1e-10))?;
    for mu in [0.0, 0.1] {
        clock.set_constant("coeff_of_friction", mu)?;
        let t = clock.free_response(10.0)?;
        let rest = clock
            .events()
            .iter()
            .rev()
            .find(|e| e.name == "angle_vel sticks");
        let stats = clock.run_stats().expect("it ran");
        println!(
            "mu = {mu}: angle(10 s) = {:+.6} rad, total energy {:.3e} J -> {:.3e} J, {} evaluations{}",
            t.column("angle")?[1000],
            t.column("total_energy")?[0],
            t.column("total_energy")?[1000],
            stats.evaluations,
            rest.map(|e| format!(", at rest from t = {:.6} s", e.time)).unwrap_or_default(),
        );
    }
    Ok(())
}
