//! Many-DoF free responses, 10 s at 100 Hz, of the fixed-free chain (1 kg, 1000 N/m,
//! C = 0.01 K, tip displaced): (a) proportional damping, (b) plus a 10 N s/m tip damper.
//! Each size beside a same-run baseline, the blocked readout small systems use (64
//! readout matrices), which the automatic route replaces past its memory budget; the
//! building checks that small systems keep that route.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use resonance_core::linear::exact::Strategy;
use resonance_core::linear::free_response_with;
use resonance_core::systems::four_story_building;
use resonance_core::Sampling;
use resonance_testing::chain;

fn bench(c: &mut Criterion) {
    let sampling = Sampling::until(10.0);
    let mut group = c.benchmark_group("chain");
    group.sample_size(10);
    for n in [50, 100] {
        for (case, c_tip) in [("a", 0.0), ("b", 10.0)] {
            let sys = chain(n, 0.01, c_tip);
            for (route, strategy) in [
                ("automatic", Strategy::Automatic),
                ("blocked", Strategy::Blocked),
            ] {
                group.bench_with_input(
                    BenchmarkId::new(format!("{case}/{route}"), n),
                    &strategy,
                    |b, &s| b.iter(|| free_response_with(&sys, sampling, s).unwrap()),
                );
            }
        }
    }
    let building = four_story_building();
    for (route, strategy) in [
        ("automatic", Strategy::Automatic),
        ("blocked", Strategy::Blocked),
        ("stepped", Strategy::Stepped),
    ] {
        group.bench_function(format!("building/{route}/1000s"), |b| {
            b.iter(|| free_response_with(&building, Sampling::until(1000.0), strategy).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
