//! The four-story building's modes, its receptance, a forced response at the first natural
//! frequency and the ground shaking at the second: the code of the guide's modes chapter
//! (docs/guide/06-modes.md), whose bicycle part is in `examples/bicycle.rs`; then topics 9
//! and 16: the mode shapes drawn, and the building under an earthquake-like ground motion
//! (a seeded sum of 40 sinusoids from 0.1 to 2 Hz under a rise-and-decay envelope).
//!
//! Headline: the floors are equal (4000 kg, 5000 N/m each), so the natural frequencies
//! are those of a uniform chain fixed at the ground and free at the roof,
//! `ω_j = 2 sqrt(k/m) sin((2j − 1) π / (2 (2n + 1)))`, n = 4: 0.38829, 1.11803, 1.71293,
//! 2.10122 rad/s, to 1e-10.
//!
//! Run with `cargo run --release --example building_modes`; it writes into
//! `target/examples/building_modes/`. `RESONANCE_SHORT=1` shakes 30 s instead of 60.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::linear::{Forcing, GroundMotion};
use resonance::prelude::*;
use resonance::systems::four_story_building;

fn main() -> Outcome {
    let mut building = four_story_building();

    // Undamped modes: K u = w² M u, mass-normalized shapes.
    let modes = building.undamped_modes()?;
    for (j, (w, shape)) in modes.iter().enumerate() {
        println!(
            "mode {}: w = {w:.4} rad/s ({:.4} Hz), shape = [{:+.4}, {:+.4}, {:+.4}, {:+.4}]",
            j + 1,
            w / (2.0 * PI),
            shape[0],
            shape[1],
            shape[2],
            shape[3]
        );
    }

    // Receptance of the top floor to a force on the top floor, 1000 frequencies.
    let w: Vec<f64> = (0..1000).map(|i| 0.0015 + 0.003 * i as f64).collect();
    let h = building.receptance(&w)?;
    let top = h.amplitude("x4", "x4")?;
    let peak = (0..w.len())
        .max_by(|&a, &b| top[a].total_cmp(&top[b]))
        .unwrap_or(0);
    println!("largest |H44| on the grid at w = {:.4} rad/s", w[peak]);

    // Push the top floor at the first natural frequency, from rest: resonance grows.
    for i in 1..=4 {
        building.set_coordinate(&format!("x{i}"), 0.0)?;
    }
    let w1 = modes.frequencies()[0];
    building.add_forcing(
        "x4",
        Forcing::from(Sine {
            amplitude: 100.0,
            frequency: w1,
        }),
    )?;
    let forced = building.forced_response(100.0)?;
    let x4 = forced.column("x4")?;
    println!(
        "top floor at 100 s, pushed at w1: {:.4} m",
        x4[x4.len() - 1]
    );

    // The ground shakes instead (absolute floor coordinates, y = 1 cm sin(w2 t)).
    building.clear_forcing();
    let quake = GroundMotion::new(Forcing::from(Sine {
        amplitude: 0.01,
        frequency: modes.frequencies()[1],
    }));
    let shaken = building.ground_excitation_response(quake, 60.0)?;
    let drift = shaken
        .column("x4")?
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    println!("largest top-floor displacement in the quake: {drift:.4} m");

    let out = out_dir("building_modes")?;
    forced.write_csv(out.join("forced_at_w1.csv"))?;

    // The uniform chain's closed form.
    let (m, k) = (building.constant("m1")?, building.constant("k1")?);
    for (j, w) in modes.frequencies().iter().enumerate() {
        let closed = 2.0 * (k / m).sqrt() * ((2 * j + 1) as f64 * PI / 18.0).sin();
        check(
            &format!("mode {} of the uniform chain [rad/s]", j + 1),
            *w,
            closed,
            1e-10,
        )?;
    }
    let path = out.join("mode_shapes.png");
    ModeShapePlot::from_modes(&modes)?
        .grounded(true)
        .size(1000, 520)
        .save(&path)?;
    wrote(&path);

    // An earthquake-like record: 40 sinusoids of random phase from 0.1 to 2 Hz, amplitudes
    // falling as 1/f, under t² e^(-t/5) (peak at 10 s), scaled to a 5 cm peak.
    let mut noise = resonance::measured::Noise::seeded(1994);
    let phases = noise.gaussian(40, PI)?;
    let waves: Vec<(f64, f64, f64)> = phases
        .iter()
        .enumerate()
        .map(|(i, &p)| {
            let f = 0.1 + 1.9 * i as f64 / 39.0;
            (2.0 * PI * f, 1.0 / f, p)
        })
        .collect();
    let shape = move |t: f64| {
        let envelope = (t / 10.0).powi(2) * (2.0 - t / 5.0).exp();
        envelope
            * waves
                .iter()
                .map(|(w, a, p)| a * (w * t + p).sin())
                .sum::<f64>()
    };
    let span = pick(60.0, 30.0);
    let grid: Vec<f64> = (0..=(span * 20.0) as usize)
        .map(|i| i as f64 / 20.0)
        .collect();
    let peak = grid.iter().fold(0.0f64, |a, &t| a.max(shape(t).abs()));
    let scale = 0.05 / peak;
    let ground =
        Forcing::function(by_name(["time"], move |[t]| scale * shape(t))).with_shortest_period(0.5);
    let mut quiet = four_story_building().at_rest();
    let quake = quiet.ground_excitation_response_on(
        &GroundMotion::new(ground),
        Sampling::until(span).at_rate(20.0),
    )?;
    let roof = quake.column("x4")?;
    let y = quake.column("displacing_function")?;
    let drift = roof
        .iter()
        .zip(y)
        .fold(0.0f64, |a, (x, g)| a.max((x - g).abs()));
    println!(
        "earthquake-like ground motion, 5 cm peak: roof moves up to {:.4} m, {drift:.4} m relative to the ground",
        quake.max_abs("x4")?
    );
    let path = out.join("earthquake.png");
    quake
        .time_history(&["x1", "x4", "displacing_function"])?
        .overlay(true)
        .label("x1", "first floor")
        .label("x4", "roof")
        .label("displacing_function", "ground")
        .title("Four-story building under an earthquake-like ground motion")
        .size(900, 450)
        .save(&path)?;
    wrote(&path);
    Ok(())
}
