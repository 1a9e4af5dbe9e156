//! Equations written generically over the number type, `fn f<D: DualNum>(x: D, ...)`, so
//! that the system's linearization differentiates them exactly with dual numbers.
//!
//! The user writes the short bound `D: DualNum`; the expansion replaces it with the one the
//! core's `Equations` / `MassMatrixEquations` traits need (`DualNum<Primitive = f64> +
//! Copy`, through the hidden path, so nothing needs importing), and attaches the function
//! through a generated implementation of the trait. The same body then runs on `f64` in
//! simulations and on dual numbers in `linearize`.

use proc_macro2::{Ident, TokenStream, TokenTree};
use quote::{quote, quote_spanned};
use syn::spanned::Spanned;
use syn::{Item, ItemMod, Type};

use crate::errors::Errors;
use crate::model::{Definition, Function, Role};
use crate::shapes;

/// The traits a number type's bound may name; the expansion supplies all of them.
const ALLOWED_BOUNDS: [&str; 3] = ["DualNum", "Copy", "Clone"];

/// Whether `role` may be written over a number type.
fn may_be_generic(role: &Role) -> bool {
    matches!(role, Role::Equations | Role::MassMatrix)
}

/// The number type of a generic function (`D` of `fn f<D: DualNum>`), `None` for a plain
/// `f64` one; reports generics that are not one number type, and generic functions in
/// roles that read plain numbers (their number type is still returned, so that the
/// expansion binds it and no error follows).
pub fn number_type(sig: &syn::Signature, role: &Role, errors: &mut Errors) -> Option<Ident> {
    let generics = &sig.generics;
    if generics.params.is_empty() {
        return None;
    }
    if !may_be_generic(role) {
        errors.at(
            generics.span(),
            format!(
                "the {} `{}` takes plain `f64` values and cannot be generic; only #[equations] and #[mass_matrix_equations] may be written over a number type, `fn {}<D: DualNum>(x: D, ...)`, for an exact linearization",
                role.label(),
                sig.ident,
                sig.ident
            ),
        );
    }
    let usage = format!(
        "the {} `{}` may be generic over one number type: `fn {}<D: DualNum>(x: D, ...)`",
        role.label(),
        sig.ident,
        sig.ident
    );
    let mut found = None;
    for param in &generics.params {
        match param {
            syn::GenericParam::Type(t) if found.is_none() => {
                if let Some(default) = &t.default {
                    errors.at(
                        default.span(),
                        format!("{usage}; the number type has no default, remove `= ...`"),
                    );
                }
                for bound in &t.bounds {
                    let allowed = match bound {
                        syn::TypeParamBound::Trait(b) => b
                            .path
                            .segments
                            .last()
                            .is_some_and(|s| ALLOWED_BOUNDS.iter().any(|a| s.ident == a)),
                        _ => false,
                    };
                    if !allowed {
                        errors.at(
                            bound.span(),
                            format!(
                                "the number type `{}` is bound by `DualNum` alone (the macro supplies `DualNum<Primitive = f64> + Copy`, which gives the arithmetic, `sin`, `cos`, `powi`, `sqrt`, ... and `{}::from(2.0)`); remove this bound",
                                t.ident, t.ident
                            ),
                        );
                    }
                }
                found = Some(t.ident.clone());
            }
            other => errors.at(other.span(), format!("{usage}; remove this parameter")),
        }
    }
    if let Some(clause) = &generics.where_clause {
        errors.at(
            clause.span(),
            format!("{usage}; write no `where` clause, the macro supplies the bound"),
        );
    }
    found
}

/// The module with every generic function's number type bound as the core's traits need.
pub fn with_number_bounds(mut module: ItemMod, def: &Definition, p: &TokenStream) -> ItemMod {
    let Some((_, items)) = &mut module.content else {
        return module;
    };
    for item in items {
        let Item::Fn(f) = item else { continue };
        let generic = def
            .functions
            .iter()
            .any(|g| g.ident == f.sig.ident && g.number_type.is_some());
        if !generic {
            continue;
        }
        for param in &mut f.sig.generics.params {
            if let syn::GenericParam::Type(t) = param {
                let span = t.ident.span();
                t.colon_token = Some(syn::Token![:](span));
                t.bounds = syn::parse_quote_spanned! {span=>
                    #p::DualNum<Primitive = f64> + ::core::marker::Copy
                };
            }
        }
    }
    module
}

/// `ty` with every `from` identifier replaced by `to`.
fn replace(ty: &Type, from: &str, to: &str) -> Type {
    fn tokens(stream: TokenStream, from: &str, to: &str) -> TokenStream {
        stream
            .into_iter()
            .map(|tree| match tree {
                TokenTree::Ident(i) if i == from => TokenTree::Ident(Ident::new(to, i.span())),
                TokenTree::Group(g) => {
                    let mut group =
                        proc_macro2::Group::new(g.delimiter(), tokens(g.stream(), from, to));
                    group.set_span(g.span());
                    TokenTree::Group(group)
                }
                other => other,
            })
            .collect()
    }
    let stream = tokens(quote!(#ty), from, to);
    syn::parse2(stream).unwrap_or_else(|_| ty.clone())
}

/// A placeholder for a written `f64`, which a generic function's shape may not contain.
const PLAIN: &str = "__PlainNumber";

/// Checks a generic function: every parameter is of its number type, and its return
/// shape is the role's with that type for `f64`.
pub fn check(f: &Function, number: &Ident, dof: usize, errors: &mut Errors) {
    let d = number.to_string();
    for p in f.params.iter().filter(|p| !p.canvas) {
        let is_number =
            matches!(&p.ty, Type::Path(t) if t.qself.is_none() && t.path.is_ident(number));
        if !is_number {
            errors.at(
                p.ty.span(),
                format!(
                    "the {} `{}` is generic over `{d}`, so each parameter is a number of that type: write `{}: {d}`",
                    f.role.label(),
                    f.ident,
                    p.ident
                ),
            );
        }
    }
    let output = f
        .output
        .as_ref()
        .map(|ty| replace(&replace(ty, "f64", PLAIN), &d, "f64"));
    if let Err(message) = shapes::check(&f.role, output.as_ref(), dof) {
        let span = f.output.as_ref().map_or(f.ident.span(), |t| t.span());
        errors.at(
            span,
            message.replace("f64", &d).replace(PLAIN, "f64")
                + &format!(" (the function is generic over `{d}`)"),
        );
    }
}

/// Attaches generic equations: a generated implementation of the core's trait calls the
/// user's function, and `set_differentiable_*` takes it, by the parameters' names.
pub fn attach(
    f: &Function,
    names: &[&str],
    bound: &TokenStream,
    call: &TokenStream,
    dof: usize,
    p: &TokenStream,
) -> TokenStream {
    let n = names.len();
    let span = f.ident.span();
    let (implementation, set) = match f.role {
        Role::MassMatrix => (
            quote_spanned! {span=>
                impl #p::MassMatrixEquations<#n, #dof> for __Equations {
                    #[allow(clippy::type_complexity)]
                    fn mass_and_forces<__D: #p::DualNum<Primitive = f64> + ::core::marker::Copy>(
                        &self,
                        #bound: [__D; #n],
                    ) -> ([[__D; #dof]; #dof], [__D; #dof]) {
                        #call
                    }
                }
            },
            quote!(set_differentiable_mass_matrix_equations),
        ),
        _ => {
            let states = 2 * dof;
            (
                quote_spanned! {span=>
                    impl #p::Equations<#n, #states> for __Equations {
                        fn derivatives<__D: #p::DualNum<Primitive = f64> + ::core::marker::Copy>(
                            &self,
                            #bound: [__D; #n],
                        ) -> [__D; #states] {
                            #call
                        }
                    }
                },
                quote!(set_differentiable_equations),
            )
        }
    };
    quote! {{
        /// The module's generic equations, as the core's trait.
        struct __Equations;
        #implementation
        #p::NonLinearSystem::#set(&mut __sys, #p::ByName::new([#(#names),*], __Equations))
    }}
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The module parsed and checked: its messages, and its expansion.
    fn run(body: TokenStream) -> (Vec<String>, String) {
        let module: ItemMod = syn::parse2(quote!(mod sys { #body })).unwrap();
        let mut errors = Errors::default();
        let parsed = crate::parse::parse(module, &mut errors).unwrap();
        let checked = crate::validate::validate(&parsed.definition, &mut errors);
        let messages = errors.messages();
        let options = crate::options::Options::default();
        let expanded = crate::expand::expand(&options, parsed, &checked, messages.is_empty());
        (messages, expanded.to_string())
    }

    #[test]
    fn generic_equations_attach_as_the_differentiable_form() {
        let (messages, expanded) = run(quote! {
            #[constant] const k: f64 = 1.0;
            #[coordinate(speed = v)] const x: f64 = 0.0;
            #[speed] const v: f64 = 0.0;
            #[mass_matrix_equations]
            fn f<D: DualNum>(k: D, x: D) -> ([[D; 1]; 1], [D; 1]) { ([[D::from(1.0)]], [-k * x]) }
        });
        assert!(messages.is_empty(), "{messages:?}");
        let compact: String = expanded.split_whitespace().collect();
        // The user's short bound becomes the core's, through the hidden path.
        assert!(compact.contains(
            "fnf<D:::resonance::__private::DualNum<Primitive=f64>+::core::marker::Copy>"
        ));
        assert!(compact.contains("MassMatrixEquations<2usize,1usize>for__Equations"));
        assert!(compact.contains("set_differentiable_mass_matrix_equations"));
        assert!(compact.contains("ByName::new([\"k\",\"x\"],__Equations)"));
    }

    #[test]
    fn explicit_equations_may_be_generic_too() {
        let (messages, expanded) = run(quote! {
            #[coordinate(speed = v)] const x: f64 = 0.0;
            #[speed] const v: f64 = 0.0;
            #[equations]
            fn f<N: DualNum + Copy>(x: N, v: N) -> [N; 2] { [v, -x] }
        });
        assert!(messages.is_empty(), "{messages:?}");
        let compact: String = expanded.split_whitespace().collect();
        assert!(compact.contains("Equations<2usize,2usize>for__Equations"));
        assert!(compact.contains("set_differentiable_equations"));
    }

    #[test]
    fn mistakes_in_generic_functions_are_reported_together() {
        let (messages, _) = run(quote! {
            #[constant] const l: f64 = 1.0;
            #[coordinate(speed = w)] const theta: f64 = 0.0;
            #[speed] const w: f64 = 0.0;
            #[mass_matrix_equations]
            fn f<D: DualNum + Default, E>(l: f64, theta: D) -> ([[D; 1]; 1], [f64; 1]) where D: Copy {
                todo!()
            }
            #[measurement]
            fn h<D: DualNum>(l: D) -> D { l }
        });
        // Types print with spaces around every token outside a compiler; as rustc does here.
        let messages: Vec<String> = messages.iter().map(|m| m.replace(" ,", ",")).collect();
        assert_eq!(
            messages,
            [
                "the number type `D` is bound by `DualNum` alone (the macro supplies `DualNum<Primitive = f64> + Copy`, which gives the arithmetic, `sin`, `cos`, `powi`, `sqrt`, ... and `D::from(2.0)`); remove this bound",
                "the mass matrix equations `f` may be generic over one number type: `fn f<D: DualNum>(x: D, ...)`; remove this parameter",
                "the mass matrix equations `f` may be generic over one number type: `fn f<D: DualNum>(x: D, ...)`; write no `where` clause, the macro supplies the bound",
                "the measurement `h` takes plain `f64` values and cannot be generic; only #[equations] and #[mass_matrix_equations] may be written over a number type, `fn h<D: DualNum>(x: D, ...)`, for an exact linearization",
                "the mass matrix equations `f` is generic over `D`, so each parameter is a number of that type: write `l: D`",
                "the mass matrix equations must return the mass matrix and the forces of its 1 coordinates: `([[D; 1]; 1], [D; 1])`; this returns `([[D; 1]; 1], [f64; 1])` (the function is generic over `D`)",
            ]
        );
    }
}
