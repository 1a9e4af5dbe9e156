//! The generated code: the module as written (quantities taken out, helper attributes
//! stripped), a compile-time check of every default, and the system struct on the core's
//! `Model` with its typed accessors, `Default`, printed form and the
//! core traits of its family.
//!
//! Every path goes through `<crate>::__private`, so the expansion works from a crate that
//! depends only on `resonance` and from inside `resonance-core`. The accessors read and
//! write the model by slot indices fixed here; the functions are attached by name once,
//! in `Default`, where the core resolves their names to slots.

use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote, quote_spanned};

use crate::case::upper_camel;
use crate::model::{Action, Crossing, Definition, Energy, Function, Group, Quantity, Role};
use crate::options::Options;
use crate::parse::Parsed;
use crate::shapes;
use crate::validate::{Checked, Family};

/// The expanded module. When the definition has errors (`valid` is false), the struct,
/// its accessors and traits are still generated, so code using them shows no follow-on
/// errors, but no function is attached.
pub fn expand(options: &Options, parsed: Parsed, checked: &Checked, valid: bool) -> TokenStream {
    let Parsed { definition, module } = parsed;
    let p = options.private();
    let module = crate::generic::with_number_bounds(module, &definition, &p);
    let def = &definition;
    let name = options.name.clone().unwrap_or_else(|| {
        let module_name = crate::parse::name_of(&def.module);
        Ident::new(&upper_camel(&module_name), def.module.span())
    });
    let type_name = name.to_string();
    let family = checked.family;
    let accessors = accessors(def, checked, &p);
    let defaults = defaults_checked(def);
    let derived = match &checked.derived {
        Some(d) => match crate::derived_code::modules(d) {
            Ok(modules) => {
                let methods = crate::derived_code::methods(d, &p);
                quote!(#modules impl #name { #methods })
            }
            Err(e) => e.to_compile_error(),
        },
        None if crate::derive::is_energies(def) => {
            let placeholder = crate::derived_code::placeholder(&p);
            quote!(impl #name { #placeholder })
        }
        None => TokenStream::new(),
    };
    let build = if valid {
        build(def, checked, &p, &type_name)
    } else {
        let constructor = constructor(family, 2);
        quote!(::core::result::Result::Ok(Self { __model: #p::Model::#constructor(#type_name) }))
    };
    let traits = match family {
        Family::LinearOne => quote! {
            impl #p::LinearSystem for #name {}
            impl #p::SingleDoFLinear for #name {}
        },
        Family::LinearMany => quote!(impl #p::LinearSystem for #name {}),
        Family::NonLinear => quote!(impl #p::NonLinearSystem for #name {}),
    };
    let declared: Vec<&str> = def
        .quantities
        .iter()
        .map(|q| q.name.as_str())
        .chain(def.measurements().map(|m| m.name.as_str()))
        .collect();
    let doc = struct_doc(def, &type_name);
    let attrs = &module.attrs;
    let vis = &module.vis;
    let unsafety = &module.unsafety;
    let ident = &module.ident;
    let items = module
        .content
        .as_ref()
        .map(|(_, items)| items.as_slice())
        .unwrap_or(&[]);
    quote! {
        #(#attrs)*
        #vis #unsafety mod #ident {
            #(#items)*

            #defaults

            #derived

            #[doc = #doc]
            #[derive(Clone)]
            pub struct #name {
                __model: #p::Model,
            }

            impl #name {
                #accessors

                /// Builds the model: the declared names with their defaults and units, then
                /// every function attached by the names of its parameters.
                fn __build() -> #p::Result<Self> {
                    #build
                }
            }

            impl ::core::default::Default for #name {
                /// The system with the declared default values.
                fn default() -> Self {
                    #p::built(Self::__build())
                }
            }

            impl #p::System for #name {
                fn model(&self) -> &#p::Model {
                    &self.__model
                }
                fn model_mut(&mut self) -> &mut #p::Model {
                    &mut self.__model
                }
                fn remove(&mut self, name: &str) -> #p::Result<()> {
                    #p::remove_undeclared(&mut self.__model, &[#(#declared),*], name)
                }
            }

            #traits

            impl ::core::fmt::Display for #name {
                fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                    ::core::fmt::Display::fmt(&self.__model, f)
                }
            }

            impl ::core::fmt::Debug for #name {
                fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                    ::core::fmt::Display::fmt(&self.__model, f)
                }
            }
        }
    }
}

fn constructor(family: Family, dof: usize) -> Ident {
    let name = match (family, dof) {
        (Family::LinearOne, _) => "single_dof_linear",
        (Family::LinearMany, _) => "multi_dof_linear",
        (Family::NonLinear, 1) => "single_dof_nonlinear",
        (Family::NonLinear, _) => "multi_dof_nonlinear",
    };
    Ident::new(name, Span::call_site())
}

/// The struct's doc comment: what it is and what it declares.
fn struct_doc(def: &Definition, type_name: &str) -> String {
    let list = |group: Group| {
        let names: Vec<String> = def.group(group).map(describe).collect();
        resonance_sym::names::list(names)
    };
    let measurements: Vec<String> = def.measurements().map(|m| m.name.clone()).collect();
    format!(
        " The system `{type_name}` of the `#[system]` module `{}`.\n\n Constants: {}. Coordinates: {}. Speeds: {}. Measurements: {}.",
        def.module,
        list(Group::Constant),
        list(Group::Coordinate),
        list(Group::Speed),
        resonance_sym::names::list(measurements)
    )
}

fn describe(q: &Quantity) -> String {
    match &q.unit {
        Some(u) => format!("`{}` ({u})", q.name),
        None => format!("`{}`", q.name),
    }
}

/// A compile-time check that every default is a finite number (and every restitution
/// between 0 and 1), so that building the model cannot fail at run time.
fn defaults_checked(def: &Definition) -> TokenStream {
    let mut out = TokenStream::new();
    for q in &def.quantities {
        let value = &q.value;
        let message = format!(
            "the default value of the {} '{}' must be a finite number",
            q.group.word(),
            q.name
        );
        out.extend(quote_spanned! {q.value_span() =>
            const _: () = {
                let value: f64 = #value;
                ::core::assert!(value.is_finite(), #message);
            };
        });
    }
    for f in &def.functions {
        if let Role::Event { action, .. } = &f.role {
            let (value, message) = match action {
                Action::Reflect { restitution, .. } => (
                    restitution,
                    format!(
                        "the restitution of the event '{}' must be a number from 0 to 1",
                        f.name
                    ),
                ),
                Action::Switch { value, constant } => (
                    value,
                    format!(
                        "the value the event '{}' gives '{}' must be a finite number",
                        f.name,
                        crate::parse::name_of(constant)
                    ),
                ),
                _ => continue,
            };
            let check = match action {
                Action::Reflect { .. } => quote!(value >= 0.0 && value <= 1.0),
                _ => quote!(value.is_finite()),
            };
            out.extend(quote! {
                const _: () = {
                    let value: f64 = #value;
                    ::core::assert!(#check, #message);
                };
            });
        }
    }
    out
}

impl Quantity {
    fn value_span(&self) -> Span {
        syn::spanned::Spanned::span(&self.value)
    }
}

/// The typed accessors: `name()` and `set_name(value)` for every constant, coordinate and
/// speed, `name()` for every measurement, each by its fixed slot.
fn accessors(def: &Definition, checked: &Checked, p: &TokenStream) -> TokenStream {
    let mut out = TokenStream::new();
    let mut counts = [0usize; 2];
    let speeds: Vec<&Quantity> = def.group(Group::Speed).collect();
    // A name declared twice is reported by the checks; its accessors are generated once.
    let mut seen = std::collections::HashSet::new();
    for q in &def.quantities {
        if !seen.insert(q.name.as_str()) {
            continue;
        }
        let slot = match q.group {
            Group::Constant => {
                counts[0] += 1;
                let i = counts[0] - 1;
                quote!(#p::Slot::Constant(#i))
            }
            Group::Coordinate => {
                counts[1] += 1;
                let i = counts[1] - 1;
                quote!(#p::Slot::Coordinate(#i))
            }
            Group::Speed => {
                let k = speeds.iter().position(|s| s.name == q.name).unwrap_or(0);
                let i = checked
                    .speed_of
                    .iter()
                    .position(|s| *s == Some(k))
                    .unwrap_or(k);
                quote!(#p::Slot::Speed(#i))
            }
        };
        let ident = &q.ident;
        let setter = format_ident!("set_{}", q.name, span = q.ident.span());
        let what = match q.group {
            Group::Constant => "The constant",
            Group::Coordinate => "The initial value of the coordinate",
            Group::Speed => "The initial value of the speed",
        };
        let unit = q
            .unit
            .as_ref()
            .map(|u| format!(", in {u}"))
            .unwrap_or_default();
        let doc = q.doc.join(" ");
        let get_doc = format!(" {what} `{}`{unit}. {doc}", q.name);
        let set_doc = format!(
            " Sets {} `{}`{unit} (a finite number, as `set_{}` checks it).",
            what.to_lowercase().trim_start_matches("the "),
            q.name,
            q.group.word()
        );
        out.extend(quote! {
            #[doc = #get_doc]
            pub fn #ident(&self) -> f64 {
                #p::read(&self.__model, #slot)
            }
            #[doc = #set_doc]
            pub fn #setter(&mut self, value: f64) -> #p::Result<()> {
                self.__model.set_value(#slot, value)
            }
        });
    }
    for (i, m) in def.measurements().enumerate() {
        if !seen.insert(m.name.as_str()) {
            continue;
        }
        let ident = &m.ident;
        let unit = m
            .role
            .measurement_unit()
            .map(|u| format!(", in {u}"))
            .unwrap_or_default();
        let doc = format!(
            " The measurement `{}`{unit} at the current state and `time = 0`. {}",
            m.name,
            m.doc.join(" ")
        );
        out.extend(quote! {
            #[doc = #doc]
            pub fn #ident(&self) -> #p::Result<f64> {
                self.__model.value(#p::Slot::Measurement(#i))
            }
        });
    }
    out
}

/// The arguments `__a0, __a1, ...` of a function's closure (canvas excluded), and the call
/// of the user's function with them, each spanned on its parameter.
fn call<'f>(f: &'f Function, p: &TokenStream) -> (Vec<&'f str>, TokenStream, TokenStream) {
    let mut names = Vec::new();
    let mut bound = Vec::new();
    let mut passed = Vec::new();
    for param in &f.params {
        if param.canvas {
            passed.push(quote_spanned!(param.ident.span() => __canvas));
            continue;
        }
        let a = format_ident!("__a{}", names.len());
        names.push(param.name.as_str());
        bound.push(a.clone());
        passed.push(if matches!(f.role, Role::Drawing) {
            quote_spanned!(param.ident.span() => #p::FromArg::from_arg(#a))
        } else {
            quote_spanned!(param.ident.span() => #a)
        });
    }
    let ident = &f.ident;
    (
        names,
        quote!([#(#bound),*]),
        quote!(self::#ident(#(#passed),*)),
    )
}

/// `__build`'s body for a definition without errors.
fn build(def: &Definition, checked: &Checked, p: &TokenStream, type_name: &str) -> TokenStream {
    let constructor = constructor(checked.family, checked.dof);
    let mut body = quote!(let mut __model = #p::Model::#constructor(#type_name););
    let unit = |name: &str, unit: &Option<String>| match unit {
        Some(u) => quote!(__model.set_unit(#name, #u)?;),
        None => quote!(),
    };
    for q in def.group(Group::Constant) {
        let (name, value) = (&q.name, &q.value);
        body.extend(quote!(__model.add_constant(#name, #value)?;));
        body.extend(unit(name, &q.unit));
    }
    let speeds: Vec<&Quantity> = def.group(Group::Speed).collect();
    for (c, speed) in def.group(Group::Coordinate).zip(&checked.speed_of) {
        let s = speeds[speed.expect("paired when there are no errors")];
        let (cn, cv, sn, sv) = (&c.name, &c.value, &s.name, &s.value);
        body.extend(quote!(__model.add_coordinate_with_speed(#cn, #cv, #sn, #sv)?;));
        body.extend(unit(cn, &c.unit));
        body.extend(unit(sn, &s.unit));
    }
    for m in def.measurements() {
        let (names, bound, call) = call(m, p);
        let name = &m.name;
        body.extend(
            quote!(__model.add_measurement(#name, #p::by_name([#(#names),*], |#bound| #call))?;),
        );
        body.extend(unit(name, &m.role.measurement_unit().map(str::to_string)));
    }
    body.extend(quote!(let mut __sys = Self { __model };));
    for f in &def.functions {
        let (names, bound, call) = call(f, p);
        let by_name = quote!(#p::by_name([#(#names),*], |#bound| #call));
        let attach = match &f.role {
            Role::Measurement { .. } | Role::GeneralizedForce { .. } => continue,
            Role::Energy { kind, .. } => match (&checked.derived, kind) {
                (Some(derived), Energy::Kinetic) => crate::derived_code::attach(derived, p),
                _ => continue,
            },
            Role::Equations | Role::MassMatrix if f.number_type.is_some() => {
                crate::generic::attach(f, &names, &bound, &call, checked.dof, p)
            }
            Role::Coefficients => {
                quote!(#p::SingleDoFLinear::set_canonical_coefficients(&mut __sys, #by_name))
            }
            Role::Matrices => quote!(#p::LinearSystem::set_canonical_matrices(
                &mut __sys,
                #p::by_name([#(#names),*], |#bound| #p::matrices(#call))
            )),
            Role::Equations => quote!(#p::NonLinearSystem::set_equations(&mut __sys, #by_name)),
            Role::MassMatrix => {
                quote!(#p::NonLinearSystem::set_mass_matrix_equations(&mut __sys, #by_name))
            }
            Role::Forcing { coordinate } => {
                let c = crate::parse::name_of(coordinate);
                quote!(#p::LinearSystem::add_forcing(&mut __sys, #c, #p::Forcing::function(#by_name)))
            }
            Role::Friction { speed } => {
                let s = crate::parse::name_of(speed);
                if shapes::is_pair(f.output.as_ref()) {
                    quote!(#p::NonLinearSystem::add_stick_slip_friction(&mut __sys, #s, #by_name))
                } else {
                    quote!(#p::NonLinearSystem::add_coulomb_friction(&mut __sys, #s, #by_name))
                }
            }
            Role::Event { crossing, action } => {
                let crossing = match crossing {
                    Crossing::Falling => quote!(#p::Crossing::Falling),
                    Crossing::Rising => quote!(#p::Crossing::Rising),
                    Crossing::Either => quote!(#p::Crossing::Either),
                };
                let action = match action {
                    Action::Record => quote!(#p::EventAction::record()),
                    Action::Stop => quote!(#p::EventAction::stop()),
                    Action::Reflect { speed, restitution } => {
                        let s = crate::parse::name_of(speed);
                        quote!(#p::EventAction::reflect(#s, #restitution))
                    }
                    Action::Switch { constant, value } => {
                        let c = crate::parse::name_of(constant);
                        quote!(#p::EventAction::switch(#c, #value))
                    }
                };
                let name = &f.name;
                quote!(#p::NonLinearSystem::add_event(&mut __sys, #name, #by_name, #crossing, #action))
            }
            Role::Drawing => quote!(#p::ConfigurationDrawing::set_configuration_drawing(
                &mut __sys,
                #p::drawing_by_name([#(#names),*], |#bound, __canvas| #call)
            )),
        };
        body.extend(quote!(#attach?;));
    }
    body.extend(quote!(::core::result::Result::Ok(__sys)));
    body
}
