//! The return shapes each role needs, checked on the written types so that a wrong shape
//! is reported on the user's return type, in the words of the role.

use quote::ToTokens;
use syn::{Expr, Type};

use crate::model::Role;

fn is_f64(ty: &Type) -> bool {
    match ty {
        Type::Path(p) => p.qself.is_none() && p.path.is_ident("f64"),
        Type::Paren(p) => is_f64(&p.elem),
        Type::Group(g) => is_f64(&g.elem),
        _ => false,
    }
}

/// The length of an array length written as an integer literal.
fn literal(len: &Expr) -> Option<usize> {
    match len {
        Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Int(i),
            ..
        }) => i.base10_parse().ok(),
        _ => None,
    }
}

/// `[elem; len]`: the element and the length, `None` for a length that is not a literal.
fn array(ty: &Type) -> Option<(&Type, Option<usize>)> {
    match ty {
        Type::Array(a) => Some((&a.elem, literal(&a.len))),
        _ => None,
    }
}

/// `[f64; n]` of the literal length `n` (or any length when `n` is not written as one).
fn vector(ty: &Type, n: usize) -> bool {
    matches!(array(ty), Some((e, len)) if is_f64(e) && len.is_none_or(|l| l == n))
}

/// `[[f64; n]; n]`.
fn square(ty: &Type, n: usize) -> bool {
    matches!(array(ty), Some((row, len)) if vector(row, n) && len.is_none_or(|l| l == n))
}

fn tuple(ty: &Type) -> Option<Vec<&Type>> {
    match ty {
        Type::Tuple(t) => Some(t.elems.iter().collect()),
        _ => None,
    }
}

fn coefficients(ty: &Type) -> bool {
    if let Type::Path(p) = ty {
        return p
            .path
            .segments
            .last()
            .is_some_and(|s| s.ident == "CanonicalCoefficients");
    }
    matches!(tuple(ty), Some(e) if e.len() == 3 && e.iter().all(|t| is_f64(t)))
}

/// Checks `output` for `role` with `dof` coordinates; the error says what was expected.
pub fn check(role: &Role, output: Option<&Type>, dof: usize) -> Result<(), String> {
    let expected = match role {
        Role::Drawing => {
            return match output {
                None => Ok(()),
                Some(_) => Err("a configuration drawing function draws on its canvas and returns nothing; remove the return type".to_string()),
            }
        }
        Role::Coefficients => "the coefficients (mass, damping, stiffness): `(f64, f64, f64)`".to_string(),
        Role::Matrices => format!(
            "the matrices (M, C, K) of its {dof} coordinates: `([[f64; {dof}]; {dof}], [[f64; {dof}]; {dof}], [[f64; {dof}]; {dof}])`"
        ),
        Role::Equations => format!(
            "the derivative of each of its {} states, coordinates then speeds: `[f64; {}]`",
            2 * dof,
            2 * dof
        ),
        Role::MassMatrix => format!(
            "the mass matrix and the forces of its {dof} coordinates: `([[f64; {dof}]; {dof}], [f64; {dof}])`"
        ),
        Role::Friction { .. } => "the friction level `f64`, or `(f64, f64)` for (kinetic, static)".to_string(),
        Role::Measurement { .. }
        | Role::Forcing { .. }
        | Role::Event { .. }
        | Role::Energy { .. }
        | Role::GeneralizedForce { .. } => "one number: `f64`".to_string(),
    };
    let Some(ty) = output else {
        return Err(format!("the {} must return {expected}", role.label()));
    };
    let fits = match role {
        Role::Coefficients => coefficients(ty),
        Role::Matrices => {
            matches!(tuple(ty), Some(e) if e.len() == 3 && e.iter().all(|t| square(t, dof)))
        }
        Role::Equations => vector(ty, 2 * dof),
        Role::MassMatrix => {
            matches!(tuple(ty), Some(e) if e.len() == 2 && square(e[0], dof) && vector(e[1], dof))
        }
        Role::Friction { .. } => {
            is_f64(ty)
                || matches!(tuple(ty), Some(e) if e.len() == 2 && e.iter().all(|t| is_f64(t)))
        }
        Role::Measurement { .. }
        | Role::Forcing { .. }
        | Role::Event { .. }
        | Role::Energy { .. }
        | Role::GeneralizedForce { .. } => is_f64(ty),
        Role::Drawing => true,
    };
    if fits {
        Ok(())
    } else {
        Err(format!(
            "the {} must return {expected}; this returns `{}`",
            role.label(),
            ty.to_token_stream()
                .to_string()
                .replace(" ;", ";")
                .replace("[ ", "[")
                .replace(" ]", "]")
        ))
    }
}

/// Whether a friction function returns `(kinetic, static)`.
pub fn is_pair(ty: Option<&Type>) -> bool {
    ty.and_then(tuple).is_some_and(|e| e.len() == 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ty(s: &str) -> Type {
        syn::parse_str(s).unwrap()
    }

    #[test]
    fn shapes_follow_the_number_of_coordinates() {
        let eq = Role::Equations;
        assert!(check(&eq, Some(&ty("[f64; 4]")), 2).is_ok());
        let err = check(&eq, Some(&ty("[f64; 3]")), 2).unwrap_err();
        assert_eq!(err, "the equations of motion must return the derivative of each of its 4 states, coordinates then speeds: `[f64; 4]`; this returns `[f64; 3]`");
        let mm = Role::MassMatrix;
        assert!(check(&mm, Some(&ty("([[f64; 2]; 2], [f64; 2])")), 2).is_ok());
        assert!(check(&mm, Some(&ty("([[f64; 2]; 2], [f64; 3])")), 2).is_err());
        assert!(check(&Role::Coefficients, Some(&ty("(f64, f64, f64)")), 1).is_ok());
        assert!(check(
            &Role::Coefficients,
            Some(&ty("resonance::CanonicalCoefficients")),
            1
        )
        .is_ok());
        assert!(check(&Role::Coefficients, Some(&ty("f64")), 1).is_err());
        assert!(check(&Role::Coefficients, None, 1)
            .unwrap_err()
            .starts_with("the canonical coefficients function must return"));
        let m3 = "([[f64; 3]; 3], [[f64; 3]; 3], [[f64; 3]; 3])";
        assert!(check(&Role::Matrices, Some(&ty(m3)), 3).is_ok());
        assert!(check(&Role::Matrices, Some(&ty(m3)), 2).is_err());
        assert!(check(&Role::Drawing, None, 1).is_ok());
    }
}
