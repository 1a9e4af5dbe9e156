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

/// The free response of `m x'' + c x' + k x = 0` on `times`, with x(times[0]) = x0 and
/// x'(times[0]) = v0: positions, speeds and accelerations.
pub fn sdof_free(m: f64, c: f64, k: f64, x0: f64, v0: f64, times: &[f64]) -> [Vec<f64>; 3] {
    let (sigma, kappa) = (c / (2.0 * m), k / m);
    let t0 = times.first().copied().unwrap_or(0.0);
    let mut x = Vec::with_capacity(times.len());
    let mut v = Vec::with_capacity(times.len());
    let mut a = Vec::with_capacity(times.len());
    for &t in times {
        let (xi, vi) = sdof_state(sigma, kappa, x0, v0, t - t0);
        x.push(xi);
        v.push(vi);
        a.push(-2.0 * sigma * vi - kappa * xi);
    }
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

/// The free response of x' = A x on the evenly spaced `times`, from `x0` at `times[0]`:
/// one exact transition matrix e^(A h) for the step h, applied sample after sample
/// (exact for any A, defective ones included). Returns one vector per state, plus the
/// derivative of every state.
pub fn transition_free(
    a: &DMatrix<f64>,
    x0: &DVector<f64>,
    times: &[f64],
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let s = a.nrows();
    let mut states = vec![Vec::with_capacity(times.len()); s];
    let mut rates = vec![Vec::with_capacity(times.len()); s];
    let h = if times.len() > 1 {
        times[1] - times[0]
    } else {
        0.0
    };
    let phi = (a * h).exp();
    let mut x = x0.clone();
    let mut next = DVector::zeros(s);
    let mut dx = DVector::zeros(s);
    for k in 0..times.len() {
        if k > 0 {
            next.gemv(1.0, &phi, &x, 0.0);
            std::mem::swap(&mut x, &mut next);
        }
        dx.gemv(1.0, a, &x, 0.0);
        for i in 0..s {
            states[i].push(x[i]);
            rates[i].push(dx[i]);
        }
    }
    (states, rates)
}
