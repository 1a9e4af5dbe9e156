//! The symbolic engine's tests, one binary (a module per concern): linking one test binary
//! instead of nine is most of their build time.

mod common;

mod derivatives;
mod emit;
mod eval;
mod hardening;
mod lagrange;
mod parse;
mod print;
mod robustness;
mod simplify;
