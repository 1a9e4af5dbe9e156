//! Mode tables as printed: one row per mode with its frequencies in rad/s and Hz, in
//! fixed point with rounding noise shown as 0.

use std::f64::consts::TAU;
use std::fmt;

use super::modal::{DampedModes, UndampedModes};
use crate::printed::{decimals_for, fixed, largest, write_columns};

/// The printed table of undamped modes: mode number, ω (rad/s), f (Hz) and the shape's
/// entry for each coordinate, mass-normalized or with each mode's largest entry scaled
/// to 1.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let modes = resonance::systems::four_story_building().undamped_modes()?;
/// let table = modes.table().largest_to_one(true).to_string();
/// assert_eq!(table.lines().next(), Some("mode  ω [rad/s]    f [Hz]        x1        x2        x3        x4"));
/// assert_eq!(table.lines().nth(1), Some("   1    0.38829  0.061798   0.34730   0.65270   0.87939   1.00000"));
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct ModeTable<'a> {
    modes: &'a UndampedModes,
    largest_to_one: bool,
}

impl UndampedModes {
    /// The printed table of these modes (what `println!("{modes}")` shows), to style.
    pub fn table(&self) -> ModeTable<'_> {
        ModeTable {
            modes: self,
            largest_to_one: false,
        }
    }
}

impl ModeTable<'_> {
    /// Whether each mode shape is divided by its entry of largest magnitude, so that
    /// entry reads 1 (default false: mass-normalized shapes, `Uᵀ M U = I`).
    pub fn largest_to_one(mut self, yes: bool) -> Self {
        self.largest_to_one = yes;
        self
    }
}

impl fmt::Display for ModeTable<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let modes = self.modes;
        let w = modes.frequencies();
        let shapes: Vec<Vec<f64>> = modes
            .shapes()
            .column_iter()
            .map(|c| {
                let big = c
                    .iter()
                    .copied()
                    .fold(0.0f64, |b, v| if v.abs() > b.abs() { v } else { b });
                let scale = if self.largest_to_one && big != 0.0 {
                    big
                } else {
                    1.0
                };
                c.iter().map(|v| v / scale).collect()
            })
            .collect();
        let w_big = largest(w.iter().copied());
        let w_decimals = decimals_for(w_big, 6);
        let f_decimals = decimals_for(w_big / TAU, 6);
        let s_big = largest(shapes.iter().flatten().copied());
        let s_decimals = decimals_for(s_big, 6);
        let mut headers: Vec<String> = ["mode", "ω [rad/s]", "f [Hz]"].map(String::from).to_vec();
        headers.extend(modes.coordinates().iter().cloned());
        let rows: Vec<Vec<String>> = w
            .iter()
            .zip(&shapes)
            .enumerate()
            .map(|(j, (&wj, shape))| {
                let mut row = vec![
                    (j + 1).to_string(),
                    fixed(wj, w_decimals, w_big),
                    fixed(wj / TAU, f_decimals, w_big / TAU),
                ];
                row.extend(shape.iter().map(|&v| fixed(v, s_decimals, s_big)));
                row
            })
            .collect();
        write_columns(f, &headers, &rows)
    }
}

/// A table: one row per mode with its mode number, shape entries in fixed point and
/// rounding noise as 0 (see [`ModeTable`]).
impl fmt::Display for UndampedModes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.table().fmt(f)
    }
}

/// A table: one row per mode with the eigenvalue λ, |λ| in rad/s and Hz, ζ and the
/// stability; real and imaginary parts below 1e-12 of the largest |λ| print as 0.
impl fmt::Display for DampedModes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let modes = self.modes();
        let big = largest(modes.iter().map(|m| m.natural_frequency()));
        let d = decimals_for(big, 6);
        let fd = decimals_for(big / TAU, 6);
        let headers: Vec<String> = [
            "mode",
            "eigenvalue [1/s]",
            "|λ| [rad/s]",
            "f [Hz]",
            "ζ",
            "stability",
        ]
        .map(String::from)
        .to_vec();
        let rows: Vec<Vec<String>> = modes
            .iter()
            .enumerate()
            .map(|(j, m)| {
                let l = m.eigenvalue;
                let im = fixed(l.im.abs(), d, big);
                let sign = if l.im < 0.0 && im != "0" { '-' } else { '+' };
                vec![
                    (j + 1).to_string(),
                    format!("{} {sign} {im}i", fixed(l.re, d, big)),
                    fixed(m.natural_frequency(), d, big),
                    fixed(m.natural_frequency_hz(), fd, big / TAU),
                    m.damping_ratio()
                        .map_or_else(|| "-".to_string(), |z| format!("{z:.6}")),
                    m.stability().to_string(),
                ]
            })
            .collect();
        write_columns(f, &headers, &rows)
    }
}
