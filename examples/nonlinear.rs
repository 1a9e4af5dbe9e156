//! A large-angle pendulum against its linearization, and the clock pendulum with Coulomb
//! friction in its joint that brings it to rest (the guide's nonlinear chapter,
//! docs/guide/07-nonlinear.md); then topic 5, the clock with air drag and joint friction:
//! the straight-line envelope of Coulomb friction against viscous damping's exponential.
//!
//! Headline: with a friction torque T_f the swing loses `4 T_f / k` of amplitude every
//! cycle (k = g L (m_b + m_r/2), from the energy lost on each half swing), 0.01942 rad at
//! μ = 0.1; the simulated peaks fall by that within 1 %.
//!
//! Run with `cargo run --release --example nonlinear`; it writes its pictures into
//! `target/examples/nonlinear/`. `RESONANCE_SHORT=1` shortens the last comparison.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::measured::find_peaks;
use resonance::prelude::*;
use resonance::systems::nonlinear_clock_pendulum;

fn main() -> Outcome {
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

    // The envelope: straight under Coulomb friction, exponential under viscous damping.
    let out = out_dir("nonlinear")?;
    clock.set_constant("coeff_of_friction", 0.1)?;
    let (r, mu, normal) = (
        clock.constant("joint_friction_radius")?,
        clock.constant("coeff_of_friction")?,
        clock.constant("joint_clamp_force")?,
    );
    let (mb, mr, l, g) = (
        clock.constant("bob_mass")?,
        clock.constant("rod_mass")?,
        clock.constant("rod_length")?,
        clock.constant("acc_due_to_gravity")?,
    );
    let friction_torque = 2.0 / 3.0 * r * mu * normal;
    let k = g * l * (mb + mr / 2.0);
    let run = clock.free_response(Sampling::until(5.0).at_rate(1000.0))?;
    let peaks = find_peaks(run.time(), run.column("angle")?)?;
    let stuck = clock
        .events()
        .iter()
        .rev()
        .find(|e| e.name == "angle_vel sticks")
        .map(|e| e.time);
    let drops: Vec<f64> = peaks.windows(2).map(|p| p[0].value - p[1].value).collect();
    let mean_drop = drops.iter().sum::<f64>() / drops.len() as f64;
    println!(
        "Coulomb friction: T_f = {:.4} N m, peaks {} rad, falling {mean_drop:.5} rad a cycle",
        friction_torque,
        peaks
            .iter()
            .map(|p| format!("{:.5}", p.value))
            .collect::<Vec<_>>()
            .join(", ")
    );
    check(
        "amplitude lost per cycle 4 T_f / k [rad]",
        mean_drop,
        4.0 * friction_torque / k,
        0.01 * 4.0 * friction_torque / k,
    )?;
    let path = out.join("coulomb_friction.png");
    let mut plot = run.time_history(&["angle", "angle_vel"])?;
    if let Some(t) = stuck {
        plot = plot.mark_time(t, "sticks");
    }
    plot.title("Clock pendulum with joint friction μ = 0.1 from 5°: a straight-line envelope")
        .save(&path)?;
    wrote(&path);

    // The linear clock with viscous drag chosen to lose the same first-cycle amplitude.
    let mut drag = resonance::systems::clock_pendulum();
    drag.set_coordinate("angle", 5f64.to_radians())?;
    let (inertia, _, _) = drag.canonical_coefficients()?.as_tuple();
    let first_ratio = peaks[0].value / 5f64.to_radians();
    let zeta = -first_ratio.ln() / (2.0 * PI);
    let c_bob = zeta * 2.0 * (inertia * k).sqrt() / (l * l);
    drag.set_constant("viscous_damping", c_bob)?;
    let span = pick(5.0, 2.0);
    let viscous = drag.free_response(Sampling::until(span).at_rate(1000.0))?;
    let friction = clock.free_response(Sampling::until(span).at_rate(1000.0))?;
    let path = out.join("friction_against_drag.png");
    XyPlot::new()
        .line(
            friction.time(),
            friction.column("angle")?,
            "joint friction μ = 0.1",
        )
        .line(
            viscous.time(),
            viscous.column("angle")?,
            &format!("air drag ζ = {zeta:.4}"),
        )
        .x_label("time [s]")
        .y_label("angle [rad]")
        .title("Same first cycle, different envelopes: straight (friction), exponential (drag)")
        .size(900, 500)
        .save(&path)?;
    wrote(&path);
    println!(
        "air drag with the same first-cycle loss (zeta = {zeta:.4}) still swings {:.5} rad at {span} s; friction {}",
        viscous.column("angle")?.last().copied().unwrap_or(0.0),
        stuck
            .map(|t| format!("stopped it at {t:.3} s"))
            .unwrap_or_else(|| "had not stopped it in 5 s".to_string())
    );
    Ok(())
}
