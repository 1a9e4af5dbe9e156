//! The energies form at expansion: the energy functions' bodies read symbolically
//! ([`crate::energies`]), Lagrange's method of [`resonance_sym`] applied to them, and
//! the equations emitted as Rust source ([`resonance_sym::emit::RustSource`]) for the
//! generated module (`derived_code`).
//!
//! A body that cannot be read is reported on its token; a derivation that fails (a
//! singular mass matrix, a dissipation term without a speed) on the energy function it
//! is about, with the symbolic engine's message.

use proc_macro2::Span;
use resonance_sym::emit::RustSource;
use resonance_sym::{EquationsOfMotion, Expr, Lagrange, Scope};

use crate::errors::Errors;
use crate::model::{Definition, Energy, Function, Group, Role};
use crate::validate::Checked;

/// The equations of an energies-form definition, derived and emitted.
pub struct Derived {
    /// The constants, coordinates and speeds, in the order of the emitted `p`, `q`, `u`.
    pub constants: Vec<String>,
    /// The coordinates, in order.
    pub coordinates: Vec<String>,
    /// Their speeds, in the same order.
    pub speeds: Vec<String>,
    /// The emitted functions of the equations `M(q, t) q'' = f(q, q', t)`; when a
    /// generalized force depends on time, their `measurements` are its time-dependent
    /// terms, one per entry of `driven`.
    pub source: String,
    /// The emitted functions of the equations without those terms (`None` when there are
    /// none): what an equilibrium and a linearization read.
    pub at_rest: Option<String>,
    /// The coordinates (by position) with a time-dependent force, in the order of the
    /// emitted `measurements`.
    pub driven: Vec<usize>,
    /// The equations as the symbolic engine prints them.
    pub text: String,
    /// The equations in LaTeX.
    pub latex: String,
}

/// Whether the definition is in the energies form.
pub fn is_energies(def: &Definition) -> bool {
    def.functions.iter().any(|f| f.role.is_symbolic())
}

/// Derives the equations of `def` (checked without errors); reports what fails.
pub fn derive(def: &Definition, checked: &Checked, errors: &mut Errors) -> Option<Derived> {
    let kinetic = def.functions.iter().find(|f| {
        matches!(
            f.role,
            Role::Energy {
                kind: Energy::Kinetic,
                ..
            }
        )
    })?;
    let fail = |errors: &mut Errors, span: Span, e: resonance_sym::Error| {
        errors.at(
            span,
            format!("the equations of motion cannot be derived from these energies: {e}"),
        );
    };
    let (scope, constants, coordinates, speeds) = match scope(def, checked) {
        Ok(s) => s,
        Err(e) => {
            fail(errors, def.module.span(), e);
            return None;
        }
    };
    let mut lagrange = match Lagrange::new(&scope) {
        Ok(l) => l,
        Err(e) => {
            fail(errors, kinetic.ident.span(), e);
            return None;
        }
    };
    let mut read_all = true;
    for f in def.functions.iter().filter(|f| f.role.is_symbolic()) {
        let Some(value) = read(f, &scope, errors) else {
            read_all = false;
            continue;
        };
        let added = match &f.role {
            Role::Energy { kind, .. } => match kind {
                Energy::Kinetic => lagrange.kinetic_energy(value),
                Energy::Potential => lagrange.potential_energy(value),
                Energy::Dissipation => lagrange.dissipation(value),
            },
            Role::GeneralizedForce { coordinate, .. } => {
                lagrange.generalized_force(&crate::parse::name_of(coordinate), value)
            }
            _ => continue,
        };
        if let Err(e) = added {
            fail(errors, f.ident.span(), e);
            read_all = false;
        }
    }
    if !read_all {
        return None;
    }
    let eom = match lagrange.equations_of_motion() {
        Ok(eom) => eom,
        Err(e) => {
            fail(errors, kinetic.ident.span(), e);
            return None;
        }
    };
    match emit(&eom) {
        Ok((source, at_rest, driven)) => Some(Derived {
            constants,
            coordinates,
            speeds,
            source,
            at_rest,
            driven,
            text: eom.to_string(),
            latex: eom.to_latex(),
        }),
        Err(e) => {
            fail(errors, kinetic.ident.span(), e);
            None
        }
    }
}

type Names = Vec<String>;

/// The scope of the definition's names: its constants, and its coordinates with their
/// speeds, in declaration order (the model's order).
fn scope(
    def: &Definition,
    checked: &Checked,
) -> Result<(Scope, Names, Names, Names), resonance_sym::Error> {
    let mut scope = Scope::new();
    let constants: Vec<String> = def.group(Group::Constant).map(|q| q.name.clone()).collect();
    scope.constants(constants.iter().map(String::as_str))?;
    let speeds: Vec<&str> = def.group(Group::Speed).map(|q| q.name.as_str()).collect();
    let (mut coordinates, mut paired) = (Vec::new(), Vec::new());
    for (c, s) in def.group(Group::Coordinate).zip(&checked.speed_of) {
        let Some(s) = s else { continue };
        scope.coordinate_with_speed(&c.name, speeds[*s])?;
        coordinates.push(c.name.clone());
        paired.push(speeds[*s].to_string());
    }
    Ok((scope, constants, coordinates, paired))
}

/// The body of `f` with its parameters bound to the scope's expressions.
fn read(f: &Function, scope: &Scope, errors: &mut Errors) -> Option<Expr> {
    let body = match &f.role {
        Role::Energy { body, .. } | Role::GeneralizedForce { body, .. } => body,
        _ => return None,
    };
    let mut params = Vec::with_capacity(f.params.len());
    for p in &f.params {
        let value = if p.name == "time" {
            Expr::time()
        } else {
            // Validation bound every parameter to a constant, coordinate or speed.
            scope.get(&p.name)?.clone()
        };
        params.push((p.name.clone(), value));
    }
    let what = format!("{} `{}`", f.role.label(), f.ident);
    crate::energies::read(body, &params, &what, errors)
}

/// The emitted source, the source at rest (when forces depend on time) and the driven
/// coordinates.
fn emit(
    eom: &EquationsOfMotion,
) -> Result<(String, Option<String>, Vec<usize>), resonance_sym::Error> {
    let (rest, driving) = eom.split_time();
    let driven: Vec<usize> = (0..driving.len())
        .filter(|&k| !driving[k].is_zero())
        .collect();
    let mut source = RustSource::new(eom);
    for &k in &driven {
        source.measurement(&format!("drive_{k}"), driving[k].clone())?;
    }
    let full = source.emit()?;
    let at_rest = if driven.is_empty() {
        None
    } else {
        Some(RustSource::new(&rest).emit()?)
    };
    Ok((full, at_rest, driven))
}

#[cfg(test)]
mod tests {
    use quote::quote;

    fn expand(body: proc_macro2::TokenStream) -> String {
        crate::system(Default::default(), quote!(mod sys { #body })).to_string()
    }

    #[test]
    fn a_pendulum_is_derived_and_emitted() {
        let out = expand(quote! {
            #[constant] const m: f64 = 1.0;
            #[constant] const l: f64 = 2.0;
            #[constant] const g: f64 = 9.81;
            #[coordinate(speed = omega)] const theta: f64 = 0.1;
            #[speed] const omega: f64 = 0.0;
            #[kinetic] fn t(m: f64, l: f64, omega: f64) -> f64 { m * (l * omega).powi(2) / 2.0 }
            #[potential] fn v(m: f64, g: f64, l: f64, theta: f64) -> f64 { -m * g * l * theta.cos() }
        });
        assert!(!out.contains("compile_error"), "{out}");
        assert!(out.contains("pub mod __equations"));
        assert!(out.contains("l^2*m*omega' + g*l*m*sin(theta) = 0"), "{out}");
    }

    #[test]
    fn a_failed_derivation_is_reported_with_the_engine_message() {
        let out = expand(quote! {
            #[constant] const m: f64 = 1.0;
            #[coordinate(speed = v)] const x: f64 = 0.0;
            #[speed] const v: f64 = 0.0;
            #[coordinate(speed = w)] const y: f64 = 0.0;
            #[speed] const w: f64 = 0.0;
            #[kinetic] fn t(m: f64, v: f64) -> f64 { m * v * v / 2.0 }
        });
        assert!(
            out.contains("the equations of motion cannot be derived from these energies: "),
            "{out}"
        );
        assert!(out.contains("'w'"), "{out}");
    }
}
