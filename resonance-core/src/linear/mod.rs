//! Linear systems in canonical form `M v' + C v + K x = F(t)`.

mod divided;
pub mod exact;
pub mod forced;
mod forced_response;
mod forcing;
pub mod frequency;
mod modal;
mod multi;
mod receptance;
mod regime;
mod single;

pub use forced::{
    base_forcing, fourier_harmonics, sdof_forced, ForcedMotion, ForcingOptions,
    FourierCoefficients, Harmonic,
};
pub use forced_response::{
    forced_response, ground_excitation_response, GroundMotion, HOLD_POINTS_PER_PERIOD,
};
pub use forcing::Forcing;
pub use frequency::{AmplitudePhase, FrequencyPoint, FrequencyResponse};
pub use modal::{DampedMode, DampedModes, Stability, UndampedModes};
pub use multi::MultiDoFLinearSystem;
pub use receptance::Receptance;
pub use regime::{DampingRegime, CRITICAL_TOLERANCE};
pub use single::SingleDoFLinearSystem;

use nalgebra::{DMatrix, DVector};

use crate::error::{finite, Error, Result};
use crate::parameters::{Frame, Group, Parameters};
use crate::response::{assemble, column_count, StateHistory};
use crate::sampling::Sampling;
use crate::system::System;
use crate::trajectory::Trajectory;

/// The label under which a linear system's coefficient function registers its arguments.
pub(crate) const COEFFICIENTS: &str = "canonical coefficients function";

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
            let sv = mass.singular_values();
            let rcond = sv.min() / sv.max();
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

/// A system whose equations are linear with constant coefficients.
pub trait LinearSystem: System {
    /// The checked canonical matrices at the current constants.
    fn canonical_matrices(&self) -> Result<CanonicalMatrices>;
}

/// The exact free response of any linear system: closed forms for one degree of freedom,
/// the matrix exponential for more. The initial conditions hold at the initial time.
pub fn free_response<S: LinearSystem + ?Sized>(sys: &S, sampling: Sampling) -> Result<Trajectory> {
    sys.check_speeds()?;
    let p = sys.parameters();
    if p.count(Group::Coordinate) == 0 {
        return Err(Error::NoCoordinates);
    }
    let matrices = sys.canonical_matrices()?;
    sampling.check_size(column_count(p))?;
    let times = sampling.times()?;
    let (x0, v0) = p.state_values();
    let n = matrices.dof();
    let history = if n == 1 {
        let (m, c, k) = (
            matrices.mass[(0, 0)],
            matrices.damping[(0, 0)],
            matrices.stiffness[(0, 0)],
        );
        let [x, v, a] = exact::sdof_free(m, c, k, x0[0], v0[0], &times);
        StateHistory {
            times,
            coordinates: vec![x],
            speeds: vec![v],
            accelerations: vec![a],
        }
    } else {
        let a = matrices.state_matrix();
        let start = DVector::from_iterator(2 * n, x0.iter().chain(&v0).copied());
        // States and accelerations (the lower rows of A) in one pass over the samples.
        let mut readout = DMatrix::identity(3 * n, 2 * n);
        readout
            .view_mut((2 * n, 0), (n, 2 * n))
            .copy_from(&a.rows(n, n));
        let mut states = exact::transition_readout(&a, &readout, &start, &times);
        let accelerations = states.split_off(2 * n);
        let speeds = states.split_off(n);
        StateHistory {
            times,
            coordinates: states,
            speeds,
            accelerations,
        }
    };
    assemble(p, history)
}

/// Gathers the values of a constants-only binding (coefficient functions).
pub(crate) fn constant_arguments(p: &Parameters, label: &str) -> Vec<f64> {
    let measurements = p.values(Group::Measurement);
    let (q, u) = p.state_values();
    let frame = Frame {
        time: 0.0,
        coordinates: &q,
        speeds: &u,
        measurements: &measurements,
    };
    let mut out = Vec::new();
    if let Some(slots) = p.binding(label) {
        p.gather(slots, &frame, &mut out);
    }
    out
}
