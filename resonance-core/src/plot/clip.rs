//! Clipping shapes to the axis box before they are drawn: segments (Liang-Barsky),
//! polylines and polygons (Sutherland-Hodgman).

use crate::plot::canvas::P;

/// The axis box shapes are clipped to.
pub(crate) struct Clip {
    pub(crate) xa: f64,
    pub(crate) xb: f64,
    pub(crate) ya: f64,
    pub(crate) yb: f64,
}

impl Clip {
    pub(crate) fn contains(&self, p: P) -> bool {
        (self.xa..=self.xb).contains(&p.0) && (self.ya..=self.yb).contains(&p.1)
    }

    /// The part of segment `a`-`b` inside the box (Liang-Barsky), if any.
    fn segment(&self, a: P, b: P) -> Option<(P, P)> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, a.0 - self.xa),
            (dx, self.xb - a.0),
            (-dy, a.1 - self.ya),
            (dy, self.yb - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        // Unclipped ends are kept exactly, so consecutive segments stay joined.
        let at = |t: f64| {
            if t <= 0.0 {
                a
            } else if t >= 1.0 {
                b
            } else {
                (a.0 + t * dx, a.1 + t * dy)
            }
        };
        (t0 <= t1).then(|| (at(t0), at(t1)))
    }

    /// The visible pieces of a polyline.
    pub(crate) fn polyline(&self, points: &[P]) -> Vec<Vec<P>> {
        let mut pieces: Vec<Vec<P>> = Vec::new();
        let mut current: Vec<P> = Vec::new();
        for w in points.windows(2) {
            match self.segment(w[0], w[1]) {
                Some((a, b)) => {
                    if current.last() != Some(&a) {
                        if current.len() > 1 {
                            pieces.push(std::mem::take(&mut current));
                        }
                        current.clear();
                        current.push(a);
                    }
                    current.push(b);
                }
                None => {
                    if current.len() > 1 {
                        pieces.push(std::mem::take(&mut current));
                    }
                    current.clear();
                }
            }
        }
        if current.len() > 1 {
            pieces.push(current);
        }
        pieces
    }

    /// The polygon clipped to the box (Sutherland-Hodgman).
    pub(crate) fn polygon(&self, points: &[P]) -> Vec<P> {
        type Inside = fn(&Clip, P) -> bool;
        type Cut = fn(&Clip, P, P) -> P;
        let edges: [(Inside, Cut); 4] = [
            (|c, p| p.0 >= c.xa, |c, a, b| at_x(a, b, c.xa)),
            (|c, p| p.0 <= c.xb, |c, a, b| at_x(a, b, c.xb)),
            (|c, p| p.1 >= c.ya, |c, a, b| at_y(a, b, c.ya)),
            (|c, p| p.1 <= c.yb, |c, a, b| at_y(a, b, c.yb)),
        ];
        let mut out = points.to_vec();
        for (inside, cut) in edges {
            let input = std::mem::take(&mut out);
            for (i, &p) in input.iter().enumerate() {
                let prev = input[(i + input.len() - 1) % input.len()];
                match (inside(self, prev), inside(self, p)) {
                    (true, true) => out.push(p),
                    (true, false) => out.push(cut(self, prev, p)),
                    (false, true) => {
                        out.push(cut(self, prev, p));
                        out.push(p);
                    }
                    (false, false) => {}
                }
            }
        }
        out
    }
}

fn at_x(a: P, b: P, x: f64) -> P {
    let t = (x - a.0) / (b.0 - a.0);
    (x, a.1 + t * (b.1 - a.1))
}

fn at_y(a: P, b: P, y: f64) -> P {
    let t = (y - a.1) / (b.1 - a.1);
    (a.0 + t * (b.0 - a.0), y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping() {
        let clip = Clip {
            xa: 0.0,
            xb: 1.0,
            ya: 0.0,
            yb: 1.0,
        };
        assert_eq!(
            clip.segment((-1.0, 0.5), (2.0, 0.5)),
            Some(((0.0, 0.5), (1.0, 0.5)))
        );
        assert_eq!(clip.segment((-1.0, 2.0), (2.0, 2.0)), None);
        let pieces = clip.polyline(&[(0.5, 0.5), (0.5, 2.0), (0.7, 2.0), (0.7, 0.5)]);
        assert_eq!(pieces.len(), 2);
        let square = clip.polygon(&[(0.5, 0.5), (1.5, 0.5), (1.5, 1.5), (0.5, 1.5)]);
        assert!(square.iter().all(|p| clip.contains(*p)));
        assert_eq!(square.len(), 4);
        assert!(clip
            .polygon(&[(2.0, 2.0), (3.0, 2.0), (3.0, 3.0)])
            .is_empty());
    }
}
