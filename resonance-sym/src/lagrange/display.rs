//! Printing the equations of motion and their linearization: aligned Unicode rows for
//! `Display` and `to_unicode`, LaTeX matrices for `to_latex`.

use std::fmt;

use super::equations::EquationsOfMotion;
use super::linearization::Linearization;
use crate::expr::Expr;
use crate::print::{textbook_matrix, Textbook};

impl EquationsOfMotion {
    /// M and f in Unicode, as aligned rows (`M = [ … ]`, then `f = [ … ]`).
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Lagrange, Scope};
    /// let mut s = Scope::new();
    /// s.constants(["m", "k"])?;
    /// s.coordinate_with_speed("x", "v")?;
    /// let mut lm = Lagrange::new(&s)?;
    /// lm.kinetic_energy("m*v^2/2")?.potential_energy("k*x^2/2")?;
    /// assert_eq!(lm.equations_of_motion()?.to_unicode(), "M = [ m ]\nf = [ −k·x ]\n");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn to_unicode(&self) -> String {
        struct Text<'a>(&'a EquationsOfMotion);
        impl fmt::Display for Text<'_> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write_matrix(f, "M", &self.0.mass)?;
                let forcing: Vec<Vec<Expr>> =
                    self.0.forcing.iter().map(|e| vec![e.clone()]).collect();
                write_matrix(f, "f", &forcing)
            }
        }
        Text(self).to_string()
    }

    /// M and f as LaTeX, `M q̈ = f`.
    pub fn to_latex(&self) -> String {
        let accelerations: Vec<Vec<Expr>> = self
            .speeds
            .iter()
            .filter_map(|u| u.dt().ok())
            .map(|a| vec![a])
            .collect();
        let f: Vec<Vec<Expr>> = self.forcing.iter().map(|e| vec![e.clone()]).collect();
        format!(
            "{} {} = {}",
            crate::latex_matrix(&self.mass),
            crate::latex_matrix(&accelerations),
            crate::latex_matrix(&f)
        )
    }
}

impl EquationsOfMotion {
    /// `M(q) q̈ = f(q, q̇, t)` as a textbook writes it ([`Textbook`]): bracketed M, the
    /// dotted accelerations, and the forcing collected in a column like M.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Lagrange, Scope, Textbook};
    /// let mut s = Scope::new();
    /// s.constants(["m", "k"])?;
    /// s.coordinate_with_speed("x1", "v1")?;
    /// let mut lm = Lagrange::new(&s)?;
    /// lm.kinetic_energy("m*v1^2/2")?.potential_energy("k*x1^2/2")?;
    /// assert_eq!(lm.equations_of_motion()?.to_textbook_latex(Textbook::default()),
    ///     concat!(r"\begin{bmatrix} m \end{bmatrix} \begin{bmatrix} \ddot{x}_{1} \end{bmatrix}",
    ///         r" = \begin{bmatrix} -k x_{1} \end{bmatrix}"));
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn to_textbook_latex(&self, options: Textbook) -> String {
        let accelerations: Vec<Vec<Expr>> = self
            .speeds
            .iter()
            .filter_map(|u| u.dt().ok())
            .map(|a| vec![a])
            .collect();
        format!(
            "{} {} = {}",
            textbook_matrix(&self.mass, options),
            textbook_matrix(&accelerations, options),
            textbook_matrix(&column(&self.forcing), options)
        )
    }
}

/// A vector as a one-column matrix.
fn column(entries: &[Expr]) -> Vec<Vec<Expr>> {
    entries.iter().map(|e| vec![e.clone()]).collect()
}

impl fmt::Display for EquationsOfMotion {
    /// One line per equation: `row of M · q̈ = f`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, e) in self.equations().iter().enumerate() {
            if k > 0 {
                writeln!(f)?;
            }
            write!(f, "{e} = 0")?;
        }
        Ok(())
    }
}

impl Linearization {
    /// `M`, `C`, `K` and `F` as LaTeX, one `name = matrix` per line.
    pub fn to_latex(&self) -> String {
        let f: Vec<Vec<Expr>> = self.forcing.iter().map(|e| vec![e.clone()]).collect();
        format!(
            "M = {}\nC = {}\nK = {}\nF = {}",
            crate::latex_matrix(&self.mass),
            crate::latex_matrix(&self.damping),
            crate::latex_matrix(&self.stiffness),
            crate::latex_matrix(&f)
        )
    }
}

impl Linearization {
    /// `M q̈ + C q̇ + K q = F(t)` as a textbook writes it ([`Textbook`]): each matrix
    /// bracketed, times the (dotted) coordinates, the forcing collected in a column like M
    /// and K; a zero damping matrix is left out, and a coordinate whose operating value
    /// is not zero is written as its deviation (`\delta\theta`).
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Lagrange, Scope, Textbook};
    /// let mut s = Scope::new();
    /// s.constants(["m", "g", "l", "T0", "w"])?;
    /// s.coordinate_with_speed("theta", "omega")?;
    /// let mut lm = Lagrange::new(&s)?;
    /// lm.kinetic_energy("m*l^2*omega^2/2")?.potential_energy("-m*g*l*cos(theta)")?;
    /// lm.generalized_force("theta", "T0*cos(w*time)")?;
    /// let lin = lm.equations_of_motion()?.linearize(&[])?;
    /// assert_eq!(lin.to_textbook_latex(Textbook::default()),
    ///     concat!(r"\begin{bmatrix} l^{2} m \end{bmatrix} \begin{bmatrix} \ddot{\theta} \end{bmatrix}",
    ///         r" + \begin{bmatrix} g l m \end{bmatrix} \begin{bmatrix} \theta \end{bmatrix}",
    ///         r" = \begin{bmatrix} T_{0} \cos\left(w t\right) \end{bmatrix}"));
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn to_textbook_latex(&self, options: Textbook) -> String {
        let deviation = |k: usize, v: &Expr| {
            let moved = self
                .operating_point()
                .get(k)
                .is_some_and(|(_, x)| !x.is_zero());
            let v = v.to_textbook_latex(options);
            if moved {
                format!("\\delta {v}")
            } else {
                v
            }
        };
        let vector = |order: usize| -> String {
            let rows: Vec<String> = self
                .coordinates()
                .iter()
                .enumerate()
                .map(|(k, q)| {
                    let mut v = q.clone();
                    for _ in 0..order {
                        v = v.dt().unwrap_or(v);
                    }
                    deviation(k, &v)
                })
                .collect();
            format!(
                "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
                rows.join(" \\\\ ")
            )
        };
        let mut left = format!("{} {}", textbook_matrix(&self.mass, options), vector(2));
        if self.damping.iter().flatten().any(|e| !e.is_zero()) {
            left.push_str(&format!(
                " + {} {}",
                textbook_matrix(&self.damping, options),
                vector(1)
            ));
        }
        if self.stiffness.iter().flatten().any(|e| !e.is_zero()) {
            left.push_str(&format!(
                " + {} {}",
                textbook_matrix(&self.stiffness, options),
                vector(0)
            ));
        }
        format!(
            "{left} = {}",
            textbook_matrix(&column(&self.forcing), options)
        )
    }
}

fn write_matrix(f: &mut fmt::Formatter<'_>, name: &str, m: &[Vec<Expr>]) -> fmt::Result {
    let cells: Vec<Vec<String>> = m
        .iter()
        .map(|row| row.iter().map(Expr::to_unicode).collect())
        .collect();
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
            " ".repeat(name.chars().count() + 3)
        };
        let body: Vec<String> = row.iter().map(|c| format!("{c:>width$}")).collect();
        writeln!(f, "{label}[ {} ]", body.join("  "))?;
    }
    Ok(())
}

impl fmt::Display for Linearization {
    /// M, C, K and F in Unicode, as aligned rows.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_matrix(f, "M", &self.mass)?;
        write_matrix(f, "C", &self.damping)?;
        write_matrix(f, "K", &self.stiffness)?;
        let forcing: Vec<Vec<Expr>> = self.forcing.iter().map(|e| vec![e.clone()]).collect();
        write_matrix(f, "F", &forcing)
    }
}
