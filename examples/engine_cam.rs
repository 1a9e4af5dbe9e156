//! Topic 15, engine cam non-sinusoidal periodic forcing: a camshaft at 1500 rpm (an engine
//! at 3000 rpm) lifts a valve by `y(θ) = h (1 − cos 2θ) / 2` for the first half turn and
//! holds it shut for the second (h = 8 mm). The lift acts through the push rod's stiffness
//! on the valve train (m = 0.1 kg, k = m (2π 110 Hz)², ζ = 0.05):
//! `m x'' + c x' + k x = k y(t)`, a periodic force that is not a sinusoid.
//!
//! Headline: the lift's Fourier coefficients computed from its shape match the closed form
//! `a0 = h/2`, `a_2 = −h/4`, `b_n = −4h / (π n (n² − 4))` for odd n, every other one 0, to
//! 1e-9 m; and the simulated steady motion equals the analytic solution, the sum of each
//! harmonic through `1 / (k − m (nω)² + i c nω)`, within 2e-8 m (what is left of the
//! start's transient after 0.4 s).
//!
//! Run with `cargo run --release --example engine_cam`; it writes into
//! `target/examples/engine_cam/`. `RESONANCE_SHORT=1` samples at 100 points a cam turn
//! instead of 400.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::prelude::*;

const LIFT: f64 = 0.008; // m, h
const MASS: f64 = 0.1; // kg
const ZETA: f64 = 0.05;
const TERMS: usize = 15;

/// The cam's lift at shaft angle `theta`: a raised cosine for half a turn, then shut.
fn lift(theta: f64) -> f64 {
    let theta = theta.rem_euclid(2.0 * PI);
    if theta < PI {
        LIFT * (1.0 - (2.0 * theta).cos()) / 2.0
    } else {
        0.0
    }
}

/// The closed-form coefficients `(a_n, b_n)` of the lift, n from 1.
fn closed_coefficients(n: usize) -> (f64, f64) {
    let a = if n == 2 { -LIFT / 4.0 } else { 0.0 };
    let b = if n % 2 == 1 {
        let n = n as f64;
        -4.0 * LIFT / (PI * n * (n * n - 4.0))
    } else {
        0.0
    };
    (a, b)
}

fn main() -> Outcome {
    let out = out_dir("engine_cam")?;
    let w = 1500.0 * 2.0 * PI / 60.0;
    let wn = 2.0 * PI * 110.0;
    let k = MASS * wn * wn;
    let c = 2.0 * ZETA * (k * MASS).sqrt();

    let shape = Fourier::of_function(|t| lift(w * t), w, TERMS)?;
    let mut worst = (shape.a0 - LIFT / 2.0).abs();
    println!("a0 = {:.8} m (closed form {:.8} m)", shape.a0, LIFT / 2.0);
    for (i, (a, b)) in shape.a.iter().zip(&shape.b).enumerate() {
        let (ca, cb) = closed_coefficients(i + 1);
        worst = worst.max((a - ca).abs()).max((b - cb).abs());
        if i < 5 {
            println!(
                "a_{n} = {a:+.8} m ({ca:+.8}), b_{n} = {b:+.8} m ({cb:+.8})",
                n = i + 1
            );
        }
    }
    check(
        "largest difference of the lift's coefficients from the closed form [m]",
        worst,
        0.0,
        1e-9,
    )?;

    let mut valve = resonance::systems::mass_spring_damper();
    valve.set_constant("mass", MASS)?;
    valve.set_constant("stiffness", k)?;
    valve.set_constant("damping", c)?;
    let force = Fourier {
        a0: k * shape.a0,
        a: shape.a.iter().map(|a| k * a).collect(),
        b: shape.b.iter().map(|b| k * b).collect(),
        frequency: w,
    };
    // 0.4 s: the free transient decays as exp(-zeta wn t) to 1e-6 of itself.
    let period = 2.0 * PI / w;
    let end = 0.4 + 2.0 * period;
    let run = valve.periodic_forcing_response(
        force,
        Sampling::until(end).at_rate(pick(400.0, 100.0) / period),
    )?;
    let steady = run.between(0.4, end)?;

    // The analytic solution: each harmonic through the frequency response.
    let analytic = |t: f64| {
        let mut x = shape.a0 / 2.0;
        for (i, (a, b)) in shape.a.iter().zip(&shape.b).enumerate() {
            let nw = (i + 1) as f64 * w;
            let (re, im) = (k - MASS * nw * nw, c * nw);
            let d = re * re + im * im;
            // k (a − i b) / (re + i im), its real part against cos, imaginary against sin.
            let (hr, hi) = (k * (a * re - b * im) / d, k * (-b * re - a * im) / d);
            x += hr * (nw * t).cos() - hi * (nw * t).sin();
        }
        x
    };
    let expected: Vec<f64> = steady.time().iter().map(|&t| analytic(t)).collect();
    let off = steady
        .column("position")?
        .iter()
        .zip(&expected)
        .fold(0.0, |m: f64, (x, e)| m.max((x - e).abs()));
    check(
        "steady motion against the analytic series solution, worst [m]",
        off,
        0.0,
        2e-8,
    )?;

    let mm = |v: &[f64]| v.iter().map(|x| x * 1e3).collect::<Vec<f64>>();
    let degrees: Vec<f64> = steady
        .time()
        .iter()
        .map(|t| (t - 0.4) * w * 180.0 / PI)
        .collect();
    let cam: Vec<f64> = steady.time().iter().map(|&t| lift(w * t) * 1e3).collect();
    let path = out.join("response.png");
    XyPlot::new()
        .x_label("cam angle [deg]")
        .y_label("lift [mm]")
        .title("Engine cam at 1500 rpm: valve (fn = 110 Hz, ζ = 0.05) following the lift")
        .line(&degrees, &cam, "cam lift y")
        .line(
            &degrees,
            &mm(steady.column("position")?),
            "valve x, simulated",
        )
        .points(
            &degrees.iter().step_by(8).copied().collect::<Vec<f64>>(),
            &mm(&expected).into_iter().step_by(8).collect::<Vec<f64>>(),
            &format!("analytic, {TERMS} harmonics"),
        )
        .size(900, 450)
        .save(&path)?;
    wrote(&path);
    Ok(())
}
