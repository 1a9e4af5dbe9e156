//! Exact free responses beside a same-run baseline: the same grid stepped by a plain
//! fixed-step RK4 on x' = A x, one step per sample.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use nalgebra::DVector;
use resonance_core::prelude::*;
use resonance_core::systems::four_story_building;
use resonance_testing::{building_state, rk4, tutorial_msd};

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("free_response");
    let mut msd = tutorial_msd();
    msd.set_coordinate("position", 0.1).unwrap();
    let a_msd = msd.canonical_matrices().unwrap().state_matrix();
    let rate_msd = |_: f64, x: &DVector<f64>| &a_msd * x;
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
                    rk4::uniform(
                        rate_msd,
                        0.0,
                        DVector::from_vec(vec![0.1, 0.0]),
                        0.01,
                        1,
                        (s * 100.0) as usize,
                    )
                })
            },
        );
    }
    let mut building = four_story_building();
    let a_building = building.state_matrix().unwrap();
    let rate_building = |_: f64, x: &DVector<f64>| &a_building * x;
    let x0 = building_state();
    group.bench_function("building/exact/1000", |b| {
        b.iter(|| building.free_response(1000.0).unwrap())
    });
    group.bench_function("building/rk4/1000", |b| {
        b.iter(|| rk4::uniform(rate_building, 0.0, x0.clone(), 0.01, 1, 100_000))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
