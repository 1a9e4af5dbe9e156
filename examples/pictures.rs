//! The pictures of the README and the guide (docs/images): a time history, a frequency response, a Bode plot of a
//! building receptance, mode shapes and configuration drawings.
//!
//! Run with `cargo run --release --example pictures` (writes into `docs/images/`, and the
//! measured-data file of the guide into `docs/data/`), or give other folders:
//! `cargo run --release --example pictures -- /tmp/pictures /tmp/data`.

use std::f64::consts::PI;

use resonance::plot::{BodePlot, ModeShapePlot};
use resonance::prelude::*;

fn main() -> Result<(), resonance::Error> {
    let out = std::path::PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/images".to_string()),
    );
    std::fs::create_dir_all(&out).map_err(|source| resonance::Error::Io {
        path: out.display().to_string(),
        source,
    })?;

    // 1. A time history: the mass-spring-damper released from 0.1 m, lightly damped.
    let mut msd = resonance::systems::mass_spring_damper();
    msd.set_constant("damping", 1.0)?;
    msd.set_coordinate("position", 0.1)?;
    let trajectory = msd.free_response(3.0)?;
    trajectory
        .time_history(&["position", "velocity"])?
        .size(900, 480)
        .save(out.join("time_history.png"))?;

    // 2. The original's frequency-response plot, amplitude on a log scale.
    msd.frequency_response_plot(1.0)?
        .log(true)
        .size(900, 560)
        .save(out.join("frequency_response.png"))?;

    // 3. A configuration drawing of the built-in mass-spring-damper at t = 0.3 s.
    msd.configuration_drawing_at(0.3)?
        .set_size(800, 520)
        .save(out.join("mass_spring_damper.png"))?;

    // 4. The four-story building: its drawing during a free response, ...
    let mut building = resonance::systems::four_story_building();
    building.free_response(10.0)?;
    building
        .configuration_drawing_at(4.0)?
        .set_size(560, 700)
        .save(out.join("building.png"))?;

    // ... its floors' motions in one panel ...
    building
        .free_response(30.0)?
        .time_history(&["x1", "x2", "x3", "x4"])?
        .overlay(true)
        .size(900, 420)
        .save(out.join("building_floors.png"))?;

    // ... its mode shapes from the undamped eigenproblem K v = w^2 M v ...
    let modes = building.undamped_modes()?;
    ModeShapePlot::from_modes(&modes)?
        .grounded(true)
        .size(1000, 520)
        .save(out.join("building_modes.png"))?;

    // ... and the Bode plot of its receptance from a force on floor 4 to floor 1, with 2 %
    // stiffness-proportional damping (C = 0.02/ω1 K) so that the peaks are finite.
    let m = building.canonical_matrices()?;
    let damping = 0.02 / modes.frequencies()[0] * &m.stiffness;
    let mut damped = building.clone();
    damped.set_canonical_matrices(args!(move || {
        (m.mass.clone(), damping.clone(), m.stiffness.clone())
    }))?;
    let w: Vec<f64> = (0..600)
        .map(|i| 0.1 * 30f64.powf(i as f64 / 599.0))
        .collect();
    BodePlot::from_receptance(&damped.receptance(&w)?, "x1", "x4")?
        .natural_frequencies(modes.frequencies().to_vec())
        .size(900, 600)
        .save(out.join("building_bode.png"))?;

    // 5. A drawing of your own: a pendulum with the trace of its bob, drawn from the
    // angle, its history and the length.
    let mut pendulum = SingleDoFLinearSystem::new();
    pendulum.add_constant("l", 1.0)?;
    pendulum.add_constant("g", 9.81)?;
    pendulum.add_coordinate_with_speed("theta", 0.4, "omega", 0.0)?;
    pendulum.set_unit("theta", "rad")?;
    pendulum.set_canonical_coefficients(args!(|l, g| (l * l, 0.1, g * l)))?;
    pendulum.set_configuration_drawing(args!(
        |theta, theta__hist, l, time; canvas| {
            let (history, t) = (theta__hist, time);
            let bob = (l * theta.sin(), -l * theta.cos());
            canvas.ground((-0.6, 0.0), (0.6, 0.0), 0.08);
            canvas
                .line((0.0, 0.0), (0.0, -1.2))
                .color(Color::GRAY)
                .width(1.0);
            canvas.line((0.0, 0.0), bob).width(3.0);
            canvas
                .wedge((0.0, 0.0), 0.3, -90.0, -90.0 + theta.to_degrees())
                .fill(Color::LIGHT_GRAY)
                .color(Color::GRAY);
            canvas
                .polyline(
                    history
                        .values()
                        .iter()
                        .map(|&a| (l * a.sin(), -l * a.cos())),
                )
                .color(Color::ORANGE);
            canvas
                .circle(bob, 0.08)
                .fill(Color::BLUE)
                .color(Color::BLUE);
            canvas.text(
                (-0.9, 0.15),
                format!("t = {:.2} s, θ = {:.3} rad", *t, *theta),
            );
            canvas
                .xlim(-1.0, 1.0)
                .ylim(-1.3, 0.3)
                .xlabel("x [m]")
                .ylabel("y [m]");
        },
    ))?;
    pendulum.free_response(Sampling::until(2.0 * PI / 3.0).at_rate(200.0))?;
    pendulum
        .configuration_drawing_at(0.8)?
        .set_size(600, 520)
        .save(out.join("pendulum.png"))?;

    // 7. "Measured" data for the guide: a pendulum's free decay, wn = 2 pi 0.8 rad/s and
    // zeta = 0.03, read by a rate sensor with a 0.01 rad offset and 0.003 rad of noise
    // (seeded), 10 s at 50 Hz; then the damped-sinusoid fit over the data.
    let data_dir = std::path::PathBuf::from(
        std::env::args()
            .nth(2)
            .unwrap_or_else(|| "docs/data".to_string()),
    );
    std::fs::create_dir_all(&data_dir).map_err(|source| resonance::Error::Io {
        path: data_dir.display().to_string(),
        source,
    })?;
    let decay = resonance::measured::DampedSinusoid {
        amplitude: 0.2,
        natural_frequency: 2.0 * PI * 0.8,
        damping_ratio: 0.03,
        phase: 0.0,
        offset: 0.01,
        start: 0.0,
    };
    let time: Vec<f64> = (0..=500).map(|i| i as f64 / 50.0).collect();
    let mut angle: Vec<f64> = time.iter().map(|&t| decay.value(t)).collect();
    resonance::measured::Noise::seeded(8).add_gaussian(&mut angle, 0.003)?;
    let mut measured = Trajectory::new(time);
    measured.push_column("angle", Some("rad"), angle)?;
    measured.write_csv(data_dir.join("pendulum_decay.csv"))?;
    let (t, x) = (measured.time(), measured.column("angle")?);
    resonance::measured::fit_damped_sinusoid(t, x)?
        .plot(t, x)
        .y_label("angle [rad]")
        .title("Pendulum decay: measured and fitted")
        .size(900, 500)
        .save(out.join("measured_fit.png"))?;
    let mut msd = resonance::systems::mass_spring_damper();
    msd.set_constant("damping", 1.0)?;
    msd.set_coordinate("position", 0.1)?;
    msd.free_response(6.0)?
        .phase_portrait("position", "velocity")?
        .title("Phase portrait of the mass-spring-damper")
        .size(700, 600)
        .save(out.join("phase_portrait.png"))?;

    println!("wrote the pictures into {}", out.display());
    Ok(())
}
