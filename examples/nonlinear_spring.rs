//! Topic 11, a nonlinear spring from Lagrange's method: a slider of mass m on a level rod,
//! held by a linear spring (stiffness k, free length l0) anchored at height h above the
//! rod. The spring's length is `sqrt(x² + h²)`, so `V = k (sqrt(x² + h²) − l0)² / 2` and
//! Lagrange's method gives `m x'' + k x (1 − l0 / sqrt(x² + h²)) = 0`: a linear spring made
//! nonlinear by its kinematics.
//!
//! Headline: with the anchor higher than the free length (h = 1.2 l0) the linearization is
//! `ωn = sqrt(k (1 − l0/h) / m)`, to 1e-12. With h = l0 the linearization has no stiffness
//! at all; for small swings the force is `k x³ / (2 h²)`, and a cubic oscillator of
//! amplitude A has the period `T = 4 K(1/√2) / (A sqrt(α))`, α = k / (2 m h²),
//! K(1/√2) = 1.8540746773 (the complete elliptic integral): halve the swing and the
//! period doubles. The simulated period of a swing of A = 0.02 h is within 0.1 % of it
//! (the next term of the force's expansion is of relative size (A/h)² = 4e-4).
//!
//! Run with `cargo run --release --example nonlinear_spring`; it writes into
//! `target/examples/nonlinear_spring/`. `RESONANCE_SHORT=1` simulates two periods of the
//! larger swing only.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::measured::estimate_period_interpolated;
use resonance::prelude::*;

const MASS: f64 = 1.0; // kg
const STIFFNESS: f64 = 1e4; // N/m
const FREE_LENGTH: f64 = 0.5; // m
/// K(1/√2) = Γ(1/4)² / (4 √π).
const QUARTER_K: f64 = 1.854_074_677_301_372;

fn main() -> Outcome {
    let out = out_dir("nonlinear_spring")?;
    let mut s = Scope::new();
    s.constants(["m", "k", "l0", "h"])?;
    s.coordinate_with_speed("x", "v")?;
    let mut lagrange = Lagrange::new(&s)?;
    lagrange
        .kinetic_energy("m*v^2/2")?
        .potential_energy("k*(sqrt(x^2 + h^2) - l0)^2/2")?;
    let eom = lagrange.equations_of_motion()?;
    println!("{}\n", eom.to_unicode());

    // The anchor above the free length: a pretensioned spring, linear for small swings.
    let high = 1.2 * FREE_LENGTH;
    let mut sys = LagrangianSystem::new(
        eom,
        &[
            ("m", MASS),
            ("k", STIFFNESS),
            ("l0", FREE_LENGTH),
            ("h", high),
        ],
    )?;
    let matrices = sys.linear_system(&[])?.canonical_matrices()?;
    let wn = (matrices.stiffness[(0, 0)] / matrices.mass[(0, 0)]).sqrt();
    println!(
        "h = 1.2 l0: linearized stiffness {:.3} N/m, wn = {wn:.4} rad/s",
        matrices.stiffness[(0, 0)]
    );
    check(
        "wn = sqrt(k (1 - l0/h) / m) [rad/s]",
        wn,
        (STIFFNESS * (1.0 - FREE_LENGTH / high) / MASS).sqrt(),
        1e-12,
    )?;

    // The anchor at the free length: no linear stiffness, a cubic spring.
    sys.set_constant("h", FREE_LENGTH)?;
    let matrices = sys.linear_system(&[])?.canonical_matrices()?;
    println!(
        "h = l0: linearized stiffness {:.3e} N/m (none)",
        matrices.stiffness[(0, 0)].abs()
    );
    let alpha = STIFFNESS / (2.0 * MASS * FREE_LENGTH * FREE_LENGTH);
    let cubic_period = |a: f64| 4.0 * QUARTER_K / (a * alpha.sqrt());
    let mut plot = XyPlot::new()
        .x_label("time [s]")
        .y_label("slider position x [mm]")
        .title("Slider on a spring anchored at its free length (k = 10 kN/m, h = 0.5 m)");
    let amplitudes = pick(vec![0.02, 0.01], vec![0.02]);
    for (i, &ratio) in amplitudes.iter().enumerate() {
        let a = ratio * FREE_LENGTH;
        let expected = cubic_period(a);
        sys.set_coordinate("x", a)?;
        let run = sys.free_response(Sampling::until(2.1 * expected).at_rate(200.0))?;
        let period = estimate_period_interpolated(run.time(), run.column("x")?)?;
        println!(
            "from x = {:.1} mm: period {period:.5} s (cubic closed form {expected:.5} s)",
            a * 1e3
        );
        if i == 0 {
            check(
                "period of the cubic spring at A = 0.02 h [s]",
                period,
                expected,
                1e-3 * expected,
            )?;
        }
        let mm: Vec<f64> = run.column("x")?.iter().map(|x| x * 1e3).collect();
        plot = plot.line(
            run.time(),
            &mm,
            &format!("from {:.0} mm: T = {period:.2} s", a * 1e3),
        );
    }
    let path = out.join("swings.png");
    plot.size(900, 450).save(&path)?;
    wrote(&path);
    Ok(())
}
