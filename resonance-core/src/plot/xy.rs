//! X-y plots: measured points with fitted curves over them, phase portraits, any curve
//! of one quantity against another, with markers and a legend of chosen labels.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{Error, Result};
use crate::measured::DampedSinusoidFit;
use crate::plot::axes::{self, AxisSpec, Curve, Layers, Points};
use crate::plot::output::{picture_methods, Draw, DEFAULT_SIZE};
use crate::trajectory::Trajectory;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeriesStyle {
    /// A line through the points, in order.
    Line,
    /// A marker at each point, no line (measured data).
    Markers,
    /// A line with a marker at each point.
    LineAndMarkers,
}

#[derive(Clone, Debug, PartialEq)]
struct Series {
    x: Vec<f64>,
    y: Vec<f64>,
    style: SeriesStyle,
    label: Option<String>,
}

/// A plot of series of y against x, each a line, markers or both, in its own colour,
/// with a legend of the labels given.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::plot::XyPlot;
/// let x: Vec<f64> = (0..20).map(|i| i as f64 * 0.5).collect();
/// let measured: Vec<f64> = x.iter().map(|x| 2.0 * x + 0.3 * (3.0 * x).sin()).collect();
/// let line: Vec<f64> = x.iter().map(|x| 2.0 * x).collect();
/// XyPlot::new()
///     .points(&x, &measured, "measured")
///     .line(&x, &line, "y = 2 x")
///     .x_label("Force [N]")
///     .y_label("Extension [mm]")
///     .save(std::env::temp_dir().join("resonance-doc-xy.png"))?;
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct XyPlot {
    series: Vec<Series>,
    x_label: Option<String>,
    y_label: Option<String>,
    title: Option<String>,
    size: (u32, u32),
}

impl Default for XyPlot {
    fn default() -> Self {
        Self::new()
    }
}

const XY: &str = "x-y plot";

/// Points of a line drawn at most; longer lines are thinned to every k-th point.
const MAX_LINE_POINTS: usize = 20_000;

impl XyPlot {
    /// An empty plot: add series with [`points`](Self::points), [`line`](Self::line) or
    /// [`series`](Self::series).
    pub fn new() -> Self {
        Self {
            series: Vec::new(),
            x_label: None,
            y_label: None,
            title: None,
            size: DEFAULT_SIZE,
        }
    }

    /// Adds `(x, y)` drawn as `style`, with the legend entry `label` (none if empty).
    /// The lengths must match and the values be finite, which saving checks.
    pub fn series(mut self, x: &[f64], y: &[f64], style: SeriesStyle, label: &str) -> Self {
        self.series.push(Series {
            x: x.to_vec(),
            y: y.to_vec(),
            style,
            label: (!label.is_empty()).then(|| label.to_string()),
        });
        self
    }

    /// Adds measured points, drawn as markers.
    pub fn points(self, x: &[f64], y: &[f64], label: &str) -> Self {
        self.series(x, y, SeriesStyle::Markers, label)
    }

    /// Adds a line through `(x, y)` in order.
    pub fn line(self, x: &[f64], y: &[f64], label: &str) -> Self {
        self.series(x, y, SeriesStyle::Line, label)
    }

    /// The horizontal axis label, with its unit (`Time [s]`).
    pub fn x_label(mut self, label: impl Into<String>) -> Self {
        self.x_label = Some(label.into());
        self
    }

    /// The vertical axis label, with its unit.
    pub fn y_label(mut self, label: impl Into<String>) -> Self {
        self.y_label = Some(label.into());
        self
    }
}

picture_methods!(XyPlot, builder);

impl Draw for XyPlot {
    fn pixels(&self) -> (u32, u32) {
        self.size
    }

    fn check(&self) -> Result<()> {
        if self.series.is_empty() {
            return Err(Error::PlotData {
                what: XY,
                why: "it has no series; add one with points(x, y, label) or line(x, y, label)"
                    .to_string(),
            });
        }
        for (k, s) in self.series.iter().enumerate() {
            let name = s
                .label
                .clone()
                .unwrap_or_else(|| format!("series {}", k + 1));
            if s.x.len() != s.y.len() || s.x.is_empty() {
                return Err(Error::PlotData {
                    what: XY,
                    why: format!(
                        "the series '{name}' has {} and {}; give one y for each x, at least one",
                        crate::error::count(&s.x.len(), "x value", "x values"),
                        crate::error::count(&s.y.len(), "y value", "y values")
                    ),
                });
            }
            axes::check_finite(&s.x, |i| format!("x value {i} of the series '{name}'"))?;
            axes::check_finite(&s.y, |i| format!("y value {i} of the series '{name}'"))?;
        }
        Ok(())
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, bitmap: bool) -> Result<()> {
        use crate::plot::output::fail;
        let area = match &self.title {
            Some(t) => root
                .margin(8, 0, 0, 0)
                .titled(t, axes::title_font())
                .map_err(fail)?,
            None => root.clone(),
        };
        let area = area.margin(10, 5, 10, 25);
        let xs = self.series.iter().flat_map(|s| s.x.iter().copied());
        let ys = self.series.iter().flat_map(|s| s.y.iter().copied());
        let x_range = axes::padded(axes::extent(xs).unwrap_or((0.0, 1.0)), 0.03);
        let y_range = axes::padded(axes::extent(ys).unwrap_or((0.0, 1.0)), 0.05);
        let mut curves = Vec::new();
        let mut points = Vec::new();
        for (k, s) in self.series.iter().enumerate() {
            let color = axes::PALETTE[k % axes::PALETTE.len()];
            let xy: Vec<(f64, f64)> = s.x.iter().copied().zip(s.y.iter().copied()).collect();
            match s.style {
                SeriesStyle::Markers => points.push(Points {
                    points: xy,
                    color,
                    label: s.label.clone(),
                }),
                SeriesStyle::Line | SeriesStyle::LineAndMarkers => {
                    let stride = xy.len().div_ceil(MAX_LINE_POINTS).max(1);
                    let mut thinned: Vec<(f64, f64)> = xy.iter().copied().step_by(stride).collect();
                    if let (Some(last), Some(kept)) = (xy.last(), thinned.last())
                        && last != kept
                    {
                        thinned.push(*last);
                    }
                    curves.push(Curve {
                        points: thinned,
                        color,
                        markers: s.style == SeriesStyle::LineAndMarkers,
                        label: s.label.clone(),
                    });
                }
            }
        }
        let x = AxisSpec::linear(x_range, self.x_label.clone());
        let y = AxisSpec::linear(y_range, self.y_label.clone());
        let layers = Layers {
            vlines: &[],
            curves: &curves,
            points: &points,
        };
        axes::panel_of(&area, &x, &y, &layers, None, bitmap)
    }
}

impl Trajectory {
    /// The phase portrait of a coordinate: `velocity` against `position` (two columns of
    /// this trajectory), the axes labelled with their units, with a marker at the start.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_constant("damping", 1.0)?;
    /// sys.set_coordinate("position", 0.1)?;
    /// let t = sys.free_response(5.0)?;
    /// t.phase_portrait("position", "velocity")?
    ///     .save(std::env::temp_dir().join("resonance-doc-phase.png"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn phase_portrait(&self, position: &str, velocity: &str) -> Result<XyPlot> {
        let (x, v) = (self.column(position)?, self.column(velocity)?);
        if x.is_empty() {
            return Err(Error::PlotData {
                what: "phase portrait",
                why: "the trajectory has no samples; compute a response first".to_string(),
            });
        }
        Ok(XyPlot::new()
            .line(x, v, "")
            .points(&x[..1], &v[..1], "start")
            .x_label(axes::with_unit(position, self.unit(position)?))
            .y_label(axes::with_unit(velocity, self.unit(velocity)?)))
    }
}

/// Points of the fitted curve in [`DampedSinusoidFit::plot`], at least.
const FIT_POINTS: usize = 2000;

impl DampedSinusoidFit {
    /// The measured `(time, signal)` as markers with this fitted curve over them, the
    /// legend giving ωn (rad/s and Hz) and ζ; label the vertical axis with
    /// [`y_label`](XyPlot::y_label).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::measured::fit_damped_sinusoid;
    /// let t: Vec<f64> = (0..300).map(|i| i as f64 / 50.0).collect();
    /// let x: Vec<f64> = t.iter().map(|t| (-0.2 * t).exp() * (4.0 * t).cos()).collect();
    /// fit_damped_sinusoid(&t, &x)?
    ///     .plot(&t, &x)
    ///     .y_label("Angle [rad]")
    ///     .save(std::env::temp_dir().join("resonance-doc-fit.png"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn plot(&self, time: &[f64], signal: &[f64]) -> XyPlot {
        let p = &self.parameters;
        let (start, end) = (
            time.first().copied().unwrap_or(p.start),
            time.last().copied().unwrap_or(p.start),
        );
        let n = FIT_POINTS.max(4 * time.len());
        let fine: Vec<f64> = (0..n)
            .map(|i| start + (end - start) * i as f64 / (n - 1) as f64)
            .collect();
        let fitted: Vec<f64> = fine.iter().map(|&t| p.value(t)).collect();
        let label = format!(
            "fit: ωₙ = {} rad/s ({} Hz), ζ = {}",
            axes::short_number(p.natural_frequency),
            axes::short_number(p.natural_frequency_hz()),
            axes::short_number(p.damping_ratio)
        );
        XyPlot::new()
            .points(time, signal, "measured")
            .line(&fine, &fitted, &label)
            .x_label("Time [s]")
    }
}
