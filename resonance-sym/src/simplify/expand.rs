//! The opt-in expansion: products and integer powers of sums multiplied out.

use super::functions::{atan2, function};
use super::powers::pow;
use super::products::mul;
use super::sums::add;
use crate::expr::{Expr, FastMap, Node};
use crate::number::Number;

impl Expr {
    /// Multiplies out products and integer powers of sums (the trigonometric contractions
    /// then apply to the expanded sum). Opt-in because it can grow an expression a lot.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["l1", "l2"])?;
    /// s.coordinates(["q1", "q2"])?;
    /// let e = s.parse("(l1*cos(q1) + l2*cos(q2))^2 + (l1*sin(q1) + l2*sin(q2))^2")?;
    /// assert_eq!(e.expand().to_string(), "l1^2 + l2^2 + 2*l1*l2*cos(q1 - q2)");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn expand(&self) -> Expr {
        let mut memo = FastMap::default();
        expand(self, &mut memo)
    }
}

fn expand(e: &Expr, memo: &mut FastMap<usize, Expr>) -> Expr {
    if let Some(v) = memo.get(&e.id()) {
        return v.clone();
    }
    let out = match e.node() {
        Node::Add(v) => add(v.iter().map(|t| expand(t, memo)).collect()),
        Node::Mul(v) => {
            let factors: Vec<Expr> = v.iter().map(|f| expand(f, memo)).collect();
            distribute(&factors)
        }
        Node::Pow(b, x) => {
            let b = expand(b, memo);
            let x = expand(x, memo);
            match (b.node(), x.as_number().and_then(Number::as_integer)) {
                (Node::Add(_), Some(k)) if (2..=64).contains(&k) => {
                    let mut acc = b.clone();
                    for _ in 1..k {
                        acc = distribute(&[acc, b.clone()]);
                    }
                    acc
                }
                (Node::Add(_), Some(k)) if (-64..=-2).contains(&k) => {
                    let mut acc = b.clone();
                    for _ in 1..-k {
                        acc = distribute(&[acc, b.clone()]);
                    }
                    pow(&acc, &Expr::int(-1))
                }
                _ => pow(&b, &x),
            }
        }
        Node::Function(f, x) => function(*f, &expand(x, memo)),
        Node::Atan2(y, x) => atan2(&expand(y, memo), &expand(x, memo)),
        _ => e.clone(),
    };
    memo.insert(e.id(), out.clone());
    out
}

/// The product of expanded factors, multiplied out over the sums among them.
fn distribute(factors: &[Expr]) -> Expr {
    let mut terms: Vec<Expr> = vec![Expr::int(1)];
    for f in factors {
        match f.node() {
            Node::Add(v) => {
                terms = terms
                    .iter()
                    .flat_map(|t| v.iter().map(move |u| mul(vec![t.clone(), u.clone()])))
                    .collect();
            }
            _ => {
                for t in &mut terms {
                    *t = mul(vec![t.clone(), f.clone()]);
                }
            }
        }
    }
    add(terms)
}
