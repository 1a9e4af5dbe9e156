//! Topic 6, the vertical vibration of a bus driver's seat: the seat and driver (80 kg) on
//! a spring and damper, the bus floor moving `y = Y sin(ω t)`. The transient and the
//! steady state, a sweep of floor frequencies against the displacement transmissibility,
//! and the frequency at which the seat resonates.
//!
//! The seat: k = 80 (2π 3 Hz)² N/m so that fn = 3 Hz, ζ = 0.1.
//!
//! Headline: the simulated steady amplitude ratio at every swept frequency matches
//! `X/Y = sqrt((1 + (2ζr)²) / ((1 − r²)² + (2ζr)²))` within 0.31 % (40 samples a period
//! miss a peak by at most 1 − cos(π/40)), and the ratio peaks at
//! `r = sqrt(sqrt(1 + 8ζ²) − 1) / (2ζ)` (0.9903 at ζ = 0.1), just below fn.
//!
//! Run with `cargo run --release --example bus_seat`; it writes into
//! `target/examples/bus_seat/`. `RESONANCE_SHORT=1` sweeps 8 frequencies instead of 40.

mod common;

use common::{check, max_abs, out_dir, pick, wrote, Outcome};
use resonance::prelude::*;

const FLOOR: f64 = 0.01; // m, the floor's amplitude

fn main() -> Outcome {
    let out = out_dir("bus_seat")?;
    let mut seat = resonance::systems::base_excitation();
    let (m, zeta) = (80.0, 0.1);
    let wn = 2.0 * PI * 3.0;
    seat.set_constant("mass", m)?;
    seat.set_constant("stiffness", m * wn * wn)?;
    seat.set_constant("damping", 2.0 * zeta * m * wn)?;
    println!(
        "seat: k = {:.0} N/m, c = {:.1} N s/m, fn = {:.3} Hz, zeta = {:.3}",
        seat.constant("stiffness")?,
        seat.constant("damping")?,
        seat.natural_frequency_hz()?,
        seat.damping_ratio()?
    );

    // The floor at 2 Hz from rest: the transient at fn dies out as e^(-zeta wn t).
    let floor = |w: f64| Sine {
        amplitude: FLOOR,
        frequency: w,
    };
    let start = seat.sinusoidal_base_displacing_response(floor(2.0 * 2.0 * PI), 3.0)?;
    let path = out.join("transient_and_steady.png");
    start
        .time_history(&["position", "displacing_function"])?
        .overlay(true)
        .label("position", "seat")
        .label("displacing_function", "floor")
        .title("Seat on a floor moving 1 cm at 2 Hz: transient, then steady state")
        .save(&path)?;
    wrote(&path);

    // The sweep: the last 2 s of 10 s runs (the transient is e^-19 by then) at 40 samples
    // per forcing period, beside the closed form.
    let transmissibility = |r: f64| {
        let d = 2.0 * zeta * r;
        ((1.0 + d * d) / ((1.0 - r * r).powi(2) + d * d)).sqrt()
    };
    let count = pick(40, 8);
    let (mut f_sim, mut ratio_sim) = (Vec::new(), Vec::new());
    let mut worst: f64 = 0.0;
    println!("\nfloor f [Hz]  X/Y simulated  X/Y closed form");
    for i in 0..count {
        let f = 0.5 + 7.5 * i as f64 / (count - 1) as f64;
        let w = 2.0 * PI * f;
        let run = seat.sinusoidal_base_displacing_response(
            floor(w),
            Sampling::until(10.0).at_rate(40.0 * f.max(3.0)),
        )?;
        let x = run.column("position")?;
        let tail = &x[x.len() - (2.0 * 40.0 * f.max(3.0)) as usize..];
        let ratio = max_abs(tail) / FLOOR;
        let exact = transmissibility(w / wn);
        worst = worst.max((ratio / exact - 1.0).abs());
        if i % pick(5, 1) == 0 {
            println!("{f:12.3}  {ratio:13.4}  {exact:15.4}");
        }
        f_sim.push(f);
        ratio_sim.push(ratio);
    }
    // 40 samples a period find the peak to 1 - cos(pi/40) = 0.3 %: compare the worst
    // case against that bound.
    check(
        "worst relative error of the swept X/Y against the transmissibility",
        worst,
        0.0,
        1.0 - (PI / 40.0).cos(),
    )?;

    let r_peak = ((1.0 + 8.0 * zeta * zeta).sqrt() - 1.0).sqrt() / (2.0 * zeta);
    let fine: Vec<f64> = (0..=2000).map(|i| 0.5 + 7.5 * i as f64 / 2000.0).collect();
    let curve: Vec<f64> = fine
        .iter()
        .map(|f| transmissibility(2.0 * PI * f / wn))
        .collect();
    let peak = (0..fine.len())
        .max_by(|&a, &b| curve[a].total_cmp(&curve[b]))
        .unwrap_or(0);
    println!(
        "resonance: X/Y peaks at {:.3} on the grid at {:.4} Hz; closed form r = {r_peak:.4}, {:.4} Hz",
        curve[peak],
        fine[peak],
        r_peak * 3.0
    );
    check(
        "frequency of the largest transmissibility [Hz]",
        fine[peak],
        r_peak * 3.0,
        7.5 / 2000.0,
    )?;
    let path = out.join("transmissibility.png");
    XyPlot::new()
        .line(&fine, &curve, "closed form")
        .points(&f_sim, &ratio_sim, "simulated steady state")
        .x_label("floor frequency [Hz]")
        .y_label("seat amplitude / floor amplitude [1]")
        .title("Seat transmissibility: fn = 3 Hz, ζ = 0.1")
        .size(900, 500)
        .save(&path)?;
    wrote(&path);
    Ok(())
}
