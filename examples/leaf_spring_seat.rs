//! Topic 7, vertical vibration of a bus driver's seat with a leaf spring: the seat and
//! driver (m = 80 kg) sit on a leaf spring that stiffens as it bends, force
//! `k1 z + k3 z³` for a deflection z (k1 = 30 kN/m, k3 = 1.2 MN/m³), with a damper c
//! (ζ = 0.05 of the linear part), on a floor that moves by `y = Y sin ωt`. From Lagrange's
//! method with `V = k1 z²/2 + k3 z⁴/4`, `R = c z'²/2`, z = x − y.
//!
//! Headline: the free swing from A = 5 cm (μ = k3 A² / k1 = 0.1) has the exact angular
//! frequency of the undamped Duffing oscillator, `ω = π ωn sqrt(1 + μ) / (2 K(m))` with
//! `m = μ / (2 (1 + μ))` and K the complete elliptic integral of the first kind, within
//! 1e-6 relative (Lindstedt's first-order `ωn (1 + 3μ/8)` is 8e-4 high); the forced steady motion
//! is not a sinusoid, and the example prints how much of it the best-fitting one misses.
//!
//! Run with `cargo run --release --example leaf_spring_seat`; it writes into
//! `target/examples/leaf_spring_seat/`. `RESONANCE_SHORT=1` simulates 12 s of shaking
//! instead of 20.

mod common;

use common::{check, max_abs, out_dir, pick, wrote, Outcome};
use resonance::measured::estimate_period_interpolated;
use resonance::prelude::*;

const MASS: f64 = 80.0; // kg
const K1: f64 = 30e3; // N/m
const K3: f64 = 1.2e6; // N/m³
const ZETA: f64 = 0.05;

/// The complete elliptic integral of the first kind K(m), m = k², by the
/// arithmetic-geometric mean: `K = π / (2 AGM(1, sqrt(1 − m)))`.
fn elliptic_k(m: f64) -> f64 {
    let (mut a, mut b) = (1.0_f64, (1.0 - m).sqrt());
    while (a - b).abs() > 1e-15 * a {
        (a, b) = ((a + b) / 2.0, (a * b).sqrt());
    }
    PI / (2.0 * a)
}

fn main() -> Outcome {
    let out = out_dir("leaf_spring_seat")?;
    let mut s = Scope::new();
    s.constants(["m", "k1", "k3", "c", "Y", "w"])?;
    s.coordinate_with_speed("x", "v")?;
    let mut lagrange = Lagrange::new(&s)?;
    lagrange
        .kinetic_energy("m*v^2/2")?
        .potential_energy("k1*(x - Y*sin(w*time))^2/2 + k3*(x - Y*sin(w*time))^4/4")?
        .dissipation("c*(v - Y*w*cos(w*time))^2/2")?;
    let eom = lagrange.equations_of_motion()?;
    println!("{}\n", eom.to_unicode());

    let wn = (K1 / MASS).sqrt();
    let c = 2.0 * ZETA * (K1 * MASS).sqrt();
    let mut seat = LagrangianSystem::new(
        eom,
        &[
            ("m", MASS),
            ("k1", K1),
            ("k3", K3),
            ("c", 0.0),
            ("Y", 0.0),
            ("w", wn),
        ],
    )?;

    // The free, undamped swing from 5 cm.
    let a = 0.05;
    let mu = K3 * a * a / K1;
    seat.set_coordinate("x", a)?;
    let free = seat.free_response(Sampling::until(3.0).at_rate(1000.0))?;
    let w_free = 2.0 * PI / estimate_period_interpolated(free.time(), free.column("x")?)?;
    let exact = PI * wn * (1.0 + mu).sqrt() / (2.0 * elliptic_k(mu / (2.0 * (1.0 + mu))));
    println!(
        "free swing from {:.0} cm: {w_free:.6} rad/s; linear {wn:.6}, Lindstedt {:.6}, exact {exact:.6}",
        a * 100.0,
        wn * (1.0 + 3.0 * mu / 8.0)
    );
    check(
        "free frequency from 5 cm against the exact Duffing frequency [rad/s]",
        w_free,
        exact,
        1e-6 * exact,
    )?;

    // Shaken at the linear natural frequency by 1 cm of floor motion.
    seat.set_constant("c", c)?;
    seat.set_constant("Y", 0.01)?;
    seat.set_coordinate("x", 0.0)?;
    let end = pick(20.0, 12.0);
    let period = 2.0 * PI / wn;
    let run = seat.free_response(Sampling::until(end).at_rate(200.0 / period))?;
    let steady = run.between(end - 2.0 * period, end)?;
    let x = steady.column("x")?;
    // The best sinusoid at the driving frequency (least squares over whole periods)
    // is the first harmonic of the Fourier series of the last period's samples.
    let samples = &x[x.len() - 200..];
    let first = Fourier::of_samples(samples, wn, 5)?;
    let t0 = steady.time()[x.len() - 200];
    let fit: Vec<f64> = steady
        .time()
        .iter()
        .map(|&t| {
            let phase = wn * (t - t0);
            first.a0 / 2.0 + first.a[0] * phase.cos() + first.b[0] * phase.sin()
        })
        .collect();
    let misfit: Vec<f64> = x.iter().zip(&fit).map(|(x, f)| x - f).collect();
    println!(
        "shaken by 1 cm at {:.3} Hz: the seat moves ±{:.1} mm; the best sinusoid misses by up to {:.1} mm ({:.1} %)",
        wn / (2.0 * PI),
        max_abs(x) * 1e3,
        max_abs(&misfit) * 1e3,
        100.0 * max_abs(&misfit) / max_abs(x)
    );
    println!(
        "linear seat: ±{:.1} mm at resonance; the stiffening spring detunes it",
        0.01 * (1.0 + 1.0 / (4.0 * ZETA * ZETA)).sqrt() * 1e3
    );

    let mm = |v: &[f64]| v.iter().map(|x| x * 1e3).collect::<Vec<f64>>();
    let time: Vec<f64> = steady.time().iter().map(|t| t - steady.time()[0]).collect();
    let path = out.join("steady.png");
    XyPlot::new()
        .x_label("time in the last two periods [s]")
        .y_label("seat position x [mm]")
        .title("Leaf-spring seat shaken by 1 cm at 3.08 Hz: steady motion and its best sinusoid")
        .line(&time, &mm(x), "simulated seat")
        .line(&time, &mm(&fit), "best sinusoid")
        .line(
            &time,
            &misfit.iter().map(|d| 20.0 * d * 1e3).collect::<Vec<f64>>(),
            "difference × 20 (harmonics 3, 5, ...)",
        )
        .size(900, 450)
        .save(&path)?;
    wrote(&path);
    Ok(())
}
