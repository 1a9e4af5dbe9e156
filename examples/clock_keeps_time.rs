//! Topic 18, a clock that keeps time: the nonlinear clock pendulum with Coulomb friction
//! in its joint (μ = 0.1, a friction torque T_f = 2 mN m) would stop within seconds; an
//! escapement gives the bob a kick of energy ΔE each time it swings through the bottom
//! to the right. Friction takes `4 T_f A` per cycle at amplitude A, so the swing settles
//! where the two balance, whatever its start.
//!
//! Design: ΔE = 4 T_f A* for the amplitude A* = 5°, 0.698 mJ a cycle.
//!
//! Headline: released from 2°, the mean of its swings to the right and to the left settles
//! at A* = 5° (within 1 %), and
//! its period at steady state is constant cycle to cycle (to 1e-5 s).
//!
//! Run with `cargo run --release --example clock_keeps_time`; it writes into
//! `target/examples/clock_keeps_time/`. `RESONANCE_SHORT=1` runs 30 s instead of 60.

mod common;

use common::{check, out_dir, pick, wrote, Outcome};
use resonance::measured::find_peaks;
use resonance::prelude::*;

fn main() -> Outcome {
    let out = out_dir("clock_keeps_time")?;
    let mut clock = resonance::systems::clock_pendulum_nonlinear();
    clock.set_constant("coeff_of_friction", 0.1)?;
    clock.set_solver(Solver::default().tolerances(1e-9, 1e-11))?;
    let (mb, rb, mr, l) = (
        clock.constant("bob_mass")?,
        clock.constant("bob_radius")?,
        clock.constant("rod_mass")?,
        clock.constant("rod_length")?,
    );
    let inertia = mr * l * l / 3.0 + mb * rb * rb / 2.0 + mb * l * l;
    let friction_torque = 2.0 / 3.0
        * clock.constant("joint_friction_radius")?
        * clock.constant("coeff_of_friction")?
        * clock.constant("joint_clamp_force")?;
    let target = 5f64.to_radians();
    let kick = 4.0 * friction_torque * target;
    println!(
        "I = {inertia:.6} kg m², T_f = {:.3} mN m: the escapement gives {:.4} mJ a cycle for a {:.1}° swing",
        friction_torque * 1e3,
        kick * 1e3,
        target.to_degrees()
    );

    // Without the escapement, from 5°: friction stops it.
    clock.set_coordinate("angle", target)?;
    clock.free_response(10.0)?;
    if let Some(stop) = clock.events().iter().find(|e| e.name == "angle_vel sticks") {
        println!(
            "without the escapement the clock stops at t = {:.2} s",
            stop.time
        );
    }

    // The escapement: through the bottom to the right, the speed rises so that the kinetic
    // energy grows by the kick.
    clock.add_event(
        "escapement",
        by_name(["angle"], |[a]| a),
        Crossing::Rising,
        EventAction::jump(
            ["angle_vel"],
            by_name(["angle_vel"], move |[w]| {
                [(w * w + 2.0 * kick / inertia).sqrt()]
            }),
        ),
    )?;
    clock.set_coordinate("angle", 2f64.to_radians())?;
    let span = pick(60.0, 30.0);
    let run = clock.free_response(Sampling::until(span).at_rate(1000.0))?;
    let peaks = find_peaks(run.time(), run.column("angle")?)?;
    // The kick makes the swing to the right bigger than the one back: friction's loss is
    // 2 T_f (A_right + A_left) a cycle, so the mean of the two is what balances the kick.
    let negated: Vec<f64> = run.column("angle")?.iter().map(|a| -a).collect();
    let troughs = find_peaks(run.time(), &negated)?;
    let (right, left) = (
        peaks[peaks.len() - 1].value,
        troughs[troughs.len() - 1].value,
    );
    let settled = 0.5 * (right + left);
    let kicks: Vec<f64> = clock
        .events()
        .iter()
        .filter(|e| e.name == "escapement")
        .map(|e| e.time)
        .collect();
    let periods: Vec<f64> = kicks.windows(2).map(|k| k[1] - k[0]).collect();
    let steady = &periods[periods.len() - 5..];
    let spread = steady
        .iter()
        .fold(0.0f64, |a, p| a.max((p - steady[0]).abs()));
    println!(
        "from 2°: first peaks {}°; at the end {:.4}° to the right, {:.4}° to the left, {:.4}° on average",
        peaks
            .iter()
            .take(5)
            .map(|p| format!("{:.3}", p.value.to_degrees()))
            .collect::<Vec<_>>()
            .join(", "),
        right.to_degrees(),
        left.to_degrees(),
        settled.to_degrees()
    );
    println!(
        "{} kicks; the period settles at {:.6} s (the linear clock's {:.6} s), cycle-to-cycle spread {spread:.1e} s",
        kicks.len(),
        steady[steady.len() - 1],
        resonance::systems::clock_pendulum().period()?
    );
    check(
        "steady amplitude, Delta E / (4 T_f) [rad]",
        settled,
        target,
        0.01 * target,
    )?;
    check(
        "cycle-to-cycle change of the steady period [s]",
        spread,
        0.0,
        1e-5,
    )?;

    let path = out.join("keeps_time.png");
    run.time_history(&["angle", "total_energy"])?
        .title("Clock pendulum with joint friction and an escapement, from 2°")
        .size(900, 500)
        .save(&path)?;
    wrote(&path);
    let path = out.join("clock.png");
    clock
        .configuration_drawing_at(span - 0.25)?
        .set_size(400, 500)
        .save(&path)?;
    wrote(&path);
    Ok(())
}
