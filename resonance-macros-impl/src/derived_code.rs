//! The generated code of an energies-form system: the emitted equations as hidden
//! modules of the user's module, the mass-matrix equations attached to the model, and the
//! type's derived items (`EQUATIONS`, `EQUATIONS_LATEX`, `GENERATED_SOURCE` and
//! `linear_system(point)`, which evaluates the emitted Jacobians at a point given at run
//! time).

use proc_macro2::{Span, TokenStream};
use quote::{format_ident, quote};
use syn::Ident;

use crate::derive::Derived;

fn idents(prefix: &str, n: usize) -> Vec<Ident> {
    (0..n).map(|i| format_ident!("{prefix}{i}")).collect()
}

/// The emitted source as tokens (it is Rust written by `RustSource`, so it lexes).
fn tokens(source: &str) -> syn::Result<TokenStream> {
    source.parse::<TokenStream>().map_err(|e| {
        syn::Error::new(
            Span::call_site(),
            format!("the emitted equations do not lex (please report this): {e}"),
        )
    })
}

/// The hidden modules `__equations` and `__at_rest` of the emitted functions.
pub fn modules(d: &Derived) -> syn::Result<TokenStream> {
    let equations = tokens(&d.source)?;
    let allow = quote!(#[doc(hidden)] #[allow(dead_code, unused, missing_docs, clippy::all)]);
    let at_rest = match &d.at_rest {
        Some(source) => {
            let rest = tokens(source)?;
            quote!(#allow pub mod __at_rest { #rest })
        }
        None => quote!(
            #[doc(hidden)]
            pub use self::__equations as __at_rest;
        ),
    };
    Ok(quote! {
        /// The equations of motion derived from the energies, as emitted at expansion.
        #allow
        pub mod __equations { #equations }
        #at_rest
    })
}

/// The attachment of the derived equations in mass-matrix form, in `__build`.
pub fn attach(d: &Derived, p: &TokenStream) -> TokenStream {
    let (pa, qa, ua) = (
        idents("__p", d.constants.len()),
        idents("__q", d.coordinates.len()),
        idents("__u", d.speeds.len()),
    );
    let names = d
        .constants
        .iter()
        .chain(&d.coordinates)
        .chain(&d.speeds)
        .map(String::as_str)
        .chain(["time"]);
    quote! {
        #p::NonLinearSystem::set_mass_matrix_equations(
            &mut __sys,
            #p::by_name([#(#names),*], |[#(#pa,)* #(#qa,)* #(#ua,)* __t]| {
                let (__p, __q, __u) = ([#(#pa),*], [#(#qa),*], [#(#ua),*]);
                (
                    self::__equations::mass_matrix(&__p, __t, &__q, &__u),
                    self::__equations::forcing(&__p, __t, &__q, &__u),
                )
            }),
        )
    }
}

/// The items of the system type: the derived equations as text, the generated source, and
/// `linear_system`.
pub fn methods(d: &Derived, p: &TokenStream) -> TokenStream {
    let (nc, n) = (d.constants.len(), d.coordinates.len());
    let pa = idents("__p", nc);
    let slots = (0..nc).map(|i| quote!(#p::read(&self.__model, #p::Slot::Constant(#i))));
    let constants = &d.constants;
    let (text, latex, source) = (&d.text, &d.latex, &d.source);
    let forcing = d.driven.iter().enumerate().map(|(j, &k)| {
        let coordinate = &d.coordinates[k];
        quote! {
            #p::LinearSystem::add_forcing(
                &mut __linear,
                #coordinate,
                #p::Forcing::function(#p::by_name(
                    [#(#constants,)* "time"],
                    move |[#(#pa,)* __t]| {
                        self::__equations::measurements(&[#(#pa),*], __t, &__q, &__u)[#j]
                    },
                )),
            )?;
        }
    });
    let point_doc = format!(
        " The coordinates {} and speeds {} not named in `point` are 0.",
        resonance_sym::names::list(&d.coordinates),
        resonance_sym::names::list(&d.speeds)
    );
    quote! {
        /// The equations of motion `M(q, t) q'' = f(q, q', t)` derived from the energies
        /// at compile time (Lagrange's method), as the symbolic engine prints them.
        pub const EQUATIONS: &'static str = #text;

        /// The derived equations of motion in LaTeX.
        pub const EQUATIONS_LATEX: &'static str = #latex;

        /// The Rust source generated from the derived equations (M, f, the right-hand
        /// side, the Jacobians), which this type calls.
        pub const GENERATED_SOURCE: &'static str = #source;

        /// The linear system `M x'' + C x' + K x = F(t)` about the operating point
        /// `point` (coordinates and speeds by name), with the current constants: M, and
        /// C = -∂f/∂q', K = -∂f/∂q of the generated Jacobians, evaluated there. Its
        /// coordinates are the deviations from the point; the time-dependent generalized
        /// forces are its forcing.
        ///
        #[doc = #point_doc]
        /// A point that is not an equilibrium at the current constants is refused with the
        /// forces that remain there.
        pub fn linear_system(
            &self,
            point: &[(&str, f64)],
        ) -> #p::Result<#p::MultiDoFLinearSystem> {
            let (__q, __u) = #p::operating_point(&self.__model, point)?;
            let __q: [f64; #n] = ::core::array::from_fn(|i| __q[i]);
            let __u: [f64; #n] = ::core::array::from_fn(|i| __u[i]);
            let __p: [f64; #nc] = [#(#slots),*];
            let __m = self::__at_rest::mass_matrix(&__p, 0.0, &__q, &__u);
            let __k = #p::negated(self::__at_rest::jacobian_q(&__p, 0.0, &__q, &__u));
            let __f = self::__at_rest::forcing(&__p, 0.0, &__q, &__u);
            #p::check_equilibrium(&self.__model, (&__q, &__u), &__f, #p::largest(&[&__m, &__k]))?;
            let mut __linear = #p::linear_about(&self.__model, (&__q, &__u))?;
            #p::LinearSystem::set_canonical_matrices(
                &mut __linear,
                #p::by_name([#(#constants),*], move |[#(#pa),*]| {
                    let __p = [#(#pa),*];
                    #p::matrices((
                        self::__at_rest::mass_matrix(&__p, 0.0, &__q, &__u),
                        #p::negated(self::__at_rest::jacobian_u(&__p, 0.0, &__q, &__u)),
                        #p::negated(self::__at_rest::jacobian_q(&__p, 0.0, &__q, &__u)),
                    ))
                }),
            )?;
            #(#forcing)*
            ::core::result::Result::Ok(__linear)
        }
    }
}

/// The same items when the derivation failed (its errors are reported beside them), so
/// that code using them shows no follow-on errors; the crate does not compile, so they
/// never run.
pub fn placeholder(p: &TokenStream) -> TokenStream {
    quote! {
        /// The derived equations (not derived: see the errors).
        pub const EQUATIONS: &'static str = "";
        /// The derived equations in LaTeX (not derived: see the errors).
        pub const EQUATIONS_LATEX: &'static str = "";
        /// The generated source (not generated: see the errors).
        pub const GENERATED_SOURCE: &'static str = "";
        /// The linear system about `point` (not derived: see the errors).
        pub fn linear_system(
            &self,
            point: &[(&str, f64)],
        ) -> #p::Result<#p::MultiDoFLinearSystem> {
            let _ = point;
            ::core::unreachable!("a #[system] whose derivation failed does not compile")
        }
    }
}
