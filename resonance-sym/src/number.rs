//! Numbers of the engine: exact rationals and floats.
//!
//! Rationals are `i64 / i64`, reduced, denominator positive. Every operation computes in
//! `i128` and checks the result: when it no longer fits in `i64` the result falls back to the
//! nearest float, so arithmetic never panics and never wraps silently. A float is contagious
//! (rational op float = float), as in SymPy. Float zero is stored as the exact zero.

use std::cmp::Ordering;
use std::fmt;
use std::hash::{Hash, Hasher};

/// An exact rational or a float.
#[derive(Clone, Copy, Debug)]
pub enum Number {
    /// `num / den`, reduced, `den > 0`.
    Rational(i64, i64),
    /// A float (never zero: float zero is stored as the exact zero).
    Float(f64),
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    a = a.abs();
    b = b.abs();
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

fn gcd64(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl Number {
    /// Exact zero.
    pub const ZERO: Number = Number::Rational(0, 1);
    /// Exact one.
    pub const ONE: Number = Number::Rational(1, 1);
    /// Exact minus one.
    pub const MINUS_ONE: Number = Number::Rational(-1, 1);

    /// The integer `n`.
    pub fn int(n: i64) -> Number {
        Number::Rational(n, 1)
    }

    /// `num / den` reduced; `None` when `den` is zero.
    pub fn rational(num: i64, den: i64) -> Option<Number> {
        if den == 0 {
            return None;
        }
        Some(Number::from_i128(num as i128, den as i128))
    }

    /// A float; zero becomes the exact zero so that `x + 0.0` is `x`.
    pub fn float(x: f64) -> Number {
        if x == 0.0 {
            Number::ZERO
        } else if x.is_nan() {
            // One NaN (the undefined value), whatever bits the operation produced.
            Number::Float(f64::NAN)
        } else {
            Number::Float(x)
        }
    }

    /// The canonical form of a number built directly from the enum: a rational reduced with
    /// a positive denominator (a zero denominator gives NaN), float zero as exact zero.
    pub fn normalized(self) -> Number {
        match self {
            Number::Rational(n, d) => Number::rational(n, d).unwrap_or(Number::Float(f64::NAN)),
            Number::Float(x) => Number::float(x),
        }
    }

    /// Reduces `num / den` (den != 0), falling back to a float when it does not fit in i64.
    fn from_i128(num: i128, den: i128) -> Number {
        if den == 1
            && let Ok(n) = i64::try_from(num)
        {
            return Number::Rational(n, 1);
        }
        let g = match (i64::try_from(num), i64::try_from(den)) {
            (Ok(n), Ok(d)) => i128::from(gcd64(n.unsigned_abs(), d.unsigned_abs())),
            _ => gcd(num, den),
        }
        .max(1);
        let (mut n, mut d) = (num / g, den / g);
        if d < 0 {
            n = -n;
            d = -d;
        }
        match (i64::try_from(n), i64::try_from(d)) {
            (Ok(n), Ok(d)) => Number::Rational(n, d),
            _ => Number::float(n as f64 / d as f64),
        }
    }

    /// The value as a float.
    pub fn to_f64(self) -> f64 {
        match self {
            Number::Rational(n, d) => n as f64 / d as f64,
            Number::Float(x) => x,
        }
    }

    /// Whether this is exactly zero.
    pub fn is_zero(self) -> bool {
        matches!(self, Number::Rational(0, _))
    }

    /// Whether this is exactly one.
    pub fn is_one(self) -> bool {
        matches!(self, Number::Rational(1, 1))
    }

    /// Whether this is negative.
    pub fn is_negative(self) -> bool {
        match self {
            Number::Rational(n, _) => n < 0,
            Number::Float(x) => x < 0.0,
        }
    }

    /// The integer value, when this is an exact integer.
    pub fn as_integer(self) -> Option<i64> {
        match self {
            Number::Rational(n, 1) => Some(n),
            _ => None,
        }
    }

    /// Whether this is a float.
    pub fn is_float(self) -> bool {
        matches!(self, Number::Float(_))
    }

    fn sum(self, other: Number) -> Number {
        match (self, other) {
            (Number::Rational(a, b), Number::Rational(c, d)) => {
                let (a, b, c, d) = (a as i128, b as i128, c as i128, d as i128);
                // |a*d + c*b| < 2^127 since each product is below 2^126.
                Number::from_i128(a * d + c * b, b * d)
            }
            _ => Number::float(self.to_f64() + other.to_f64()),
        }
    }

    fn product(self, other: Number) -> Number {
        match (self, other) {
            (Number::Rational(a, b), Number::Rational(c, d)) => {
                Number::from_i128(a as i128 * c as i128, b as i128 * d as i128)
            }
            _ => Number::float(self.to_f64() * other.to_f64()),
        }
    }

    /// Reciprocal; `None` for exact zero.
    pub fn recip(self) -> Option<Number> {
        match self {
            Number::Rational(0, _) => None,
            Number::Rational(n, d) => Some(Number::from_i128(d as i128, n as i128)),
            Number::Float(x) => Some(Number::float(1.0 / x)),
        }
    }

    /// `self ^ k` for an integer `k`; `None` for `0 ^ negative`.
    pub fn powi(self, k: i64) -> Option<Number> {
        if k == 0 {
            return Some(Number::ONE);
        }
        let base = if k < 0 { self.recip()? } else { self };
        let e = k.unsigned_abs();
        match base {
            Number::Rational(n, d) => {
                let exact = u32::try_from(e).ok().and_then(|e| {
                    let n = (n as i128).checked_pow(e)?;
                    let d = (d as i128).checked_pow(e)?;
                    Some(Number::from_i128(n, d))
                });
                Some(exact.unwrap_or_else(|| Number::float(base.to_f64().powf(e as f64))))
            }
            Number::Float(x) => Some(Number::float(x.powf(e as f64))),
        }
    }

    /// The exact `k`-th root of an exact non-negative rational, when there is one.
    pub fn exact_root(self, k: i64) -> Option<Number> {
        let Number::Rational(n, d) = self else {
            return None;
        };
        if k <= 0 || n < 0 {
            return None;
        }
        let root = |v: i64| -> Option<i64> {
            let guess = (v as f64).powf(1.0 / k as f64).round() as i64;
            (guess.saturating_sub(1)..=guess.saturating_add(1)).find(|&r| {
                r >= 0 && u32::try_from(k).ok().and_then(|k| r.checked_pow(k)) == Some(v)
            })
        };
        Some(Number::Rational(root(n)?, root(d)?))
    }

    /// Total order used for canonical sorting (floats by value, ties broken by kind).
    pub fn total_cmp(self, other: Number) -> Ordering {
        match (self, other) {
            (Number::Rational(a, b), Number::Rational(c, d)) => {
                (a as i128 * d as i128).cmp(&(c as i128 * b as i128))
            }
            _ => self
                .to_f64()
                .total_cmp(&other.to_f64())
                .then_with(|| self.is_float().cmp(&other.is_float())),
        }
    }
}

impl std::ops::Add for Number {
    type Output = Number;
    /// Exact for rationals (float when the result does not fit in i64).
    fn add(self, other: Number) -> Number {
        self.sum(other)
    }
}

impl std::ops::Sub for Number {
    type Output = Number;
    fn sub(self, other: Number) -> Number {
        self.sum(-other)
    }
}

impl std::ops::Mul for Number {
    type Output = Number;
    /// Exact for rationals (float when the result does not fit in i64).
    fn mul(self, other: Number) -> Number {
        self.product(other)
    }
}

impl std::ops::Neg for Number {
    type Output = Number;
    fn neg(self) -> Number {
        self.product(Number::MINUS_ONE)
    }
}

impl PartialEq for Number {
    fn eq(&self, other: &Number) -> bool {
        match (*self, *other) {
            (Number::Rational(a, b), Number::Rational(c, d)) => a == c && b == d,
            (Number::Float(x), Number::Float(y)) => x.to_bits() == y.to_bits(),
            _ => false,
        }
    }
}

impl Eq for Number {}

impl Hash for Number {
    fn hash<H: Hasher>(&self, state: &mut H) {
        match *self {
            Number::Rational(n, d) => {
                0u8.hash(state);
                n.hash(state);
                d.hash(state);
            }
            Number::Float(x) => {
                1u8.hash(state);
                x.to_bits().hash(state);
            }
        }
    }
}

impl fmt::Display for Number {
    /// `3`, `-1/2`, or the shortest float text that reads back to the same float
    /// (always with a `.` or an exponent, so it reads back as a float).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Number::Rational(n, 1) => write!(f, "{n}"),
            Number::Rational(n, d) => write!(f, "{n}/{d}"),
            Number::Float(x) => write!(f, "{}", float_text(x)),
        }
    }
}

/// Shortest round-trip text of a float, always recognisable as a float.
pub(crate) fn float_text(x: f64) -> String {
    if x.is_nan() {
        return "nan".to_string();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.to_string();
    }
    let s = format!("{x:?}");
    if s.contains(['.', 'e', 'E']) {
        s
    } else {
        format!("{s}.0")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_arithmetic_and_overflow_fallback() {
        let half = Number::rational(1, 2).unwrap();
        let third = Number::rational(1, 3).unwrap();
        assert_eq!((half + third), Number::rational(5, 6).unwrap());
        assert_eq!((half * third), Number::rational(1, 6).unwrap());
        assert_eq!(Number::rational(4, -6).unwrap(), Number::Rational(-2, 3));
        assert_eq!(Number::int(2).powi(-3), Number::rational(1, 8));
        assert_eq!(Number::ZERO.powi(-1), None);
        // 2^70 does not fit in i64: the float 2^70.
        assert_eq!(Number::int(2).powi(70), Some(Number::Float(2f64.powi(70))));
        let big = Number::int(i64::MAX);
        assert_eq!(big + Number::ONE, Number::Float(9.223372036854776e18));
        assert_eq!(-Number::int(i64::MIN), Number::Float(9.223372036854776e18));
        assert_eq!(Number::int(27).exact_root(3), Some(Number::int(3)));
        assert_eq!(Number::int(2).exact_root(2), None);
        assert_eq!(
            Number::rational(4, 9).unwrap().exact_root(2),
            Number::rational(2, 3)
        );
        assert_eq!(
            Number::Rational(2, -4).normalized(),
            Number::Rational(-1, 2)
        );
        assert!(Number::Rational(1, 0).normalized().to_f64().is_nan());
        assert_eq!(Number::Float(0.0).normalized(), Number::ZERO);
    }

    #[test]
    fn float_text_round_trips() {
        for x in [0.1, 2.0, -3.5, 1e-300, 6.02e23, 1.0 / 3.0] {
            let s = float_text(x);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
            assert!(s.contains(['.', 'e']), "{s}");
        }
    }
}
