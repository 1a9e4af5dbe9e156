//! How long the `#[system]` expansion takes (parse, validate, expand) for the issue's
//! mass-spring-damper, and in the energies form (bodies read, equations derived and
//! emitted) for the double pendulum and the 5- and 20-link pendulums; the same-run
//! baseline is `syn` parsing the same module alone.
//!
//! `cargo bench -p resonance-benches --bench expand -- --warm-up-time 1 --measurement-time 3`
//!
//! The macro as a student's default build runs it (unoptimized): the same command with
//! `CARGO_PROFILE_BENCH_OPT_LEVEL=0`.

use criterion::{criterion_group, criterion_main, Criterion};
use proc_macro2::TokenStream;
use quote::quote;

fn mass_spring_damper() -> TokenStream {
    quote! {
        mod mass_spring_damper {
            /// Mass of the block.
            #[constant(unit = "kg")] const mass: f64 = 1.0;
            #[constant(unit = "kg/s")] const damping: f64 = 0.0;
            #[constant(unit = "N/m")] const stiffness: f64 = 100.0;
            #[coordinate(unit = "m", speed = velocity)] const position: f64 = 0.0;
            #[speed(unit = "m/s")] const velocity: f64 = 0.0;
            #[canonical_coefficients]
            fn coefficients(stiffness: f64, mass: f64, damping: f64) -> (f64, f64, f64) {
                (mass, damping, stiffness)
            }
            #[measurement(unit = "J")]
            fn kinetic_energy(mass: f64, velocity: f64) -> f64 { 0.5 * mass * velocity * velocity }
        }
    }
}

/// The n-link pendulum (equal links, absolute angles) written from its energies.
fn chain(n: usize) -> TokenStream {
    let mut items = String::new();
    let (mut params, mut angles) = (Vec::new(), Vec::new());
    let (mut kinetic, mut potential) = (String::new(), String::new());
    for i in 1..=n {
        items.push_str(&format!(
            "#[coordinate(unit = \"rad\", speed = u{i})] const q{i}: f64 = 0.0;\n\
             #[speed(unit = \"rad/s\")] const u{i}: f64 = 0.0;\n"
        ));
        params.push(format!("q{i}: f64, u{i}: f64"));
        angles.push(format!("q{i}: f64"));
        let previous = if i == 1 {
            ("0.0".to_string(), "0.0".to_string())
        } else {
            (format!("x{}", i - 1), format!("y{}", i - 1))
        };
        kinetic.push_str(&format!(
            "let x{i} = {} + l * q{i}.cos() * u{i};\nlet y{i} = {} + l * q{i}.sin() * u{i};\nlet t = t + x{i} * x{i} + y{i} * y{i};\n",
            previous.0, previous.1
        ));
        let h = if i == 1 {
            "0.0".to_string()
        } else {
            format!("h{}", i - 1)
        };
        potential.push_str(&format!(
            "let h{i} = {h} - l * q{i}.cos();\nlet v = v + h{i};\n"
        ));
    }
    let (params, angles) = (params.join(", "), angles.join(", "));
    let source = format!(
        "mod chain {{\n\
         #[constant(unit = \"kg\")] const m: f64 = 1.0;\n\
         #[constant(unit = \"m\")] const l: f64 = 1.0;\n\
         #[constant(unit = \"m/s^2\")] const g: f64 = 9.81;\n\
         {items}\n\
         #[kinetic] fn kinetic_energy(m: f64, l: f64, {params}) -> f64 {{ let t = 0.0; {kinetic} m * t / 2.0 }}\n\
         #[potential] fn potential_energy(m: f64, g: f64, l: f64, {angles}) -> f64 {{ let v = 0.0; {potential} m * g * v }}\n\
         }}"
    );
    source.parse().expect("the chain's source lexes")
}

fn bench(c: &mut Criterion) {
    let item = mass_spring_damper();
    c.bench_function("expand_mass_spring_damper", |b| {
        b.iter(|| resonance_macros_impl::system(TokenStream::new(), item.clone()))
    });
    c.bench_function("parse_mass_spring_damper_baseline", |b| {
        b.iter(|| syn::parse2::<syn::ItemMod>(item.clone()).unwrap())
    });
}

fn energies(c: &mut Criterion) {
    let mut group = c.benchmark_group("energies");
    group.sample_size(10);
    for (name, n) in [("double_pendulum", 2), ("5_link", 5), ("20_link", 20)] {
        let item = chain(n);
        let out = resonance_macros_impl::system(TokenStream::new(), item.clone()).to_string();
        assert!(!out.contains("compile_error"), "{name}: {out}");
        group.bench_function(format!("expand_{name}"), |b| {
            b.iter(|| resonance_macros_impl::system(TokenStream::new(), item.clone()))
        });
        group.bench_function(format!("parse_{name}_baseline"), |b| {
            b.iter(|| syn::parse2::<syn::ItemMod>(item.clone()).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench, energies);
criterion_main!(benches);
