//! The four-story building's modes, its receptance, a forced response at the first natural
//! frequency and an earthquake-like ground motion; then the bicycle's eigenvalues against
//! speed. The code of the guide's modes chapter (docs/guide/06-modes.md).
//!
//! Run with `cargo run --release --example building_modes`.

use resonance::linear::{Forcing, GroundMotion};
use resonance::prelude::*;
use resonance::systems::{bicycle, four_story_building};

fn main() -> Result<(), resonance::Error> {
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

    let out = std::path::Path::new("target/building_modes");
    std::fs::create_dir_all(out).map_err(|source| resonance::Error::Io {
        path: out.display().to_string(),
        source,
    })?;
    forced.write_csv(out.join("forced_at_w1.csv"))?;

    // The bicycle: all four eigenvalues of its non-symmetric state matrix against speed.
    let mut bike = bicycle();
    for v in [2.0, 4.0, 5.0, 6.5] {
        bike.set_constant("v", v)?;
        let modes = bike.damped_modes()?;
        let eigenvalues: Vec<String> = modes
            .eigenvalues()
            .iter()
            .map(|l| format!("{:.4}{:+.4}i", l.re, l.im))
            .collect();
        println!(
            "v = {v} m/s: {} ({})",
            eigenvalues.join(", "),
            modes.stability()
        );
    }
    Ok(())
}
