//! Exact free responses: closed forms for one degree of freedom, the matrix exponential
//! for many ([`expm`]; [`Strategy`] for how large systems are stepped). Nothing here
//! integrates numerically.

use nalgebra::{DMatrix, DVector};

pub use super::expm::expm;
pub use super::stepped::Strategy;
use super::stepped::{blocked_length, Transition};

/// Below this |d| tau^2 the cos/sin (or cosh/sinh) pair is summed as a power series, which
/// stays accurate as the damped frequency goes to zero (near critical damping).
const SERIES_LIMIT: f64 = 0.1;

/// `C(tau)` and `S(tau)` for `d = k/m - sigma^2`: C'' = -d C with C(0) = 1, C'(0) = 0, and
/// S = integral of C, i.e. cos(w tau), sin(w tau)/w for d = w^2 > 0, their hyperbolic
/// counterparts for d < 0, and 1, tau for d = 0. Only called for |d| tau^2 < SERIES_LIMIT.
fn series(d: f64, tau: f64) -> (f64, f64) {
    let z = -d * tau * tau;
    let (mut c_term, mut s_term) = (1.0, tau);
    let (mut c, mut s) = (1.0, tau);
    for j in 1..30 {
        let j = j as f64;
        c_term *= z / ((2.0 * j - 1.0) * (2.0 * j));
        s_term *= z / ((2.0 * j) * (2.0 * j + 1.0));
        c += c_term;
        s += s_term;
        if c_term.abs() <= 1e-18 * c.abs() && s_term.abs() <= 1e-18 * s.abs() {
            break;
        }
    }
    (c, s)
}

/// Position and speed at `tau` after a state (x0, v0) of `x'' + 2 sigma x' + kappa x = 0`.
///
/// Written as e^(-sigma tau) [x0 C + (v0 + sigma x0) S] for position and
/// e^(-sigma tau) [v0 C - (sigma v0 + kappa x0) S] for speed; in the diverging-exponential
/// case the exponentials are combined first so that e^(-sigma tau) cosh(w tau) never
/// overflows on the way to a finite answer, and the two roots are formed without
/// cancellation.
pub fn sdof_state(sigma: f64, kappa: f64, x0: f64, v0: f64, tau: f64) -> (f64, f64) {
    let d = kappa - sigma * sigma;
    if (d * tau * tau).abs() < SERIES_LIMIT {
        let (c, s) = series(d, tau);
        let e = (-sigma * tau).exp();
        return (
            e * (x0 * c + (v0 + sigma * x0) * s),
            e * (v0 * c - (sigma * v0 + kappa * x0) * s),
        );
    }
    if d > 0.0 {
        let w = d.sqrt();
        let (sin, cos) = (w * tau).sin_cos();
        let (c, s) = (cos, sin / w);
        let e = (-sigma * tau).exp();
        return (
            e * (x0 * c + (v0 + sigma * x0) * s),
            e * (v0 * c - (sigma * v0 + kappa * x0) * s),
        );
    }
    // Real roots r1 > r2 of r^2 + 2 sigma r + kappa = 0, their product kappa used for the
    // one that would cancel.
    let w = (-d).sqrt();
    let (r1, r2) = if sigma > 0.0 {
        let r2 = -sigma - w;
        (kappa / r2, r2)
    } else {
        let r1 = -sigma + w;
        (r1, kappa / r1)
    };
    let (e1, e2) = ((r1 * tau).exp(), (r2 * tau).exp());
    // x = A e1 + B e2 with A + B = x0 and A r1 + B r2 = v0.
    let a = (v0 - r2 * x0) / (2.0 * w);
    let b = (r1 * x0 - v0) / (2.0 * w);
    (a * e1 + b * e2, a * r1 * e1 + b * r2 * e2)
}

/// Samples per block: inside a block every sample is one exact transition away from the
/// block's first state, so rounding does not build up sample after sample.
const BLOCK: usize = 64;

/// The free response of `m x'' + c x' + k x = 0` on the evenly spaced `times`, with
/// `x = x0` and `x' = v0` at the first time: positions, speeds and accelerations.
///
/// Each block starts from the closed form evaluated at its own time; the samples inside
/// it apply the closed-form transition matrices Phi(j h), computed once, so the cost is a
/// few multiplications per sample while the error stays at the closed form's.
pub fn sdof_free(m: f64, c: f64, k: f64, x0: f64, v0: f64, times: &[f64]) -> [Vec<f64>; 3] {
    let (sigma, kappa) = (c / (2.0 * m), k / m);
    let n = times.len();
    let t0 = times.first().copied().unwrap_or(0.0);
    let h = if n > 1 {
        (times[n - 1] - t0) / (n - 1) as f64
    } else {
        0.0
    };
    // Phi(j h) = [[x from x0, x from v0], [v from x0, v from v0]].
    let phi: Vec<[f64; 4]> = (0..BLOCK.min(n))
        .map(|j| {
            let tau = j as f64 * h;
            let (xx, vx) = sdof_state(sigma, kappa, 1.0, 0.0, tau);
            let (xv, vv) = sdof_state(sigma, kappa, 0.0, 1.0, tau);
            [xx, xv, vx, vv]
        })
        .collect();
    let mut x = Vec::with_capacity(n);
    let mut v = Vec::with_capacity(n);
    for start in (0..n).step_by(BLOCK) {
        let (xs, vs) = sdof_state(sigma, kappa, x0, v0, start as f64 * h);
        for p in &phi[..BLOCK.min(n - start)] {
            x.push(p[0] * xs + p[1] * vs);
            v.push(p[2] * xs + p[3] * vs);
        }
    }
    let a = x
        .iter()
        .zip(&v)
        .map(|(x, v)| -2.0 * sigma * v - kappa * x)
        .collect();
    [x, v, a]
}

/// The state matrix A = [[0, I], [-M^-1 K, -M^-1 C]] of `M v' + C v + K x = 0` given
/// M^-1 K and M^-1 C.
pub fn state_matrix(minv_k: &DMatrix<f64>, minv_c: &DMatrix<f64>) -> DMatrix<f64> {
    let n = minv_k.nrows();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n)).copy_from(&(-minv_k));
    a.view_mut((n, n), (n, n)).copy_from(&(-minv_c));
    a
}

/// The free response of x' = A x on the evenly spaced `times`, from `x0` at the first time
/// (exact for any A, defective ones included): one history per state.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use nalgebra::{DMatrix, DVector};
/// use resonance::linear::exact::transition_free;
/// // x' = v, v' = -x from (1, 0): x = cos t.
/// let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, 0.0]);
/// let times: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
/// let states = transition_free(&a, &DVector::from_vec(vec![1.0, 0.0]), &times);
/// assert!((states[0][1000] - 10.0f64.cos()).abs() < 1e-13);
/// ```
pub fn transition_free(a: &DMatrix<f64>, x0: &DVector<f64>, times: &[f64]) -> Vec<Vec<f64>> {
    transition_readout(a, &DMatrix::identity(a.nrows(), a.nrows()), x0, times)
}

/// Samples per register tile of [`transition_readout`]'s inner loop.
const TILE: usize = 16;

/// The outputs `y = R x` of x' = A x on the evenly spaced `times`, from `x0` at the first
/// time: one history per row of the readout `R` (the states themselves, accelerations,
/// forces: anything linear in the state, computed in the same pass).
///
/// For small systems the matrices `R e^(A j h)`, j < 64, are computed once and stored
/// along time, so a block of 64 samples is a product of contiguous coefficient rows with
/// the block's first state, summed in registers sixteen samples at a time; each block's
/// first state is `e^(A 64 h)` times the previous one, so rounding is carried from block
/// to block, never from sample to sample. Fewer samples per block are stored as the
/// system grows, and past a few state-size matrices' worth the samples are stepped one
/// transition `e^(A h)` at a time, in strides (see [`Strategy`]): memory stays a few
/// state-size matrices plus the output, whatever the size and duration.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use nalgebra::{DMatrix, DVector};
/// use resonance::linear::exact::transition_readout;
/// // x' = v, v' = -x: read out the acceleration -x only.
/// let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, 0.0]);
/// let times: Vec<f64> = (0..=100).map(|k| k as f64 * 0.1).collect();
/// let acc = transition_readout(&a, &a.rows(1, 1).into_owned(), &DVector::from_vec(vec![1.0, 0.0]), &times);
/// assert!((acc[0][100] + 10.0f64.cos()).abs() < 1e-13);
/// ```
pub fn transition_readout(
    a: &DMatrix<f64>,
    readout: &DMatrix<f64>,
    x0: &DVector<f64>,
    times: &[f64],
) -> Vec<Vec<f64>> {
    transition_readout_with(a.clone(), readout.clone(), x0, times, Strategy::Automatic)
}

/// [`transition_readout`] by the propagation `strategy` (`Modal` steps as `Automatic`),
/// taking `a` and `readout` so that large ones are freed before the exponential.
#[doc(hidden)]
pub fn transition_readout_with(
    a: DMatrix<f64>,
    readout: DMatrix<f64>,
    x0: &DVector<f64>,
    times: &[f64],
    strategy: Strategy,
) -> Vec<Vec<f64>> {
    let n = times.len();
    let h = if n > 1 {
        (times[n - 1] - times[0]) / (n - 1) as f64
    } else {
        0.0
    };
    let mut outputs: Vec<Vec<f64>> = (0..readout.nrows())
        .map(|_| Vec::with_capacity(n))
        .collect();
    let x0: Vec<f64> = x0.iter().copied().collect();
    Transition::new(a, readout, h, n, strategy).run(&x0, &mut outputs, n);
    outputs
}

/// The precomputed transitions of [`transition_readout`] for one step `h`, reusable for
/// several runs of samples (the forced responses restart after each event).
pub(crate) struct Blocked {
    s: usize,
    block: usize,
    tiles: usize,
    /// One panel of s x TILE coefficients per readout row and tile of samples, zero
    /// padded past the block: `panel[l * TILE + q] = (R e^(A j h))[(r, l)]` for
    /// `j = tile * TILE + q`.
    coefficients: Vec<f64>,
    /// e^(A j h) row-major for j = 0..=block: the steps to the next run's first state.
    powers: Vec<Vec<f64>>,
}

impl Blocked {
    /// Transitions for runs of up to `samples` samples (blocks are no longer than that).
    pub(crate) fn new(a: &DMatrix<f64>, readout: &DMatrix<f64>, h: f64, samples: usize) -> Self {
        let (s, m) = (a.nrows(), readout.nrows());
        let block = blocked_length(s, m, samples, BLOCK);
        let tiles = block.div_ceil(TILE);
        let panel = s * TILE;
        let mut coefficients = vec![0.0; m * tiles * panel];
        let phi = (a * h).exp();
        let mut power = DMatrix::identity(s, s);
        let mut powers = Vec::with_capacity(block + 1);
        for j in 0..=block {
            powers.push(power.transpose().as_slice().to_vec());
            if j == block {
                break;
            }
            let rows = readout * &power;
            let (tile, q) = (j / TILE, j % TILE);
            for r in 0..m {
                for l in 0..s {
                    coefficients[(r * tiles + tile) * panel + l * TILE + q] = rows[(r, l)];
                }
            }
            power = &phi * &power;
        }
        Self {
            s,
            block,
            tiles,
            coefficients,
            powers,
        }
    }

    /// Appends `samples` samples to every output history, from the state `x0` at the
    /// first of them, and returns the state one step past the last. Appending (to
    /// reserved histories) writes each value once: no zero fill, no copy.
    pub(crate) fn run(&self, x0: &[f64], outputs: &mut [Vec<f64>], samples: usize) -> Vec<f64> {
        let (s, tiles, panel) = (self.s, self.tiles, self.s * TILE);
        let mut state = x0.to_vec();
        let mut next = vec![0.0; s];
        let mut done = 0;
        loop {
            let count = self.block.min(samples - done);
            for (r, history) in outputs.iter_mut().enumerate() {
                let panels = &self.coefficients[r * tiles * panel..(r + 1) * tiles * panel];
                for (start, panel) in (0..count).step_by(TILE).zip(panels.chunks_exact(panel)) {
                    let mut sum = [0.0; TILE];
                    for (c, &x) in panel.chunks_exact(TILE).zip(&state) {
                        for (sum, c) in sum.iter_mut().zip(c) {
                            *sum += c * x;
                        }
                    }
                    if count - start >= TILE {
                        // A whole tile: a fixed-size copy the compiler inlines.
                        history.extend_from_slice(&sum);
                    } else {
                        history.extend_from_slice(&sum[..count - start]);
                    }
                }
            }
            // The same sums in the same order as the outputs, so a state read out at a
            // sample and the state carried to it agree to the bit.
            for (o, row) in next.iter_mut().zip(self.powers[count].chunks_exact(s)) {
                let mut sum = 0.0;
                for (p, x) in row.iter().zip(&state) {
                    sum += p * x;
                }
                *o = sum;
            }
            std::mem::swap(&mut state, &mut next);
            done += count;
            if done >= samples {
                return state;
            }
        }
    }
}

/// `rows * histories`: output history i is the sum over j of rows[(i, j)] times history j
/// (for example the accelerations from the lower rows of the state matrix). Works through
/// the samples in cache-sized chunks.
pub fn combine(rows: &DMatrix<f64>, histories: &[Vec<f64>]) -> Vec<Vec<f64>> {
    const CHUNK: usize = 512;
    let n = histories.first().map_or(0, Vec::len);
    let mut out = vec![vec![0.0; n]; rows.nrows()];
    for start in (0..n).step_by(CHUNK) {
        let end = (start + CHUNK).min(n);
        for (i, o) in out.iter_mut().enumerate() {
            let o = &mut o[start..end];
            for (j, history) in histories.iter().enumerate() {
                let c = rows[(i, j)];
                if c != 0.0 {
                    for (o, x) in o.iter_mut().zip(&history[start..end]) {
                        *o += c * x;
                    }
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readouts_match_the_exponential_at_every_sample_for_any_length() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, -0.4]);
        let x0 = DVector::from_vec(vec![1.0, 0.5]);
        let readout = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 1.0, -4.0, -0.4]);
        for n in [0, 1, 2, 15, 16, 17, 64, 65, 200] {
            let times: Vec<f64> = (0..n).map(|k| 0.05 * k as f64).collect();
            let out = transition_readout(&a, &readout, &x0, &times);
            assert_eq!(out.len(), 3);
            for (r, history) in out.iter().enumerate() {
                assert_eq!(history.len(), n);
                for (k, &t) in times.iter().enumerate() {
                    let y = &readout * ((&a * t).exp() * &x0);
                    assert!((history[k] - y[r]).abs() < 1e-13, "n = {n}, k = {k}");
                }
            }
        }
    }
}
