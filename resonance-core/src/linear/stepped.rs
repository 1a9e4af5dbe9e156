//! Exact sampled responses of x' = A x whatever the size: which propagation a response
//! takes ([`Strategy`], [`Transition`]) and the one for large systems ([`Strided`]).
//!
//! Small systems keep the blocked readout of `exact` (64 precomputed readout matrices
//! `R e^(A j h)`, the fastest for a few DoF). Its memory grows as 64 readout matrices
//! whatever the duration, so past a budget of a few state-size matrices the response
//! steps one transition matrix `E = e^(A h)` per sample instead ([`Strided`]), and for
//! large undamped or proportionally damped symmetric systems the free response
//! superposes closed-form modes (`modal`).
//!
//! Stepping sample by sample reads all of E once per sample, which is bound by memory
//! bandwidth for large E. [`Strided`] keeps that exactness but does the work as matrix
//! products: samples are taken in strides of b = 2^p, the first of each stride by
//! `E^b` (one matrix-vector product per stride, the only sequential part), and then
//! all the strides at once: the j-th sample of every stride is E times the (j-1)-th, one
//! matrix product over all strides, and so is the readout. Rounding is carried from
//! stride to stride and never over more than b samples inside one.

use nalgebra::{DMatrix, DMatrixView, DMatrixViewMut, DVector, DVectorViewMut, Dyn, MatrixViewMut};

use super::exact::Blocked;
use super::expm::exp_of;

/// How an exact response is propagated. `Automatic` chooses by size; the others are for
/// comparing the routes in tests and benchmarks.
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Strategy {
    /// The blocked readout for systems within its memory budget, modal superposition
    /// for large proportionally damped free responses, strided stepping otherwise.
    #[default]
    Automatic,
    /// The blocked readout of 64 precomputed readout matrices, whatever the size.
    Blocked,
    /// One transition matrix per sample ([`Strided`]), whatever the size.
    Stepped,
    /// Modal superposition (free responses of symmetric, proportionally damped systems).
    Modal,
}

/// Doubles the blocked readout may hold whatever the system's size (1 MiB: the
/// building and the bicycle keep it); past that, at most a few state-size matrices.
const BLOCKED_BUDGET: usize = 1 << 17;

/// Shortest block worth the blocked readout: one register tile of samples.
const SHORTEST_BLOCK: usize = 16;

/// How many times slower a matrix-vector product of E is than 1/s of a product E E
/// (memory bound against cache blocked): weighs squarings against sequential steps.
const MATVEC_COST: f64 = 16.0;

/// Doubles the stepping buffers may hold per chunk of samples, at least.
const CHUNK_BUDGET: usize = 1 << 17;

/// The propagation of one response: the blocked readout or the strided stepping, with
/// the same interface.
pub(crate) enum Transition {
    Blocked(Blocked),
    Strided(Strided),
}

impl Transition {
    /// The propagation of x' = a x read out by `readout`, for runs of up to `samples`
    /// samples `h` apart. `Modal` is decided by the caller and steps like `Automatic`.
    /// Takes `a` and `readout` so that large ones are freed before the exponential.
    pub(crate) fn new(
        a: DMatrix<f64>,
        readout: DMatrix<f64>,
        h: f64,
        samples: usize,
        strategy: Strategy,
    ) -> Self {
        let blocked = match strategy {
            Strategy::Blocked => true,
            Strategy::Stepped => false,
            Strategy::Automatic | Strategy::Modal => {
                blocked_fits(a.nrows(), readout.nrows(), samples)
            }
        };
        if blocked {
            Transition::Blocked(Blocked::new(&a, &readout, h, samples))
        } else {
            Transition::Strided(Strided::new(a, readout, h, samples))
        }
    }

    /// Appends `samples` samples to every output history from the state `x0` at the
    /// first of them; returns the state one step past the last.
    pub(crate) fn run(&self, x0: &[f64], outputs: &mut [Vec<f64>], samples: usize) -> Vec<f64> {
        match self {
            Transition::Blocked(b) => b.run(x0, outputs, samples),
            Transition::Strided(s) => s.run(x0, outputs, samples),
        }
    }
}

/// Whether the blocked readout of a system of `states` states and `rows` readout rows
/// fits its budget with at least one tile of samples per block.
pub(crate) fn blocked_fits(states: usize, rows: usize, samples: usize) -> bool {
    let block = SHORTEST_BLOCK.min(samples.max(1));
    // Coefficients (rows x states per sample) and block + 1 transition powers.
    let doubles = rows * states * block + (block + 1) * states * states;
    doubles <= BLOCKED_BUDGET
}

/// The most samples per block of the blocked readout within its budget (at most 64).
pub(crate) fn blocked_length(states: usize, rows: usize, samples: usize, longest: usize) -> usize {
    let per_sample = rows * states + states * states;
    let fit = BLOCKED_BUDGET.saturating_sub(states * states) / per_sample.max(1);
    longest.min(samples).min(fit).max(1)
}

/// Strided stepping of x' = A x (see the module notes): E, `E^b`, the readout, and how
/// many samples one chunk of matrix products covers.
pub(crate) struct Strided {
    states: usize,
    step: DMatrix<f64>,
    leap: DMatrix<f64>,
    stride: usize,
    /// The leading readout rows that are unit vectors e_0, e_1, ...: copied, not multiplied.
    copied: usize,
    /// The other readout rows.
    rest: DMatrix<f64>,
    /// Samples per chunk, a multiple of the stride.
    chunk: usize,
}

impl Strided {
    /// The transitions of step `h` for runs of up to `samples` samples.
    pub(crate) fn new(a: DMatrix<f64>, readout: DMatrix<f64>, h: f64, samples: usize) -> Self {
        let s = a.nrows();
        let copied = (0..readout.nrows().min(s))
            .take_while(|&r| (0..s).all(|c| readout[(r, c)] == f64::from(u8::from(r == c))))
            .count();
        let rest = readout.rows(copied, readout.nrows() - copied).into_owned();
        drop(readout);
        let step = exp_of(a * h);
        // b = 2^p minimizing p squarings (each ~ s matrix-vector products' work) plus
        // samples / b sequential matrix-vector products.
        let cost =
            |p: u32| p as f64 * s as f64 + MATVEC_COST * samples as f64 / 2f64.powi(p as i32);
        let p = (0..=6)
            .min_by(|&x, &y| cost(x).total_cmp(&cost(y)))
            .unwrap_or(0);
        let mut leap = step.clone();
        let mut product = DMatrix::zeros(s, s);
        for _ in 0..p {
            product.gemm(1.0, &leap, &leap, 0.0);
            std::mem::swap(&mut leap, &mut product);
        }
        drop(product);
        let stride = 1 << p;
        let per_sample = s + rest.nrows();
        let chunk = (CHUNK_BUDGET.max(s * s) / per_sample.max(1))
            .max(8 * stride)
            .div_ceil(stride)
            * stride;
        Self {
            states: s,
            step,
            leap,
            stride,
            copied,
            rest,
            chunk,
        }
    }

    /// Appends `samples` samples to every output history (as [`Blocked::run`]).
    pub(crate) fn run(&self, x0: &[f64], outputs: &mut [Vec<f64>], samples: usize) -> Vec<f64> {
        let (s, b) = (self.states, self.stride);
        let mut state = x0.to_vec();
        let mut done = 0;
        // phases[j]: the chunk's samples g b + j as the columns g of an s x groups matrix.
        let mut phases: Vec<f64> = Vec::new();
        let mut rest: Vec<f64> = Vec::new();
        while done < samples {
            let count = self.chunk.min(samples - done);
            // The chunk's samples and the one after it, the next chunk's first.
            let groups = (count + 1).div_ceil(b);
            let width = groups * b;
            phases.clear();
            phases.resize(width * s, 0.0);
            let phase_len = groups * s;
            // The first sample of each stride, one leap after the previous.
            phases[..s].copy_from_slice(&state);
            for g in 1..groups {
                let (before, after) = phases.split_at_mut(g * s);
                let previous = DVector::from_column_slice(&before[(g - 1) * s..]);
                let mut next = DVectorViewMut::from_slice(&mut after[..s], s);
                next.gemv(1.0, &self.leap, &previous, 0.0);
            }
            // Sample j of every stride: E times sample j - 1, all strides in one product.
            for j in 1..b {
                let (before, after) = phases.split_at_mut(j * phase_len);
                let previous = DMatrixView::from_slice(&before[(j - 1) * phase_len..], s, groups);
                let mut next = DMatrixViewMut::from_slice(&mut after[..phase_len], s, groups);
                next.gemm(1.0, &self.step, &previous, 0.0);
            }
            let at = |t: usize| ((t % b) * groups + t / b) * s;
            for (r, history) in outputs.iter_mut().enumerate().take(self.copied) {
                history.extend((0..count).map(|t| phases[at(t) + r]));
            }
            let m = self.rest.nrows();
            if m > 0 {
                // rest[(r, t)] row-major: each output's samples contiguous.
                rest.clear();
                rest.resize(m * width, 0.0);
                for j in 0..b {
                    let x = DMatrixView::from_slice(&phases[j * phase_len..], s, groups);
                    let mut y =
                        MatrixViewMut::<f64, Dyn, Dyn, Dyn, Dyn>::from_slice_with_strides_generic(
                            &mut rest[j..],
                            Dyn(m),
                            Dyn(groups),
                            Dyn(width),
                            Dyn(b),
                        );
                    y.gemm(1.0, &self.rest, &x, 0.0);
                }
                for (r, history) in outputs[self.copied..].iter_mut().enumerate() {
                    history.extend_from_slice(&rest[r * width..r * width + count]);
                }
            }
            state.copy_from_slice(&phases[at(count)..at(count) + s]);
            done += count;
        }
        state
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every sample of strided runs of any length (within a stride, across strides and
    /// chunks, restarted from the returned state) equals the exponential applied directly.
    #[test]
    fn strided_runs_match_the_exponential_at_every_sample() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, -0.01]);
        let readout = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 1.0, -4.0, -0.01]);
        let x0 = DVector::from_vec(vec![1.0, 0.5]);
        let h = 0.05;
        for samples in [1, 2, 3, 7, 8, 9, 63, 64, 65, 300, 200_000] {
            let strided = Strided::new(a.clone(), readout.clone(), h, samples);
            assert_eq!(strided.copied, 2);
            let mut outputs = vec![Vec::new(); 3];
            // Two runs back to back, as between two events.
            let first = samples / 3;
            let state = strided.run(x0.as_slice(), &mut outputs, first);
            let end = strided.run(&state, &mut outputs, samples - first);
            for history in &outputs {
                assert_eq!(history.len(), samples);
            }
            let check = |k: usize| {
                let y = &readout * ((&a * (k as f64 * h)).exp() * &x0);
                for (r, history) in outputs.iter().enumerate() {
                    let err = (history[k] - y[r]).abs();
                    assert!(err < 1e-12, "samples {samples}, k = {k}, row {r}: {err}");
                }
            };
            let step = (samples / 500).max(1);
            (0..samples).step_by(step).for_each(check);
            check(samples - 1);
            let past = (&a * (samples as f64 * h)).exp() * &x0;
            assert!((end[0] - past[0]).abs() < 1e-12 && (end[1] - past[1]).abs() < 1e-12);
        }
        // More samples than one chunk holds at this size: several chunks were run.
        assert!(Strided::new(a, readout, h, 200_000).chunk < 200_000);
    }
}
