//! What emitted code buys at run time: one right-hand-side evaluation of the 10-link
//! pendulum (`n_link_pendulum(10)`: M and f evaluated, M v' = f solved) as the Rust that
//! `RustSource` emits (benches/generated/ten_link.rs, checked against today's emitter by
//! tests/suite/generated_crate.rs) against the same equations compiled at run time into a
//! `Program` (evaluated, then solved by nalgebra's LU), and against the derived system's
//! own right-hand side (`LagrangianSystem`: the `Program` behind the core's solver
//! interface), all in the same run.
//!
//! `cargo bench -p resonance-benches --bench emitted_rhs -- --warm-up-time 1 --measurement-time 3`
//!
//! For instruction counts on a loaded machine, run the bench binary under
//! `valgrind --tool=callgrind` with `RHS_COUNT=emitted:N`, `program:N` or `system:N` (N
//! evaluations and nothing else) and take the difference between two N.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use resonance::model_file::{n_link_pendulum, ModelFile};
use resonance::nonlinear::OdeProblem;
use resonance::prelude::*;
use resonance::sym::Program;

/// The emitted 10-link pendulum.
#[allow(dead_code)]
mod ten_link {
    include!("generated/ten_link.rs");
}

const N: usize = 10;

/// The three sides, built from the same model file.
struct Sides {
    p: [f64; 2 * N + 1],
    q: [f64; N],
    u: [f64; N],
    program: Program,
    inputs: Vec<f64>,
    system: LagrangianSystem,
}

impl Sides {
    fn new() -> Sides {
        let model = ModelFile::parse(&n_link_pendulum(N).unwrap(), "10-link.toml").unwrap();
        let eom = model.equations_of_motion();
        let mut vars: Vec<Expr> = eom.constants().to_vec();
        vars.extend(eom.coordinates().iter().cloned());
        vars.extend(eom.speeds().iter().cloned());
        vars.push(Expr::time());
        let mut outputs: Vec<Expr> = eom.mass_matrix().iter().flatten().cloned().collect();
        outputs.extend(eom.forcing().iter().cloned());
        let program = Program::compile(&outputs, &vars).unwrap();
        let p: [f64; 2 * N + 1] = std::array::from_fn(|i| model.constants()[i].value);
        let q: [f64; N] = std::array::from_fn(|i| 0.5 - 0.1 * i as f64);
        let u: [f64; N] = std::array::from_fn(|i| 0.3 * (i as f64).sin());
        let inputs: Vec<f64> = p.iter().chain(&q).chain(&u).copied().chain([0.0]).collect();
        let mut system = model.system().unwrap();
        for i in 0..N {
            system.set_coordinate(&format!("q{}", i + 1), q[i]).unwrap();
            system.set_speed(&format!("u{}", i + 1), u[i]).unwrap();
        }
        Sides {
            p,
            q,
            u,
            program,
            inputs,
            system,
        }
    }

    fn emitted(&self, q: &[f64; N]) -> [f64; 2 * N] {
        ten_link::rhs(&self.p, 0.0, q, &self.u)
    }

    fn program(&mut self, out: &mut [f64], dy: &mut [f64; 2 * N]) {
        self.program.eval(&self.inputs, out).unwrap();
        let m = DMatrix::from_row_slice(N, N, &out[..N * N]);
        let f = DVector::from_column_slice(&out[N * N..]);
        let a = m.lu().solve(&f).unwrap();
        dy[..N].copy_from_slice(&self.u);
        dy[N..].copy_from_slice(a.as_slice());
    }
}

fn bench(c: &mut Criterion) {
    if count_only() {
        return;
    }
    let mut sides = Sides::new();
    // The three compute the same numbers.
    let emitted = sides.emitted(&sides.q);
    let mut out = vec![0.0; N * N + N];
    let mut dy = [0.0; 2 * N];
    sides.program(&mut out, &mut dy);
    let core = sides.system.derivatives(0.0).unwrap();
    for i in 0..2 * N {
        assert!((emitted[i] - dy[i]).abs() <= 1e-12 * dy[i].abs().max(1.0));
        assert!((emitted[i] - core[i]).abs() <= 1e-12 * core[i].abs().max(1.0));
    }
    let rhs = sides.system.right_hand_side().unwrap();
    let y: Vec<f64> = sides.q.iter().chain(&sides.u).copied().collect();
    let mut group = c.benchmark_group("ten_link_rhs");
    group.bench_function("emitted", |b| b.iter(|| sides.emitted(black_box(&sides.q))));
    group.bench_function("lagrangian_system", |b| {
        let mut dy = vec![0.0; 2 * N];
        b.iter(|| rhs.rhs(0.0, black_box(&y), &mut dy))
    });
    drop(rhs);
    group.bench_function("program", |b| b.iter(|| sides.program(&mut out, &mut dy)));
    group.finish();
}

/// `RHS_COUNT=emitted:N`, `program:N` or `system:N`: N evaluations, for callgrind.
fn count_only() -> bool {
    let Ok(spec) = std::env::var("RHS_COUNT") else {
        return false;
    };
    let (which, n) = spec
        .split_once(':')
        .expect("RHS_COUNT=emitted:N, program:N or system:N");
    let n: usize = n.parse().expect("N is a count");
    let mut sides = Sides::new();
    let mut out = vec![0.0; N * N + N];
    let mut dy = [0.0; 2 * N];
    match which {
        "emitted" => {
            for _ in 0..n {
                dy = sides.emitted(black_box(&sides.q));
            }
        }
        "program" => {
            for _ in 0..n {
                sides.program(&mut out, &mut dy);
            }
        }
        _ => {
            let rhs = sides.system.right_hand_side().unwrap();
            let y: Vec<f64> = sides.q.iter().chain(&sides.u).copied().collect();
            for _ in 0..n {
                rhs.rhs(0.0, black_box(&y), &mut dy);
            }
        }
    }
    println!("{which} {n}: {:?}", dy[2 * N - 1]);
    true
}

criterion_group!(benches, bench);
criterion_main!(benches);
