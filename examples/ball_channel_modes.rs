//! The ball-channel pendulum's modes: a pendulum (θ) carrying a curved channel in which a
//! ball rolls (φ), linearized about the bottom. Its two natural frequencies and mode
//! shapes from the undamped eigenproblem `K u = ω² M u`, each mode excited alone, the
//! mode shapes drawn and the slow mode animated; then the nonlinear system from larger
//! angles, against the linear one.
//!
//! Headline: for two degrees of freedom `det(K − ω² M) = 0` is the quadratic
//! `det M ω⁴ − (M11 K22 + M22 K11 − M12 K21 − M21 K12) ω² + det K = 0`; its roots match the
//! eigenproblem's frequencies to 1e-9, and a start in a mode shape stays in it.
//!
//! Run with `cargo run --release --example ball_channel_modes`; it writes into
//! `target/examples/ball_channel_modes/`. `RESONANCE_SHORT=1` animates fewer frames.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::prelude::*;

fn main() -> Outcome {
    let out = out_dir("ball_channel_modes")?;
    let mut sys = resonance::systems::ball_channel_pendulum();
    let m = sys.canonical_matrices()?;
    println!("M = {:.6}K = {:.6}", m.mass, m.stiffness);
    let modes = sys.undamped_modes()?;
    println!("{}", modes.table());

    let (a, b) = (&m.mass, &m.stiffness);
    let quartic = a.determinant();
    let middle = -(a[(0, 0)] * b[(1, 1)] + a[(1, 1)] * b[(0, 0)]
        - a[(0, 1)] * b[(1, 0)]
        - a[(1, 0)] * b[(0, 1)]);
    let constant = b.determinant();
    let root = (middle * middle - 4.0 * quartic * constant).sqrt();
    let mut closed = [
        ((-middle - root) / (2.0 * quartic)).sqrt(),
        ((-middle + root) / (2.0 * quartic)).sqrt(),
    ];
    closed.sort_by(f64::total_cmp);
    for (j, (w, c)) in modes.frequencies().iter().zip(closed).enumerate() {
        check(
            &format!("mode {} from the characteristic quadratic [rad/s]", j + 1),
            *w,
            c,
            1e-9,
        )?;
    }

    // Started in each mode shape (scaled to 5° at most), the motion stays in it: the ratio
    // phi / theta keeps the shape's.
    for j in 0..2 {
        let Some(shape) = modes.shape(j) else {
            return Err(format!("no mode {}", j + 1).into());
        };
        let scale = 5f64.to_radians() / shape.amax();
        sys.set_coordinate("theta", scale * shape[0])?;
        sys.set_coordinate("phi", scale * shape[1])?;
        let w = modes.frequencies()[j];
        let run = sys.free_response(Sampling::until(2.0 * 2.0 * PI / w).at_rate(400.0))?;
        let (theta, phi) = (run.column("theta")?, run.column("phi")?);
        let ratio = shape[1] / shape[0];
        let worst = theta
            .iter()
            .zip(phi)
            .fold(0.0f64, |e, (t, p)| e.max((p - ratio * t).abs()));
        println!(
            "mode {}: {:.4} Hz, phi/theta = {ratio:+.4}; started in it, phi leaves the shape by {worst:.1e} rad over two periods",
            j + 1,
            w / (2.0 * PI)
        );
        check(
            &format!("mode {} stays in its shape [rad]", j + 1),
            worst,
            0.0,
            1e-9,
        )?;
        if j == 0 {
            let animation = sys
                .animate_configuration(
                    &run.between(0.0, pick(2.0 * PI / w, 0.2))?,
                    pick(20.0, 10.0),
                )?
                .size(400, 400);
            let path = out.join("slow_mode.gif");
            animation.save(&path)?;
            wrote(&path);
            let path = out.join("slow_mode.png");
            sys.configuration_drawing_at(0.0)?
                .set_size(500, 500)
                .save(&path)?;
            wrote(&path);
        }
    }
    let path = out.join("mode_shapes.png");
    ModeShapePlot::from_modes(&modes)?
        .top_down(true)
        .size(800, 450)
        .save(&path)?;
    wrote(&path);

    // The nonlinear system from 30° and -30° beside its linearization.
    let mut big = resonance::systems::ball_channel_pendulum_nonlinear();
    big.set_coordinate("theta", 30f64.to_radians())?;
    big.set_coordinate("phi", -30f64.to_radians())?;
    sys.set_coordinate("theta", 30f64.to_radians())?;
    sys.set_coordinate("phi", -30f64.to_radians())?;
    let (nonlinear, linear) = (big.free_response(5.0)?, sys.free_response(5.0)?);
    println!(
        "from 30°, -30°: theta(5 s) = {:+.4} rad nonlinear, {:+.4} rad linear",
        nonlinear.column("theta")?[500],
        linear.column("theta")?[500]
    );
    let path = out.join("nonlinear_against_linear.png");
    XyPlot::new()
        .line(nonlinear.time(), nonlinear.column("theta")?, "θ, nonlinear")
        .line(linear.time(), linear.column("theta")?, "θ, linearized")
        .line(nonlinear.time(), nonlinear.column("phi")?, "φ, nonlinear")
        .line(linear.time(), linear.column("phi")?, "φ, linearized")
        .x_label("time [s]")
        .y_label("angle [rad]")
        .title("Ball-channel pendulum from θ = 30°, φ = −30°")
        .size(900, 500)
        .save(&path)?;
    wrote(&path);
    Ok(())
}
