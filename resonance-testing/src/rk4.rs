//! The classical fourth-order Runge-Kutta method with a fixed step, for x' = f(t, x):
//!
//! ```text
//! k1 = f(t, x)
//! k2 = f(t + h/2, x + h/2 k1)
//! k3 = f(t + h/2, x + h/2 k2)
//! k4 = f(t + h, x + h k3)
//! x(t + h) = x + (k1 + 2 k2 + 2 k3 + k4) h/6
//! ```
//!
//! It shares no code with the library's integrators, so the tests can check the exact
//! responses against it, and the benchmarks time it as the baseline a student would write.
//! [`step`] is one step; [`uniform`] steps a uniform grid and [`at_times`] the intervals of
//! given sample times. The arithmetic is written once, in [`State`], in the order above,
//! so every caller gets the same numbers as the hand-written loops these replace.

use nalgebra::DVector;

/// A state the RK4 can advance: a fixed-size array (any number of components) or a
/// nalgebra vector.
pub trait State: Clone {
    /// `self + s k`, the state a stage evaluates the rate at.
    fn stage(&self, s: f64, k: &Self) -> Self;

    /// `self += (k1 + 2 k2 + 2 k3 + k4) h/6`, the step from the four rates.
    fn advance(&mut self, h: f64, k: [Self; 4]);
}

impl<const N: usize> State for [f64; N] {
    #[inline]
    fn stage(&self, s: f64, k: &Self) -> Self {
        std::array::from_fn(|j| self[j] + s * k[j])
    }

    #[inline]
    fn advance(&mut self, h: f64, [k1, k2, k3, k4]: [Self; 4]) {
        for j in 0..N {
            self[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
}

impl State for DVector<f64> {
    #[inline]
    fn stage(&self, s: f64, k: &Self) -> Self {
        self + k * s
    }

    #[inline]
    fn advance(&mut self, h: f64, [k1, k2, k3, k4]: [Self; 4]) {
        *self += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
}

/// One RK4 step of `h` from `x` at `t`, in place.
#[inline]
pub fn step<S: State>(f: &impl Fn(f64, &S) -> S, t: f64, x: &mut S, h: f64) {
    let k1 = f(t, x);
    let k2 = f(t + h / 2.0, &x.stage(h / 2.0, &k1));
    let k3 = f(t + h / 2.0, &x.stage(h / 2.0, &k2));
    let k4 = f(t + h, &x.stage(h, &k3));
    x.advance(h, [k1, k2, k3, k4]);
}

/// `samples` samples of `substeps` steps of `h` each, from `x0` at `t0`: the state at
/// `t0` and after every sample, `samples + 1` states. Step `i` starts at `t0 + i h`.
pub fn uniform<S: State>(
    f: impl Fn(f64, &S) -> S,
    t0: f64,
    x0: S,
    h: f64,
    substeps: usize,
    samples: usize,
) -> Vec<S> {
    let mut out = Vec::with_capacity(samples + 1);
    let mut x = x0;
    out.push(x.clone());
    for sample in 0..samples {
        for s in 0..substeps {
            let i = sample * substeps + s;
            step(&f, t0 + i as f64 * h, &mut x, h);
        }
        out.push(x.clone());
    }
    out
}

/// `substeps` equal steps across each interval of `times`, from `x0` at `times[0]`: the
/// state at every one of `times`. Each interval is split on its own, so a non-uniform
/// grid, or one that is uniform only up to rounding, is followed exactly.
pub fn at_times<S: State>(
    f: impl Fn(f64, &S) -> S,
    x0: S,
    times: &[f64],
    substeps: usize,
) -> Vec<S> {
    let mut out = Vec::with_capacity(times.len());
    let mut x = x0;
    out.push(x.clone());
    for pair in times.windows(2) {
        let h = (pair[1] - pair[0]) / substeps as f64;
        for s in 0..substeps {
            step(&f, pair[0] + s as f64 * h, &mut x, h);
        }
        out.push(x.clone());
    }
    out
}
