//! The `#[system]` procedural macro of resonance and the `args!` by-name closures.
//!
//! This crate is only the entry point: the parsing, checks and code generation are the
//! library `resonance-macros-impl`. Use both through the `resonance` crate
//! (`#[resonance::system]`, `resonance::args!`), whose documentation shows them.

use proc_macro::TokenStream;

/// Turns an inline module of constants, coordinates, speeds and plain functions into a
/// compiled system struct whose functions' parameters bind by name.
///
/// See `resonance::system` (the attribute's documentation in the `resonance` crate) and
/// the guide's chapter on the macro.
#[proc_macro_attribute]
pub fn system(attr: TokenStream, item: TokenStream) -> TokenStream {
    resonance_macros_impl::system(attr.into(), item.into()).into()
}

/// A closure whose parameter names say what it reads: `args!(|m, k| (m, 0.0, k))` is
/// `by_name(["m", "k"], |[m, k]| (m, 0.0, k))`; a drawing lists the canvas after a `;`.
#[proc_macro]
pub fn args(input: TokenStream) -> TokenStream {
    resonance_macros_impl::args(input.into()).into()
}
