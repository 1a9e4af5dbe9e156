//! Looking names up: which group a name is in, reading values by name, and resolving
//! the argument names of an attached function to slots (with the closest name suggested
//! for a typo).

use super::{Group, Parameters, Slot};
use crate::error::{Error, Result};

/// The reader of a group's values, for messages.
fn reader(group: Group) -> &'static str {
    match group {
        Group::Constant => "constant()",
        Group::Coordinate => "coordinate()",
        Group::Speed => "speed()",
        Group::Measurement => "measurement()",
    }
}

impl Parameters {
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

    /// The value of `name` in `group`; a name of another group is refused naming its reader.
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
            Some((Group::Measurement, i)) => {
                let value = self.measure_now()[i];
                if !value.is_finite() {
                    return Err(Error::MeasurementNotFinite {
                        name: name.to_string(),
                        value,
                    });
                }
                Ok(value)
            }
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

    pub(super) fn unknown(&self, name: &str, context: &str, available: Vec<String>) -> Error {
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

    /// The measurement that reads `(group, index)`, if any.
    pub(crate) fn measurement_reading(&self, group: Group, index: usize) -> Option<&str> {
        self.measurements
            .iter()
            .find(|m| m.slots.iter().any(|s| s.group() == Some((group, index))))
            .map(|m| m.name.as_str())
    }
}
