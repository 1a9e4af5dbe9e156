//! Reading a time series from CSV: a header line, then one row of numbers per sample.
//!
//! The header names the columns; a unit may follow a name in brackets (`x [m]`), as the
//! plots print it. One column is the time in seconds (`time`, any case, or a name given
//! to [`read_csv_with_time`]); every other column becomes a trajectory column in file
//! order. Lines starting with `#` are comments. Numbers are read with Rust's parser,
//! which gives back exactly the float that the crate's CSV writer printed, so
//! `read_csv` of a written trajectory is the trajectory, bit for bit.

use std::path::Path;

use crate::error::{Error, Result};
use crate::trajectory::Trajectory;

/// Reads the time series in the CSV file `path`, whose time column is called `time`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::read_csv;
/// let path = std::env::temp_dir().join("resonance-doc-read.csv");
/// std::fs::write(&path, "time,theta [rad]\n0,0.1\n0.01,0.0998\n")?;
/// let data = read_csv(&path)?;
/// assert_eq!(data.time(), &[0.0, 0.01]);
/// assert_eq!(data.column("theta")?, &[0.1, 0.0998]);
/// assert_eq!(data.unit("theta")?, Some("rad"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn read_csv(path: impl AsRef<Path>) -> Result<Trajectory> {
    read_csv_with_time(path, "time")
}

/// Reads the time series in the CSV file `path`, whose time column is called `time`
/// (compared without regard to case; a unit, if given, must be `s`).
pub fn read_csv_with_time(path: impl AsRef<Path>, time: &str) -> Result<Trajectory> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).map_err(|source| Error::ReadFile {
        path: path.display().to_string(),
        source,
    })?;
    parse(&bytes, &format!("'{}'", path.display()), time)
}

impl Trajectory {
    /// The time series in CSV `text` (see [`read_csv`]); the inverse of
    /// [`Table::to_csv_string`](crate::Table::to_csv_string), bit for bit.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_coordinate("position", 0.1)?;
    /// let t = sys.free_response(1.0)?;
    /// let back = Trajectory::from_csv_str(&t.to_csv_string()?, "time")?;
    /// assert_eq!(back.column("velocity")?, t.column("velocity")?);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn from_csv_str(text: &str, time: &str) -> Result<Trajectory> {
        parse(text.as_bytes(), "the CSV text", time)
    }
}

/// A header field split into its name and optional `[unit]`.
fn name_and_unit(field: &str) -> (String, Option<String>) {
    let field = field.trim();
    if let Some(open) = field.rfind('[')
        && field.ends_with(']')
        && open > 0
    {
        let unit = field[open + 1..field.len() - 1].trim();
        let name = field[..open].trim_end();
        return (
            name.to_string(),
            (!unit.is_empty()).then(|| unit.to_string()),
        );
    }
    (field.to_string(), None)
}

fn malformed(source_name: &str, e: &csv::Error) -> Error {
    Error::CsvMalformed {
        source_name: source_name.to_string(),
        line: e.position().map_or(1, |p| p.line()),
        reason: match e.kind() {
            csv::ErrorKind::Utf8 { .. } => {
                "it is not UTF-8 text; save the file as UTF-8 (plain text) CSV".to_string()
            }
            _ => e.to_string(),
        },
    }
}

fn parse(bytes: &[u8], source_name: &str, time_name: &str) -> Result<Trajectory> {
    let mut reader = csv::ReaderBuilder::new()
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(bytes);
    let header = reader
        .headers()
        .map_err(|e| malformed(source_name, &e))?
        .clone();
    if header.is_empty() || header.iter().all(str::is_empty) {
        return Err(Error::CsvEmpty {
            source_name: source_name.to_string(),
        });
    }
    let fields: Vec<(String, Option<String>)> = header.iter().map(name_and_unit).collect();
    let names: Vec<String> = fields.iter().map(|(n, _)| n.clone()).collect();
    for (i, name) in names.iter().enumerate() {
        if names[..i].contains(name) {
            return Err(Error::CsvDuplicateColumn {
                source_name: source_name.to_string(),
                name: name.clone(),
            });
        }
    }
    let Some(time_index) = names.iter().position(|n| n.eq_ignore_ascii_case(time_name)) else {
        return Err(Error::CsvNoTimeColumn {
            source_name: source_name.to_string(),
            time: time_name.to_string(),
            suggestion: resonance_sym::names::closest(time_name, names.iter().map(String::as_str))
                .map(str::to_string),
            columns: names,
        });
    };
    if let Some(unit) = &fields[time_index].1
        && unit != "s"
    {
        return Err(Error::CsvTimeUnit {
            source_name: source_name.to_string(),
            unit: unit.clone(),
        });
    }
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut record = csv::StringRecord::new();
    loop {
        match reader.read_record(&mut record) {
            Ok(false) => break,
            Ok(true) => {}
            Err(e) => return Err(malformed(source_name, &e)),
        }
        let line = record.position().map_or(0, |p| p.line());
        if record.len() != names.len() {
            return Err(Error::CsvRagged {
                source_name: source_name.to_string(),
                line,
                got: record.len(),
                expected: names.len(),
                header: names,
            });
        }
        for (column, text) in record.iter().enumerate() {
            let bad = |finite_only| Error::CsvNotANumber {
                source_name: source_name.to_string(),
                line,
                column: names[column].clone(),
                text: text.to_string(),
                finite_only,
            };
            let x: f64 = text.parse().map_err(|_| bad(false))?;
            if !x.is_finite() {
                return Err(bad(true));
            }
            values[column].push(x);
        }
        let times = &values[time_index];
        if let [.., previous, t] = times[..]
            && t <= previous
        {
            return Err(Error::TimeNotIncreasing {
                where_: format!("the time on line {line} of {source_name}"),
                time: t,
                previous,
            });
        }
    }
    let time = std::mem::take(&mut values[time_index]);
    let mut trajectory = Trajectory::new(time);
    for (column, ((name, unit), values)) in fields.into_iter().zip(values).enumerate() {
        if column != time_index {
            trajectory.push_column(&name, unit.as_deref(), values)?;
        }
    }
    Ok(trajectory)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_split_name_and_unit() {
        assert_eq!(name_and_unit(" x [m] "), ("x".into(), Some("m".into())));
        assert_eq!(name_and_unit("v[m/s]"), ("v".into(), Some("m/s".into())));
        assert_eq!(name_and_unit("KE"), ("KE".into(), None));
        assert_eq!(name_and_unit("x []"), ("x".into(), None));
        assert_eq!(name_and_unit("[m]"), ("[m]".into(), None));
    }
}
