//! What the inputs of Lagrange's method accept: text parsed with the scope, or an
//! expression.

use crate::expr::Expr;
use crate::parse::Scope;
use crate::Error;

/// Something that becomes an expression of a scope: text (parsed with the scope) or an
/// [`Expr`] (checked against it).
pub trait Term {
    /// The expression, or the parse error.
    fn to_expr(self, scope: &Scope) -> Result<Expr, Error>;
}

impl Term for &str {
    fn to_expr(self, scope: &Scope) -> Result<Expr, Error> {
        scope.parse(self)
    }
}

impl Term for &String {
    fn to_expr(self, scope: &Scope) -> Result<Expr, Error> {
        scope.parse(self)
    }
}

impl Term for String {
    fn to_expr(self, scope: &Scope) -> Result<Expr, Error> {
        scope.parse(&self)
    }
}

impl Term for Expr {
    fn to_expr(self, _: &Scope) -> Result<Expr, Error> {
        Ok(self)
    }
}

impl Term for &Expr {
    fn to_expr(self, _: &Scope) -> Result<Expr, Error> {
        Ok(self.clone())
    }
}
