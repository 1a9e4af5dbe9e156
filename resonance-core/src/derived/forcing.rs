//! The time-dependent generalized forces of a linearization as the linear system's
//! forcing: each term of the form `c tᵏ` joins one exact polynomial, each `A cos(w t + φ)`
//! or `A sin(w t + φ)` one exact [`Harmonic`] per frequency, and whatever else remains
//! (`exp(-a t)`, `cos(w t²)`) one compiled closure of the constants and `time`, followed
//! by the core's first-order hold.

use std::sync::Arc;

use resonance_sym::{Expr, Func, Node, Program};

use super::{parameter_name, Shared};
use crate::error::Result;
use crate::linear::{Forcing, Harmonic};

/// The forcing that `force` (an expression of the `constants` and time) is, with the
/// constants at `values`: exact inputs where the terms allow, one closure for the rest.
pub(super) fn forcing_of(force: &Expr, constants: &[Expr], values: &[f64]) -> Result<Vec<Forcing>> {
    let time = Expr::time();
    let terms = match force.node() {
        Node::Add(terms) => terms.clone(),
        _ if force.is_zero() => Vec::new(),
        _ => vec![force.clone()],
    };
    let value = |e: &Expr| -> Result<f64> { Ok(e.eval(constants, values)?) };
    let mut polynomial: Vec<f64> = Vec::new();
    let mut harmonics: Vec<Harmonic> = Vec::new();
    let mut rest: Vec<Expr> = Vec::new();
    for term in terms {
        let (coefficient, timed) = split_factors(&term, &time);
        match timed.as_slice() {
            [] => add_power(&mut polynomial, 0, value(&coefficient)?),
            [t] if *t == time => add_power(&mut polynomial, 1, value(&coefficient)?),
            [t] if power_of_time(t, &time).is_some() => {
                let k = power_of_time(t, &time).unwrap_or(0);
                add_power(&mut polynomial, k, value(&coefficient)?)
            }
            [t] => match sinusoid(t, &time)? {
                Some((f, rate, phase)) => {
                    let (a, w, phi) = (value(&coefficient)?, value(&rate)?, value(&phase)?);
                    add_harmonic(&mut harmonics, f, a, w, phi);
                }
                None => rest.push(term.clone()),
            },
            _ => rest.push(term.clone()),
        }
    }
    let mut out = Vec::new();
    if polynomial.iter().any(|c| *c != 0.0) {
        out.push(Forcing::polynomial(polynomial));
    }
    out.extend(harmonics.into_iter().map(Forcing::from));
    if !rest.is_empty() {
        let e = Expr::sum(rest);
        let mut inputs = constants.to_vec();
        inputs.push(time);
        let arguments: Vec<String> = inputs.iter().map(parameter_name).collect();
        let program = Shared::new(Program::compile(std::slice::from_ref(&e), &inputs)?);
        out.push(Forcing::from_arguments(
            arguments,
            Arc::new(move |args: &[f64]| program.eval(args, |out| out[0])),
        ));
    }
    Ok(out)
}

/// The time-free factors of a term (multiplied) and the factors with time.
fn split_factors(term: &Expr, time: &Expr) -> (Expr, Vec<Expr>) {
    let factors = match term.node() {
        Node::Mul(factors) => factors.clone(),
        _ => vec![term.clone()],
    };
    let (timed, fixed): (Vec<Expr>, Vec<Expr>) =
        factors.into_iter().partition(|f| f.depends_on(time));
    (Expr::product(fixed), timed)
}

/// `k` when `e` is `time^k` for a positive integer `k`.
fn power_of_time(e: &Expr, time: &Expr) -> Option<usize> {
    match e.node() {
        Node::Pow(b, x) if b == time => x
            .as_number()
            .and_then(|n| n.as_integer())
            .and_then(|k| usize::try_from(k).ok())
            .filter(|k| *k >= 1),
        _ => None,
    }
}

/// `(f, w, φ)` when `e` is `f(w t + φ)` with f sine or cosine and w, φ free of time.
fn sinusoid(e: &Expr, time: &Expr) -> Result<Option<(Func, Expr, Expr)>> {
    let Node::Function(f @ (Func::Sin | Func::Cos), arg) = e.node() else {
        return Ok(None);
    };
    let rate = arg.diff(time)?;
    if rate.depends_on(time) {
        return Ok(None);
    }
    let phase = arg.subs(&[(time.clone(), Expr::int(0))]);
    Ok(Some((*f, rate, phase)))
}

fn add_power(polynomial: &mut Vec<f64>, k: usize, c: f64) {
    if polynomial.len() <= k {
        polynomial.resize(k + 1, 0.0);
    }
    polynomial[k] += c;
}

/// Adds `a f(w t + φ)` to the harmonic of frequency |w|.
fn add_harmonic(harmonics: &mut Vec<Harmonic>, f: Func, a: f64, w: f64, phi: f64) {
    // cos(w t + φ) = cos φ cos(w t) − sin φ sin(w t); sin(w t + φ) = sin φ cos(w t) +
    // cos φ sin(w t); a negative w flips the sign of sin(w t).
    let (cosine, mut sine) = match f {
        Func::Cos => (a * phi.cos(), -a * phi.sin()),
        _ => (a * phi.sin(), a * phi.cos()),
    };
    let frequency = w.abs();
    if w < 0.0 {
        sine = -sine;
    }
    if frequency == 0.0 {
        sine = 0.0;
    }
    match harmonics.iter_mut().find(|h| h.frequency == frequency) {
        Some(h) => {
            h.cosine += cosine;
            h.sine += sine;
        }
        None => harmonics.push(Harmonic {
            frequency,
            cosine,
            sine,
        }),
    }
}
