//! Forced vibration of one degree of freedom: a sinusoidal force with its
//! transient, the frequency response around resonance, the undamped resonance growth, a
//! sawtooth force from its Fourier series, a car on a bumpy road (base excitation and
//! transmissibility) and an unbalanced tire; trajectories written to CSV.
//!
//! Run with `cargo run --release --example forced_response`.

use resonance::linear::frequency::{displacement_transmissibility, rotating_unbalance_ratio};
use resonance::prelude::*;

fn main() -> Result<(), resonance::Error> {
    let out = std::path::Path::new("target/forced_response");
    std::fs::create_dir_all(out).map_err(|source| resonance::Error::Io {
        path: out.display().to_string(),
        source,
    })?;

    // Inman's Example 2.1.1 with light damping: m = 10 kg, c = 10 kg/s, k = 1000 N/m,
    // pushed from x0 = 0 m, v0 = 0.2 m/s by F(t) = 23 cos(20 t) N.
    let mut sys = resonance::systems::mass_spring_damper();
    sys.set_constant("mass", 10.0)?;
    sys.set_constant("damping", 10.0)?;
    sys.set_constant("stiffness", 1000.0)?;
    sys.set_speed("velocity", 0.2)?;
    println!(
        "{} system, wn = {} rad/s, zeta = {}",
        sys.damping_regime()?,
        sys.natural_frequency()?,
        sys.damping_ratio()?
    );
    let trajectory = sys.sinusoidal_forcing_response(
        Cosine {
            amplitude: 23.0,
            frequency: 20.0,
        },
        10.0,
    )?;
    trajectory.write_csv(out.join("sinusoidal.csv"))?;
    let steady = sys.frequency_response(&[20.0], 23.0)?;
    println!(
        "steady state at 20 rad/s: {:.6} m, lagging the force by {:.4} rad; x(10 s) = {:.6} m",
        steady.amplitudes[0],
        steady.phases[0],
        trajectory.column("position")?[1000]
    );

    // The frequency response from 0 to 30 rad/s and its peak.
    let w: Vec<f64> = (0..=300).map(|i| i as f64 * 0.1).collect();
    let sweep = sys.frequency_response(&w, 23.0)?;
    sweep.write_csv(out.join("frequency_response.csv"))?;
    let peak = sweep.peak().expect("a non-empty sweep");
    println!(
        "peak: {:.6} m at {:.1} rad/s (wn sqrt(1 - 2 zeta^2) = {:.4} rad/s)",
        peak.amplitude,
        peak.frequency,
        sys.resonant_frequency()?
    );
    println!("   w [rad/s]   X [m]        lag [deg]");
    for p in sweep.iter().step_by(50) {
        println!(
            "   {:8.1}   {:.6e}   {:7.2}",
            p.frequency,
            p.amplitude,
            p.phase.to_degrees()
        );
    }

    // Undamped at resonance: no steady state, the response grows as X t sin(w t).
    sys.set_constant("damping", 0.0)?;
    sys.set_speed("velocity", 0.0)?;
    let growing = sys.sinusoidal_forcing_response(
        Cosine {
            amplitude: 23.0,
            frequency: 10.0,
        },
        10.0,
    )?;
    growing.write_csv(out.join("undamped_resonance.csv"))?;
    println!(
        "undamped resonance: x(10 s) = {:.6} m = (F0 / 2 m wn) t sin(wn t) = {:.6} m",
        growing.column("position")?[1000],
        23.0 / (2.0 * 10.0 * 10.0) * 10.0 * 100.0_f64.sin()
    );
    match sys.frequency_response(&[10.0], 23.0) {
        Err(e) => println!("frequency_response at 10 rad/s: {e}"),
        Ok(_) => unreachable!("an undamped resonance has no steady state"),
    }

    // A sawtooth force (the course tutorial's Fourier series), critically damped: the
    // original refuses every regime but underdamped here.
    sys.set_constant("damping", 2.0 * (10.0_f64 * 1000.0).sqrt())?;
    let n = 20;
    let an: Vec<f64> = (1..=n)
        .map(|n| {
            let n = n as f64;
            10.0 * (8.0 * (-1.0_f64).powf(n) - 8.0) / 2.0 / (std::f64::consts::PI * n).powi(2)
        })
        .collect();
    let sawtooth = sys.periodic_forcing_response(
        Fourier {
            a0: 0.0,
            a: an,
            b: vec![0.0; n],
            frequency: 2.0 * PI * 3.0,
        },
        5.0,
    )?;
    sawtooth.write_csv(out.join("sawtooth_critically_damped.csv"))?;
    println!(
        "sawtooth, {}: {} samples",
        sys.damping_regime()?,
        sawtooth.len()
    );

    // A quarter car on a sinusoidal road, y = 0.05 sin(3 t) m (Inman's Example 3.3.2).
    let mut car = resonance::systems::base_excitation();
    car.set_constant("damping", 10.0)?;
    car.set_constant("stiffness", 1000.0)?;
    car.set_coordinate("position", 0.01)?;
    car.set_speed("velocity", 3.0)?;
    let road = car.sinusoidal_base_displacing_response(
        Sine {
            amplitude: 0.05,
            frequency: 3.0,
        },
        ForcingOptions::new(4.0).displacing_column("road_height"),
    )?;
    road.write_csv(out.join("base_excitation.csv"))?;
    let t = car.displacement_transmissibility(&[3.0])?;
    println!(
        "base excitation at 3 rad/s: X / Y = {:.6}, lag {:.6} rad (r = {:.4}, formula {:.6})",
        t.amplitudes[0],
        t.phases[0],
        3.0 / car.natural_frequency()?,
        displacement_transmissibility(3.0 / car.natural_frequency()?, car.damping_ratio()?)?
            .amplitude
    );

    // An unbalanced tire: m0 = 0.05 kg at e = 0.2 m on a 20 kg wheel-and-hub, k = 8e4 N/m.
    let mut tire = resonance::systems::mass_spring_damper();
    tire.set_constant("mass", 20.0)?;
    tire.set_constant("stiffness", 8.0e4)?;
    tire.set_constant("damping", 160.0)?;
    let wn = tire.natural_frequency()?;
    let spin = tire.rotating_unbalance_response(0.05, 0.2, wn, 5.0)?;
    spin.write_csv(out.join("rotating_unbalance.csv"))?;
    println!(
        "unbalance at resonance: m X / (m0 e) = {:.3} (zeta = {})",
        rotating_unbalance_ratio(1.0, tire.damping_ratio()?)?.amplitude,
        tire.damping_ratio()?
    );
    println!("CSV files in {}", out.display());
    Ok(())
}
