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
pub mod nonlinear;
pub mod parameters;
pub mod plot;
mod response;
pub mod sampling;
pub mod system;
pub mod systems;
pub mod trajectory;

pub use error::{Error, Result};
pub use linear::{
    CanonicalMatrices, DampingRegime, LinearSystem, MultiDoFLinearSystem, SingleDoFLinearSystem,
};
pub use linear::{ForcingOptions, FrequencyResponse, Harmonic};
pub use nonlinear::{
    Crossing, EventAction, Method, MultiDoFNonLinearSystem, NonlinearSystem,
    SingleDoFNonLinearSystem, Solver,
};
pub use parameters::{Group, Parameters};
pub use sampling::Sampling;
pub use system::System;
pub use trajectory::{Column, Trajectory};

/// The names a typical program needs.
pub mod prelude {
    pub use crate::linear::{Forcing, GroundMotion, Receptance, Stability};
    pub use crate::nonlinear::{
        Crossing, EventAction, Method, MultiDoFNonLinearSystem, NonlinearSystem,
        SingleDoFNonLinearSystem, Solver,
    };
    pub use crate::plot::{Canvas, Color, ConfigurationDrawing};
    pub use crate::Error;
    pub use crate::{
        DampingRegime, LinearSystem, MultiDoFLinearSystem, Sampling, SingleDoFLinearSystem, System,
        Trajectory,
    };
    pub use crate::{ForcingOptions, FrequencyResponse, Harmonic};
    pub use nalgebra::{dmatrix, dvector, DMatrix, DVector};
    pub use std::f64::consts::PI;
}
