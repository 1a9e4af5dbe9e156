//! Benchmarks of the symbolic engine: building and differentiating the n-link pendulum's
//! energy, and evaluating a 10-link right-hand-side-sized vector compiled vs tree-walked.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use resonance_sym::{Expr, Program};

struct Chain {
    masses: Vec<Expr>,
    lengths: Vec<Expr>,
    g: Expr,
    q: Vec<Expr>,
    u: Vec<Expr>,
    a: Vec<Expr>,
}

fn chain(n: usize) -> Chain {
    let name = |p: &str, i: usize| format!("{p}{i}");
    let q: Vec<Expr> = (1..=n)
        .map(|i| Expr::coordinate(&name("q", i)).unwrap())
        .collect();
    let u: Vec<Expr> = q.iter().map(|q| q.dt().unwrap()).collect();
    let a: Vec<Expr> = u.iter().map(|u| u.dt().unwrap()).collect();
    Chain {
        masses: (1..=n)
            .map(|i| Expr::constant(&name("m", i)).unwrap())
            .collect(),
        lengths: (1..=n)
            .map(|i| Expr::constant(&name("l", i)).unwrap())
            .collect(),
        g: Expr::constant("g").unwrap(),
        q,
        u,
        a,
    }
}

/// Kinetic and potential energy of the n-link planar pendulum (point masses at the joints).
fn energies(c: &Chain) -> (Expr, Expr) {
    let (mut x, mut y) = (Expr::int(0), Expr::int(0));
    let (mut t, mut v) = (Vec::new(), Vec::new());
    for i in 0..c.q.len() {
        x = x + &c.lengths[i] * c.q[i].sin();
        y = y - &c.lengths[i] * c.q[i].cos();
        let vx = x.dt().unwrap();
        let vy = y.dt().unwrap();
        t.push(&c.masses[i] * (vx.pow(2) + vy.pow(2)) / 2);
        v.push(&c.masses[i] * &c.g * &y);
    }
    (Expr::sum(t), Expr::sum(v))
}

/// What Lagrange's method differentiates: ∂T/∂q_k and d/dt ∂T/∂u_k for every k.
fn differentiate(c: &Chain, t: &Expr) -> Vec<Expr> {
    let mut out: Vec<Expr> = c.q.iter().map(|q| t.diff(q).unwrap()).collect();
    let momenta: Vec<Expr> = c.u.iter().map(|u| t.diff(u).unwrap()).collect();
    out.extend(resonance_sym::dt_all(&momenta).unwrap());
    out
}

fn build_and_differentiate(cr: &mut Criterion) {
    let mut group = cr.benchmark_group("n-link kinetic energy: build + d/dq + d/dt d/du");
    group.sample_size(10);
    for n in [5usize, 10, 20, 50] {
        let c = chain(n);
        let (t, _) = energies(&c);
        let d = differentiate(&c, &t);
        let nodes: usize = Expr::sum(d.iter().cloned()).dag_size();
        eprintln!(
            "n = {n}: kinetic energy {} DAG nodes, the {} derivatives {} DAG nodes together",
            t.dag_size(),
            d.len(),
            nodes
        );
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                let (t, _) = energies(&c);
                black_box(differentiate(&c, &t))
            })
        });
    }
    group.finish();
}

fn evaluate(cr: &mut Criterion) {
    let n = 10;
    let c = chain(n);
    let (t, v) = energies(&c);
    let l = &t - &v;
    // What the right-hand side of M(q) q'' = f(q, q') evaluates at each step: the mass
    // matrix (upper triangle, 55 entries) and the forcing f = -(d/dt ∂L/∂u − ∂L/∂q) at
    // q'' = 0 (10 entries).
    let momenta: Vec<Expr> = c.u.iter().map(|u| l.diff(u).unwrap()).collect();
    let rates = resonance_sym::dt_all(&momenta).unwrap();
    let at_rest: Vec<(Expr, Expr)> = c.a.iter().map(|a| (a.clone(), Expr::int(0))).collect();
    let mut eom: Vec<Expr> = Vec::new();
    for (i, p) in momenta.iter().enumerate() {
        for u in &c.u[i..] {
            eom.push(p.diff(u).unwrap());
        }
    }
    for (rate, q) in rates.iter().zip(&c.q) {
        eom.push(-(rate - l.diff(q).unwrap()).subs(&at_rest));
    }
    let mut inputs: Vec<Expr> = Vec::new();
    inputs.extend(c.masses.iter().cloned());
    inputs.extend(c.lengths.iter().cloned());
    inputs.push(c.g.clone());
    inputs.extend(c.q.iter().cloned());
    inputs.extend(c.u.iter().cloned());
    let values: Vec<f64> = (0..inputs.len())
        .map(|i| 0.3 + 0.7 * ((i * 37 % 11) as f64) / 11.0)
        .collect();
    let mut program = Program::compile(&eom, &inputs).unwrap();
    eprintln!(
        "10-link right-hand side (mass matrix + forcing): {} outputs, {} DAG nodes, {} instructions",
        eom.len(),
        Expr::sum(eom.iter().cloned()).dag_size(),
        program.n_instructions()
    );
    let mut out = vec![0.0; eom.len()];
    let mut group = cr.benchmark_group("10-link right-hand side, one evaluation");
    group.bench_function("compiled program", |b| {
        b.iter(|| {
            program.eval(black_box(&values), &mut out).unwrap();
            black_box(out[0])
        })
    });
    group.bench_function("tree walk", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for e in &eom {
                s += e.eval(&inputs, black_box(&values)).unwrap();
            }
            black_box(s)
        })
    });
    let points = 1000;
    let batch_in: Vec<f64> = (0..points).flat_map(|_| values.iter().copied()).collect();
    let mut batch_out = vec![0.0; points * eom.len()];
    group.bench_function("compiled program, batch of 1000 (per batch)", |b| {
        b.iter(|| {
            program
                .eval_batch(black_box(&batch_in), &mut batch_out)
                .unwrap();
            black_box(batch_out[0])
        })
    });
    group.bench_function("compile", |b| {
        b.iter(|| black_box(Program::compile(&eom, &inputs).unwrap().n_instructions()))
    });
    group.finish();
}

criterion_group!(benches, build_and_differentiate, evaluate);
criterion_main!(benches);
