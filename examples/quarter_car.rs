//! Topic 12, the car on the bumpy road: the quarter car (1007 kg on 40 kN/m and
//! 2000 kg/s) driving at 7.5 m/s over a road of 5 cm bumps every 10 m shaped as the
//! course's "sawtooth", which is a triangle wave. The road's Fourier series, the car's
//! periodic response to it, and an animation of the drive.
//!
//! Headline: the Fourier coefficients computed from the road's shape match the course's
//! closed form `a_n = A (8 (−1)ⁿ − 8) / (2 π² n²)`, `b_n = 0` to 1e-9, and the car's steady
//! motion repeats with the road's period, `λ / v` = 1.3333 s.
//!
//! Run with `cargo run --release --example quarter_car`; it writes into
//! `target/examples/quarter_car/`. `RESONANCE_SHORT=1` animates fewer frames.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::measured::estimate_period_interpolated;
use resonance::prelude::*;

const BUMP: f64 = 0.05; // m, the road's amplitude
const WAVELENGTH: f64 = 10.0; // m
const TERMS: usize = 20;

fn main() -> Outcome {
    let out = out_dir("quarter_car")?;
    let mut car = resonance::systems::quarter_car();
    let speed = car.constant("travel_speed")?;
    let w = 2.0 * PI * speed / WAVELENGTH;
    println!(
        "quarter car: fn = {:.4} Hz, zeta = {:.4}; the road repeats every {:.4} s ({:.4} Hz)",
        car.natural_frequency_hz()?,
        car.damping_ratio()?,
        WAVELENGTH / speed,
        speed / WAVELENGTH
    );

    // The road: -A at the start of each wavelength, +A halfway, straight between.
    let road = |t: f64| {
        let s = (t * w / (2.0 * PI)).rem_euclid(1.0);
        BUMP * (1.0 - 4.0 * (s - 0.5).abs())
    };
    let series = Fourier::of_function(road, w, TERMS)?;
    let mut worst: f64 = 0.0;
    for (i, (a, b)) in series.a.iter().zip(&series.b).enumerate() {
        let n = (i + 1) as f64;
        let course = BUMP * (8.0 * (-1f64).powf(n) - 8.0) / 2.0 / (PI * PI) / (n * n);
        worst = worst.max((a - course).abs()).max(b.abs());
        if i < 5 {
            println!(
                "a_{} = {a:+.8} m (course: {course:+.8} m), b_{} = {b:+.1e} m",
                i + 1,
                i + 1
            );
        }
    }
    check(
        "largest difference of the road's coefficients from the course's [m]",
        worst,
        0.0,
        1e-9,
    )?;
    let tail: f64 = (TERMS + 1..100_000)
        .step_by(2)
        .map(|n| 8.0 * BUMP / (PI * PI * (n * n) as f64))
        .sum();
    println!(
        "{TERMS} terms leave out at most {:.2} mm of the road's height (the tips)",
        tail * 1e3
    );

    // The car's response: 12 road periods, then its period from the last 8.
    let drive = car.periodic_base_displacing_response(
        series,
        Sampling::until(pick(16.0, 8.0)).at_rate(200.0),
    )?;
    let steady = drive.between(4.0, drive.time()[drive.len() - 1])?;
    let period =
        estimate_period_interpolated(steady.time(), steady.column("car_vertical_position")?)?;
    println!(
        "steady state: the body moves {:.4} m peak to peak over a road of {:.4} m",
        steady
            .column("car_vertical_position")?
            .iter()
            .fold(f64::NEG_INFINITY, |a, &b| a.max(b))
            - steady
                .column("car_vertical_position")?
                .iter()
                .fold(f64::INFINITY, |a, &b| a.min(b)),
        2.0 * BUMP
    );
    check(
        "period of the steady motion, lambda / v [s]",
        period,
        WAVELENGTH / speed,
        1e-3,
    )?;
    let path = out.join("response.png");
    drive
        .time_history(&["car_vertical_position", "road_height"])?
        .overlay(true)
        .label("car_vertical_position", "car body")
        .label("road_height", "road (20 terms)")
        .title("Quarter car at 7.5 m/s over 5 cm triangle-wave bumps every 10 m")
        .size(900, 450)
        .save(&path)?;
    wrote(&path);

    let clip = drive.between(4.0, 4.0 + pick(2.0 * WAVELENGTH / speed, 0.4))?;
    let animation = car
        .animate_configuration(&clip, pick(15.0, 10.0))?
        .size(480, 320);
    let path = out.join("quarter_car.gif");
    animation.save(&path)?;
    wrote(&path);
    Ok(())
}
