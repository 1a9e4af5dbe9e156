//! The storage of named values: adding, changing, removing and giving units, with every
//! name checked once, when it is added.

use std::sync::Arc;

use resonance_sym::names;

use super::{Group, Slot};
use crate::error::{finite, Error, Result};

/// Added to an unknown name in a measurement: names resolve when the measurement is
/// added, so a measurement added later is unknown too.
const EARLIER_ONLY: &str = "; a measurement may read only constants, coordinates, speeds, time and measurements added before it";

/// A scalar function of resolved arguments, shareable between threads and clones.
pub type ScalarFn = Arc<dyn Fn(&[f64]) -> f64 + Send + Sync>;

/// A constant, coordinate or speed.
#[derive(Clone, Debug)]
pub(super) struct Named {
    pub(super) name: String,
    pub(super) value: f64,
    pub(super) unit: Option<String>,
}

/// A measurement: a function of earlier names, computed when read.
#[derive(Clone)]
pub(super) struct Measurement {
    pub(super) name: String,
    pub(super) unit: Option<String>,
    pub(super) slots: Vec<Slot>,
    pub(super) func: ScalarFn,
    /// Whether it depends, directly or through other measurements, on the state or time.
    pub(super) varies: bool,
}

/// The named quantities of a system, in insertion order within each group.
///
/// The name store of a [`Model`](crate::Model), read through
/// [`Model::parameters`](crate::Model::parameters); it changes only through the model (and
/// the system's methods `add_constant`, `set_constant`, `add_measurement`, ...), which keeps
/// every attached function's resolved slots right.
#[derive(Clone, Default)]
pub struct Parameters {
    pub(super) constants: Vec<Named>,
    pub(super) coordinates: Vec<Named>,
    pub(super) speeds: Vec<Named>,
    pub(super) measurements: Vec<Measurement>,
    max_coordinates: Option<usize>,
}

impl Parameters {
    /// Empty storage for a system with any number of coordinates.
    pub(crate) fn new() -> Self {
        Self::default()
    }

    /// Empty storage for a system of at most `n` coordinates (1 for single-DoF systems).
    /// Whether the store holds at most one coordinate (a single-DoF system).
    pub(crate) fn is_single_dof(&self) -> bool {
        self.max_coordinates == Some(1)
    }

    pub(crate) fn with_max_coordinates(n: usize) -> Self {
        Self {
            max_coordinates: Some(n),
            ..Self::default()
        }
    }

    /// The constants, coordinates or speeds.
    pub(super) fn list(&self, group: Group) -> &Vec<Named> {
        match group {
            Group::Constant => &self.constants,
            Group::Coordinate => &self.coordinates,
            Group::Speed => &self.speeds,
            Group::Measurement => unreachable!("measurements are stored separately"),
        }
    }

    pub(super) fn list_mut(&mut self, group: Group) -> &mut Vec<Named> {
        match group {
            Group::Constant => &mut self.constants,
            Group::Coordinate => &mut self.coordinates,
            Group::Speed => &mut self.speeds,
            Group::Measurement => unreachable!("measurements are stored separately"),
        }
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
            self.check_room(group, name)?;
        }
        self.list_mut(group).push(Named {
            name: name.to_string(),
            value,
            unit: None,
        });
        Ok(())
    }

    /// Whether one more entry of `group` (a coordinate, or a speed) may be added: a
    /// single-DoF store holds one of each.
    pub(crate) fn check_room(&self, group: Group, name: &str) -> Result<()> {
        let list = self.list(group);
        if let (Some(max), Some(existing)) = (self.max_coordinates, list.first())
            && list.len() >= max
        {
            return Err(Error::SecondCoordinate {
                what: group.word(),
                existing: existing.name.clone(),
                name: name.to_string(),
            });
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

    /// Measurement `i`: its name, argument slots and function (to copy it to another
    /// system with the same names).
    pub(crate) fn measurement_parts(&self, i: usize) -> (&str, &[Slot], &ScalarFn) {
        let m = &self.measurements[i];
        (&m.name, &m.slots, &m.func)
    }

    pub(crate) fn measurement_unit(&self, i: usize) -> Option<String> {
        self.measurements[i].unit.clone()
    }

    /// The states: every coordinate, then every speed, with their values.
    pub(crate) fn states(&self) -> Vec<(&str, f64)> {
        self.coordinates
            .iter()
            .chain(&self.speeds)
            .map(|n| (n.name.as_str(), n.value))
            .collect()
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
        let slots = self
            .resolve(&format!("the measurement '{name}'"), arguments)
            .map_err(|e| e.with_note(EARLIER_ONLY))?;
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
            if let Some((g, i)) = slot.group()
                && g == group
                && i > index
            {
                *slot = slot.with_index(i - 1);
            }
        };
        self.measurements
            .iter_mut()
            .flat_map(|m| m.slots.iter_mut())
            .for_each(shift);
        others.for_each(shift);
    }

    /// The current coordinate and speed values.
    pub fn state_values(&self) -> (Vec<f64>, Vec<f64>) {
        (
            self.coordinates.iter().map(|n| n.value).collect(),
            self.speeds.iter().map(|n| n.value).collect(),
        )
    }
}
