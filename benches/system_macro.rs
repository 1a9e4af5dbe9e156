//! What a `#[system]` costs at run time, against the same-run baselines:
//!
//! - one right-hand-side evaluation of a macro-built 5-link pendulum against the same
//!   function body hand-written as an `OdeProblem` that reads the state directly, both
//!   called through the core's right-hand-side interface (`OdeProblem::rhs`);
//! - the clock pendulum's 10 s run (5 degrees, joint friction mu = 0.1) as a macro system
//!   (equations on `f64`, and the built-in's, generic over dual numbers) against the same
//!   clock built by hand on the dynamic API.
//!
//! `cargo bench -p resonance-benches --bench system_macro -- --warm-up-time 1 --measurement-time 3`
//!
//! Wall times are noisy on a shared machine; for instruction counts, run the bench binary
//! under `valgrind --tool=callgrind` with `RHS_COUNT=macro:N` or `RHS_COUNT=hand:N` (N
//! evaluations and nothing else) and take the difference between two N.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use resonance::nonlinear::OdeProblem;
use resonance::prelude::*;

/// The derivatives of a chain of five links of length `l` with a point mass `m` at the
/// end of each, under gravity `g`: M(theta) alpha = f(theta, omega), solved by Gaussian
/// elimination (M is symmetric positive definite).
// Index loops read as the formulas of the elimination.
#[allow(clippy::needless_range_loop)]
fn five_link(g: f64, m: f64, l: f64, theta: [f64; 5], omega: [f64; 5]) -> [f64; 10] {
    const N: usize = 5;
    let mut mass = [[0.0; N]; N];
    let mut f = [0.0; N];
    for i in 0..N {
        for j in 0..N {
            let below = (N - i.max(j)) as f64 * m;
            let d = theta[i] - theta[j];
            mass[i][j] = below * l * l * d.cos();
            f[i] -= below * l * l * d.sin() * omega[j] * omega[j];
        }
        f[i] -= (N - i) as f64 * m * g * l * theta[i].sin();
    }
    for k in 0..N {
        for i in k + 1..N {
            let factor = mass[i][k] / mass[k][k];
            for j in k..N {
                mass[i][j] -= factor * mass[k][j];
            }
            f[i] -= factor * f[k];
        }
    }
    let mut out = [0.0; 2 * N];
    out[..N].copy_from_slice(&omega);
    for i in (0..N).rev() {
        let mut s = f[i];
        for j in i + 1..N {
            s -= mass[i][j] * out[N + j];
        }
        out[N + i] = s / mass[i][i];
    }
    out
}

#[resonance::system]
mod chain {
    #[constant(unit = "m/s^2")]
    const g: f64 = 9.81;
    #[constant(unit = "kg")]
    const m: f64 = 0.5;
    #[constant(unit = "m")]
    const l: f64 = 0.2;
    #[coordinate(unit = "rad", speed = w1)]
    const q1: f64 = 0.5;
    #[coordinate(unit = "rad", speed = w2)]
    const q2: f64 = 0.4;
    #[coordinate(unit = "rad", speed = w3)]
    const q3: f64 = 0.3;
    #[coordinate(unit = "rad", speed = w4)]
    const q4: f64 = 0.2;
    #[coordinate(unit = "rad", speed = w5)]
    const q5: f64 = 0.1;
    #[speed]
    const w1: f64 = 0.0;
    #[speed]
    const w2: f64 = 0.0;
    #[speed]
    const w3: f64 = 0.0;
    #[speed]
    const w4: f64 = 0.0;
    #[speed]
    const w5: f64 = 0.0;

    #[equations]
    #[allow(clippy::too_many_arguments)]
    fn equations(
        g: f64,
        m: f64,
        l: f64,
        q1: f64,
        q2: f64,
        q3: f64,
        q4: f64,
        q5: f64,
        w1: f64,
        w2: f64,
        w3: f64,
        w4: f64,
        w5: f64,
    ) -> [f64; 10] {
        super::five_link(g, m, l, [q1, q2, q3, q4, q5], [w1, w2, w3, w4, w5])
    }
}

/// The same body, hand-written against the interface: constants in fields, the state read
/// by index.
struct HandWritten {
    g: f64,
    m: f64,
    l: f64,
}

impl OdeProblem for HandWritten {
    fn dim(&self) -> usize {
        10
    }
    fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
        let theta = [y[0], y[1], y[2], y[3], y[4]];
        let omega = [y[5], y[6], y[7], y[8], y[9]];
        dy.copy_from_slice(&five_link(self.g, self.m, self.l, theta, omega));
    }
}

#[path = "../tests/common/clock_system.rs"]
mod clock_system;
use clock_system::clock;
#[path = "../tests/common/clock_dynamic.rs"]
mod clock_dynamic;

/// `RHS_COUNT=macro:N` or `hand:N`: N evaluations of one right-hand side, for callgrind.
fn count_only() -> bool {
    let Ok(spec) = std::env::var("RHS_COUNT") else {
        return false;
    };
    let (which, n) = spec.split_once(':').expect("RHS_COUNT=macro:N or hand:N");
    let n: usize = n.parse().expect("N is a count");
    let sys = chain::Chain::default();
    let made = sys.right_hand_side().unwrap();
    let hand = HandWritten {
        g: 9.81,
        m: 0.5,
        l: 0.2,
    };
    let problem: &dyn OdeProblem = if which == "macro" { &made } else { &hand };
    let mut y = [0.5, 0.4, 0.3, 0.2, 0.1, 0.3, -0.2, 0.1, 0.4, -0.5];
    let mut dy = [0.0; 10];
    for _ in 0..n {
        problem.rhs(0.0, black_box(&y), &mut dy);
        y[9] = black_box(dy[9]).clamp(-1.0, 1.0);
    }
    println!("{which} {n}: {:?}", dy[9]);
    true
}

fn bench(c: &mut Criterion) {
    if count_only() {
        return;
    }
    let sys = chain::Chain::default();
    let made = sys.right_hand_side().unwrap();
    let hand = HandWritten {
        g: 9.81,
        m: 0.5,
        l: 0.2,
    };
    let y = [0.5, 0.4, 0.3, 0.2, 0.1, 0.3, -0.2, 0.1, 0.4, -0.5];
    let (mut a, mut b) = ([0.0; 10], [0.0; 10]);
    made.rhs(0.0, &y, &mut a);
    hand.rhs(0.0, &y, &mut b);
    assert_eq!(a, b, "the two evaluate the same body");
    c.bench_function("five_link_rhs_macro", |bench| {
        bench.iter(|| made.rhs(0.0, black_box(&y), &mut a))
    });
    c.bench_function("five_link_rhs_hand_written_baseline", |bench| {
        bench.iter(|| hand.rhs(0.0, black_box(&y), &mut b))
    });

    let mut made = clock::ClockPendulumSystem::default();
    made.set_angle(5.0_f64.to_radians()).unwrap();
    made.set_coeff_of_friction(0.1).unwrap();
    let mut built_in = resonance::systems::nonlinear_clock_pendulum();
    built_in
        .set_coordinate("angle", 5.0_f64.to_radians())
        .unwrap();
    built_in.set_constant("coeff_of_friction", 0.1).unwrap();
    let mut dynamic = clock_dynamic::hand_written().unwrap();
    dynamic
        .set_coordinate("angle", 5.0_f64.to_radians())
        .unwrap();
    dynamic.set_constant("coeff_of_friction", 0.1).unwrap();
    assert_eq!(
        made.free_response(10.0).unwrap().column("angle").unwrap(),
        dynamic
            .free_response(10.0)
            .unwrap()
            .column("angle")
            .unwrap()
    );
    c.bench_function("clock_10s_macro", |bench| {
        bench.iter(|| made.free_response(10.0).unwrap())
    });
    assert_eq!(
        built_in
            .free_response(10.0)
            .unwrap()
            .column("angle")
            .unwrap(),
        dynamic
            .free_response(10.0)
            .unwrap()
            .column("angle")
            .unwrap()
    );
    c.bench_function("clock_10s_builtin_generic_macro", |bench| {
        bench.iter(|| built_in.free_response(10.0).unwrap())
    });
    c.bench_function("clock_10s_dynamic_baseline", |bench| {
        bench.iter(|| dynamic.free_response(10.0).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
