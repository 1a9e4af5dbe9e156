//! `Table`: the one CSV writer of every tabular result (trajectories, frequency
//! responses, receptances, mode tables).
//!
//! A table says its header and hands out its rows of numbers; writing, the shortest
//! round-trip float form and file errors are done once, here.

use std::io::Write;
use std::path::Path;

use crate::error::{Error, Result};

/// A result that is a table of numbers under named columns, written as CSV with floats in
/// their shortest form that reads back to the same number.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut sys = resonance::systems::mass_spring_damper();
/// let t = sys.free_response(Sampling::until(0.01).at_rate(100.0))?;
/// assert_eq!(
///     t.to_csv_string()?.lines().next(),
///     Some("time,position,position_acc,velocity")
/// );
/// # Ok::<(), resonance::Error>(())
/// ```
pub trait Table {
    /// The column names.
    fn header(&self) -> Vec<String>;

    /// Calls `row` with each row of numbers, in order.
    fn for_each_row(&self, row: &mut dyn FnMut(&[f64]) -> Result<()>) -> Result<()>;

    /// Writes the CSV to `writer`.
    fn write_csv_to(&self, writer: &mut dyn Write) -> Result<()> {
        let mut w = csv::Writer::from_writer(writer);
        w.write_record(self.header())?;
        let mut text: Vec<String> = Vec::new();
        self.for_each_row(&mut |values| {
            text.clear();
            text.extend(values.iter().map(f64::to_string));
            w.write_record(&text)?;
            Ok(())
        })?;
        w.flush().map_err(|source| Error::Io {
            path: "the CSV output".to_string(),
            source,
        })?;
        Ok(())
    }

    /// The CSV text.
    fn to_csv_string(&self) -> Result<String> {
        let mut buffer = Vec::new();
        self.write_csv_to(&mut buffer)?;
        // Numbers and identifiers only, so always UTF-8; lossy keeps this panic-free.
        Ok(String::from_utf8_lossy(&buffer).into_owned())
    }

    /// Writes the CSV to the file `path`.
    fn write_csv(&self, path: impl AsRef<Path>) -> Result<()>
    where
        Self: Sized,
    {
        let path = path.as_ref();
        let file = std::fs::File::create(path).map_err(|source| Error::Io {
            path: path.display().to_string(),
            source,
        })?;
        let mut writer = std::io::BufWriter::new(file);
        self.write_csv_to(&mut writer)
    }
}
