//! Declared names and the parser.
//!
//! Grammar (usual precedence, `^` right-associative and binding tighter than unary minus,
//! so `-x^2` is `-(x^2)`):
//!
//! ```text
//! sum     = product { ("+" | "-") product }
//! product = unary { ("*" | "/") unary }
//! unary   = ("-" | "+") unary | power
//! power   = primary [ ("^" | "**") unary ]
//! primary = number | name { "'" } | function "(" sum ")" | "(" sum ")"
//! ```
//!
//! `'` is the time derivative of a coordinate (`theta'`, `theta''`). `·`, `×` and `−` are
//! read as `*`, `*` and `-`, so pasted Unicode works; `log` is `ln`. Integers too large for
//! `i64` become floats (the documented overflow rule of the crate). The parser never
//! panics: every failure is an [`Error`] with the 1-based column, what was expected and what
//! was found, and an unknown name comes with the closest declared one.

use std::collections::HashMap;

use crate::expr::{Expr, Func, Node};
use crate::names::{closest, list};
use crate::Error;

/// The deepest nesting the parser accepts: parentheses, function calls, signs and
/// exponents each open one level (the parser recurses, so this bounds the stack).
pub const MAX_DEPTH: usize = 200;

const FUNCTIONS: [&str; 9] = [
    "sin", "cos", "tan", "exp", "ln", "log", "sqrt", "abs", "sign",
];

/// The names a text may use: constants, coordinates, and the speeds named after them.
///
/// `time` and `pi` are always known. Declaration order is kept for messages.
///
/// ```
/// use resonance_sym::Scope;
/// let mut s = Scope::new();
/// s.constants(["m", "g", "l"])?;
/// s.coordinate("theta")?;
/// let err = s.parse("m*g*l*cos(thta)").unwrap_err();
/// assert_eq!(err.to_string(), "column 11: unknown name 'thta'; did you mean 'theta'?; \
///     declared names: m, g, l, theta");
/// # Ok::<(), resonance_sym::Error>(())
/// ```
#[derive(Clone, Debug, Default)]
pub struct Scope {
    order: Vec<String>,
    names: HashMap<String, Expr>,
}

impl Scope {
    /// An empty scope.
    pub fn new() -> Scope {
        Scope::default()
    }

    fn declare(&mut self, name: &str, e: Expr) -> Result<(), Error> {
        if self.names.contains_key(name) {
            return Err(Error::Redeclared {
                name: name.to_string(),
            });
        }
        self.order.push(name.to_string());
        self.names.insert(name.to_string(), e);
        Ok(())
    }

    /// Declares a constant and returns it.
    pub fn constant(&mut self, name: &str) -> Result<Expr, Error> {
        let e = Expr::constant(name)?;
        self.declare(name, e.clone())?;
        Ok(e)
    }

    /// Declares several constants.
    pub fn constants<'a, I: IntoIterator<Item = &'a str>>(
        &mut self,
        names: I,
    ) -> Result<Vec<Expr>, Error> {
        names.into_iter().map(|n| self.constant(n)).collect()
    }

    /// Declares a coordinate (its speed is written `name'`) and returns it.
    pub fn coordinate(&mut self, name: &str) -> Result<Expr, Error> {
        let e = Expr::coordinate(name)?;
        self.declare(name, e.clone())?;
        Ok(e)
    }

    /// Declares several coordinates.
    pub fn coordinates<'a, I: IntoIterator<Item = &'a str>>(
        &mut self,
        names: I,
    ) -> Result<Vec<Expr>, Error> {
        names.into_iter().map(|n| self.coordinate(n)).collect()
    }

    /// Declares a coordinate whose speed has its own name (`omega` for `theta`); both
    /// names parse. Returns the coordinate.
    pub fn coordinate_with_speed(&mut self, name: &str, speed: &str) -> Result<Expr, Error> {
        let e = Expr::coordinate_with_speed(name, speed)?;
        if self.names.contains_key(speed) {
            return Err(Error::Redeclared {
                name: speed.to_string(),
            });
        }
        self.declare(name, e.clone())?;
        self.declare(speed, e.dt()?)?;
        Ok(e)
    }

    /// The expression a declared name stands for.
    pub fn get(&self, name: &str) -> Option<&Expr> {
        self.names.get(name)
    }

    /// The declared names, in declaration order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.order.iter().map(String::as_str)
    }

    /// Parses `text` into a canonical expression.
    ///
    /// ```
    /// use resonance_sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["m", "g", "l"])?;
    /// s.coordinate_with_speed("theta", "omega")?;
    /// let e = s.parse("m*l**2*omega^2/2 - m*g*l*(1 - cos(theta))")?;
    /// assert_eq!(e.to_string(), "l^2*m*omega^2/2 - g*l*m*(1 - cos(theta))");
    /// assert_eq!(s.parse("2*(m + )").unwrap_err().to_string(),
    ///     "column 8: expected a number, a name or '(', found ')'");
    /// # Ok::<(), resonance_sym::Error>(())
    /// ```
    pub fn parse(&self, text: &str) -> Result<Expr, Error> {
        let mut p = Parser {
            chars: text.chars().collect(),
            pos: 0,
            depth: 0,
            scope: self,
        };
        let e = p.sum()?;
        p.skip_ws();
        if p.pos < p.chars.len() {
            return Err(p.unexpected("an operator or the end of the text"));
        }
        Ok(e)
    }
}

struct Parser<'a> {
    chars: Vec<char>,
    pos: usize,
    depth: usize,
    scope: &'a Scope,
}

impl Parser<'_> {
    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn peek_at(&self, k: usize) -> Option<char> {
        self.chars.get(self.pos + k).copied()
    }

    fn column(&self) -> usize {
        self.pos + 1
    }

    fn skip_ws(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.pos += 1;
        }
    }

    fn found(&self) -> String {
        match self.peek() {
            Some(c) => format!("'{c}'"),
            None => "the end of the text".to_string(),
        }
    }

    fn unexpected(&self, expected: &str) -> Error {
        Error::Syntax {
            column: self.column(),
            expected: expected.to_string(),
            found: self.found(),
        }
    }

    fn enter(&mut self) -> Result<(), Error> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(Error::TooDeep {
                column: self.column(),
                limit: MAX_DEPTH,
            });
        }
        Ok(())
    }

    fn sum(&mut self) -> Result<Expr, Error> {
        self.enter()?;
        let mut left = self.product()?;
        loop {
            self.skip_ws();
            match self.peek() {
                Some('+') => {
                    let column = self.column();
                    self.pos += 1;
                    left = finite(left + self.product()?, column)?;
                }
                Some('-' | '−') => {
                    let column = self.column();
                    self.pos += 1;
                    left = finite(left - self.product()?, column)?;
                }
                _ => break,
            }
        }
        self.depth -= 1;
        Ok(left)
    }

    fn product(&mut self) -> Result<Expr, Error> {
        let mut left = self.unary()?;
        loop {
            self.skip_ws();
            match (self.peek(), self.peek_at(1)) {
                (Some('*'), c) if c != Some('*') => {
                    let column = self.column();
                    self.pos += 1;
                    left = finite(left * self.unary()?, column)?;
                }
                (Some('·' | '×'), _) => {
                    let column = self.column();
                    self.pos += 1;
                    left = finite(left * self.unary()?, column)?;
                }
                (Some('/'), _) => {
                    let column = self.column();
                    self.pos += 1;
                    let right = self.unary()?;
                    if right.is_zero() {
                        return Err(Error::DivisionByZero { column });
                    }
                    left = finite(left / right, column)?;
                }
                _ => break,
            }
        }
        Ok(left)
    }

    fn unary(&mut self) -> Result<Expr, Error> {
        self.skip_ws();
        let sign = match self.peek() {
            Some('-' | '−') => -1,
            Some('+') => 1,
            _ => return self.power(),
        };
        self.pos += 1;
        self.enter()?;
        let e = self.unary()?;
        self.depth -= 1;
        Ok(if sign < 0 { -e } else { e })
    }

    fn power(&mut self) -> Result<Expr, Error> {
        let base = self.primary()?;
        self.skip_ws();
        let column = self.column();
        let operator = match (self.peek(), self.peek_at(1)) {
            (Some('^'), _) => 1,
            (Some('*'), Some('*')) => 2,
            _ => 0,
        };
        if operator == 0 {
            return Ok(base);
        }
        self.pos += operator;
        self.enter()?;
        let exp = self.unary()?;
        self.depth -= 1;
        if base.is_zero() && exp.as_number().is_some_and(|n| n.is_negative()) {
            return Err(Error::DivisionByZero { column });
        }
        finite(base.pow(exp), column)
    }

    fn primary(&mut self) -> Result<Expr, Error> {
        self.skip_ws();
        match self.peek() {
            Some(c) if c.is_ascii_digit() => self.number(),
            Some('.') if self.peek_at(1).is_some_and(|c| c.is_ascii_digit()) => self.number(),
            Some(c) if c.is_ascii_alphabetic() || c == '_' => self.name(),
            Some('(') => {
                self.pos += 1;
                let e = self.sum()?;
                self.skip_ws();
                if self.peek() != Some(')') {
                    return Err(self.unexpected("')'"));
                }
                self.pos += 1;
                Ok(e)
            }
            _ => Err(self.unexpected("a number, a name or '('")),
        }
    }

    fn number(&mut self) -> Result<Expr, Error> {
        let start = self.pos;
        let digits = |p: &mut Parser<'_>| {
            while p.peek().is_some_and(|c| c.is_ascii_digit()) {
                p.pos += 1;
            }
        };
        digits(self);
        let mut float = false;
        if self.peek() == Some('.') {
            float = true;
            self.pos += 1;
            digits(self);
        }
        if matches!(self.peek(), Some('e' | 'E')) {
            let sign = usize::from(matches!(self.peek_at(1), Some('+' | '-')));
            if self.peek_at(1 + sign).is_some_and(|c| c.is_ascii_digit()) {
                float = true;
                self.pos += 1 + sign;
                digits(self);
            }
        }
        let text: String = self.chars[start..self.pos].iter().collect();
        if !float {
            if let Ok(n) = text.parse::<i64>() {
                return Ok(Expr::int(n));
            }
        }
        match text.parse::<f64>() {
            Ok(x) if x.is_finite() => Expr::float(x),
            _ => Err(Error::Syntax {
                column: start + 1,
                expected: "a number that fits in a float".to_string(),
                found: format!("'{text}'"),
            }),
        }
    }

    fn name(&mut self) -> Result<Expr, Error> {
        let start = self.pos;
        while self
            .peek()
            .is_some_and(|c| c.is_ascii_alphanumeric() || c == '_')
        {
            self.pos += 1;
        }
        let name: String = self.chars[start..self.pos].iter().collect();
        let column = start + 1;
        let after_name = self.pos;
        self.skip_ws();
        if self.peek() == Some('(') {
            let Some(f) = function_named(&name) else {
                if self.scope.get(&name).is_some() {
                    return Err(self.unexpected(&format!("an operator such as '*' after '{name}'")));
                }
                return Err(Error::UnknownFunction {
                    column,
                    suggestion: closest(&name, FUNCTIONS).map(str::to_string),
                    name,
                });
            };
            self.pos += 1;
            let arg = self.sum()?;
            self.skip_ws();
            if self.peek() != Some(')') {
                let what = if self.peek() == Some(',') {
                    format!("')' ({name} takes one argument)")
                } else {
                    "')'".to_string()
                };
                return Err(self.unexpected(&what));
            }
            self.pos += 1;
            let value = match f {
                Some(f) => Expr::function(f, &arg),
                None => arg.sqrt(),
            };
            return finite(value, column);
        }
        self.pos = after_name;
        let e = match self.scope.get(&name) {
            Some(e) => e.clone(),
            None if name == "time" => Expr::time(),
            None if name == "pi" => Expr::pi(),
            None if function_named(&name).is_some() => {
                self.skip_ws();
                return Err(self.unexpected(&format!("'(' after the function '{name}'")));
            }
            None => {
                return Err(Error::UnknownName {
                    column,
                    suggestion: closest(&name, self.scope.names()).map(str::to_string),
                    declared: list(self.scope.names()),
                    name,
                })
            }
        };
        let mut e = e;
        while self.peek() == Some('\'') {
            let kind = match e.node() {
                Node::Coordinate { .. } => None,
                Node::Time => Some("the time variable"),
                Node::Pi => Some("the constant π"),
                _ => Some("a constant"),
            };
            if let Some(kind) = kind {
                return Err(Error::NotDifferentiable {
                    column: self.column(),
                    name,
                    kind,
                });
            }
            let column = self.column();
            e = e.dt().map_err(|_| Error::Syntax {
                column,
                expected: "at most 255 time derivatives".to_string(),
                found: "another '".to_string(),
            })?;
            self.pos += 1;
        }
        Ok(e)
    }
}

/// Refuses a numeric result that overflowed (or is undefined), so that whatever parses
/// prints back as text that parses.
fn finite(e: Expr, column: usize) -> Result<Expr, Error> {
    match e.as_number() {
        Some(n) if !n.to_f64().is_finite() => Err(Error::NotFiniteResult { column }),
        _ => Ok(e),
    }
}

/// `Some(Some(f))` for a function, `Some(None)` for `sqrt`, `None` for anything else.
fn function_named(name: &str) -> Option<Option<Func>> {
    match name {
        "sqrt" => Some(None),
        "log" => Some(Some(Func::Ln)),
        _ => Func::ALL
            .iter()
            .find(|f| f.name() == name)
            .map(|f| Some(*f)),
    }
}
