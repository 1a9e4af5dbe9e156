//! The code of the guide's Lagrange chapter (docs/guide/09-lagrange.md): a double pendulum derived from its
//! energies, its linearized M and K printed, and simulated (nonlinear and linear).

use resonance::derived::{ExpressionMeasurements, LagrangianSystem};
use resonance::prelude::*;
use resonance::sym::{Lagrange, Scope};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // Two point masses on rigid massless links; q1 and q2 are absolute angles from the
    // downward vertical, u1 and u2 their speeds.
    let mut s = Scope::new();
    s.constants(["m1", "m2", "l1", "l2", "g"])?;
    s.coordinate_with_speed("q1", "u1")?;
    s.coordinate_with_speed("q2", "u2")?;

    let mut lagrange = Lagrange::new(&s)?;
    lagrange
        .kinetic_energy(
            "m1*(l1*u1)^2/2 + m2*((l1*cos(q1)*u1 + l2*cos(q2)*u2)^2 \
             + (l1*sin(q1)*u1 + l2*sin(q2)*u2)^2)/2",
        )?
        .potential_energy("-m1*g*l1*cos(q1) - m2*g*(l1*cos(q1) + l2*cos(q2))")?;
    let eom = lagrange.equations_of_motion()?;
    println!("M(q) q'' = f(q, q'):\n{eom}\n");
    println!("{}", eom.to_unicode());

    // About the hanging equilibrium (every coordinate and speed 0).
    let linear = eom.linearize(&[])?;
    println!("Linearized about the bottom:\n{linear}");

    // The same equations as a system of the core, compiled once.
    let mut sys = LagrangianSystem::new(
        eom,
        &[
            ("m1", 1.0),
            ("m2", 0.5),
            ("l1", 1.0),
            ("l2", 0.7),
            ("g", 9.81),
        ],
    )?;
    sys.set_coordinate("q1", 0.6)?;
    sys.set_coordinate("q2", -0.3)?;
    sys.add_measurement_expression("x2", "l1*sin(q1) + l2*sin(q2)")?;
    let swing = sys.free_response(Sampling::until(10.0).at_rate(100.0))?;
    println!(
        "q2(10 s) = {:.6} rad, x2(10 s) = {:.6} m",
        swing.column("q2")?[1000],
        swing.column("x2")?[1000]
    );

    // Its linear system: the exact free response, the natural frequencies, ...
    sys.set_coordinate("q1", 0.01)?;
    sys.set_coordinate("q2", 0.0)?;
    let mut small = sys.linear_system(&[])?;
    let m = small.canonical_matrices()?;
    println!("M = {:.4}K = {:.4}", m.mass, m.stiffness);
    let exact = small.free_response(10.0)?;
    let numeric = sys.free_response(10.0)?;
    println!(
        "small swings, q1(10 s): linear {:.8}, nonlinear {:.8}",
        exact.column("q1")?[1000],
        numeric.column("q1")?[1000]
    );
    Ok(())
}
