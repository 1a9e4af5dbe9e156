//! Mode-shape plots: one panel per mode.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{Error, Result};
use crate::linear::UndampedModes;
use crate::plot::axes::{self, title_font, AxisSpec, Curve, CURVE};
use crate::plot::output::{fail, picture_methods, Draw};

/// Mode shapes side by side, one panel per mode: each coordinate's share of the mode
/// (scaled so that the largest entry is +1) against the coordinate, from the first at
/// the bottom up, as a shear building's modes are drawn.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::plot::ModeShapePlot;
/// let shapes = vec![vec![0.7071, 1.0], vec![1.0, -0.7071]];
/// ModeShapePlot::new(shapes)?
///     .natural_frequencies(vec![0.765, 1.848])
///     .coordinate_names(vec!["x1".into(), "x2".into()])
///     .grounded(true)
///     .save(std::env::temp_dir().join("resonance-doc-modes.png"))?;
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ModeShapePlot {
    shapes: Vec<Vec<f64>>,
    natural: Vec<f64>,
    names: Vec<String>,
    grounded: bool,
    top_down: bool,
    title: Option<String>,
    size: (u32, u32),
}

const MODES: &str = "mode shape plot";

impl ModeShapePlot {
    /// The plot of `shapes`, one vector of coordinate values per mode, all the same length
    /// and finite, none all zero.
    pub fn new(shapes: Vec<Vec<f64>>) -> Result<Self> {
        let Some(n) = shapes.first().map(Vec::len) else {
            return Err(Error::PlotData {
                what: MODES,
                why: "no mode shapes were given; give one vector per mode".to_string(),
            });
        };
        for (j, shape) in shapes.iter().enumerate() {
            if shape.len() != n || n == 0 {
                return Err(Error::PlotData {
                    what: MODES,
                    why: format!(
                        "mode {} has {} but mode 1 has {n}; every mode needs one entry per coordinate",
                        j + 1,
                        crate::error::count(&shape.len(), "entry", "entries")
                    ),
                });
            }
            axes::check_finite(shape, |i| format!("entry {} of mode {}", i + 1, j + 1))?;
            if shape.iter().all(|v| *v == 0.0) {
                return Err(Error::PlotData {
                    what: MODES,
                    why: format!("mode {} is all zeros, which is not a mode shape", j + 1),
                });
            }
        }
        let m = shapes.len() as u32;
        Ok(Self {
            names: (1..=n).map(|i| format!("coordinate {i}")).collect(),
            shapes,
            natural: Vec::new(),
            grounded: false,
            top_down: false,
            title: None,
            size: ((260 * m + 120).clamp(600, 3000), 600),
        })
    }

    /// The plot of computed undamped modes, with their natural frequencies and the
    /// system's coordinate names (call [`grounded`](Self::grounded) for a chain fixed at
    /// its base, like the building).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::plot::ModeShapePlot;
    /// use resonance::prelude::*;
    /// let building = resonance::systems::four_story_building();
    /// ModeShapePlot::from_modes(&building.undamped_modes()?)?
    ///     .grounded(true)
    ///     .save(std::env::temp_dir().join("resonance-doc-building-modes.svg"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn from_modes(modes: &UndampedModes) -> Result<Self> {
        let shapes = modes
            .shapes()
            .column_iter()
            .map(|c| c.iter().copied().collect())
            .collect();
        Ok(Self::new(shapes)?
            .natural_frequencies(modes.frequencies().to_vec())
            .coordinate_names(modes.coordinates().to_vec()))
    }

    /// The modes' natural frequencies in rad/s, shown above each panel.
    pub fn natural_frequencies(mut self, frequencies: Vec<f64>) -> Self {
        self.natural = frequencies;
        self
    }

    /// The coordinate names for the vertical axis (default `coordinate 1`, ...).
    pub fn coordinate_names(mut self, names: Vec<String>) -> Self {
        self.names = names;
        self
    }

    /// Whether to start each shape at a fixed ground point of zero displacement below the
    /// first coordinate (a chain fixed at its base, like the building). Default false.
    pub fn grounded(mut self, grounded: bool) -> Self {
        self.grounded = grounded;
        self
    }

    /// Whether to draw the first coordinate at the top and the rest below it, as a
    /// hanging chain of pendulums is drawn (with [`grounded`](Self::grounded), the fixed
    /// pivot is at the top, labelled `pivot`). Default false: the first coordinate at the bottom, as a
    /// building's floors.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::plot::ModeShapePlot;
    /// // A double pendulum of equal masses and lengths: shapes (1, √2) and (1, -√2).
    /// let r = 2f64.sqrt();
    /// ModeShapePlot::new(vec![vec![1.0, r], vec![1.0, -r]])?
    ///     .coordinate_names(vec!["θ1".into(), "θ2".into()])
    ///     .grounded(true)
    ///     .top_down(true)
    ///     .save(std::env::temp_dir().join("resonance-doc-pendulum-modes.png"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn top_down(mut self, top_down: bool) -> Self {
        self.top_down = top_down;
        self
    }
}

picture_methods!(ModeShapePlot, builder);

impl UndampedModes {
    /// Plots the mode shapes to `path` (`.png` or `.svg`); use
    /// [`ModeShapePlot::from_modes`] to ground the chain, add a title or resize.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let building = resonance::systems::four_story_building();
    /// building
    ///     .undamped_modes()?
    ///     .plot(std::env::temp_dir().join("resonance-doc-modes-plot.png"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn plot(&self, path: impl AsRef<std::path::Path>) -> Result<()> {
        ModeShapePlot::from_modes(self)?.save(path)
    }
}

impl ModeShapePlot {
    /// The height in the panel of coordinate `i` (1-based; 0 is the ground): `i` from the
    /// bottom, or from the top when drawn top-down, within the same range.
    fn height(&self, i: usize) -> f64 {
        let n = self.shapes[0].len();
        match (self.top_down, self.grounded) {
            (false, _) => i as f64,
            (true, true) => (n - i) as f64,
            (true, false) => (n + 1 - i) as f64,
        }
    }
}

/// The shape divided by its entry of largest magnitude, so that entry is +1.
fn normalized(shape: &[f64]) -> Vec<f64> {
    let big = shape
        .iter()
        .copied()
        .fold(0.0f64, |b, v| if v.abs() > b.abs() { v } else { b });
    shape.iter().map(|v| v / big).collect()
}

impl Draw for ModeShapePlot {
    fn pixels(&self) -> (u32, u32) {
        self.size
    }

    fn check(&self) -> Result<()> {
        let n = self.shapes[0].len();
        if self.names.len() != n {
            return Err(Error::PlotData {
                what: MODES,
                why: format!(
                    "there {} for {}; give one name per coordinate",
                    match self.names.len() {
                        1 => "is 1 coordinate name".to_string(),
                        k => format!("are {k} coordinate names"),
                    },
                    crate::error::count(&n, "coordinate", "coordinates")
                ),
            });
        }
        Ok(())
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, bitmap: bool) -> Result<()> {
        let area = match &self.title {
            Some(t) => root
                .margin(8, 0, 0, 0)
                .titled(t, title_font())
                .map_err(fail)?,
            None => root.clone(),
        };
        let area = area.margin(5, 5, 10, 10);
        let m = self.shapes.len();
        let n = self.shapes[0].len();
        let (w, _) = area.dim_in_pixel();
        // The first panel carries the coordinate names: give it their width.
        let y_area = 100;
        let width = (w as i32 - y_area) / m as i32;
        let base = if self.grounded { 0.0 } else { 1.0 };
        let y_range = (base - 0.4, n as f64 + 0.4);
        let mut rest = area;
        let names = self.names.clone();
        for (j, shape) in self.shapes.iter().enumerate() {
            let (this, right) = if j + 1 == m {
                (rest.clone(), rest.clone())
            } else {
                rest.split_horizontally(width + if j == 0 { y_area } else { 0 })
            };
            rest = right;
            let shape = normalized(shape);
            let mut points: Vec<(f64, f64)> = Vec::new();
            if self.grounded {
                points.push((0.0, self.height(0)));
            }
            points.extend(
                shape
                    .iter()
                    .enumerate()
                    .map(|(i, &v)| (v, self.height(i + 1))),
            );
            let x = AxisSpec {
                bold: vec![-1.0, -0.5, 0.0, 0.5, 1.0],
                ..AxisSpec::linear((-1.25, 1.25), Some("Relative amplitude".to_string()))
            };
            let mut ticks: Vec<f64> = (1..=n).map(|i| self.height(i)).collect();
            if self.grounded {
                ticks.insert(0, self.height(0));
            }
            ticks.sort_by(f64::total_cmp);
            let y = AxisSpec {
                bold: ticks,
                labels: j == 0,
                ..AxisSpec::linear(y_range, None)
            };
            let caption = match self.natural.get(j) {
                Some(wn) => format!(
                    "Mode {}: {} rad/s ({} Hz)",
                    j + 1,
                    axes::short_number(*wn),
                    axes::short_number(wn / std::f64::consts::TAU)
                ),
                None => format!("Mode {}", j + 1),
            };
            let names = names.clone();
            let grounded = self.grounded;
            let top_down = self.top_down;
            let labelled = LabelledAxis {
                spec: y,
                names: move |v: f64| {
                    let level = v.round() as usize;
                    let i = match (top_down, grounded) {
                        (false, _) => level,
                        (true, true) => n - level,
                        (true, false) => n + 1 - level,
                    };
                    if grounded && i == 0 {
                        // A chain drawn top-down hangs from its pivot.
                        if top_down { "pivot" } else { "ground" }.to_string()
                    } else {
                        names.get(i.wrapping_sub(1)).cloned().unwrap_or_default()
                    }
                },
            };
            labelled.panel(
                &this,
                &x,
                &[Curve {
                    points,
                    color: CURVE,
                    markers: true,
                    label: None,
                }],
                &caption,
                bitmap,
            )?;
        }
        Ok(())
    }
}

/// A vertical axis whose ticks are named coordinates.
struct LabelledAxis<F: Fn(f64) -> String> {
    spec: AxisSpec,
    names: F,
}

impl<F: Fn(f64) -> String> LabelledAxis<F> {
    fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        x: &AxisSpec,
        curves: &[Curve],
        caption: &str,
        bitmap: bool,
    ) -> Result<()> {
        let y = &self.spec;
        // Captions cannot wrap: in narrow panels (four modes side by side) the font shrinks
        // so that a caption with both units stays inside its own panel.
        let label_area = if y.labels { 100 } else { 0 };
        let width = f64::from(area.dim_in_pixel().0.saturating_sub(label_area + 15));
        let chars = caption.chars().count().max(1) as f64;
        let caption_px = axes::DESC_PX.min(2.0 * width / chars).max(10.0);
        let mut chart = ChartBuilder::on(area)
            .margin_top(10)
            .margin_right(15)
            .caption(
                caption,
                (crate::plot::output::FONT, caption_px)
                    .into_font()
                    .color(&BLACK),
            )
            .x_label_area_size(60)
            .y_label_area_size(label_area)
            .build_cartesian_2d(x.ranged(), y.ranged())
            .map_err(fail)?;
        let xf = |v: &f64| axes::short_number(*v);
        let yf = |v: &f64| {
            if y.labels {
                (self.names)(*v)
            } else {
                String::new()
            }
        };
        let mut mesh = chart.configure_mesh();
        mesh.bold_line_style(RGBColor(215, 215, 215))
            .label_style(axes::label_font())
            .axis_desc_style(axes::desc_font())
            .x_label_formatter(&xf)
            .y_label_formatter(&yf);
        if let Some(d) = &x.desc {
            mesh.x_desc(d.as_str());
        }
        mesh.draw().map_err(fail)?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(0.0, y.range.0), (0.0, y.range.1)],
                BLACK.stroke_width(1),
            )))
            .map_err(fail)?;
        for curve in curves {
            axes::draw_curve(&mut chart, &curve.points, curve.color, 2.5, bitmap)?;
            chart
                .draw_series(
                    curve
                        .points
                        .iter()
                        .map(|&p| Circle::new(p, 6, curve.color.filled())),
                )
                .map_err(fail)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linear::LinearSystem;

    #[test]
    fn normalization_makes_the_largest_entry_one() {
        assert_eq!(normalized(&[0.5, -2.0, 1.0]), vec![-0.25, 1.0, -0.5]);
    }

    #[test]
    fn modes_plot_equals_the_plain_data_one() {
        let building = crate::systems::four_story_building();
        let modes = building.undamped_modes().unwrap();
        let shapes = (0..4)
            .map(|j| modes.shapes().column(j).iter().copied().collect())
            .collect();
        let plain = ModeShapePlot::new(shapes)
            .unwrap()
            .natural_frequencies(modes.frequencies().to_vec())
            .coordinate_names(vec!["x1".into(), "x2".into(), "x3".into(), "x4".into()])
            .grounded(true);
        let from = ModeShapePlot::from_modes(&modes).unwrap().grounded(true);
        assert_eq!(from, plain);
        assert_eq!(from.to_svg().unwrap(), plain.to_svg().unwrap());
        let path = std::path::Path::new("/tmp/resonance-test-modes.txt");
        assert_eq!(modes.plot(path).unwrap_err().to_string(), "cannot tell which picture format to write for '/tmp/resonance-test-modes.txt': the file name must end in .png (a bitmap) or .svg (a vector drawing)");
    }
}
