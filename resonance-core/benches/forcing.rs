//! Forced responses and frequency responses beside same-run baselines: a plain
//! fixed-step RK4 of the same forced problem on the same grid, and a naive loop of complex
//! divisions for the frequency response.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Complex;
use resonance_core::linear::{sdof_forced, Harmonic};
use resonance_core::prelude::*;
use resonance_core::systems::mass_spring_damper;

/// Fixed-step RK4 of `m x'' + c x' + k x = f0 cos(w t)` with one step per sample,
/// storing x, v, x'' and F as the exact response does.
fn rk4((m, c, k): (f64, f64, f64), (f0, w): (f64, f64), h: f64, steps: usize) -> [Vec<f64>; 4] {
    let force = |t: f64| f0 * (w * t).cos();
    let rate = |t: f64, x: f64, v: f64| (v, (force(t) - c * v - k * x) / m);
    let mut out = [
        Vec::with_capacity(steps + 1),
        Vec::with_capacity(steps + 1),
        Vec::with_capacity(steps + 1),
        Vec::with_capacity(steps + 1),
    ];
    let (mut x, mut v) = (0.0, 0.0);
    for i in 0..=steps {
        let t = i as f64 * h;
        let f = force(t);
        out[0].push(x);
        out[1].push(v);
        out[2].push((f - c * v - k * x) / m);
        out[3].push(f);
        let (k1x, k1v) = rate(t, x, v);
        let (k2x, k2v) = rate(t + h / 2.0, x + h / 2.0 * k1x, v + h / 2.0 * k1v);
        let (k3x, k3v) = rate(t + h / 2.0, x + h / 2.0 * k2x, v + h / 2.0 * k2v);
        let (k4x, k4v) = rate(t + h, x + h * k3x, v + h * k3v);
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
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
    let mut sys = mass_spring_damper();
    sys.set_constant("damping", 0.2).unwrap();
    let coefficients = sys.canonical_coefficients().unwrap();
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

    let mut group = c.benchmark_group("sinusoidal_forcing_response_1000s_100Hz");
    group.sample_size(20);
    let (f0, w) = (10.0, 2.0 * PI * 3.0);
    group.bench_function("resonance/trajectory", |b| {
        b.iter(|| {
            sys.sinusoidal_forcing_response(f0, black_box(w), 1000.0)
                .unwrap()
        })
    });
    let times = Sampling::until(1000.0).times().unwrap();
    let (m, c_, k) = coefficients;
    group.bench_function("resonance/sdof_forced", |b| {
        b.iter(|| {
            sdof_forced(
                m,
                c_,
                k,
                0.0,
                0.0,
                &[Harmonic::new(black_box(w), f0, 0.0)],
                &times,
            )
            .unwrap()
        })
    });
    group.bench_function("rk4_baseline", |b| {
        b.iter(|| rk4(coefficients, (f0, black_box(w)), 0.01, 100_000))
    });
    // An undamped resonance: the from-rest divided-difference path at every sample.
    let mut undamped = mass_spring_damper();
    group.bench_function("resonance/undamped_resonance", |b| {
        b.iter(|| {
            undamped
                .sinusoidal_forcing_response(f0, black_box(wn), 1000.0)
                .unwrap()
        })
    });
    group.bench_function("rk4_baseline/undamped_resonance", |b| {
        b.iter(|| rk4((1.0, 0.0, 100.0), (f0, black_box(wn)), 0.01, 100_000))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
