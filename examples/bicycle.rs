//! Topics 8, 17 and 21, the bicycle's lateral vibration: the Meijaard et al. (2007)
//! benchmark bicycle's four eigenvalues against speed, its self-stable speed range between
//! the weave and capsize speeds (found by bisection on the sign of the eigenvalues' real
//! parts), free responses at an unstable and a stable speed, and the phasors of the weave
//! mode's roll and steer.
//!
//! Headline: the weave speed 4.29238 m/s and the capsize speed 6.02426 m/s of Meijaard,
//! Papadopoulos, Ruina and Schwab (2007), Proc. R. Soc. A 463, table 2 (4.292382536 and
//! 6.024262015 m/s), to 1e-6 m/s.
//!
//! Run with `cargo run --release --example bicycle`; it writes into
//! `target/examples/bicycle/`. `RESONANCE_SHORT=1` animates fewer phasor frames.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::plot::{Phasor, PhasorAnimation};
use resonance::prelude::*;
use resonance::systems::bicycle;

fn main() -> Outcome {
    let out = out_dir("bicycle")?;
    let mut bike = bicycle();

    // The eigenvalues against speed, 0 to 10 m/s.
    let speeds: Vec<f64> = (0..=200).map(|i| 0.05 * i as f64).collect();
    let (mut v_re, mut re, mut v_im, mut im) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for &v in &speeds {
        bike.set_constant("v", v)?;
        for l in bike.damped_modes()?.eigenvalues() {
            v_re.push(v);
            re.push(l.re);
            if l.im > 0.0 {
                v_im.push(v);
                im.push(l.im);
            }
        }
    }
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

    // Stable means every real part below zero; bisect on its change.
    let mut stable = |v: f64| -> Result<bool, resonance::Error> {
        bike.set_constant("v", v)?;
        Ok(bike.damped_modes()?.stability_within(0.0) == Stability::Stable)
    };
    let weave = bisect(&mut stable, 3.0, 5.0)?;
    let capsize = bisect(&mut stable, 5.0, 8.0)?;
    println!(
        "self-stable from the weave speed {weave:.6} m/s to the capsize speed {capsize:.6} m/s"
    );
    check(
        "weave speed, Meijaard et al. 2007 [m/s]",
        weave,
        4.292382536,
        1e-6,
    )?;
    check(
        "capsize speed, Meijaard et al. 2007 [m/s]",
        capsize,
        6.024262015,
        1e-6,
    )?;

    let path = out.join("eigenvalues.png");
    XyPlot::new()
        .points(&v_re, &re, "Re λ")
        .points(&v_im, &im, "Im λ (weave)")
        .line(
            &[weave, weave],
            &[-10.0, 10.0],
            &format!("weave {weave:.3} m/s"),
        )
        .line(
            &[capsize, capsize],
            &[-10.0, 10.0],
            &format!("capsize {capsize:.3} m/s"),
        )
        .x_label("speed v [m/s]")
        .y_label("eigenvalue [1/s]")
        .title("Benchmark bicycle: eigenvalues against speed")
        .size(900, 550)
        .save(&path)?;
    wrote(&path);

    // Pushed to a 0.5 rad/s roll rate at 4 m/s (the weave grows) and at 5 m/s (it decays).
    for v in [4.0, 5.0] {
        bike.set_constant("v", v)?;
        let run = bike.free_response(5.0)?;
        println!(
            "v = {v} m/s: roll after 5 s {:+.4} rad, steer {:+.4} rad",
            run.column("phi")?[500],
            run.column("delta")?[500]
        );
        let path = out.join(format!("free_response_{v}_m_s.png"));
        run.time_history(&["phi", "delta"])?
            .title(format!("Bicycle at {v} m/s pushed to 0.5 rad/s roll rate"))
            .save(&path)?;
        wrote(&path);
    }

    // The weave mode at 5 m/s: roll and steer as rotating, decaying phasors.
    bike.set_constant("v", 5.0)?;
    let modes = bike.damped_modes()?;
    let Some(weave_mode) = modes.modes().iter().find(|m| m.eigenvalue.im > 0.0) else {
        return Err("no oscillating mode at 5 m/s".into());
    };
    let shape = weave_mode.shape();
    println!(
        "weave at 5 m/s: {:.4} Hz, damping ratio {:.4}; steer is {:+.1}° in phase from roll, with {:.3} times its amplitude",
        weave_mode.damped_frequency_hz(),
        weave_mode.damping_ratio().unwrap_or(f64::NAN),
        (shape[1] / shape[0]).arg().to_degrees(),
        (shape[1] / shape[0]).norm()
    );
    let period = 2.0 * PI / weave_mode.damped_frequency();
    let frames = pick(120, 12);
    let t: Vec<f64> = (0..=frames)
        .map(|k| k as f64 * 2.0 * period / frames as f64)
        .collect();
    let phasors = [
        Phasor::from_eig(shape[0], weave_mode.eigenvalue),
        Phasor::from_eig(shape[1], weave_mode.eigenvalue),
    ];
    let path = out.join("weave_phasors.gif");
    PhasorAnimation::new(&t, &phasors)?
        .re_range(-1.1, 1.1)
        .im_range(-1.1, 1.1)
        .time_stretch(1.0)
        .size(420, 420)
        .save(&path)?;
    wrote(&path);
    Ok(())
}

/// The speed in (low, high) where `stable` changes, to 1e-9 m/s.
fn bisect(
    stable: &mut impl FnMut(f64) -> Result<bool, resonance::Error>,
    mut low: f64,
    mut high: f64,
) -> Result<f64, Box<dyn std::error::Error>> {
    let at_low = stable(low)?;
    if at_low == stable(high)? {
        return Err(format!("stability does not change between {low} and {high} m/s").into());
    }
    while high - low > 1e-9 {
        let mid = 0.5 * (low + high);
        if stable(mid)? == at_low {
            low = mid;
        } else {
            high = mid;
        }
    }
    Ok(0.5 * (low + high))
}
