//! Topic 4, the clock pendulum with air drag: viscous damping at the bob in the three
//! regimes (under-, critically and over-damped), the damped natural frequency, and the
//! damping ratio read back from a decay by the logarithmic decrement.
//!
//! The pendulum's equation is `I θ'' + c L² θ' + g L (m_b + m_r/2) θ = 0`, so the critical
//! damping at the bob is `c_cr = 2 sqrt(I g L (m_b + m_r/2)) / L²`.
//!
//! Headline: with c = 0.05 c_cr, the logarithmic decrement of the simulated swing gives
//! ζ = 0.05 (to 1e-4) and the damped period `2π / (ωn sqrt(1 − ζ²))`.
//!
//! Run with `cargo run --release --example clock_damping`; it writes into
//! `target/examples/clock_damping/`. `RESONANCE_SHORT=1` shortens the decay record.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::measured::logarithmic_decrement;
use resonance::prelude::*;

fn main() -> Outcome {
    let out = out_dir("clock_damping")?;
    let mut clock = resonance::systems::clock_pendulum();
    clock.set_coordinate("angle", 5f64.to_radians())?;
    let (inertia, _, stiffness) = clock.canonical_coefficients()?.as_tuple();
    let l = clock.constant("rod_length")?;
    let critical = 2.0 * (inertia * stiffness).sqrt() / (l * l);
    println!(
        "I = {inertia:.6} kg m², k = {stiffness:.6} N m/rad, wn = {:.4} rad/s ({:.4} Hz)",
        clock.natural_frequency()?,
        clock.natural_frequency_hz()?
    );
    println!("critical damping at the bob: c_cr = 2 sqrt(I k) / L² = {critical:.5} N s/m\n");

    println!("c [N s/m]  zeta    regime              wd [rad/s]  angle(2 s) [deg]");
    let mut regimes = XyPlot::new()
        .x_label("time [s]")
        .y_label("angle [deg]")
        .title("Clock pendulum from 5°: the damping regimes");
    for fraction in [0.0, 0.05, 0.3, 1.0, 3.0] {
        clock.set_constant("viscous_damping", fraction * critical)?;
        let run = clock.free_response(3.0)?;
        let degrees: Vec<f64> = run
            .column("angle")?
            .iter()
            .map(|a| a.to_degrees())
            .collect();
        let wd = clock
            .damped_natural_frequency()
            .map(|w| format!("{w:10.4}"))
            .unwrap_or_else(|_| format!("{:>10}", "none"));
        println!(
            "{:9.5}  {:5.2}   {:18}  {wd}  {:+.5}",
            fraction * critical,
            clock.damping_ratio()?,
            clock.damping_regime()?.to_string(),
            degrees[200]
        );
        regimes = regimes.line(run.time(), &degrees, &format!("ζ = {fraction}"));
    }
    let path = out.join("damping_regimes.png");
    regimes.size(900, 500).save(&path)?;
    wrote(&path);

    // The logarithmic decrement of a lightly damped decay.
    let zeta = 0.05;
    clock.set_constant("viscous_damping", zeta * critical)?;
    let decay = clock.free_response(Sampling::until(pick(10.0, 5.0)).at_rate(200.0))?;
    let d = logarithmic_decrement(decay.time(), decay.column("angle")?)?;
    println!(
        "\nlogarithmic decrement over the peaks: delta = {:.5}, zeta = delta / sqrt(4 pi² + delta²) = {:.5}, damped period {:.5} s (model {:.5} s)",
        d.decrement, d.damping_ratio, d.damped_period, clock.period()?
    );
    check(
        "zeta from the logarithmic decrement",
        d.damping_ratio,
        zeta,
        1e-4,
    )?;
    check(
        "damped period 2 pi / (wn sqrt(1 - zeta^2)) [s]",
        d.damped_period,
        2.0 * PI / (clock.natural_frequency()? * (1.0 - zeta * zeta).sqrt()),
        1e-4,
    )?;
    let path = out.join("decay.png");
    decay
        .time_history(&["angle", "bob_sway"])?
        .title("Clock pendulum with ζ = 0.05: the decay the decrement reads")
        .save(&path)?;
    wrote(&path);
    Ok(())
}
