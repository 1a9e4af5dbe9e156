//! The helpers written into the emitted source, so that it depends on nothing: the
//! fixed-size linear solver of `rhs` and `sign` (which, unlike `f64::signum`, is 0 at 0).

/// Gaussian elimination with partial pivoting over fixed-size arrays: M is small, dense
/// and, for a mechanical system, symmetric positive definite, so this is exact enough and
/// allocation-free.
const SOLVE: &str = r#"
/// Solves `a x = b` by Gaussian elimination with partial pivoting (no allocation).
#[allow(clippy::needless_range_loop)]
fn solve<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> [f64; N] {
    for c in 0..N {
        let mut p = c;
        for r in c + 1..N {
            if a[r][c].abs() > a[p][c].abs() {
                p = r;
            }
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..N {
            let f = a[r][c] / a[c][c];
            for j in c..N {
                a[r][j] -= f * a[c][j];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; N];
    for r in (0..N).rev() {
        let mut s = b[r];
        for j in r + 1..N {
            s -= a[r][j] * x[j];
        }
        x[r] = s / a[r][r];
    }
    x
}
"#;

/// The sign as the symbolic engine defines it: -1, 0 or 1 (NaN stays NaN).
const SIGN: &str = r#"
/// The sign: -1, 0 or 1 (0 at ±0, NaN for NaN).
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        x
    }
}
"#;

/// Appends the helpers the functions call.
pub(super) fn write_helpers(out: &mut String, solve: bool, sign: bool) {
    if solve {
        out.push_str(SOLVE);
    }
    if sign {
        out.push_str(SIGN);
    }
}
