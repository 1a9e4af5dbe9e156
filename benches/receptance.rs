//! Receptance of the four-story building at 1000 frequencies, beside a same-run baseline:
//! the naive loop that builds `K - w² M + i w C` as a new complex matrix and inverts it
//! with nalgebra's LU at every frequency. The building has no damping (the real route);
//! a damped copy (Rayleigh damping C = 0.01 M + 0.02 K) times the complex route.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::{Complex, DMatrix};
use resonance_core::linear::{CanonicalMatrices, Receptance};
use resonance_core::prelude::*;
use resonance_core::systems::four_story_building;

fn naive(m: &CanonicalMatrices, w: &[f64]) -> Vec<DMatrix<Complex<f64>>> {
    w.iter()
        .map(|&wk| {
            let z = DMatrix::from_fn(4, 4, |i, j| {
                Complex::new(
                    m.stiffness[(i, j)] - wk * wk * m.mass[(i, j)],
                    wk * m.damping[(i, j)],
                )
            });
            z.lu().try_inverse().unwrap()
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let building = four_story_building();
    let w: Vec<f64> = (0..1000).map(|i| 0.0015 + 0.003 * i as f64).collect();
    let m = building.canonical_matrices().unwrap();
    let mut damped = four_story_building();
    let (mass, stiffness) = (m.mass.clone(), m.stiffness.clone());
    damped
        .set_canonical_matrices(by_name([], move |[]| {
            let c = &mass * 0.01 + &stiffness * 0.02;
            (mass.clone(), c, stiffness.clone())
        }))
        .unwrap();
    let md = damped.canonical_matrices().unwrap();
    let mut group = c.benchmark_group("receptance");
    group.bench_function("building/1000/in_place", |b| {
        b.iter(|| Receptance::of(&building, black_box(&w)).unwrap())
    });
    group.bench_function("building_damped/1000/in_place", |b| {
        b.iter(|| Receptance::of(&damped, black_box(&w)).unwrap())
    });
    group.bench_function("building_damped/1000/naive_lu_inverse", |b| {
        b.iter(|| naive(&md, black_box(&w)))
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
