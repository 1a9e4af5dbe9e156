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
//! `'` is the time derivative of a coordinate (`theta'`, `theta''`); `log` is `ln`; `t` is
//! `time` unless declared. What [`Expr::to_unicode`] writes reads back too: `·`, `×`, `−`,
//! Greek letters and subscripts of declared names (`θ₁`), dots of derivatives (`θ̇`, `q̈`),
//! primes `′`, superscript powers (`x²`, `sin²(θ)`), `√x`, `|x|`, `sgn`, `π`. Integers too large for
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

/// The function names the parser reads (with `arcsin`, `arccos`, `arctan` and `sgn` as
/// other spellings), for suggestions.
const FUNCTIONS: [&str; 16] = [
    "sin", "cos", "tan", "exp", "ln", "log", "sqrt", "abs", "sign", "sinh", "cosh", "tanh", "asin",
    "acos", "atan", "atan2",
];

/// Module prefixes of Python code (`np.sin`), which expressions do without.
const MODULES: [&str; 6] = ["np", "numpy", "math", "cmath", "sp", "sympy"];

/// The names a text may use: constants, coordinates, and the speeds named after them.
///
/// `time` and `pi` are always known. Declaration order is kept for messages.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::Scope;
/// let mut s = Scope::new();
/// s.constants(["m", "g", "l"])?;
/// s.coordinate("theta")?;
/// let err = s.parse("m*g*l*cos(thta)").unwrap_err();
/// assert_eq!(err.to_string(), "column 11: unknown name 'thta'; did you mean 'theta'?; \
///     declared names: m, g, l, theta");
/// # Ok::<(), resonance::sym::Error>(())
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

    /// Each declared quantity (and a coordinate's first two derivatives) as the Unicode
    /// printer writes it, for reading Unicode text back.
    fn unicode_names(&self) -> Vec<(String, Expr)> {
        let mut out = Vec::new();
        for name in &self.order {
            let e = &self.names[name];
            out.push((e.to_unicode(), e.clone()));
            if let Node::Coordinate {
                name: coordinate,
                speed,
                order: 0,
            } = e.node()
            {
                let mut d = e.clone();
                for order in 1..=2 {
                    match d.dt() {
                        Ok(next) => d = next,
                        Err(_) => break,
                    }
                    out.push((d.to_unicode(), d.clone()));
                    if speed.is_some() {
                        // θ̇ and θ̈ also name the derivatives of a coordinate whose speed
                        // has its own name (ω).
                        let dotted = Expr::intern(Node::Coordinate {
                            name: coordinate.clone(),
                            speed: None,
                            order,
                        });
                        out.push((dotted.to_unicode(), d.clone()));
                    }
                }
            }
        }
        out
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
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["m", "g", "l"])?;
    /// s.coordinate_with_speed("theta", "omega")?;
    /// let e = s.parse("m*l**2*omega^2/2 - m*g*l*(1 - cos(theta))")?;
    /// assert_eq!(e.to_string(), "l^2*m*omega^2/2 - g*l*m*(1 - cos(theta))");
    /// assert_eq!(s.parse("2*(m + )").unwrap_err().to_string(),
    ///     "column 8: expected a number, a name or '(', found ')'");
    /// # Ok::<(), resonance::sym::Error>(())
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
        if let Some(e) = p.decimal_comma() {
            return Err(e);
        }
        if p.peek() == Some(')') {
            return Err(p.notation(
                "this ')' closes no '('",
                "remove it, or open it with '(' where the group starts",
            ));
        }
        if let Some(c) = p.peek() {
            // `2x` or `m(x + 1)`: say how to multiply.
            let expected = if c.is_alphanumeric() || c == '(' || c == '.' {
                "an operator or the end of the text (write '*' to multiply)"
            } else {
                "an operator or the end of the text"
            };
            return Err(p.unexpected(expected));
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

    /// Text a student often writes that means something else here, at the current column.
    fn notation(&self, found: &str, instead: &str) -> Error {
        Error::Notation {
            column: self.column(),
            found: found.to_string(),
            instead: instead.to_string(),
        }
    }

    /// `0,5`: a decimal comma, refused with the number written with a point.
    fn decimal_comma(&self) -> Option<Error> {
        if self.peek() != Some(',') || !self.peek_at(1).is_some_and(|c| c.is_ascii_digit()) {
            return None;
        }
        let before = self.chars[..self.pos]
            .iter()
            .rev()
            .take_while(|c| c.is_ascii_digit())
            .count();
        if before == 0 {
            return None;
        }
        let after = self.chars[self.pos + 1..]
            .iter()
            .take_while(|c| c.is_ascii_digit())
            .count();
        let whole: String = self.chars[self.pos - before..self.pos].iter().collect();
        let fraction: String = self.chars[self.pos + 1..self.pos + 1 + after]
            .iter()
            .collect();
        Some(self.notation(
            &format!("'{whole},{fraction}' has a decimal comma"),
            &format!("write {whole}.{fraction} (the decimal separator is '.')"),
        ))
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
        // The terms are summed once at the end, so a long sum costs n log n, not n².
        let mut terms = vec![self.product()?];
        let mut last_operator = None;
        loop {
            self.skip_ws();
            match self.peek() {
                Some('+') => {
                    last_operator = Some(self.column());
                    self.pos += 1;
                    terms.push(self.product()?);
                }
                Some('-' | '−' | '–') => {
                    last_operator = Some(self.column());
                    self.pos += 1;
                    terms.push(-self.product()?);
                }
                _ => break,
            }
        }
        self.depth -= 1;
        match last_operator {
            Some(column) => finite(Expr::sum(terms), column),
            None => Ok(terms.pop().unwrap_or_else(|| Expr::int(0))),
        }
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
                (Some('/'), Some('/')) => {
                    return Err(self.notation(
                        "'//' is Python's floor division",
                        "write '/' to divide (floor(x) is not a function here)",
                    ));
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
            Some('-' | '−' | '–') => -1,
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
        let column = self.column();
        if let Some(k) = self.superscript()? {
            if base.is_zero() && k < 0 {
                return Err(Error::DivisionByZero { column });
            }
            return finite(base.pow(k), column);
        }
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
            Some(c) if c.is_ascii_alphabetic() || c == '_' || is_greek(c) => self.name(),
            Some('|') => {
                self.pos += 1;
                self.enter()?;
                let e = self.sum()?;
                self.depth -= 1;
                self.skip_ws();
                if self.peek() != Some('|') {
                    return Err(self.unexpected("'|'"));
                }
                self.pos += 1;
                Ok(e.abs())
            }
            Some('√') => {
                self.pos += 1;
                self.enter()?;
                let e = self.primary()?;
                self.depth -= 1;
                Ok(e.sqrt())
            }
            Some('(') => {
                self.pos += 1;
                let e = self.sum()?;
                self.skip_ws();
                if self.peek() != Some(')') {
                    return Err(self
                        .decimal_comma()
                        .unwrap_or_else(|| self.unexpected("')'")));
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
        if !float && let Ok(n) = text.parse::<i64>() {
            return Ok(Expr::int(n));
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
        while self.peek().is_some_and(is_name_char) {
            self.pos += 1;
        }
        let name: String = self.chars[start..self.pos].iter().collect();
        let column = start + 1;
        if !name.is_ascii() {
            return self.unicode_name(name, column);
        }
        if MODULES.contains(&name.as_str())
            && self.peek() == Some('.')
            && self.peek_at(1).is_some_and(|c| c.is_ascii_alphabetic())
        {
            self.pos = start;
            return Err(self.notation(
                &format!("'{name}.' is a Python module prefix"),
                &format!("write the function without it (sin(x), not {name}.sin(x))"),
            ));
        }
        // `sin²(θ)` or `sin^2(θ)`: a power written between a function's name and its
        // argument.
        let mut power = None;
        if function_named(&name).is_some() {
            power = self.superscript()?;
            if power.is_none() {
                power = self.function_power(&name)?;
            }
        }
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
            let value = if f == Call::Atan2 {
                if self.peek() != Some(',') {
                    return Err(self.unexpected("',' (atan2 takes two arguments: y, x)"));
                }
                self.pos += 1;
                let x = self.sum()?;
                self.skip_ws();
                self.close(&name, "two arguments")?;
                arg.atan2(&x)
            } else {
                self.close(&name, "one argument")?;
                match f {
                    Call::Unary(f) => Expr::function(f, &arg),
                    _ => arg.sqrt(),
                }
            };
            let value = match power {
                Some(k) => value.pow(k),
                None => value,
            };
            return finite(value, column);
        }
        if power.is_some() {
            self.skip_ws();
            return Err(self.unexpected(&format!("'(' after the function '{name}'")));
        }
        self.pos = after_name;
        let e = match self.scope.get(&name) {
            Some(e) => e.clone(),
            None if name == "time" || name == "t" => Expr::time(),
            None if name == "pi" => Expr::pi(),
            None if function_named(&name).is_some() => {
                self.skip_ws();
                return Err(self.unexpected(&format!("'(' after the function '{name}'")));
            }
            None => match self.speed_spelled(&name) {
                Some(Ok(speed)) => speed,
                Some(Err(hint)) => {
                    return Err(Error::Notation {
                        column,
                        found: format!("unknown name '{name}'"),
                        instead: hint,
                    })
                }
                None => {
                    self.skip_ws();
                    if name == "e"
                        && (self.peek() == Some('^')
                            || (self.peek() == Some('*') && self.peek_at(1) == Some('*')))
                    {
                        return Err(Error::Notation {
                            column,
                            found: "'e' is not declared (e^x is not the exponential here)"
                                .to_string(),
                            instead: "write the exponential as exp(x)".to_string(),
                        });
                    }
                    return Err(Error::UnknownName {
                        column,
                        suggestion: closest(&name, self.scope.names()).map(str::to_string),
                        declared: list(self.scope.names()),
                        name,
                    });
                }
            },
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

impl Parser<'_> {
    /// The `)` that closes a call of `name`, or why it is missing.
    fn close(&mut self, name: &str, arguments: &str) -> Result<(), Error> {
        if self.peek() == Some(')') {
            self.pos += 1;
            return Ok(());
        }
        if let Some(e) = self.decimal_comma() {
            return Err(e);
        }
        let what = if self.peek() == Some(',') {
            format!("')' ({name} takes {arguments})")
        } else {
            "')'".to_string()
        };
        Err(self.unexpected(&what))
    }

    /// `^2` or `**2` between a function's name and its `(`: the power of the function, as
    /// `sin²(x)` is. A negative power is refused: `sin^-1(x)` reads as the inverse sine
    /// in books and as `1/sin(x)` in algebra.
    fn function_power(&mut self, name: &str) -> Result<Option<i64>, Error> {
        let start = self.pos;
        let operator = match (self.peek(), self.peek_at(1)) {
            (Some('^'), _) => 1,
            (Some('*'), Some('*')) => 2,
            _ => return Ok(None),
        };
        self.pos += operator;
        let negative = matches!(self.peek(), Some('-' | '−' | '–'));
        if negative {
            self.pos += 1;
        }
        let digits = self.pos;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.pos += 1;
        }
        let text: String = self.chars[digits..self.pos].iter().collect();
        let after = self.pos;
        self.skip_ws();
        let called = self.peek() == Some('(');
        match text.parse::<i64>() {
            Ok(k) if called && negative => {
                self.pos = start;
                let inverse = match name {
                    "sin" | "cos" | "tan" => format!("a{name}(x) for the inverse"),
                    _ => "the inverse function".to_string(),
                };
                let reciprocal = match k {
                    1 => format!("1/{name}(x)"),
                    _ => format!("1/{name}(x)^{k}"),
                };
                Err(self.notation(
                    &format!("{name}^-{k}(x) could mean the inverse function or {reciprocal}"),
                    &format!("write {inverse}, or {reciprocal} for the reciprocal"),
                ))
            }
            Ok(k) if called => {
                self.pos = after;
                Ok(Some(k))
            }
            _ => {
                self.pos = start;
                Ok(None)
            }
        }
    }

    /// An undeclared name that spells the speed of a declared coordinate: `x_dot` is
    /// `x'` (the name the core gives a speed without one of its own), `xdot` and `xd`
    /// are hinted.
    fn speed_spelled(&self, name: &str) -> Option<Result<Expr, String>> {
        let coordinate = |base: &str| {
            self.scope
                .get(base)
                .filter(|e| e.derivative_order() == Some(0))
                .cloned()
        };
        if let Some(q) = name.strip_suffix("_dot").and_then(coordinate) {
            return q.dt().ok().map(Ok);
        }
        let base = name
            .strip_suffix("dot")
            .or_else(|| name.strip_suffix("_d"))
            .or_else(|| name.strip_suffix("_prime"))?;
        let q = coordinate(base)?;
        let speed = q.dt().ok()?;
        let own = match speed.node() {
            Node::Coordinate { speed: Some(u), .. } => format!("named '{u}' (or written {base}')"),
            _ => format!("written {base}' (or {base}_dot)"),
        };
        Some(Err(format!(
            "the speed of the coordinate '{base}' is {own}"
        )))
    }

    /// A superscript integer such as `²` or `⁻¹`, if one follows.
    fn superscript(&mut self) -> Result<Option<i64>, Error> {
        let start = self.pos;
        let negative = self.peek() == Some('⁻');
        if negative {
            self.pos += 1;
        }
        let mut value: i64 = 0;
        let mut digits = 0;
        while let Some(d) = self.peek().and_then(superscript_digit) {
            value = value.saturating_mul(10).saturating_add(d);
            digits += 1;
            self.pos += 1;
        }
        if digits == 0 {
            if negative {
                return Err(self.unexpected("a superscript digit after '⁻'"));
            }
            self.pos = start;
            return Ok(None);
        }
        Ok(Some(if negative { -value } else { value }))
    }

    /// A name written as the Unicode printer writes it: `θ`, `ω̇`, `q̈₁`, `x′′′`, `π`.
    fn unicode_name(&mut self, name: String, column: usize) -> Result<Expr, Error> {
        if name == "π" {
            return Ok(Expr::pi());
        }
        let primes = name.chars().rev().take_while(|&c| c == '′').count();
        let base: String = name.chars().take(name.chars().count() - primes).collect();
        let table = self.scope.unicode_names();
        let Some(mut e) = table
            .iter()
            .find(|(u, _)| *u == base)
            .map(|(_, e)| e.clone())
        else {
            return Err(Error::UnknownName {
                column,
                suggestion: closest(&name, table.iter().map(|(u, _)| u.as_str()))
                    .map(str::to_string),
                declared: list(self.scope.names()),
                name,
            });
        };
        for _ in 0..primes {
            if !matches!(e.node(), Node::Coordinate { .. }) {
                return Err(Error::NotDifferentiable {
                    column,
                    name,
                    kind: "a constant",
                });
            }
            e = e.dt().map_err(|_| Error::Syntax {
                column,
                expected: "at most 255 time derivatives".to_string(),
                found: "another '′'".to_string(),
            })?;
        }
        Ok(e)
    }
}

fn is_greek(c: char) -> bool {
    crate::print::GREEK.iter().any(|(_, g)| g.starts_with(c)) || c == 'π'
}

/// Characters of a name: ASCII identifier characters, and for names written in Unicode,
/// Greek letters, subscript digits, the dots of time derivatives and primes.
fn is_name_char(c: char) -> bool {
    c.is_ascii_alphanumeric()
        || c == '_'
        || is_greek(c)
        || ('₀'..='₉').contains(&c)
        || c == '\u{307}'
        || c == '\u{308}'
        || c == '′'
}

fn superscript_digit(c: char) -> Option<i64> {
    "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|d| d == c).map(|i| i as i64)
}

/// Refuses a numeric result that overflowed (or is undefined), so that whatever parses
/// prints back as text that parses.
fn finite(e: Expr, column: usize) -> Result<Expr, Error> {
    match e.as_number() {
        Some(n) if !n.to_f64().is_finite() => Err(Error::NotFiniteResult { column }),
        _ => Ok(e),
    }
}

/// What a function name calls.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Call {
    Unary(Func),
    Sqrt,
    Atan2,
}

/// The function a name calls, `None` for anything else.
fn function_named(name: &str) -> Option<Call> {
    match name {
        "sqrt" => Some(Call::Sqrt),
        "atan2" => Some(Call::Atan2),
        "log" => Some(Call::Unary(Func::Ln)),
        "sgn" => Some(Call::Unary(Func::Sign)),
        "arcsin" => Some(Call::Unary(Func::Asin)),
        "arccos" => Some(Call::Unary(Func::Acos)),
        "arctan" => Some(Call::Unary(Func::Atan)),
        _ => Func::ALL
            .iter()
            .find(|f| f.name() == name)
            .map(|f| Call::Unary(*f)),
    }
}
