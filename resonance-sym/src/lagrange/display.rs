//! Printing the equations of motion and their linearization: aligned Unicode rows for
//! `Display` and `to_unicode`, LaTeX matrices for `to_latex`.

use std::fmt;

use super::equations::EquationsOfMotion;
use super::linearization::Linearization;
use crate::expr::Expr;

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
