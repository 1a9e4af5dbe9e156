//! Forced responses and frequency responses beside same-run baselines: a plain
//! fixed-step RK4 of the same forced problem on the same grid (one step per sample, and
//! enough sub-steps to match the exact response to ~1e-10), and a naive loop of complex
//! divisions for the frequency response.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Complex;
use resonance_core::linear::{sdof_forced, Harmonic};
use resonance_core::prelude::*;
use resonance_core::systems::mass_spring_damper;
use resonance_testing::{rk4, tutorial_msd};

/// RK4 steps per sample that bring its error near 1e-10 of the amplitude (error ~ h^4).
const EQUAL_ACCURACY_SUBSTEPS: usize = 24;

/// Fixed-step RK4 of `m x'' + c x' + k x = f0 cos(w t)` from rest over `samples` samples
/// `h` apart, `substeps` steps per sample, storing x, v, x'' and F as the exact response
/// does.
fn rk4_baseline(
    (m, c, k): (f64, f64, f64),
    (f0, w): (f64, f64),
    h: f64,
    samples: usize,
    substeps: usize,
) -> [Vec<f64>; 4] {
    let force = |t: f64| f0 * (w * t).cos();
    let rate = |t: f64, &[x, v]: &[f64; 2]| [v, (force(t) - c * v - k * x) / m];
    let mut out: [Vec<f64>; 4] = std::array::from_fn(|_| Vec::with_capacity(samples + 1));
    let mut state = [0.0, 0.0];
    let dt = h / substeps as f64;
    for i in 0..=samples {
        let t = i as f64 * h;
        let f = force(t);
        let [x, v] = state;
        out[0].push(x);
        out[1].push(v);
        out[2].push((f - c * v - k * x) / m);
        out[3].push(f);
        for s in 0..substeps {
            rk4::step(&rate, t + s as f64 * dt, &mut state, dt);
        }
    }
    out
}

/// The obvious frequency response: one complex division per frequency.
fn naive_frequency_response(
    (m, c, k): (f64, f64, f64),
    w: &[f64],
    f0: f64,
) -> (Vec<f64>, Vec<f64>) {
    let mut amplitudes = Vec::with_capacity(w.len());
    let mut phases = Vec::with_capacity(w.len());
    for &w in w {
        let x = Complex::new(f0, 0.0) / Complex::new(k - m * w * w, c * w);
        amplitudes.push(x.norm());
        phases.push(-x.arg());
    }
    (amplitudes, phases)
}

fn bench(c: &mut Criterion) {
    // The course tutorial's system: m = 1 kg, k = 100 N/m, here with c = 0.2 kg/s.
    let mut sys = tutorial_msd();
    let coefficients = sys.canonical_coefficients().unwrap().as_tuple();
    let wn = sys.natural_frequency().unwrap();

    let mut group = c.benchmark_group("frequency_response");
    let w: Vec<f64> = (0..1000).map(|i| 5.0 * wn * i as f64 / 999.0).collect();
    group.bench_function("resonance/1000", |b| {
        b.iter(|| sys.frequency_response(black_box(&w), 10.0).unwrap())
    });
    group.bench_function("naive_complex_division/1000", |b| {
        b.iter(|| naive_frequency_response(coefficients, black_box(&w), 10.0))
    });
    group.finish();

    // 10 N at 3 Hz for 1000 s at 100 Hz (1e5 samples), from rest.
    let (f0, w) = (10.0, 2.0 * PI * 3.0);
    // What the baselines buy: their error on this grid, against the exact response.
    let exact = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: f0,
                frequency: w,
            },
            1000.0,
        )
        .unwrap();
    let reference = exact.column("position").unwrap();
    let scale = reference.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
    for substeps in [1, EQUAL_ACCURACY_SUBSTEPS] {
        let [x, ..] = rk4_baseline(coefficients, (f0, w), 0.01, 100_000, substeps);
        let error = x
            .iter()
            .zip(reference)
            .fold(0.0_f64, |s, (a, b)| s.max((a - b).abs()));
        eprintln!(
            "rk4, {substeps} step(s) per 0.01 s sample over 1000 s: max error {:.1e} of max |x|",
            error / scale
        );
    }

    let mut group = c.benchmark_group("sinusoidal_forcing_response_1000s_100Hz");
    group.sample_size(20);
    group.bench_function("resonance/trajectory", |b| {
        b.iter(|| {
            sys.sinusoidal_forcing_response(
                Cosine {
                    amplitude: f0,
                    frequency: black_box(w),
                },
                1000.0,
            )
            .unwrap()
        })
    });
    let times = Sampling::until(1000.0).times().unwrap();
    let (m, c_, k) = coefficients;
    group.bench_function("resonance/sdof_forced", |b| {
        b.iter(|| {
            let forcing = [Harmonic {
                frequency: black_box(w),
                cosine: f0,
                sine: 0.0,
            }];
            sdof_forced(m, c_, k, 0.0, 0.0, &forcing, &times).unwrap()
        })
    });
    group.bench_function("rk4_baseline", |b| {
        b.iter(|| rk4_baseline(coefficients, (f0, black_box(w)), 0.01, 100_000, 1))
    });
    group.bench_function("rk4_baseline/equal_accuracy", |b| {
        b.iter(|| {
            rk4_baseline(
                coefficients,
                (f0, black_box(w)),
                0.01,
                100_000,
                EQUAL_ACCURACY_SUBSTEPS,
            )
        })
    });
    // An undamped resonance: the from-rest divided-difference path at every sample.
    let mut undamped = mass_spring_damper();
    group.bench_function("resonance/undamped_resonance", |b| {
        b.iter(|| {
            undamped
                .sinusoidal_forcing_response(
                    Cosine {
                        amplitude: f0,
                        frequency: black_box(wn),
                    },
                    1000.0,
                )
                .unwrap()
        })
    });
    group.bench_function("rk4_baseline/undamped_resonance", |b| {
        b.iter(|| rk4_baseline((1.0, 0.0, 100.0), (f0, black_box(wn)), 0.01, 100_000, 1))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
