//! Exact free responses: closed forms for one degree of freedom, the matrix exponential
//! for many. Nothing here integrates numerically.

use nalgebra::{DMatrix, DVector};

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
/// The transition matrices e^(A j h), j = 1..64, are computed once; each block of 64
/// samples then follows from the block's first state with no rounding carried from sample
/// to sample inside the block. Coefficients are stored so that every inner loop runs along
/// contiguous time samples, which the compiler vectorizes.
pub fn transition_free(a: &DMatrix<f64>, x0: &DVector<f64>, times: &[f64]) -> Vec<Vec<f64>> {
    let s = a.nrows();
    let n = times.len();
    let h = if n > 1 {
        (times[n - 1] - times[0]) / (n - 1) as f64
    } else {
        0.0
    };
    let block = BLOCK.min(n.saturating_sub(1)).max(1);
    let phi = (a * h).exp();
    // coefficients[(i * s + l) * block + j] = (e^(A (j + 1) h))[(i, l)]
    let mut coefficients = vec![0.0; s * s * block];
    let mut power = phi.clone();
    for j in 0..block {
        for i in 0..s {
            for l in 0..s {
                coefficients[(i * s + l) * block + j] = power[(i, l)];
            }
        }
        power = &phi * &power;
    }
    let mut states = vec![vec![0.0; n]; s];
    if n == 0 {
        return states;
    }
    for (history, &x) in states.iter_mut().zip(x0.iter()) {
        history[0] = x;
    }
    let mut start = vec![0.0; s];
    let mut first = 0;
    while first + 1 < n {
        let count = block.min(n - 1 - first);
        for (value, history) in start.iter_mut().zip(&states) {
            *value = history[first];
        }
        for (i, history) in states.iter_mut().enumerate() {
            let out = &mut history[first + 1..first + 1 + count];
            out.fill(0.0);
            for (l, &x) in start.iter().enumerate() {
                let c = &coefficients[(i * s + l) * block..(i * s + l) * block + count];
                for (o, c) in out.iter_mut().zip(c) {
                    *o += c * x;
                }
            }
        }
        first += count;
    }
    states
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
