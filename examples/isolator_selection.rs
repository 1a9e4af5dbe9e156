//! Topic 19, isolator selection: a 50 kg pump running at 1800 rpm with a rotating
//! unbalance (0.02 kg at 0.05 m) stands on four isolators. The
//! specification: at most 10 % of the unbalance force reaches the floor at the running
//! speed, and at most 10 mm of static deflection under the pump's weight. Each isolator of
//! a small catalogue is judged by the force transmissibility
//! `T = sqrt((1 + (2ζr)²) / ((1 − r²)² + (2ζr)²))`, r = ω / ωn, and the chosen one is
//! simulated.
//!
//! Headline: the chosen mount's simulated transmitted force `k x + c x'` at steady state,
//! over the unbalance force `m0 e ω²`, equals T within 0.4 % (40 samples a period miss a
//! peak by 1 − cos(π/40) = 0.3 %, and 0.1 % for the transient left).
//!
//! Run with `cargo run --release --example isolator_selection`; it writes into
//! `target/examples/isolator_selection/`. `RESONANCE_SHORT=1` simulates 4 s instead of 10.

mod common;

use common::{check, max_abs, out_dir, pick, wrote, Outcome};
use resonance::linear::ForcingOptions;
use resonance::prelude::*;

const MASS: f64 = 50.0; // kg, the pump
const UNBALANCE: f64 = 0.02; // kg
const ECCENTRICITY: f64 = 0.05; // m
const SPEC_TRANSMISSIBILITY: f64 = 0.10;
const SPEC_DEFLECTION: f64 = 0.010; // m

/// The catalogue: name, total stiffness of the four mounts (N/m) and damping ratio.
const CATALOGUE: [(&str, f64, f64); 5] = [
    ("steel spring S-500", 500e3, 0.01),
    ("steel spring S-200", 200e3, 0.01),
    ("neoprene N-80", 80e3, 0.08),
    ("neoprene N-40", 40e3, 0.10),
    ("rubber R-20", 20e3, 0.20),
];

fn transmissibility(r: f64, zeta: f64) -> f64 {
    let d = 2.0 * zeta * r;
    ((1.0 + d * d) / ((1.0 - r * r).powi(2) + d * d)).sqrt()
}

fn main() -> Outcome {
    let out = out_dir("isolator_selection")?;
    let w = 1800.0 * 2.0 * PI / 60.0;
    println!(
        "pump: {MASS} kg at 1800 rpm ({w:.2} rad/s), unbalance force {:.1} N\n",
        UNBALANCE * ECCENTRICITY * w * w
    );
    println!("isolator              k [N/m]   zeta   fn [Hz]  r      T       static [mm]  verdict");
    let mut chosen = None;
    for (name, k, zeta) in CATALOGUE {
        let wn = (k / MASS).sqrt();
        let t = transmissibility(w / wn, zeta);
        let deflection = MASS * 9.81 / k;
        let ok = t <= SPEC_TRANSMISSIBILITY && deflection <= SPEC_DEFLECTION;
        let verdict = match (t <= SPEC_TRANSMISSIBILITY, deflection <= SPEC_DEFLECTION) {
            (true, true) => "meets both",
            (false, _) => "transmits too much",
            (true, false) => "sags too much",
        };
        println!(
            "{name:20}  {k:8.0}  {zeta:5.2}  {:7.3}  {:5.2}  {t:6.4}  {:11.1}  {verdict}",
            wn / (2.0 * PI),
            w / wn,
            deflection * 1e3
        );
        // The stiffest mount that meets both: the least sag and the least drift.
        if ok && chosen.is_none() {
            chosen = Some((name, k, zeta));
        }
    }
    let Some((name, k, zeta)) = chosen else {
        return Err("no isolator of the catalogue meets the specification".into());
    };
    println!("\nchosen: {name}");

    let mut pump = resonance::systems::mass_spring_damper();
    pump.set_constant("mass", MASS)?;
    pump.set_constant("stiffness", k)?;
    pump.set_constant("damping", 2.0 * zeta * (k * MASS).sqrt())?;
    let rate = 40.0 * w / (2.0 * PI);
    let run = pump.rotating_unbalance_response(
        UNBALANCE,
        ECCENTRICITY,
        w,
        ForcingOptions::new(Sampling::until(pick(10.0, 4.0)).at_rate(rate)),
    )?;
    let c = pump.constant("damping")?;
    let transmitted: Vec<f64> = run
        .column("position")?
        .iter()
        .zip(run.column("velocity")?)
        .map(|(x, v)| k * x + c * v)
        .collect();
    let last_second = &transmitted[transmitted.len() - rate as usize..];
    let ratio = max_abs(last_second) / (UNBALANCE * ECCENTRICITY * w * w);
    let expected = transmissibility(w / (k / MASS).sqrt(), zeta);
    println!(
        "simulated: {:.2} N reaches the floor, {:.2} % of the unbalance force",
        max_abs(last_second),
        100.0 * ratio
    );
    check(
        "transmitted / unbalance force, the transmissibility",
        ratio,
        expected,
        (1.0 - (PI / 40.0).cos()) * expected + 1e-3 * expected,
    )?;

    let mut plot = XyPlot::new()
        .x_label("running speed [rpm]")
        .y_label("force transmissibility [1]")
        .title("Isolators against the 10 % specification at 1800 rpm (clipped at 0.6)");
    let rpm: Vec<f64> = (1..=600).map(|i| 5.0 * i as f64).collect();
    for (name, k, zeta) in CATALOGUE {
        let wn = (k / MASS).sqrt();
        let t: Vec<f64> = rpm
            .iter()
            .map(|n| transmissibility(n * 2.0 * PI / 60.0 / wn, zeta).min(0.6))
            .collect();
        plot = plot.line(&rpm, &t, name);
    }
    let path = out.join("transmissibility.png");
    plot.line(
        &[0.0, 3000.0],
        &[SPEC_TRANSMISSIBILITY; 2],
        "10 % specification",
    )
    .points(&[1800.0], &[expected], &format!("{name} at 1800 rpm"))
    .size(900, 500)
    .save(&path)?;
    wrote(&path);
    Ok(())
}
