//! Reading a `#[system]` module: its `const` quantities and role functions become a
//! [`Definition`]; the helper attributes are stripped (also from items they do not fit,
//! which are reported), the quantities' `const` items are taken out, and the other items
//! stay as they are, so the module's functions remain callable.

use syn::spanned::Spanned;
use syn::{Attribute, Expr, Ident, Item, ItemMod, Type};

use crate::errors::Errors;
use crate::model::{Action, Crossing, Definition, Energy, Function, Group, Param, Quantity, Role};

/// The attributes that declare quantities, on `const` items.
const QUANTITY_ATTRIBUTES: [&str; 3] = ["constant", "coordinate", "speed"];

/// The attributes that give a function its role.
const ROLE_ATTRIBUTES: [&str; 13] = [
    "canonical_coefficients",
    "canonical_matrices",
    "equations",
    "mass_matrix_equations",
    "measurement",
    "forcing",
    "friction",
    "event",
    "configuration_drawing",
    "kinetic",
    "potential",
    "dissipation",
    "generalized_force",
];

/// A parsed module: what it declares, and the module to emit (helpers stripped).
pub struct Parsed {
    /// The declarations.
    pub definition: Definition,
    /// The module without the quantities' `const` items and helper attributes.
    pub module: ItemMod,
}

fn is_helper(attr: &Attribute) -> bool {
    QUANTITY_ATTRIBUTES
        .iter()
        .chain(&ROLE_ATTRIBUTES)
        .any(|n| attr.path().is_ident(n))
}

fn helper_name(attr: &Attribute) -> String {
    attr.path()
        .get_ident()
        .map(|i| i.to_string())
        .unwrap_or_default()
}

/// The doc comment lines among `attrs`.
pub fn doc_lines(attrs: &[Attribute]) -> Vec<String> {
    attrs
        .iter()
        .filter(|a| a.path().is_ident("doc"))
        .filter_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) => match &nv.value {
                Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) => Some(s.value().trim().to_string()),
                _ => None,
            },
            _ => None,
        })
        .collect()
}

/// Takes the helper attributes out of `attrs`, returning them.
fn take_helpers(attrs: &mut Vec<Attribute>) -> Vec<Attribute> {
    let (helpers, rest): (Vec<_>, Vec<_>) = attrs.drain(..).partition(is_helper);
    *attrs = rest;
    helpers
}

/// The name an identifier binds to: `fn` for `r#fn`.
pub fn name_of(ident: &Ident) -> String {
    let s = ident.to_string();
    s.strip_prefix("r#").map(str::to_string).unwrap_or(s)
}

/// Reads the module; `None` when it has no body (`#[system] mod m;`).
pub fn parse(mut module: ItemMod, errors: &mut Errors) -> Option<Parsed> {
    let Some((_, items)) = module.content.take() else {
        errors.at(
            module.span(),
            format!(
                "#[system] needs the module written inline: `#[system] mod {0} {{ ... }}` with its constants, coordinates, speeds and functions between the braces (a module in its own file, `mod {0};`, cannot be read by an attribute macro on stable Rust)",
                module.ident
            ),
        );
        return None;
    };
    let mut definition = Definition {
        module: module.ident.clone(),
        quantities: Vec::new(),
        functions: Vec::new(),
    };
    let mut kept = Vec::with_capacity(items.len());
    for mut item in items {
        match &mut item {
            Item::Const(c) => {
                let helpers = take_helpers(&mut c.attrs);
                if let Some(q) = quantity(c, &helpers, errors) {
                    definition.quantities.push(q);
                    continue;
                }
                if helpers.is_empty() {
                    kept.push(item);
                }
                continue;
            }
            Item::Fn(f) => {
                let helpers = take_helpers(&mut f.attrs);
                if let Some(function) = function(f, &helpers, errors) {
                    if function.params.iter().any(|p| p.name.contains("__")) {
                        f.attrs.push(syn::parse_quote!(#[allow(non_snake_case)]));
                    }
                    // An energy naturally reads every coordinate and speed.
                    if function.role.is_symbolic() {
                        f.attrs
                            .push(syn::parse_quote!(#[allow(clippy::too_many_arguments)]));
                        crate::energies::float_literals(&mut f.block);
                    }
                    // A generalized force is read at expansion, so the crate need not call it.
                    if matches!(function.role, Role::GeneralizedForce { .. }) {
                        f.attrs.push(syn::parse_quote!(#[allow(dead_code)]));
                    }
                    definition.functions.push(function);
                }
            }
            other => {
                if let Some(attrs) = item_attrs(other) {
                    for helper in take_helpers(attrs) {
                        errors.at(
                            helper.span(),
                            format!(
                                "#[{}] goes on a `const` (constants, coordinates, speeds) or a `fn` (functions with a role) of the #[system] module",
                                helper_name(&helper)
                            ),
                        );
                    }
                }
            }
        }
        kept.push(item);
    }
    module.content = Some((Default::default(), kept));
    Some(Parsed { definition, module })
}

fn item_attrs(item: &mut Item) -> Option<&mut Vec<Attribute>> {
    Some(match item {
        Item::Static(i) => &mut i.attrs,
        Item::Struct(i) => &mut i.attrs,
        Item::Enum(i) => &mut i.attrs,
        Item::Impl(i) => &mut i.attrs,
        Item::Mod(i) => &mut i.attrs,
        Item::Type(i) => &mut i.attrs,
        Item::Use(i) => &mut i.attrs,
        Item::Trait(i) => &mut i.attrs,
        Item::Macro(i) => &mut i.attrs,
        _ => return None,
    })
}

/// A `const` with a quantity attribute; `None` (and errors) otherwise.
fn quantity(c: &syn::ItemConst, helpers: &[Attribute], errors: &mut Errors) -> Option<Quantity> {
    let mut found = None;
    for attr in helpers {
        let name = helper_name(attr);
        let group = match name.as_str() {
            "constant" => Group::Constant,
            "coordinate" => Group::Coordinate,
            "speed" => Group::Speed,
            _ => {
                errors.at(
                    attr.span(),
                    format!(
                        "#[{name}] gives a function its role and goes on a `fn`; on a `const`, write #[constant], #[coordinate(speed = ...)] or #[speed]"
                    ),
                );
                continue;
            }
        };
        if found.is_some() {
            errors.at(
                attr.span(),
                format!(
                    "'{}' is declared twice: a name is one of a constant, a coordinate or a speed; keep one attribute",
                    name_of(&c.ident)
                ),
            );
            continue;
        }
        found = Some((group, attr));
    }
    let (group, attr) = found?;
    let mut q = Quantity {
        name: name_of(&c.ident),
        ident: c.ident.clone(),
        group,
        value: (*c.expr).clone(),
        ty: (*c.ty).clone(),
        unit: None,
        doc: doc_lines(&c.attrs),
        speed: None,
        attr_span: attr.span(),
    };
    if matches!(attr.meta, syn::Meta::List(_)) {
        let result = attr.parse_nested_meta(|meta| {
            if meta.path.is_ident("unit") {
                q.unit = Some(meta.value()?.parse::<syn::LitStr>()?.value());
                Ok(())
            } else if meta.path.is_ident("speed") && group == Group::Coordinate {
                q.speed = Some(meta.value()?.call(Ident::parse_any_ident)?);
                Ok(())
            } else {
                let keys = if group == Group::Coordinate {
                    "unit = \"...\", speed = name"
                } else {
                    "unit = \"...\""
                };
                Err(meta.error(format!(
                    "unknown key '{}' in #[{}]; the keys are: {keys}",
                    crate::options::path_text(&meta.path),
                    group.word()
                )))
            }
        });
        if let Err(e) = result {
            errors.push(e);
        }
    }
    Some(q)
}

/// Reads an identifier, raw or a keyword (`r#fn`, `fn`).
trait ParseAnyIdent {
    fn parse_any_ident(input: syn::parse::ParseStream<'_>) -> syn::Result<Ident>;
}

impl ParseAnyIdent for Ident {
    fn parse_any_ident(input: syn::parse::ParseStream<'_>) -> syn::Result<Ident> {
        use syn::ext::IdentExt;
        Ident::parse_any(input)
    }
}

/// A `fn` with a role attribute; `None` (and errors) otherwise.
fn function(f: &syn::ItemFn, helpers: &[Attribute], errors: &mut Errors) -> Option<Function> {
    let mut role = None;
    for attr in helpers {
        let name = helper_name(attr);
        if QUANTITY_ATTRIBUTES.contains(&name.as_str()) {
            errors.at(
                attr.span(),
                format!(
                    "#[{name}] declares a quantity and goes on a `const`: `#[{name}] const {}: f64 = 0.0;`",
                    name_of(&f.sig.ident)
                ),
            );
            continue;
        }
        let parsed = match role_of(&name, attr) {
            Ok(r) => r,
            Err(e) => {
                errors.push(e);
                continue;
            }
        };
        if let Some((first, _)) = &role {
            let first: &Role = first;
            errors.at(
                attr.span(),
                format!(
                    "`{}` already has the role #[{}]: a function has one role; write a second function for #[{name}]",
                    f.sig.ident,
                    first.attribute()
                ),
            );
            continue;
        }
        role = Some((parsed, attr.span()));
    }
    let (mut role, role_span) = role?;
    if let Role::Energy { body, .. } | Role::GeneralizedForce { body, .. } = &mut role {
        *body = f.block.clone();
    }
    let mut params = Vec::with_capacity(f.sig.inputs.len());
    for input in &f.sig.inputs {
        match input {
            syn::FnArg::Receiver(r) => errors.at(
                r.span(),
                "a #[system] function is a plain function of named values; it takes no `self`",
            ),
            syn::FnArg::Typed(t) => match &*t.pat {
                syn::Pat::Ident(p) if p.subpat.is_none() => {
                    let canvas = matches!(&*t.ty, Type::Reference(r) if r.mutability.is_some());
                    params.push(Param {
                        name: name_of(&p.ident),
                        ident: p.ident.clone(),
                        ty: (*t.ty).clone(),
                        canvas,
                    });
                }
                other => errors.at(
                    other.span(),
                    "a parameter of a #[system] function is one name, bound by name to a constant, coordinate, speed, measurement or `time`: write `name: f64`",
                ),
            },
        }
    }
    let output = match &f.sig.output {
        syn::ReturnType::Default => None,
        syn::ReturnType::Type(_, ty) => match &**ty {
            Type::Tuple(t) if t.elems.is_empty() => None,
            ty => Some(ty.clone()),
        },
    };
    if let Some(asyncness) = &f.sig.asyncness {
        errors.at(asyncness.span(), "a #[system] function cannot be `async`");
    }
    let number_type = crate::generic::number_type(&f.sig, &role, errors);
    Some(Function {
        name: name_of(&f.sig.ident),
        ident: f.sig.ident.clone(),
        role,
        role_span,
        params,
        output,
        doc: doc_lines(&f.attrs),
        number_type,
    })
}

/// The role of attribute `name` with its arguments.
fn role_of(name: &str, attr: &Attribute) -> syn::Result<Role> {
    let no_arguments = |role: Role| -> syn::Result<Role> {
        match &attr.meta {
            syn::Meta::Path(_) => Ok(role),
            other => Err(syn::Error::new(
                other.span(),
                format!("#[{name}] takes no arguments"),
            )),
        }
    };
    match name {
        "canonical_coefficients" => no_arguments(Role::Coefficients),
        "canonical_matrices" => no_arguments(Role::Matrices),
        "equations" => no_arguments(Role::Equations),
        "mass_matrix_equations" => no_arguments(Role::MassMatrix),
        "configuration_drawing" => no_arguments(Role::Drawing),
        "measurement" => Ok(Role::Measurement {
            unit: optional_unit(
                attr,
                "unknown key in #[measurement]; the keys are: unit = \"...\"",
            )?,
        }),
        "forcing" => Ok(Role::Forcing {
            coordinate: one_name(attr, "coordinate")?,
        }),
        "friction" => Ok(Role::Friction {
            speed: one_name(attr, "speed")?,
        }),
        "event" => event(attr),
        "kinetic" => energy(attr, Energy::Kinetic),
        "potential" => energy(attr, Energy::Potential),
        "dissipation" => energy(attr, Energy::Dissipation),
        "generalized_force" => Ok(Role::GeneralizedForce {
            coordinate: one_name(attr, "coordinate")?,
            body: Box::new(syn::parse_quote!({})),
        }),
        _ => unreachable!("only role attributes reach here"),
    }
}

/// `#[kinetic]`, `#[potential]` or `#[dissipation]`, with an optional `unit = "..."` (of
/// the energy as a measurement); the body is filled in by the caller.
fn energy(attr: &Attribute, kind: Energy) -> syn::Result<Role> {
    let unknown = format!(
        "unknown key in #[{}]; the key is: unit = \"...\" (its unit as a measurement)",
        kind.attribute()
    );
    let unit = optional_unit(attr, &unknown)?;
    Ok(Role::Energy {
        kind,
        unit,
        body: Box::new(syn::parse_quote!({})),
    })
}

/// The `unit = "..."` of an attribute that takes only that key (none without arguments);
/// any other key is refused with `unknown`.
fn optional_unit(attr: &Attribute, unknown: &str) -> syn::Result<Option<String>> {
    let mut unit = None;
    if matches!(attr.meta, syn::Meta::List(_)) {
        attr.parse_nested_meta(|meta| {
            if meta.path.is_ident("unit") {
                unit = Some(meta.value()?.parse::<syn::LitStr>()?.value());
                Ok(())
            } else {
                Err(meta.error(unknown))
            }
        })?;
    }
    Ok(unit)
}

/// The `key = name` of `#[role(key = name)]`.
fn one_name(attr: &Attribute, key: &str) -> syn::Result<Ident> {
    let mut found = None;
    let missing = || {
        syn::Error::new(
            attr.span(),
            format!(
                "#[{}] needs the {key} it acts on: #[{}({key} = name)]",
                helper_name(attr),
                helper_name(attr)
            ),
        )
    };
    if !matches!(attr.meta, syn::Meta::List(_)) {
        return Err(missing());
    }
    attr.parse_nested_meta(|meta| {
        if meta.path.is_ident(key) {
            found = Some(meta.value()?.call(Ident::parse_any_ident)?);
            Ok(())
        } else {
            Err(meta.error(format!(
                "unknown key in #[{}]; the key is: {key} = name",
                helper_name(attr)
            )))
        }
    })?;
    found.ok_or_else(missing)
}

/// `#[event(crossing = falling, action = reflect(v, 0.8))]`.
fn event(attr: &Attribute) -> syn::Result<Role> {
    let mut crossing = Crossing::Either;
    let mut action = Action::Record;
    if matches!(attr.meta, syn::Meta::List(_)) {
        attr.parse_nested_meta(|meta| {
            if meta.path.is_ident("crossing") {
                let word: Ident = meta.value()?.parse()?;
                crossing = match word.to_string().as_str() {
                    "falling" => Crossing::Falling,
                    "rising" => Crossing::Rising,
                    "either" => Crossing::Either,
                    _ => {
                        return Err(syn::Error::new(
                            word.span(),
                            "the crossing is one of: falling, rising, either",
                        ))
                    }
                };
                Ok(())
            } else if meta.path.is_ident("action") {
                action = parse_action(meta.value()?)?;
                Ok(())
            } else {
                Err(meta.error(
                    "unknown key in #[event]; the keys are: crossing = falling|rising|either, action = record|stop|reflect(speed, restitution)|switch(constant, value)",
                ))
            }
        })?;
    }
    Ok(Role::Event { crossing, action })
}

fn parse_action(input: syn::parse::ParseStream<'_>) -> syn::Result<Action> {
    let word: Ident = input.parse()?;
    let pair = |input: syn::parse::ParseStream<'_>| -> syn::Result<(Ident, Expr)> {
        let content;
        syn::parenthesized!(content in input);
        let name = content.call(Ident::parse_any_ident)?;
        content.parse::<syn::Token![,]>()?;
        let value: Expr = content.parse()?;
        Ok((name, value))
    };
    match word.to_string().as_str() {
        "record" => Ok(Action::Record),
        "stop" => Ok(Action::Stop),
        "reflect" => {
            let (speed, restitution) = pair(input)?;
            Ok(Action::Reflect { speed, restitution })
        }
        "switch" => {
            let (constant, value) = pair(input)?;
            Ok(Action::Switch { constant, value })
        }
        _ => Err(syn::Error::new(
            word.span(),
            "the action is one of: record, stop, reflect(speed, restitution), switch(constant, value)",
        )),
    }
}
