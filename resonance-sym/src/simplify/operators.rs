//! The arithmetic operators on expressions (`+ - * /` and unary `-`, with `Expr`,
//! `&Expr` and `i64` operands) and the conversions into `Expr`.

use std::ops;

use super::negation::neg;
use super::powers::pow;
use super::products::mul;
use super::sums::add;
use crate::expr::Expr;
use crate::number::Number;

impl From<i64> for Expr {
    fn from(n: i64) -> Expr {
        Expr::int(n)
    }
}

impl From<i32> for Expr {
    fn from(n: i32) -> Expr {
        Expr::int(n.into())
    }
}

impl From<Number> for Expr {
    fn from(n: Number) -> Expr {
        Expr::number(n)
    }
}

impl From<&Expr> for Expr {
    fn from(e: &Expr) -> Expr {
        e.clone()
    }
}

macro_rules! binary {
    ($trait:ident, $method:ident, $f:expr) => {
        impl ops::$trait<Expr> for Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                $f(&self, &rhs)
            }
        }
        impl ops::$trait<&Expr> for Expr {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                $f(&self, rhs)
            }
        }
        impl ops::$trait<Expr> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                $f(self, &rhs)
            }
        }
        impl ops::$trait<&Expr> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                $f(self, rhs)
            }
        }
        impl ops::$trait<i64> for Expr {
            type Output = Expr;
            fn $method(self, rhs: i64) -> Expr {
                $f(&self, &Expr::int(rhs))
            }
        }
        impl ops::$trait<i64> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: i64) -> Expr {
                $f(self, &Expr::int(rhs))
            }
        }
        impl ops::$trait<Expr> for i64 {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                $f(&Expr::int(self), &rhs)
            }
        }
        impl ops::$trait<&Expr> for i64 {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                $f(&Expr::int(self), rhs)
            }
        }
    };
}

fn add2(a: &Expr, b: &Expr) -> Expr {
    add(vec![a.clone(), b.clone()])
}
fn sub2(a: &Expr, b: &Expr) -> Expr {
    add(vec![a.clone(), neg(b)])
}
fn mul2(a: &Expr, b: &Expr) -> Expr {
    mul(vec![a.clone(), b.clone()])
}
/// Division; dividing by an exact zero gives the undefined value (a NaN float).
fn div2(a: &Expr, b: &Expr) -> Expr {
    mul(vec![a.clone(), pow(b, &Expr::int(-1))])
}

binary!(Add, add, add2);
binary!(Sub, sub, sub2);
binary!(Mul, mul, mul2);
binary!(Div, div, div2);

impl ops::Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        neg(&self)
    }
}

impl ops::Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        neg(self)
    }
}
