//! One function body: expressions lowered to a sequence of `let`s, one per distinct node of
//! their DAG (common subexpressions across all the outputs computed once), with `sin_cos`
//! where both the sine and the cosine of one argument are needed.
//!
//! Every node is lowered as [`Program`](crate::Program) lowers it (sums as a chain of
//! `+`/`-` in canonical order, products as numerator / denominator, `x*x` for a square,
//! `powi` for other integer powers), so the emitted code and the evaluator round alike,
//! with one exception: the sine and cosine of a difference of angles `a - b`, where both
//! angles occur in two or more such arguments (the absolute angles of a chain of links,
//! whose mass matrix holds `cos(qi - qj)` for every pair), are expanded as
//! `sin a cos b - cos a sin b` and `cos a cos b + sin a sin b` over one `sin_cos` per
//! angle: n of them instead of n (n - 1) / 2, agreeing with the evaluator to a few units in
//! the last place.

use std::collections::{BTreeSet, HashMap};

use crate::eval::{lower, unbound, Lowered};
use crate::expr::{Expr, FastMap, Func, Node};
use crate::number::float_text;
use crate::Error;

/// rustfmt's default width: a chain that fits stays on one line, so the text is already
/// what rustfmt would write.
const WIDTH: usize = 100;
const INDENT: &str = "    ";

/// Where the variables come from: the function's parameters.
pub(super) struct Inputs {
    /// Each variable with the Rust expression that reads it (`p[0]`, `q[1]`, `t`).
    vars: FastMap<Expr, (String, usize)>,
    /// In order, for the error of an unbound variable.
    order: Vec<Expr>,
}

impl Inputs {
    /// `groups`: each parameter (`p`, `q`, `u`) with its variables; `time` is `t`.
    pub(super) fn new(groups: &[(&str, &[Expr])], time: bool) -> Inputs {
        let mut vars = FastMap::default();
        let mut order = Vec::new();
        for (g, (name, list)) in groups.iter().enumerate() {
            for (i, v) in list.iter().enumerate() {
                vars.insert(v.clone(), (format!("{name}[{i}]"), g));
                order.push(v.clone());
            }
        }
        if time {
            vars.insert(Expr::time(), ("t".to_string(), groups.len()));
            order.push(Expr::time());
        }
        Inputs { vars, order }
    }
}

/// An operand: a literal, a parameter read, or a `let` name.
#[derive(Clone)]
enum Val {
    Lit(f64),
    Name(String),
}

impl Val {
    fn text(&self) -> String {
        match self {
            Val::Lit(c) if c.is_nan() => "f64::NAN".into(),
            Val::Lit(c) if c.is_infinite() => if *c > 0.0 {
                "f64::INFINITY"
            } else {
                "f64::NEG_INFINITY"
            }
            .into(),
            Val::Lit(c) => float_text(*c),
            Val::Name(n) => n.clone(),
        }
    }
}

/// The body being written.
pub(super) struct Body<'a> {
    inputs: &'a Inputs,
    memo: FastMap<Expr, Val>,
    /// Value numbering on the text of a right-hand side.
    texts: HashMap<String, String>,
    /// The `(sin, cos)` names of arguments whose sine and cosine both occur.
    pairs: FastMap<Expr, (String, String)>,
    both: FastMap<Expr, ()>,
    /// Arguments `a - b` whose sine and cosine are built from those of `a` and `b`.
    differences: FastMap<Expr, (Expr, Expr)>,
    lines: Vec<String>,
    next: usize,
    /// Which parameter groups are read (the rest are written `_p`, so nothing warns).
    used: BTreeSet<usize>,
    /// Whether the `sign` helper is needed.
    pub(super) sign: bool,
}

impl<'a> Body<'a> {
    /// A body for `outputs` (scanned for sine/cosine pairs first).
    pub(super) fn new(inputs: &'a Inputs, outputs: &[&Expr]) -> Body<'a> {
        let mut seen: FastMap<Expr, ()> = FastMap::default();
        let mut stack: Vec<Expr> = outputs.iter().map(|e| (*e).clone()).collect();
        let (mut sin, mut cos): (FastMap<Expr, ()>, FastMap<Expr, ()>) = Default::default();
        while let Some(e) = stack.pop() {
            if seen.insert(e.clone(), ()).is_some() {
                continue;
            }
            match e.node() {
                Node::Function(Func::Sin, x) => {
                    sin.insert(x.clone(), ());
                }
                Node::Function(Func::Cos, x) => {
                    cos.insert(x.clone(), ());
                }
                _ => {}
            }
            stack.extend(e.children());
        }
        let differences = angle_differences(sin.keys().chain(cos.keys()));
        let mut both: FastMap<Expr, ()> = sin
            .into_keys()
            .filter(|x| cos.contains_key(x))
            .map(|x| (x, ()))
            .collect();
        for (x, (a, b)) in &differences {
            both.remove(x);
            both.insert(a.clone(), ());
            both.insert(b.clone(), ());
        }
        Body {
            inputs,
            memo: FastMap::default(),
            texts: HashMap::new(),
            pairs: FastMap::default(),
            both,
            differences,
            lines: Vec::new(),
            next: 0,
            used: BTreeSet::new(),
            sign: false,
        }
    }

    fn fresh(&mut self) -> String {
        self.next += 1;
        format!("x{}", self.next - 1)
    }

    /// A `let` for `rhs`, or the earlier one with the same text.
    fn bind(&mut self, rhs: String) -> Val {
        if let Some(name) = self.texts.get(&rhs) {
            return Val::Name(name.clone());
        }
        let name = self.fresh();
        self.lines.push(format!("{INDENT}let {name} = {rhs};"));
        self.texts.insert(rhs, name.clone());
        Val::Name(name)
    }

    /// An operand that takes a method call: a literal is bound to a typed `let` first.
    fn receiver(&mut self, v: Val) -> String {
        match v {
            Val::Lit(_) => {
                let name = self.fresh();
                self.lines
                    .push(format!("{INDENT}let {name}: f64 = {};", v.text()));
                name
            }
            Val::Name(n) => n,
        }
    }

    /// Joins `first op x op y ...` into as few `let`s as fit the width, left to right
    /// (Rust's `+ - * /` associate to the left, as the evaluator's chains do).
    fn chain(&mut self, first: String, rest: Vec<(&'static str, Val)>) -> Val {
        let mut acc = first;
        let mut pending = false;
        for (op, v) in rest {
            let piece = format!(" {op} {}", v.text());
            // `let x123 = ` and `;` around the text, with the name the `let` would get.
            let frame = INDENT.len() + "let  = ;".len() + format!("x{}", self.next).len();
            if pending && frame + acc.len() + piece.len() > WIDTH {
                acc = self.bind(acc).text();
            }
            acc.push_str(&piece);
            pending = true;
        }
        if pending {
            self.bind(acc)
        } else if acc.starts_with(|c: char| c.is_ascii_alphabetic()) {
            Val::Name(acc)
        } else {
            // A lone literal or negation: typed, so that a method call on it compiles.
            let name = self.fresh();
            self.lines.push(format!("{INDENT}let {name}: f64 = {acc};"));
            Val::Name(name)
        }
    }

    /// The value of `e`, emitting what it needs.
    fn value(&mut self, e: &Expr) -> Result<Val, Error> {
        if let Some(v) = self.memo.get(e) {
            return Ok(v.clone());
        }
        let v = match lower(e) {
            Lowered::Const(c) => Val::Lit(c),
            Lowered::Var => {
                let (text, group) = self
                    .inputs
                    .vars
                    .get(e)
                    .cloned()
                    .ok_or_else(|| unbound(e, &self.inputs.order))?;
                self.used.insert(group);
                Val::Name(text)
            }
            Lowered::Sum(terms) => {
                let mut vals = Vec::with_capacity(terms.len());
                for (minus, t) in &terms {
                    vals.push((*minus, self.value(t)?));
                }
                let mut it = vals.into_iter();
                let first = match it.next() {
                    Some((false, v)) => v.text(),
                    Some((true, Val::Lit(c))) => Val::Lit(-c).text(),
                    Some((true, Val::Name(n))) => format!("-{n}"),
                    None => "0.0".into(),
                };
                let rest = it.map(|(m, v)| (if m { "-" } else { "+" }, v)).collect();
                self.chain(first, rest)
            }
            Lowered::Prod { coeff, num, den } => {
                let mut factors: Vec<Val> = coeff.map(Val::Lit).into_iter().collect();
                for f in &num {
                    factors.push(self.value(f)?);
                }
                if factors.is_empty() {
                    factors.push(Val::Lit(1.0));
                }
                // -1 * x is -x, bit for bit: written as the negation.
                if let (Some(-1.0), [_, second, ..]) = (coeff, factors.as_slice()) {
                    let negated = match second {
                        Val::Lit(c) => Val::Lit(-c),
                        Val::Name(n) => Val::Name(format!("-{n}")),
                    };
                    factors.splice(0..2, [negated]);
                }
                let mut it = factors.into_iter();
                let first = it.next().map(|v| v.text()).unwrap_or_default();
                let numerator = self.chain(first, it.map(|v| ("*", v)).collect());
                if den.is_empty() {
                    numerator
                } else {
                    let mut ds = Vec::with_capacity(den.len());
                    for f in &den {
                        ds.push(self.value(f)?);
                    }
                    let mut it = ds.into_iter();
                    let first = it.next().map(|v| v.text()).unwrap_or_default();
                    let d = self.chain(first, it.map(|v| ("*", v)).collect());
                    let rhs = format!("{} / {}", numerator.text(), d.text());
                    self.bind(rhs)
                }
            }
            Lowered::Powi(b, 2) => {
                let b = self.value(&b)?.text();
                self.bind(format!("{b} * {b}"))
            }
            Lowered::Powi(b, k) => {
                let b = self.value(&b)?;
                let b = self.receiver(b);
                self.bind(format!("{b}.powi({k})"))
            }
            Lowered::Powf(b, x) => {
                let b = self.value(&b)?;
                let b = self.receiver(b);
                let x = self.value(&x)?.text();
                self.bind(format!("{b}.powf({x})"))
            }
            Lowered::Sqrt(b) => {
                let b = self.value(&b)?;
                let b = self.receiver(b);
                self.bind(format!("{b}.sqrt()"))
            }
            Lowered::Fun(f @ (Func::Sin | Func::Cos), x) if self.differences.contains_key(&x) => {
                // Only the one asked for (the memo keeps it): a mass matrix needs cosines only.
                let (a, b) = self.differences[&x].clone();
                let (sa, ca) = self.sin_cos(&a)?;
                let (sb, cb) = self.sin_cos(&b)?;
                if f == Func::Sin {
                    self.bind(format!("{sa} * {cb} - {ca} * {sb}"))
                } else {
                    self.bind(format!("{ca} * {cb} + {sa} * {sb}"))
                }
            }
            Lowered::Fun(f @ (Func::Sin | Func::Cos), x) if self.both.contains_key(&x) => {
                let (s, c) = self.sin_cos(&x)?;
                Val::Name(if f == Func::Sin { s } else { c })
            }
            Lowered::Fun(Func::Sign, x) => {
                self.sign = true;
                let x = self.value(&x)?.text();
                self.bind(format!("sign({x})"))
            }
            Lowered::Fun(f, x) => {
                let x = self.value(&x)?;
                let x = self.receiver(x);
                let method = match f {
                    Func::Ln => "ln",
                    other => other.name(),
                };
                self.bind(format!("{x}.{method}()"))
            }
            Lowered::Atan2(y, x) => {
                let y = self.value(&y)?;
                let y = self.receiver(y);
                let x = self.value(&x)?.text();
                self.bind(format!("{y}.atan2({x})"))
            }
        };
        self.memo.insert(e.clone(), v.clone());
        Ok(v)
    }

    /// The names of `sin x` and `cos x`, from one `sin_cos` emitted the first time.
    fn sin_cos(&mut self, x: &Expr) -> Result<(String, String), Error> {
        if let Some(pair) = self.pairs.get(x) {
            return Ok(pair.clone());
        }
        let arg = self.value(x)?;
        let arg = self.receiver(arg);
        let (s, c) = (self.fresh(), self.fresh());
        self.lines
            .push(format!("{INDENT}let ({s}, {c}) = {arg}.sin_cos();"));
        self.pairs.insert(x.clone(), (s.clone(), c.clone()));
        Ok((s, c))
    }

    /// `target = value;` for a nonzero entry; false (nothing written) for a zero one.
    pub(super) fn assign(&mut self, target: &str, e: &Expr) -> Result<bool, Error> {
        if e.is_zero() {
            return Ok(false);
        }
        let v = self.value(e)?.text();
        self.lines.push(format!("{INDENT}{target} = {v};"));
        Ok(true)
    }

    /// A line of its own (indented).
    pub(super) fn line(&mut self, text: &str) {
        self.lines.push(format!("{INDENT}{text}"));
    }

    /// A line placed before everything written so far.
    pub(super) fn prepend(&mut self, text: &str) {
        self.lines.insert(0, format!("{INDENT}{text}"));
    }

    /// Whether parameter group `g` (in the order given to [`Inputs::new`], time last) is read.
    pub(super) fn uses(&self, g: usize) -> bool {
        self.used.contains(&g)
    }

    /// Marks a group as read by code written outside the expressions.
    pub(super) fn mark(&mut self, g: usize) {
        self.used.insert(g);
    }

    /// The body's lines.
    pub(super) fn finish(self) -> Vec<String> {
        self.lines
    }
}

/// The sine and cosine arguments worth expanding: `a - b` of two variables, each of which
/// occurs in at least two arguments (its own sine or cosine counts as one), so that the
/// expansion reuses one `sin_cos` per angle.
fn angle_differences<'e>(arguments: impl Iterator<Item = &'e Expr>) -> FastMap<Expr, (Expr, Expr)> {
    let arguments: BTreeSet<&Expr> = arguments.collect();
    let difference = |x: &Expr| -> Option<(Expr, Expr)> {
        let Lowered::Sum(terms) = lower(x) else {
            return None;
        };
        let [(m0, t0), (m1, t1)] = terms.as_slice() else {
            return None;
        };
        let vars = matches!(lower(t0), Lowered::Var) && matches!(lower(t1), Lowered::Var);
        match (vars, m0, m1) {
            // `a - b`, or `-a + b` (the first flag negates): b - a.
            (true, false, true) => Some((t0.clone(), t1.clone())),
            (true, true, false) => Some((t1.clone(), t0.clone())),
            _ => None,
        }
    };
    let candidates: Vec<(Expr, (Expr, Expr))> = (arguments.iter())
        .filter_map(|x| difference(x).map(|ab| ((*x).clone(), ab)))
        .collect();
    let mut uses: FastMap<Expr, usize> = FastMap::default();
    for (_, (a, b)) in &candidates {
        *uses.entry(a.clone()).or_default() += 1;
        *uses.entry(b.clone()).or_default() += 1;
    }
    for x in &arguments {
        if let Some(n) = uses.get_mut(*x) {
            *n += 1;
        }
    }
    candidates
        .into_iter()
        .filter(|(_, (a, b))| uses[a] >= 2 && uses[b] >= 2)
        .collect()
}
