//! The forced four-story building, 1000 s at 100 Hz (100 N sin(2 t) on the top floor),
//! beside a same-run baseline: a plain fixed-step RK4 on the same grid, one step per
//! sample.

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::DVector;
use resonance_core::prelude::*;
use resonance_testing::{building_state, forced_building, rk4};

fn bench(c: &mut Criterion) {
    let mut building = forced_building();
    let a = building.state_matrix().unwrap();
    let mut b = DVector::zeros(8);
    b[7] = 100.0 / 4000.0;
    let rate = |t: f64, x: &DVector<f64>| &a * x + &b * (2.0 * t).sin();
    let x0 = building_state();
    let mut group = c.benchmark_group("forced_response");
    group.sample_size(20);
    group.bench_function("building/1000s/exact", |bench| {
        bench.iter(|| building.forced_response(1000.0).unwrap())
    });
    group.bench_function("building/1000s/rk4", |bench| {
        bench.iter(|| rk4::uniform(rate, 0.0, x0.clone(), 0.01, 1, 100_000))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
