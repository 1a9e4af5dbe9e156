//! Modal analysis: undamped modes of symmetric systems and damped modes of any linear
//! system, with modal superposition.
//!
//! **Undamped modes** solve `K u = w² M u` for symmetric M (positive definite) and K:
//! with the Cholesky factor `M = L Lᵀ` the problem becomes the symmetric eigenproblem of
//! `L⁻¹ K L⁻ᵀ`, whose orthonormal eigenvectors give mass-normalized shapes
//! `U = L⁻ᵀ V` (`Uᵀ M U = I`, `Uᵀ K U = diag(w²)`).
//!
//! **Damped modes** are the eigenpairs of the 2n x 2n state matrix
//! `A = [[0, I], [-M⁻¹K, -M⁻¹C]]`, for any M, C, K, symmetric or not (the bicycle).
//! nalgebra computes the real Schur form `A = Q T Qᵀ` but no general eigenvectors, so
//! they are computed the way LAPACK's `trevc` does: the 2x2 blocks of T are split by
//! complex Givens rotations into a complex upper-triangular Schur form `A = Z R Zᴴ`
//! (MATLAB's `rsf2csf`), each eigenvector of R follows by back-substitution and is
//! mapped back with Z. This costs one Schur decomposition plus O(n³) for all vectors,
//! uses only orthogonal/unitary transformations (so it is backward stable), and, unlike
//! inverse iteration started from the eigenvalues, gives distinct vectors for close or
//! repeated eigenvalues. A defective eigenvalue (e.g. exact critical damping) has too
//! few eigenvectors; modal superposition then refuses and points to `free_response`.

use nalgebra::{Complex, DMatrix, DVector, Schur};

use super::canonical::CanonicalMatrices;
use super::exact;
use crate::error::{Error, Result};
use crate::model::Model;
use crate::parameters::Group;
use crate::response::{assemble, column_count, StateHistory};
use crate::sampling::Sampling;
use crate::table::Table;
use crate::trajectory::Trajectory;

type C64 = Complex<f64>;

/// Relative asymmetry above which M or K counts as non-symmetric.
const SYMMETRY_TOLERANCE: f64 = 1e-10;

/// Undamped natural frequencies and mass-normalized mode shapes of `M x'' + K x = 0`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let building = resonance::systems::four_story_building();
/// let modes = building.undamped_modes()?;
/// assert!((modes.frequencies()[0] - 0.38828912943221683).abs() < 1e-12); // rad/s
/// // Mass-normalized: u_j' M u_j = 1 with M = 4000 kg I, so |u_j| = 1/sqrt(4000).
/// assert!((modes.shape(0).unwrap().norm() - 1.0 / 4000f64.sqrt()).abs() < 1e-15);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct UndampedModes {
    coordinates: Vec<String>,
    frequencies: Vec<f64>,
    shapes: DMatrix<f64>,
    mass: DMatrix<f64>,
}

impl UndampedModes {
    /// The modes of checked canonical matrices (C is ignored).
    pub fn of(m: &CanonicalMatrices, coordinates: Vec<String>) -> Result<Self> {
        check_symmetric("mass", &m.mass)?;
        check_symmetric("stiffness", &m.stiffness)?;
        let l = m
            .mass
            .clone()
            .cholesky()
            .ok_or(Error::MassNotPositiveDefinite)?
            .l();
        let kt = match lumped(&l) {
            // A diagonal L scales rows and columns: O(n²) instead of two O(n³) solves.
            Some(d) => {
                DMatrix::from_fn(m.dof(), m.dof(), |i, j| m.stiffness[(i, j)] / (d[i] * d[j]))
            }
            None => {
                let y = l
                    .solve_lower_triangular(&m.stiffness)
                    .ok_or(Error::MassNotPositiveDefinite)?;
                l.solve_lower_triangular(&y.transpose())
                    .ok_or(Error::MassNotPositiveDefinite)?
            }
        };
        let kt = (&kt + kt.transpose()) * 0.5;
        let eigen = nalgebra::SymmetricEigen::try_new(kt, f64::EPSILON, 10_000).ok_or(
            Error::NoConvergence {
                what: "mass-normalized stiffness matrix",
            },
        )?;
        let mut order: Vec<usize> = (0..m.dof()).collect();
        order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
        let largest = eigen.eigenvalues.amax().max(f64::MIN_POSITIVE);
        let mut frequencies = Vec::with_capacity(m.dof());
        for (j, &i) in order.iter().enumerate() {
            let w2 = eigen.eigenvalues[i];
            if w2 < -1e-12 * largest {
                return Err(Error::Undefined {
                    what: "the undamped natural frequencies",
                    why: format!("mode {} has w^2 = {w2} (rad/s)^2, which is negative, so the system diverges from this configuration instead of oscillating (an unstable equilibrium); damped_modes() gives its eigenvalues", j + 1),
                });
            }
            frequencies.push(w2.max(0.0).sqrt());
        }
        let v = DMatrix::from_fn(m.dof(), m.dof(), |r, c| eigen.eigenvectors[(r, order[c])]);
        let mut shapes = match lumped(&l) {
            Some(d) => DMatrix::from_fn(m.dof(), m.dof(), |r, c| v[(r, c)] / d[r]),
            None => l
                .transpose()
                .solve_upper_triangular(&v)
                .ok_or(Error::MassNotPositiveDefinite)?,
        };
        for mut column in shapes.column_iter_mut() {
            let big = column
                .iter()
                .copied()
                .fold(0.0, |a: f64, x| if x.abs() > a.abs() { x } else { a });
            if big < 0.0 {
                column.neg_mut();
            }
        }
        Ok(Self {
            coordinates,
            frequencies,
            shapes,
            mass: m.mass.clone(),
        })
    }

    /// The natural frequencies w_j in rad/s, ascending.
    pub fn frequencies(&self) -> &[f64] {
        &self.frequencies
    }

    /// The natural frequencies in Hz (`w_j / 2 pi`).
    pub fn frequencies_hz(&self) -> Vec<f64> {
        let tau = 2.0 * std::f64::consts::PI;
        self.frequencies.iter().map(|w| w / tau).collect()
    }

    /// The periods `2 pi / w_j` in seconds (infinite for a rigid-body mode).
    pub fn periods(&self) -> Vec<f64> {
        let tau = 2.0 * std::f64::consts::PI;
        self.frequencies.iter().map(|w| tau / w).collect()
    }

    /// The mode shapes as columns, mass-normalized (`Uᵀ M U = I`), each with its largest
    /// entry positive.
    pub fn shapes(&self) -> &DMatrix<f64> {
        &self.shapes
    }

    /// Mode shape j (0-based) with one entry per coordinate; `None` if there is no mode j.
    pub fn shape(&self, j: usize) -> Option<DVector<f64>> {
        (j < self.shapes.ncols()).then(|| self.shapes.column(j).into_owned())
    }

    /// The modes in order of frequency, as (natural frequency in rad/s, mass-normalized
    /// shape).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let modes = resonance::systems::four_story_building().undamped_modes()?;
    /// for (w, shape) in modes.iter() {
    ///     assert!(w > 0.0 && shape.len() == 4);
    /// }
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn iter(&self) -> impl Iterator<Item = (f64, DVector<f64>)> + '_ {
        self.frequencies
            .iter()
            .enumerate()
            .map(|(j, &w)| (w, self.shapes.column(j).into_owned()))
    }

    /// The modal damping ratios `zeta_j = u_jᵀ C u_j / (2 w_j)` for the damping matrix
    /// `damping`: exact when C is proportional (`Uᵀ C U` diagonal, e.g. Rayleigh damping
    /// `C = a M + b K`), otherwise the usual light-damping approximation that drops the
    /// off-diagonal coupling (`damped_modes()` is exact for any C). `None` for a
    /// rigid-body mode (w = 0).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let building = resonance::systems::four_story_building();
    /// let modes = building.undamped_modes()?;
    /// let m = building.canonical_matrices()?;
    /// let rayleigh = &m.mass * 0.01 + &m.stiffness * 0.02; // C = 0.01 M + 0.02 K
    /// let zeta = modes.modal_damping_ratios(&rayleigh);
    /// let w = modes.frequencies()[0];
    /// assert!((zeta[0].unwrap() - (0.01 / (2.0 * w) + 0.02 * w / 2.0)).abs() < 1e-12);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn modal_damping_ratios(&self, damping: &DMatrix<f64>) -> Vec<Option<f64>> {
        self.frequencies
            .iter()
            .enumerate()
            .map(|(j, &w)| {
                let u = self.shapes.column(j);
                (w > 0.0).then(|| u.dot(&(damping * u)) / (2.0 * w))
            })
            .collect()
    }

    /// The coordinate names that index the shapes' rows.
    pub fn coordinates(&self) -> &[String] {
        &self.coordinates
    }

    /// The undamped free motion by modal superposition: coordinates and speeds `tau`
    /// seconds after `(x0, v0)`, `x = sum u_j (u_jᵀ M x0 cos w_j tau + u_jᵀ M v0 sin w_j
    /// tau / w_j)`. Equals the free response when C = 0.
    pub fn superpose(&self, x0: &[f64], v0: &[f64], tau: f64) -> Result<(Vec<f64>, Vec<f64>)> {
        let n = self.frequencies.len();
        check_state(x0, v0, n)?;
        let (x0, v0) = (
            DVector::from_column_slice(x0),
            DVector::from_column_slice(v0),
        );
        let (mx, mv) = (&self.mass * x0, &self.mass * v0);
        let (mut q, mut u) = (vec![0.0; n], vec![0.0; n]);
        for (j, &w) in self.frequencies.iter().enumerate() {
            let shape = self.shapes.column(j);
            let (a, b) = (shape.dot(&mx), shape.dot(&mv));
            let (eta, deta) = if w > 0.0 {
                let (s, c) = (w * tau).sin_cos();
                (a * c + b * s / w, -a * w * s + b * c)
            } else {
                (a + b * tau, b)
            };
            for i in 0..n {
                q[i] += shape[i] * eta;
                u[i] += shape[i] * deta;
            }
        }
        Ok((q, u))
    }
}

/// The diagonal of a lower-triangular `l` with nothing below it (the Cholesky factor of
/// lumped masses).
fn lumped(l: &DMatrix<f64>) -> Option<Vec<f64>> {
    let n = l.nrows();
    let diagonal = (0..n).all(|j| ((j + 1)..n).all(|i| l[(i, j)] == 0.0));
    diagonal.then(|| (0..n).map(|i| l[(i, i)]).collect())
}

/// Off-diagonal entries of `Uᵀ C U` below this fraction of its largest entry count as
/// zero: the damping is proportional and the undamped modes decouple it.
const PROPORTIONAL_TOLERANCE: f64 = 1e-10;

/// The free response of a system with symmetric M (positive definite), K and C whose
/// damping the undamped modes decouple (`Uᵀ C U` diagonal: no damping, Rayleigh damping,
/// any C = M f(M⁻¹K)), by superposing each mode's closed form (every regime, exact) on
/// `times` from `(x0, v0)` at the first: coordinates, speeds and accelerations, one history
/// per coordinate. `None` when the modes do not decouple the system.
///
/// The cost is one symmetric eigenproblem of size n, then three products of the n x n
/// shapes with the n x samples modal histories.
pub(crate) fn proportional_free(
    m: &CanonicalMatrices,
    x0: &[f64],
    v0: &[f64],
    times: &[f64],
) -> Option<[Vec<Vec<f64>>; 3]> {
    check_symmetric("damping", &m.damping).ok()?;
    // Caughey and O'Kelly: the modes decouple C exactly when C M⁻¹ K = K M⁻¹ C, i.e. for
    // symmetric matrices when C M⁻¹ K is symmetric; checked first, in one product,
    // before the eigenproblem.
    let product = &m.damping * (m.mass_inverse() * &m.stiffness);
    check_symmetric("damping", &product).ok()?;
    drop(product);
    let modes = UndampedModes::of(m, Vec::new()).ok()?;
    let u = &modes.shapes;
    let modal_damping = u.transpose() * (&m.damping * u);
    let n = m.dof();
    let largest = modal_damping.amax();
    for j in 0..n {
        for i in 0..n {
            if i != j && modal_damping[(i, j)].abs() > PROPORTIONAL_TOLERANCE * largest {
                return None;
            }
        }
    }
    let q0 = u.tr_mul(&(&m.mass * DVector::from_column_slice(x0)));
    let dq0 = u.tr_mul(&(&m.mass * DVector::from_column_slice(v0)));
    let samples = times.len();
    // One quantity at a time (modal histories, then their sum), so only a third of the
    // output is held twice.
    let quantity = |which: usize| -> Vec<Vec<f64>> {
        let mut modal = DMatrix::zeros(samples, n);
        for (j, &w) in modes.frequencies.iter().enumerate() {
            let histories =
                exact::sdof_free(1.0, modal_damping[(j, j)], w * w, q0[j], dq0[j], times);
            modal.column_mut(j).copy_from_slice(&histories[which]);
        }
        let physical = modal * u.transpose();
        physical
            .column_iter()
            .map(|column| column.iter().copied().collect())
            .collect()
    };
    Some([quantity(0), quantity(1), quantity(2)])
}

fn check_state(x0: &[f64], v0: &[f64], n: usize) -> Result<()> {
    if x0.len() != n || v0.len() != n {
        return Err(Error::StateLength {
            coordinates: x0.len(),
            speeds: v0.len(),
            n,
        });
    }
    Ok(())
}

fn check_symmetric(matrix: &'static str, a: &DMatrix<f64>) -> Result<()> {
    let scale = a.amax();
    for row in 0..a.nrows() {
        for col in row + 1..a.ncols() {
            let (value, mirror) = (a[(row, col)], a[(col, row)]);
            if (value - mirror).abs() > SYMMETRY_TOLERANCE * scale {
                return Err(Error::NonSymmetric {
                    matrix,
                    row,
                    col,
                    value,
                    mirror,
                });
            }
        }
    }
    Ok(())
}

/// Whether a mode (or a system) dies out, persists or grows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Stability {
    /// Re(lambda) < 0: the motion decays.
    Stable,
    /// Re(lambda) = 0 to rounding (relative 1e-9): the motion neither decays nor grows
    /// exponentially (undamped oscillation, or a rigid-body drift, which grows linearly
    /// if the zero eigenvalue is repeated).
    MarginallyStable,
    /// Re(lambda) > 0: the motion grows exponentially.
    Unstable,
}

impl std::fmt::Display for Stability {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Stability::Stable => "stable",
            Stability::MarginallyStable => "marginally stable",
            Stability::Unstable => "unstable",
        })
    }
}

/// One eigenpair of the state matrix: the motion `Re(c e^(lambda t) eigenvector)`.
#[derive(Clone, Debug, PartialEq)]
pub struct DampedMode {
    /// The eigenvalue lambda in 1/s (`sigma + i w_d`).
    pub eigenvalue: C64,
    /// The state eigenvector (coordinates, then speeds = lambda times coordinates), scaled
    /// so that its largest coordinate entry is 1.
    pub eigenvector: DVector<C64>,
    /// Re(lambda) below this magnitude counts as zero.
    tolerance: f64,
}

impl DampedMode {
    /// The coordinate part of the eigenvector: amplitude `|shape_i|` and phase
    /// `arg(shape_i)` of each coordinate relative to the largest one.
    pub fn shape(&self) -> DVector<C64> {
        let n = self.eigenvector.len() / 2;
        self.eigenvector.rows(0, n).into_owned()
    }

    /// The natural frequency `|lambda|` in rad/s (the undamped one for viscous damping).
    pub fn natural_frequency(&self) -> f64 {
        self.eigenvalue.norm()
    }

    /// The damped frequency `|Im lambda|` in rad/s (0 for a non-oscillating mode).
    pub fn damped_frequency(&self) -> f64 {
        self.eigenvalue.im.abs()
    }

    /// The natural frequency `|lambda| / 2 pi` in Hz.
    pub fn natural_frequency_hz(&self) -> f64 {
        self.natural_frequency() / (2.0 * std::f64::consts::PI)
    }

    /// The damped frequency `|Im lambda| / 2 pi` in Hz.
    pub fn damped_frequency_hz(&self) -> f64 {
        self.damped_frequency() / (2.0 * std::f64::consts::PI)
    }

    /// The damping ratio `-Re(lambda) / |lambda|`, or `None` for lambda = 0. Negative for
    /// a growing oscillation; for a real eigenvalue it is 1 (decaying) or -1 (growing).
    pub fn damping_ratio(&self) -> Option<f64> {
        let r = self.eigenvalue.norm();
        (r > 0.0).then(|| -self.eigenvalue.re / r)
    }

    /// Whether the mode oscillates (lambda is complex).
    pub fn is_oscillatory(&self) -> bool {
        self.eigenvalue.im.abs() > self.tolerance
    }

    /// Whether the mode decays, persists or grows: a real part within
    /// [`STABILITY_TOLERANCE`] of the spectral radius of zero counts as persisting
    /// (marginal), since rounding leaves undamped modes a real part of that size.
    pub fn stability(&self) -> Stability {
        self.stability_within(self.tolerance)
    }

    /// [`stability`](DampedMode::stability) with the real parts within `tolerance` (1/s)
    /// of zero counted as marginal: 0 gives the sign of the computed real part, as a
    /// bisection on a parameter (the bicycle's weave speed, say) needs.
    pub fn stability_within(&self, tolerance: f64) -> Stability {
        let re = self.eigenvalue.re;
        let tolerance = tolerance.abs();
        if re < -tolerance {
            Stability::Stable
        } else if re > tolerance {
            Stability::Unstable
        } else {
            Stability::MarginallyStable
        }
    }
}

/// Real parts of eigenvalues within this fraction of the spectral radius of zero count as
/// zero in [`DampedModes::stability`]: rounding leaves undamped modes real parts of about
/// 1e-15 times the radius, far below it.
pub const STABILITY_TOLERANCE: f64 = 1e-9;

/// All 2n eigenpairs of the state matrix of `M x'' + C x' + K x = 0`, sorted by
/// natural frequency, each complex pair with the positive imaginary part first.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// use resonance::linear::Stability;
/// let mut bicycle = resonance::systems::bicycle();
/// bicycle.set_constant("v", 5.0)?;
/// let modes = bicycle.damped_modes()?;
/// let weave = &modes.modes()[1];
/// assert!((weave.eigenvalue.re - -0.7753).abs() < 1e-4);
/// assert!((weave.eigenvalue.im - 4.4649).abs() < 1e-4);
/// assert_eq!(modes.stability(), Stability::Stable);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DampedModes {
    coordinates: Vec<String>,
    modes: Vec<DampedMode>,
}

impl DampedModes {
    /// The eigenpairs of the state matrix `a` (2n x 2n) of a system with `coordinates`.
    pub fn of_state_matrix(a: &DMatrix<f64>, coordinates: Vec<String>) -> Result<Self> {
        let (values, vectors) = eigenpairs(a)?;
        let n = a.nrows() / 2;
        let radius = values.iter().map(|l| l.norm()).fold(0.0, f64::max);
        let tolerance = STABILITY_TOLERANCE * radius;
        let mut modes: Vec<DampedMode> = values
            .into_iter()
            .zip(vectors)
            .map(|(eigenvalue, mut v)| {
                let big = (0..n.max(1))
                    .map(|i| v[i])
                    .fold(
                        C64::new(0.0, 0.0),
                        |a, x| if x.norm() > a.norm() { x } else { a },
                    );
                if big.norm() > 0.0 {
                    v /= big;
                }
                DampedMode {
                    eigenvalue,
                    eigenvector: v,
                    tolerance,
                }
            })
            .collect();
        modes.sort_by(|a, b| {
            a.eigenvalue
                .norm()
                .total_cmp(&b.eigenvalue.norm())
                .then(b.eigenvalue.im.total_cmp(&a.eigenvalue.im))
        });
        // Rounding can put the lower member of a conjugate pair first.
        for i in 0..modes.len().saturating_sub(1) {
            let (l1, l2) = (modes[i].eigenvalue, modes[i + 1].eigenvalue);
            if (l1 - l2.conj()).norm() <= 1e-9 * l1.norm().max(f64::MIN_POSITIVE) && l1.im < l2.im {
                modes.swap(i, i + 1);
            }
        }
        Ok(Self { coordinates, modes })
    }

    /// The modes, sorted by natural frequency.
    pub fn modes(&self) -> &[DampedMode] {
        &self.modes
    }

    /// The 2n eigenvalues, in the order of [`modes`](Self::modes).
    pub fn eigenvalues(&self) -> Vec<C64> {
        self.modes.iter().map(|m| m.eigenvalue).collect()
    }

    /// The coordinate names that index the shapes.
    pub fn coordinates(&self) -> &[String] {
        &self.coordinates
    }

    /// The system's stability: unstable if any mode grows, marginally stable if none grows
    /// but one persists, stable if every mode decays. Real parts within
    /// [`STABILITY_TOLERANCE`] times the spectral radius of zero count as persisting; see
    /// [`stability_within`](DampedModes::stability_within) for another tolerance.
    pub fn stability(&self) -> Stability {
        let s: Vec<Stability> = self.modes.iter().map(DampedMode::stability).collect();
        Self::combine(&s)
    }

    /// [`stability`](DampedModes::stability) with real parts within `tolerance` (1/s) of
    /// zero counted as marginal.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut bicycle = resonance::systems::bicycle();
    /// bicycle.set_constant("v", 5.0)?;
    /// let modes = bicycle.damped_modes()?;
    /// assert_eq!(modes.stability_within(0.0), modes.stability()); // clearly stable at 5 m/s
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn stability_within(&self, tolerance: f64) -> Stability {
        let s: Vec<Stability> = self
            .modes
            .iter()
            .map(|m| m.stability_within(tolerance))
            .collect();
        Self::combine(&s)
    }

    fn combine(s: &[Stability]) -> Stability {
        if s.contains(&Stability::Unstable) {
            Stability::Unstable
        } else if s.contains(&Stability::MarginallyStable) {
            Stability::MarginallyStable
        } else {
            Stability::Stable
        }
    }

    /// Modal coordinates of the state `(x0, v0)`: the c with `sum c_j eigenvector_j =
    /// (x0, v0)`, or an error if the eigenvectors are not a basis.
    pub fn modal_coordinates(&self, x0: &[f64], v0: &[f64]) -> Result<DVector<C64>> {
        let s = self.modes.len();
        check_state(x0, v0, s / 2)?;
        let v = DMatrix::from_fn(s, s, |r, c| self.modes[c].eigenvector[r]);
        let w0 = DVector::from_iterator(s, x0.iter().chain(v0).map(|&x| C64::new(x, 0.0)));
        let c = v.clone().lu().solve(&w0).ok_or(Error::DefectiveModes)?;
        let residual = (&v * &c - &w0).norm();
        // Nearly parallel eigenvectors (a defective eigenvalue split by rounding) show as
        // huge, cancelling modal coordinates.
        let size = w0.norm().max(f64::MIN_POSITIVE);
        if residual.is_nan()
            || residual > 1e-8 * size
            || c.norm() > 1e6 * size
            || c.iter().any(|z| !z.re.is_finite() || !z.im.is_finite())
        {
            return Err(Error::DefectiveModes);
        }
        Ok(c)
    }

    /// The free motion by modal superposition, `Re sum c_j e^(lambda_j tau) eigenvector_j`,
    /// at `tau` seconds after the state with modal coordinates `c`: the states
    /// (coordinates, then speeds) and their derivatives.
    pub fn superpose(&self, c: &DVector<C64>, tau: f64) -> (Vec<f64>, Vec<f64>) {
        let s = self.modes.len();
        let (mut state, mut rate) = (vec![0.0; s], vec![0.0; s]);
        for (mode, &cj) in self.modes.iter().zip(c.iter()) {
            let e = cj * (mode.eigenvalue * tau).exp();
            let de = e * mode.eigenvalue;
            for r in 0..s {
                state[r] += (e * mode.eigenvector[r]).re;
                rate[r] += (de * mode.eigenvector[r]).re;
            }
        }
        (state, rate)
    }
}

/// The undamped modes of a linear model (see [`LinearSystem::undamped_modes`](super::LinearSystem::undamped_modes)).
pub(crate) fn undamped_modes(model: &Model) -> Result<UndampedModes> {
    let p = model.parameters();
    if p.count(Group::Coordinate) == 0 {
        return Err(Error::NoCoordinates);
    }
    let names = p.names(Group::Coordinate).map(str::to_string);
    UndampedModes::of(&model.canonical_matrices()?, names.collect())
}

/// The damped modes of a linear model (see [`LinearSystem::damped_modes`](super::LinearSystem::damped_modes)).
pub(crate) fn damped_modes(model: &Model) -> Result<DampedModes> {
    let p = model.parameters();
    if p.count(Group::Coordinate) == 0 {
        return Err(Error::NoCoordinates);
    }
    let names = p.names(Group::Coordinate).map(str::to_string);
    DampedModes::of_state_matrix(&model.canonical_matrices()?.state_matrix(), names.collect())
}

/// The free response of a linear model by modal superposition, kept as its latest result.
pub(crate) fn modal_free_response(
    model: &mut Model,
    sampling: Sampling,
) -> Result<std::sync::Arc<Trajectory>> {
    let p = model.parameters();
    let n = p.count(Group::Coordinate);
    if n == 0 {
        return Err(Error::NoCoordinates);
    }
    sampling.check_size(column_count(p))?;
    let modes = damped_modes(model)?;
    let times = sampling.times()?;
    let (x0, v0) = p.state_values();
    let c = modes.modal_coordinates(&x0, &v0)?;
    let mut coordinates = vec![Vec::with_capacity(times.len()); n];
    let mut speeds = vec![Vec::with_capacity(times.len()); n];
    let mut accelerations = vec![Vec::with_capacity(times.len()); n];
    for &t in &times {
        let (state, rate) = modes.superpose(&c, t - sampling.initial_time);
        for i in 0..n {
            coordinates[i].push(state[i]);
            speeds[i].push(state[n + i]);
            accelerations[i].push(rate[n + i]);
        }
    }
    let trajectory = assemble(
        p,
        StateHistory {
            times,
            coordinates,
            speeds,
            accelerations,
        },
    )?;
    Ok(model.keep(trajectory))
}

/// Eigenvalues and eigenvectors of a real square matrix (see the module notes).
fn eigenpairs(a: &DMatrix<f64>) -> Result<(Vec<C64>, Vec<DVector<C64>>)> {
    let s = a.nrows();
    let schur =
        Schur::try_new(a.clone(), f64::EPSILON, 10_000 * s.max(1)).ok_or(Error::NoConvergence {
            what: "state matrix",
        })?;
    let (q, t) = schur.unpack();
    let mut z: DMatrix<C64> = q.map(|x| C64::new(x, 0.0));
    let mut r: DMatrix<C64> = t.map(|x| C64::new(x, 0.0));
    // Split the 2x2 blocks (rsf2csf), bottom up.
    for m in (1..s).rev() {
        if t[(m, m - 1)] == 0.0 {
            continue;
        }
        let (a11, a12, a21, a22) = (r[(m - 1, m - 1)], r[(m - 1, m)], r[(m, m - 1)], r[(m, m)]);
        let half = (a11 - a22) * 0.5;
        let lambda = (a11 + a22) * 0.5 + (half * half + a12 * a21).sqrt();
        let mu = lambda - a22;
        let norm = (mu.norm_sqr() + a21.norm_sqr()).sqrt();
        if norm == 0.0 {
            continue;
        }
        let (c, sn) = (mu / norm, a21 / norm);
        // G = [[conj c, conj s], [-s, c]] is unitary and maps the eigenvector (mu, a21)
        // of the block to (norm, 0): R <- G R Gᴴ, Z <- Z Gᴴ.
        for j in (m - 1)..s {
            let (x, y) = (r[(m - 1, j)], r[(m, j)]);
            r[(m - 1, j)] = c.conj() * x + sn.conj() * y;
            r[(m, j)] = -sn * x + c * y;
        }
        for i in 0..=m {
            let (x, y) = (r[(i, m - 1)], r[(i, m)]);
            r[(i, m - 1)] = x * c + y * sn;
            r[(i, m)] = -x * sn.conj() + y * c.conj();
        }
        for i in 0..s {
            let (x, y) = (z[(i, m - 1)], z[(i, m)]);
            z[(i, m - 1)] = x * c + y * sn;
            z[(i, m)] = -x * sn.conj() + y * c.conj();
        }
        r[(m, m - 1)] = C64::new(0.0, 0.0);
    }
    // Back-substitution on the triangular R, perturbing tiny pivots as LAPACK does.
    let scale = r.iter().map(|x| x.norm()).fold(0.0, f64::max);
    let small = (f64::EPSILON * scale).max(f64::MIN_POSITIVE);
    let mut values = Vec::with_capacity(s);
    let mut vectors = Vec::with_capacity(s);
    for k in 0..s {
        let lambda = r[(k, k)];
        let mut y = DVector::from_element(s, C64::new(0.0, 0.0));
        y[k] = C64::new(1.0, 0.0);
        for i in (0..k).rev() {
            let mut sum = C64::new(0.0, 0.0);
            for j in i + 1..=k {
                sum += r[(i, j)] * y[j];
            }
            let mut d = r[(i, i)] - lambda;
            if d.norm() < small {
                d = C64::new(small, 0.0);
            }
            y[i] = -sum / d;
        }
        let mut v = &z * y;
        let norm = v.norm();
        if norm > 0.0 {
            v /= C64::new(norm, 0.0);
        }
        values.push(lambda);
        vectors.push(v);
    }
    Ok((values, vectors))
}

/// A table: one line per mode with w (rad/s), f (Hz) and the shape.
/// CSV with `mode, frequency, frequency_hz`, then the mass-normalized shape entry of each
/// coordinate.
impl Table for UndampedModes {
    fn header(&self) -> Vec<String> {
        ["mode", "frequency", "frequency_hz"]
            .map(String::from)
            .into_iter()
            .chain(self.coordinates.iter().cloned())
            .collect()
    }

    fn for_each_row(&self, row: &mut dyn FnMut(&[f64]) -> Result<()>) -> Result<()> {
        for (j, w) in self.frequencies.iter().enumerate() {
            let mut values = vec![(j + 1) as f64, *w, w / (2.0 * std::f64::consts::PI)];
            values.extend(self.shapes.column(j).iter());
            row(&values)?;
        }
        Ok(())
    }
}

/// CSV with `mode, real, imaginary` (the eigenvalue), `natural_frequency` (|λ|, rad/s),
/// `damped_frequency` (|Im λ|) and `damping_ratio` (NaN where λ = 0).
impl Table for DampedModes {
    fn header(&self) -> Vec<String> {
        [
            "mode",
            "real",
            "imaginary",
            "natural_frequency",
            "damped_frequency",
            "damping_ratio",
        ]
        .map(String::from)
        .to_vec()
    }

    fn for_each_row(&self, row: &mut dyn FnMut(&[f64]) -> Result<()>) -> Result<()> {
        for (j, m) in self.modes().iter().enumerate() {
            row(&[
                (j + 1) as f64,
                m.eigenvalue.re,
                m.eigenvalue.im,
                m.natural_frequency(),
                m.damped_frequency(),
                m.damping_ratio().unwrap_or(f64::NAN),
            ])?;
        }
        Ok(())
    }
}
