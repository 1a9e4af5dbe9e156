//! The `#[system]` procedural macro of resonance.
//!
//! Empty until its issue: it will turn a student's plain functions or energies into a
//! compiled system struct, using the naming rules of [`resonance_sym::names`].
