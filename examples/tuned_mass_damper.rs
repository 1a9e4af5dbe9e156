//! Topic 20, a tuned mass damper to earthquake-proof the four-story building: an absorber
//! on the roof (5 % of the first mode's modal mass, roof-normalized), tuned and damped by
//! Den Hartog's rules `ω_a / ω_1 = 1 / (1 + μ)`, `ζ_a = sqrt(3μ / (8 (1 + μ)³))`; the
//! roof's amplitude per ground amplitude with and without it, and the building shaken at
//! its first natural frequency.
//!
//! The roof over the ground is `k1 H(x4, x1)`: the ground y pushes the first floor with
//! `k1 y` (no dampers to the ground).
//!
//! Headline: an undamped absorber tuned to ω_a holds the roof still at ω_a (the classical
//! absorber's antiresonance, `X4 = 0` exactly): |X4/Y| there is below 1e-9.
//!
//! Run with `cargo run --release --example tuned_mass_damper`; it writes into
//! `target/examples/tuned_mass_damper/`. `RESONANCE_SHORT=1` shakes 60 s instead of 200.

mod common;

use common::{check, max_abs, out_dir, pick, wrote, Outcome};
use resonance::linear::GroundMotion;
use resonance::prelude::*;
use resonance::systems::four_story_building;

fn main() -> Outcome {
    let out = out_dir("tuned_mass_damper")?;
    let mut building = four_story_building().at_rest();
    let modes = building.undamped_modes()?;
    let w1 = modes.frequencies()[0];
    let m = building.canonical_matrices()?;
    let Some(shape) = modes.shape(0) else {
        return Err("the building has no first mode".into());
    };
    let roof_normalized = &shape / shape[3];
    let modal_mass = (roof_normalized.transpose() * &m.mass * &roof_normalized)[(0, 0)];
    let mu = 0.05;
    let ma = mu * modal_mass;
    let wa = w1 / (1.0 + mu);
    let zeta_a = (3.0 * mu / (8.0 * (1.0 + mu).powi(3))).sqrt();
    println!(
        "first mode {w1:.5} rad/s ({:.5} Hz), modal mass at the roof {modal_mass:.1} kg",
        w1 / (2.0 * PI)
    );
    println!(
        "absorber: m_a = {ma:.1} kg, k_a = {:.2} N/m (tuned to {wa:.5} rad/s), c_a = {:.2} N s/m (zeta_a = {zeta_a:.4})",
        ma * wa * wa,
        2.0 * zeta_a * ma * wa
    );

    // The roof per ground amplitude, building alone and with the absorbers.
    let k1 = building.constant("k1")?;
    let w: Vec<f64> = (0..=1500)
        .map(|i| 0.05 + 2.25 * i as f64 / 1500.0)
        .collect();
    let alone: Vec<f64> = building
        .receptance(&w)?
        .amplitude("x4", "x1")?
        .iter()
        .map(|h| k1 * h)
        .collect();
    let mut damped = with_absorber(&building, ma, wa, zeta_a)?;
    let tuned: Vec<f64> = damped
        .receptance(&w)?
        .amplitude("x4", "x1")?
        .iter()
        .map(|h| k1 * h)
        .collect();
    let near_first = |h: &[f64]| {
        w.iter()
            .zip(h)
            .filter(|(w, _)| **w < 0.7)
            .fold(0.0f64, |a, (_, h)| a.max(*h))
    };
    println!(
        "largest |X4/Y| below 0.7 rad/s: {:.1} alone (on a grid that misses the infinite peak), {:.2} with the damped absorber",
        near_first(&alone),
        near_first(&tuned)
    );
    let undamped = with_absorber(&building, ma, wa, 0.0)?;
    let still = k1 * undamped.receptance(&[wa])?.amplitude("x4", "x1")?[0];
    check(
        "|X4/Y| at the undamped absorber's frequency",
        still,
        0.0,
        1e-9,
    )?;

    let hz: Vec<f64> = w.iter().map(|w| w / (2.0 * PI)).collect();
    let clip = |h: &[f64]| h.iter().map(|h| h.min(40.0)).collect::<Vec<f64>>();
    let path = out.join("roof_transmissibility.png");
    XyPlot::new()
        .line(
            &hz,
            &clip(&alone),
            "building alone (undamped, clipped at 40)",
        )
        .line(&hz, &clip(&tuned), "with the tuned mass damper")
        .x_label("ground frequency [Hz]")
        .y_label("roof amplitude / ground amplitude [1]")
        .title("Tuned mass damper on the roof: μ = 0.05, Den Hartog's tuning")
        .size(900, 500)
        .save(&path)?;
    wrote(&path);

    // The ground shaking 1 cm at the first natural frequency: the bare roof's motion grows
    // without bound, with the absorber it settles.
    let span = pick(200.0, 60.0);
    let quake = GroundMotion::new(
        Sine {
            amplitude: 0.01,
            frequency: w1,
        }
        .into(),
    );
    let bare =
        building.ground_excitation_response_on(&quake, Sampling::until(span).at_rate(10.0))?;
    let protected =
        damped.ground_excitation_response_on(&quake, Sampling::until(span).at_rate(10.0))?;
    let last = |t: &Trajectory| -> Result<f64, resonance::Error> {
        let x = t.column("x4")?;
        Ok(max_abs(&x[x.len() - 200..]))
    };
    println!(
        "shaken 1 cm at w1 for {span} s: roof amplitude {:.3} m alone, {:.4} m with the absorber (absorber stroke {:.3} m)",
        last(&bare)?,
        last(&protected)?,
        protected.max_abs("xa")?
    );
    let path = out.join("shaken_at_w1.png");
    XyPlot::new()
        .line(bare.time(), bare.column("x4")?, "roof, building alone")
        .line(
            protected.time(),
            protected.column("x4")?,
            "roof, with the absorber",
        )
        .x_label("time [s]")
        .y_label("roof displacement [m]")
        .title("Ground shaking 1 cm at the first natural frequency")
        .size(900, 450)
        .save(&path)?;
    wrote(&path);
    Ok(())
}

/// The building with an absorber of mass `ma`, natural frequency `wa` and damping ratio
/// `zeta` on its roof: a fifth coordinate `xa`.
fn with_absorber(
    building: &MultiDoFLinearSystem,
    ma: f64,
    wa: f64,
    zeta: f64,
) -> Result<MultiDoFLinearSystem, resonance::Error> {
    let m = building.canonical_matrices()?;
    let mut sys = MultiDoFLinearSystem::new();
    for i in 1..=4 {
        sys.add_coordinate_with_speed(&format!("x{i}"), 0.0, &format!("v{i}"), 0.0)?;
        sys.set_unit(&format!("x{i}"), "m")?;
    }
    sys.add_coordinate_with_speed("xa", 0.0, "va", 0.0)?;
    sys.set_unit("xa", "m")?;
    sys.add_constant("ma", ma)?;
    sys.add_constant("ka", ma * wa * wa)?;
    sys.add_constant("ca", 2.0 * zeta * ma * wa)?;
    sys.set_canonical_matrices(by_name(["ma", "ka", "ca"], move |[ma, ka, ca]| {
        let grow = |a: &DMatrix<f64>| a.clone().resize(5, 5, 0.0);
        let (mut mass, mut damping, mut stiffness) =
            (grow(&m.mass), grow(&m.damping), grow(&m.stiffness));
        mass[(4, 4)] = ma;
        for (matrix, value) in [(&mut stiffness, ka), (&mut damping, ca)] {
            matrix[(3, 3)] += value;
            matrix[(4, 4)] += value;
            matrix[(3, 4)] -= value;
            matrix[(4, 3)] -= value;
        }
        (mass, damping, stiffness)
    }))?;
    Ok(sys)
}
