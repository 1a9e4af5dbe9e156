//! 301 frames of the mass-spring-damper at 640x480 (10 s at 30 fps) written as an
//! animated GIF and as the HTML player, beside a same-run baseline: the same 301 frames
//! written as separate PNG files with the picture renderer (`Canvas::save`). Prints the
//! GIF and HTML sizes once.
//!
//! `cargo bench -p resonance-benches --bench animation -- --warm-up-time 1 --measurement-time 3`

use criterion::{criterion_group, criterion_main, Criterion};
use resonance_core::prelude::*;

fn bench(c: &mut Criterion) {
    let mut sys = resonance_core::systems::mass_spring_damper();
    sys.set_constant("damping", 0.5).unwrap();
    sys.set_coordinate("position", 0.1).unwrap();
    let trajectory = sys.free_response(10.0).unwrap();
    let animation = sys
        .animate_configuration(&trajectory, 30.0)
        .unwrap()
        .size(640, 480);
    assert_eq!(animation.len(), 301);
    let dir =
        std::env::temp_dir().join(format!("resonance-bench-animation-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let gif = animation.to_gif().unwrap();
    let html = animation.to_html().unwrap();
    println!(
        "301 frames at 640x480: GIF {:.2} MB, HTML {:.2} MB",
        gif.len() as f64 / 1e6,
        html.len() as f64 / 1e6
    );

    let mut group = c.benchmark_group("animation");
    group.sample_size(10);
    group.bench_function("msd/301x640x480/png_files_baseline", |b| {
        b.iter(|| {
            for i in 0..animation.len() {
                animation
                    .frame(i)
                    .unwrap()
                    .save(dir.join(format!("frame{i:03}.png")))
                    .unwrap();
            }
        })
    });
    group.bench_function("msd/301x640x480/gif", |b| {
        b.iter(|| animation.save(dir.join("msd.gif")).unwrap())
    });
    group.bench_function("msd/301x640x480/html", |b| {
        b.iter(|| animation.save(dir.join("msd.html")).unwrap())
    });
    group.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, bench);
criterion_main!(benches);
