//! resonance: learn and do mechanical vibrations.
//!
//! This facade re-exports the workspace crates; most users only need the [`prelude`].

pub use resonance_core as core;
pub use resonance_sym as sym;

pub use resonance_core::*;

/// The names a typical program needs.
pub mod prelude {
    pub use resonance_core::prelude::*;
}

// issue 3: the README's examples run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
