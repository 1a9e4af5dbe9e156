//! Receptance: the steady-state displacement per unit harmonic force,
//! `H(w) = (K - w² M + i w C)⁻¹`, for every input/output pair of coordinates.

use nalgebra::{Complex, DMatrix};

use super::system::LinearSystem;
use crate::error::{finite, Error, Result};
use crate::model::Model;
use crate::parameters::Group;
use crate::table::Table;

/// The receptance matrices `H(w) = (K - w² M + i w C)⁻¹` on a list of angular
/// frequencies w (rad/s): a force `F cos(w t)` on coordinate j moves coordinate i in
/// steady state as `|H_ij| F cos(w t - lag_ij)`.
///
/// All matrices live in one buffer; the sweep factors `K - w² M + i w C` in place
/// (Gauss-Jordan with partial pivoting) and allocates nothing per frequency.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// use resonance::linear::Receptance;
/// let building = resonance::systems::four_story_building();
/// let w: Vec<f64> = (0..200).map(|i| 0.01 + 0.0125 * i as f64).collect();
/// let h = Receptance::of(&building, &w)?;
/// let top = h.amplitude("x4", "x1")?; // top floor per unit force on the first floor
/// let peak = (0..w.len()).max_by(|&a, &b| top[a].total_cmp(&top[b])).unwrap();
/// assert!((w[peak] - 0.388).abs() < 0.01); // the first natural frequency
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Receptance {
    coordinates: Vec<String>,
    /// The coordinates' units, for labels (a receptance in m per N, rad per N·m).
    units: Vec<Option<String>>,
    frequencies: Vec<f64>,
    n: usize,
    /// Frequency-major; each matrix column-major: H_ij(w_k) at `k n² + j n + i`.
    values: Vec<Complex<f64>>,
}

impl Receptance {
    /// The receptance of a linear system on `frequencies` (rad/s). A frequency where
    /// `K - w² M + i w C` is singular (an undamped resonance) is an error.
    pub fn of<S: LinearSystem + ?Sized>(sys: &S, frequencies: &[f64]) -> Result<Self> {
        Self::of_model(sys.model(), frequencies)
    }

    pub(crate) fn of_model(model: &Model, frequencies: &[f64]) -> Result<Self> {
        let m = model.canonical_matrices()?;
        let n = m.dof();
        for (i, &w) in frequencies.iter().enumerate() {
            // Names are formatted only for a frequency that is refused: formatting one
            // per frequency cost 13 % of a 1000-frequency sweep of the building.
            if !(w >= 0.0 && w.is_finite()) {
                finite(|| format!("the frequency at position {i}"), w)?;
                crate::linear::non_negative_frequency(&format!("frequencies[{i}]"), w)?;
            }
        }
        let mut values = vec![Complex::new(0.0, 0.0); frequencies.len() * n * n];
        let mut a = vec![Complex::new(0.0, 0.0); n * n];
        let row_major = |x: &DMatrix<f64>| x.transpose().as_slice().to_vec();
        let (mass, damping, stiffness) = (
            row_major(&m.mass),
            row_major(&m.damping),
            row_major(&m.stiffness),
        );
        // Without damping K - w² M is real: invert in real arithmetic, 4x fewer flops.
        let undamped = damping.iter().all(|&c| c == 0.0);
        let (mut real, mut real_out) = (vec![0.0; n * n], vec![0.0; n * n]);
        for (k, &w) in frequencies.iter().enumerate() {
            let out = &mut values[k * n * n..(k + 1) * n * n];
            let ok = if undamped {
                for (z, (&kij, &mij)) in real.iter_mut().zip(stiffness.iter().zip(&mass)) {
                    *z = kij - w * w * mij;
                }
                let ok = invert(&mut real, &mut real_out, n);
                for (o, &r) in out.iter_mut().zip(&real_out) {
                    *o = Complex::new(r, 0.0);
                }
                ok
            } else {
                for (z, ((&kij, &mij), &cij)) in
                    a.iter_mut().zip(stiffness.iter().zip(&mass).zip(&damping))
                {
                    *z = Complex::new(kij - w * w * mij, w * cij);
                }
                invert(&mut a, out, n)
            };
            if !ok {
                return Err(Error::SingularDynamicStiffness { frequency: w });
            }
        }
        let p = model.parameters();
        Ok(Self {
            coordinates: p.names(Group::Coordinate).map(str::to_string).collect(),
            units: (0..n).map(|i| p.coordinate_unit(i)).collect(),
            frequencies: frequencies.to_vec(),
            n,
            values,
        })
    }

    /// The frequencies in rad/s.
    pub fn frequencies(&self) -> &[f64] {
        &self.frequencies
    }

    /// The frequencies in Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.frequencies()
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect()
    }

    /// The coordinate names, which index the rows (outputs) and columns (inputs).
    pub fn coordinates(&self) -> &[String] {
        &self.coordinates
    }

    /// `H_ij` at frequency number `k`: output coordinate i per unit force on j, or
    /// `None` when an index is out of range (as `slice::get`).
    pub fn get(&self, k: usize, output: usize, input: usize) -> Option<Complex<f64>> {
        let n = self.n;
        if output >= n || input >= n {
            return None;
        }
        self.values.get(k * n * n + input * n + output).copied()
    }

    /// The full matrix H at frequency number `k`, or `None` when there is no frequency `k`.
    pub fn matrix(&self, k: usize) -> Option<DMatrix<Complex<f64>>> {
        let n = self.n;
        let block = self.values.get(k * n * n..(k + 1) * n * n)?;
        Some(DMatrix::from_column_slice(n, n, block))
    }

    /// The unit of `H_output,input` (`m/N`, `rad/(N·m)`, ...) when both coordinates
    /// have a length or angle unit the force unit follows from.
    #[cfg(feature = "plot")]
    pub(crate) fn unit(&self, output: &str, input: &str) -> Result<Option<String>> {
        let (i, j) = (self.index(output, "output")?, self.index(input, "input")?);
        let force = match self.units[j].as_deref() {
            Some("m") => "N",
            Some("rad") => "N·m",
            _ => return Ok(None),
        };
        Ok(self.units[i].as_ref().map(|out| match force {
            "N" => format!("{out}/N"),
            _ => format!("{out}/({force})"),
        }))
    }

    fn index(&self, name: &str, role: &str) -> Result<usize> {
        self.coordinates
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| {
                Error::unknown_name(
                    name,
                    format!("the receptance ({role} coordinate)"),
                    &self.coordinates,
                )
            })
    }

    /// `H_output,input(w)` at every frequency.
    pub fn entry(&self, output: &str, input: &str) -> Result<Vec<Complex<f64>>> {
        let (i, j) = (self.index(output, "output")?, self.index(input, "input")?);
        let n = self.n;
        Ok((0..self.frequencies.len())
            .map(|k| self.values[k * n * n + j * n + i])
            .collect())
    }

    /// `|H_output,input(w)|`: amplitude of `output` per unit force amplitude on `input`.
    pub fn amplitude(&self, output: &str, input: &str) -> Result<Vec<f64>> {
        Ok(self
            .entry(output, input)?
            .iter()
            .map(|h| h.norm())
            .collect())
    }

    /// The phase lag `-arg H` in radians, in (-pi, pi], by which `output` trails a
    /// cosine force on `input` (the single-DoF convention: 0 below resonance, pi/2 at
    /// it, towards pi above).
    pub fn phase(&self, output: &str, input: &str) -> Result<Vec<f64>> {
        // Adding 0.0 turns -0.0 into +0.0, so a real negative H lags by +pi, not -pi.
        Ok(self
            .entry(output, input)?
            .iter()
            .map(|h| (-h.im + 0.0).atan2(h.re))
            .collect())
    }
}

/// CSV with a `frequency` column, then `amplitude_<output>_<input>` and
/// `phase_<output>_<input>` (the lag in rad) for every pair of coordinates.
impl Table for Receptance {
    fn header(&self) -> Vec<String> {
        let mut header = vec!["frequency".to_string()];
        for out in &self.coordinates {
            for input in &self.coordinates {
                header.push(format!("amplitude_{out}_{input}"));
                header.push(format!("phase_{out}_{input}"));
            }
        }
        header
    }

    fn for_each_row(&self, row: &mut dyn FnMut(&[f64]) -> Result<()>) -> Result<()> {
        let n = self.coordinates.len();
        let mut values = Vec::with_capacity(1 + 2 * n * n);
        for (k, &w) in self.frequencies.iter().enumerate() {
            values.clear();
            values.push(w);
            for h in &self.values[k * n * n..(k + 1) * n * n] {
                values.push(h.norm());
                values.push(lag(*h));
            }
            row(&values)?;
        }
        Ok(())
    }
}

/// The lag of an output `h` times the input behind the input, in (-pi, pi].
fn lag(h: Complex<f64>) -> f64 {
    (-h.im + 0.0).atan2(h.re)
}

/// The scalars `invert` works with: real (undamped) or complex.
trait Scalar:
    Copy + PartialEq + std::ops::Mul<Output = Self> + std::ops::MulAssign + std::ops::SubAssign
{
    const ZERO: Self;
    const ONE: Self;
    /// A cheap magnitude for pivoting: |re| + |im| is within sqrt 2 of the modulus.
    fn size(self) -> f64;
    fn recip(self) -> Self;
}

impl Scalar for f64 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    fn size(self) -> f64 {
        self.abs()
    }
    fn recip(self) -> Self {
        1.0 / self
    }
}

impl Scalar for Complex<f64> {
    const ZERO: Self = Complex::new(0.0, 0.0);
    const ONE: Self = Complex::new(1.0, 0.0);
    fn size(self) -> f64 {
        self.re.abs() + self.im.abs()
    }
    fn recip(self) -> Self {
        self.inv()
    }
}

/// Inverts the row-major `a` (destroyed) into the column-major `out` by Gauss-Jordan
/// elimination with partial pivoting; false if a pivot vanishes.
fn invert<T: Scalar>(a: &mut [T], out: &mut [T], n: usize) -> bool {
    let size = |z: T| z.size();
    let scale = a.iter().map(|&z| size(z)).fold(0.0, f64::max);
    let tiny = scale * f64::EPSILON * n as f64;
    // out starts as the identity, row-major during the elimination.
    for (idx, z) in out.iter_mut().enumerate() {
        *z = if idx / n == idx % n { T::ONE } else { T::ZERO };
    }
    for col in 0..n {
        let (mut best, mut largest) = (col, size(a[col * n + col]));
        for r in col + 1..n {
            let s = size(a[r * n + col]);
            if s > largest {
                (best, largest) = (r, s);
            }
        }
        if largest.is_nan() || largest <= tiny {
            return false;
        }
        if best != col {
            for j in 0..n {
                a.swap(col * n + j, best * n + j);
                out.swap(col * n + j, best * n + j);
            }
        }
        let inv = a[col * n + col].recip();
        // Columns left of `col` are already eliminated in `a`.
        for j in col..n {
            a[col * n + j] *= inv;
        }
        for j in 0..n {
            out[col * n + j] *= inv;
        }
        for r in 0..n {
            if r != col {
                let f = a[r * n + col];
                if f != T::ZERO {
                    for j in col..n {
                        let ac = a[col * n + j];
                        a[r * n + j] -= f * ac;
                    }
                    for j in 0..n {
                        let oc = out[col * n + j];
                        out[r * n + j] -= f * oc;
                    }
                }
            }
        }
    }
    // Row-major to column-major.
    for i in 0..n {
        for j in i + 1..n {
            out.swap(i * n + j, j * n + i);
        }
    }
    true
}
