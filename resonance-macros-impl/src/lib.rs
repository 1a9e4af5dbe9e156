//! The `#[system]` macro of resonance as an ordinary library, so that its unit tests and
//! expansion benchmarks call it directly (as `serde_derive_internals` is for serde);
//! `resonance-macros` is only its entry point.
//!
//! A `#[system]` module goes through four steps, each in its own module:
//!
//! 1. [`parse`]: the module's items become a [`model::Definition`] (constants,
//!    coordinates, speeds and functions with their roles), with the helper attributes
//!    stripped and the `const` declarations taken out;
//! 2. [`validate`]: the naming rules of [`resonance_sym::names`], every parameter name
//!    bound to a declared name, the roles' return shapes and the one set of equations;
//! 3. [`expand`]: the system struct, its accessors and its `Default`, on the core's model;
//!    in the energies form (`#[kinetic]`, `#[potential]`, ...), [`mod@derive`] first reads the
//!    energies' bodies ([`energies`]) and derives and emits the equations of motion;
//! 4. every error is collected ([`errors::Errors`]) and reported together, spanned on the
//!    user's token, beside the expanded module, so no follow-on errors appear.
//!
//! [`mod@args`] is the by-name closure macro of the dynamic API.
//!
//! ```
//! let item = quote::quote! {
//!     mod spring {
//!         #[constant(unit = "N/m")] const k: f64 = 100.0;
//!         #[constant(unit = "kg")] const m: f64 = 1.0;
//!         #[coordinate(unit = "m", speed = v)] const x: f64 = 0.1;
//!         #[speed] const v: f64 = 0.0;
//!         #[canonical_coefficients]
//!         fn coefficients(k: f64, m: f64) -> (f64, f64, f64) { (m, 0.0, k) }
//!     }
//! };
//! let expanded = resonance_macros_impl::system(Default::default(), item).to_string();
//! assert!(expanded.contains("pub struct Spring"));
//! assert!(!expanded.contains("compile_error"));
//! ```

pub mod args;
mod case;
pub mod derive;
mod derived_code;
pub mod energies;
pub mod errors;
pub mod expand;
pub mod generic;
pub mod model;
pub mod options;
pub mod parse;
mod shapes;
pub mod validate;

use proc_macro2::TokenStream;

/// Expands `#[system(attr)] item`: the module with its system struct, and every error
/// found, spanned on the user's tokens.
pub fn system(attr: TokenStream, item: TokenStream) -> TokenStream {
    let mut errors = errors::Errors::default();
    let options = options::Options::parse(attr, &mut errors);
    let module = match syn::parse2::<syn::ItemMod>(item) {
        Ok(m) => m,
        Err(e) => {
            errors.push(syn::Error::new(
                e.span(),
                "#[system] goes on an inline module: `#[system] mod name { ... }`",
            ));
            return errors.into_compile_errors();
        }
    };
    let Some(parsed) = parse::parse(module, &mut errors) else {
        return errors.into_compile_errors();
    };
    let mut checked = validate::validate(&parsed.definition, &mut errors);
    if errors.is_empty() && derive::is_energies(&parsed.definition) {
        checked.derived = derive::derive(&parsed.definition, &checked, &mut errors);
    }
    let mut out = expand::expand(&options, parsed, &checked, errors.is_empty());
    out.extend(errors.into_compile_errors());
    out
}

/// Expands `args!(|a, b| body)`: see [`mod@args`].
pub fn args(input: TokenStream) -> TokenStream {
    match syn::parse2::<args::ByNameClosure>(input) {
        Ok(closure) => closure.expand(&syn::parse_quote!(::resonance)),
        Err(e) => e.to_compile_error(),
    }
}
