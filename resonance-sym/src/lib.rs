//! `resonance-sym`: the symbolic side of resonance.
//!
//! For now it holds the naming rules shared by the whole project ([`names`]); the
//! symbolic engine and Lagrange's method grow here in their own modules. The crate is pure
//! Rust and light, because the `#[system]` macro depends on it and every user compiles it.

pub mod error;
pub mod names;

pub use error::Error;
