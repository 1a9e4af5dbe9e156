//! Topic 1, introduction to Jupyter: the code of the notebook
//! `docs/notebooks/introduction.ipynb` (a Rust notebook for the evcxr Jupyter kernel), cell
//! by cell, so that it runs and is checked with the other examples.
//!
//! Each `// cell N` comment opens the notebook's N-th code cell, `// end of cells` closes
//! the last; the lines between are the cell's source, indented by four spaces. A line the
//! notebook has but Rust cannot compile (an evcxr command such as `:dep`, or a bare value
//! at the end of a cell, which evcxr shows inline) is written here as `// evcxr: LINE`.
//! The test `tests/suite/notebook.rs` reads both and fails when they differ, so the
//! notebook cannot drift from code that compiles and runs.
//!
//! Headline: the free response's period read off its zero crossings equals
//! `2π / (ωn sqrt(1 − ζ²))` = 0.6315 s for 1 kg on 100 N/m with 2 kg/s of damping.
//!
//! Run with `cargo run --release --example introduction_to_jupyter`; it writes the cells'
//! pictures into `target/examples/introduction_to_jupyter/`. It is short either way.

mod common;

use common::{check, out_dir, wrote, Outcome};
use resonance::measured::estimate_period_interpolated;

fn main() -> Outcome {
    // cell 1
    // evcxr: :dep resonance = { path = "../..", default-features = false, features = ["plot", "evcxr"] }
    // cell 2
    let g: f64 = 9.81; // m/s², a 64-bit float
    let lengths: [f64; 4] = [0.25, 0.5, 1.0, 2.0]; // m
    for length in lengths {
        let period = 2.0 * std::f64::consts::PI * (length / g).sqrt();
        println!("a {length} m pendulum swings with a period of {period:.3} s");
    }
    // cell 3
    let times: Vec<f64> = (0..=500).map(|i| i as f64 * 0.01).collect();
    let values: Vec<f64> = {
        let decay = |t: f64| (-0.5 * t).exp() * (2.0 * std::f64::consts::PI * t).cos();
        times.iter().map(|&t| decay(t)).collect()
    };
    println!(
        "{} samples, the largest {:.3}",
        values.len(),
        values.iter().fold(0.0f64, |a, b| a.max(*b))
    );
    // cell 4
    use resonance::prelude::*;
    let curve = XyPlot::new()
        .line(&times, &values, "exp(-t/2) cos(2π t)")
        .x_label("time [s]")
        .y_label("x [m]")
        .title("A decaying cosine");
    // evcxr: curve
    // cell 5
    let mut sys = resonance::systems::mass_spring_damper();
    sys.set_constant("damping", 2.0)?; // kg/s
    sys.set_coordinate("position", 0.1)?; // m
    println!("{sys}");
    println!(
        "wn = {:.3} rad/s, zeta = {:.3}, damped period {:.4} s",
        sys.natural_frequency()?,
        sys.damping_ratio()?,
        sys.period()?
    );
    // cell 6
    let run = sys.free_response(5.0)?;
    let swing = XyPlot::new()
        .line(run.time(), run.column("position")?, "position")
        .x_label("time [s]")
        .y_label("position [m]")
        .title("Free response of the mass-spring-damper");
    // evcxr: swing
    // end of cells

    let out = out_dir("introduction_to_jupyter")?;
    for (name, picture) in [("decaying_cosine", &curve), ("free_response", &swing)] {
        let path = out.join(format!("{name}.png"));
        picture.save(&path)?;
        wrote(&path);
    }
    // The crossings are interpolated to second order in the step dt (see
    // `estimate_period_interpolated`): |x''/x'| = 2 ζ ωn = 2 1/s at the crossings.
    let wd = 10.0 * (1.0f64 - 0.1 * 0.1).sqrt();
    let dt = run.time()[1] - run.time()[0];
    check(
        "the free response's period from its crossings against 2π / (wn sqrt(1 - zeta²)) [s]",
        estimate_period_interpolated(run.time(), run.column("position")?)?,
        2.0 * PI / wd,
        2.0 * dt * dt / 8.0,
    )?;
    Ok(())
}
