//! Lagrange's method on the n-link pendulum (absolute angles, point masses m_i at the
//! joints, lengths l_i): parse the energies, derive M(q) q'' = f, and linearize about the
//! hanging equilibrium. Baselines in the same run: the derivation alone, and the textbook
//! route written with the engine's calculus (momenta, their total time derivatives, then
//! M = ∂E/∂q̈ and f = −E at q̈ = 0, no linearization).
//!
//! SymPy's LagrangesMethod + linearize on this machine: 0.30 s (n = 2), 3.8 s (n = 5),
//! 30.7 s (n = 10), over 120 s (n = 20).

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use resonance_sym::{dt_all, jacobian, Expr, Lagrange, Scope};
use resonance_testing::n_link_pendulum as chain;

fn derive(s: &Scope, t: &str, v: &str) -> resonance_sym::EquationsOfMotion {
    let mut lm = Lagrange::new(s).unwrap();
    lm.kinetic_energy(t).unwrap().potential_energy(v).unwrap();
    lm.equations_of_motion().unwrap()
}

/// The textbook route: E_k = d/dt ∂L/∂q̇_k − ∂L/∂q_k, M = ∂E/∂q̈, f = −E(q̈ = 0).
fn textbook(s: &Scope, t: &str, v: &str, n: usize) -> (Vec<Vec<Expr>>, Vec<Expr>) {
    let lagrangian = s.parse(t).unwrap() - s.parse(v).unwrap();
    let q: Vec<Expr> = (1..=n)
        .map(|i| s.get(&format!("q{i}")).unwrap().clone())
        .collect();
    let u: Vec<Expr> = q.iter().map(|q| q.dt().unwrap()).collect();
    let a: Vec<Expr> = u.iter().map(|u| u.dt().unwrap()).collect();
    let momenta = lagrangian.gradient(&u).unwrap();
    let dp = dt_all(&momenta).unwrap();
    let e: Vec<Expr> = dp
        .iter()
        .zip(&q)
        .map(|(d, q)| d - lagrangian.diff(q).unwrap())
        .collect();
    let mass = jacobian(&e, &a).unwrap();
    let rest: Vec<(Expr, Expr)> = a.iter().map(|a| (a.clone(), Expr::int(0))).collect();
    let forcing = e.iter().map(|e| -e.subs(&rest)).collect();
    (mass, forcing)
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
        if n <= 20 {
            group.bench_with_input(BenchmarkId::new("textbook route", n), &n, |b, _| {
                b.iter(|| black_box(textbook(&s, &t, &v, n)))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, n_link);
criterion_main!(benches);
