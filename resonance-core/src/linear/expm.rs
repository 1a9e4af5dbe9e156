//! The matrix exponential `e^X` for the transitions of every exact response.
//!
//! Small matrices use nalgebra's Padé approximant. Large ones (state matrices of
//! hundreds of DoF) use a truncated Taylor series evaluated by Paterson–Stockmeyer with
//! scaling and squaring, so the cost is matrix products only, which nalgebra hands to a
//! cache-blocked kernel; nalgebra's Padé solves with an unblocked LU, ten times slower at
//! 2000 x 2000. Before that the matrix is balanced by an exact diagonal similarity (powers
//! of two): a state matrix `[[0, I], [-M⁻¹K, -M⁻¹C]]` has a 1-norm of `‖M⁻¹K‖` but a
//! balanced norm near `2 sqrt(‖M⁻¹K‖)`, which saves most squarings.

use nalgebra::DMatrix;

/// From this many rows on, [`expm`] takes the balanced Taylor series.
const LARGE: usize = 64;

/// Taylor degree of the large-matrix series.
const DEGREE: usize = 18;

/// Largest 1-norm of the scaled matrix: the truncation error of the degree-18 series,
/// at most `sum_{k > 18} θ^k / k!`, is then 4e-17, below double rounding.
const THETA: f64 = 1.09;

/// `e^x` of a square matrix (see the module notes for the method by size).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use nalgebra::DMatrix;
/// use resonance::linear::exact::expm;
/// // 100 uncoupled oscillators x'' = -w² x: each 2x2 block is a rotation by w t.
/// let (n, t) = (100, 0.3);
/// let mut a = DMatrix::zeros(2 * n, 2 * n);
/// for i in 0..n {
///     let w = 1.0 + i as f64;
///     a[(i, n + i)] = 1.0;
///     a[(n + i, i)] = -w * w;
/// }
/// let e = expm(&(a * t));
/// let w = 37.0;
/// assert!((e[(36, 36)] - (w * t).cos()).abs() < 1e-13);
/// assert!((e[(36, n + 36)] - (w * t).sin() / w).abs() < 1e-13);
/// ```
pub fn expm(x: &DMatrix<f64>) -> DMatrix<f64> {
    exp_of(x.clone())
}

/// [`expm`] of a matrix it may overwrite (one state-size matrix fewer held at once).
pub(crate) fn exp_of(x: DMatrix<f64>) -> DMatrix<f64> {
    if x.nrows() < LARGE {
        x.exp()
    } else {
        balanced_taylor(x)
    }
}

/// The Taylor route for large matrices: balance, scale, series, square, unbalance.
fn balanced_taylor(x: DMatrix<f64>) -> DMatrix<f64> {
    let (mut b, d) = balance(x);
    let norm = one_norm(&b);
    let squarings = if norm > THETA && norm.is_finite() {
        ((norm / THETA).log2().ceil() as i32).clamp(0, 64)
    } else {
        0
    };
    b /= 2f64.powi(squarings);
    let mut e = taylor(&b);
    drop(b);
    let mut product = DMatrix::zeros(e.nrows(), e.ncols());
    for _ in 0..squarings {
        product.gemm(1.0, &e, &e, 0.0);
        std::mem::swap(&mut e, &mut product);
    }
    // e^X = D e^B D⁻¹, exact since D holds powers of two.
    for j in 0..e.ncols() {
        for i in 0..e.nrows() {
            e[(i, j)] *= d[i] / d[j];
        }
    }
    e
}

/// `sum_{k <= 18} y^k / k!` by Paterson–Stockmeyer with `z = y⁴`: Horner in z over
/// blocks of degree below four, seven products in all.
fn taylor(y: &DMatrix<f64>) -> DMatrix<f64> {
    let s = y.nrows();
    let mut coefficients = [1.0; DEGREE + 1];
    for k in 1..=DEGREE {
        coefficients[k] = coefficients[k - 1] / k as f64;
    }
    let y2 = y * y;
    let y3 = &y2 * y;
    let z = &y2 * &y2;
    let powers = [y, &y2, &y3];
    // The block of degree 4i..4i+3: c_{4i} I + c_{4i+1} y + c_{4i+2} y² + c_{4i+3} y³.
    let add_block = |into: &mut DMatrix<f64>, i: usize| {
        for (l, power) in powers.iter().enumerate() {
            if let Some(&c) = coefficients.get(4 * i + l + 1) {
                into.zip_apply(power, |a, p| *a += c * p);
            }
        }
        for k in 0..s {
            into[(k, k)] += coefficients[4 * i];
        }
    };
    let top = DEGREE / 4;
    let mut r = DMatrix::zeros(s, s);
    add_block(&mut r, top);
    let mut product = DMatrix::zeros(s, s);
    for i in (0..top).rev() {
        product.gemm(1.0, &r, &z, 0.0);
        std::mem::swap(&mut r, &mut product);
        add_block(&mut r, i);
    }
    r
}

/// `B = D⁻¹ X D` with D diagonal of powers of two chosen so that each row and column of
/// B have similar off-diagonal sums (Parlett and Reinsch, as LAPACK's `gebal` without
/// permutations); returns B and D's diagonal.
fn balance(mut b: DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let s = b.nrows();
    let mut d = vec![1.0; s];
    for _sweep in 0..100 {
        let mut converged = true;
        for i in 0..s {
            let column: f64 = b.column(i).iter().map(|v| v.abs()).sum::<f64>() - b[(i, i)].abs();
            let row: f64 = b.row(i).iter().map(|v| v.abs()).sum::<f64>() - b[(i, i)].abs();
            if column <= 0.0 || row <= 0.0 || !column.is_finite() || !row.is_finite() {
                continue;
            }
            let (mut c, mut f) = (column, 1.0);
            while c < row / 2.0 && f < 1e150 {
                f *= 2.0;
                c *= 4.0;
            }
            while c >= row * 2.0 && f > 1e-150 {
                f /= 2.0;
                c /= 4.0;
            }
            // Column i times f, row i over f: the sums become column f and row / f.
            if column * f + row / f < 0.95 * (column + row) {
                converged = false;
                d[i] *= f;
                b.column_mut(i).scale_mut(f);
                b.row_mut(i).scale_mut(1.0 / f);
            }
        }
        if converged {
            break;
        }
    }
    (b, d)
}

/// The 1-norm: the largest column sum of magnitudes.
fn one_norm(b: &DMatrix<f64>) -> f64 {
    b.column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A chain's state matrix, large enough for the Taylor route, against nalgebra's Padé.
    #[test]
    fn the_taylor_route_matches_pade_on_a_chain_state_matrix() {
        let n = 40;
        let s = 2 * n;
        let mut a = DMatrix::zeros(s, s);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            a[(n + i, i)] = if i + 1 < n { -2000.0 } else { -1000.0 };
            a[(n + i, n + i)] = -20.0 + if i + 1 == n { -10.0 } else { 0.0 };
            if i + 1 < n {
                a[(n + i, i + 1)] = 1000.0;
                a[(n + i + 1, i)] = 1000.0;
                a[(n + i, n + i + 1)] = 10.0;
                a[(n + i + 1, n + i)] = 10.0;
            }
        }
        for h in [0.001, 0.01, 0.1] {
            let x = &a * h;
            let reference = x.exp();
            let ours = balanced_taylor(x.clone());
            let scale = reference.amax();
            assert!(
                (&ours - &reference).amax() < 1e-13 * scale,
                "h = {h}: {}",
                (&ours - &reference).amax() / scale
            );
        }
    }

    #[test]
    fn balancing_is_an_exact_similarity_that_lowers_the_norm() {
        let x = DMatrix::from_row_slice(3, 3, &[1.0, 1e4, 0.0, 1e-4, 2.0, 1e3, 0.0, 1e-3, 3.0]);
        let (b, d) = balance(x.clone());
        assert!(one_norm(&b) < 0.1 * one_norm(&x));
        for i in 0..3 {
            for j in 0..3 {
                assert_eq!(b[(i, j)] * d[i] / d[j], x[(i, j)]);
            }
        }
    }
}
