//! The options of `#[system(...)]`: `name = "..."` (the struct's name, also its printed
//! type name) and `crate = path` (where the resonance crate is, for code inside it).

use proc_macro2::TokenStream;
use syn::parse::Parser;

use crate::errors::Errors;

/// What `#[system(...)]` was given.
pub struct Options {
    /// The struct's name, when it is not the module's in UpperCamelCase.
    pub name: Option<syn::Ident>,
    /// The path every generated name goes through: `::resonance` unless `crate = ...`.
    pub krate: syn::Path,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            name: None,
            krate: syn::parse_quote!(::resonance),
        }
    }
}

impl Options {
    /// Reads the options, reporting unknown ones; what cannot be read keeps its default.
    pub fn parse(attr: TokenStream, errors: &mut Errors) -> Self {
        let mut options = Options::default();
        let parser = syn::meta::parser(|meta| {
            if meta.path.is_ident("name") {
                let s: syn::LitStr = meta.value()?.parse()?;
                match syn::parse_str::<syn::Ident>(&s.value()) {
                    Ok(mut ident) => {
                        ident.set_span(s.span());
                        options.name = Some(ident);
                    }
                    Err(_) => errors.at(
                        s.span(),
                        format!(
                            "the system's name '{}' is not a Rust type name: write it in UpperCamelCase letters, digits and underscores, e.g. name = \"MassSpringDamper\"",
                            s.value()
                        ),
                    ),
                }
                Ok(())
            } else if meta.path.is_ident("crate") {
                options.krate = meta.value()?.parse()?;
                Ok(())
            } else {
                Err(meta.error(format!(
                    "unknown #[system] option '{}'; the options are: name = \"TypeName\", crate = path",
                    path_text(&meta.path)
                )))
            }
        });
        if let Err(e) = parser.parse2(attr) {
            errors.push(e);
        }
        options
    }

    /// The hidden path of the generated code: `<crate>::__private`.
    pub fn private(&self) -> TokenStream {
        let krate = &self.krate;
        quote::quote!(#krate::__private)
    }
}

/// A path as the user wrote it, for messages.
pub fn path_text(path: &syn::Path) -> String {
    path.segments
        .iter()
        .map(|s| s.ident.to_string())
        .collect::<Vec<_>>()
        .join("::")
}
