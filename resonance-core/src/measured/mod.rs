//! Measured data: read a time series, estimate its period, damping and natural frequency,
//! fit a damped sinusoid, find a half-power bandwidth, take a spectrum or Fourier
//! coefficients, and make seeded noise for examples and tests.
//!
//! Every frequency is in rad/s, as everywhere in the crate; each result also gives Hz.
//!
//! - `csv`: [`read_csv`] (a time column and named columns, into a [`Trajectory`](crate::Trajectory)).
//! - `signal`: the checks every estimator makes on `(time, signal)`.
//! - `period`: [`estimate_period`] (the original's, one-sample resolution) and
//!   [`estimate_period_interpolated`].
//! - `peaks`: [`find_peaks`] and the [`logarithmic_decrement`].
//! - `fit`: [`fit_damped_sinusoid`], a Levenberg-Marquardt least-squares fit with
//!   standard errors.
//! - `bandwidth`: [`half_power_bandwidth`], with edges located by root finding.
//! - `spectrum`: the amplitude [`Spectrum`] of a sampled signal (FFT).
//! - `fourier`: [`Fourier`](crate::Fourier) coefficients of a periodic function or of
//!   samples of one period.
//! - `record`: [`Record`], a measured record prepared for the robust estimators (evenly
//!   sampled, offset or drift removed, its noise level estimated, [`Warning`]s).
//! - `robust`: the estimators that survive noise, each with its uncertainty
//!   ([`Record::peaks`], [`Record::period_from_crossings`], [`Record::period_from_spectrum`],
//!   [`Record::decay_from_spectrum`], [`Record::log_decrement`], [`Record::fit`]), and
//!   [`analyse`], all of them side by side (what `resonance fit` prints).
//! - `noise`: [`Noise`], seeded Gaussian noise.
//! - `roots`: bracketed root finding and maximization, shared by the estimators.
//!
//! From a CSV file to the natural frequency and damping ratio:
//!
//! ```
//! # extern crate resonance_core as resonance;
//! use resonance::measured::{fit_damped_sinusoid, read_csv};
//! use resonance::prelude::*;
//! let mut sys = resonance::systems::mass_spring_damper(); // 1 kg, 100 N/m
//! sys.set_constant("damping", 1.0)?; // zeta = 0.05
//! sys.set_coordinate("position", 0.1)?;
//! let path = std::env::temp_dir().join("resonance-doc-measured.csv");
//! sys.free_response(5.0)?.write_csv(&path)?;
//! let data = read_csv(&path)?;
//! let fit = fit_damped_sinusoid(data.time(), data.column("position")?)?;
//! assert!((fit.parameters.natural_frequency - 10.0).abs() < 1e-9); // rad/s
//! assert!((fit.parameters.damping_ratio - 0.05).abs() < 1e-9);
//! # Ok::<(), resonance::Error>(())
//! ```

mod bandwidth;
mod csv;
mod fit;
mod fourier;
mod noise;
mod peaks;
mod period;
mod record;
mod robust;
mod roots;
mod signal;
mod spectrum;

pub use bandwidth::{half_power_bandwidth, HalfPower};
pub use csv::{read_csv, read_csv_with_time};
pub use fit::{
    fit_damped_sinusoid, fit_damped_sinusoid_from, DampedSinusoid, DampedSinusoidFit, FitErrors,
};
pub use noise::Noise;
pub use peaks::{find_peaks, logarithmic_decrement, LogDecrement, Peak};
pub use period::{estimate_period, estimate_period_interpolated};
pub use record::{Detrend, Preparation, Record, Warning};
pub use robust::{analyse, Analysis, DecayEstimate, Method, PeakEstimate, PeriodEstimate};
pub use spectrum::Spectrum;
