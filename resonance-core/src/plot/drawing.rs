//! The drawing role: one function per system draws it from named values, for the current
//! state or any sample of a response. It fills a [`Canvas`] (the display list) and needs no
//! rendering; only `plot_configuration` and `plot_configuration_at` render, with the `plot`
//! feature.

#[cfg(feature = "plot")]
use std::path::Path;
use std::sync::Arc;

use crate::error::{Error, Result};
use crate::model::{Attached, ByName, Model, Role};
use crate::parameters::{Group, Parameters, Slot};
use crate::plot::arg::Arg;
use crate::plot::canvas::Canvas;
use crate::system::System;
use crate::trajectory::Trajectory;

/// How messages name the drawing function.
pub(crate) const DRAWING: &str = "configuration drawing function";

/// Which part of a name's series an argument reads: its value now, its history or its
/// future.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Now,
    Hist,
    Futr,
}

type DrawFn = Arc<dyn Fn(&[Arg<'_>], &mut Canvas) + Send + Sync>;

/// Response columns a drawing may read although they are not names of the system: the
/// base motion of base-excited systems (the quarter car's is `road_height`) and the
/// forcing. They read the drawn trajectory's column, and 0 where it has none (the current
/// state, or a response without that input), so one drawing shows a base at rest or
/// moving.
pub const RESPONSE_COLUMNS: [&str; 3] = ["displacing_function", "forcing_function", "road_height"];

/// A system's drawing function and its argument kinds (its slots are kept beside it in
/// the model, so they follow removals like every other function's).
#[derive(Clone)]
pub(crate) struct Drawing {
    kinds: Vec<Kind>,
    /// For each argument, the response column it reads instead of its slot.
    columns: Vec<Option<&'static str>>,
    func: DrawFn,
}

type Resolved = (Vec<Slot>, Vec<Kind>, Vec<Option<&'static str>>);

fn resolve(p: &Parameters, arguments: &[String]) -> Result<Resolved> {
    let context = format!("the {DRAWING}");
    let mut slots = Vec::with_capacity(arguments.len());
    let mut kinds = Vec::with_capacity(arguments.len());
    let mut columns = Vec::with_capacity(arguments.len());
    for name in arguments {
        let name = name.as_str();
        let (base, kind, suffix) = if let Some(b) = name.strip_suffix("__hist") {
            (b, Kind::Hist, "__hist")
        } else if let Some(b) = name.strip_suffix("__futr") {
            (b, Kind::Futr, "__futr")
        } else {
            (name, Kind::Now, "")
        };
        let column = RESPONSE_COLUMNS.iter().find(|c| **c == base).copied();
        match p.resolve(&context, &[base]) {
            Ok(s) => {
                slots.push(s[0]);
                columns.push(None);
            }
            // The slot is a placeholder: the value comes from the trajectory's column.
            Err(_) if column.is_some() => {
                slots.push(Slot::Time);
                columns.push(column);
            }
            Err(Error::UnknownName {
                context,
                suggestion,
                available,
                note,
                ..
            }) => {
                return Err(Error::UnknownName {
                    name: name.to_string(),
                    context,
                    suggestion: suggestion.map(|s| format!("{s}{suffix}")),
                    available,
                    note,
                })
            }
            Err(e) => return Err(e),
        }
        kinds.push(kind);
    }
    Ok((slots, kinds, columns))
}

/// Where the values of a drawing come from.
pub(crate) enum Source<'t> {
    /// The system's current constants, coordinates, speeds and measurements, at time 0.
    Now,
    /// Sample `index` of a trajectory.
    Sample(&'t Trajectory, usize),
    /// A trajectory at a time between its samples (an animation frame): values linearly
    /// interpolated; `__hist` is the samples before the time and the interpolated value,
    /// `__futr` the interpolated value and the samples after it.
    #[cfg_attr(not(feature = "plot"), allow(dead_code))]
    At(&'t Trajectory, f64),
}

/// Where `time` falls in the sample times `t` (increasing, `time` within them): the exact
/// sample, or the sample after it with the weight of that sample in the interpolation.
pub(crate) fn locate(t: &[f64], time: f64) -> Result<usize, (usize, f64)> {
    let after = t.partition_point(|&s| s < time).min(t.len() - 1);
    let slack = 1e-9 * (t[t.len() - 1] - t[0]).abs().max(1e-300);
    if (t[after] - time).abs() <= slack {
        Ok(after)
    } else if after > 0 && (time - t[after - 1]).abs() <= slack {
        Ok(after - 1)
    } else if after == 0 {
        Ok(0)
    } else {
        Err((after, (time - t[after - 1]) / (t[after] - t[after - 1])))
    }
}

fn name_of(p: &Parameters, group: Group, i: usize) -> String {
    p.names(group).nth(i).unwrap_or_default().to_string()
}

/// Each argument's column of `trajectory` (a constant as its one value in `constants`).
fn columns<'t>(
    p: &Parameters,
    constants: &'t [f64],
    slots: &[Slot],
    response_columns: &[Option<&'static str>],
    trajectory: &'t Trajectory,
    zeros: &'t [f64],
) -> Result<Vec<&'t [f64]>> {
    slots
        .iter()
        .zip(response_columns)
        .map(|(&s, column)| {
            // A response column the trajectory lacks (no base motion in this run) reads 0.
            if let Some(column) = column {
                return Ok(trajectory.column(column).unwrap_or(zeros));
            }
            Ok(match s {
                Slot::Constant(i) => std::slice::from_ref(&constants[i]),
                Slot::Time => trajectory.time(),
                Slot::Coordinate(i) => trajectory.column(&name_of(p, Group::Coordinate, i))?,
                Slot::Speed(i) => trajectory.column(&name_of(p, Group::Speed, i))?,
                Slot::Measurement(i) => trajectory.column(&name_of(p, Group::Measurement, i))?,
            })
        })
        .collect()
}

pub(crate) fn draw(model: &Model, source: Source<'_>) -> Result<Canvas> {
    let Some(Attached {
        role: Role::Drawing(drawing),
        slots,
        ..
    }) = model.find(|r| matches!(r, Role::Drawing(_)))
    else {
        return Err(Error::NoConfigurationDrawing);
    };
    let p = model.parameters();
    let constants = p.values(Group::Constant);
    let mut canvas = Canvas::new();
    match source {
        Source::Now => {
            let (q, u) = p.state_values();
            let m = p.values(Group::Measurement);
            let values: Vec<f64> = slots
                .iter()
                .zip(&drawing.columns)
                .map(|(&s, column)| match s {
                    _ if column.is_some() => 0.0,
                    Slot::Constant(i) => constants[i],
                    Slot::Coordinate(i) => q[i],
                    Slot::Speed(i) => u[i],
                    Slot::Measurement(i) => m[i],
                    Slot::Time => 0.0,
                })
                .collect();
            let args: Vec<Arg<'_>> = values
                .iter()
                .map(|v| Arg {
                    value: *v,
                    values: std::slice::from_ref(v),
                })
                .collect();
            (drawing.func)(&args, &mut canvas);
        }
        Source::At(trajectory, time) => {
            let (after, w) = match locate(trajectory.time(), time) {
                Ok(k) => return draw(model, Source::Sample(trajectory, k)),
                Err(between) => between,
            };
            let zeros = vec![0.0; trajectory.len()];
            let series = columns(p, &constants, slots, &drawing.columns, trajectory, &zeros)?;
            // The interpolated value, and the series it ends or starts, owned per argument.
            let parts: Vec<(f64, Vec<f64>)> = series
                .iter()
                .zip(&drawing.kinds)
                .map(|(column, kind)| {
                    if column.len() == 1 {
                        return (column[0], Vec::new());
                    }
                    let v = column[after - 1] + w * (column[after] - column[after - 1]);
                    let values = match kind {
                        Kind::Now => vec![v],
                        Kind::Hist => column[..after].iter().copied().chain([v]).collect(),
                        Kind::Futr => [v]
                            .into_iter()
                            .chain(column[after..].iter().copied())
                            .collect(),
                    };
                    (v, values)
                })
                .collect();
            let args: Vec<Arg<'_>> = parts
                .iter()
                .zip(&series)
                .map(|((value, values), column)| Arg {
                    value: *value,
                    values: if column.len() == 1 { column } else { values },
                })
                .collect();
            (drawing.func)(&args, &mut canvas);
        }
        Source::Sample(trajectory, k) => {
            let zeros = vec![0.0; trajectory.len()];
            let series = columns(p, &constants, slots, &drawing.columns, trajectory, &zeros)?;
            let args: Vec<Arg<'_>> = series
                .iter()
                .zip(&drawing.kinds)
                .map(|(column, kind)| {
                    // A constant is a one-value series: every kind reads its value.
                    let k = if column.len() == 1 { 0 } else { k };
                    let values = match kind {
                        Kind::Now => &column[k..=k],
                        Kind::Hist => &column[..=k],
                        Kind::Futr => &column[k..],
                    };
                    Arg {
                        value: column[k],
                        values,
                    }
                })
                .collect();
            (drawing.func)(&args, &mut canvas);
        }
    }
    Ok(canvas)
}

/// The sample of `trajectory` nearest to `time`, refusing times outside it.
fn sample_at(trajectory: &Trajectory, time: f64) -> Result<usize> {
    let t = trajectory.time();
    let (Some(&start), Some(&end)) = (t.first(), t.last()) else {
        return Err(Error::NoTrajectory);
    };
    let slack = 1e-9 * (end - start).abs().max(1.0);
    if !(time >= start - slack && time <= end + slack) {
        return Err(Error::TimeOutsideTrajectory { time, start, end });
    }
    let after = t.partition_point(|&s| s < time).min(t.len() - 1);
    if after > 0 && (time - t[after - 1]) <= (t[after] - time) {
        Ok(after - 1)
    } else {
        Ok(after)
    }
}

/// Configuration drawings for every system: attach one function that draws the system
/// from named values, then render the current state or any time of the latest response.
///
/// The same function draws every frame of an animation, so there is no separate update
/// function: it draws from scratch each time.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// use resonance::plot::{Color, ConfigurationDrawing};
///
/// let mut sys = resonance::systems::mass_spring_damper();
/// sys.set_configuration_drawing(drawing_by_name(["position", "time"], |[x, t], canvas| {
///     canvas.ground((-1.0, -0.5), (2.0, -0.5), 0.1);
///     canvas.spring((-1.0, 0.0), (x - 0.5, 0.0), 0.25, 10);
///     canvas.rectangle((*x, 0.0), 1.0, 1.0, 0.0).fill(Color::LIGHT_GRAY);
///     canvas.text((-1.0, 0.8), format!("t = {:.2} s", *t));
///     canvas.xlim(-1.2, 2.0).ylim(-0.7, 1.2);
/// }))?;
/// assert!(format!("{sys}").contains("Configuration plot function defined: True"));
/// let path = std::env::temp_dir().join("resonance-doc-configuration.png");
/// # #[cfg(feature = "plot")] // rendering; the drawing itself needs no feature
/// sys.plot_configuration(&path)?;
/// # Ok::<(), resonance::Error>(())
/// ```
pub trait ConfigurationDrawing: System {
    /// Attaches the drawing function `f`, called with the named `arguments` (constants,
    /// coordinates, speeds, measurements, `time`, the [`RESPONSE_COLUMNS`], and `X__hist` /
    /// `X__futr` series of any of those) and a fresh [`Canvas`]. Names are resolved now, once; an unknown name is
    /// refused with the closest one suggested. Replaces an earlier drawing.
    fn set_configuration_drawing<const N: usize, F>(&mut self, f: ByName<N, F>) -> Result<()>
    where
        Self: Sized,
        F: for<'a> Fn([Arg<'a>; N], &mut Canvas) + Send + Sync + 'static,
    {
        let (arguments, f) = f.into_parts();
        let model = self.model_mut();
        let (slots, kinds, columns) = resolve(model.parameters(), &arguments)?;
        let drawing = Drawing {
            kinds,
            columns,
            func: Arc::new(move |args: &[Arg<'_>], canvas: &mut Canvas| {
                let a: [Arg<'_>; N] = std::array::from_fn(|i| args[i]);
                f(a, canvas)
            }),
        };
        let is_drawing = |r: &Role| matches!(r, Role::Drawing(_));
        model.attach(Attached::new(Role::Drawing(drawing), slots), is_drawing);
        Ok(())
    }

    /// The drawing of the current state: the constants, the coordinates' and speeds'
    /// current (initial) values, the measurements computed from them, and `time = 0`; a
    /// `__hist` or `__futr` argument is the one current value.
    fn configuration_drawing(&self) -> Result<Canvas> {
        draw(self.model(), Source::Now)
    }

    /// The drawing at `time` of the latest response (the nearest sample), with `__hist`
    /// and `__futr` series from that trajectory. Constants are the current ones.
    fn configuration_drawing_at(&self, time: f64) -> Result<Canvas> {
        let trajectory = self.result().ok_or(Error::NoTrajectory)?;
        let k = sample_at(&trajectory, time)?;
        draw(self.model(), Source::Sample(&trajectory, k))
    }

    /// The drawing of sample `index` of `trajectory` (a response of this system).
    fn configuration_drawing_of(&self, trajectory: &Trajectory, index: usize) -> Result<Canvas> {
        if index >= trajectory.len() {
            return Err(Error::PlotData {
                what: "configuration drawing",
                why: format!(
                    "the trajectory has {}, numbered from 0, so there is no sample {index}",
                    crate::error::count(&trajectory.len(), "sample", "samples")
                ),
            });
        }
        draw(self.model(), Source::Sample(trajectory, index))
    }

    /// Renders [`configuration_drawing`](ConfigurationDrawing::configuration_drawing) to
    /// `path` (`.png` or `.svg`).
    #[cfg(feature = "plot")]
    fn plot_configuration(&self, path: impl AsRef<Path>) -> Result<()>
    where
        Self: Sized,
    {
        self.configuration_drawing()?.save(path)
    }

    /// An animation of the drawing over `trajectory` (a response of this system) at
    /// `fps` frames per second, to save as an animated GIF or an HTML player; see
    /// [`ConfigurationAnimation`](crate::plot::ConfigurationAnimation). Every frame is
    /// drawn now, so a drawing that fails for some state is refused here, naming the frame.
    #[cfg(feature = "plot")]
    fn animate_configuration(
        &self,
        trajectory: &Trajectory,
        fps: f64,
    ) -> Result<crate::plot::ConfigurationAnimation> {
        crate::plot::ConfigurationAnimation::new(self.model(), trajectory, fps)
    }

    /// Renders the drawing at `time` of the latest response to `path`.
    #[cfg(feature = "plot")]
    fn plot_configuration_at(&self, path: impl AsRef<Path>, time: f64) -> Result<()>
    where
        Self: Sized,
    {
        self.configuration_drawing_at(time)?.save(path)
    }
}

impl<S: System + ?Sized> ConfigurationDrawing for S {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_sample() {
        let t = Trajectory::new(vec![0.0, 0.1, 0.2, 0.3]);
        assert_eq!(sample_at(&t, 0.0).unwrap(), 0);
        assert_eq!(sample_at(&t, 0.14).unwrap(), 1);
        assert_eq!(sample_at(&t, 0.16).unwrap(), 2);
        assert_eq!(sample_at(&t, 0.3).unwrap(), 3);
        assert_eq!(
            sample_at(&t, 0.5).unwrap_err().to_string(),
            "the time 0.5 s is outside the trajectory, which runs from 0 s to 0.3 s; pick a time in that span"
        );
        assert!(sample_at(&t, f64::NAN).is_err());
    }
}
