//! `resonance-core`: systems, exact linear responses and trajectories.
//!
//! A system holds named constants, coordinates, speeds and measurements
//! ([`Parameters`]) behind the [`System`] trait; linear systems ([`SingleDoFLinearSystem`],
//! [`MultiDoFLinearSystem`]) add canonical coefficients and exact responses, returned as a
//! [`Trajectory`] on a [`Sampling`] grid.

pub mod error;
pub mod linear;
// issue 5: `pub mod nonlinear;` (and its submodules) goes here.
pub mod nonlinear;
pub mod parameters;
mod response;
pub mod sampling;
// issue 6: `pub mod plot;` (and drawing modules) goes here.
pub mod derived;
pub mod plot;
pub mod system;
pub mod systems;
pub mod trajectory;

pub use error::{Error, Result};
// issue 3: forced single-DoF responses and frequency response.
pub use linear::{
    CanonicalMatrices, DampingRegime, LinearSystem, MultiDoFLinearSystem, SingleDoFLinearSystem,
};
pub use linear::{ForcingOptions, FrequencyResponse, Harmonic};
// issue 5 re-exports go here.
pub use nonlinear::{
    Crossing, EventAction, Method, MultiDoFNonLinearSystem, NonlinearSystem,
    SingleDoFNonLinearSystem, Solver,
};
pub use parameters::{Group, Parameters};
pub use sampling::Sampling;
// issue 6 re-exports go here.
pub use system::System;
pub use trajectory::{Column, Trajectory};

/// The names a typical program needs.
pub mod prelude {
    pub use crate::{
        DampingRegime, LinearSystem, MultiDoFLinearSystem, Sampling, SingleDoFLinearSystem, System,
        Trajectory,
    };
    // issue 3 prelude names go here.
    pub use crate::{ForcingOptions, FrequencyResponse, Harmonic};
    pub use nalgebra::{dmatrix, dvector, DMatrix, DVector};
    // issue 4 prelude names go here.
    pub use crate::linear::{Forcing, GroundMotion, Receptance, Stability};
    pub use std::f64::consts::PI;
    // issue 5 prelude names go here.
    pub use crate::nonlinear::{
        Crossing, EventAction, Method, MultiDoFNonLinearSystem, NonlinearSystem,
        SingleDoFNonLinearSystem, Solver,
    };
    pub use crate::Error;
    // issue 6 prelude names go here.
    pub use crate::plot::{Canvas, Color, ConfigurationDrawing};
}
