//! Trajectories: sampled time histories with named, unit-carrying columns.

use resonance_sym::names;

use crate::error::{Error, Result};
use crate::table::Table;

/// One named column of a trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// The column name (`x`, `x_acc`, `v`, a measurement, `forcing_function`, ...).
    pub name: String,
    /// Its unit, when known (`m`, `m/s`, `m/s^2`, ...).
    pub unit: Option<String>,
    /// One value per sample time.
    pub values: Vec<f64>,
}

/// A response sampled on a time grid: the time index and columns in the order
/// `x1, x1_acc, x2, x2_acc, ..., v1, v2, ..., measurements..., forcing columns...`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::{Table, Trajectory};
/// let mut t = Trajectory::new(vec![0.0, 0.5, 1.0]);
/// t.push_column("x", Some("m"), vec![1.0, 0.5, 0.25]).unwrap();
/// assert_eq!(t.column("x").unwrap()[2], 0.25);
/// assert_eq!(t.to_csv_string().unwrap(), "time,x\n0,1\n0.5,0.5\n1,0.25\n");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    time: Vec<f64>,
    columns: Vec<Column>,
}

impl Trajectory {
    /// An empty table on these sample times (in seconds).
    pub fn new(time: Vec<f64>) -> Self {
        Self {
            time,
            columns: Vec::new(),
        }
    }

    /// The sample times in seconds.
    pub fn time(&self) -> &[f64] {
        &self.time
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// The columns, in order.
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// The column names, in order.
    pub fn column_names(&self) -> Vec<&str> {
        self.columns.iter().map(|c| c.name.as_str()).collect()
    }

    fn find(&self, name: &str) -> Result<&Column> {
        self.columns.iter().find(|c| c.name == name).ok_or_else(|| {
            let available: Vec<String> = self.columns.iter().map(|c| c.name.clone()).collect();
            Error::UnknownColumn {
                name: name.to_string(),
                suggestion: names::closest(name, available.iter().map(String::as_str))
                    .map(str::to_string),
                available,
            }
        })
    }

    /// The values of column `name`.
    pub fn column(&self, name: &str) -> Result<&[f64]> {
        self.find(name).map(|c| c.values.as_slice())
    }

    /// The unit of column `name`, if known.
    pub fn unit(&self, name: &str) -> Result<Option<&str>> {
        self.find(name).map(|c| c.unit.as_deref())
    }

    /// Appends a column; its length must match the time index and its name be new.
    pub fn push_column(&mut self, name: &str, unit: Option<&str>, values: Vec<f64>) -> Result<()> {
        if name.eq_ignore_ascii_case("time") {
            return Err(Error::TimeColumn {
                name: name.to_string(),
            });
        }
        if self.columns.iter().any(|c| c.name == name) {
            return Err(Error::ColumnTaken {
                name: name.to_string(),
            });
        }
        if values.len() != self.time.len() {
            return Err(Error::ColumnLength {
                name: name.to_string(),
                got: values.len(),
                expected: self.time.len(),
            });
        }
        self.columns.push(Column {
            name: name.to_string(),
            unit: unit.map(str::to_string),
            values,
        });
        Ok(())
    }

    /// The samples with `start <= time <= end`, every column kept. Bounds that are not
    /// numbers, or an end before the start, are refused.
    pub fn between(&self, start: f64, end: f64) -> Result<Trajectory> {
        if start.is_nan() || end.is_nan() || end < start {
            return Err(Error::BadTimeSpan { start, end });
        }
        let first = self.time.partition_point(|&t| t < start);
        let last = self.time.partition_point(|&t| t <= end).max(first);
        Ok(Trajectory {
            time: self.time[first..last].to_vec(),
            columns: self
                .columns
                .iter()
                .map(|c| Column {
                    values: c.values[first..last].to_vec(),
                    ..c.clone()
                })
                .collect(),
        })
    }
}

impl Trajectory {
    /// Sets the unit of column `name` (`None` for none): for data read from a file
    /// whose header gave no units.
    pub fn set_unit(&mut self, name: &str, unit: Option<&str>) -> Result<()> {
        self.find(name)?;
        if let Some(c) = self.columns.iter_mut().find(|c| c.name == name) {
            c.unit = unit.map(str::to_string);
        }
        Ok(())
    }

    /// The value of column `name` at time `t` (seconds), linearly interpolated between
    /// the samples around it (the sample's own value at a sample time); a time outside
    /// the trajectory's span is refused.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_coordinate("position", 0.1)?;
    /// let t = sys.free_response(5.0)?; // x = 0.1 cos(10 t)
    /// assert_eq!(t.value_at("position", 1.0)?, t.column("position")?[100]);
    /// // Linear interpolation is within dt² max|x''| / 8 = 1.25e-4 m of the curve.
    /// assert!((t.value_at("position", 1.005)? - 0.1 * 10.05f64.cos()).abs() < 1.25e-4);
    /// assert!(t.value_at("position", 6.0).is_err());
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn value_at(&self, name: &str, t: f64) -> Result<f64> {
        let values = &self.find(name)?.values;
        let time = &self.time;
        let (Some(&start), Some(&end)) = (time.first(), time.last()) else {
            return Err(Error::NoTrajectory);
        };
        if !(t >= start && t <= end) {
            return Err(Error::TimeOutsideTrajectory {
                time: t,
                start,
                end,
            });
        }
        let i = time.partition_point(|&s| s < t);
        if time[i] == t {
            return Ok(values[i]);
        }
        let (t0, t1) = (time[i - 1], time[i]);
        let w = (t - t0) / (t1 - t0);
        Ok(values[i - 1] + w * (values[i] - values[i - 1]))
    }

    /// The largest magnitude of column `name`, `max |x|`.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::Trajectory;
    /// let mut t = Trajectory::new(vec![0.0, 0.5, 1.0]);
    /// t.push_column("x", Some("m"), vec![0.2, -0.7, 0.4])?;
    /// assert_eq!(t.max_abs("x")?, 0.7);
    /// assert_eq!(t.time_of_max_abs("x")?, 0.5);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn max_abs(&self, name: &str) -> Result<f64> {
        let i = self.index_of_max_abs(name)?;
        Ok(self.find(name)?.values[i].abs())
    }

    /// The time (seconds) of the largest magnitude of column `name` (the first, if several
    /// tie).
    pub fn time_of_max_abs(&self, name: &str) -> Result<f64> {
        Ok(self.time[self.index_of_max_abs(name)?])
    }

    fn index_of_max_abs(&self, name: &str) -> Result<usize> {
        let values = &self.find(name)?.values;
        (0..values.len())
            .reduce(|b, i| {
                if values[i].abs() > values[b].abs() {
                    i
                } else {
                    b
                }
            })
            .ok_or(Error::NoTrajectory)
    }
}

/// Rows shown at each end of a long printed trajectory.
const PRINTED_ENDS: usize = 5;

/// A table like pandas prints: the time and every column with its unit, the first and
/// last five rows of a long trajectory, and its size.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::Trajectory;
/// let mut t = Trajectory::new(vec![0.0, 0.01, 0.02]);
/// t.push_column("x", Some("m"), vec![0.1, 0.0995, 4.5e-19])?;
/// assert_eq!(
///     t.to_string(),
///     "time [s]     x [m]\n    0.00  0.100000\n    0.01  0.099500\n    0.02         0\n[3 rows x 1 column]\n"
/// );
/// # Ok::<(), resonance::Error>(())
/// ```
impl std::fmt::Display for Trajectory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use crate::printed::{decimals_for, fixed, largest, write_columns};
        let n = self.time.len();
        let shown: Vec<usize> = if n > 2 * PRINTED_ENDS {
            (0..PRINTED_ENDS).chain(n - PRINTED_ENDS..n).collect()
        } else {
            (0..n).collect()
        };
        let mut headers = vec!["time [s]".to_string()];
        headers.extend(self.columns.iter().map(|c| match &c.unit {
            Some(u) => format!("{} [{u}]", c.name),
            None => c.name.clone(),
        }));
        // Times with the fewest decimals (at most 9) that print every shown one exactly.
        let time_decimals: usize = (0..=9usize)
            .find(|&d| {
                shown.iter().all(|&i| {
                    let t = self.time[i];
                    let scale = 10f64.powi(d as i32);
                    ((t * scale).round() / scale - t).abs() <= 1e-9 * t.abs().max(1e-300)
                })
            })
            .unwrap_or(9);
        let formats: Vec<(usize, f64)> = self
            .columns
            .iter()
            .map(|c| {
                let big = largest(c.values.iter().copied());
                (decimals_for(big, 6), big)
            })
            .collect();
        let mut rows: Vec<Vec<String>> = Vec::with_capacity(shown.len() + 1);
        for (k, &i) in shown.iter().enumerate() {
            if k == PRINTED_ENDS && n > 2 * PRINTED_ENDS {
                rows.push(vec!["...".to_string(); headers.len()]);
            }
            let mut row = vec![format!("{:.time_decimals$}", self.time[i])];
            for (c, &(d, big)) in self.columns.iter().zip(&formats) {
                row.push(fixed(c.values[i], d, big));
            }
            rows.push(row);
        }
        write_columns(f, &headers, &rows)?;
        let columns = self.columns.len();
        writeln!(
            f,
            "[{} x {}]",
            crate::error::count(&n, "row", "rows"),
            crate::error::count(&columns, "column", "columns")
        )
    }
}

/// CSV with a `time,<columns...>` header.
impl Table for Trajectory {
    fn header(&self) -> Vec<String> {
        std::iter::once("time".to_string())
            .chain(self.columns.iter().map(|c| c.name.clone()))
            .collect()
    }

    fn for_each_row(&self, row: &mut dyn FnMut(&[f64]) -> Result<()>) -> Result<()> {
        let mut values = Vec::with_capacity(self.columns.len() + 1);
        for (i, t) in self.time.iter().enumerate() {
            values.clear();
            values.push(*t);
            values.extend(self.columns.iter().map(|c| c.values[i]));
            row(&values)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Trajectory {
        let mut t = Trajectory::new(vec![0.0, 0.1, 0.2, 0.30000000000000004]);
        t.push_column("x", Some("m"), vec![1.0, 2.0, 3.0, 1e-300])
            .unwrap();
        t.push_column("v", Some("m/s"), vec![0.1, -2.5, f64::MIN_POSITIVE, 4.0])
            .unwrap();
        t
    }

    #[test]
    fn csv_round_trips_floats() {
        let text = sample().to_csv_string().unwrap();
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        assert_eq!(reader.headers().unwrap(), vec!["time", "x", "v"]);
        let rows: Vec<Vec<f64>> = reader
            .records()
            .map(|r| r.unwrap().iter().map(|s| s.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows[3], vec![0.30000000000000004, 1e-300, 4.0]);
        assert_eq!(rows[2][2], f64::MIN_POSITIVE);
    }

    #[test]
    fn slicing_and_lookup() {
        let t = sample();
        let s = t.between(0.05, 0.2).unwrap();
        assert_eq!(s.time(), &[0.1, 0.2]);
        assert_eq!(s.column("v").unwrap(), &[-2.5, f64::MIN_POSITIVE]);
        assert_eq!(s.unit("x").unwrap(), Some("m"));
        assert!(t.between(5.0, 6.0).unwrap().is_empty());
        assert_eq!(
            t.between(0.2, 0.1).unwrap_err().to_string(),
            "the time span from 0.2 s to 0.1 s ends before it starts; give the earlier time first"
        );
        assert!(t.between(f64::NAN, 0.1).is_err());
        let mut u = sample();
        assert_eq!(
            u.push_column("Time", None, vec![0.0; 3]).unwrap_err().to_string(),
            "a trajectory column cannot be called 'Time': the time index is the first column of every trajectory already; choose another name"
        );
        assert_eq!(
            t.column("X").unwrap_err().to_string(),
            "the trajectory has no column 'X' (did you mean 'x'?); its columns are: x, v"
        );
    }

    #[test]
    fn push_refusals() {
        let mut t = sample();
        assert_eq!(
            t.push_column("x", None, vec![0.0; 4])
                .unwrap_err()
                .to_string(),
            "the trajectory already has a column 'x'; give the new column another name"
        );
        assert_eq!(
            t.push_column("y", None, vec![0.0; 3])
                .unwrap_err()
                .to_string(),
            "the column 'y' has 3 values, but the trajectory has 4 sample times"
        );
    }
}
