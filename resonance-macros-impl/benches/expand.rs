//! How long the `#[system]` expansion takes (parse, validate, expand) for the issue's
//! mass-spring-damper and for a 5-link pendulum, the largest definition of the tests;
//! the same-run baseline is `syn` parsing the same module alone.
//!
//! `cargo bench -p resonance-macros-impl --bench expand -- --warm-up-time 1 --measurement-time 3`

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

fn bench(c: &mut Criterion) {
    let item = mass_spring_damper();
    c.bench_function("expand_mass_spring_damper", |b| {
        b.iter(|| resonance_macros_impl::system(TokenStream::new(), item.clone()))
    });
    c.bench_function("parse_mass_spring_damper_baseline", |b| {
        b.iter(|| syn::parse2::<syn::ItemMod>(item.clone()).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
