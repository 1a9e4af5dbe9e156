//! Numerical evaluation: a compiled flat program, and the tree walk it is checked against.
//!
//! [`Program::compile`] turns an expression vector into one flat list of instructions over
//! a register file. Each distinct node becomes one register, so common subexpressions,
//! across all the outputs, are computed once (hash-consing makes equal subtrees one node;
//! value numbering also shares the common prefixes of product and sum chains), and a
//! product used only by the next sum is fused into it. Evaluation then writes into the
//! preallocated registers: no allocation per call.
//!
//! Both the program and [`Expr::eval`] lower every node the same way (sums as a chain of
//! `+`/`-` in canonical order, products as numerator / denominator, integer powers by
//! `powi`), so they agree to rounding.

use crate::expr::FastMap;
use std::f64::consts::PI;

use crate::expr::{base_exp, split_coeff, Expr, Func, Node};
use crate::names::{closest, list};
use crate::number::Number;
use crate::simplify::{pow, reads_negative};
use crate::Error;

/// How a node is computed from its parts (shared by the compiler, the tree walk and the
/// Rust emitter, so all three round alike).
pub(crate) enum Lowered {
    Const(f64),
    Var,
    /// Terms with "subtract" flags; the first flag means "negate".
    Sum(Vec<(bool, Expr)>),
    Prod {
        coeff: Option<f64>,
        num: Vec<Expr>,
        den: Vec<Expr>,
    },
    Powi(Expr, i32),
    Powf(Expr, Expr),
    Sqrt(Expr),
    Fun(Func, Expr),
    Atan2(Expr, Expr),
}

pub(crate) fn lower(e: &Expr) -> Lowered {
    match e.node() {
        Node::Number(n) => Lowered::Const(n.to_f64()),
        Node::Pi => Lowered::Const(PI),
        Node::Constant(_) | Node::Time | Node::Coordinate { .. } => Lowered::Var,
        Node::Add(terms) => Lowered::Sum(
            terms
                .iter()
                .map(|t| {
                    if reads_negative(t) && !matches!(t.node(), Node::Add(_)) {
                        (true, -t)
                    } else {
                        (false, t.clone())
                    }
                })
                .collect(),
        ),
        Node::Pow(b, x) => match x.as_number() {
            Some(n) if n.is_negative() => Lowered::Prod {
                coeff: None,
                num: Vec::new(),
                den: vec![pow(b, &Expr::number(-n))],
            },
            Some(Number::Rational(1, 2)) => Lowered::Sqrt(b.clone()),
            Some(n) => match n.as_integer().and_then(|k| i32::try_from(k).ok()) {
                Some(k) => Lowered::Powi(b.clone(), k),
                None => Lowered::Powf(b.clone(), x.clone()),
            },
            None => Lowered::Powf(b.clone(), x.clone()),
        },
        Node::Mul(_) => {
            let (c, factors) = split_coeff(e);
            let mut num = Vec::new();
            let mut den = Vec::new();
            for f in factors {
                let (b, x) = base_exp(f);
                match x.as_number() {
                    Some(n) if n.is_negative() && matches!(f.node(), Node::Pow(..)) => {
                        den.push(pow(b, &Expr::number(-n)))
                    }
                    _ => num.push(f.clone()),
                }
            }
            Lowered::Prod {
                coeff: (!c.is_one()).then(|| c.to_f64()),
                num,
                den,
            }
        }
        Node::Function(f, x) => Lowered::Fun(*f, x.clone()),
        Node::Atan2(y, x) => Lowered::Atan2(y.clone(), x.clone()),
    }
}

fn combine(acc: Option<f64>, v: f64) -> Option<f64> {
    Some(match acc {
        Some(a) => a * v,
        None => v,
    })
}

impl Expr {
    /// Evaluates by walking the tree (no sharing, no compilation): the reference the
    /// compiled [`Program`] is checked against. `vars[i]` takes `values[i]`.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::Scope;
    /// let mut s = Scope::new();
    /// let m = s.constant("m")?;
    /// let x = s.coordinate("x")?;
    /// let e = s.parse("m*x'^2/2")?;
    /// assert_eq!(e.eval(&[m, x.dt()?], &[2.0, 3.0])?, 9.0);
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn eval(&self, vars: &[Expr], values: &[f64]) -> Result<f64, Error> {
        if vars.len() != values.len() {
            return Err(Error::Length {
                what: "values",
                expected: vars.len(),
                found: values.len(),
            });
        }
        let env: FastMap<&Expr, f64> = vars.iter().zip(values.iter().copied()).collect();
        walk(self, &env, vars)
    }
}

pub(crate) fn unbound(e: &Expr, inputs: &[Expr]) -> Error {
    let names: Vec<String> = inputs.iter().map(Expr::to_string).collect();
    Error::Unbound {
        name: e.to_string(),
        suggestion: closest(&e.to_string(), names.iter().map(String::as_str)).map(str::to_string),
        inputs: list(&names),
    }
}

fn walk(e: &Expr, env: &FastMap<&Expr, f64>, vars: &[Expr]) -> Result<f64, Error> {
    Ok(match lower(e) {
        Lowered::Const(c) => c,
        Lowered::Var => *env.get(e).ok_or_else(|| unbound(e, vars))?,
        Lowered::Sum(terms) => {
            let mut acc = 0.0;
            for (i, (minus, t)) in terms.iter().enumerate() {
                let v = walk(t, env, vars)?;
                acc = match (i, minus) {
                    (0, false) => v,
                    (0, true) => -v,
                    (_, false) => acc + v,
                    (_, true) => acc - v,
                };
            }
            acc
        }
        Lowered::Prod { coeff, num, den } => {
            let mut acc = coeff;
            for f in &num {
                acc = combine(acc, walk(f, env, vars)?);
            }
            let mut d = None;
            for f in &den {
                d = combine(d, walk(f, env, vars)?);
            }
            match d {
                Some(d) => acc.unwrap_or(1.0) / d,
                None => acc.unwrap_or(1.0),
            }
        }
        Lowered::Powi(b, k) => walk(&b, env, vars)?.powi(k),
        Lowered::Powf(b, x) => walk(&b, env, vars)?.powf(walk(&x, env, vars)?),
        Lowered::Sqrt(b) => walk(&b, env, vars)?.sqrt(),
        Lowered::Fun(f, x) => f.apply(walk(&x, env, vars)?),
        Lowered::Atan2(y, x) => walk(&y, env, vars)?.atan2(walk(&x, env, vars)?),
    })
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Op {
    Add(u32, u32),
    Sub(u32, u32),
    Mul(u32, u32),
    Div(u32, u32),
    Neg(u32),
    Powi(u32, i32),
    Powf(u32, u32),
    Sqrt(u32),
    Fun(Func, u32),
    /// `atan2(y, x)`.
    Atan2(u32, u32),
    /// `a + b*c`, two roundings (the same bits as the two operations).
    MulAdd(u32, u32, u32),
    /// `a - b*c`.
    MulSub(u32, u32, u32),
}

#[derive(Clone, Copy, Debug)]
struct Instr {
    op: Op,
    dst: u32,
}

/// An expression vector compiled to a flat instruction list with shared subexpressions.
///
/// Compile once, evaluate many times: [`Program::eval`] for one point,
/// [`Program::eval_batch`] for many; neither allocates. A program owns its registers, so
/// evaluation takes `&mut self`; clone it for another thread.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::{Program, Scope};
/// let mut s = Scope::new();
/// let [g, l] = [s.constant("g")?, s.constant("l")?];
/// let theta = s.coordinate("theta")?;
/// let rhs = [theta.dt()?, s.parse("-g/l*sin(theta)")?];
/// let mut p = Program::compile(&rhs, &[g, l, theta.clone(), theta.dt()?])?;
/// let mut out = [0.0; 2];
/// p.eval(&[9.81, 1.0, 0.5, 0.1], &mut out)?;
/// assert_eq!(out, [0.1, -9.81 * 0.5f64.sin()]);
/// # Ok::<(), resonance::sym::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Program {
    inputs: Vec<Expr>,
    code: Vec<Instr>,
    outputs: Vec<u32>,
    registers: Vec<f64>,
    /// Registers of the batch evaluator, `LANES` points side by side; made by the first
    /// batch and reused.
    lanes: Vec<[f64; LANES]>,
}

/// Points evaluated side by side by [`Program::eval_batch`]: each instruction runs over a
/// short array, which amortizes the dispatch and lets the compiler vectorize.
const LANES: usize = 8;

fn lanewise(x: &[f64; LANES], f: impl Fn(f64) -> f64) -> [f64; LANES] {
    let mut r = [0.0; LANES];
    for (r, &x) in r.iter_mut().zip(x) {
        *r = f(x);
    }
    r
}

fn lanewise2(x: &[f64; LANES], y: &[f64; LANES], f: impl Fn(f64, f64) -> f64) -> [f64; LANES] {
    let mut r = [0.0; LANES];
    for i in 0..LANES {
        r[i] = f(x[i], y[i]);
    }
    r
}

struct Compiler {
    slots: FastMap<Expr, u32>,
    /// Value numbering: an instruction already emitted with the same operands is reused,
    /// which also shares the common prefixes of product and sum chains.
    emitted: FastMap<Op, u32>,
    code: Vec<Instr>,
    registers: Vec<f64>,
}

impl Compiler {
    fn fresh(&mut self, value: f64) -> u32 {
        self.registers.push(value);
        (self.registers.len() - 1) as u32
    }

    fn emit(&mut self, op: Op) -> u32 {
        let op = match op {
            Op::Add(a, b) => Op::Add(a.min(b), a.max(b)),
            Op::Mul(a, b) => Op::Mul(a.min(b), a.max(b)),
            other => other,
        };
        if let Some(&dst) = self.emitted.get(&op) {
            return dst;
        }
        let dst = self.fresh(0.0);
        self.code.push(Instr { op, dst });
        self.emitted.insert(op, dst);
        dst
    }

    fn constant(&mut self, c: f64) -> u32 {
        let key = Expr::number(Number::float(c));
        if let Some(&s) = self.slots.get(&key) {
            return s;
        }
        let s = self.fresh(c);
        self.slots.insert(key, s);
        s
    }

    fn compile(&mut self, e: &Expr, inputs: &[Expr]) -> Result<u32, Error> {
        if let Some(&s) = self.slots.get(e) {
            return Ok(s);
        }
        let slot = match lower(e) {
            Lowered::Const(c) => self.fresh(c),
            Lowered::Var => return Err(unbound(e, inputs)),
            Lowered::Sum(terms) => {
                let mut acc = 0;
                for (i, (minus, t)) in terms.iter().enumerate() {
                    let v = self.compile(t, inputs)?;
                    acc = match (i, minus) {
                        (0, false) => v,
                        (0, true) => self.emit(Op::Neg(v)),
                        (_, false) => self.emit(Op::Add(acc, v)),
                        (_, true) => self.emit(Op::Sub(acc, v)),
                    };
                }
                acc
            }
            Lowered::Prod { coeff, num, den } => {
                let mut acc = coeff.map(|c| self.constant(c));
                for f in &num {
                    let v = self.compile(f, inputs)?;
                    acc = Some(match acc {
                        Some(a) => self.emit(Op::Mul(a, v)),
                        None => v,
                    });
                }
                let mut d = None;
                for f in &den {
                    let v = self.compile(f, inputs)?;
                    d = Some(match d {
                        Some(a) => self.emit(Op::Mul(a, v)),
                        None => v,
                    });
                }
                let acc = match acc {
                    Some(a) => a,
                    None => self.constant(1.0),
                };
                match d {
                    Some(d) => self.emit(Op::Div(acc, d)),
                    None => acc,
                }
            }
            Lowered::Powi(b, k) => {
                let b = self.compile(&b, inputs)?;
                if k == 2 {
                    // x*x is what powi(x, 2) computes, bit for bit, without the call.
                    self.emit(Op::Mul(b, b))
                } else {
                    self.emit(Op::Powi(b, k))
                }
            }
            Lowered::Powf(b, x) => {
                let b = self.compile(&b, inputs)?;
                let x = self.compile(&x, inputs)?;
                self.emit(Op::Powf(b, x))
            }
            Lowered::Sqrt(b) => {
                let b = self.compile(&b, inputs)?;
                self.emit(Op::Sqrt(b))
            }
            Lowered::Fun(f, x) => {
                let x = self.compile(&x, inputs)?;
                self.emit(Op::Fun(f, x))
            }
            Lowered::Atan2(y, x) => {
                let y = self.compile(&y, inputs)?;
                let x = self.compile(&x, inputs)?;
                self.emit(Op::Atan2(y, x))
            }
        };
        self.slots.insert(e.clone(), slot);
        Ok(slot)
    }
}

/// Folds a product used only by the sum or difference that follows into one `MulAdd` or
/// `MulSub` instruction: fewer dispatches, the same arithmetic.
fn fuse_multiply_add(code: Vec<Instr>, outputs: &[u32], registers: usize) -> Vec<Instr> {
    let mut uses = vec![0u32; registers];
    let mut product: Vec<Option<(u32, u32)>> = vec![None; registers];
    for ins in &code {
        let operands: &[u32] = match &ins.op {
            Op::Add(a, b)
            | Op::Sub(a, b)
            | Op::Mul(a, b)
            | Op::Div(a, b)
            | Op::Powf(a, b)
            | Op::Atan2(a, b) => &[*a, *b],
            Op::Neg(a) | Op::Powi(a, _) | Op::Sqrt(a) | Op::Fun(_, a) => std::slice::from_ref(a),
            Op::MulAdd(..) | Op::MulSub(..) => &[],
        };
        for &o in operands {
            uses[o as usize] += 1;
        }
        if let Op::Mul(a, b) = ins.op {
            product[ins.dst as usize] = Some((a, b));
        }
    }
    for &o in outputs {
        uses[o as usize] += 1;
    }
    let single = |s: u32| uses[s as usize] == 1 && product[s as usize].is_some();
    let mut fused_away = vec![false; registers];
    let mut out: Vec<Instr> = Vec::with_capacity(code.len());
    for ins in code {
        let op = match ins.op {
            Op::Add(a, b) if single(b) => {
                let (x, y) = product[b as usize].unwrap_or((0, 0));
                fused_away[b as usize] = true;
                Op::MulAdd(a, x, y)
            }
            Op::Add(a, b) if single(a) => {
                let (x, y) = product[a as usize].unwrap_or((0, 0));
                fused_away[a as usize] = true;
                Op::MulAdd(b, x, y)
            }
            Op::Sub(a, b) if single(b) => {
                let (x, y) = product[b as usize].unwrap_or((0, 0));
                fused_away[b as usize] = true;
                Op::MulSub(a, x, y)
            }
            other => other,
        };
        out.push(Instr { op, dst: ins.dst });
    }
    out.retain(|ins| !fused_away[ins.dst as usize]);
    out
}

impl Program {
    /// Compiles `exprs` as functions of `inputs` (distinct variables, in the order
    /// [`eval`](Program::eval) takes their values). Every variable the expressions use must
    /// be an input.
    pub fn compile(exprs: &[Expr], inputs: &[Expr]) -> Result<Program, Error> {
        let mut c = Compiler {
            slots: FastMap::default(),
            emitted: FastMap::default(),
            code: Vec::new(),
            registers: Vec::new(),
        };
        for v in inputs {
            let problem = if !v.is_variable() {
                Some("not a variable")
            } else if c.slots.contains_key(v) {
                Some("given twice")
            } else {
                None
            };
            if let Some(problem) = problem {
                return Err(Error::BadInput {
                    what: v.to_string(),
                    problem,
                });
            }
            let s = c.fresh(0.0);
            c.slots.insert(v.clone(), s);
        }
        let mut outputs = Vec::with_capacity(exprs.len());
        for e in exprs {
            outputs.push(c.compile(e, inputs)?);
        }
        let code = fuse_multiply_add(c.code, &outputs, c.registers.len());
        Ok(Program {
            inputs: inputs.to_vec(),
            code,
            outputs,
            registers: c.registers,
            lanes: Vec::new(),
        })
    }

    /// The inputs, in order.
    pub fn inputs(&self) -> &[Expr] {
        &self.inputs
    }

    /// How many values [`eval`](Program::eval) writes.
    pub fn n_outputs(&self) -> usize {
        self.outputs.len()
    }

    /// How many instructions one evaluation runs (after sharing).
    pub fn n_instructions(&self) -> usize {
        self.code.len()
    }

    fn run(&mut self, inputs: &[f64], out: &mut [f64]) {
        let r = &mut self.registers;
        r[..inputs.len()].copy_from_slice(inputs);
        for ins in &self.code {
            let v = match ins.op {
                Op::Add(a, b) => r[a as usize] + r[b as usize],
                Op::Sub(a, b) => r[a as usize] - r[b as usize],
                Op::Mul(a, b) => r[a as usize] * r[b as usize],
                Op::Div(a, b) => r[a as usize] / r[b as usize],
                Op::Neg(a) => -r[a as usize],
                Op::Powi(a, k) => r[a as usize].powi(k),
                Op::Powf(a, b) => r[a as usize].powf(r[b as usize]),
                Op::Sqrt(a) => r[a as usize].sqrt(),
                Op::Fun(f, a) => f.apply(r[a as usize]),
                Op::Atan2(a, b) => r[a as usize].atan2(r[b as usize]),
                Op::MulAdd(a, b, c) => r[a as usize] + r[b as usize] * r[c as usize],
                Op::MulSub(a, b, c) => r[a as usize] - r[b as usize] * r[c as usize],
            };
            r[ins.dst as usize] = v;
        }
        for (o, &s) in out.iter_mut().zip(&self.outputs) {
            *o = r[s as usize];
        }
    }

    /// Evaluates at one point: `inputs` in the compiled order, results into `out`.
    pub fn eval(&mut self, inputs: &[f64], out: &mut [f64]) -> Result<(), Error> {
        self.check("inputs", self.inputs.len(), inputs.len())?;
        self.check("out", self.outputs.len(), out.len())?;
        self.run(inputs, out);
        Ok(())
    }

    /// Evaluates at many points: `inputs` holds one row of inputs per point (row-major),
    /// `out` one row of outputs per point.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Program, Scope};
    /// let mut s = Scope::new();
    /// let x = s.coordinate("x")?;
    /// let mut p = Program::compile(&[s.parse("x^2")?, s.parse("-x")?], &[x])?;
    /// let mut out = [0.0; 6];
    /// p.eval_batch(&[1.0, 2.0, 3.0], &mut out)?;
    /// assert_eq!(out, [1.0, -1.0, 4.0, -2.0, 9.0, -3.0]);
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn eval_batch(&mut self, inputs: &[f64], out: &mut [f64]) -> Result<(), Error> {
        let (n_in, n_out) = (self.inputs.len(), self.outputs.len());
        let points = inputs
            .len()
            .checked_div(n_in)
            .unwrap_or(out.len() / n_out.max(1));
        self.check("inputs", points * n_in, inputs.len())?;
        self.check("out", points * n_out, out.len())?;
        if self.lanes.is_empty() && points > 1 {
            self.lanes = self.registers.iter().map(|&v| [v; LANES]).collect();
        }
        let mut first = 0;
        while points - first >= LANES {
            self.run_lanes(&inputs[first * n_in..], &mut out[first * n_out..]);
            first += LANES;
        }
        for p in first..points {
            let (i, o) = (p * n_in, p * n_out);
            self.run(&inputs[i..i + n_in], &mut out[o..o + n_out]);
        }
        Ok(())
    }

    /// `LANES` points at once (the same operations as [`Program::run`], lane by lane, so
    /// the results are the same bits).
    fn run_lanes(&mut self, inputs: &[f64], out: &mut [f64]) {
        let (n_in, n_out) = (self.inputs.len(), self.outputs.len());
        let r = &mut self.lanes;
        for (k, reg) in r.iter_mut().take(n_in).enumerate() {
            for (lane, v) in reg.iter_mut().enumerate() {
                *v = inputs[lane * n_in + k];
            }
        }
        for ins in &self.code {
            let v = match ins.op {
                Op::Add(a, b) => lanewise2(&r[a as usize], &r[b as usize], |x, y| x + y),
                Op::Sub(a, b) => lanewise2(&r[a as usize], &r[b as usize], |x, y| x - y),
                Op::Mul(a, b) => lanewise2(&r[a as usize], &r[b as usize], |x, y| x * y),
                Op::Div(a, b) => lanewise2(&r[a as usize], &r[b as usize], |x, y| x / y),
                Op::Neg(a) => lanewise(&r[a as usize], |x| -x),
                Op::Powi(a, k) => lanewise(&r[a as usize], |x| x.powi(k)),
                Op::Powf(a, b) => lanewise2(&r[a as usize], &r[b as usize], f64::powf),
                Op::Sqrt(a) => lanewise(&r[a as usize], f64::sqrt),
                Op::Fun(f, a) => lanewise(&r[a as usize], |x| f.apply(x)),
                Op::Atan2(a, b) => lanewise2(&r[a as usize], &r[b as usize], f64::atan2),
                Op::MulAdd(a, b, c) => {
                    let (x, y, z) = (&r[a as usize], &r[b as usize], &r[c as usize]);
                    let mut v = [0.0; LANES];
                    for i in 0..LANES {
                        v[i] = x[i] + y[i] * z[i];
                    }
                    v
                }
                Op::MulSub(a, b, c) => {
                    let (x, y, z) = (&r[a as usize], &r[b as usize], &r[c as usize]);
                    let mut v = [0.0; LANES];
                    for i in 0..LANES {
                        v[i] = x[i] - y[i] * z[i];
                    }
                    v
                }
            };
            r[ins.dst as usize] = v;
        }
        for (k, &s) in self.outputs.iter().enumerate() {
            for (lane, &v) in r[s as usize].iter().enumerate() {
                out[lane * n_out + k] = v;
            }
        }
    }

    fn check(&self, what: &'static str, expected: usize, found: usize) -> Result<(), Error> {
        if expected == found {
            Ok(())
        } else {
            Err(Error::Length {
                what,
                expected,
                found,
            })
        }
    }
}
