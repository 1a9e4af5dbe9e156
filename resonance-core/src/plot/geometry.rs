//! The original's drawing helpers, `centered_rectangle` and `spring`, with the same
//! geometry, so course drawings carry over number for number.

/// A rectangle given by its lower-left corner (before rotation), size and rotation about
/// that corner, as matplotlib's `Rectangle` takes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CenteredRectangle {
    /// The lower-left corner `(x, y)` of the rotated rectangle.
    pub lower_left: (f64, f64),
    /// Its width along the rotated x axis.
    pub width: f64,
    /// Its height along the rotated y axis.
    pub height: f64,
    /// The rotation in degrees, counterclockwise.
    pub angle: f64,
}

impl CenteredRectangle {
    /// The four corners, counterclockwise from the lower-left one.
    pub fn corners(&self) -> [(f64, f64); 4] {
        let (s, c) = self.angle.to_radians().sin_cos();
        let (x, y) = self.lower_left;
        let (wx, wy) = (self.width * c, self.width * s);
        let (hx, hy) = (-self.height * s, self.height * c);
        [
            (x, y),
            (x + wx, y + wy),
            (x + wx + hx, y + wy + hy),
            (x + hx, y + hy),
        ]
    }
}

/// The rectangle of centre `center`, `width` by `height`, rotated by `angle` degrees
/// counterclockwise about its centre (the original's `centered_rectangle`).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::plot::centered_rectangle;
/// let r = centered_rectangle((1.0, 2.0), 2.0, 1.0, 30.0);
/// assert!((r.lower_left.0 - 0.38397459621556135).abs() < 1e-15);
/// assert!((r.lower_left.1 - 1.0669872981077806).abs() < 1e-15);
/// ```
pub fn centered_rectangle(
    center: (f64, f64),
    width: f64,
    height: f64,
    angle: f64,
) -> CenteredRectangle {
    let (s, c) = angle.to_radians().sin_cos();
    let (xc, yc) = center;
    CenteredRectangle {
        lower_left: (
            xc - width / 2.0 * c + height / 2.0 * s,
            yc - width / 2.0 * s - height / 2.0 * c,
        ),
        width,
        height,
        angle,
    }
}

/// The zig-zag polyline `(x, y)` of a spring from A = `(xa, ya)` to B = `(xb, yb)`, `w`
/// wide with `n` zig-zags: `2n + 2` points (the original's `spring`, same argument order:
/// both x values, then both y values). The points run from the leftmost end to the other;
/// `n = 0` gives the straight line from one end to the other.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::plot::spring;
/// let (x, y) = spring(0.0, 1.0, 0.0, 0.0, 0.1, 2);
/// assert_eq!(x, [0.0, 0.125, 0.375, 0.625, 0.875, 1.0]);
/// assert_eq!(y, [0.0, -0.05, 0.05, -0.05, 0.05, 0.0]);
/// ```
pub fn spring(xa: f64, xb: f64, ya: f64, yb: f64, w: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let ((xa, ya), (xb, yb)) = if xb < xa {
        ((xb, yb), (xa, ya))
    } else {
        ((xa, ya), (xb, yb))
    };
    let theta = ((yb - ya) / (xb - xa + f64::EPSILON)).atan();
    let (s, c) = theta.sin_cos();
    let d = (xb - xa).hypot(yb - ya);
    let len = 2 * n + 2;
    let mut x = vec![xa; len];
    let mut y = vec![ya; len];
    if n > 0 {
        let nf = n as f64;
        let (top_x, top_y) = (xa - w / 2.0 * s, ya + w / 2.0 * c);
        let (bottom_x, bottom_y) = (xa + w / 2.0 * s, ya - w / 2.0 * c);
        x[1] = bottom_x + d / (4.0 * nf) * c;
        y[1] = bottom_y + d / (4.0 * nf) * s;
        x[2] = top_x + 3.0 * d / (4.0 * nf) * c;
        y[2] = top_y + 3.0 * d / (4.0 * nf) * s;
        for i in 3..=2 * n {
            x[i] = x[i - 2] + d / nf * c;
            y[i] = y[i - 2] + d / nf * s;
        }
    }
    x[len - 1] = xb;
    y[len - 1] = yb;
    (x, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &[f64], b: &[f64], tol: f64) {
        assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() < tol, "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn centered_rectangle_matches_the_original() {
        let r = centered_rectangle((1.0, 2.0), 2.0, 1.0, 30.0);
        close(
            &[r.lower_left.0, r.lower_left.1],
            &[0.38397459621556135, 1.0669872981077806],
            1e-15,
        );
        assert_eq!((r.width, r.height, r.angle), (2.0, 1.0, 30.0));
        let r = centered_rectangle((0.0, 0.0), 2.7, 1.54, 0.0);
        assert_eq!(r.lower_left, (-1.35, -0.77));
        // The corners of the rotated rectangle average to its centre.
        let c = centered_rectangle((1.0, 2.0), 2.0, 1.0, 30.0).corners();
        let mean = |f: fn(&(f64, f64)) -> f64| c.iter().map(f).sum::<f64>() / 4.0;
        close(&[mean(|p| p.0), mean(|p| p.1)], &[1.0, 2.0], 1e-15);
        // The second corner is one width along the 30 degree direction.
        close(
            &[c[1].0 - c[0].0, c[1].1 - c[0].1],
            &[
                2.0 * 30f64.to_radians().cos(),
                2.0 * 30f64.to_radians().sin(),
            ],
            1e-15,
        );
    }

    #[test]
    fn spring_matches_the_original() {
        let (x, y) = spring(0.0, 1.0, 0.0, 0.0, 0.1, 2);
        close(&x, &[0.0, 0.125, 0.375, 0.625, 0.875, 1.0], 1e-15);
        close(&y, &[0.0, -0.05, 0.05, -0.05, 0.05, 0.0], 1e-15);
        let (x, y) = spring(0.0, 1.0, 0.0, 0.0, 0.1, 1);
        close(&x, &[0.0, 0.25, 0.75, 1.0], 1e-15);
        close(&y, &[0.0, -0.05, 0.05, 0.0], 1e-15);
        // Reversed endpoints are swapped so that the polyline starts on the left.
        let (x, y) = spring(1.0, 0.0, 1.0, 0.0, 0.1, 1);
        close(&x, &[0.0, 0.28536, 0.71464, 1.0], 1e-5);
        close(&y, &[0.0, 0.21464, 0.78536, 1.0], 1e-5);
    }

    #[test]
    fn vertical_and_degenerate_springs_stay_finite() {
        let (x, y) = spring(0.0, 0.0, 0.0, 2.0, 0.2, 3);
        assert_eq!(x.len(), 8);
        assert!(x.iter().chain(&y).all(|v| v.is_finite()));
        // A vertical spring zig-zags sideways by half its width.
        close(&[x[1], x[2]], &[0.1, -0.1], 1e-12);
        close(&[y[1], y[2], y[7]], &[2.0 / 12.0, 0.5, 2.0], 1e-12);
        assert_eq!(
            spring(0.0, 1.0, 0.0, 1.0, 0.1, 0),
            (vec![0.0, 1.0], vec![0.0, 1.0])
        );
    }
}
