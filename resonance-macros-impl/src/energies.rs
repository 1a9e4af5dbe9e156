//! Reading the body of an energy function (`#[kinetic]`, `#[potential]`,
//! `#[dissipation]`, `#[generalized_force]`) as a symbolic expression, so that the
//! equations of motion can be derived at expansion.
//!
//! The body is ordinary Rust, and stays so (the function remains callable as a
//! measurement); the reader accepts the part of Rust an energy is written in: `let`
//! bindings (substituted), parentheses, unary minus, `+ - * /`, float literals, the
//! parameters, `PI`, and the functions of `f64` that the symbolic engine has, as methods
//! (`x.sin()`) or paths (`f64::sin(x)`). Anything else is an error on its token that says
//! what is accepted; an integer literal gets the hint to write it as a float. Every error
//! is collected, and nothing panics.

use std::collections::HashMap;

use proc_macro2::Span;
use quote::ToTokens;
use resonance_sym::Expr;
use syn::spanned::Spanned;
use syn::{BinOp, Expr as RustExpr, Lit, Stmt, UnOp};

use crate::errors::Errors;

/// What an energy body may be written with, for the messages.
pub const ACCEPTED: &str = "an energy body is read symbolically, so it is written with `let` bindings, parentheses, unary minus, `+ - * /`, float literals (`2.0`), its parameters, `PI`, `x.powi(2)` (an integer literal power), `x.powf(y)`, and `sqrt`, `cbrt`, `sin`, `cos`, `tan`, `exp`, `ln`, `log10`, `log2`, `abs`, `signum`, `sinh`, `cosh`, `tanh`, `asin`, `acos`, `atan`, `atan2`, `hypot`, `recip`, `mul_add` as methods (`x.sin()`) or as `f64::sin(x)`";

/// Rewrites the unsuffixed integer literals of `body` (except `powi`'s power) as floats,
/// in the function that is kept: each is reported by [`read`] with the hint to write it
/// so, and the compiler then reports no second error on it.
pub fn float_literals(body: &mut syn::Block) {
    for stmt in &mut body.stmts {
        match stmt {
            // `let n = 2;` may be a `powi` power: left as it is.
            Stmt::Local(local) => {
                if let Some(init) = &mut local.init
                    && !matches!(&*init.expr, RustExpr::Lit(_))
                {
                    floats(&mut init.expr);
                }
            }
            Stmt::Expr(e, _) => floats(e),
            _ => {}
        }
    }
}

/// [`float_literals`] in the expressions a body may contain.
fn floats(e: &mut RustExpr) {
    match e {
        RustExpr::Lit(syn::ExprLit {
            lit: Lit::Int(i), ..
        }) if i.suffix().is_empty() => {
            let float = syn::LitFloat::new(&format!("{}.0", i.base10_digits()), i.span());
            *e = RustExpr::Lit(syn::ExprLit {
                attrs: Vec::new(),
                lit: Lit::Float(float),
            });
        }
        RustExpr::Paren(p) => floats(&mut p.expr),
        RustExpr::Group(g) => floats(&mut g.expr),
        RustExpr::Unary(u) => floats(&mut u.expr),
        RustExpr::Binary(b) => {
            floats(&mut b.left);
            floats(&mut b.right);
        }
        RustExpr::Block(b) => float_literals(&mut b.block),
        RustExpr::Return(r) => {
            if let Some(e) = &mut r.expr {
                floats(e);
            }
        }
        RustExpr::MethodCall(m) => {
            floats(&mut m.receiver);
            if m.method != "powi" {
                m.args.iter_mut().for_each(floats);
            }
        }
        RustExpr::Call(c) => {
            let powi = matches!(&*c.func, RustExpr::Path(p) if p.path.segments.last().is_some_and(|s| s.ident == "powi"));
            for (i, a) in c.args.iter_mut().enumerate() {
                if !(powi && i == 1) {
                    floats(a);
                }
            }
        }
        _ => {}
    }
}

/// The functions of `f64` that are read, with how many arguments follow the receiver.
const METHODS: [(&str, usize); 24] = [
    ("sqrt", 0),
    ("cbrt", 0),
    ("sin", 0),
    ("cos", 0),
    ("tan", 0),
    ("exp", 0),
    ("ln", 0),
    ("log10", 0),
    ("log2", 0),
    ("abs", 0),
    ("signum", 0),
    ("sinh", 0),
    ("cosh", 0),
    ("tanh", 0),
    ("asin", 0),
    ("acos", 0),
    ("atan", 0),
    ("recip", 0),
    ("atan2", 1),
    ("hypot", 1),
    ("powi", 1),
    ("powf", 1),
    ("log", 1),
    ("mul_add", 2),
];

/// The constants of `std::f64::consts` that are read.
fn named_constant(name: &str) -> Option<Expr> {
    match name {
        "PI" => Some(Expr::pi()),
        "TAU" => Some(Expr::pi() * 2),
        "FRAC_PI_2" => Some(Expr::pi() / 2),
        _ => None,
    }
}

/// Reads `body` with each parameter bound to its expression; `what` names the function
/// in messages ("the kinetic energy `t`"). `None` when something was reported.
pub fn read(
    body: &syn::Block,
    params: &[(String, Expr)],
    what: &str,
    errors: &mut Errors,
) -> Option<Expr> {
    let mut reader = Reader {
        names: params.iter().cloned().collect(),
        what,
        errors,
        failed: false,
    };
    let value = reader.block(body);
    if reader.failed {
        None
    } else {
        value
    }
}

struct Reader<'a, 'e> {
    /// The parameters and the `let` bindings so far (a later `let` shadows).
    names: HashMap<String, Expr>,
    what: &'a str,
    errors: &'e mut Errors,
    failed: bool,
}

impl Reader<'_, '_> {
    fn error(&mut self, span: Span, message: impl std::fmt::Display) -> Option<Expr> {
        self.errors.at(span, message);
        self.failed = true;
        None
    }

    fn refuse(&mut self, span: Span, found: &str) -> Option<Expr> {
        let message = format!(
            "{} cannot be read from the {}: {ACCEPTED}",
            found, self.what
        );
        self.error(span, message)
    }

    fn block(&mut self, block: &syn::Block) -> Option<Expr> {
        let Some((last, lets)) = block.stmts.split_last() else {
            return self.error(
                block.span(),
                format!(
                    "the {} is empty: write its value as the last expression of the body, e.g. `m * v.powi(2) / 2.0`",
                    self.what
                ),
            );
        };
        for stmt in lets {
            self.statement(stmt);
        }
        match last {
            Stmt::Expr(e, None) => self.expr(e),
            Stmt::Expr(RustExpr::Return(r), _) => match &r.expr {
                Some(e) => self.expr(e),
                None => self.refuse(r.span(), "`return` without a value"),
            },
            other => {
                self.statement(other);
                self.error(
                    other.span(),
                    format!(
                        "the {} ends with a statement: write its value as the last expression of the body, without a `;`",
                        self.what
                    ),
                )
            }
        }
    }

    /// A `let name = value;` (or `let name: f64 = value;`), bound for what follows.
    fn statement(&mut self, stmt: &Stmt) {
        let local = match stmt {
            Stmt::Local(local) => local,
            other => {
                self.refuse(other.span(), "a statement other than `let name = value;`");
                return;
            }
        };
        let ident = match &local.pat {
            syn::Pat::Ident(p) if p.by_ref.is_none() && p.subpat.is_none() => &p.ident,
            syn::Pat::Type(t) => match &*t.pat {
                syn::Pat::Ident(p) if p.by_ref.is_none() && p.subpat.is_none() => &p.ident,
                other => {
                    self.refuse(other.span(), "a `let` pattern other than one name");
                    return;
                }
            },
            other => {
                self.refuse(other.span(), "a `let` pattern other than one name");
                return;
            }
        };
        let Some(init) = &local.init else {
            self.refuse(local.span(), "a `let` without a value");
            return;
        };
        if let Some((_, diverge)) = &init.diverge {
            self.refuse(diverge.span(), "`let ... else`");
            return;
        }
        if let Some(value) = self.expr(&init.expr) {
            self.names.insert(crate::parse::name_of(ident), value);
        }
    }

    fn expr(&mut self, e: &RustExpr) -> Option<Expr> {
        match e {
            RustExpr::Paren(p) => self.expr(&p.expr),
            RustExpr::Group(g) => self.expr(&g.expr),
            RustExpr::Block(b) if b.label.is_none() => {
                let saved = self.names.clone();
                let value = self.block(&b.block);
                self.names = saved;
                value
            }
            RustExpr::Lit(lit) => self.literal(&lit.lit),
            RustExpr::Unary(u) => match u.op {
                UnOp::Neg(_) => self.expr(&u.expr).map(|x| -x),
                _ => self.refuse(u.op.span(), &format!("the operator `{}`", tokens(&u.op))),
            },
            RustExpr::Binary(b) => {
                let (l, r) = (self.expr(&b.left), self.expr(&b.right));
                let (l, r) = (l?, r?);
                match b.op {
                    BinOp::Add(_) => Some(l + r),
                    BinOp::Sub(_) => Some(l - r),
                    BinOp::Mul(_) => Some(l * r),
                    BinOp::Div(_) => Some(l / r),
                    _ => self.refuse(b.op.span(), &format!("the operator `{}`", tokens(&b.op))),
                }
            }
            RustExpr::Path(p) => self.path(p),
            RustExpr::MethodCall(m) => {
                let receiver = self.expr(&m.receiver);
                let args: Vec<&RustExpr> = m.args.iter().collect();
                let name = m.method.to_string();
                if m.turbofish.is_some() {
                    return self.refuse(m.method.span(), &format!("`{name}::<...>`"));
                }
                self.function(&name, m.method.span(), receiver, &args, m.span())
            }
            RustExpr::Call(c) => {
                let name = match &*c.func {
                    RustExpr::Path(p) if p.qself.is_none() => f64_function(&p.path),
                    _ => None,
                };
                let Some(name) = name else {
                    return self
                        .refuse(c.func.span(), &format!("the call of `{}`", tokens(&c.func)));
                };
                let Some((first, rest)) = c
                    .args
                    .iter()
                    .collect::<Vec<_>>()
                    .split_first()
                    .map(|(f, r)| (*f, r.to_vec()))
                else {
                    return self.error(
                        c.span(),
                        format!(
                            "`f64::{name}` takes the number it applies to first: `f64::{name}(x)`"
                        ),
                    );
                };
                let receiver = self.expr(first);
                self.function(&name, c.func.span(), receiver, &rest, c.span())
            }
            RustExpr::Cast(c) => self.refuse(c.as_token.span(), "a cast (`as`)"),
            RustExpr::Macro(m) => self.refuse(m.span(), "a macro"),
            RustExpr::If(i) => self.refuse(i.if_token.span(), "an `if`"),
            RustExpr::Match(m) => self.refuse(m.match_token.span(), "a `match`"),
            other => self.refuse(other.span(), &format!("`{}`", short(other))),
        }
    }

    fn literal(&mut self, lit: &Lit) -> Option<Expr> {
        match lit {
            Lit::Float(f) if matches!(f.suffix(), "" | "f64") => {
                number(f.base10_digits()).or_else(|| {
                    self.error(
                        f.span(),
                        format!("the literal `{f}` is not a finite number"),
                    )
                })
            }
            Lit::Int(i) if i.suffix() == "f64" => number(i.base10_digits()).or_else(|| {
                self.error(
                    i.span(),
                    format!("the literal `{i}` is not a finite number"),
                )
            }),
            Lit::Int(i) => self.error(
                i.span(),
                format!(
                    "the integer literal `{i}` stands where the {} needs an f64: write {}.0",
                    self.what,
                    i.base10_digits()
                ),
            ),
            Lit::Float(f) => self.error(
                f.span(),
                format!(
                    "the literal `{f}` is not an f64: write it without the suffix `{}`",
                    f.suffix()
                ),
            ),
            other => self.refuse(other.span(), &format!("the literal `{}`", tokens(other))),
        }
    }

    fn path(&mut self, p: &syn::ExprPath) -> Option<Expr> {
        if p.qself.is_none() {
            if let Some(ident) = p.path.get_ident() {
                let name = crate::parse::name_of(ident);
                if let Some(value) = self.names.get(&name) {
                    return Some(value.clone());
                }
                if let Some(c) = named_constant(&name) {
                    return Some(c);
                }
                let mut known: Vec<&str> = self.names.keys().map(String::as_str).collect();
                known.sort_unstable();
                let close = resonance_sym::names::closest(&name, known.iter().copied())
                    .map(|s| format!(" (did you mean '{s}'?)"))
                    .unwrap_or_default();
                return self.error(
                    ident.span(),
                    format!(
                        "'{name}' is neither a parameter of the {} nor a `let` of its body{close}: add it as a parameter (it binds by name to a constant, coordinate, speed or `time`), or bind it with `let`",
                        self.what
                    ),
                );
            }
            let segments: Vec<String> = p
                .path
                .segments
                .iter()
                .map(|s| s.ident.to_string())
                .collect();
            if let Some((last, prefix)) = segments.split_last() {
                let prefix: Vec<&str> = prefix.iter().map(String::as_str).collect();
                let consts = matches!(
                    prefix.as_slice(),
                    ["consts"] | ["f64", "consts"] | ["std" | "core", "f64", "consts"]
                );
                if consts && let Some(c) = named_constant(last) {
                    return Some(c);
                }
            }
        }
        self.refuse(p.span(), &format!("the path `{}`", tokens(p)))
    }

    /// `receiver.name(args)` or `f64::name(receiver, args)`.
    fn function(
        &mut self,
        name: &str,
        name_span: Span,
        receiver: Option<Expr>,
        args: &[&RustExpr],
        span: Span,
    ) -> Option<Expr> {
        let Some(&(_, arity)) = METHODS.iter().find(|(n, _)| *n == name) else {
            return self.refuse(name_span, &format!("the function `{name}`"));
        };
        if args.len() != arity {
            return self.error(
                span,
                format!(
                    "`{name}` takes {arity} argument{} after the number it applies to, and here it has {}",
                    if arity == 1 { "" } else { "s" },
                    args.len()
                ),
            );
        }
        if name == "powi" {
            let power = self.integer(args[0]);
            let x = receiver?;
            return Some(x.pow(power?));
        }
        let values: Vec<Option<Expr>> = args.iter().map(|a| self.expr(a)).collect();
        let x = receiver?;
        let values: Vec<Expr> = values.into_iter().collect::<Option<_>>()?;
        Some(match (name, values.as_slice()) {
            ("sqrt", []) => x.sqrt(),
            ("cbrt", []) => x.pow(Expr::rational(1, 3).ok()?),
            ("sin", []) => x.sin(),
            ("cos", []) => x.cos(),
            ("tan", []) => x.tan(),
            ("exp", []) => x.exp(),
            ("ln", []) => x.ln(),
            ("log10", []) => x.ln() / Expr::int(10).ln(),
            ("log2", []) => x.ln() / Expr::int(2).ln(),
            ("abs", []) => x.abs(),
            ("signum", []) => x.sign(),
            ("sinh", []) => x.sinh(),
            ("cosh", []) => x.cosh(),
            ("tanh", []) => x.tanh(),
            ("asin", []) => x.asin(),
            ("acos", []) => x.acos(),
            ("atan", []) => x.atan(),
            ("recip", []) => Expr::int(1) / x,
            ("atan2", [other]) => x.atan2(other),
            ("hypot", [other]) => (x.pow(2) + other.pow(2)).sqrt(),
            ("powf", [power]) => x.pow(power),
            ("log", [base]) => x.ln() / base.ln(),
            ("mul_add", [a, b]) => x * a + b,
            _ => return self.refuse(name_span, &format!("the function `{name}`")),
        })
    }

    /// The integer literal power of `powi`, possibly negated.
    fn integer(&mut self, e: &RustExpr) -> Option<i64> {
        match e {
            RustExpr::Lit(syn::ExprLit {
                lit: Lit::Int(i), ..
            }) => i.base10_parse::<i32>().ok().map(i64::from),
            RustExpr::Unary(u) if matches!(u.op, UnOp::Neg(_)) => self.integer(&u.expr).map(|k| -k),
            RustExpr::Paren(p) => self.integer(&p.expr),
            RustExpr::Group(g) => self.integer(&g.expr),
            other => {
                self.errors.at(
                    other.span(),
                    "`powi` takes an integer literal power, as in `x.powi(2)`; for any other power write `x.powf(y)`",
                );
                self.failed = true;
                None
            }
        }
    }
}

/// `name` of the path `f64::name`.
fn f64_function(path: &syn::Path) -> Option<String> {
    let segments: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
    match segments.as_slice() {
        [ty, name] if ty == "f64" => Some(name.clone()),
        [std, ty, name] if (std == "std" || std == "core") && ty == "f64" => Some(name.clone()),
        _ => None,
    }
}

/// A decimal literal's digits as an exact rational when it is one with an `i64`
/// numerator and denominator (`9.81` is 981/100, as written), else as a float.
fn number(digits: &str) -> Option<Expr> {
    let x: f64 = digits.parse().ok()?;
    if !x.is_finite() {
        return None;
    }
    exact(digits).or_else(|| Expr::float(x).ok())
}

fn exact(digits: &str) -> Option<Expr> {
    let (mantissa, exponent) = match digits.find(['e', 'E']) {
        Some(i) => (&digits[..i], digits[i + 1..].parse::<i32>().ok()?),
        None => (digits, 0),
    };
    let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let all = format!("{whole}{fraction}");
    let n: i64 = all.parse().ok()?;
    let scale = exponent - i32::try_from(fraction.len()).ok()?;
    let power = |k: i32| 10_i64.checked_pow(u32::try_from(k).ok()?);
    if scale >= 0 {
        Some(Expr::int(n.checked_mul(power(scale)?)?))
    } else {
        Expr::rational(n, power(-scale)?).ok()
    }
}

fn tokens(t: &impl ToTokens) -> String {
    t.to_token_stream().to_string()
}

/// The text of an expression, shortened for a message.
fn short(e: &RustExpr) -> String {
    let text = tokens(e);
    if text.chars().count() > 40 {
        let cut: String = text.chars().take(37).collect();
        format!("{cut}...")
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_text(body: &str, params: &[&str]) -> Result<Expr, Vec<String>> {
        let block: syn::Block = syn::parse_str(body).unwrap();
        let params: Vec<(String, Expr)> = params
            .iter()
            .map(|p| (p.to_string(), Expr::constant(p).unwrap()))
            .collect();
        let mut errors = Errors::default();
        match read(&block, &params, "kinetic energy `t`", &mut errors) {
            Some(e) if errors.is_empty() => Ok(e),
            _ => Err(errors.messages()),
        }
    }

    /// The same expression written in the symbolic engine's own syntax.
    fn parsed(text: &str, names: &[&str]) -> Expr {
        let mut s = resonance_sym::Scope::new();
        s.constants(names.iter().copied()).unwrap();
        s.parse(text).unwrap()
    }

    #[test]
    fn bodies_become_expressions() {
        let p = ["m", "g", "l", "theta"];
        let got = read_text("{ let h = l * (1.0 - theta.cos()); m * g * h }", &p);
        assert_eq!(got.unwrap(), parsed("m*g*l*(1 - cos(theta))", &p));
        let p = ["m", "l", "w"];
        let got = read_text("{ let v = l * w; let v = -v; m * (v).powi(2) / 2.0 }", &p);
        assert_eq!(got.unwrap(), parsed("m*l^2*w^2/2", &p));
        let got = read_text(
            "{ f64::sin(x) + x.powf(0.5) - std::f64::consts::PI }",
            &["x"],
        );
        assert_eq!(got.unwrap(), parsed("sin(x) + sqrt(x) - pi", &["x"]));
        // Decimal literals are the exact numbers written.
        let got = read_text("{ 9.81 * x + 1e-3 * x.powi(-2) + 2.5e1 }", &["x"]);
        assert_eq!(
            got.unwrap(),
            parsed("981/100*x + 1/1000*x^(-2) + 25", &["x"])
        );
        let got = read_text(
            "{ x.atan2(y) + f64::hypot(x, y) + x.mul_add(2.0, y) }",
            &["x", "y"],
        );
        assert_eq!(
            got.unwrap(),
            parsed("atan2(x, y) + sqrt(x^2 + y^2) + 2*x + y", &["x", "y"])
        );
    }

    #[test]
    fn what_cannot_be_read_is_reported_on_its_token() {
        let e = read_text("{ 2 * x }", &["x"]).unwrap_err();
        assert_eq!(e, ["the integer literal `2` stands where the kinetic energy `t` needs an f64: write 2.0"]);
        let e = read_text("{ if x > 0.0 { x } else { -x } }", &["x"]).unwrap_err();
        assert!(e[0].starts_with("an `if` cannot be read from the kinetic energy `t`: an energy body is read symbolically"), "{e:?}");
        let e = read_text("{ x.powi(n) }", &["x", "n"]).unwrap_err();
        assert_eq!(e, ["`powi` takes an integer literal power, as in `x.powi(2)`; for any other power write `x.powf(y)`"]);
        let e = read_text("{ mas * x }", &["mass", "x"]).unwrap_err();
        assert!(e[0].starts_with("'mas' is neither a parameter of the kinetic energy `t` nor a `let` of its body (did you mean 'mass'?)"), "{e:?}");
        let e = read_text("{ x.floor() + 2 }", &["x"]).unwrap_err();
        assert_eq!(e.len(), 2, "{e:?}");
        assert!(
            read_text("{ }", &[]).unwrap_err()[0].starts_with("the kinetic energy `t` is empty")
        );
    }
}
