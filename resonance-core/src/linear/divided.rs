//! Divided differences of the exponential, accurate for any nodes, confluent ones included.
//!
//! The response of `m x'' + c x' + k x = Re(F e^(i w t))` from rest is
//! `Re(F e^(i w t0) E2(tau)) / m`, where `E2(tau) = e^(z tau)[i w, r1, r2]` is the second
//! divided difference of `z -> e^(z tau)` at the forcing node `i w` and the characteristic
//! roots `r1`, `r2`. It is one entire function of the three nodes: the undamped resonance
//! (`i w = r1`), critical damping (`r1 = r2`) and a constant force without stiffness
//! (`0 = r1`) are its confluent cases, not special formulas. Evaluated naively it cancels
//! catastrophically near those cases; here clustered nodes are summed as a Taylor series
//! about their centroid and spread nodes by the recurrence, whose terms then differ.

use nalgebra::Complex;

type C = Complex<f64>;

/// Nodes closer than this (in `w = z tau` units) are summed as a series.
const CLUSTER: f64 = 1.0;

/// `phi1(z) = (e^z - 1) / z` for `|z| < 1` (and `phi1(0) = 1`), as its series.
fn phi1(z: C) -> C {
    // sum z^n / (n + 1)!: 20 terms reach 1/21! ~ 2e-20.
    let mut term = C::new(1.0, 0.0);
    let mut sum = term;
    for n in 1..21 {
        term *= z / (n as f64 + 1.0);
        sum += term;
        if term.norm_sqr() <= 1e-36 * sum.norm_sqr() {
            break;
        }
    }
    sum
}

/// `e^w[a, b] = (e^a - e^b) / (a - b)`, `e^a` when `a = b`.
#[cfg(test)]
fn exp_dd1(a: C, b: C) -> C {
    dd1(&Node::new(a), &Node::new(b))
}

/// A node `w` with its exponential, so that nodes shared between several divided
/// differences are exponentiated once.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Node {
    /// The node.
    pub w: C,
    /// `e^w`.
    pub e: C,
}

impl Node {
    pub(crate) fn new(w: C) -> Self {
        Self { w, e: w.exp() }
    }
}

/// `e^w[a, b]` from nodes with their exponentials: the direct quotient when the nodes are
/// at least [`CLUSTER`] apart, the series of `phi1` about the one with the larger real
/// part otherwise.
pub(crate) fn dd1(a: &Node, b: &Node) -> C {
    let (lo, hi) = if a.w.re > b.w.re { (b, a) } else { (a, b) };
    let z = lo.w - hi.w;
    if z.norm_sqr() < CLUSTER * CLUSTER {
        hi.e * phi1(z)
    } else {
        (a.e - b.e) / (a.w - b.w)
    }
}

/// `e^w[w0, w1, w2]` from nodes with their exponentials, symmetric in its nodes.
pub(crate) fn dd2(a: &Node, b: &Node, c: &Node) -> C {
    // Squared distances: no square roots on the way.
    let d01 = (a.w - b.w).norm_sqr();
    let d02 = (a.w - c.w).norm_sqr();
    let d12 = (b.w - c.w).norm_sqr();
    let spread = d01.max(d02).max(d12);
    if spread <= CLUSTER * CLUSTER {
        return cluster_dd2(a.w, b.w, c.w);
    }
    // The farthest pair goes outside: f[p, m, q] = (f[p, m] - f[m, q]) / (p - q).
    let (p, m, q) = if spread == d02 {
        (a, b, c)
    } else if spread == d01 {
        (a, c, b)
    } else {
        (b, a, c)
    };
    (dd1(p, m) - dd1(m, q)) / (p.w - q.w)
}

/// `e^w[w0, w1, w2]`, symmetric in its nodes, `e^a / 2` when all three equal `a`.
#[cfg(test)]
fn exp_dd2(w0: C, w1: C, w2: C) -> C {
    dd2(&Node::new(w0), &Node::new(w1), &Node::new(w2))
}

/// The series `e^c sum_n h_n(d0, d1, d2) / (n + 2)!` about the centroid `c`, where `h_n` is
/// the complete homogeneous symmetric polynomial of degree n of the offsets `d_j = w_j - c`
/// (all within 2/3 of [`CLUSTER`]).
fn cluster_dd2(w0: C, w1: C, w2: C) -> C {
    let c = (w0 + w1 + w2) / 3.0;
    let (d0, d1, d2) = (w0 - c, w1 - c, w2 - c);
    // p_n = d0^n, q_n = h_n(d0, d1), r_n = h_n(d0, d1, d2).
    // |h_n| <= C(n + 2, 2) rho^n, so the tail is bounded by its first omitted term (terms
    // themselves can vanish by symmetry: h_1 = 0 about the centroid).
    let rho = d0.norm_sqr().max(d1.norm_sqr()).max(d2.norm_sqr()).sqrt();
    let (mut p, mut q, mut r) = (C::new(1.0, 0.0), C::new(1.0, 0.0), C::new(1.0, 0.0));
    let mut factorial = 2.0;
    let mut power = 1.0;
    let mut sum = r / factorial;
    for n in 1..40 {
        p *= d0;
        q = p + d1 * q;
        r = q + d2 * r;
        let k = n as f64;
        factorial *= k + 2.0;
        power *= rho;
        sum += r / factorial;
        let bound = (k + 2.0) * (k + 3.0) / 2.0 * power * rho / (factorial * (k + 3.0));
        if bound <= 1e-17 * sum.norm() {
            break;
        }
    }
    c.exp() * sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    fn close(a: C, b: C, rel: f64) -> bool {
        (a - b).norm() <= rel * a.norm().max(b.norm()).max(1e-300)
    }

    /// The independent reference: f[w0, w1, w2] is the (0, 2) entry of f(T) for the
    /// bidiagonal T with the nodes on the diagonal and ones above it.
    fn by_matrix_exponential(w0: C, w1: C, w2: C) -> C {
        let (o, z) = (C::new(1.0, 0.0), C::new(0.0, 0.0));
        let t = Matrix3::new(w0, o, z, z, w1, o, z, z, w2);
        t.exp()[(0, 2)]
    }

    #[test]
    fn confluent_closed_forms() {
        let a = C::new(-0.3, 2.0);
        assert!(close(exp_dd2(a, a, a), a.exp() / 2.0, 1e-15));
        let b = C::new(4.0, -7.0);
        // f[a, a, b] = (e^b - e^a - (b - a) e^a) / (b - a)^2.
        let h = b - a;
        let expected = (b.exp() - a.exp() - h * a.exp()) / (h * h);
        assert!(close(exp_dd2(a, a, b), expected, 1e-14));
        assert!(close(exp_dd2(b, a, a), expected, 1e-14));
        assert!(close(exp_dd1(a, a), a.exp(), 1e-15));
        let zero = C::new(0.0, 0.0);
        assert_eq!(exp_dd2(zero, zero, zero), C::new(0.5, 0.0));
    }

    #[test]
    fn matches_the_matrix_exponential() {
        let mut seed = 0x2545f4914f6cdd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for scale in [1e-3, 0.3, 1.0, 3.0, 20.0] {
            for _ in 0..200 {
                let mut w = || C::new(scale * next(), scale * next());
                let (w0, w1, w2) = (w(), w(), w());
                let got = exp_dd2(w0, w1, w2);
                let reference = by_matrix_exponential(w0, w1, w2);
                assert!(
                    close(got, reference, 1e-11),
                    "{w0} {w1} {w2}: {got} vs {reference}"
                );
            }
        }
    }

    #[test]
    fn continuous_across_confluence() {
        // An undamped resonance approached from both sides, at a late time.
        let tau = 1000.0;
        let w = 10.0;
        let at = exp_dd2(
            C::new(0.0, w * tau),
            C::new(0.0, w * tau),
            C::new(0.0, -w * tau),
        );
        for eps in [1e-13, 1e-10, 1e-7] {
            let near = exp_dd2(
                C::new(0.0, w * (1.0 + eps) * tau),
                C::new(0.0, w * tau),
                C::new(0.0, -w * tau),
            );
            // The derivative in the node is about tau / 2 times the value.
            assert!(
                close(near, at, 2.0 * eps * w * tau + 1e-13),
                "{eps}: {near} vs {at}"
            );
        }
        // Near-critical real nodes.
        let a = C::new(-2.0, 0.0);
        let exact = exp_dd2(C::new(0.0, 1.0), a, a);
        let near = exp_dd2(C::new(0.0, 1.0), a + 1e-9, a - 1e-9);
        assert!(close(near, exact, 1e-15));
    }

    #[test]
    fn decaying_nodes_do_not_overflow() {
        let got = exp_dd2(
            C::new(0.0, 3.0e4),
            C::new(-2.0e4, 1.0e3),
            C::new(-2.0e4, -1.0e3),
        );
        assert!(got.re.is_finite() && got.im.is_finite() && got.norm() > 0.0);
    }
}
