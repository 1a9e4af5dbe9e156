//! Topics 3 and 10, measuring a bicycle wheel's inertia: synthetic rate-gyro records of
//! the wheel twisting on a torsion rod (a torsional pendulum) and swinging from its rim
//! on a knife edge (a compound pendulum), a damped-sinusoid fit of each, the inertia each
//! rig gives, and the wheel's centre of percussion.
//!
//! The "true" wheel: 1.55 kg, mass centre 0.296 m below the knife edge, 0.1 kg m² about
//! its axle; the rod's stiffness is 0.5 N m/rad (a calibrated rod); the gyro adds seeded
//! Gaussian noise of 0.005 rad/s.
//!
//! Headline: each rig's estimate is within 3 standard errors (propagated from the fit's
//! ωn: σ_I = 2 I σ_ω / ω) of 0.1 kg m², and the simple pendulum as long as the centre of
//! percussion, `q = I_joint / (m l)`, swings with the compound pendulum's period.
//!
//! Run with `cargo run --release --example bicycle_wheel_inertia`; it writes into
//! `target/examples/bicycle_wheel_inertia/`. `RESONANCE_SHORT=1` records 10 s instead of 20.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::measured::{fit_damped_sinusoid, DampedSinusoidFit, Noise, Spectrum};
use resonance::prelude::*;

/// The wheel the records are made from.
const MASS: f64 = 1.55; // kg
const ARM: f64 = 0.296; // m, knife edge to mass centre
const INERTIA: f64 = 0.1; // kg m², about the axle
const ROD_STIFFNESS: f64 = 0.5; // N m/rad
const GYRO_NOISE: f64 = 0.005; // rad/s

fn main() -> Outcome {
    let out = out_dir("bicycle_wheel_inertia")?;
    let record = Sampling::until(pick(20.0, 10.0)).at_rate(100.0);
    let mut noise = Noise::seeded(2017);

    // Rig 1: the wheel on a torsion rod, twisted by 0.3 rad, lightly damped by the air.
    let mut torsion = resonance::systems::torsional_pendulum();
    torsion.set_constant("rotational_inertia", INERTIA)?;
    torsion.set_constant("torsional_stiffness", ROD_STIFFNESS)?;
    torsion.set_constant("torsional_damping", 0.002)?;
    torsion.set_coordinate("torsion_angle", 0.3)?;
    let twist = torsion.free_response(record)?;
    let fit = gyro_fit(&twist, "torsion_angle_vel", &mut noise, &out, "torsional")?;
    let wn = fit.parameters.natural_frequency;
    let torsional = ROD_STIFFNESS / (wn * wn); // K / wn²
    let sigma = 2.0 * torsional * fit.standard_errors.natural_frequency / wn;
    println!(
        "torsional pendulum: wn = {wn:.5} ± {:.5} rad/s, zeta = {:.4}: I = K / wn² = {torsional:.5} ± {sigma:.5} kg m²",
        fit.standard_errors.natural_frequency, fit.parameters.damping_ratio
    );
    check("torsional rig's I [kg m²]", torsional, INERTIA, 3.0 * sigma)?;

    // Rig 2: hung from its rim, swung by 0.1 rad: I_joint = m g l / wn², then the parallel
    // axis theorem moves it to the axle.
    let joint_inertia = INERTIA + MASS * ARM * ARM;
    let mut pendulum = resonance::systems::compound_pendulum();
    pendulum.set_constant("pendulum_mass", MASS)?;
    pendulum.set_constant("joint_to_mass_center", ARM)?;
    pendulum.set_constant("inertia_about_joint", joint_inertia)?;
    pendulum.set_coordinate("angle", 0.1)?;
    let swing = pendulum.free_response(record)?;
    let fit = gyro_fit(&swing, "angle_vel", &mut noise, &out, "compound")?;
    let wn = fit.parameters.natural_frequency;
    let about_joint = MASS * 9.81 * ARM / (wn * wn);
    let compound = about_joint - MASS * ARM * ARM;
    let sigma = 2.0 * about_joint * fit.standard_errors.natural_frequency / wn;
    println!(
        "compound pendulum: wn = {wn:.5} ± {:.5} rad/s: I_joint = m g l / wn² = {about_joint:.5} kg m², I = I_joint - m l² = {compound:.5} ± {sigma:.5} kg m²",
        fit.standard_errors.natural_frequency
    );
    check("compound rig's I [kg m²]", compound, INERTIA, 3.0 * sigma)?;
    println!(
        "the compound rig's relative error in I is {:.1} times its error in I_joint: m l² = {:.4} kg m² is most of I_joint",
        about_joint / INERTIA,
        MASS * ARM * ARM
    );

    // The centre of percussion: a blow there leaves the knife edge without reaction; it is
    // also the length of the simple pendulum with the same period.
    let q = joint_inertia / (MASS * ARM);
    let mut simple = resonance::systems::simple_pendulum();
    simple.set_constant("pendulum_length", q)?;
    println!(
        "centre of percussion {q:.4} m below the knife edge ({:.4} m below the axle); simple pendulum of that length: T = {:.6} s, compound: {:.6} s",
        q - ARM,
        simple.period()?,
        pendulum.period()?
    );
    check(
        "period of the simple pendulum of length q [s]",
        simple.period()?,
        pendulum.period()?,
        1e-12,
    )?;
    Ok(())
}

/// The gyro's record of `column` with noise, its spectrum's peak, the fit and its picture.
fn gyro_fit(
    run: &Trajectory,
    column: &str,
    noise: &mut Noise,
    out: &std::path::Path,
    rig: &str,
) -> Result<DampedSinusoidFit, resonance::Error> {
    let mut rate = run.column(column)?.to_vec();
    noise.add_gaussian(&mut rate, GYRO_NOISE)?;
    let t = run.time();
    if let Some((f, amplitude)) = Spectrum::of(t, &rate)?.peak_hz() {
        println!("{rig} rig: spectrum peak at {f:.3} Hz ({amplitude:.4} rad/s)");
    }
    let fit = fit_damped_sinusoid(t, &rate)?;
    let path = out.join(format!("{rig}_fit.png"));
    fit.plot(t, &rate)
        .y_label("angular rate [rad/s]")
        .title(format!(
            "{rig} pendulum: gyro record and damped-sinusoid fit"
        ))
        .size(900, 450)
        .save(&path)?;
    wrote(&path);
    Ok(fit)
}
