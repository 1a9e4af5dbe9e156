//! The public building API on [`Expr`]: sums, products, powers and the functions, each
//! put in canonical form as it is built.

use super::functions::{atan2, function};
use super::powers::pow;
use super::products::mul;
use super::sums::add;
use crate::expr::{Expr, Func};
use crate::number::Number;

impl Expr {
    /// The sum of the terms (0 for none).
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// let x = Expr::constant("x")?;
    /// assert_eq!(Expr::sum([x.clone(), Expr::int(1), x.clone()]).to_string(), "1 + 2*x");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn sum<I: IntoIterator<Item = Expr>>(terms: I) -> Expr {
        add(terms.into_iter().collect())
    }

    /// The product of the factors (1 for none).
    pub fn product<I: IntoIterator<Item = Expr>>(factors: I) -> Expr {
        mul(factors.into_iter().collect())
    }

    /// `self ^ exp`; `exp` may be any expression or an `i64`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// let x = Expr::constant("x")?;
    /// assert_eq!(x.pow(2).pow(3).to_string(), "x^6");
    /// assert_eq!(Expr::int(8).pow(Expr::rational(2, 3)?).to_string(), "4");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn pow<E: Into<Expr>>(&self, exp: E) -> Expr {
        pow(self, &exp.into())
    }

    /// The square root, `self ^ (1/2)`.
    pub fn sqrt(&self) -> Expr {
        pow(self, &Expr::number(Number::Rational(1, 2)))
    }

    /// `f(x)` for any of the functions (the named methods below are shorthands).
    pub fn function(f: Func, x: &Expr) -> Expr {
        function(f, x)
    }

    /// Sine.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// let x = Expr::constant("x")?;
    /// assert_eq!((-&x).sin().to_string(), "-sin(x)");
    /// assert_eq!((x.sin().pow(2) + x.cos().pow(2)).to_string(), "1");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn sin(&self) -> Expr {
        function(Func::Sin, self)
    }

    /// Cosine.
    pub fn cos(&self) -> Expr {
        function(Func::Cos, self)
    }

    /// Tangent.
    pub fn tan(&self) -> Expr {
        function(Func::Tan, self)
    }

    /// Exponential.
    pub fn exp(&self) -> Expr {
        function(Func::Exp, self)
    }

    /// Natural logarithm.
    pub fn ln(&self) -> Expr {
        function(Func::Ln, self)
    }

    /// Absolute value.
    pub fn abs(&self) -> Expr {
        function(Func::Abs, self)
    }

    /// Sign (-1, 0 or 1).
    pub fn sign(&self) -> Expr {
        function(Func::Sign, self)
    }

    /// Hyperbolic sine.
    pub fn sinh(&self) -> Expr {
        function(Func::Sinh, self)
    }

    /// Hyperbolic cosine.
    pub fn cosh(&self) -> Expr {
        function(Func::Cosh, self)
    }

    /// Hyperbolic tangent.
    pub fn tanh(&self) -> Expr {
        function(Func::Tanh, self)
    }

    /// Inverse sine.
    pub fn asin(&self) -> Expr {
        function(Func::Asin, self)
    }

    /// Inverse cosine: exact at 0 and ±1, and `acos(−x) = π − acos(x)`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// let x = Expr::constant("x")?;
    /// assert_eq!(Expr::int(0).acos().to_string(), "pi/2");
    /// assert_eq!((-&x).acos().to_string(), "pi - acos(x)");
    /// assert_eq!(x.acos().cos(), x);
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn acos(&self) -> Expr {
        function(Func::Acos, self)
    }

    /// Inverse tangent.
    pub fn atan(&self) -> Expr {
        function(Func::Atan, self)
    }

    /// The angle of the point `(x, self)`, in (−π, π]: `self` is y, as in `f64::atan2`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Expr;
    /// let (y, x) = (Expr::constant("y")?, Expr::constant("x")?);
    /// assert_eq!(y.atan2(&x).to_string(), "atan2(y, x)");
    /// assert_eq!(Expr::int(0).atan2(&Expr::int(-1)), Expr::pi());
    /// assert_eq!(y.atan2(&Expr::int(2)).to_string(), "atan(y/2)");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn atan2(&self, x: &Expr) -> Expr {
        atan2(self, x)
    }
}
