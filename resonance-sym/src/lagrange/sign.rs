//! The sign an expression has for every positive value of the constants, whatever the
//! coordinates, speeds and time: enough to see that an inertia cannot be positive
//! (`-m`, `-m*l^2`), not a decision procedure (unknown when in doubt).

use crate::expr::{Expr, Func, Node};

/// What is known of the sign.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Sign {
    Zero,
    Positive,
    NonNegative,
    Negative,
    NonPositive,
    Unknown,
}

impl Sign {
    fn flip(self) -> Sign {
        match self {
            Sign::Positive => Sign::Negative,
            Sign::NonNegative => Sign::NonPositive,
            Sign::Negative => Sign::Positive,
            Sign::NonPositive => Sign::NonNegative,
            other => other,
        }
    }

    fn times(self, other: Sign) -> Sign {
        use Sign::*;
        match (self, other) {
            (Zero, _) | (_, Zero) => Zero,
            (Unknown, _) | (_, Unknown) => Unknown,
            (Positive, s) | (s, Positive) => s,
            (Negative, s) | (s, Negative) => s.flip(),
            (NonNegative, NonNegative) | (NonPositive, NonPositive) => NonNegative,
            _ => NonPositive,
        }
    }

    fn plus(self, other: Sign) -> Sign {
        use Sign::*;
        match (self, other) {
            (Zero, s) | (s, Zero) => s,
            (Positive, Positive | NonNegative) | (NonNegative, Positive) => Positive,
            (NonNegative, NonNegative) => NonNegative,
            (Negative, Negative | NonPositive) | (NonPositive, Negative) => Negative,
            (NonPositive, NonPositive) => NonPositive,
            _ => Unknown,
        }
    }

    /// Whether no positive constants make the value positive.
    pub(super) fn never_positive(self) -> bool {
        matches!(self, Sign::Zero | Sign::Negative | Sign::NonPositive)
    }
}

/// The sign of `e` for positive constants.
pub(super) fn sign(e: &Expr) -> Sign {
    match e.node() {
        Node::Number(n) if n.is_zero() => Sign::Zero,
        Node::Number(n) if n.is_negative() => Sign::Negative,
        Node::Number(_) | Node::Pi | Node::Constant(_) => Sign::Positive,
        Node::Time | Node::Coordinate { .. } | Node::Atan2(..) => Sign::Unknown,
        Node::Add(terms) => terms
            .iter()
            .map(sign)
            .reduce(Sign::plus)
            .unwrap_or(Sign::Zero),
        Node::Mul(factors) => factors.iter().map(sign).fold(Sign::Positive, Sign::times),
        Node::Pow(b, x) => {
            let base = sign(b);
            let even = x
                .as_number()
                .and_then(|n| n.as_integer())
                .map(|k| k % 2 == 0);
            match (base, even) {
                (Sign::Zero, _) => Sign::Zero,
                (Sign::Positive, _) => Sign::Positive,
                (Sign::Negative, Some(true)) => Sign::Positive,
                (_, Some(true)) => Sign::NonNegative,
                (s, Some(false)) => s,
                _ => Sign::Unknown,
            }
        }
        Node::Function(Func::Exp | Func::Cosh, _) => Sign::Positive,
        Node::Function(Func::Abs, _) => Sign::NonNegative,
        Node::Function(..) => Sign::Unknown,
    }
}
