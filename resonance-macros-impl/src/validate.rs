//! The checks a `#[system]` definition must pass, each reported on the user's token: the
//! naming rules, speeds paired with their coordinates by name, one set of equations, the
//! return shape of every role, and every parameter bound to a declared name that its role
//! may read.

use std::collections::HashMap;

use proc_macro2::Span;
use syn::spanned::Spanned;

use crate::errors::Errors;
use crate::model::{Action, Definition, Energy, Function, Group, Role};
use crate::shapes;
use resonance_sym::names;

/// Which core model a definition becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// One coordinate, canonical coefficients.
    LinearOne,
    /// Canonical matrices.
    LinearMany,
    /// Explicit or mass matrix equations.
    NonLinear,
}

/// What the checks found out, for the expansion.
pub struct Checked {
    /// The model's family (nonlinear when the equations are missing).
    pub family: Family,
    /// How many coordinates.
    pub dof: usize,
    /// For each coordinate, in order, the position of its speed among the speeds.
    pub speed_of: Vec<Option<usize>>,
    /// The equations derived from the energies (the energies form, once checked).
    pub derived: Option<crate::derive::Derived>,
}

/// What a name is, for binding parameters.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Quantity(Group),
    /// A measurement at this position; whether it varies with the state or time.
    Measurement(usize, bool),
    Time,
}

impl Kind {
    fn word(self) -> &'static str {
        match self {
            Kind::Quantity(g) => g.word(),
            Kind::Measurement(..) => "measurement",
            Kind::Time => "time",
        }
    }

    fn varies(self) -> bool {
        match self {
            Kind::Quantity(g) => g != Group::Constant,
            Kind::Measurement(_, v) => v,
            Kind::Time => true,
        }
    }
}

/// The declared names: what each is, where, and their order.
#[derive(Default)]
struct Declared {
    kinds: HashMap<String, (Kind, Span)>,
    order: Vec<String>,
}

/// Runs every check, adding what fails to `errors`.
pub fn validate(def: &Definition, errors: &mut Errors) -> Checked {
    let mut declared = Declared::default();
    let declare = |declared: &mut Declared,
                   errors: &mut Errors,
                   name: &str,
                   kind: Kind,
                   span: Span| {
        let Declared {
            kinds: declared,
            order,
        } = declared;
        if let Some((existing, _)) = declared.get(name) {
            errors.at(
                span,
                format!(
                    "'{name}' is already {} of this system: names must be unique across constants, coordinates, speeds and measurements; rename one of them",
                    names::with_article(existing.word())
                ),
            );
        } else {
            declared.insert(name.to_string(), (kind, span));
            order.push(name.to_string());
        }
    };
    for q in &def.quantities {
        if let Err(e) = names::check_name(&q.name, q.group.word()) {
            errors.at(q.ident.span(), e);
        }
        if !is_f64(&q.ty) {
            errors.at(
                q.ty.span(),
                format!(
                    "the {} '{}' is a number: declare it `const {}: f64 = ...;`",
                    q.group.word(),
                    q.name,
                    q.ident
                ),
            );
        }
        declare(
            &mut declared,
            errors,
            &q.name,
            Kind::Quantity(q.group),
            q.ident.span(),
        );
    }
    let speed_of = pair_speeds(def, errors);
    let dof = speed_of.len();

    // Measurements: named by their function, varying when they read the state or time.
    let mut measurements: Vec<(String, bool)> = Vec::new();
    for (i, m) in def.measurements().enumerate() {
        if let Err(e) = names::check_name(&m.name, "measurement") {
            errors.at(m.ident.span(), e);
        }
        let varies = m
            .params
            .iter()
            .any(|p| match declared.kinds.get(base(&p.name).0) {
                Some((k, _)) => k.varies(),
                None => p.name == "time",
            });
        declare(
            &mut declared,
            errors,
            &m.name,
            Kind::Measurement(i, varies),
            m.ident.span(),
        );
        measurements.push((m.name.clone(), varies));
    }
    let lookup = |name: &str| -> Option<Kind> {
        if name == "time" {
            return Some(Kind::Time);
        }
        declared.kinds.get(name).map(|(k, _)| *k)
    };
    let order = &declared.order;

    let family = family(def, dof, errors);
    let mut drawing: Option<&Function> = None;
    let mut measurement_index = 0;
    for f in &def.functions {
        if let Some(number) = &f.number_type {
            crate::generic::check(f, number, dof.max(1), errors);
        } else if let Err(message) = shapes::check(&f.role, f.output.as_ref(), dof.max(1)) {
            let span = f.output.as_ref().map_or(f.ident.span(), |t| t.span());
            errors.at(span, message);
        }
        let own = if f.role.is_measurement() {
            measurement_index += 1;
            Some(measurement_index - 1)
        } else {
            None
        };
        check_targets(f, family, &lookup, errors);
        if matches!(f.role, Role::Drawing) {
            if let Some(first) = drawing {
                errors.at(
                    f.role_span,
                    format!(
                        "`{}` is a second configuration drawing function: `{}` draws this system already; keep one",
                        f.ident, first.ident
                    ),
                );
            }
            drawing = Some(f);
            if !f.params.iter().any(|p| p.canvas) {
                errors.at(
                    f.ident.span(),
                    format!(
                        "the configuration drawing function `{}` draws on a canvas: add the parameter `canvas: &mut Canvas`",
                        f.ident
                    ),
                );
            }
        }
        for p in &f.params {
            if p.canvas {
                if !matches!(f.role, Role::Drawing) {
                    errors.at(
                        p.ty.span(),
                        format!(
                            "only a configuration drawing function takes a `&mut` canvas; the {} `{}` takes `f64` values bound by name",
                            f.role.label(),
                            f.ident
                        ),
                    );
                }
                continue;
            }
            let (name, series) = base(&p.name);
            if series.is_some() && !matches!(f.role, Role::Drawing) {
                errors.at(
                    p.ident.span(),
                    format!(
                        "'{}' is a series, which only a configuration drawing function reads; the {} `{}` reads values now: write '{name}'",
                        p.name,
                        f.role.label(),
                        f.ident
                    ),
                );
                continue;
            }
            let Some(kind) = lookup(name) else {
                errors.at(p.ident.span(), unknown(f, &p.name, name, series, order));
                continue;
            };
            if let (Some(own), Kind::Measurement(i, _)) = (own, kind)
                && i >= own
            {
                let what = if i == own {
                    "itself".to_string()
                } else {
                    format!("'{name}', which is declared below it")
                };
                errors.at(
                        p.ident.span(),
                        format!(
                            "the measurement '{}' reads {what}; a measurement reads only the measurements declared above it, so move '{name}' up",
                            f.name
                        ),
                    );
            }
            if f.role.is_symbolic() {
                symbolic_parameter(f, name, kind, p.ident.span(), errors);
            }
            let constants_only = match f.role {
                Role::Coefficients | Role::Matrices => Some(
                    "coefficients are constants (a coefficient that changes with the state makes the system nonlinear: use #[equations] or #[mass_matrix_equations])",
                ),
                _ => None,
            };
            if let Some(why) = constants_only
                && kind.varies()
            {
                errors.at(
                    p.ident.span(),
                    format!(
                        "the {} `{}` reads the {} '{name}'; {why}",
                        f.role.label(),
                        f.ident,
                        varying_word(kind)
                    ),
                );
            }
            if matches!(f.role, Role::Forcing { .. })
                && matches!(kind, Kind::Quantity(Group::Coordinate | Group::Speed))
                    | matches!(kind, Kind::Measurement(_, true))
            {
                errors.at(
                    p.ident.span(),
                    format!(
                        "the forcing function `{}` reads the {} '{name}'; a forcing is a function of time and constants (a force that depends on the state belongs in the stiffness or damping)",
                        f.ident,
                        varying_word(kind)
                    ),
                );
            }
        }
    }
    Checked {
        family,
        dof,
        speed_of,
        derived: None,
    }
}

/// What an energy function may read: constants, coordinates, speeds (not the potential)
/// and `time`, never a measurement (its body is read symbolically).
fn symbolic_parameter(f: &Function, name: &str, kind: Kind, span: Span, errors: &mut Errors) {
    let what = format!("{} `{}`", f.role.label(), f.ident);
    match kind {
        Kind::Measurement(..) => errors.at(
            span,
            format!(
                "the {what} reads the measurement '{name}'; an energy is read symbolically and reads constants, coordinates, speeds and `time` only: write the measurement's expression in its body"
            ),
        ),
        Kind::Quantity(Group::Speed)
            if matches!(
                f.role,
                Role::Energy {
                    kind: Energy::Potential,
                    ..
                }
            ) =>
        {
            errors.at(
                span,
                format!(
                    "the {what} reads the speed '{name}'; a potential energy depends on the coordinates, constants and time only (put terms with speeds in the #[kinetic] energy, damping in the #[dissipation] function)"
                ),
            )
        }
        _ => {}
    }
}

fn varying_word(kind: Kind) -> &'static str {
    match kind {
        Kind::Measurement(..) => "measurement of the state",
        k => k.word(),
    }
}

fn is_f64(ty: &syn::Type) -> bool {
    matches!(ty, syn::Type::Path(p) if p.qself.is_none() && p.path.is_ident("f64"))
}

/// A drawing name without its series suffix, and the suffix.
fn base(name: &str) -> (&str, Option<&'static str>) {
    for suffix in ["__hist", "__futr"] {
        if let Some(b) = name.strip_suffix(suffix) {
            return (b, Some(suffix));
        }
    }
    (name, None)
}

/// The message for a parameter that binds to nothing.
fn unknown(
    f: &Function,
    written: &str,
    name: &str,
    series: Option<&str>,
    order: &[String],
) -> String {
    let mut valid: Vec<&str> = order.iter().map(String::as_str).collect();
    valid.push("time");
    let suggestion = names::closest(name, valid.iter().copied())
        .map(|s| format!(" (did you mean '{s}{}'?)", series.unwrap_or("")))
        .unwrap_or_default();
    let extra = if matches!(f.role, Role::Drawing) {
        ", or any of them with __hist or __futr for its series"
    } else {
        ""
    };
    format!(
        "unknown name '{written}' in the {} `{}`{suggestion}; a parameter binds by its name to one of: {}{extra}",
        f.role.label(),
        f.ident,
        names::list(&valid)
    )
}

/// Pairs every coordinate with the speed it names; reports speeds left without one.
fn pair_speeds(def: &Definition, errors: &mut Errors) -> Vec<Option<usize>> {
    let speeds: Vec<&str> = def.group(Group::Speed).map(|q| q.name.as_str()).collect();
    let mut claimed: Vec<Option<&syn::Ident>> = vec![None; speeds.len()];
    let mut pairs = Vec::new();
    for c in def.group(Group::Coordinate) {
        let Some(speed) = &c.speed else {
            let hint = def
                .group(Group::Speed)
                .map(|s| s.name.clone())
                .next()
                .unwrap_or_else(|| format!("{}_dot", c.name));
            errors.at(
                c.attr_span,
                format!(
                    "the coordinate '{}' needs its speed, named: #[coordinate(speed = {hint})], with `#[speed] const {hint}: f64 = 0.0;` (a speed is paired with its coordinate by name, never by order)",
                    c.name
                ),
            );
            pairs.push(None);
            continue;
        };
        let name = crate::parse::name_of(speed);
        match speeds.iter().position(|s| *s == name) {
            Some(i) => {
                if let Some(first) = claimed[i] {
                    errors.at(
                        speed.span(),
                        format!(
                            "the speed '{name}' is already the speed of the coordinate '{first}'; each coordinate has its own speed"
                        ),
                    );
                    pairs.push(None);
                } else {
                    claimed[i] = Some(&c.ident);
                    pairs.push(Some(i));
                }
            }
            None => {
                let other = def.quantities.iter().find(|q| q.name == name);
                let message = match other {
                    Some(q) => format!(
                        "'{name}' is a {}, not a speed; the speed of '{}' is declared `#[speed] const {name}: f64 = 0.0;`",
                        q.group.word(),
                        c.name
                    ),
                    None => {
                        let close = names::closest(&name, speeds.iter().copied())
                            .map(|s| format!(" (did you mean '{s}'?)"))
                            .unwrap_or_default();
                        format!(
                            "the coordinate '{}' names its speed '{name}', which is not declared{close}; declare it: `#[speed] const {name}: f64 = 0.0;`",
                            c.name
                        )
                    }
                };
                errors.at(speed.span(), message);
                pairs.push(None);
            }
        }
    }
    // Which coordinate a speed left over belongs to is clear when one of each is left.
    let unclaimed = claimed.iter().filter(|c| c.is_none()).count();
    let free: Vec<&str> = def
        .group(Group::Coordinate)
        .zip(&pairs)
        .filter(|(_, p)| p.is_none())
        .map(|(c, _)| c.name.as_str())
        .collect();
    for (s, claimed) in def.group(Group::Speed).zip(&claimed) {
        if claimed.is_none() {
            let free = match free.as_slice() {
                [one] if unclaimed == 1 => format!(" on '{one}'"),
                _ => String::new(),
            };
            errors.at(
                s.ident.span(),
                format!(
                    "the speed '{}' has no coordinate: name it in its coordinate's attribute, #[coordinate(speed = {})]{free} (a speed is paired with its coordinate by name, never by order)",
                    s.name, s.ident
                ),
            );
        }
    }
    pairs
}

/// The family from the one equations role; reports none, two, and a wrong count of
/// coordinates.
fn family(def: &Definition, dof: usize, errors: &mut Errors) -> Family {
    let equations: Vec<&Function> = def
        .functions
        .iter()
        .filter(|f| f.role.is_equations())
        .collect();
    if dof == 0 {
        errors.at(
            def.module.span(),
            "this system declares no coordinate: add one with its speed, `#[coordinate(speed = v)] const x: f64 = 0.0;` and `#[speed] const v: f64 = 0.0;`",
        );
    }
    let symbolic: Vec<&Function> = def
        .functions
        .iter()
        .filter(|f| f.role.is_symbolic() && !f.role.is_equations())
        .collect();
    if let (Some(f), Some(first)) = (symbolic.first(), equations.first())
        && !first.role.is_symbolic()
    {
        errors.at(
                f.role_span,
                format!(
                    "#[{}] belongs to the energies form, whose equations are derived from a #[kinetic] energy, and this system's equations are given by `{}` (#[{}]): keep one form",
                    f.role.attribute(),
                    first.ident,
                    first.role.attribute()
                ),
            );
    }
    let Some(first) = equations.first() else {
        if let Some(f) = symbolic.first() {
            errors.at(
                f.role_span,
                format!(
                    "the energies form derives the equations from the kinetic energy, and this system has none: add `#[kinetic] fn kinetic_energy(...) -> f64` beside the {} `{}`",
                    f.role.label(),
                    f.ident
                ),
            );
            return Family::NonLinear;
        }
        errors.at(
            def.module.span(),
            "this system has no equations: mark one function #[canonical_coefficients] (linear, one coordinate), #[canonical_matrices] (linear, many), #[equations] or #[mass_matrix_equations] (nonlinear)",
        );
        return Family::NonLinear;
    };
    for f in &equations[1..] {
        errors.at(
            f.role_span,
            format!(
                "`{}` gives this system's equations a second time: `{}` (#[{}]) gives them already; a system has one set of equations, so keep one",
                f.ident,
                first.ident,
                first.role.attribute()
            ),
        );
    }
    match first.role {
        Role::Coefficients => {
            if dof > 1 {
                errors.at(
                    first.role_span,
                    format!(
                        "#[canonical_coefficients] gives (m, c, k) of one coordinate, and this system has {dof}: use #[canonical_matrices] and return (M, C, K) as [[f64; {dof}]; {dof}] arrays"
                    ),
                );
            }
            Family::LinearOne
        }
        Role::Matrices => Family::LinearMany,
        _ => Family::NonLinear,
    }
}

/// The names that forcing, friction and events act on.
fn check_targets(
    f: &Function,
    family: Family,
    lookup: &dyn Fn(&str) -> Option<Kind>,
    errors: &mut Errors,
) {
    let linear = family != Family::NonLinear;
    let mut expect = |ident: &syn::Ident, group: Group| {
        let name = crate::parse::name_of(ident);
        match lookup(&name) {
            Some(Kind::Quantity(g)) if g == group => {}
            Some(other) => errors.at(
                ident.span(),
                format!(
                    "'{name}' is {}, and the {} `{}` acts on a {}",
                    names::with_article(other.word()),
                    f.role.label(),
                    f.ident,
                    group.word()
                ),
            ),
            None => errors.at(
                ident.span(),
                format!(
                    "the {} `{}` acts on '{name}', which is not a declared {}",
                    f.role.label(),
                    f.ident,
                    group.word()
                ),
            ),
        }
    };
    match &f.role {
        Role::Forcing { coordinate } => {
            expect(coordinate, Group::Coordinate);
            if !linear {
                errors.at(
                    f.role_span,
                    "#[forcing] attaches a force to a linear system; in a nonlinear system, write the force in the equations (they may read `time`)",
                );
            }
        }
        Role::GeneralizedForce { coordinate, .. } => expect(coordinate, Group::Coordinate),
        Role::Friction { speed } => {
            expect(speed, Group::Speed);
            if linear {
                errors.at(
                    f.role_span,
                    "#[friction] needs a nonlinear system (#[equations] or #[mass_matrix_equations]): Coulomb friction is not linear",
                );
            }
        }
        Role::Event { action, .. } => {
            match action {
                Action::Reflect { speed, .. } => expect(speed, Group::Speed),
                Action::Switch { constant, .. } => expect(constant, Group::Constant),
                Action::Record | Action::Stop => {}
            }
            if linear {
                errors.at(
                    f.role_span,
                    "#[event] needs a nonlinear system (#[equations] or #[mass_matrix_equations]), which is integrated step by step",
                );
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The messages for `body` inside a `#[system]` module.
    fn messages(body: proc_macro2::TokenStream) -> Vec<String> {
        let module: syn::ItemMod = syn::parse2(quote::quote!(mod sys { #body })).unwrap();
        let mut errors = Errors::default();
        let parsed = crate::parse::parse(module, &mut errors).unwrap();
        validate(&parsed.definition, &mut errors);
        errors.messages()
    }

    #[test]
    fn a_valid_definition_has_no_errors() {
        let found = messages(quote::quote! {
            #[constant] const k: f64 = 1.0;
            #[coordinate(speed = v)] const x: f64 = 0.0;
            #[speed] const v: f64 = 0.0;
            #[equations] fn f(k: f64, x: f64, v: f64, time: f64) -> [f64; 2] { [v, -k * x + time] }
            #[measurement] fn e(k: f64, x: f64) -> f64 { k * x * x / 2.0 }
            #[measurement] fn twice(e: f64) -> f64 { 2.0 * e }
        });
        assert!(found.is_empty(), "{found:?}");
    }

    #[test]
    fn every_mistake_is_reported_together() {
        let found = messages(quote::quote! {
            #[constant] const mass: f64 = 1.0;
            #[constant] const mass: f64 = 2.0;
            #[coordinate(speed = velocity)] const position: f64 = 0.0;
            #[speed] const velocity: f64 = 0.0;
            #[speed] const spare: f64 = 0.0;
            #[measurement] fn early(late: f64) -> f64 { late }
            #[measurement] fn late(position: f64) -> f64 { position }
            #[canonical_coefficients] fn c(mas: f64, position: f64) -> (f64, f64, f64) { (mas, 0.0, position) }
        });
        assert_eq!(
            found,
            [
                "'mass' is already a constant of this system: names must be unique across constants, coordinates, speeds and measurements; rename one of them",
                "the speed 'spare' has no coordinate: name it in its coordinate's attribute, #[coordinate(speed = spare)] (a speed is paired with its coordinate by name, never by order)",
                "the measurement 'early' reads 'late', which is declared below it; a measurement reads only the measurements declared above it, so move 'late' up",
                "unknown name 'mas' in the canonical coefficients function `c` (did you mean 'mass'?); a parameter binds by its name to one of: mass, position, velocity, spare, early, late, time",
                "the canonical coefficients function `c` reads the coordinate 'position'; coefficients are constants (a coefficient that changes with the state makes the system nonlinear: use #[equations] or #[mass_matrix_equations])",
            ]
        );
    }

    #[test]
    fn drawings_read_series_and_take_a_canvas() {
        let found = messages(quote::quote! {
            #[constant] const l: f64 = 1.0;
            #[coordinate(speed = w)] const theta: f64 = 0.0;
            #[speed] const w: f64 = 0.0;
            #[equations] fn f(w: f64, theta: f64) -> [f64; 2] { [w, -theta] }
            #[configuration_drawing] fn draw(theta__hist: &[f64], l: f64, canvas: &mut Canvas) {}
            #[measurement] fn m(theta__hist: f64) -> f64 { theta__hist }
            #[configuration_drawing] fn again(thet__futr: f64) {}
        });
        assert_eq!(found.len(), 4, "{found:?}");
        assert!(found[0].starts_with(
            "'theta__hist' is a series, which only a configuration drawing function reads"
        ));
        assert!(found[1].starts_with("`again` is a second configuration drawing function"));
        assert!(
            found[2].starts_with("the configuration drawing function `again` draws on a canvas")
        );
        assert!(found[3].contains("unknown name 'thet__futr' in the configuration drawing function `again` (did you mean 'theta__futr'?)"));
    }
}
