//! Lagrange's method on the n-link pendulum (absolute angles, point masses m_i at the
//! joints, lengths l_i): parse the energies, derive M(q) q'' = f, and linearize about the
//! hanging equilibrium. The baseline is the derivation alone.
//!
//! SymPy's LagrangesMethod + linearize on this machine: 0.30 s (n = 2), 3.8 s (n = 5),
//! 30.7 s (n = 10), over 120 s (n = 20).

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use resonance_sym::{Lagrange, Scope};

fn chain(n: usize) -> (Scope, String, String) {
    let mut s = Scope::new();
    s.constant("g").unwrap();
    for i in 1..=n {
        s.constants([format!("m{i}").as_str(), format!("l{i}").as_str()])
            .unwrap();
        s.coordinate_with_speed(&format!("q{i}"), &format!("u{i}"))
            .unwrap();
    }
    let (mut t, mut v) = (Vec::new(), Vec::new());
    for i in 1..=n {
        let vx: Vec<String> = (1..=i).map(|j| format!("l{j}*cos(q{j})*u{j}")).collect();
        let vy: Vec<String> = (1..=i).map(|j| format!("l{j}*sin(q{j})*u{j}")).collect();
        t.push(format!(
            "m{i}*(({})^2 + ({})^2)/2",
            vx.join(" + "),
            vy.join(" + ")
        ));
        let y: Vec<String> = (1..=i).map(|j| format!("l{j}*cos(q{j})")).collect();
        v.push(format!("-m{i}*g*({})", y.join(" + ")));
    }
    (s, t.join(" + "), v.join(" + "))
}

fn derive(s: &Scope, t: &str, v: &str) -> resonance_sym::EquationsOfMotion {
    let mut lm = Lagrange::new(s).unwrap();
    lm.kinetic_energy(t).unwrap().potential_energy(v).unwrap();
    lm.equations_of_motion().unwrap()
}

fn n_link(cr: &mut Criterion) {
    let mut group = cr.benchmark_group("n-link pendulum");
    group.sample_size(10);
    for n in [2usize, 5, 10, 20, 50] {
        let (s, t, v) = chain(n);
        group.bench_with_input(
            BenchmarkId::new("derivation + linearization", n),
            &n,
            |b, _| b.iter(|| black_box(derive(&s, &t, &v).linearize(&[]).unwrap())),
        );
        group.bench_with_input(BenchmarkId::new("derivation only", n), &n, |b, _| {
            b.iter(|| black_box(derive(&s, &t, &v)))
        });
    }
    group.finish();
}

criterion_group!(benches, n_link);
criterion_main!(benches);
