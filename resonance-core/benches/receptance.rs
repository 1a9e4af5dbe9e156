//! Receptance of the four-story building at 1000 frequencies, beside a same-run baseline:
//! the naive loop that builds `K - w² M + i w C` as a new complex matrix and inverts it
//! with nalgebra's LU at every frequency.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::{Complex, DMatrix};
use resonance_core::linear::Receptance;
use resonance_core::prelude::*;
use resonance_core::systems::four_story_building;

fn bench(c: &mut Criterion) {
    let building = four_story_building();
    let w: Vec<f64> = (0..1000).map(|i| 0.0015 + 0.003 * i as f64).collect();
    let m = building.canonical_matrices().unwrap();
    let mut group = c.benchmark_group("receptance");
    group.bench_function("building/1000/in_place", |b| {
        b.iter(|| Receptance::of(&building, black_box(&w)).unwrap())
    });
    group.bench_function("building/1000/naive_lu_inverse", |b| {
        b.iter(|| {
            let out: Vec<DMatrix<Complex<f64>>> = black_box(&w)
                .iter()
                .map(|&wk| {
                    let z = DMatrix::from_fn(4, 4, |i, j| {
                        Complex::new(
                            m.stiffness[(i, j)] - wk * wk * m.mass[(i, j)],
                            wk * m.damping[(i, j)],
                        )
                    });
                    z.lu().try_inverse().unwrap()
                })
                .collect();
            out
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
