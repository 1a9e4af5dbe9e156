//! The course's chapter 2 tutorial, all of it: a custom single degree of freedom system
//! described by its mass, natural frequency and damping ratio; its coefficients, period
//! and free responses in the four damping regimes (written to CSV and plotted); a kinetic
//! energy measurement; a configuration drawing and its animation; the response to
//! sinusoidal forcing, the frequency response, and the response to the chapter's periodic
//! "sawtooth" forcing.
//!
//! Headline: with fn = 1 Hz and ζ = 0.1 the period is the damped one,
//! `1 / (fn sqrt(1 − ζ²))` = 1.005037815259212 s (the tutorial prints the same); the
//! steady amplitude under 10 N at 3 Hz is `(F0 / k) / sqrt((1 − r²)² + (2 ζ r)²)`.
//!
//! Run with `cargo run --release --example quickstart`; it writes into
//! `target/examples/quickstart/`. `RESONANCE_SHORT=1` keeps the animation to a few frames.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::prelude::*;

fn main() -> Outcome {
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("m", 1.0)?;
    sys.set_unit("m", "kg")?;
    sys.add_constant("fn", 1.0)?;
    sys.set_unit("fn", "Hz")?;
    sys.add_constant("zeta", 0.1)?;
    sys.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
    sys.set_unit("x", "m")?;

    // The coefficients of m v' + c v + k x = 0 from the constants, by name.
    sys.set_canonical_coefficients(args!(|m, r#fn, zeta| {
        let wn = 2.0 * PI * r#fn;
        (m, zeta * 2.0 * wn * m, m * wn * wn)
    }))?;
    sys.add_measurement("KE", args!(|m, v| m * v * v / 2.0))?;
    sys.set_unit("KE", "J")?;

    println!("{sys}");
    println!(
        "canonical coefficients (m, c, k) = {:?}",
        sys.canonical_coefficients()?.as_tuple()
    );
    println!("period = {} s", sys.period()?);

    let out = out_dir("quickstart")?;
    let mut regimes = XyPlot::new()
        .x_label("time [s]")
        .y_label("x [m]")
        .title("Free response from x = 1 m in the four damping regimes");
    for (label, zeta) in [
        ("undamped", 0.0),
        ("underdamped", 0.5),
        ("critically_damped", 1.0),
        ("overdamped", 2.0),
    ] {
        sys.set_constant("zeta", zeta)?;
        let trajectory = sys.free_response(5.0)?;
        let path = out.join(format!("free_response_{label}.csv"));
        trajectory.write_csv(&path)?;
        let x = trajectory.column("x")?;
        println!(
            "zeta = {zeta}: {} ({} samples, x(5 s) = {:.4e} m) -> {}",
            sys.damping_regime()?,
            trajectory.len(),
            x[x.len() - 1],
            path.display()
        );
        regimes = regimes.line(trajectory.time(), x, &format!("ζ = {zeta}"));
    }
    let path = out.join("damping_regimes.png");
    regimes.size(900, 500).save(&path)?;
    wrote(&path);

    // 2.2: a new initial state, then back to stretching the spring by 1 m.
    sys.set_constant("zeta", 0.1)?;
    check(
        "period 1 / (fn sqrt(1 - zeta^2)) [s]",
        sys.period()?,
        1.0 / (1.0 - 0.1f64 * 0.1).sqrt(),
        1e-12,
    )?;
    sys.set_coordinate("x", -5.0)?;
    sys.set_speed("v", 8.0)?;
    let moved = sys.free_response(5.0)?;
    let path = out.join("free_response_x-5_v8.png");
    moved.time_history(&["x", "v", "x_acc"])?.save(&path)?;
    wrote(&path);
    sys.set_coordinate("x", 1.0)?;
    sys.set_speed("v", 0.0)?;

    // 2.3: the kinetic energy measurement is a column like the others.
    sys.set_constant("zeta", 0.5)?;
    let with_energy = sys.free_response(5.0)?;
    println!(
        "zeta = 0.5: largest kinetic energy {:.4} J at t = {:.2} s",
        with_energy.max_abs("KE")?,
        with_energy.time_of_max_abs("KE")?
    );
    let path = out.join("kinetic_energy.png");
    with_energy.time_history(&["KE"])?.save(&path)?;
    wrote(&path);

    // 2.4: a configuration drawing: a spring from the wall to a block of side l.
    sys.add_constant("l", 0.2)?;
    sys.set_unit("l", "m")?;
    sys.set_configuration_drawing(drawing_by_name(["x", "l", "time"], |[x, l, t], canvas| {
        canvas
            .line((0.0, -l / 2.0), (0.0, 3.0 * l / 2.0))
            .width(4.0);
        canvas.spring((0.0, l / 2.0), (*x, l / 2.0), l / 4.0, 6);
        canvas
            .rectangle((x + l / 2.0, l / 2.0), *l, *l, 0.0)
            .fill(Color::ORANGE)
            .color(Color::ORANGE);
        canvas.text((-1.1, 1.3 * l), format!("t = {:.2} s", *t));
        canvas
            .xlim(-1.2, 1.6)
            .ylim(-l, 2.0 * l)
            .equal_aspect(true)
            .xlabel("x [m]")
            .ylabel("y [m]");
    }))?;

    // 2.5: animate the lightly damped free response.
    sys.set_constant("zeta", 0.1)?;
    let release = sys.free_response(pick(5.0, 1.0))?;
    let path = out.join("configuration.png");
    sys.configuration_drawing_at(0.0)?
        .set_size(700, 300)
        .save(&path)?;
    wrote(&path);
    let animation = sys
        .animate_configuration(&release, pick(20.0, 5.0))?
        .size(560, 240);
    let path = out.join("free_response.gif");
    animation.save(&path)?;
    println!("animation: {} frames", animation.len());
    wrote(&path);

    // 2.6: 10 N at 3 Hz from rest; the steady amplitude against the closed form.
    sys.set_coordinate("x", 0.0)?;
    let (f0, omega) = (10.0, 2.0 * PI * 3.0);
    let forced = sys.sinusoidal_forcing_response(
        Cosine {
            amplitude: f0,
            frequency: omega,
        },
        5.0,
    )?;
    let (m, c, k) = sys.canonical_coefficients()?.as_tuple();
    let (wn, zeta) = ((k / m).sqrt(), c / (2.0 * (k * m).sqrt()));
    let r = omega / wn;
    let closed_form = f0 / k / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
    // The transient decays as e^(-zeta wn t): 8 % left at 4 s, 1e-8 at 29 s. The last
    // second of a 30 s run at 2 kHz shows the steady amplitude (sampling error 1e-5).
    let long = sys.sinusoidal_forcing_response(
        Cosine {
            amplitude: f0,
            frequency: omega,
        },
        Sampling::until(30.0).at_rate(2000.0),
    )?;
    let x = long.column("x")?;
    let steady = common::max_abs(&x[x.len() - 2000..]);
    println!(
        "10 N at 3 Hz: steady amplitude {steady:.6} m (r = {r:.1}: above resonance, {:.3} of the static F0/k)",
        steady * k / f0
    );
    check(
        "steady amplitude (F0/k)/sqrt((1-r^2)^2+(2 zeta r)^2) [m]",
        steady,
        closed_form,
        1e-4 * closed_form,
    )?;
    let path = out.join("sinusoidal_forcing.png");
    forced
        .time_history(&["x", "forcing_function"])?
        .save(&path)?;
    wrote(&path);

    // 2.7: the frequency response to 10 N.
    let path = out.join("frequency_response.png");
    sys.frequency_response_plot(f0)?.save(&path)?;
    wrote(&path);

    // 2.8: the chapter's "sawtooth" (a triangle wave), 20 terms, at 3 Hz.
    let a: Vec<f64> = (1..=20)
        .map(|n| {
            let n = n as f64;
            f0 * (8.0 * (-1f64).powf(n) - 8.0) / 2.0 / (PI * PI) / (n * n)
        })
        .collect();
    let periodic = sys.periodic_forcing_response(
        Fourier {
            a0: 0.0,
            b: vec![0.0; a.len()],
            a,
            frequency: omega,
        },
        5.0,
    )?;
    println!(
        "periodic forcing: largest |x| {:.5} m, force from {:.3} to {:.3} N",
        periodic.max_abs("x")?,
        periodic
            .column("forcing_function")?
            .iter()
            .fold(f64::INFINITY, |a, &b| a.min(b)),
        periodic
            .column("forcing_function")?
            .iter()
            .fold(f64::NEG_INFINITY, |a, &b| a.max(b)),
    );
    let path = out.join("periodic_forcing.png");
    periodic
        .time_history(&["x", "forcing_function"])?
        .save(&path)?;
    wrote(&path);
    Ok(())
}
