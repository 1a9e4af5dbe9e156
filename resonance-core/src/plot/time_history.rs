//! Time histories: stacked panels of trajectory columns against time.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{Error, Result};
use crate::nonlinear::EventRecord;
use crate::plot::axes::{self, title_font, AxisSpec, Curve, VLine, CURVE};
use crate::plot::output::{picture_methods, Draw};
use crate::trajectory::Trajectory;

/// Stacked time histories of trajectory columns, sharing the time axis, each panel
/// labelled with the column name and unit.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut sys = resonance::systems::mass_spring_damper();
/// sys.set_coordinate("position", 0.1)?;
/// let trajectory = sys.free_response(2.0)?;
/// let dir = std::env::temp_dir();
/// trajectory.plot(dir.join("resonance-doc-all.png"))?; // every column
/// trajectory.plot_columns(dir.join("resonance-doc-x.svg"), &["position"])?;
/// trajectory
///     .time_history(&["position", "velocity"])?
///     .title("Free response")
///     .size(800, 500)
///     .save(dir.join("resonance-doc-xv.png"))?;
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct TimeHistoryPlot<'a> {
    trajectory: &'a Trajectory,
    columns: Vec<usize>,
    title: Option<String>,
    overlay: bool,
    size: (u32, u32),
    labels: Vec<(String, String)>,
    y_label: Option<String>,
    marks: Vec<(f64, Option<String>)>,
}

/// Pixels per panel in the default height.
const PANEL_HEIGHT: u32 = 170;
/// The fewest pixels a stacked panel is drawn in; more panels than fit are refused.
const MIN_PANEL_HEIGHT: i32 = 20;

impl<'a> TimeHistoryPlot<'a> {
    /// The plot of `columns` of `trajectory`, in that order; the columns must exist and
    /// hold finite values.
    pub fn new(trajectory: &'a Trajectory, columns: &[&str]) -> Result<Self> {
        if columns.is_empty() {
            return Err(Error::NoColumnsToPlot);
        }
        if trajectory.is_empty() {
            return Err(Error::PlotData {
                what: "time history",
                why: "the trajectory has no samples; compute a response first".to_string(),
            });
        }
        let names = trajectory.column_names();
        let mut indices = Vec::with_capacity(columns.len());
        for &name in columns {
            let values = trajectory.column(name)?;
            let time = trajectory.time();
            axes::check_finite(values, |i| {
                format!("the value of column '{name}' at t = {} s", time[i])
            })?;
            indices.push(names.iter().position(|n| *n == name).unwrap_or(0));
        }
        axes::check_finite(trajectory.time(), |i| format!("sample time {i}"))?;
        let n = columns.len() as u32;
        Ok(Self {
            trajectory,
            columns: indices,
            title: None,
            overlay: false,
            size: (1000, (PANEL_HEIGHT * n + 110).clamp(420, 2400)),
            labels: Vec::new(),
            y_label: None,
            marks: Vec::new(),
        })
    }

    /// A title above the panels.
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = Some(title.into());
        self
    }

    /// Draws every column in one panel, each in its own colour with a legend, instead of
    /// stacking them (as pandas' `plot()` does); the default height is then 500.
    pub fn overlay(mut self, overlay: bool) -> Self {
        if overlay && !self.overlay && self.size.0 == 1000 {
            self.size.1 = 500;
        }
        self.overlay = overlay;
        self
    }

    /// The legend entry of `column` in an [`overlay`](Self::overlay) plot, instead of
    /// its name (`"measured"`, `"model"`), and the vertical axis label of its panel when
    /// stacked (write the unit in it: `"seat acceleration [m/s²]"`); the column must be
    /// one of the plotted ones.
    pub fn label(mut self, column: &str, label: impl Into<String>) -> Self {
        self.labels.push((column.to_string(), label.into()));
        self
    }

    /// The vertical axis label of an [`overlay`](Self::overlay) plot, with its unit
    /// (`"angle [deg]"`), instead of the one made from the columns' names and units: a
    /// shared unit is named once, differing units go into the legend.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_coordinate("position", 0.1)?;
    /// let trajectory = sys.free_response(2.0)?;
    /// trajectory
    ///     .time_history(&["position"])?
    ///     .overlay(true)
    ///     .y_label("block position [m]")
    ///     .save(std::env::temp_dir().join("resonance-doc-ylabel.png"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn y_label(mut self, label: impl Into<String>) -> Self {
        self.y_label = Some(label.into());
        self
    }

    /// The label chosen for `column` with [`label`](Self::label), the last one given.
    fn chosen_label(&self, column: &str) -> Option<&str> {
        (self.labels.iter().rev())
            .find(|(c, _)| c == column)
            .map(|(_, label)| label.as_str())
    }

    /// Marks the time `t` (seconds) with a vertical line across every panel, labelled
    /// `label` at the foot of the first panel (none if empty).
    pub fn mark_time(mut self, t: f64, label: &str) -> Self {
        self.marks
            .push((t, (!label.is_empty()).then(|| label.to_string())));
        self
    }

    /// Marks the times of logged events (see `NonLinearSystem::events`): where a run
    /// stopped, a ball bounced or friction stuck. Each event name is labelled at its
    /// first occurrence.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut ball = SingleDoFNonLinearSystem::new();
    /// ball.add_constant("g", 9.81)?;
    /// ball.add_coordinate_with_speed("h", 1.0, "v", 0.0)?;
    /// ball.set_equations(by_name(["v", "g"], |[v, g]| [v, -g]))?;
    /// let bounce = EventAction::reflect("v", 0.8);
    /// ball.add_event("bounce", by_name(["h"], |[h]| h), Crossing::Falling, bounce)?;
    /// let t = ball.free_response(2.0)?;
    /// t.time_history(&["h", "v"])?
    ///     .events(ball.events())
    ///     .save(std::env::temp_dir().join("resonance-doc-events.png"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn events(mut self, events: &[EventRecord]) -> Self {
        let mut named: Vec<&str> = Vec::new();
        for e in events {
            let first = !named.contains(&e.name.as_str());
            if first {
                named.push(&e.name);
            }
            let label = first.then(|| format!("{} at {} s", e.name, axes::short_number(e.time)));
            self.marks.push((e.time, label));
        }
        self
    }

    /// The marks as vertical lines, the labelled ones first (labels stack upwards in
    /// that order); `labels` false leaves the labels out.
    fn vlines(&self, labels: bool) -> Vec<VLine> {
        let mut lines: Vec<VLine> = self
            .marks
            .iter()
            .filter(|(_, l)| l.is_some())
            .map(|(t, l)| VLine {
                x: *t,
                label: if labels { l.clone() } else { None },
            })
            .collect();
        lines.extend(
            self.marks
                .iter()
                .filter(|(_, l)| l.is_none())
                .map(|(t, _)| VLine { x: *t, label: None }),
        );
        lines
    }

    /// Sets the picture size in pixels (width, height), each from 100 to 10000. The
    /// default is 1000 wide and 170 per panel (at least 420, at most 2400) high.
    pub fn size(mut self, width: u32, height: u32) -> Self {
        self.size = (width, height);
        self
    }
}

picture_methods!(TimeHistoryPlot<'_>);

impl TimeHistoryPlot<'_> {
    fn draw_overlay<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        t_range: (f64, f64),
        bitmap: bool,
    ) -> Result<()> {
        let time = self.trajectory.time();
        let (w, _) = area.dim_in_pixel();
        let columns: Vec<_> = self
            .columns
            .iter()
            .map(|&c| &self.trajectory.columns()[c])
            .collect();
        let all = columns.iter().flat_map(|c| c.values.iter().copied());
        let y_range = axes::padded(axes::extent(all).unwrap_or((0.0, 1.0)), 0.05);
        // One unit for all: name it on the axis; otherwise each legend entry has its own.
        let first_unit = columns[0].unit.as_deref();
        let shared = columns.iter().all(|c| c.unit.as_deref() == first_unit);
        let y_desc = if let Some(chosen) = &self.y_label {
            chosen.clone()
        } else if shared && columns.len() <= 4 {
            let names: Vec<&str> = columns.iter().map(|c| c.name.as_str()).collect();
            axes::with_unit(&names.join(", "), first_unit)
        } else if shared {
            axes::with_unit("value", first_unit)
        } else {
            String::new()
        };
        let curves: Vec<Curve> = columns
            .iter()
            .enumerate()
            .map(|(i, c)| Curve {
                points: axes::decimate(time, &c.values, (w as usize).max(100)),
                color: axes::PALETTE[i % axes::PALETTE.len()],
                markers: time.len() == 1, // a lone sample shows as a dot
                label: Some(match self.chosen_label(&c.name) {
                    Some(chosen) => chosen.to_string(),
                    None if shared => c.name.clone(),
                    None => axes::with_unit(&c.name, c.unit.as_deref()),
                }),
            })
            .collect();
        let x = AxisSpec::linear(t_range, Some("Time [s]".to_string()));
        let y = AxisSpec::linear(y_range, (!y_desc.is_empty()).then_some(y_desc));
        axes::panel(area, &x, &y, &curves, &self.vlines(true), None, bitmap)
    }
}

impl Draw for TimeHistoryPlot<'_> {
    fn pixels(&self) -> (u32, u32) {
        self.size
    }

    fn check(&self) -> Result<()> {
        let names: Vec<String> = self
            .columns
            .iter()
            .map(|&c| self.trajectory.columns()[c].name.clone())
            .collect();
        for (column, _) in &self.labels {
            if !names.contains(column) {
                return Err(Error::UnknownColumn {
                    name: column.clone(),
                    suggestion: resonance_sym::names::closest(
                        column,
                        names.iter().map(String::as_str),
                    )
                    .map(str::to_string),
                    available: names,
                });
            }
        }
        for (t, _) in &self.marks {
            crate::error::finite(|| "a marked time".to_string(), *t)?;
        }
        Ok(())
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, bitmap: bool) -> Result<()> {
        use crate::plot::output::fail;
        let time = self.trajectory.time();
        // Marked times after the last sample (where a run stopped) widen the axis.
        let marked = self.marks.iter().map(|(t, _)| *t);
        let t_range = axes::padded(
            axes::extent(time.iter().copied().chain(marked)).unwrap_or((0.0, 1.0)),
            0.0,
        );
        let area = match &self.title {
            Some(t) => root
                .margin(8, 0, 0, 0)
                .titled(t, title_font())
                .map_err(fail)?,
            None => root.clone(),
        };
        let area = area.margin(10, 5, 10, 25);
        if self.overlay {
            return self.draw_overlay(&area, t_range, bitmap);
        }
        let count = self.columns.len();
        // The last panel also holds the time labels: give it their height.
        let (w, h) = area.dim_in_pixel();
        let x_area = 60;
        let panel = (h as i32 - x_area) / count as i32;
        if panel < MIN_PANEL_HEIGHT {
            return Err(Error::PlotData {
                what: "time history",
                why: format!(
                    "{count} stacked panels do not fit in a picture {} pixels high (each needs at least {MIN_PANEL_HEIGHT}); plot fewer columns with plot_columns, draw them in one panel with overlay(true), or make the picture taller with size(width, height), up to 10000 pixels",
                    self.size.1
                ),
            });
        }
        let mut rest = area;
        let buckets = (w as usize).max(100);
        for (p, &c) in self.columns.iter().enumerate() {
            let last = p + 1 == count;
            let (this, below) = if last {
                (rest.clone(), rest.clone())
            } else {
                rest.split_vertically(panel)
            };
            rest = below;
            let column = &self.trajectory.columns()[c];
            let y_range = axes::padded(
                axes::extent(column.values.iter().copied()).unwrap_or((0.0, 1.0)),
                0.05,
            );
            let label = match self.chosen_label(&column.name) {
                Some(chosen) => chosen.to_string(),
                None => axes::with_unit(&column.name, column.unit.as_deref()),
            };
            let x = AxisSpec::linear(t_range, Some("Time [s]".to_string()));
            let x = if last { x } else { x.unlabelled() };
            let y = AxisSpec {
                bold: axes::nice_ticks(y_range, 5),
                ..AxisSpec::linear(y_range, Some(label))
            };
            let curve = Curve {
                points: axes::decimate(time, &column.values, buckets),
                color: CURVE,
                markers: time.len() == 1,
                label: None,
            };
            axes::panel(&this, &x, &y, &[curve], &self.vlines(p == 0), None, bitmap)?;
        }
        Ok(())
    }
}

impl Trajectory {
    /// Plots every column against time, stacked, to `path` (`.png` or `.svg`).
    pub fn plot(&self, path: impl AsRef<Path>) -> Result<()> {
        let names = self.column_names();
        TimeHistoryPlot::new(self, &names)?.save(path)
    }

    /// Plots the named columns against time, stacked in that order, to `path`.
    pub fn plot_columns(&self, path: impl AsRef<Path>, columns: &[&str]) -> Result<()> {
        TimeHistoryPlot::new(self, columns)?.save(path)
    }

    /// The time-history plot of the named columns, to style before saving.
    pub fn time_history(&self, columns: &[&str]) -> Result<TimeHistoryPlot<'_>> {
        TimeHistoryPlot::new(self, columns)
    }
}
