//! [`Arg`], one argument of a drawing function: a value that reads as a number, with the
//! series of its history or future.

use std::ops::{Add, Deref, Div, Mul, Neg, Sub};

/// One argument of a drawing function: the current value of the name, and a series.
///
/// A plain name (`"x"`, `"l"`, `"time"`) gives its value now, with a one-value series.
/// `"x__hist"` gives the values of `x` from the start of the trajectory up to and including
/// now, and `"x__futr"` those from now to the end; their value is the current one (the
/// last of the history, the first of the future). One type for both keeps the argument
/// list a plain array, as in every other function attached to a system, and lets the same
/// function draw a still picture (where a history is just the current value) and every
/// frame of an animation.
///
/// An `Arg` reads as a number: `*x`, `x.value()`, `x.sin()` (through `Deref`), and
/// `x + 1.0`, `2.0 * x`, `x - l` give `f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arg<'a> {
    pub(super) value: f64,
    pub(super) values: &'a [f64],
}

impl<'a> Arg<'a> {
    /// The current value.
    pub fn value(&self) -> f64 {
        self.value
    }

    /// The series: the history up to now (`__hist`), the future from now (`__futr`), or
    /// just the current value.
    pub fn values(&self) -> &'a [f64] {
        self.values
    }
}

impl Deref for Arg<'_> {
    type Target = f64;
    fn deref(&self) -> &f64 {
        &self.value
    }
}

impl From<Arg<'_>> for f64 {
    fn from(a: Arg<'_>) -> f64 {
        a.value
    }
}

macro_rules! arithmetic {
    ($($trait:ident $method:ident),*) => {$(
        impl $trait<f64> for Arg<'_> {
            type Output = f64;
            fn $method(self, rhs: f64) -> f64 { self.value.$method(rhs) }
        }
        impl $trait<Arg<'_>> for f64 {
            type Output = f64;
            fn $method(self, rhs: Arg<'_>) -> f64 { self.$method(rhs.value) }
        }
        impl $trait<Arg<'_>> for Arg<'_> {
            type Output = f64;
            fn $method(self, rhs: Arg<'_>) -> f64 { self.value.$method(rhs.value) }
        }
    )*};
}
arithmetic!(Add add, Sub sub, Mul mul, Div div);

impl Neg for Arg<'_> {
    type Output = f64;
    fn neg(self) -> f64 {
        -self.value
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arguments_read_as_numbers() {
        let v = [1.0, 2.0, 3.0];
        let a = Arg {
            value: 3.0,
            values: &v,
        };
        assert_eq!(
            (a + 1.0, 2.0 * a, a - a, -a, a / 2.0),
            (4.0, 6.0, 0.0, -3.0, 1.5)
        );
        assert_eq!(
            (*a, a.value(), a.values(), f64::from(a)),
            (3.0, 3.0, &v[..], 3.0)
        );
        assert!((a.sin() - 3f64.sin()).abs() == 0.0);
    }
}
