//! Linear systems in canonical form `M v' + C v + K x = F(t)`, and their exact responses.
//!
//! - `canonical`: [`CanonicalMatrices`], the checked M, C and K every response starts from.
//! - `system`: the [`LinearSystem`] trait, every many-DoF response and analysis, provided
//!   for any type that holds a linear model; `single` and `multi`: the two system types
//!   ([`SingleDoFLinearSystem`] with [`SingleDoFLinear`], what only one DoF has, and
//!   [`MultiDoFLinearSystem`]).
//! - `free`: the generic exact [`free_response`]; [`exact`]: its closed forms and the
//!   matrix-exponential propagation; `expm` (the matrix exponential at any size) and
//!   `stepped` (which propagation a response takes, and strided stepping for large
//!   systems, in bounded memory).
//! - One DoF forced by sinusoids: `harmonic` (sums of sinusoids in closed form, every
//!   regime, resonances through the divided differences of `divided`) and [`frequency`]
//!   (frequency response, transmissibility, magnification).
//! - Many DoF forced by any input: `inputs` (the [`Forcing`] inputs), `generator` (each
//!   input as a small linear system `z' = S z`) and `augmented` (the exact response of the
//!   state augmented with the generators, ground motion).
//! - Frequency domain and modes: `receptance` ([`Receptance`]) and `modal` (undamped and
//!   damped modes, superposition); `mode_table` prints them ([`ModeTable`]).
//!
//! [`DampingRegime`] lives below this layer, since the error type names it too.

mod augmented;
mod canonical;
mod divided;
pub mod exact;
mod expm;
mod free;
pub mod frequency;
mod generator;
mod harmonic;
mod inputs;
mod modal;
mod mode_table;
mod multi;
mod receptance;
mod single;
mod stepped;
mod system;

pub use crate::regime::{DampingRegime, CRITICAL_TOLERANCE};
#[doc(hidden)]
pub use augmented::forced_response_with;
pub use augmented::{
    forced_response, ground_excitation_response, GroundMotion, HOLD_POINTS_PER_PERIOD,
};
pub use canonical::{CanonicalMatrices, MIN_MASS_RCOND};
pub use free::free_response;
pub(crate) use free::free_response_of;
#[doc(hidden)]
pub use free::free_response_with;
pub use frequency::{AmplitudePhase, FrequencyPoint, FrequencyResponse};
pub(crate) use harmonic::non_negative_frequency;
pub(crate) use harmonic::positive_frequency;
pub use harmonic::{
    base_forcing, fourier_harmonics, sdof_forced, Cosine, ForcedMotion, ForcingOptions, Fourier,
    Harmonic, Sine, Sinusoid, DISPLACING_COLUMN, FORCING_COLUMN,
};
pub use inputs::Forcing;
#[cfg(feature = "plot")]
pub(crate) use modal::undamped_modes as modal_undamped;
pub use modal::{DampedMode, DampedModes, Stability, UndampedModes, STABILITY_TOLERANCE};
pub use mode_table::ModeTable;
pub use multi::MultiDoFLinearSystem;
pub use receptance::Receptance;
pub use single::{CanonicalCoefficients, SingleDoFLinear, SingleDoFLinearSystem};
pub use system::LinearSystem;
