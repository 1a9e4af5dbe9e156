//! The named quantities of a system: constants, coordinates, speeds and measurements.
//!
//! Values live in plain vectors indexed by position. A function attached to a system
//! names its arguments once; they are resolved here to [`Slot`]s at that moment, so an
//! evaluation only copies numbers from known positions and never looks a name up.

use std::sync::Arc;

use resonance_sym::names;

use crate::error::{finite, Error, Result};

/// The four kinds of named quantity a system holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Group {
    /// A parameter that does not change during a simulation (mass, stiffness, ...).
    Constant,
    /// A generalized coordinate (a position or an angle).
    Coordinate,
    /// The time derivative of the coordinate at the same position.
    Speed,
    /// A named function of the other quantities and `time`.
    Measurement,
}

impl Group {
    /// The word used in messages.
    pub fn word(self) -> &'static str {
        match self {
            Group::Constant => "constant",
            Group::Coordinate => "coordinate",
            Group::Speed => "speed",
            Group::Measurement => "measurement",
        }
    }
}

/// Where an argument of an attached function comes from: resolved once, read many times.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// The constant at this position.
    Constant(usize),
    /// The coordinate at this position.
    Coordinate(usize),
    /// The speed at this position.
    Speed(usize),
    /// The measurement at this position.
    Measurement(usize),
    /// The simulation time.
    Time,
}

impl Slot {
    /// The group and position, or `None` for `time`.
    pub fn group(self) -> Option<(Group, usize)> {
        match self {
            Slot::Constant(i) => Some((Group::Constant, i)),
            Slot::Coordinate(i) => Some((Group::Coordinate, i)),
            Slot::Speed(i) => Some((Group::Speed, i)),
            Slot::Measurement(i) => Some((Group::Measurement, i)),
            Slot::Time => None,
        }
    }

    fn with_index(self, i: usize) -> Slot {
        match self {
            Slot::Constant(_) => Slot::Constant(i),
            Slot::Coordinate(_) => Slot::Coordinate(i),
            Slot::Speed(_) => Slot::Speed(i),
            Slot::Measurement(_) => Slot::Measurement(i),
            Slot::Time => Slot::Time,
        }
    }
}

/// A scalar function of resolved arguments, shareable between threads and clones.
pub type ScalarFn = Arc<dyn Fn(&[f64]) -> f64 + Send + Sync>;

#[derive(Clone, Debug)]
struct Named {
    name: String,
    value: f64,
    unit: Option<String>,
}

#[derive(Clone)]
struct Measurement {
    name: String,
    unit: Option<String>,
    slots: Vec<Slot>,
    func: ScalarFn,
    /// Whether it depends, directly or through other measurements, on the state or time.
    varies: bool,
}

/// The reader of a group's values, for messages.
fn reader(group: Group) -> &'static str {
    match group {
        Group::Constant => "constant()",
        Group::Coordinate => "coordinate()",
        Group::Speed => "speed()",
        Group::Measurement => "measurement()",
    }
}

/// The values of the time-varying quantities at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Frame<'a> {
    /// The time in seconds.
    pub time: f64,
    /// The coordinates, in order.
    pub coordinates: &'a [f64],
    /// The speeds, in order.
    pub speeds: &'a [f64],
    /// The measurements computed so far, in order.
    pub measurements: &'a [f64],
}

/// The argument list of one function with its constants filled in once (per run), so
/// that evaluating it at an instant copies only the values that vary. Built by
/// [`Parameters::arguments`]; rebuild it when a constant changes.
#[derive(Clone, Debug, Default)]
pub(crate) struct Arguments {
    values: Vec<f64>,
    /// Positions in `values` that take the frame's values, and from where.
    varying: Vec<(usize, Slot)>,
}

impl Arguments {
    /// The arguments at `frame`, as [`Parameters::gather`] would give them.
    #[inline]
    pub(crate) fn at(&mut self, frame: &Frame<'_>) -> &[f64] {
        for &(k, slot) in &self.varying {
            self.values[k] = match slot {
                // Filled in by `Parameters::arguments`, never listed here.
                Slot::Constant(_) => continue,
                Slot::Coordinate(i) => frame.coordinates[i],
                Slot::Speed(i) => frame.speeds[i],
                Slot::Measurement(i) => frame.measurements[i],
                Slot::Time => frame.time,
            };
        }
        &self.values
    }
}

/// Every measurement's [`Arguments`], in order.
#[derive(Clone, Debug, Default)]
pub(crate) struct Measurer(Vec<Arguments>);

/// The named quantities of a system, in insertion order within each group.
///
/// The name store of a [`Model`](crate::Model), read through
/// [`Model::parameters`](crate::Model::parameters); it changes only through the model (and
/// the system's methods `add_constant`, `set_constant`, `add_measurement`, ...), which keeps
/// every attached function's resolved slots right.
#[derive(Clone, Default)]
pub struct Parameters {
    constants: Vec<Named>,
    coordinates: Vec<Named>,
    speeds: Vec<Named>,
    measurements: Vec<Measurement>,
    max_coordinates: Option<usize>,
}

impl Parameters {
    /// Empty storage for a system with any number of coordinates.
    pub(crate) fn new() -> Self {
        Self::default()
    }

    /// Empty storage for a system of at most `n` coordinates (1 for single-DoF systems).
    pub(crate) fn with_max_coordinates(n: usize) -> Self {
        Self {
            max_coordinates: Some(n),
            ..Self::default()
        }
    }

    fn list(&self, group: Group) -> &Vec<Named> {
        match group {
            Group::Constant => &self.constants,
            Group::Coordinate => &self.coordinates,
            Group::Speed => &self.speeds,
            Group::Measurement => unreachable!("measurements are stored separately"),
        }
    }

    fn list_mut(&mut self, group: Group) -> &mut Vec<Named> {
        match group {
            Group::Constant => &mut self.constants,
            Group::Coordinate => &mut self.coordinates,
            Group::Speed => &mut self.speeds,
            Group::Measurement => unreachable!("measurements are stored separately"),
        }
    }

    /// Which group `name` belongs to, and its position there.
    pub fn find(&self, name: &str) -> Option<(Group, usize)> {
        for group in [Group::Constant, Group::Coordinate, Group::Speed] {
            if let Some(i) = self.list(group).iter().position(|n| n.name == name) {
                return Some((group, i));
            }
        }
        self.measurements
            .iter()
            .position(|m| m.name == name)
            .map(|i| (Group::Measurement, i))
    }

    /// Adds `name` to `group` (a constant, coordinate or speed); an existing name is refused.
    pub(crate) fn add(&mut self, group: Group, name: &str, value: f64) -> Result<()> {
        if let Some((g, _)) = self.find(name) {
            return Err(Error::NameTaken {
                name: name.to_string(),
                existing: g.word(),
            });
        }
        names::check_name(name, group.word())?;
        finite(|| format!("{} '{name}'", group.word()), value)?;
        if group != Group::Constant {
            if let (Some(max), Some(existing)) = (self.max_coordinates, self.list(group).first()) {
                if self.list(group).len() >= max {
                    return Err(Error::SecondCoordinate {
                        what: group.word(),
                        existing: existing.name.clone(),
                        name: name.to_string(),
                    });
                }
            }
        }
        self.list_mut(group).push(Named {
            name: name.to_string(),
            value,
            unit: None,
        });
        Ok(())
    }

    /// Whether one more coordinate (with its speed) may be added.
    pub(crate) fn check_room(&self, name: &str) -> Result<()> {
        if let (Some(max), Some(existing)) = (self.max_coordinates, self.coordinates.first()) {
            if self.coordinates.len() >= max {
                return Err(Error::SecondCoordinate {
                    what: "coordinate",
                    existing: existing.name.clone(),
                    name: name.to_string(),
                });
            }
        }
        Ok(())
    }

    /// Changes the value of the existing `name` of `group`; an unknown name is refused
    /// with the group's names and the closest one.
    pub(crate) fn change(&mut self, group: Group, name: &str, value: f64) -> Result<()> {
        match self.find(name) {
            Some((g, i)) if g == group => {
                self.list_mut(group)[i].value =
                    finite(|| format!("{} '{name}'", group.word()), value)?;
                Ok(())
            }
            Some((g, _)) => Err(Error::SetterGroup {
                name: name.to_string(),
                group: g.word(),
                wanted: group.word(),
                setter: match g {
                    Group::Constant => "set_constant",
                    Group::Coordinate => "set_coordinate",
                    Group::Speed => "set_speed",
                    Group::Measurement => {
                        "the constants, coordinates and speeds it reads (a measurement is computed)"
                    }
                },
            }),
            None => {
                let available: Vec<String> = self.names(group).map(str::to_string).collect();
                let suggestion =
                    names::closest(name, available.iter().map(String::as_str)).map(str::to_string);
                Err(Error::NothingToSet {
                    name: name.to_string(),
                    group: group.word(),
                    suggestion,
                    available,
                    adder: if group == Group::Constant {
                        "add_constant"
                    } else {
                        "add_coordinate_with_speed"
                    },
                })
            }
        }
    }

    /// The value at a constant, coordinate or speed slot.
    pub(crate) fn value_at(&self, slot: Slot) -> Result<f64> {
        // Values are those of the current state, at time 0 (as measurements are).
        let Some((group, i)) = slot.group() else {
            return Ok(0.0);
        };
        if group == Group::Measurement {
            let count = self.measurements.len();
            return self.measure_now().get(i).copied().ok_or(Error::NoSuchSlot {
                what: group.word(),
                index: i,
                count,
            });
        }
        let list = self.list(group);
        list.get(i).map(|n| n.value).ok_or(Error::NoSuchSlot {
            what: group.word(),
            index: i,
            count: list.len(),
        })
    }

    /// Sets the value at a constant, coordinate or speed slot (checked finite).
    pub(crate) fn set_value_at(&mut self, slot: Slot, value: f64) -> Result<()> {
        let (group, i) = slot.group().ok_or(Error::NotSettable { what: "time" })?;
        if group == Group::Measurement {
            return Err(Error::NotSettable {
                what: "a measurement",
            });
        }
        let count = self.list(group).len();
        let Some(entry) = self.list_mut(group).get_mut(i) else {
            return Err(Error::NoSuchSlot {
                what: group.word(),
                index: i,
                count,
            });
        };
        entry.value = finite(|| format!("{} '{}'", group.word(), entry.name), value)?;
        Ok(())
    }

    /// Gives `name` a unit such as `"kg"` or `"rad"`, shown when printing and in trajectories.
    pub(crate) fn set_unit(&mut self, name: &str, unit: &str) -> Result<()> {
        let unit = Some(unit.to_string());
        match self.find(name) {
            Some((Group::Measurement, i)) => self.measurements[i].unit = unit,
            Some((g, i)) => self.list_mut(g)[i].unit = unit,
            None => return Err(self.unknown(name, "set_unit", self.all_names())),
        }
        Ok(())
    }

    /// The unit of `name`: its own, or for a speed its coordinate's per second.
    pub fn unit(&self, name: &str) -> Result<Option<String>> {
        match self.find(name) {
            Some((Group::Measurement, i)) => Ok(self.measurements[i].unit.clone()),
            Some((Group::Speed, i)) => Ok(self.speed_unit(i)),
            Some((g, i)) => Ok(self.list(g)[i].unit.clone()),
            None => Err(self.unknown(name, "unit", self.all_names())),
        }
    }

    pub(crate) fn coordinate_unit(&self, i: usize) -> Option<String> {
        self.coordinates.get(i).and_then(|c| c.unit.clone())
    }

    pub(crate) fn speed_unit(&self, i: usize) -> Option<String> {
        let own = self.speeds.get(i).and_then(|s| s.unit.clone());
        own.or_else(|| self.coordinate_unit(i).map(|u| format!("{u}/s")))
    }

    pub(crate) fn acceleration_unit(&self, i: usize) -> Option<String> {
        self.coordinate_unit(i).map(|u| format!("{u}/s^2"))
    }

    pub(crate) fn measurement_unit(&self, i: usize) -> Option<String> {
        self.measurements[i].unit.clone()
    }

    fn get(&self, group: Group, name: &str) -> Result<f64> {
        match self.find(name) {
            Some((g, i)) if g == group => Ok(self.list(g)[i].value),
            Some((g, _)) => Err(Error::ReaderGroup {
                name: name.to_string(),
                group: g.word(),
                wanted: group.word(),
                reader: reader(g),
            }),
            None => Err(self.unknown(
                name,
                &format!("the {}s", group.word()),
                self.names(group).map(str::to_string).collect(),
            )),
        }
    }

    /// The value of constant `name`.
    pub fn constant(&self, name: &str) -> Result<f64> {
        self.get(Group::Constant, name)
    }

    /// The current (initial) value of coordinate `name`.
    pub fn coordinate(&self, name: &str) -> Result<f64> {
        self.get(Group::Coordinate, name)
    }

    /// The current (initial) value of speed `name`.
    pub fn speed(&self, name: &str) -> Result<f64> {
        self.get(Group::Speed, name)
    }

    /// The value of measurement `name`, computed afresh at the current state and `time = 0`.
    pub fn measurement(&self, name: &str) -> Result<f64> {
        match self.find(name) {
            Some((Group::Measurement, i)) => Ok(self.measure_now()[i]),
            Some((g, _)) => Err(Error::ReaderGroup {
                name: name.to_string(),
                group: g.word(),
                wanted: "measurement",
                reader: reader(g),
            }),
            None => Err(self.unknown(
                name,
                "the measurements",
                self.names(Group::Measurement).map(str::to_string).collect(),
            )),
        }
    }

    /// The names of one group, in order.
    pub fn names(&self, group: Group) -> Box<dyn Iterator<Item = &str> + '_> {
        match group {
            Group::Measurement => Box::new(self.measurements.iter().map(|m| m.name.as_str())),
            g => Box::new(self.list(g).iter().map(|n| n.name.as_str())),
        }
    }

    /// The values of one group, in order (measurements computed afresh).
    pub fn values(&self, group: Group) -> Vec<f64> {
        match group {
            Group::Measurement => self.measure_now(),
            g => self.list(g).iter().map(|n| n.value).collect(),
        }
    }

    /// How many names a group holds.
    pub fn count(&self, group: Group) -> usize {
        match group {
            Group::Measurement => self.measurements.len(),
            g => self.list(g).len(),
        }
    }

    /// The states: every coordinate, then every speed, with their values.
    pub(crate) fn states(&self) -> Vec<(&str, f64)> {
        self.coordinates
            .iter()
            .chain(&self.speeds)
            .map(|n| (n.name.as_str(), n.value))
            .collect()
    }

    pub(crate) fn all_names(&self) -> Vec<String> {
        [
            Group::Constant,
            Group::Coordinate,
            Group::Speed,
            Group::Measurement,
        ]
        .into_iter()
        .flat_map(|g| self.names(g).map(str::to_string).collect::<Vec<_>>())
        .collect()
    }

    fn unknown(&self, name: &str, context: &str, available: Vec<String>) -> Error {
        Error::unknown_name(name, context, available)
    }

    /// Resolves argument names to slots for the function called `context`.
    ///
    /// `time` is accepted in any case, as the original does.
    pub fn resolve(&self, context: &str, arguments: &[&str]) -> Result<Vec<Slot>> {
        arguments
            .iter()
            .map(|&name| {
                if name.eq_ignore_ascii_case("time") {
                    return Ok(Slot::Time);
                }
                match self.find(name) {
                    Some((Group::Constant, i)) => Ok(Slot::Constant(i)),
                    Some((Group::Coordinate, i)) => Ok(Slot::Coordinate(i)),
                    Some((Group::Speed, i)) => Ok(Slot::Speed(i)),
                    Some((Group::Measurement, i)) => Ok(Slot::Measurement(i)),
                    None => {
                        let mut available = self.all_names();
                        available.push("time".to_string());
                        Err(self.unknown(name, context, available))
                    }
                }
            })
            .collect()
    }

    /// Whether a slot's value can change during a simulation.
    pub fn varies(&self, slot: Slot) -> bool {
        match slot {
            Slot::Constant(_) => false,
            Slot::Measurement(i) => self.measurements[i].varies,
            _ => true,
        }
    }

    /// Whether a slot depends, directly or through measurements, on a coordinate or a
    /// speed (time and constants alone do not count), as forcing functions must not.
    pub fn reads_state(&self, slot: Slot) -> bool {
        match slot {
            Slot::Coordinate(_) | Slot::Speed(_) => true,
            // Measurements read only earlier measurements, so this recursion ends.
            Slot::Measurement(i) => self.measurements[i]
                .slots
                .iter()
                .any(|&s| self.reads_state(s)),
            Slot::Constant(_) | Slot::Time => false,
        }
    }

    /// Adds measurement `name`, a function of the named `arguments`.
    #[cfg(test)]
    pub(crate) fn add_measurement<const N: usize, F>(
        &mut self,
        name: &str,
        arguments: [&str; N],
        f: F,
    ) -> Result<()>
    where
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        let func: ScalarFn = Arc::new(move |args: &[f64]| {
            let mut a = [0.0; N];
            a.copy_from_slice(args);
            f(a)
        });
        self.add_measurement_function(name, &arguments, func)
    }

    /// Adds measurement `name`, a function of the named `arguments` known only at run
    /// time (a measurement given as an expression).
    pub(crate) fn add_measurement_function(
        &mut self,
        name: &str,
        arguments: &[&str],
        func: ScalarFn,
    ) -> Result<()> {
        if let Some((g, _)) = self.find(name) {
            return Err(Error::NameTaken {
                name: name.to_string(),
                existing: g.word(),
            });
        }
        names::check_name(name, "measurement")?;
        if arguments.contains(&name) {
            return Err(Error::MeasurementCycle {
                name: name.to_string(),
            });
        }
        let slots = self.resolve(&format!("the measurement '{name}'"), arguments)?;
        let varies = slots.iter().any(|&s| self.varies(s));
        self.measurements.push(Measurement {
            name: name.to_string(),
            unit: None,
            slots,
            func,
            varies,
        });
        Ok(())
    }

    /// The measurement that reads `(group, index)`, if any.
    pub(crate) fn measurement_reading(&self, group: Group, index: usize) -> Option<&str> {
        self.measurements
            .iter()
            .find(|m| m.slots.iter().any(|s| s.group() == Some((group, index))))
            .map(|m| m.name.as_str())
    }

    /// Removes entry `index` of `group` and moves every later slot of that group (in the
    /// measurements and in `others`) one place down.
    pub(crate) fn remove_at<'s>(
        &mut self,
        group: Group,
        index: usize,
        others: impl Iterator<Item = &'s mut Slot>,
    ) {
        match group {
            Group::Measurement => {
                self.measurements.remove(index);
            }
            g => {
                self.list_mut(g).remove(index);
            }
        }
        let shift = |slot: &mut Slot| {
            if let Some((g, i)) = slot.group() {
                if g == group && i > index {
                    *slot = slot.with_index(i - 1);
                }
            }
        };
        self.measurements
            .iter_mut()
            .flat_map(|m| m.slots.iter_mut())
            .for_each(shift);
        others.for_each(shift);
    }

    /// Copies the values of `slots` at `frame` into `out` (cleared first).
    pub fn gather(&self, slots: &[Slot], frame: &Frame<'_>, out: &mut Vec<f64>) {
        out.clear();
        out.extend(slots.iter().map(|&slot| match slot {
            Slot::Constant(i) => self.constants[i].value,
            Slot::Coordinate(i) => frame.coordinates[i],
            Slot::Speed(i) => frame.speeds[i],
            Slot::Measurement(i) => frame.measurements[i],
            Slot::Time => frame.time,
        }));
    }

    /// The arguments of `slots` with the constants filled in now, for evaluating one
    /// function at many instants (see [`Arguments`]).
    pub(crate) fn arguments(&self, slots: &[Slot]) -> Arguments {
        let mut values = Vec::with_capacity(slots.len());
        let mut varying = Vec::new();
        for (k, &slot) in slots.iter().enumerate() {
            match slot {
                Slot::Constant(i) => values.push(self.constants[i].value),
                other => {
                    values.push(0.0);
                    varying.push((k, other));
                }
            }
        }
        Arguments { values, varying }
    }

    /// Every measurement's [`Arguments`], for [`Parameters::measure_with`].
    pub(crate) fn measurer(&self) -> Measurer {
        Measurer(
            self.measurements
                .iter()
                .map(|m| self.arguments(&m.slots))
                .collect(),
        )
    }

    /// [`Parameters::measure`] with arguments prepared by [`Parameters::measurer`] (with
    /// the current constants): the same values, without re-gathering the constants.
    pub(crate) fn measure_with(
        &self,
        measurer: &mut Measurer,
        time: f64,
        coordinates: &[f64],
        speeds: &[f64],
        out: &mut [f64],
    ) {
        for (i, (m, args)) in self.measurements.iter().zip(&mut measurer.0).enumerate() {
            let (done, rest) = out.split_at_mut(i);
            let frame = Frame {
                time,
                coordinates,
                speeds,
                measurements: done,
            };
            rest[0] = (m.func)(args.at(&frame));
        }
    }

    /// The current coordinate and speed values.
    pub fn state_values(&self) -> (Vec<f64>, Vec<f64>) {
        (
            self.coordinates.iter().map(|n| n.value).collect(),
            self.speeds.iter().map(|n| n.value).collect(),
        )
    }

    fn measure_now(&self) -> Vec<f64> {
        let (q, u) = self.state_values();
        let mut out = vec![0.0; self.measurements.len()];
        self.measure(0.0, &q, &u, &mut out, &mut Vec::new());
        out
    }

    /// Computes every measurement at one instant into `out`, in order.
    ///
    /// Measurements read only names that existed when they were added, so insertion order
    /// is an evaluation order.
    pub fn measure(
        &self,
        time: f64,
        coordinates: &[f64],
        speeds: &[f64],
        out: &mut [f64],
        scratch: &mut Vec<f64>,
    ) {
        for (i, m) in self.measurements.iter().enumerate() {
            let frame = Frame {
                time,
                coordinates,
                speeds,
                measurements: &out[..i],
            };
            self.gather(&m.slots, &frame, scratch);
            out[i] = (m.func)(scratch);
        }
    }

    /// Lines `name = value [unit]` of one group, as the printed system shows them.
    pub(crate) fn display_lines(&self, group: Group) -> Vec<String> {
        let unit = |u: Option<String>| u.map(|u| format!(" [{u}]")).unwrap_or_default();
        match group {
            Group::Measurement => {
                let values = self.measure_now();
                self.measurements
                    .iter()
                    .zip(values)
                    .map(|(m, v)| format!("{} = {v:.5}{}", m.name, unit(m.unit.clone())))
                    .collect()
            }
            Group::Speed => self
                .speeds
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let coordinate = self.coordinates.get(i).map_or("?", |c| c.name.as_str());
                    format!(
                        "{} = d({coordinate})/dt = {:.5}{}",
                        s.name,
                        s.value,
                        unit(self.speed_unit(i))
                    )
                })
                .collect(),
            g => self
                .list(g)
                .iter()
                .map(|n| format!("{} = {:.5}{}", n.name, n.value, unit(n.unit.clone())))
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The prepared arguments give what `gather` and `measure` give, at any instant, and
    /// take a changed constant only when prepared again.
    #[test]
    fn prepared_arguments_match_gathering() -> Result<()> {
        let mut p = Parameters::new();
        p.add(Group::Constant, "k", 3.0)?;
        p.add(Group::Coordinate, "x", 0.5)?;
        p.add(Group::Speed, "v", -2.0)?;
        p.add_measurement("spring", ["k", "x"], |[k, x]| -k * x)?;
        p.add_measurement("power", ["spring", "v", "time"], |[f, v, t]| f * v + t)?;
        let slots = p.resolve("a test", &["v", "k", "time", "spring", "x", "k"])?;
        let mut args = p.arguments(&slots);
        let mut measurer = p.measurer();
        let (mut gathered, mut scratch) = (Vec::new(), Vec::new());
        for (t, x, v) in [(0.0, 0.5, -2.0), (1.5, -0.25, 4.0)] {
            let (mut m1, mut m2) = ([0.0; 2], [0.0; 2]);
            p.measure(t, &[x], &[v], &mut m1, &mut scratch);
            p.measure_with(&mut measurer, t, &[x], &[v], &mut m2);
            assert_eq!(m1, m2);
            assert_eq!(m1, [-3.0 * x, -3.0 * x * v + t]);
            let frame = Frame {
                time: t,
                coordinates: &[x],
                speeds: &[v],
                measurements: &m1,
            };
            p.gather(&slots, &frame, &mut gathered);
            assert_eq!(args.at(&frame), gathered.as_slice());
        }
        p.change(Group::Constant, "k", 5.0)?;
        let frame = Frame {
            time: 0.0,
            coordinates: &[1.0],
            speeds: &[0.0],
            measurements: &[0.0, 0.0],
        };
        assert_eq!(args.at(&frame)[1], 3.0);
        assert_eq!(p.arguments(&slots).at(&frame)[1], 5.0);
        Ok(())
    }
}
