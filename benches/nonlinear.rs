//! The nonlinear clock pendulum at 5 degrees, with joint friction (mu = 0.1) and without,
//! over 10 s and 1000 s at 100 Hz: DOP853 at rtol 1e-8 against the same-run baseline,
//! our fixed-step RK4 with as many substeps as it needs for the same accuracy. The
//! accuracy (largest angle error against an rtol 1e-13 run) is printed beside each.
//!
//! `cargo bench -p resonance-benches --bench nonlinear -- --warm-up-time 1 --measurement-time 3`

use criterion::{criterion_group, criterion_main, Criterion};
use resonance_core::nonlinear::{Method, NonLinearSystem, SingleDoFNonLinearSystem, Solver};
use resonance_core::systems::nonlinear_clock_pendulum;
use resonance_core::System;
use resonance_testing::max_diff;

fn clock(mu: f64, solver: Solver) -> SingleDoFNonLinearSystem {
    let mut sys = nonlinear_clock_pendulum();
    sys.set_coordinate("angle", 5.0_f64.to_radians()).unwrap();
    sys.set_constant("coeff_of_friction", mu).unwrap();
    sys.set_solver(solver).unwrap();
    sys
}

fn angle(mu: f64, solver: Solver, span: f64) -> Vec<f64> {
    let mut sys = clock(mu, solver);
    sys.free_response(span)
        .unwrap()
        .column("angle")
        .unwrap()
        .to_vec()
}

fn bench(c: &mut Criterion) {
    let dop853 = Solver::default().tolerances(1e-8, 1e-10);
    for mu in [0.0, 0.1] {
        for span in [10.0, 1000.0] {
            let reference = angle(mu, Solver::default().tolerances(1e-13, 1e-15), span);
            let error = max_diff(&angle(mu, dop853, span), &reference);
            // The fewest RK4 substeps (powers of two) that reach the same accuracy.
            let mut substeps = 1;
            let rk4 = loop {
                let solver = Solver::new(Method::Rk4).rk4_substeps(substeps);
                let e = max_diff(&angle(mu, solver, span), &reference);
                if e <= error || substeps >= 1024 {
                    break (solver, e);
                }
                substeps *= 2;
            };
            let mut sys = clock(mu, dop853);
            sys.free_response(span).unwrap();
            let evaluations = sys.run_stats().unwrap().evaluations;
            println!(
                "clock mu={mu} {span} s: dop853 rtol 1e-8 max angle error {error:.2e} rad ({evaluations} evaluations); rk4 with {substeps} substeps per sample: {:.2e} rad",
                rk4.1
            );
            let name = format!("clock_mu{mu}_{span}s");
            c.bench_function(&format!("{name}_dop853"), |b| {
                let mut sys = clock(mu, dop853);
                b.iter(|| sys.free_response(span).unwrap())
            });
            c.bench_function(&format!("{name}_rk4_baseline"), |b| {
                let mut sys = clock(mu, rk4.0);
                b.iter(|| sys.free_response(span).unwrap())
            });
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
