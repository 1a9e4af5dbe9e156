//! The washing machine from Lagrange's method: a tub of mass M on springs of total
//! stiffness k and dampers c moves vertically by x; a lump of wet laundry of mass m sticks
//! to the drum at radius e, which spins at ω. The lump sits at `(e cos ωt, x + e sin ωt)`,
//! so the kinetic energy holds time:
//! `T = M x'²/2 + m ((x' + e ω cos ωt)² + (e ω sin ωt)²)/2`, `V = k x²/2` (measured from
//! the static equilibrium) and Rayleigh's `R = c x'²/2`. Lagrange's method gives
//! `(M + m) x'' + c x' + k x = m e ω² sin ωt`, the rotating unbalance.
//!
//! Headline: the linearization's natural frequency is `ωn = sqrt(k / (M + m))` (to 1e-12),
//! and the simulated steady amplitude at the spin speed equals the closed form
//! `X = m e ω² / sqrt((k − (M + m) ω²)² + (c ω)²)` within 0.5 % (the sampling at 60
//! points a period misses a peak by at most 1 − cos(π/60) = 0.14 %).
//!
//! Run with `cargo run --release --example washing_machine`; it writes into
//! `target/examples/washing_machine/`. `RESONANCE_SHORT=1` simulates 4 s instead of 6.

mod common;

use common::{check, max_abs, out_dir, pick, wrote, Outcome};
use resonance::prelude::*;

const TUB: f64 = 60.0; // kg, M
const LUMP: f64 = 0.5; // kg, m
const RADIUS: f64 = 0.25; // m, e
const STIFFNESS: f64 = 40e3; // N/m, k
const ZETA: f64 = 0.1;

/// The closed-form steady amplitude of the rotating unbalance at spin speed `w`.
fn amplitude(w: f64, c: f64) -> f64 {
    LUMP * RADIUS * w * w / ((STIFFNESS - (TUB + LUMP) * w * w).powi(2) + (c * w).powi(2)).sqrt()
}

fn main() -> Outcome {
    let out = out_dir("washing_machine")?;
    let mut s = Scope::new();
    s.constants(["M", "m", "e", "w", "k", "c"])?;
    s.coordinate_with_speed("x", "v")?;
    let mut lagrange = Lagrange::new(&s)?;
    lagrange
        .kinetic_energy("M*v^2/2 + m*((v + e*w*cos(w*time))^2 + (e*w*sin(w*time))^2)/2")?
        .potential_energy("k*x^2/2")?
        .dissipation("c*v^2/2")?;
    let eom = lagrange.equations_of_motion()?;
    println!("{}\n", eom.to_unicode());

    let total = TUB + LUMP;
    let c = 2.0 * ZETA * (STIFFNESS * total).sqrt();
    let spin = 1000.0 * 2.0 * PI / 60.0; // 1000 rpm
    let mut sys = LagrangianSystem::new(
        eom,
        &[
            ("M", TUB),
            ("m", LUMP),
            ("e", RADIUS),
            ("w", spin),
            ("k", STIFFNESS),
            ("c", c),
        ],
    )?;
    let matrices = sys.linear_system(&[])?.canonical_matrices()?;
    let wn = (matrices.stiffness[(0, 0)] / matrices.mass[(0, 0)]).sqrt();
    println!(
        "linearized: M + m = {:.3} kg, k = {:.0} N/m, wn = {wn:.4} rad/s ({:.1} rpm)",
        matrices.mass[(0, 0)],
        matrices.stiffness[(0, 0)],
        wn * 60.0 / (2.0 * PI)
    );
    check(
        "wn = sqrt(k / (M + m)) [rad/s]",
        wn,
        (STIFFNESS / total).sqrt(),
        1e-12,
    )?;

    // Start at rest with the drum already spinning; the transient decays as
    // exp(-zeta wn t), under 1e-4 of itself after 4 s.
    let end = pick(6.0, 4.0);
    let rate = 60.0 * spin / (2.0 * PI);
    let run = sys.free_response(Sampling::until(end).at_rate(rate))?;
    let last = run.between(end - 0.5, end)?;
    let simulated = max_abs(last.column("x")?);
    let closed = amplitude(spin, c);
    println!(
        "at 1000 rpm: the tub moves ±{:.4} mm (closed form ±{:.4} mm; m e / (M + m) = {:.4} mm)",
        simulated * 1e3,
        closed * 1e3,
        LUMP * RADIUS / total * 1e3
    );
    check(
        "steady amplitude at 1000 rpm [m]",
        simulated,
        closed,
        5e-3 * closed,
    )?;

    // The same start at the spin speed that matches the tub's frequency.
    sys.set_constant("w", wn)?;
    let resonant = sys.free_response(Sampling::until(end).at_rate(rate))?;
    println!(
        "at {:.0} rpm (resonance) it grows towards ±{:.2} mm",
        wn * 60.0 / (2.0 * PI),
        amplitude(wn, c) * 1e3
    );
    let mm = |v: &[f64]| v.iter().map(|x| x * 1e3).collect::<Vec<f64>>();
    let path = out.join("response.png");
    XyPlot::new()
        .x_label("time [s]")
        .y_label("tub displacement x [mm]")
        .title("Washing machine (60 kg tub, 0.5 kg lump at 0.25 m, ζ = 0.1) from rest")
        .line(
            resonant.time(),
            &mm(resonant.column("x")?),
            &format!("spin at resonance, {:.0} rpm", wn * 60.0 / (2.0 * PI)),
        )
        .line(run.time(), &mm(run.column("x")?), "spin at 1000 rpm")
        .size(900, 450)
        .save(&path)?;
    wrote(&path);
    Ok(())
}
