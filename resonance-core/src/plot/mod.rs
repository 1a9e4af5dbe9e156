//! Pictures: time histories, frequency responses, mode shapes and configuration drawings.
//!
//! Two layers. The display list is always compiled and uses no rendering library, so
//! built-in systems and drawing functions never need a `cfg`:
//!
//! - [`Canvas`], its shapes ([`ShapeRef`] styles the last one) and [`Color`]: a drawing in
//!   model units; [`centered_rectangle`] and [`spring`] are the original's geometry.
//! - [`ConfigurationDrawing`] and [`Arg`]: the drawing role, one function per system
//!   drawing it from named values, for the current state or any time of a response.
//! - [`builtin`]: the drawings of the built-in systems.
//!
//! Rendering is the `plot` cargo feature (on by default). Every picture is drawn with
//! `plotters` into memory and written in one go, as PNG or SVG by the file extension, so a
//! failed plot never leaves a blank or half-written file. Text is rasterized in pure Rust
//! with the embedded DejaVu Sans font (Bitstream Vera licence,
//! `assets/fonts/LICENSE-DejaVu.txt`): no fontconfig or freetype is needed on any machine.
//! SVG files name the `sans-serif` family and let the viewer render the text. With the
//! feature:
//!
//! - `save`, `to_png` and `to_svg` on every picture, the [`Canvas`] included, and
//!   [`ImageFormat`].
//! - [`Trajectory::plot`](crate::Trajectory::plot) and
//!   [`plot_columns`](crate::Trajectory::plot_columns): stacked time histories
//!   ([`TimeHistoryPlot`]).
//! - [`FrequencyResponsePlot`]: amplitude and phase against forcing frequency;
//!   [`SingleDoFLinear::frequency_response_plot`](crate::SingleDoFLinear::frequency_response_plot)
//!   builds the original's default one.
//! - [`BodePlot`]: magnitude in dB and phase of one receptance entry on a log frequency axis.
//! - [`ModeShapePlot`]: one panel per mode.
//! - [`XyPlot`]: measured points and fitted curves, phase portraits
//!   ([`Trajectory::phase_portrait`](crate::Trajectory::phase_portrait)), any y against x.
//! - [`animation`], animations: [`ConfigurationAnimation`]
//!   ([`ConfigurationDrawing::animate_configuration`]) and [`PhasorAnimation`] as animated
//!   GIFs or self-contained HTML players; [`Phasor`] itself needs no feature.
//! - With the `evcxr` feature, `evcxr_display` on every picture and animation, so they
//!   show inline in a Rust Jupyter kernel.

// Without the feature the links above name items that are not compiled.
#![cfg_attr(not(feature = "plot"), allow(rustdoc::broken_intra_doc_links))]

// The display list: always compiled.
pub mod animation;
mod arg;
pub mod builtin;
mod canvas;
mod drawing;
mod geometry;

// Rendering: the `plot` feature.
#[cfg(feature = "plot")]
pub(crate) mod axes;
#[cfg(feature = "plot")]
mod canvas_render;
#[cfg(feature = "plot")]
mod clip;
#[cfg(all(feature = "plot", any(feature = "evcxr", test)))]
mod evcxr;
#[cfg(feature = "plot")]
pub(crate) mod frequency;
#[cfg(feature = "plot")]
mod modes;
#[cfg(feature = "plot")]
mod output;
#[cfg(feature = "plot")]
mod time_history;
#[cfg(feature = "plot")]
mod xy;

pub use animation::Phasor;
#[cfg(feature = "plot")]
pub use animation::{AnimationFormat, ConfigurationAnimation, PhasorAnimation};
pub use arg::Arg;
pub use canvas::{Canvas, Color, ShapeRef, MAX_SPRING_ZIGZAGS, MAX_TEXT_SIZE};
pub use drawing::{ConfigurationDrawing, RESPONSE_COLUMNS};
pub(crate) use drawing::{Drawing, DRAWING};
pub use geometry::{centered_rectangle, spring, CenteredRectangle};

#[cfg(feature = "plot")]
pub use frequency::{BodePlot, FrequencyResponsePlot, FrequencyUnit};
#[cfg(feature = "plot")]
pub use modes::ModeShapePlot;
#[cfg(feature = "plot")]
pub use output::{ImageFormat, DEFAULT_SIZE};
#[cfg(feature = "plot")]
pub use time_history::TimeHistoryPlot;
#[cfg(feature = "plot")]
pub use xy::{SeriesStyle, XyPlot};
