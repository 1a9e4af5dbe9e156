//! Rust source from the equations of motion: the same numbers as [`Program`](crate::Program)
//! evaluates at run time, as plain functions the compiler optimizes.
//!
//! [`RustSource`] writes, for `M(q, t) q̈ = f(q, q̇, t)`, fixed-size, allocation-free
//! functions of the constants `p`, the time `t`, the coordinates `q` and the speeds `u`
//! (each in the order of the [`EquationsOfMotion`]):
//!
//! * `mass_matrix`, `forcing`: M and f;
//! * `rhs`: the state derivative `[u, M⁻¹ f]`, M v' = f solved by Gaussian elimination
//!   with partial pivoting over fixed-size arrays (emitted beside it: the generated code
//!   depends on nothing);
//! * `jacobian_q`, `jacobian_u`: ∂f/∂q and ∂f/∂u, functions of the operating point;
//! * `measurements`, when measurements were added;
//! * with a [`Linearization`]: `linear_mass`, `linear_damping`, `linear_stiffness` (of the
//!   constants) and `linear_forcing` (F(t), of the constants and time).
//!
//! Each body is one `let` per distinct node of its expressions' DAG (shared
//! subexpressions are computed once), with `sin_cos` where both the sine and the cosine of
//! an argument occur. Nodes are lowered as the evaluator lowers them, so the emitted
//! functions and `Program` agree to rounding. The text is deterministic (equal input,
//! equal bytes) and already formatted as rustfmt formats it.
//!
//! Files: `body` (one function body, the common-subexpression pass), `solve` (the linear
//! solver and helpers written into the output).

mod body;
mod solve;

use body::{Body, Inputs};

use crate::expr::Expr;
use crate::lagrange::{EquationsOfMotion, Linearization};
use crate::Error;

/// The Rust source of a system's equations of motion, its Jacobians, its measurements and
/// optionally its linearization. Build it, then call [`emit`](RustSource::emit).
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::{emit::RustSource, Lagrange, Scope};
/// let mut s = Scope::new();
/// s.constants(["m", "g", "l"])?;
/// s.coordinate_with_speed("theta", "omega")?;
/// let mut pendulum = Lagrange::new(&s)?;
/// pendulum
///     .kinetic_energy("m*l^2*omega^2/2")?
///     .potential_energy("-m*g*l*cos(theta)")?;
/// let eom = pendulum.equations_of_motion()?;
/// let lin = eom.linearize(&[])?;
/// let code = RustSource::new(&eom)
///     .linearization(&lin)?
///     .measurement("height", s.parse("-l*cos(theta)")?)?
///     .emit()?;
/// assert!(code.contains("pub fn rhs(p: &[f64; 3], _t: f64, q: &[f64; 1], u: &[f64; 1])"));
/// assert!(code.contains("pub const MEASUREMENTS: [&str; 1] = [\"height\"];"));
/// # Ok::<(), resonance::sym::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct RustSource<'a> {
    eom: &'a EquationsOfMotion,
    linearization: Option<&'a Linearization>,
    measurements: Vec<(String, Expr)>,
}

impl<'a> RustSource<'a> {
    /// The source of `eom`'s functions (no linearization, no measurements yet).
    pub fn new(eom: &'a EquationsOfMotion) -> RustSource<'a> {
        RustSource {
            eom,
            linearization: None,
            measurements: Vec::new(),
        }
    }

    /// Adds the linear functions of `lin`, which must be a linearization of these equations
    /// (the same coordinates).
    pub fn linearization(&mut self, lin: &'a Linearization) -> Result<&mut Self, Error> {
        if let Some(q) = lin
            .coordinates()
            .iter()
            .chain(self.eom.coordinates())
            .find(|q| !lin.coordinates().contains(q) || !self.eom.coordinates().contains(q))
        {
            return Err(Error::In {
                place: "linearization given to RustSource".into(),
                error: Box::new(crate::eval::unbound(q, self.eom.coordinates())),
            });
        }
        self.linearization = Some(lin);
        Ok(self)
    }

    /// Adds a measurement: an expression of the constants, coordinates, speeds and time,
    /// returned by the emitted `measurements` under `name` (listed in `MEASUREMENTS`).
    pub fn measurement(&mut self, name: &str, e: Expr) -> Result<&mut Self, Error> {
        if self.measurements.iter().any(|(n, _)| n == name) {
            return Err(Error::Redeclared { name: name.into() });
        }
        let inputs = self.state_variables();
        if let Some(v) = e.variables().iter().find(|v| !inputs.contains(v)) {
            return Err(Error::In {
                place: format!("measurement '{name}'"),
                error: Box::new(crate::eval::unbound(v, &inputs)),
            });
        }
        self.measurements.push((name.to_string(), e));
        Ok(self)
    }

    fn state_variables(&self) -> Vec<Expr> {
        let mut v = self.eom.constants().to_vec();
        v.extend(self.eom.coordinates().iter().cloned());
        v.extend(self.eom.speeds().iter().cloned());
        v.push(Expr::time());
        v
    }

    /// The source text: a header comment, the name tables, then the functions.
    pub fn emit(&self) -> Result<String, Error> {
        let eom = self.eom;
        let (nc, n) = (eom.constants().len(), eom.coordinates().len());
        let mut out = String::new();
        out.push_str("// Generated by resonance-sym from the equations of motion M(q, t) q'' = f(q, q', t).\n");
        out.push_str(
            "// Parameters: p the constants, t the time, q the coordinates, u their speeds.\n",
        );
        names_table(
            &mut out,
            "CONSTANTS",
            "The constants, in the order of `p`.",
            eom.constants(),
        );
        names_table(
            &mut out,
            "COORDINATES",
            "The coordinates, in the order of `q`.",
            eom.coordinates(),
        );
        names_table(
            &mut out,
            "SPEEDS",
            "The speeds, in the order of `u`.",
            eom.speeds(),
        );
        let state = Inputs::new(
            &[
                ("p", eom.constants()),
                ("q", eom.coordinates()),
                ("u", eom.speeds()),
            ],
            true,
        );
        let mut helpers = Helpers::default();
        let signature = |b: &Body| -> String {
            let p = |g: usize, name: &str, ty: String| {
                format!("{}{name}: {ty}", if b.uses(g) { "" } else { "_" })
            };
            [
                p(0, "p", format!("&[f64; {nc}]")),
                p(3, "t", "f64".into()),
                p(1, "q", format!("&[f64; {n}]")),
                p(2, "u", format!("&[f64; {n}]")),
            ]
            .join(", ")
        };

        // M and f.
        let mass: Vec<&Expr> = eom.mass_matrix().iter().flatten().collect();
        let mut b = Body::new(&state, &mass);
        let m = matrix(&mut b, "m", eom.mass_matrix())?;
        b.line("m");
        function(
            &mut out,
            "The mass matrix M.",
            "mass_matrix",
            &signature(&b),
            &m,
            b,
            &mut helpers,
        );

        let forcing: Vec<&Expr> = eom.forcing().iter().collect();
        let mut b = Body::new(&state, &forcing);
        let f = vector(&mut b, "f", eom.forcing())?;
        b.line("f");
        function(
            &mut out,
            "The right-hand side f.",
            "forcing",
            &signature(&b),
            &f,
            b,
            &mut helpers,
        );

        // The state derivative: M and f in one body, so that they share subexpressions.
        let both: Vec<&Expr> = mass
            .iter()
            .copied()
            .chain(forcing.iter().copied())
            .collect();
        let mut b = Body::new(&state, &both);
        matrix(&mut b, "m", eom.mass_matrix())?;
        vector(&mut b, "f", eom.forcing())?;
        b.mark(2);
        b.line("let a = solve(m, f);");
        b.line(&format!("let mut dx = [0.0; {}];", 2 * n));
        b.line(&format!("dx[..{n}].copy_from_slice(u);"));
        b.line(&format!("dx[{n}..].copy_from_slice(&a);"));
        b.line("dx");
        helpers.solve = true;
        function(
            &mut out,
            "The state derivative `[u, M⁻¹ f]` (M v' = f solved by Gaussian elimination).",
            "rhs",
            &signature(&b),
            &format!("[f64; {}]", 2 * n),
            b,
            &mut helpers,
        );

        // The Jacobians of f.
        for (name, vars, doc) in [
            (
                "jacobian_q",
                eom.coordinates(),
                "∂f/∂q: row i, column j is ∂fᵢ/∂qⱼ.",
            ),
            (
                "jacobian_u",
                eom.speeds(),
                "∂f/∂u: row i, column j is ∂fᵢ/∂uⱼ.",
            ),
        ] {
            let jac = crate::jacobian(eom.forcing(), vars)?;
            let flat: Vec<&Expr> = jac.iter().flatten().collect();
            let mut b = Body::new(&state, &flat);
            let ty = matrix(&mut b, "j", &jac)?;
            b.line("j");
            function(&mut out, doc, name, &signature(&b), &ty, b, &mut helpers);
        }

        if !self.measurements.is_empty() {
            let k = self.measurements.len();
            let names: Vec<String> = self.measurements.iter().map(|(n, _)| n.clone()).collect();
            string_table(
                &mut out,
                "MEASUREMENTS",
                "The measurements, in the order of `measurements`.",
                &names,
            );
            let exprs: Vec<Expr> = self.measurements.iter().map(|(_, e)| e.clone()).collect();
            let refs: Vec<&Expr> = exprs.iter().collect();
            let mut b = Body::new(&state, &refs);
            let ty = vector(&mut b, "y", &exprs)?;
            b.line("y");
            debug_assert_eq!(ty, format!("[f64; {k}]"));
            function(
                &mut out,
                "The measurements, in the order of `MEASUREMENTS`.",
                "measurements",
                &signature(&b),
                &ty,
                b,
                &mut helpers,
            );
        }

        if let Some(lin) = self.linearization {
            self.linear(&mut out, lin, &mut helpers)?;
        }
        solve::write_helpers(&mut out, helpers.solve, helpers.sign);
        Ok(out)
    }

    /// `linear_mass`, `linear_damping`, `linear_stiffness` and `linear_forcing`.
    fn linear(
        &self,
        out: &mut String,
        lin: &Linearization,
        helpers: &mut Helpers,
    ) -> Result<(), Error> {
        let nc = self.eom.constants().len();
        let consts = Inputs::new(&[("p", self.eom.constants())], true);
        let signature = |b: &Body, time: bool| -> String {
            let p = format!("{}p: &[f64; {nc}]", if b.uses(0) { "" } else { "_" });
            if time {
                format!("{p}, {}t: f64", if b.uses(1) { "" } else { "_" })
            } else {
                p
            }
        };
        for (name, mat, doc) in [
            (
                "linear_mass",
                lin.mass(),
                "M of the linearized equations M x'' + C x' + K x = F(t).",
            ),
            (
                "linear_damping",
                lin.damping(),
                "C of the linearized equations.",
            ),
            (
                "linear_stiffness",
                lin.stiffness(),
                "K of the linearized equations.",
            ),
        ] {
            let flat: Vec<&Expr> = mat.iter().flatten().collect();
            let mut b = Body::new(&consts, &flat);
            let ty = matrix(&mut b, "k", mat).map_err(|e| in_linearization(name, e))?;
            b.line("k");
            let sig = signature(&b, false);
            function(out, doc, name, &sig, &ty, b, helpers);
        }
        let refs: Vec<&Expr> = lin.forcing().iter().collect();
        let mut b = Body::new(&consts, &refs);
        let ty = vector(&mut b, "f", lin.forcing())
            .map_err(|e| in_linearization("linear_forcing", e))?;
        b.line("f");
        let sig = signature(&b, true);
        function(
            out,
            "F(t) of the linearized equations.",
            "linear_forcing",
            &sig,
            &ty,
            b,
            helpers,
        );
        Ok(())
    }
}

fn in_linearization(name: &str, error: Error) -> Error {
    Error::In {
        place: format!(
            "{name} (the linearization is emitted as a function of the constants and time only)"
        ),
        error: Box::new(error),
    }
}

/// Which helpers the functions call.
#[derive(Default)]
struct Helpers {
    solve: bool,
    sign: bool,
}

/// Writes `let mut name = [[0.0; n]; n];` and its nonzero entries; returns the type.
fn matrix(b: &mut Body, name: &str, mat: &[Vec<Expr>]) -> Result<String, Error> {
    let (rows, cols) = (mat.len(), mat.first().map_or(0, Vec::len));
    let mut any = false;
    for (i, row) in mat.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            any |= b.assign(&format!("{name}[{i}][{j}]"), e)?;
        }
    }
    let m = if any { "mut " } else { "" };
    b.prepend(&format!("let {m}{name} = [[0.0; {cols}]; {rows}];"));
    Ok(format!("[[f64; {cols}]; {rows}]"))
}

/// Writes `let mut name = [0.0; n];` and its nonzero entries; returns the type.
fn vector(b: &mut Body, name: &str, v: &[Expr]) -> Result<String, Error> {
    let mut any = false;
    for (i, e) in v.iter().enumerate() {
        any |= b.assign(&format!("{name}[{i}]"), e)?;
    }
    let m = if any { "mut " } else { "" };
    b.prepend(&format!("let {m}{name} = [0.0; {}];", v.len()));
    Ok(format!("[f64; {}]", v.len()))
}

fn function(
    out: &mut String,
    doc: &str,
    name: &str,
    signature: &str,
    ty: &str,
    body: Body,
    helpers: &mut Helpers,
) {
    helpers.sign |= body.sign;
    out.push_str(&format!("\n/// {doc}\n"));
    out.push_str("#[allow(clippy::all)]\n");
    out.push_str(&format!("pub fn {name}({signature}) -> {ty} {{\n"));
    for line in body.finish() {
        out.push_str(&line);
        out.push('\n');
    }
    out.push_str("}\n");
}

fn names_table(out: &mut String, name: &str, doc: &str, vars: &[Expr]) {
    let names: Vec<String> = vars.iter().map(Expr::to_string).collect();
    string_table(out, name, doc, &names);
}

fn string_table(out: &mut String, name: &str, doc: &str, names: &[String]) {
    let quoted: Vec<String> = names.iter().map(|n| format!("{n:?}")).collect();
    out.push_str(&format!("\n/// {doc}\n"));
    let head = format!("pub const {name}: [&str; {}] = [", names.len());
    let one_line = format!("{head}{}];", quoted.join(", "));
    if one_line.len() <= WIDTH {
        out.push_str(&one_line);
        out.push('\n');
        return;
    }
    // rustfmt's layouts of a long array: short items packed, longer ones one per line.
    out.push_str(&head);
    out.push('\n');
    if quoted.iter().all(|q| q.len() <= 10) {
        let mut line = String::new();
        for q in &quoted {
            if !line.is_empty() && 4 + line.len() + 1 + q.len() + 1 > WIDTH {
                out.push_str(&format!("    {line}\n"));
                line.clear();
            }
            if !line.is_empty() {
                line.push(' ');
            }
            line.push_str(q);
            line.push(',');
        }
        out.push_str(&format!("    {line}\n"));
    } else {
        for q in &quoted {
            out.push_str(&format!("    {q},\n"));
        }
    }
    out.push_str("];\n");
}

/// rustfmt's default line width.
const WIDTH: usize = 100;
