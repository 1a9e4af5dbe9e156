//! Bracketed root finding (Brent's method) and maximization (golden section), on
//! functions that may fail.

use crate::error::Result;

/// A root of `f` in `[a, b]`, where `f(a)` and `f(b)` have opposite signs (or one is
/// zero): Brent's method (inverse quadratic interpolation, secant and bisection), to a
/// few units in the last place of the root.
pub(crate) fn brent(
    mut f: impl FnMut(f64) -> Result<f64>,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
) -> Result<f64> {
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.abs() < fb.abs() {
        std::mem::swap(&mut a, &mut b);
        std::mem::swap(&mut fa, &mut fb);
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut bisected = true;
    for _ in 0..200 {
        if fb == 0.0 {
            return Ok(b);
        }
        let tolerance = 2.0 * f64::EPSILON * b.abs();
        if (b - a).abs() <= tolerance {
            break;
        }
        let mut s = if fa != fc && fb != fc {
            a * fb * fc / ((fa - fb) * (fa - fc))
                + b * fa * fc / ((fb - fa) * (fb - fc))
                + c * fa * fb / ((fc - fa) * (fc - fb))
        } else {
            b - fb * (b - a) / (fb - fa)
        };
        let between = {
            let q = (3.0 * a + b) / 4.0;
            (s > q.min(b)) && (s < q.max(b))
        };
        if !between
            || (bisected && (s - b).abs() >= (b - c).abs() / 2.0)
            || (!bisected && (s - b).abs() >= (c - d).abs() / 2.0)
            || (bisected && (b - c).abs() < tolerance)
            || (!bisected && (c - d).abs() < tolerance)
        {
            s = 0.5 * (a + b);
            bisected = true;
        } else {
            bisected = false;
        }
        let fs = f(s)?;
        d = c;
        c = b;
        fc = fb;
        if (fa < 0.0) == (fs < 0.0) {
            a = s;
            fa = fs;
        } else {
            b = s;
            fb = fs;
        }
        if fa.abs() < fb.abs() {
            std::mem::swap(&mut a, &mut b);
            std::mem::swap(&mut fa, &mut fb);
        }
    }
    Ok(b)
}

/// The maximum of `f` on `[a, b]` by golden-section search, as (argument, value): the
/// argument to about the square root of the rounding unit, the value (at a smooth
/// maximum) to rounding.
pub(crate) fn golden_max(
    mut f: impl FnMut(f64) -> Result<f64>,
    (mut a, mut b): (f64, f64),
) -> Result<(f64, f64)> {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let (mut f1, mut f2) = (f(x1)?, f(x2)?);
    for _ in 0..200 {
        if (b - a).abs() <= 1e-9 * (a.abs() + b.abs()).max(f64::MIN_POSITIVE) {
            break;
        }
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(x2)?;
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(x1)?;
        }
    }
    Ok(if f1 >= f2 { (x1, f1) } else { (x2, f2) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_roots_to_rounding() {
        let f = |x: f64| Ok(x * x - 2.0);
        let r = brent(f, (0.0, -2.0), (2.0, 2.0)).unwrap();
        assert!((r - 2f64.sqrt()).abs() <= 4.0 * f64::EPSILON, "{r}");
        let g = |x: f64| Ok(x.cos() - x);
        let r = brent(g, (0.0, 1.0), (1.0, 1f64.cos() - 1.0)).unwrap();
        assert!((r.cos() - r).abs() < 1e-15);
    }

    #[test]
    fn golden_section_reaches_the_maximum_value() {
        let (x, v) = golden_max(|x: f64| Ok(-(x - 0.3).powi(2) + 5.0), (0.0, 1.0)).unwrap();
        // The argument to about the square root of the rounding unit, the value to rounding.
        assert!((x - 0.3).abs() < 1e-7 && (v - 5.0).abs() < 1e-15, "{x} {v}");
    }
}
