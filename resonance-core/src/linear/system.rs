//! The `LinearSystem` trait: every response and analysis of `M v' + C v + K x = F(t)`,
//! provided for any type that holds a linear [`Model`].
//!
//! The trait's methods are thin: each hands the model to the module that computes
//! (`augmented` for forcing, `modal`, `receptance`, the Bode plot), so a system type
//! outside the crate gets all of them by implementing [`System`]. The coefficient
//! function's role and how a model turns it into [`CanonicalMatrices`] live here too.

use std::sync::Arc;

use nalgebra::DMatrix;

use super::augmented::{self, GroundMotion};
use super::canonical::CanonicalMatrices;
use super::inputs::Forcing;
use super::modal::{self, DampedModes, UndampedModes};
use super::receptance::Receptance;
use crate::error::{Error, Result};
use crate::model::{is_coefficients, Attached, ByName, MatricesFn, Model, Role, COEFFICIENTS};
use crate::parameters::Group;
#[cfg(feature = "plot")]
use crate::plot::BodePlot;
use crate::sampling::Sampling;
use crate::system::System;
use crate::trajectory::Trajectory;

/// A system whose equations are linear with constant coefficients, `M v' + C v + K x =
/// F(t)`: every exact response, the frequency-domain and modal tools, and their plots.
///
/// Implemented by [`SingleDoFLinearSystem`](super::SingleDoFLinearSystem),
/// [`MultiDoFLinearSystem`](super::MultiDoFLinearSystem) and any type that holds a linear
/// [`Model`]; the prelude brings it in scope. What only one degree of freedom has (natural
/// frequency, damping ratio, sinusoidal forcing in closed form) is in
/// [`SingleDoFLinear`](super::SingleDoFLinear).
pub trait LinearSystem: System {
    /// Sets the function that computes `(M, C, K)` from the named constants (or
    /// measurements of constants); the names are checked now, the shapes when used. It
    /// replaces earlier coefficients or matrices.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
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
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn set_canonical_matrices<const N: usize, F>(&mut self, f: ByName<N, F>) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) + Send + Sync + 'static,
    {
        let (names, f) = f.into_parts();
        let model = self.model_mut();
        let slots = model.resolve_constants(COEFFICIENTS, &names)?;
        let f: MatricesFn = Arc::new(move |args: &[f64]| f(crate::parameters::array(args)));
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
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut building = resonance::systems::four_story_building();
    /// building.add_constant("amplitude", 100.0)?;
    /// building.add_forcing("x4", Forcing::function(by_name(["amplitude", "time"], |[a, t]| a * t.sin())))?;
    /// let err = building.add_forcing("x3", Forcing::function(by_name(["x1"], |[x1]| -x1))).unwrap_err();
    /// assert!(err.to_string().starts_with("the forcing on 'x3' reads the coordinate 'x1'"));
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn add_forcing(&mut self, coordinate: &str, forcing: Forcing) -> Result<()> {
        augmented::add_forcing(self.model_mut(), coordinate, forcing)
    }

    /// The attached forcing, as (coordinate, input) pairs in the order added.
    fn forcing(&self) -> Vec<(String, Forcing)> {
        augmented::attached_forcing(self.model())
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
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut building = resonance::systems::four_story_building();
    /// building.add_forcing("x4", Sine { amplitude: 100.0, frequency: 2.0 }.into())?;
    /// let t = building.forced_response(100.0)?;
    /// assert_eq!(t.column("forcing_function_x4")?.len(), 10001);
    /// # Ok::<(), resonance::Error>(())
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
        augmented::respond_attached(self.model_mut(), None, sampling)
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
        augmented::respond_attached(self.model_mut(), Some(ground), sampling)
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
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let building = resonance::systems::four_story_building();
    /// building
    ///     .bode_plot("x1", "x4")?
    ///     .save(std::env::temp_dir().join("resonance-doc-bode-default.png"))?;
    /// # Ok::<(), resonance::Error>(())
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
        let missing = if self.parameters.is_single_dof() {
            Error::MissingCoefficients
        } else {
            Error::MissingMatrices
        };
        let f = self.find(is_coefficients).ok_or(missing)?;
        let args = self.parameters.constant_arguments(&f.slots);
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
