//! Numbers in printed tables (trajectories, mode tables): fixed point, one number of
//! decimals per column chosen from its largest entry, and rounding noise shown as 0.

/// Entries below this fraction of a column's largest magnitude are rounding noise of a
/// zero (a mode shape's `4.5e-19`) and print as `0`.
pub(crate) const NUMERICAL_ZERO: f64 = 1e-12;

/// The decimals that show `largest` (a column's largest magnitude) with `digits`
/// significant digits, at most 12.
pub(crate) fn decimals_for(largest: f64, digits: usize) -> usize {
    if !(largest.is_finite() && largest > 0.0) {
        return digits.saturating_sub(1);
    }
    let magnitude = largest.log10().floor() as i64;
    (digits as i64 - 1 - magnitude).clamp(0, 12) as usize
}

/// `x` in fixed point with `decimals`, or `0` when it is within [`NUMERICAL_ZERO`] of
/// the column's `largest` magnitude from zero.
pub(crate) fn fixed(x: f64, decimals: usize, largest: f64) -> String {
    if x.is_finite() && x.abs() <= NUMERICAL_ZERO * largest {
        "0".to_string()
    } else {
        format!("{x:.decimals$}")
    }
}

/// The largest magnitude of finite `values` (0 if none).
pub(crate) fn largest(values: impl IntoIterator<Item = f64>) -> f64 {
    values
        .into_iter()
        .filter(|x| x.is_finite())
        .fold(0.0, |m, x| m.max(x.abs()))
}

/// Right-aligned columns under their headers, two spaces apart.
pub(crate) fn write_columns(
    f: &mut std::fmt::Formatter<'_>,
    headers: &[String],
    rows: &[Vec<String>],
) -> std::fmt::Result {
    let widths: Vec<usize> = (0..headers.len())
        .map(|c| {
            rows.iter()
                .map(|r| r[c].chars().count())
                .chain(std::iter::once(headers[c].chars().count()))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let line = |cells: &[String]| {
        cells
            .iter()
            .zip(&widths)
            .map(|(s, &w)| format!("{s:>w$}"))
            .collect::<Vec<_>>()
            .join("  ")
    };
    writeln!(f, "{}", line(headers))?;
    for r in rows {
        writeln!(f, "{}", line(r))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_point_with_numerical_zeros() {
        assert_eq!(decimals_for(0.1, 6), 6);
        assert_eq!(decimals_for(12.5, 6), 4);
        assert_eq!(decimals_for(2.0e7, 6), 0);
        assert_eq!(fixed(4.554261e-19, 6, 0.5), "0");
        assert_eq!(fixed(-0.25, 3, 0.5), "-0.250");
        assert_eq!(fixed(1e-9, 9, 1e-9), "0.000000001");
        assert_eq!(largest([1.0, -3.0, f64::NAN]), 3.0);
    }
}
