//! Topic 14, balancing your car tire at the autoshop: a wheel and its share of the
//! suspension (unsprung mass M = 40 kg on the tire's 200 kN/m, ζ = 0.15) carries a 30 g
//! unbalance at the rim's 0.2 m. Rolling at road speed v on a 0.3 m tire, the wheel spins at
//! ω = v / R, and the unbalance shakes it with `m0 e ω² sin ωt`:
//! `M x'' + c x' + k x = m0 e ω² sin ωt`.
//!
//! Headline: the simulated steady amplitudes at five road speeds equal the closed form
//! `X = (m0 e / M) r² / sqrt((1 − r²)² + (2ζr)²)`, r = ω / ωn, within 0.5 % (60 samples a
//! period miss a peak by at most 1 − cos(π/60) = 0.14 %); the worst shaking is at
//! `r = 1 / sqrt(1 − 2ζ²)`, which the example prints as a road speed.
//!
//! Run with `cargo run --release --example unbalanced_tire`; it writes into
//! `target/examples/unbalanced_tire/`. `RESONANCE_SHORT=1` simulates three speeds instead
//! of five.

mod common;

use common::{check, max_abs, out_dir, pick, wrote, Outcome};
use resonance::linear::ForcingOptions;
use resonance::prelude::*;

const MASS: f64 = 40.0; // kg, the unsprung mass
const STIFFNESS: f64 = 200e3; // N/m, the tire
const ZETA: f64 = 0.15;
const UNBALANCE: f64 = 0.030; // kg
const ECCENTRICITY: f64 = 0.2; // m
const TIRE_RADIUS: f64 = 0.3; // m

/// The closed-form steady amplitude at frequency ratio `r`.
fn amplitude(r: f64) -> f64 {
    UNBALANCE * ECCENTRICITY / MASS * r * r
        / ((1.0 - r * r).powi(2) + (2.0 * ZETA * r).powi(2)).sqrt()
}

fn main() -> Outcome {
    let out = out_dir("unbalanced_tire")?;
    let mut wheel = resonance::systems::mass_spring_damper();
    wheel.set_constant("mass", MASS)?;
    wheel.set_constant("stiffness", STIFFNESS)?;
    wheel.set_constant("damping", 2.0 * ZETA * (STIFFNESS * MASS).sqrt())?;
    let wn = (STIFFNESS / MASS).sqrt();
    let kmh = |w: f64| w * TIRE_RADIUS * 3.6;
    let peak = 1.0 / (1.0 - 2.0 * ZETA * ZETA).sqrt();
    println!(
        "wheel hop: fn = {:.3} Hz, reached at {:.1} km/h; the worst shaking at r = {peak:.4}, {:.1} km/h",
        wn / (2.0 * PI),
        kmh(wn),
        kmh(peak * wn)
    );

    println!("\nspeed [km/h]  r      X simulated [mm]  X closed form [mm]");
    let speeds: Vec<f64> = pick(
        vec![40.0, 70.0, kmh(peak * wn), 110.0, 160.0],
        vec![40.0, kmh(peak * wn), 160.0],
    );
    let mut worst: f64 = 0.0;
    let mut simulated = Vec::new();
    for &v in &speeds {
        let w = v / 3.6 / TIRE_RADIUS;
        let rate = 60.0 * w / (2.0 * PI);
        // 2 s: the transient decays as exp(-zeta wn t) = 6e-10 of itself.
        let run = wheel.rotating_unbalance_response(
            UNBALANCE,
            ECCENTRICITY,
            w,
            ForcingOptions::new(Sampling::until(2.0).at_rate(rate)),
        )?;
        let x = max_abs(run.between(1.7, 2.0)?.column("position")?);
        let closed = amplitude(w / wn);
        worst = worst.max((x - closed).abs() / closed);
        println!(
            "{v:12.1}  {:5.3}  {:16.4}  {:18.4}",
            w / wn,
            x * 1e3,
            closed * 1e3
        );
        simulated.push(x * 1e3);
    }
    check(
        "largest relative difference of the simulated amplitudes from the closed form",
        worst,
        0.0,
        5e-3,
    )?;

    let grid: Vec<f64> = (1..=400).map(|i| 0.5 * i as f64).collect();
    let curve: Vec<f64> = grid
        .iter()
        .map(|v| amplitude(v / 3.6 / TIRE_RADIUS / wn) * 1e3)
        .collect();
    let path = out.join("amplitude.png");
    XyPlot::new()
        .x_label("road speed [km/h]")
        .y_label("wheel amplitude X [mm]")
        .title("Unbalanced tire: 30 g at 0.2 m on a 40 kg wheel, 200 kN/m tire, ζ = 0.15")
        .line(&grid, &curve, "closed form")
        .points(&speeds, &simulated, "simulated steady state")
        .size(900, 450)
        .save(&path)?;
    wrote(&path);
    Ok(())
}
