//! `resonance-core`: systems, responses, solvers and pictures.
//!
//! A system holds named constants, coordinates, speeds and measurements
//! ([`Parameters`]) behind the [`System`] trait. Linear systems ([`SingleDoFLinearSystem`],
//! [`MultiDoFLinearSystem`]) add canonical coefficients and exact responses, nonlinear
//! systems ([`nonlinear`]) a right-hand side and an ODE solver, [`derived`] systems come
//! from energies; every response is a [`Trajectory`] on a [`Sampling`] grid, and [`plot`]
//! draws it.

pub mod derived;
pub mod error;
pub mod linear;
pub mod model;
pub mod nonlinear;
pub mod parameters;
pub mod plot;
mod regime;
mod response;
pub mod sampling;
pub mod system;
pub mod systems;
pub mod table;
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
/// named inputs, sampling, trajectories and their tables, and nalgebra's matrices.
pub mod prelude {
    pub use crate::linear::{Forcing, GroundMotion, Receptance, Stability};
    pub use crate::nonlinear::{
        Crossing, EventAction, Method, MultiDoFNonLinearSystem, NonLinearSystem,
        SingleDoFNonLinearSystem, Solver,
    };
    pub use crate::plot::{Canvas, Color, ConfigurationDrawing};
    pub use crate::Error;
    pub use crate::{by_name, drawing_by_name, ByName, Model, Table};
    pub use crate::{
        CanonicalCoefficients, DampingRegime, LinearSystem, MultiDoFLinearSystem, Sampling,
        SingleDoFLinear, SingleDoFLinearSystem, System, Trajectory,
    };
    pub use crate::{Cosine, ForcingOptions, Fourier, FrequencyResponse, Harmonic, Sine, Sinusoid};
    pub use nalgebra::{dmatrix, dvector, DMatrix, DVector};
    pub use std::f64::consts::PI;
}
