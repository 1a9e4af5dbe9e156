//! Exact free responses beside a same-run baseline: the same grid stepped by a plain
//! fixed-step RK4 on x' = A x.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use nalgebra::{DMatrix, DVector};
use resonance_core::prelude::*;
use resonance_core::systems::{four_story_building, mass_spring_damper};

/// Fixed-step RK4 on x' = A x over `steps` steps of `h`, storing every state.
fn rk4(a: &DMatrix<f64>, x0: &DVector<f64>, h: f64, steps: usize) -> Vec<DVector<f64>> {
    let mut out = Vec::with_capacity(steps + 1);
    let mut x = x0.clone();
    out.push(x.clone());
    for _ in 0..steps {
        let k1 = a * &x;
        let k2 = a * (&x + &k1 * (h / 2.0));
        let k3 = a * (&x + &k2 * (h / 2.0));
        let k4 = a * (&x + &k3 * h);
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        out.push(x.clone());
    }
    out
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("free_response");
    let mut msd = mass_spring_damper();
    msd.set_constant("damping", 0.2).unwrap();
    msd.set_coordinate("position", 0.1).unwrap();
    let a_msd = msd.canonical_matrices().unwrap().state_matrix();
    for seconds in [10.0, 1000.0] {
        group.bench_with_input(
            BenchmarkId::new("mass_spring_damper/exact", seconds),
            &seconds,
            |b, &s| b.iter(|| msd.free_response(s).unwrap()),
        );
        group.bench_with_input(
            BenchmarkId::new("mass_spring_damper/rk4", seconds),
            &seconds,
            |b, &s| {
                b.iter(|| {
                    rk4(
                        &a_msd,
                        &DVector::from_vec(vec![0.1, 0.0]),
                        0.01,
                        (s * 100.0) as usize,
                    )
                })
            },
        );
    }
    let mut building = four_story_building();
    let a_building = building.state_matrix().unwrap();
    let x0 = DVector::from_vec(vec![0.001, 0.010, 0.020, 0.025, 0.0, 0.0, 0.0, 0.0]);
    group.bench_function("building/exact/1000", |b| {
        b.iter(|| building.free_response(1000.0).unwrap())
    });
    group.bench_function("building/rk4/1000", |b| {
        b.iter(|| rk4(&a_building, &x0, 0.01, 100_000))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
