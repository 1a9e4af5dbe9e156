//! What `derive` gives for a model file: the equations of motion (symbolic mass matrix
//! and forcing) and the linearization about an operating point (M, C, K at the constants'
//! values, F(t) as expressions in `time`), as JSON, aligned text and textbook LaTeX.

use std::fmt::Write as _;

use nalgebra::DMatrix;
use resonance_sym::{EquationsOfMotion, Expr, Linearization, Textbook};
use serde::ser::{Serialize, SerializeMap, Serializer};

use super::ModelFile;
use crate::error::{num, Error, Result};
use crate::linear::{LinearSystem, MultiDoFLinearSystem};

/// How to derive: the operating point (coordinates' values with every speed 0, changed
/// by `about`), and whether a point that is not an equilibrium is linearized anyway.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DeriveOptions {
    /// Coordinates or speeds of the operating point other than the file's values.
    pub about: Vec<(String, f64)>,
    /// Linearize about a point that is not an equilibrium (the constant forces that
    /// remain there are left out of the linear system).
    pub allow_non_equilibrium: bool,
}

/// The operating point, each coordinate and speed with its value, in state order; written
/// as a JSON object in that order.
#[derive(Clone, Debug, PartialEq)]
pub struct About(pub Vec<(String, f64)>);

impl Serialize for About {
    fn serialize<S: Serializer>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (name, value) in &self.0 {
            map.serialize_entry(name, value)?;
        }
        map.end()
    }
}

/// The linearization `M δq̈ + C δq̇ + K δq = F(t)` about [`about`](Self::about), the
/// matrices at the constants' values.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LinearPart {
    /// The operating point.
    pub about: About,
    /// The mass matrix.
    #[serde(rename = "M")]
    pub mass: Vec<Vec<f64>>,
    /// The damping matrix.
    #[serde(rename = "C")]
    pub damping: Vec<Vec<f64>>,
    /// The stiffness matrix.
    #[serde(rename = "K")]
    pub stiffness: Vec<Vec<f64>>,
    /// The forcing F(t), one expression in `time` per coordinate, with the constants'
    /// values put in.
    #[serde(rename = "F")]
    pub forcing: Vec<String>,
}

/// The derivation of a model file: the JSON of `resonance derive --json` is exactly its
/// serialized fields ([`to_json`](Self::to_json)).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Derivation {
    /// The coordinates, in state order.
    pub coordinates: Vec<String>,
    /// Their speeds.
    pub speeds: Vec<String>,
    /// The mass matrix M(q, t) of `M q̈ = f`, as expressions of the constants and state.
    pub mass_matrix: Vec<Vec<String>>,
    /// The right-hand side f(q, q̇, t).
    pub forcing: Vec<String>,
    /// Whether the operating point is an equilibrium at the constants' values.
    pub equilibrium: bool,
    /// The linearization.
    pub linear: LinearPart,
    #[serde(skip)]
    title: String,
    #[serde(skip)]
    equations: EquationsOfMotion,
    #[serde(skip)]
    linearization: Linearization,
}

impl ModelFile {
    /// The equations of motion and their linearization about the coordinates' values
    /// with every speed 0 (or `options.about`). The point is checked to be an
    /// equilibrium at the constants' values (relative residual below 1e-12, as
    /// [`LagrangianSystem::linear_system`](crate::derived::LagrangianSystem::linear_system)
    /// does), unless `options.allow_non_equilibrium`. Generalized forces that depend only
    /// on time are the input F(t), not part of the equilibrium.
    pub fn derive(&self, options: &DeriveOptions) -> Result<Derivation> {
        self.derive_inner(options).map_err(|e| self.located(e))
    }

    /// The linear system `M δq̈ + C δq̇ + K δq = F(t)` about the operating point of
    /// [`derive`](Self::derive) (the coordinates' values with every speed 0, changed by
    /// `options.about`), checked to be an equilibrium in the same way; its coordinates are
    /// the deviations from that point, starting at the file's values minus the point's
    /// (so the speeds start at their `speed_value`), and its forcing is F(t). This is the
    /// system `resonance simulate MODEL.toml --linear` runs.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::linear::LinearSystem;
    /// use resonance::model_file::{DeriveOptions, ModelFile};
    /// # let text = "name = \"x\"\nconstants = [{ name = \"m\", value = 2.0 }, { name = \"k\", value = 8.0 }]\n\
    /// #     coordinates = [{ name = \"x\", value = 0.0, speed = \"v\", speed_value = 1.0 }]\n\
    /// #     kinetic = \"m*v^2/2\"\npotential = \"k*x^2/2\"\n";
    /// let model = ModelFile::parse(text, "x.toml")?;
    /// let mut linear = model.linear_system(&DeriveOptions::default())?;
    /// let k = linear.canonical_matrices()?.stiffness[(0, 0)];
    /// assert_eq!(k, 8.0);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn linear_system(&self, options: &DeriveOptions) -> Result<MultiDoFLinearSystem> {
        self.linearized(options)
            .map(|(linear, ..)| linear)
            .map_err(|e| self.located(e))
    }

    /// The linear system about the operating point, whether that point is an equilibrium,
    /// the point by name, and the same as symbolic numbers.
    #[allow(clippy::type_complexity)]
    fn linearized(
        &self,
        options: &DeriveOptions,
    ) -> Result<(
        MultiDoFLinearSystem,
        bool,
        Vec<(String, f64)>,
        Vec<(String, Expr)>,
    )> {
        let point = self.operating_point(&options.about)?;
        let exprs: Vec<(String, Expr)> = point
            .iter()
            .map(|(n, v)| Ok((n.clone(), number(*v)?)))
            .collect::<Result<_>>()?;
        let named: Vec<(&str, Expr)> = exprs.iter().map(|(n, v)| (n.as_str(), v.clone())).collect();
        let sys = self.system_inner()?;
        let (linear, equilibrium) = match sys.linear_system(&named) {
            Ok(linear) => (linear, true),
            Err(Error::NotAnEquilibrium { .. }) if options.allow_non_equilibrium => {
                (sys.linear_system_anyway(&named)?, false)
            }
            Err(Error::NotAnEquilibrium { point, residual, .. }) => {
                return Err(Error::NotAnEquilibrium {
                    point,
                    residual,
                    hint: "choose an equilibrium (--about NAME=VALUE, or the coordinates' values in the file), or pass --allow-non-equilibrium to linearize about it all the same",
                })
            }
            Err(e) => return Err(e),
        };
        Ok((linear, equilibrium, point, exprs))
    }

    fn derive_inner(&self, options: &DeriveOptions) -> Result<Derivation> {
        let (linear, equilibrium, point, exprs) = self.linearized(options)?;
        let named: Vec<(&str, Expr)> = exprs.iter().map(|(n, v)| (n.as_str(), v.clone())).collect();
        let matrices = linear.canonical_matrices()?;
        let linearization = self.equations.linearize_anyway(&named)?;
        let constants: Vec<(Expr, Expr)> = self
            .equations
            .constants()
            .iter()
            .zip(&self.constants)
            .map(|(c, k)| Ok((c.clone(), number(k.value)?)))
            .collect::<Result<_>>()?;
        let title = match &self.description {
            Some(d) => format!("{}: {d}", self.name),
            None => self.name.clone(),
        };
        Ok(Derivation {
            coordinates: self.coordinates.iter().map(|q| q.name.clone()).collect(),
            speeds: self.coordinates.iter().map(|q| q.speed.clone()).collect(),
            mass_matrix: self
                .equations
                .mass_matrix()
                .iter()
                .map(|row| row.iter().map(Expr::to_string).collect())
                .collect(),
            forcing: self
                .equations
                .forcing()
                .iter()
                .map(Expr::to_string)
                .collect(),
            equilibrium,
            linear: LinearPart {
                about: About(point),
                mass: rows(&matrices.mass),
                damping: rows(&matrices.damping),
                stiffness: rows(&matrices.stiffness),
                forcing: linearization
                    .time_forcing()
                    .iter()
                    .map(|f| f.subs(&constants).to_string())
                    .collect(),
            },
            title,
            equations: self.equations.clone(),
            linearization,
        })
    }

    /// Each coordinate at its value and each speed at 0, then `about` (names checked).
    fn operating_point(&self, about: &[(String, f64)]) -> Result<Vec<(String, f64)>> {
        let mut point: Vec<(String, f64)> = self
            .coordinates
            .iter()
            .map(|q| (q.name.clone(), q.value))
            .collect();
        point.extend(self.coordinates.iter().map(|q| (q.speed.clone(), 0.0)));
        for (name, value) in about {
            if !value.is_finite() {
                return Err(Error::NonFinite {
                    what: format!("the operating value of '{name}'"),
                    value: *value,
                });
            }
            match point.iter_mut().find(|(n, _)| n == name) {
                Some(entry) => entry.1 = *value,
                None => {
                    let names: Vec<String> = point.iter().map(|(n, _)| n.clone()).collect();
                    return Err(Error::unknown_name(
                        name,
                        "the operating point (coordinates and speeds only)",
                        names,
                    ));
                }
            }
        }
        Ok(point)
    }
}

/// An integer as an exact number (so `cos(0)` is 1 in the symbolic linearization), any
/// other value as a float.
fn number(x: f64) -> Result<Expr> {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        Ok(Expr::int(x as i64))
    } else {
        Ok(Expr::float(x)?)
    }
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

impl Derivation {
    /// The JSON of `resonance derive --json`: `{"coordinates", "speeds", "mass_matrix",
    /// "forcing", "equilibrium", "linear": {"about", "M", "C", "K", "F"}}`, numbers
    /// written so that they read back to the same floats.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// The symbolic equations of motion.
    pub fn equations(&self) -> &EquationsOfMotion {
        &self.equations
    }

    /// The symbolic linearization (the matrices as expressions of the constants).
    pub fn linearization(&self) -> &Linearization {
        &self.linearization
    }

    fn point_text(&self) -> String {
        let about: Vec<String> = self
            .linear
            .about
            .0
            .iter()
            .map(|(n, v)| format!("{n} = {}", num(*v)))
            .collect();
        about.join(", ")
    }

    /// The equations of motion and the linearization as aligned text (what `resonance
    /// derive` prints).
    pub fn to_text(&self) -> String {
        let mut out = format!("{}\n\n", self.title);
        out.push_str("Equations of motion, M(q) q'' = f(q, q', t):\n");
        out.push_str(&self.equations.to_unicode());
        let kind = if self.equilibrium {
            "an equilibrium"
        } else {
            "not an equilibrium"
        };
        let _ = writeln!(
            out,
            "\nLinearized about {} ({kind}), M q'' + C q' + K q = F(t):",
            self.point_text()
        );
        for (name, m) in [
            ("M", &self.linear.mass),
            ("C", &self.linear.damping),
            ("K", &self.linear.stiffness),
        ] {
            let cells: Vec<Vec<String>> = m
                .iter()
                .map(|row| row.iter().map(|x| x.to_string()).collect())
                .collect();
            write_rows(&mut out, name, &cells);
        }
        let f: Vec<Vec<String>> = self
            .linear
            .forcing
            .iter()
            .map(|f| vec![f.clone()])
            .collect();
        write_rows(&mut out, "F", &f);
        out
    }

    /// The equations of motion and the linearization (symbolic, about the operating
    /// point) in textbook LaTeX, one display equation per line after a `%` comment.
    pub fn to_latex(&self, options: Textbook) -> String {
        format!(
            "% {}\n% Equations of motion\n{}\n% Linearized about {}\n{}\n",
            self.title,
            self.equations.to_textbook_latex(options),
            self.point_text(),
            self.linearization.to_textbook_latex(options)
        )
    }
}

/// `name = [ a  b ]` rows, the columns right-aligned.
fn write_rows(out: &mut String, name: &str, cells: &[Vec<String>]) {
    let width = cells
        .iter()
        .flatten()
        .map(|c| c.chars().count())
        .max()
        .unwrap_or(0);
    for (i, row) in cells.iter().enumerate() {
        let label = if i == 0 {
            format!("{name} = ")
        } else {
            " ".repeat(name.len() + 3)
        };
        let body: Vec<String> = row.iter().map(|c| format!("{c:>width$}")).collect();
        let _ = writeln!(out, "{label}[ {} ]", body.join("  "));
    }
}
