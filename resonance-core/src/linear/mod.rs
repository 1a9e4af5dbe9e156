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
    base_forcing, fourier_harmonics, sdof_forced, Cosine, ForcedMotion, ForcingOptions, Fourier,
    Harmonic, Sine, Sinusoid,
};
pub use forced_response::{
    forced_response, ground_excitation_response, GroundMotion, HOLD_POINTS_PER_PERIOD,
};
pub use forcing::Forcing;
pub use frequency::{AmplitudePhase, FrequencyPoint, FrequencyResponse};
#[cfg(feature = "plot")]
pub(crate) use modal::undamped_modes as modal_undamped;
pub use modal::{DampedMode, DampedModes, Stability, UndampedModes};
pub use multi::MultiDoFLinearSystem;
pub use receptance::Receptance;
pub use regime::{DampingRegime, CRITICAL_TOLERANCE};
pub use single::{CanonicalCoefficients, SingleDoFLinear, SingleDoFLinearSystem};

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};

use crate::error::{finite, Error, Result};
use crate::model::{Attached, ByName, Model, Role};
use crate::parameters::{Frame, Group, Parameters, Slot};
#[cfg(feature = "plot")]
use crate::plot::BodePlot;
use crate::response::{assemble, column_count, StateHistory};
use crate::sampling::Sampling;
use crate::system::System;
use crate::trajectory::Trajectory;

/// How messages name a linear system's coefficient function.
pub(crate) const COEFFICIENTS: &str = "canonical coefficients function";

/// `(m, c, k)` from the resolved constants.
pub(crate) type CoefficientsFn = Arc<dyn Fn(&[f64]) -> CanonicalCoefficients + Send + Sync>;
/// `(M, C, K)` from the resolved constants.
pub(crate) type MatricesFn =
    Arc<dyn Fn(&[f64]) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) + Send + Sync>;

/// Whether a role is the coefficients' (one replaces the other).
pub(crate) fn is_coefficients(role: &Role) -> bool {
    matches!(role, Role::Coefficients(_) | Role::Matrices(_))
}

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

/// A system whose equations are linear with constant coefficients, `M v' + C v + K x =
/// F(t)`: every exact response, the frequency-domain and modal tools, and their plots.
///
/// Implemented by [`SingleDoFLinearSystem`], [`MultiDoFLinearSystem`] and any type that
/// holds a linear [`Model`]; the prelude brings it in scope. What only one degree of
/// freedom has (natural frequency, damping ratio, sinusoidal forcing in closed form) is in
/// [`SingleDoFLinear`].
pub trait LinearSystem: System {
    /// Sets the function that computes `(M, C, K)` from the named constants (or
    /// measurements of constants); the names are checked now, the shapes when used. It
    /// replaces earlier coefficients or matrices.
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut sys = MultiDoFLinearSystem::new();
    /// sys.add_constant("m", 1.0)?;
    /// sys.add_constant("k", 10.0)?;
    /// sys.add_coordinate_with_speed("x1", 0.1, "v1", 0.0)?;
    /// sys.add_coordinate_with_speed("x2", 0.2, "v2", 0.0)?;
    /// sys.set_canonical_matrices(by_name(["m", "k"], |[m, k]| {
    ///     let mass = DMatrix::from_diagonal_element(2, 2, m);
    ///     (mass, DMatrix::zeros(2, 2), dmatrix![2.0 * k, -k; -k, k])
    /// }))?;
    /// assert_eq!(sys.canonical_matrices()?.stiffness[(0, 1)], -10.0);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn set_canonical_matrices<const N: usize, F>(&mut self, f: ByName<N, F>) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) + Send + Sync + 'static,
    {
        let (names, f) = f.into_parts();
        let model = self.model_mut();
        let slots = model.resolve_constants(COEFFICIENTS, &names)?;
        let f: MatricesFn = Arc::new(move |args: &[f64]| f(std::array::from_fn(|i| args[i])));
        model.attach(Attached::new(Role::Matrices(f), slots), is_coefficients);
        Ok(())
    }

    /// The checked canonical matrices at the current constants.
    fn canonical_matrices(&self) -> Result<CanonicalMatrices> {
        self.model().canonical_matrices()
    }

    /// The state matrix A of x' = A x for the state (coordinates, speeds).
    fn state_matrix(&self) -> Result<DMatrix<f64>> {
        Ok(self.canonical_matrices()?.state_matrix())
    }

    /// Attaches `forcing` to `coordinate` (adding to any forcing already there). The
    /// numbers are checked and a closure's names resolved now; a closure may not read a
    /// coordinate or a speed. Only `forced_response` and `ground_excitation_response`
    /// apply it; `free_response` stays the unforced motion.
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut building = resonance_core::systems::four_story_building();
    /// building.add_constant("amplitude", 100.0)?;
    /// building.add_forcing("x4", Forcing::function(by_name(["amplitude", "time"], |[a, t]| a * t.sin())))?;
    /// let err = building.add_forcing("x3", Forcing::function(by_name(["x1"], |[x1]| -x1))).unwrap_err();
    /// assert!(err.to_string().starts_with("the forcing on 'x3' reads the coordinate 'x1'"));
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn add_forcing(&mut self, coordinate: &str, forcing: Forcing) -> Result<()> {
        forced_response::add_forcing(self.model_mut(), coordinate, forcing)
    }

    /// The attached forcing, as (coordinate, input) pairs in the order added.
    fn forcing(&self) -> Vec<(String, Forcing)> {
        forced_response::attached_forcing(self.model())
    }

    /// Removes every attached forcing.
    fn clear_forcing(&mut self) {
        self.model_mut()
            .functions
            .retain(|f| !matches!(f.role, Role::Forcing(_)));
    }

    /// The exact forced response to the attached forcing, from the current coordinates
    /// and speeds at the initial time; columns as [`System::free_response`] plus
    /// `forcing_function_<coordinate>` per forced coordinate. Without forcing it is an
    /// error (not a silent free response).
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let mut building = resonance_core::systems::four_story_building();
    /// building.add_forcing("x4", Sine { amplitude: 100.0, frequency: 2.0 }.into())?;
    /// let t = building.forced_response(100.0)?;
    /// assert_eq!(t.column("forcing_function_x4")?.len(), 10001);
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    fn forced_response(&mut self, sampling: impl Into<Sampling>) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        self.forced_response_on(sampling.into())
    }

    /// [`forced_response`](LinearSystem::forced_response) on a [`Sampling`] grid, callable
    /// on a `dyn LinearSystem`.
    fn forced_response_on(&mut self, sampling: Sampling) -> Result<Arc<Trajectory>> {
        forced_response::respond_attached(self.model_mut(), None, sampling)
    }

    /// The exact response to ground motion plus the attached forcing (see
    /// [`GroundMotion`]); adds `forcing_function_<coordinate>` for every coordinate the
    /// ground or a forcing pushes, then `displacing_function` = y(t).
    fn ground_excitation_response(
        &mut self,
        ground: GroundMotion,
        sampling: impl Into<Sampling>,
    ) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        self.ground_excitation_response_on(&ground, sampling.into())
    }

    /// [`ground_excitation_response`](LinearSystem::ground_excitation_response), callable
    /// on a `dyn LinearSystem`.
    fn ground_excitation_response_on(
        &mut self,
        ground: &GroundMotion,
        sampling: Sampling,
    ) -> Result<Arc<Trajectory>> {
        forced_response::respond_attached(self.model_mut(), Some(ground), sampling)
    }

    /// The receptance matrices on `frequencies` (rad/s); see [`Receptance`].
    fn receptance(&self, frequencies: &[f64]) -> Result<Receptance> {
        Receptance::of_model(self.model(), frequencies)
    }

    /// The undamped natural frequencies and mass-normalized mode shapes (C is ignored);
    /// M and K must be symmetric, M positive definite.
    fn undamped_modes(&self) -> Result<UndampedModes> {
        modal::undamped_modes(self.model())
    }

    /// All eigenvalues and eigenvectors of the state matrix, for any M, C and K.
    fn damped_modes(&self) -> Result<DampedModes> {
        modal::damped_modes(self.model())
    }

    /// The free response computed by superposing the damped modes instead of the matrix
    /// exponential: the same trajectory (layout and values), as a check and to see the
    /// modes at work. The current values hold at the initial time.
    fn modal_free_response(&mut self, sampling: impl Into<Sampling>) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        self.modal_free_response_on(sampling.into())
    }

    /// [`modal_free_response`](LinearSystem::modal_free_response), callable on a
    /// `dyn LinearSystem`.
    fn modal_free_response_on(&mut self, sampling: Sampling) -> Result<Arc<Trajectory>> {
        modal::modal_free_response(self.model_mut(), sampling)
    }

    /// The Bode plot of the receptance from a force on `input` to `output` (coordinate
    /// names) on a default grid: 600 log-spaced frequencies from a quarter of the lowest
    /// undamped natural frequency to twice the highest, with a line at each. M and K
    /// must be symmetric (see [`undamped_modes`](LinearSystem::undamped_modes)); for other
    /// systems or grids use [`BodePlot::from_receptance`].
    ///
    /// ```
    /// use resonance_core::prelude::*;
    /// let building = resonance_core::systems::four_story_building();
    /// building
    ///     .bode_plot("x1", "x4")?
    ///     .save(std::env::temp_dir().join("resonance-doc-bode-default.png"))?;
    /// # Ok::<(), resonance_core::Error>(())
    /// ```
    ///
    /// Without damping the magnitude is infinite at each natural frequency; the grid
    /// does not hit them exactly, so the peaks are tall but finite.
    #[cfg(feature = "plot")]
    fn bode_plot(&self, output: &str, input: &str) -> Result<BodePlot> {
        crate::plot::frequency::default_bode_plot(self.model(), output, input)
    }
}

impl Model {
    /// The checked canonical matrices of a linear model at the current constants.
    pub(crate) fn canonical_matrices(&self) -> Result<CanonicalMatrices> {
        let f = self
            .find(is_coefficients)
            .ok_or(Error::MissingCoefficients)?;
        let args = constant_arguments(&self.parameters, &f.slots);
        let n = self.parameters.count(Group::Coordinate);
        match &f.role {
            Role::Coefficients(c) => {
                let c = c(&args).checked()?;
                let one = |v| DMatrix::from_element(1, 1, v);
                if n == 0 {
                    return Err(Error::NoCoordinates);
                }
                if n != 1 {
                    return Err(Error::Shape {
                        matrix: "mass",
                        rows: 1,
                        cols: 1,
                        n,
                    });
                }
                CanonicalMatrices::new(one(c.mass), one(c.damping), one(c.stiffness), 1)
            }
            Role::Matrices(f) => {
                let (m, c, k) = f(&args);
                CanonicalMatrices::new(m, c, k, n)
            }
            _ => Err(Error::MissingCoefficients),
        }
    }
}

/// The exact free response of any linear system: closed forms for one degree of freedom,
/// the matrix exponential for more. The initial conditions hold at the initial time.
pub fn free_response<S: LinearSystem + ?Sized>(sys: &S, sampling: Sampling) -> Result<Trajectory> {
    free_response_of(sys.model(), sampling)
}

/// [`free_response`] of a linear model.
pub(crate) fn free_response_of(model: &Model, sampling: Sampling) -> Result<Trajectory> {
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

/// Gathers the values of a constants-only function's arguments (coefficients, matrices).
pub(crate) fn constant_arguments(p: &Parameters, slots: &[Slot]) -> Vec<f64> {
    let measurements = p.values(Group::Measurement);
    let (q, u) = p.state_values();
    let frame = Frame {
        time: 0.0,
        coordinates: &q,
        speeds: &u,
        measurements: &measurements,
    };
    let mut out = Vec::new();
    p.gather(slots, &frame, &mut out);
    out
}
