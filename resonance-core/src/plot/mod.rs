//! Pictures: time histories, frequency responses, mode shapes and configuration drawings.
//!
//! Every picture is drawn with `plotters` into memory and written in one go, as PNG or SVG
//! by the file extension, so a failed plot never leaves a blank or half-written file. Text
//! is rasterized in pure Rust with the embedded DejaVu Sans font (Bitstream Vera licence,
//! `assets/fonts/LICENSE-DejaVu.txt`): no fontconfig or freetype is needed on any machine.
//! SVG files name the `sans-serif` family and let the viewer render the text.
//!
//! - [`Trajectory::plot`](crate::Trajectory::plot) and
//!   [`plot_columns`](crate::Trajectory::plot_columns): stacked time histories.
//! - [`FrequencyResponsePlot`]: amplitude and phase against forcing frequency;
//!   [`SingleDoFLinear::frequency_response_plot`](crate::SingleDoFLinear::frequency_response_plot)
//!   builds the original's default one.
//! - [`BodePlot`]: magnitude in dB and phase of one receptance entry on a log frequency axis.
//! - [`ModeShapePlot`]: one panel per mode.
//! - [`Canvas`] and [`ConfigurationDrawing`]: drawings of a system in model units.

pub(crate) mod axes;
pub mod builtin;
mod canvas;
mod config;
pub(crate) mod frequency;
mod geometry;
mod modes;
mod output;
mod time_history;

pub use canvas::{Canvas, Color, ShapeRef, MAX_SPRING_ZIGZAGS, MAX_TEXT_SIZE};

pub use config::{Arg, ConfigurationDrawing};
pub(crate) use config::{Drawing, DRAWING};
pub use frequency::{BodePlot, FrequencyResponsePlot};
pub use geometry::{centered_rectangle, spring, CenteredRectangle};
pub use modes::ModeShapePlot;
pub use output::{ImageFormat, DEFAULT_SIZE};
pub use time_history::TimeHistoryPlot;
