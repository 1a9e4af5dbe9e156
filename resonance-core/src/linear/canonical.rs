//! `CanonicalMatrices`: the checked M, C and K every linear response starts from.
//!
//! The checks (shape, finite entries, positive mass diagonal, a well-conditioned M) run
//! once here, so the responses can solve with M without checking again.

use nalgebra::DMatrix;

use super::exact;
use crate::error::{finite, Error, Result};

/// Mass, damping and stiffness matrices of `M v' + C v + K x = F(t)`, checked: square,
/// one row per coordinate, finite, positive mass diagonal, M well conditioned.
#[derive(Clone, Debug, PartialEq)]
pub struct CanonicalMatrices {
    /// The mass matrix M.
    pub mass: DMatrix<f64>,
    /// The damping matrix C.
    pub damping: DMatrix<f64>,
    /// The stiffness matrix K.
    pub stiffness: DMatrix<f64>,
}

/// Smallest accepted reciprocal condition number of the mass matrix.
pub const MIN_MASS_RCOND: f64 = 1e-12;

impl CanonicalMatrices {
    /// Checks the matrices for a system of `n` coordinates.
    pub fn new(
        mass: DMatrix<f64>,
        damping: DMatrix<f64>,
        stiffness: DMatrix<f64>,
        n: usize,
    ) -> Result<Self> {
        for (matrix, m) in [
            ("mass", &mass),
            ("damping", &damping),
            ("stiffness", &stiffness),
        ] {
            if m.shape() != (n, n) {
                return Err(Error::Shape {
                    matrix,
                    rows: m.nrows(),
                    cols: m.ncols(),
                    n,
                });
            }
            for ((i, j), &v) in m.iter().enumerate().map(|(idx, v)| ((idx % n, idx / n), v)) {
                finite(|| format!("entry ({i}, {j}) of the {matrix} matrix"), v)?;
            }
        }
        for i in 0..n {
            if mass[(i, i)] <= 0.0 {
                return Err(Error::NonPositiveMass {
                    value: mass[(i, i)],
                    row: (n > 1).then_some(i),
                });
            }
        }
        if n > 1 {
            // A diagonal M (lumped masses, the usual many-DoF model) has its diagonal as
            // singular values: no O(n³) decomposition for a chain of a thousand masses.
            let rcond = match diagonal(&mass) {
                Some(d) => d.min() / d.max(),
                None => {
                    let sv = mass.singular_values();
                    sv.min() / sv.max()
                }
            };
            if rcond.is_nan() || rcond < MIN_MASS_RCOND {
                return Err(Error::SingularMass { rcond });
            }
        }
        Ok(Self {
            mass,
            damping,
            stiffness,
        })
    }

    /// The number of coordinates.
    pub fn dof(&self) -> usize {
        self.mass.nrows()
    }

    /// The state matrix A of x' = A x for the state (coordinates, speeds).
    pub fn state_matrix(&self) -> DMatrix<f64> {
        if let Some(d) = diagonal(&self.mass) {
            // M⁻¹ scales rows: exact, and O(n²) instead of two O(n³) solves.
            let scaled =
                |m: &DMatrix<f64>| DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)] / d[i]);
            return exact::state_matrix(&scaled(&self.stiffness), &scaled(&self.damping));
        }
        let lu = self.mass.clone().lu();
        // M was checked to be well conditioned, so the solves succeed.
        let minv_k = lu
            .solve(&self.stiffness)
            .unwrap_or_else(|| DMatrix::zeros(self.dof(), self.dof()));
        let minv_c = lu
            .solve(&self.damping)
            .unwrap_or_else(|| DMatrix::zeros(self.dof(), self.dof()));
        exact::state_matrix(&minv_k, &minv_c)
    }
}

impl CanonicalMatrices {
    /// M⁻¹ (M was checked to be well conditioned, so the inverse exists).
    pub(crate) fn mass_inverse(&self) -> DMatrix<f64> {
        let n = self.dof();
        if let Some(d) = diagonal(&self.mass) {
            return DMatrix::from_diagonal(&d.map(|m| 1.0 / m));
        }
        self.mass
            .clone()
            .lu()
            .try_inverse()
            .unwrap_or_else(|| DMatrix::zeros(n, n))
    }
}

/// The diagonal of `m` if every entry off it is zero (the entries' magnitudes, which for
/// a checked mass matrix are the positive masses).
fn diagonal(m: &DMatrix<f64>) -> Option<nalgebra::DVector<f64>> {
    let n = m.nrows();
    let off_diagonal_zero = m
        .column_iter()
        .enumerate()
        .all(|(j, column)| column.iter().enumerate().all(|(i, &v)| i == j || v == 0.0));
    (off_diagonal_zero && m.ncols() == n).then(|| m.diagonal().abs())
}
