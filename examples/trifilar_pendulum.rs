//! Topic 10's third rig, the trifilar pendulum from Lagrange's method: a disc of mass m and
//! inertia I hung level by three strings of length l attached at radius r, twisted by θ.
//! Each string's lower end moves on a chord `2 r sin(θ/2)`, so the disc rises to
//! `z = −sqrt(l² − 4 r² sin²(θ/2))`; the kinetic energy holds the twist and the rise,
//! `T = I θ'²/2 + m z'²/2` with `z' = r² sin θ θ' / sqrt(...)`, and `V = m g z`.
//! The equations come from the energies, are linearized, simulated, and used the way a lab
//! uses the rig: the inertia from a measured period.
//!
//! Headline: the linearization is `I θ'' + (m g r² / l) θ = 0`, so
//! `ωn = sqrt(m g r² / (I l))`, to 1e-12; and the inertia read back from the period of a
//! 2° swing of the nonlinear system, `I = m g r² T² / (4π² l)`, is within 0.05 % (the 2°
//! amplitude lengthens the period by about 1e-4, so I reads 2e-4 high).
//!
//! Run with `cargo run --release --example trifilar_pendulum`; it writes into
//! `target/examples/trifilar_pendulum/`. `RESONANCE_SHORT=1` simulates 6 s instead of 20.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::measured::estimate_period_interpolated;
use resonance::prelude::*;

fn main() -> Outcome {
    let out = out_dir("trifilar_pendulum")?;
    let mut s = Scope::new();
    s.constants(["m", "I", "r", "l", "g"])?;
    s.coordinate_with_speed("theta", "omega")?;
    let mut lagrange = Lagrange::new(&s)?;
    lagrange
        .kinetic_energy(
            "I*omega^2/2 + m*(r^2*sin(theta)*omega/sqrt(l^2 - 4*r^2*sin(theta/2)^2))^2/2",
        )?
        .potential_energy("-m*g*sqrt(l^2 - 4*r^2*sin(theta/2)^2)")?;
    let eom = lagrange.equations_of_motion()?;
    println!("{}\n", eom.to_unicode());

    // A 2 kg disc of 0.02 kg m² (a bicycle wheel's hub and rim would be larger) on 1 m
    // strings at 0.15 m.
    let (m, inertia, r, l, g) = (2.0, 0.02, 0.15, 1.0, 9.81);
    let mut sys = LagrangianSystem::new(
        eom,
        &[("m", m), ("I", inertia), ("r", r), ("l", l), ("g", g)],
    )?;
    let linear = sys.linear_system(&[])?;
    let matrices = linear.canonical_matrices()?;
    let wn = (matrices.stiffness[(0, 0)] / matrices.mass[(0, 0)]).sqrt();
    println!(
        "linearized: M = {:.6} kg m², K = {:.6} N m/rad, wn = {wn:.6} rad/s, T = {:.6} s",
        matrices.mass[(0, 0)],
        matrices.stiffness[(0, 0)],
        2.0 * PI / wn
    );
    let closed = (m * g * r * r / (inertia * l)).sqrt();
    check("wn = sqrt(m g r^2 / (I l)) [rad/s]", wn, closed, 1e-12)?;

    // The lab: twist by 2 degrees, time the swings, infer I.
    sys.set_coordinate("theta", 2f64.to_radians())?;
    let small = sys.free_response(Sampling::until(pick(20.0, 6.0)).at_rate(500.0))?;
    let period = estimate_period_interpolated(small.time(), small.column("theta")?)?;
    let measured = m * g * r * r * period * period / (4.0 * PI * PI * l);
    println!(
        "from a 2° twist: T = {period:.6} s, so I = m g r² T² / (4 pi² l) = {measured:.6} kg m²"
    );
    check(
        "inertia from the period [kg m²]",
        measured,
        inertia,
        5e-4 * inertia,
    )?;

    // Large twists swing more slowly: the strings' chord grows slower than the angle.
    println!("\ntwist [deg]  period [s]  I from the small-angle formula [kg m²]");
    let mut plot = XyPlot::new()
        .x_label("time [s]")
        .y_label("twist θ [rad]")
        .title("Trifilar pendulum (I = 0.02 kg m², r = 0.15 m, l = 1 m) from three twists");
    for degrees in [2.0, 30.0, 60.0] {
        let start: f64 = degrees;
        sys.set_coordinate("theta", start.to_radians())?;
        let run = sys.free_response(Sampling::until(pick(10.0, 6.0)).at_rate(500.0))?;
        let t = estimate_period_interpolated(run.time(), run.column("theta")?)?;
        println!(
            "{degrees:11.0}  {t:10.5}  {:.5}",
            m * g * r * r * t * t / (4.0 * PI * PI * l)
        );
        plot = plot.line(
            run.time(),
            run.column("theta")?,
            &format!("from {degrees}°"),
        );
    }
    let path = out.join("twists.png");
    plot.size(900, 500).save(&path)?;
    wrote(&path);
    Ok(())
}
