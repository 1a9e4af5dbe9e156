//! The exact free response of any linear system, and the constants-only argument
//! gathering the coefficient functions share.
//!
//! One degree of freedom takes the closed forms of `exact::sdof_free`; more take the
//! matrix exponential (`exact::transition_readout`), which reads out the accelerations
//! with the states in one pass; large symmetric systems with proportional damping (or
//! none) superpose their closed-form modes (`modal::proportional_free`), one symmetric
//! eigenproblem of size n instead of the exponential of size 2n.

use nalgebra::{DMatrix, DVector};

use super::exact::{self, Strategy};
use super::modal;
use super::stepped::blocked_fits;
use super::system::LinearSystem;
use crate::error::{Error, Result};
use crate::model::Model;
use crate::parameters::Group;
use crate::response::{assemble, column_count, StateHistory};
use crate::sampling::Sampling;
use crate::trajectory::Trajectory;

/// The exact free response of any linear system: closed forms for one degree of freedom,
/// the matrix exponential for more. The initial conditions hold at the initial time.
///
/// Memory stays a few state-size matrices plus the output whatever the number of
/// degrees of freedom and the duration: large systems step one transition per sample,
/// or superpose closed-form modes when M, K and C are symmetric and the undamped modes
/// decouple C (no damping, Rayleigh damping).
pub fn free_response<S: LinearSystem + ?Sized>(sys: &S, sampling: Sampling) -> Result<Trajectory> {
    free_response_of(sys.model(), sampling)
}

/// [`free_response`] by the propagation `strategy` (for comparing the routes); `Modal`
/// refuses systems whose undamped modes do not decouple the damping.
#[doc(hidden)]
pub fn free_response_with<S: LinearSystem + ?Sized>(
    sys: &S,
    sampling: Sampling,
    strategy: Strategy,
) -> Result<Trajectory> {
    free_response_by(sys.model(), sampling, strategy)
}

/// [`free_response`] of a linear model.
pub(crate) fn free_response_of(model: &Model, sampling: Sampling) -> Result<Trajectory> {
    free_response_by(model, sampling, Strategy::Automatic)
}

fn free_response_by(model: &Model, sampling: Sampling, strategy: Strategy) -> Result<Trajectory> {
    let p = model.parameters();
    if p.count(Group::Coordinate) == 0 {
        return Err(Error::NoCoordinates);
    }
    let matrices = model.canonical_matrices()?;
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
        let modal = match strategy {
            Strategy::Modal => Some(
                modal::proportional_free(&matrices, &x0, &v0, &times).ok_or_else(|| {
                    Error::Undefined {
                        what: "the modal free response",
                        why: "the undamped modes do not decouple this system (M, K or C not symmetric, or C not proportional); free_response steps the matrix exponential instead".to_string(),
                    }
                })?,
            ),
            Strategy::Automatic if !blocked_fits(2 * n, 3 * n, times.len()) => {
                modal::proportional_free(&matrices, &x0, &v0, &times)
            }
            _ => None,
        };
        if let Some([coordinates, speeds, accelerations]) = modal {
            StateHistory {
                times,
                coordinates,
                speeds,
                accelerations,
            }
        } else {
            let a = matrices.state_matrix();
            let start = DVector::from_iterator(2 * n, x0.iter().chain(&v0).copied());
            // States and accelerations (the lower rows of A) in one pass over the samples.
            let mut readout = DMatrix::identity(3 * n, 2 * n);
            readout
                .view_mut((2 * n, 0), (n, 2 * n))
                .copy_from(&a.rows(n, n));
            drop(matrices);
            let mut states = exact::transition_readout_with(a, readout, &start, &times, strategy);
            let accelerations = states.split_off(2 * n);
            let speeds = states.split_off(n);
            StateHistory {
                times,
                coordinates: states,
                speeds,
                accelerations,
            }
        }
    };
    assemble(p, history)
}
