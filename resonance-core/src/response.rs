//! Turning computed state histories into a trajectory table with the standard layout.

use crate::error::{Error, Result};
use crate::parameters::{Group, Parameters};
use crate::trajectory::Trajectory;

/// Histories of the coordinates, speeds and accelerations, one vector per coordinate.
pub(crate) struct StateHistory {
    pub times: Vec<f64>,
    pub coordinates: Vec<Vec<f64>>,
    pub speeds: Vec<Vec<f64>>,
    pub accelerations: Vec<Vec<f64>>,
}

/// Number of columns a response of this system has before forcing columns.
pub(crate) fn column_count(p: &Parameters) -> usize {
    3 * p.count(Group::Coordinate) + p.count(Group::Measurement)
}

fn check_finite(what: &str, name: &str, values: &[f64], times: &[f64]) -> Result<()> {
    if all_finite(values) {
        return Ok(());
    }
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(Error::Overflow {
            what: format!("{what} '{name}'"),
            value: values[i],
            time: times[i],
        }),
    }
}

/// Whether every value is finite, without an early exit so the loop vectorizes:
/// `v * 0` is 0 for a finite value and NaN otherwise, and NaN survives the sums.
fn all_finite(values: &[f64]) -> bool {
    let mut lanes = [0.0_f64; 8];
    let mut chunks = values.chunks_exact(8);
    for chunk in &mut chunks {
        for (lane, v) in lanes.iter_mut().zip(chunk) {
            *lane += v * 0.0;
        }
    }
    let rest: f64 = chunks.remainder().iter().map(|v| v * 0.0).sum();
    lanes.iter().sum::<f64>() + rest == 0.0
}

/// Lays out `x1, x1_acc, x2, x2_acc, ..., v1, v2, ..., measurements` with units, refusing
/// any non-finite value.
pub(crate) fn assemble(p: &Parameters, h: StateHistory) -> Result<Trajectory> {
    let mut table = Trajectory::new(h.times);
    let coordinate_names: Vec<String> = p.names(Group::Coordinate).map(str::to_string).collect();
    let speed_names: Vec<String> = p.names(Group::Speed).map(str::to_string).collect();
    let mut speeds = h.speeds;
    for (i, (q, a)) in h.coordinates.into_iter().zip(h.accelerations).enumerate() {
        let name = &coordinate_names[i];
        let acc = format!("{name}_acc");
        check_finite("column", name, &q, table.time())?;
        check_finite("column", &acc, &a, table.time())?;
        table.push_column(name, p.coordinate_unit(i).as_deref(), q)?;
        table.push_column(&acc, p.acceleration_unit(i).as_deref(), a)?;
    }
    for (i, u) in speeds.iter_mut().enumerate() {
        check_finite("column", &speed_names[i], u, table.time())?;
        table.push_column(
            &speed_names[i],
            p.speed_unit(i).as_deref(),
            std::mem::take(u),
        )?;
    }
    let m = p.count(Group::Measurement);
    if m > 0 {
        let n = coordinate_names.len();
        let columns: Vec<&[f64]> = (0..n)
            .map(|i| table.column(&coordinate_names[i]))
            .chain((0..n).map(|i| table.column(&speed_names[i])))
            .collect::<Result<_>>()?;
        let mut values = vec![vec![0.0; table.len()]; m];
        let (mut q, mut u, mut out) = (vec![0.0; n], vec![0.0; n], vec![0.0; m]);
        // The constants are gathered once; each sample copies only its state.
        let mut measurer = p.measurer();
        for (k, &t) in table.time().iter().enumerate() {
            for i in 0..n {
                q[i] = columns[i][k];
                u[i] = columns[n + i][k];
            }
            p.measure_with(&mut measurer, t, &q, &u, &mut out);
            for (column, &v) in values.iter_mut().zip(&out) {
                column[k] = v;
            }
        }
        let names: Vec<String> = p.names(Group::Measurement).map(str::to_string).collect();
        for (j, (name, v)) in names.iter().zip(values).enumerate() {
            check_finite("measurement", name, &v, table.time())?;
            table.push_column(name, p.measurement_unit(j).as_deref(), v)?;
        }
    }
    Ok(table)
}

#[cfg(test)]
mod tests {
    use super::all_finite;

    #[test]
    fn finiteness_check_sees_every_position() {
        for n in [0, 1, 7, 8, 9, 100] {
            let mut values: Vec<f64> = (0..n).map(|i| i as f64 * 1e300).collect();
            assert!(all_finite(&values), "{n}");
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                for i in 0..n {
                    let keep = values[i];
                    values[i] = bad;
                    assert!(!all_finite(&values), "{n} {i} {bad}");
                    values[i] = keep;
                }
            }
        }
    }
}
