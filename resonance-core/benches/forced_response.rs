//! The forced four-story building, 1000 s at 100 Hz (100 N sin(2 t) on the top floor),
//! beside a same-run baseline: a plain fixed-step RK4 on the same grid.

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{DMatrix, DVector};
use resonance_core::linear::Forcing;
use resonance_core::prelude::*;
use resonance_core::systems::four_story_building;

/// Fixed-step RK4 of x' = A x + b sin(2 t) over `steps` steps of `h`, storing each state.
fn rk4(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    x0: &DVector<f64>,
    h: f64,
    steps: usize,
) -> Vec<DVector<f64>> {
    let f = |t: f64, x: &DVector<f64>| a * x + b * (2.0 * t).sin();
    let mut out = Vec::with_capacity(steps + 1);
    let mut x = x0.clone();
    out.push(x.clone());
    for i in 0..steps {
        let t = i as f64 * h;
        let k1 = f(t, &x);
        let k2 = f(t + h / 2.0, &(&x + &k1 * (h / 2.0)));
        let k3 = f(t + h / 2.0, &(&x + &k2 * (h / 2.0)));
        let k4 = f(t + h, &(&x + &k3 * h));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        out.push(x.clone());
    }
    out
}

fn bench(c: &mut Criterion) {
    let mut building = four_story_building();
    building
        .add_forcing(
            "x4",
            Forcing::from(Sine {
                amplitude: 100.0,
                frequency: 2.0,
            }),
        )
        .unwrap();
    let a = building.state_matrix().unwrap();
    let mut b = DVector::zeros(8);
    b[7] = 100.0 / 4000.0;
    let x0 = DVector::from_vec(vec![0.001, 0.010, 0.020, 0.025, 0.0, 0.0, 0.0, 0.0]);
    let mut group = c.benchmark_group("forced_response");
    group.sample_size(20);
    group.bench_function("building/1000s/exact", |bench| {
        bench.iter(|| building.forced_response(1000.0).unwrap())
    });
    group.bench_function("building/1000s/rk4", |bench| {
        bench.iter(|| rk4(&a, &b, &x0, 0.01, 100_000))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
