//! Printing: plain text that the parser reads back (`Display`), Unicode text for humans,
//! and LaTeX.
//!
//! All three walk the canonical form, so equal expressions print identically. Products
//! split into a numerator and a denominator (`m*l^2*omega^2/2`), negative terms print with
//! ` - `, `x^(1/2)` prints as a square root.

use std::fmt;

use crate::expr::{split_coeff, Expr, Func, Node};
use crate::number::Number;

#[derive(Clone, Copy, PartialEq, Eq)]
enum Style {
    Text,
    Unicode,
    Latex(Names),
}

/// How LaTeX writes names: as [`Expr::to_latex`] always has, or as a textbook does.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Names {
    Plain,
    Textbook(Textbook),
}

/// The options of the textbook LaTeX ([`Expr::to_textbook_latex`]): speeds and
/// accelerations as the dotted coordinate (`\dot{\theta}`, `\ddot{\theta}`), Greek names as
/// symbols, trailing digits as subscripts (`q_{1}`), names of several letters in italics
/// (`\mathit{mp}`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Textbook {
    /// Writes a speed by its declared name (`\omega`, its derivative `\dot{\omega}`)
    /// instead of the dotted coordinate.
    pub keep_speed_names: bool,
}

// Precedence of what was printed, and of what a context needs.
const SUM: u8 = 1;
const PRODUCT: u8 = 2;
const UNARY: u8 = 3;
const POWER: u8 = 4;
const ATOM: u8 = 5;

impl fmt::Display for Expr {
    /// Plain text in the parser's syntax: `m*l^2*omega^2/2 - g*l*m*(1 - cos(theta))`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&print(self, Style::Text, 0))
    }
}

impl Expr {
    /// Unicode text: `l²·m·ω²/2 − g·l·m·(1 − cos(θ))`, speeds as `θ̇`, Greek names as
    /// letters, trailing digits as subscripts.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["m", "l", "g"])?;
    /// s.coordinate("theta")?;
    /// let e = s.parse("m*l^2*theta'^2/2 - m*g*l*(1 - cos(theta))")?;
    /// assert_eq!(e.to_unicode(), "l²·m·θ̇²/2 − g·l·m·(1 − cos(θ))");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn to_unicode(&self) -> String {
        print(self, Style::Unicode, 0)
    }

    /// LaTeX: `\frac{l^{2} m \dot{\theta}^{2}}{2}`, `\cos\left(q_{1} - q_{2}\right)`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Scope;
    /// let mut s = Scope::new();
    /// s.constants(["m", "l"])?;
    /// s.coordinate("theta")?;
    /// let e = s.parse("m*l^2*theta'^2/2")?;
    /// assert_eq!(e.to_latex(), r"\frac{l^{2} m \dot{\theta}^{2}}{2}");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn to_latex(&self) -> String {
        print(self, Style::Latex(Names::Plain), 0)
    }

    /// LaTeX as a textbook writes it (see [`Textbook`]): a speed `omega` of `theta` is
    /// `\dot{\theta}`, a constant `T0` is `T_{0}`, `mp` is `\mathit{mp}`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Scope, Textbook};
    /// let mut s = Scope::new();
    /// s.constants(["mp", "l", "T0"])?;
    /// s.coordinate_with_speed("theta", "omega")?;
    /// let e = s.parse("mp*l^2*omega' + T0*omega")?;
    /// assert_eq!(e.to_textbook_latex(Textbook::default()),
    ///     r"l^{2} \mathit{mp} \ddot{\theta} + T_{0} \dot{\theta}");
    /// let named = Textbook { keep_speed_names: true };
    /// assert_eq!(e.to_textbook_latex(named), r"l^{2} \mathit{mp} \dot{\omega} + T_{0} \omega");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn to_textbook_latex(&self, options: Textbook) -> String {
        print(self, Style::Latex(Names::Textbook(options)), 0)
    }
}

/// A matrix of expressions in textbook LaTeX (see [`Expr::to_textbook_latex`]), as a
/// `bmatrix`: the bracketed matrices of vibrations textbooks.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::{textbook_matrix, Scope, Textbook};
/// let mut s = Scope::new();
/// s.constants(["m1", "k"])?;
/// let m = [vec![s.parse("m1")?, s.parse("0")?], vec![s.parse("0")?, s.parse("k")?]];
/// assert_eq!(textbook_matrix(&m, Textbook::default()),
///     r"\begin{bmatrix} m_{1} & 0 \\ 0 & k \end{bmatrix}");
/// # Ok::<(), resonance::sym::Error>(())
/// ```
pub fn textbook_matrix(rows: &[Vec<Expr>], options: Textbook) -> String {
    let body: Vec<String> = rows
        .iter()
        .map(|row| {
            row.iter()
                .map(|e| e.to_textbook_latex(options))
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect();
    format!(
        "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
        body.join(" \\\\ ")
    )
}

/// A matrix of expressions (such as a mass matrix from [`Expr::hessian`]) as a LaTeX
/// `pmatrix`.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::{latex_matrix, Scope};
/// let mut s = Scope::new();
/// s.constants(["m", "k"])?;
/// let m = [
///     vec![s.parse("m")?, s.parse("0")?],
///     vec![s.parse("0")?, s.parse("m/2")?],
/// ];
/// assert_eq!(latex_matrix(&m),
///     r"\begin{pmatrix} m & 0 \\ 0 & \frac{m}{2} \end{pmatrix}");
/// # Ok::<(), resonance::sym::Error>(())
/// ```
pub fn latex_matrix(rows: &[Vec<Expr>]) -> String {
    let body: Vec<String> = rows
        .iter()
        .map(|row| {
            row.iter()
                .map(Expr::to_latex)
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect();
    format!(
        "\\begin{{pmatrix}} {} \\end{{pmatrix}}",
        body.join(" \\\\ ")
    )
}

pub(crate) const GREEK: [(&str, &str); 34] = [
    ("alpha", "α"),
    ("beta", "β"),
    ("gamma", "γ"),
    ("delta", "δ"),
    ("epsilon", "ε"),
    ("zeta", "ζ"),
    ("eta", "η"),
    ("theta", "θ"),
    ("iota", "ι"),
    ("kappa", "κ"),
    ("lambda", "λ"),
    ("mu", "μ"),
    ("nu", "ν"),
    ("xi", "ξ"),
    ("omicron", "ο"),
    ("rho", "ρ"),
    ("sigma", "σ"),
    ("tau", "τ"),
    ("upsilon", "υ"),
    ("phi", "φ"),
    ("chi", "χ"),
    ("psi", "ψ"),
    ("omega", "ω"),
    ("Gamma", "Γ"),
    ("Delta", "Δ"),
    ("Theta", "Θ"),
    ("Lambda", "Λ"),
    ("Xi", "Ξ"),
    ("Pi", "Π"),
    ("Sigma", "Σ"),
    ("Upsilon", "Υ"),
    ("Phi", "Φ"),
    ("Psi", "Ψ"),
    ("Omega", "Ω"),
];

/// Splits `theta_1` / `q12` into the base and the subscript.
fn split_subscript(name: &str) -> (&str, &str) {
    if let Some(i) = name.find('_')
        && i > 0
        && i + 1 < name.len()
    {
        return (&name[..i], &name[i + 1..]);
    }
    let digits = name.len() - name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    if digits > 0 && digits < name.len() {
        (&name[..name.len() - digits], &name[name.len() - digits..])
    } else {
        (name, "")
    }
}

fn name_in(name: &str, style: Style) -> String {
    let (base, sub) = split_subscript(name);
    let greek = GREEK.iter().find(|(n, _)| *n == base);
    match style {
        Style::Text => name.to_string(),
        Style::Unicode => {
            let mut out = greek.map_or(base.to_string(), |(_, g)| g.to_string());
            if sub.chars().all(|c| c.is_ascii_digit()) {
                out.extend(sub.chars().map(subscript_digit));
            } else {
                out.push('_');
                out.push_str(sub);
            }
            out
        }
        Style::Latex(names) => {
            let font = match names {
                Names::Plain => "mathrm",
                Names::Textbook(_) => "mathit",
            };
            let mut out = match greek {
                Some((n, _)) => format!("\\{n}"),
                None if base.len() > 1 => format!("\\{font}{{{}}}", base.replace('_', "\\_")),
                None => base.to_string(),
            };
            if !sub.is_empty() {
                out.push_str(&format!("_{{{}}}", sub.replace('_', "\\_")));
            }
            out
        }
    }
}

fn subscript_digit(c: char) -> char {
    char::from_u32(0x2080 + c.to_digit(10).unwrap_or(0)).unwrap_or(c)
}

fn superscript(text: &str) -> Option<String> {
    text.chars()
        .map(|c| match c {
            '0' => Some('⁰'),
            '1' => Some('¹'),
            '2' => Some('²'),
            '3' => Some('³'),
            '4' => Some('⁴'),
            '5' => Some('⁵'),
            '6' => Some('⁶'),
            '7' => Some('⁷'),
            '8' => Some('⁸'),
            '9' => Some('⁹'),
            _ => None,
        })
        .collect()
}

fn coordinate(name: &str, speed: Option<&str>, order: u8, style: Style) -> String {
    let dotted = matches!(
        style,
        Style::Latex(Names::Textbook(Textbook {
            keep_speed_names: false
        }))
    );
    let (base, extra) = match speed {
        Some(s) if order >= 1 && !dotted => (s, order - 1),
        _ => (name, order),
    };
    match style {
        Style::Text => format!("{base}{}", "'".repeat(extra.into())),
        Style::Unicode => {
            let mut out = name_in(base, style);
            // The dots go on the first character (the letter, before any subscript).
            let mark = match extra {
                0 => return out,
                1 => '\u{307}',
                2 => '\u{308}',
                _ => return format!("{out}{}", "′".repeat(extra.into())),
            };
            let first = out.chars().next().map_or(0, char::len_utf8);
            out.insert(first, mark);
            out
        }
        Style::Latex(_) => {
            let (b, sub) = split_subscript(base);
            let b = name_in(b, style);
            let decorated = match extra {
                0 => b,
                1 => format!("\\dot{{{b}}}"),
                2 => format!("\\ddot{{{b}}}"),
                3 => format!("\\dddot{{{b}}}"),
                k => format!("{b}^{{({k})}}"),
            };
            if sub.is_empty() {
                decorated
            } else {
                format!("{decorated}_{{{}}}", sub.replace('_', "\\_"))
            }
        }
    }
}

fn number(n: Number, style: Style) -> (String, u8) {
    let text = n.to_string();
    // Only a leading sign becomes the Unicode minus (not the one of an exponent).
    let signed = |t: String| match (style, t.strip_prefix('-')) {
        (Style::Unicode, Some(rest)) => format!("−{rest}"),
        _ => t,
    };
    match n {
        Number::Rational(p, 1) => (signed(text), if p < 0 { UNARY } else { ATOM }),
        Number::Rational(p, q) if matches!(style, Style::Latex(_)) => {
            let sign = if p < 0 { "-" } else { "" };
            (
                format!("{sign}\\frac{{{}}}{{{q}}}", p.unsigned_abs()),
                if p < 0 { UNARY } else { PRODUCT },
            )
        }
        Number::Rational(..) => (signed(text), PRODUCT),
        Number::Float(x) => {
            let text = if matches!(style, Style::Latex(_)) {
                latex_float(&text)
            } else {
                text
            };
            (signed(text), if x < 0.0 { UNARY } else { ATOM })
        }
    }
}

fn latex_float(text: &str) -> String {
    match text.split_once('e') {
        Some((m, e)) => format!("{m} \\cdot 10^{{{e}}}"),
        None => text.to_string(),
    }
}

fn wrap(text: String, prec: u8, need: u8, style: Style) -> String {
    if prec >= need {
        text
    } else if matches!(style, Style::Latex(_)) {
        format!("\\left({text}\\right)")
    } else {
        format!("({text})")
    }
}

/// Prints `e` for a context that needs precedence at least `need`.
fn print(e: &Expr, style: Style, need: u8) -> String {
    let (text, prec) = print_prec(e, style);
    wrap(text, prec, need, style)
}

fn print_prec(e: &Expr, style: Style) -> (String, u8) {
    match e.node() {
        Node::Number(n) => number(*n, style),
        Node::Pi => (
            match style {
                Style::Text => "pi",
                Style::Unicode => "π",
                Style::Latex(_) => "\\pi",
            }
            .to_string(),
            ATOM,
        ),
        Node::Time => (
            if style == Style::Text { "time" } else { "t" }.to_string(),
            ATOM,
        ),
        Node::Constant(name) => (name_in(name, style), ATOM),
        Node::Coordinate { name, speed, order } => {
            (coordinate(name, speed.as_deref(), *order, style), ATOM)
        }
        Node::Add(terms) => (print_sum(terms, style), SUM),
        Node::Mul(_) | Node::Pow(..) => print_product(e, style),
        Node::Function(f, x) => (print_function(*f, x, style, None), ATOM),
        Node::Atan2(y, x) => {
            let (y, x) = (print(y, style, 0), print(x, style, 0));
            let text = match style {
                Style::Latex(_) => format!("\\operatorname{{atan2}}\\left({y}, {x}\\right)"),
                _ => format!("atan2({y}, {x})"),
            };
            (text, ATOM)
        }
    }
}

fn print_sum(terms: &[Expr], style: Style) -> String {
    let (plus, minus) = match style {
        Style::Unicode => (" + ", " − "),
        _ => (" + ", " - "),
    };
    let mut out = String::new();
    for (i, t) in terms.iter().enumerate() {
        if i == 0 {
            out.push_str(&print(t, style, SUM));
        } else if crate::simplify::reads_negative(t) && !matches!(t.node(), Node::Add(_)) {
            out.push_str(minus);
            out.push_str(&print(&-t, style, PRODUCT));
        } else {
            out.push_str(plus);
            out.push_str(&print(t, style, PRODUCT));
        }
    }
    out
}

fn print_function(f: Func, x: &Expr, style: Style, power: Option<String>) -> String {
    match style {
        Style::Text | Style::Unicode => {
            let arg = print(x, style, 0);

            match (f, style) {
                (Func::Abs, Style::Unicode) => format!("|{arg}|"),
                (Func::Sign, Style::Unicode) => format!("sgn({arg})"),
                // sin²(θ), as the book writes it.
                (_, Style::Unicode) => {
                    format!("{}{}({arg})", f.name(), power.as_deref().unwrap_or(""))
                }
                _ => format!("{}({arg})", f.name()),
            }
        }
        Style::Latex(_) => {
            let arg = print(x, style, 0);
            let p = power.unwrap_or_default();
            match f {
                Func::Exp => format!("e^{{{arg}}}"),
                Func::Abs => format!("\\left|{arg}\\right|{p}"),
                Func::Sign => format!("\\operatorname{{sgn}}{p}\\left({arg}\\right)"),
                Func::Asin | Func::Acos | Func::Atan => {
                    format!("\\arc{}{p}\\left({arg}\\right)", &f.name()[1..])
                }
                _ => format!("\\{}{p}\\left({arg}\\right)", f.name()),
            }
        }
    }
}

/// A power `base^exp` with a positive exponent (negative ones go to denominators).
fn print_power(base: &Expr, exp: &Expr, style: Style) -> (String, u8) {
    if exp.as_number() == Some(Number::Rational(1, 2)) {
        let arg = print(base, style, 0);
        return (
            match style {
                Style::Text => format!("sqrt({arg})"),
                Style::Unicode => {
                    let (_, prec) = print_prec(base, style);
                    if prec >= ATOM {
                        format!("√{arg}")
                    } else {
                        format!("√({arg})")
                    }
                }
                Style::Latex(_) => format!("\\sqrt{{{arg}}}"),
            },
            ATOM,
        );
    }
    let integer = exp.as_number().and_then(Number::as_integer);
    match style {
        Style::Text => {
            let b = print(base, style, ATOM);
            let x = print(exp, style, ATOM);
            (format!("{b}^{x}"), POWER)
        }
        Style::Unicode => {
            let b = print(base, style, ATOM);
            match integer.and_then(|k| superscript(&k.to_string())) {
                Some(s) => match base.node() {
                    Node::Function(f, x) if !matches!(f, Func::Abs | Func::Sign) => {
                        (print_function(*f, x, style, Some(s)), POWER)
                    }
                    _ => (format!("{b}{s}"), POWER),
                },
                None => (format!("{b}^{}", print(exp, style, ATOM)), POWER),
            }
        }
        Style::Latex(_) => {
            let x = print(exp, style, 0);
            match base.node() {
                Node::Function(f, arg) if integer.is_some() && *f != Func::Exp => (
                    print_function(*f, arg, style, Some(format!("^{{{x}}}"))),
                    POWER,
                ),
                _ => (format!("{}^{{{x}}}", print(base, style, ATOM)), POWER),
            }
        }
    }
}

/// A product or a power: coefficient, numerator factors, denominator factors.
fn print_product(e: &Expr, style: Style) -> (String, u8) {
    let (coeff, factors) = split_coeff(e);
    let mut num: Vec<(String, u8)> = Vec::new();
    let mut den: Vec<(String, u8)> = Vec::new();
    let negative = coeff.is_negative();
    let c = if negative { -coeff } else { coeff };
    match c {
        Number::Rational(p, q) => {
            if p != 1 {
                num.push((p.to_string(), ATOM));
            }
            if q != 1 {
                den.push((q.to_string(), ATOM));
            }
        }
        Number::Float(_) => num.push(number(c, style)),
    }
    for f in factors {
        let (b, x) = crate::expr::base_exp(f);
        let is_pow = matches!(f.node(), Node::Pow(..));
        match x.as_number() {
            Some(n) if is_pow && n.is_negative() => {
                let flipped = Expr::number(-n);
                den.push(if flipped.is_one() {
                    print_prec(b, style)
                } else {
                    print_power(b, &flipped, style)
                });
            }
            _ if is_pow => num.push(print_power(b, x, style)),
            _ => num.push(print_prec(f, style)),
        }
    }
    let join = |items: &[(String, u8)]| -> (String, u8) {
        if items.len() == 1 {
            return items[0].clone();
        }
        let sep = match style {
            Style::Text => "*",
            Style::Unicode => "·",
            Style::Latex(_) => " ",
        };
        let parts: Vec<String> = items
            .iter()
            .map(|(t, p)| wrap(t.clone(), *p, POWER.min(PRODUCT + 1), style))
            .collect();
        (parts.join(sep), PRODUCT)
    };
    let minus = if style == Style::Unicode { "−" } else { "-" };
    let (body, prec) = if den.is_empty() {
        join(&num)
    } else if matches!(style, Style::Latex(_)) {
        let n = if num.is_empty() {
            "1".to_string()
        } else {
            join(&num).0
        };
        (format!("\\frac{{{n}}}{{{}}}", join(&den).0), ATOM)
    } else {
        let n = if num.is_empty() {
            "1".to_string()
        } else {
            let (t, p) = join(&num);
            wrap(t, p, PRODUCT, style)
        };
        let (d, p) = join(&den);
        (format!("{n}/{}", wrap(d, p, POWER, style)), PRODUCT)
    };
    if negative {
        // `-x*y` reads as `(-x)*y`, the same product: no parentheses needed.
        (format!("{minus}{body}"), UNARY)
    } else {
        (body, prec)
    }
}
