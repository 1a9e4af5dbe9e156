//! A fixed run of the nonlinear benchmark for instruction counting, which (unlike
//! timing) does not depend on the machine's load:
//!
//! `valgrind --tool=callgrind target/release/examples/clock_profile MU SPAN REPS`
//!
//! runs the 5 degree clock pendulum (friction coefficient MU, default 0) over SPAN
//! seconds (default 10) at 100 Hz with DOP853 at rtol 1e-8, REPS times (default 1); the
//! count of one run is the difference between two REPS divided by their difference.

use resonance_core::nonlinear::{NonLinearSystem, Solver};
use resonance_core::System;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, default: f64| -> Result<f64, std::num::ParseFloatError> {
        args.get(i).map_or(Ok(default), |s| s.parse())
    };
    let (mu, span, reps) = (arg(0, 0.0)?, arg(1, 10.0)?, arg(2, 1.0)? as usize);
    let mut sys = resonance_core::systems::nonlinear_clock_pendulum();
    sys.set_coordinate("angle", 5.0_f64.to_radians())?;
    sys.set_constant("coeff_of_friction", mu)?;
    sys.set_solver(Solver::default().tolerances(1e-8, 1e-10))?;
    let mut last = 0.0;
    for _ in 0..reps {
        let t = sys.free_response(span)?;
        last = t.column("angle")?[t.len() - 1];
    }
    println!("final angle {last:e} rad, {:?}", sys.run_stats());
    Ok(())
}
