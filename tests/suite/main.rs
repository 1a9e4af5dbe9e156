//! The integration tests of `resonance`: one binary, a module per capability, each driving
//! the public API as a user's crate would. The independent references they check against
//! (a fixed-step RK4, the reference systems, error measures) live in the unpublished
//! `resonance-testing` crate, shared with the benchmarks.

#[cfg(feature = "plot")]
mod animation;
mod chain;
#[cfg(feature = "cli")]
mod cli;
mod derived;
mod dogfood;
mod energies;
mod forced;
#[cfg(feature = "model-files")]
mod generated_crate;
mod linear_free_response;
mod measured;
mod modal;
#[cfg(feature = "model-files")]
mod model_files;
mod model_proptest;
mod nonlinear;
mod notebook;
mod one_model;
#[cfg(feature = "plot")]
mod plots;
mod system_macro;
mod system_model;
mod systems;
