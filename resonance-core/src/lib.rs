//! `resonance-core`: systems, responses, solvers and pictures.
//!
//! A mass-spring-damper released from 10 cm, its exact free response and its period:
//!
//! ```
//! # extern crate resonance_core as resonance;
//! use resonance::prelude::*;
//!
//! let mut sys = resonance::systems::mass_spring_damper(); // 1 kg, 100 N/m
//! sys.set_constant("damping", 2.0)?; // kg/s, so zeta = 0.1
//! sys.set_coordinate("position", 0.1)?; // m
//! let trajectory = sys.free_response(5.0)?; // 0..5 s at 100 Hz
//! assert_eq!(trajectory.column("position")?[0], 0.1);
//! assert!((sys.period()? - 2.0 * PI / (10.0 * 0.99_f64.sqrt())).abs() < 1e-12);
//! # Ok::<(), resonance::Error>(())
//! ```
//!
//! A system holds named constants, coordinates, speeds and measurements
//! ([`Parameters`]) behind the [`System`] trait. Linear systems ([`SingleDoFLinearSystem`],
//! [`MultiDoFLinearSystem`]) add canonical coefficients and exact responses, nonlinear
//! systems ([`nonlinear`]) a right-hand side and an ODE solver, [`derived`] systems come
//! from energies; every response is a [`Trajectory`] on a [`Sampling`] grid, and [`plot`]
//! draws it.
//!
//! Programs depend on the `resonance` facade, which re-exports this crate at its top level
//! (`resonance::prelude`, `resonance::systems`, ...) together with the symbolic engine; the
//! example above is written with the paths a program using the facade writes.

#![warn(missing_docs)]

// The `#[system]` macro names everything through `::resonance::__private`; this makes that
// path work inside this crate too.
extern crate self as resonance;

#[doc(hidden)]
#[path = "macro_support.rs"]
pub mod __private;
mod binding;
pub mod derived;
pub mod error;
pub mod linear;
pub mod measured;
pub mod model;
#[cfg(feature = "model-files")]
pub mod model_file;
pub mod nonlinear;
pub mod parameters;
pub mod plot;
mod printed;
mod regime;
mod response;
pub mod sampling;
pub mod system;
pub mod systems;
pub mod table;
#[cfg(feature = "plot")]
pub mod tour;
pub mod trajectory;

pub use error::{Error, Result};
pub use linear::{
    CanonicalCoefficients, CanonicalMatrices, DampingRegime, LinearSystem, MultiDoFLinearSystem,
    SingleDoFLinear, SingleDoFLinearSystem,
};
pub use linear::{Cosine, ForcingOptions, Fourier, FrequencyResponse, Harmonic, Sine, Sinusoid};
pub use model::{by_name, drawing_by_name, ByName, Family, Model, States};
pub use nonlinear::{
    Crossing, EventAction, Method, MultiDoFNonLinearSystem, NonLinearSystem,
    SingleDoFNonLinearSystem, Solver,
};
pub use parameters::{Group, Parameters, Slot};
pub use sampling::Sampling;
pub use system::System;
pub use table::Table;
pub use trajectory::{Column, Trajectory};

/// The names a typical program needs: the system types and their traits, `by_name`, the
/// named inputs and forcing, sampling, trajectories and their tables, the plot types, the
/// symbolic entry points and the systems derived from them, nalgebra's matrices and `PI`.
///
/// A name that two modules use for different things is left out, so that a glob import
/// never makes a name ambiguous: import the symbolic `resonance::sym::Linearization` or the
/// numeric `resonance::nonlinear::Linearization` by its module. `Error` is this crate's; the symbolic
/// engine's converts into it with `?`.
pub mod prelude {
    pub use crate::derived::{ExpressionMeasurements, LagrangianSystem};
    pub use crate::linear::{Forcing, GroundMotion, Receptance, Stability};
    pub use crate::nonlinear::{
        Crossing, EventAction, Method, MultiDoFNonLinearSystem, NonLinearSystem,
        SingleDoFNonLinearSystem, Solver,
    };
    pub use crate::plot::Phasor;
    #[cfg(feature = "plot")]
    pub use crate::plot::{BodePlot, FrequencyResponsePlot, ModeShapePlot, TimeHistoryPlot};
    pub use crate::plot::{Canvas, Color, ConfigurationDrawing};
    #[cfg(feature = "plot")]
    pub use crate::plot::{ConfigurationAnimation, PhasorAnimation};
    #[cfg(feature = "plot")]
    pub use crate::plot::{FrequencyUnit, XyPlot};
    pub use crate::Error;
    pub use crate::{by_name, drawing_by_name, ByName, Model, Table};
    pub use crate::{
        CanonicalCoefficients, DampingRegime, LinearSystem, MultiDoFLinearSystem, Sampling,
        SingleDoFLinear, SingleDoFLinearSystem, System, Trajectory,
    };
    pub use crate::{Cosine, ForcingOptions, Fourier, FrequencyResponse, Harmonic, Sine, Sinusoid};
    pub use nalgebra::Complex;
    pub use nalgebra::{dmatrix, dvector, DMatrix, DVector};
    pub use resonance_sym::{Expr, Lagrange, Scope};
    pub use std::f64::consts::PI;
}
