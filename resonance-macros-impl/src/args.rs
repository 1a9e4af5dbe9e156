//! `args!`: a closure whose own parameter names say what it reads, for the dynamic API.
//!
//! `args!(|mass, damping, stiffness| (mass, damping, stiffness))` is
//! `by_name(["mass", "damping", "stiffness"], |[mass, damping, stiffness]| ...)`, written
//! once, so the names and the positions cannot disagree. A drawing closure lists its
//! names before a `;` and the canvas after it: `args!(|theta, l; canvas| ...)` is a
//! `drawing_by_name`. A raw identifier binds its plain name (`r#fn` reads `fn`), and
//! `X__hist` / `X__futr` names compile without lint warnings.

use proc_macro2::TokenStream;
use quote::quote;
use syn::ext::IdentExt;
use syn::parse::{Parse, ParseStream};
use syn::{Expr, Ident, Token};

/// The parsed `args!` input: `move? |names (; canvas)?| body`.
pub struct ByNameClosure {
    movability: Option<Token![move]>,
    names: Vec<Ident>,
    canvas: Option<syn::Pat>,
    body: Expr,
}

impl Parse for ByNameClosure {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let movability = input.parse()?;
        let mut names = Vec::new();
        let mut canvas = None;
        if input.peek(Token![||]) {
            input.parse::<Token![||]>()?;
        } else {
            input.parse::<Token![|]>().map_err(|e| {
                syn::Error::new(
                    e.span(),
                    "args! takes a closure whose parameters are the names it reads: args!(|mass, stiffness| ...), or for a drawing args!(|x, l; canvas| ...)",
                )
            })?;
            loop {
                if input.peek(Token![|]) {
                    input.parse::<Token![|]>()?;
                    break;
                }
                if input.peek(Token![;]) {
                    input.parse::<Token![;]>()?;
                    canvas = Some(syn::Pat::parse_single(input)?);
                    input.parse::<Token![|]>().map_err(|e| {
                        syn::Error::new(
                            e.span(),
                            "after the `;` comes one name for the canvas, then `|`",
                        )
                    })?;
                    break;
                }
                let ident = input.call(Ident::parse_any).map_err(|e| {
                    syn::Error::new(
                        e.span(),
                        "a parameter of args! is a name (of a constant, coordinate, speed, measurement or `time`), without a type or pattern",
                    )
                })?;
                if input.peek(Token![:]) {
                    return Err(input.error(format!(
                        "write the parameter '{ident}' without a type: args! closures take f64 values (drawings take series after the names and the canvas after a `;`)"
                    )));
                }
                names.push(ident);
                if input.peek(Token![,]) {
                    input.parse::<Token![,]>()?;
                }
            }
        }
        let body = input.parse()?;
        // A trailing comma, as rustfmt leaves after a long closure argument.
        input.parse::<Option<Token![,]>>()?;
        Ok(Self {
            movability,
            names,
            canvas,
            body,
        })
    }
}

impl ByNameClosure {
    /// The `ByName` expression, naming the core through `krate`.
    pub fn expand(&self, krate: &syn::Path) -> TokenStream {
        let names: Vec<String> = self.names.iter().map(crate::parse::name_of).collect();
        let idents = &self.names;
        let body = &self.body;
        let movability = &self.movability;
        let call = match &self.canvas {
            None => quote! {
                #krate::__private::by_name([#(#names),*], #movability |[#(#idents),*]| #body)
            },
            Some(canvas) => quote! {
                #krate::__private::drawing_by_name([#(#names),*], #movability |[#(#idents),*], #canvas| #body)
            },
        };
        quote! {{
            #[allow(non_snake_case)]
            let by_name = #call;
            by_name
        }}
    }

    /// The names, as the core will see them.
    pub fn names(&self) -> Vec<String> {
        self.names.iter().map(crate::parse::name_of).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_come_from_the_parameters() {
        let c: ByNameClosure = syn::parse_quote!(|stiffness, r#fn, x__hist| stiffness * r#fn);
        assert_eq!(c.names(), ["stiffness", "fn", "x__hist"]);
        let d: ByNameClosure = syn::parse_quote!(move |theta, l; canvas| canvas.circle(theta, l));
        assert_eq!(d.names(), ["theta", "l"]);
        assert!(d.canvas.is_some() && d.movability.is_some());
        let e: ByNameClosure = syn::parse_quote!(|| 1.0);
        assert!(e.names().is_empty());
        let bad = syn::parse2::<ByNameClosure>(quote!(|m: f64| m));
        assert!(bad
            .err()
            .unwrap()
            .to_string()
            .starts_with("write the parameter 'm' without a type"));
    }
}
