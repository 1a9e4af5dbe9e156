//! Generators: each [`Forcing`] input realised as a small linear system `z' = S z` whose
//! output `c . z` is the force, with the events where its state is set or the speeds jump.
//!
//! Polynomials are chains of integrators, sinusoids rotations, steps and ramps
//! integrators switched on at their times; samples and closures are a first-order hold,
//! a (value, slope) pair the response overwrites at every step boundary. The augmented
//! response (`augmented`) stacks these next to the system's state.

use nalgebra::DMatrix;

use super::inputs::{closure_slots, Forcing, Kind};
use crate::error::Result;
use crate::parameters::{Parameters, ScalarFn, Slot};

/// A closure or samples followed by a first-order hold.
pub(super) enum Hold<'a> {
    Samples(&'a [f64], &'a [f64]),
    Closure {
        func: &'a ScalarFn,
        slots: Vec<Slot>,
        coordinate: &'a str,
    },
}

/// The generator of one input: `z' = s z`, output `c . z`, state `z0` at the initial time
/// (steps and ramps begun before it already on), plus its discontinuities.
pub(super) struct Generator<'a> {
    pub(super) s: DMatrix<f64>,
    pub(super) c: Vec<f64>,
    pub(super) z0: Vec<f64>,
    /// (time, new generator state) at step and ramp starts.
    pub(super) sets: Vec<(f64, Vec<f64>)>,
    /// (time, jump of the output) at steps.
    pub(super) jumps: Vec<(f64, f64)>,
    /// (time, Dirac magnitude) of impulses.
    pub(super) impulses: Vec<(f64, f64)>,
    pub(super) hold: Option<Hold<'a>>,
    /// Offset of the hold's (value, slope) pair inside the generator state.
    pub(super) hold_offset: usize,
}

impl<'a> Generator<'a> {
    /// A generator of dynamics `s`, output `c` and state `z0`, without events or hold.
    fn new(s: DMatrix<f64>, c: Vec<f64>, z0: Vec<f64>) -> Self {
        Generator {
            s,
            c,
            z0,
            sets: Vec::new(),
            jumps: Vec::new(),
            impulses: Vec::new(),
            hold: None,
            hold_offset: 0,
        }
    }

    /// The (value, slope) integrator of a first-order hold.
    fn held(hold: Hold<'a>) -> Self {
        let mut g = Self::new(
            DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]),
            vec![1.0, 0.0],
            vec![0.0, 0.0],
        );
        g.hold = Some(hold);
        g
    }
}

/// The generator of `forcing` on `coordinate`, its state at the initial time `t0`;
/// steps, ramps and impulses before `t0 - tol` are already on.
pub(super) fn realize<'a>(
    forcing: &'a Forcing,
    coordinate: &'a str,
    p: &Parameters,
    t0: f64,
    tol: f64,
) -> Result<Generator<'a>> {
    let before = |time: f64| time < t0 - tol;
    Ok(match &forcing.kind {
        Kind::Polynomial(coefficients) => polynomial(coefficients, t0),
        Kind::Step { magnitude, time } => {
            let mut g = Generator::new(DMatrix::zeros(1, 1), vec![1.0], vec![0.0]);
            if before(*time) {
                g.z0 = vec![*magnitude];
            } else {
                g.sets.push((*time, vec![*magnitude]));
                g.jumps.push((*time, *magnitude));
            }
            g
        }
        Kind::Ramp { slope, time } => {
            let s = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
            let mut g = Generator::new(s, vec![1.0, 0.0], vec![0.0, 0.0]);
            if before(*time) {
                g.z0 = vec![slope * (t0 - time), *slope];
            } else {
                g.sets.push((*time, vec![0.0, *slope]));
            }
            g
        }
        Kind::Impulse { magnitude, time } => {
            let mut g = Generator::new(DMatrix::zeros(0, 0), Vec::new(), Vec::new());
            if !before(*time) {
                g.impulses.push((*time, *magnitude));
            }
            g
        }
        Kind::Fourier {
            twice_avg,
            cos,
            sin,
            frequency,
        } => fourier(*twice_avg, cos, sin, *frequency, t0),
        Kind::Sampled { times, values } => Generator::held(Hold::Samples(times, values)),
        Kind::Function {
            arguments, func, ..
        } => Generator::held(Hold::Closure {
            func,
            slots: closure_slots(p, coordinate, arguments)?,
            coordinate,
        }),
    })
}

/// `sum c_j t^j` as a chain of integrators whose states are the derivatives at `t0`.
fn polynomial<'a>(coefficients: &[f64], t0: f64) -> Generator<'a> {
    let mut c: Vec<f64> = coefficients.to_vec();
    while c.len() > 1 && c[c.len() - 1] == 0.0 {
        c.pop();
    }
    if c.is_empty() {
        c.push(0.0);
    }
    let d = c.len();
    let mut s = DMatrix::zeros(d, d);
    for j in 0..d - 1 {
        s[(j, j + 1)] = 1.0;
    }
    // z_j = p^(j)(t0) by repeated differentiation of the coefficients.
    let mut z0 = Vec::with_capacity(d);
    let mut poly = c;
    for _ in 0..d {
        z0.push(poly.iter().rev().fold(0.0, |acc, &cj| acc * t0 + cj));
        poly = poly
            .iter()
            .enumerate()
            .skip(1)
            .map(|(k, &ck)| k as f64 * ck)
            .collect();
    }
    Generator::new(s, unit(d, 0), z0)
}

/// `twice_avg / 2 + sum a_n cos(n w t) + b_n sin(n w t)`: a constant and one rotation per
/// nonzero harmonic.
fn fourier<'a>(twice_avg: f64, cos: &[f64], sin: &[f64], frequency: f64, t0: f64) -> Generator<'a> {
    let harmonics: Vec<(f64, f64, f64)> = cos
        .iter()
        .zip(sin)
        .enumerate()
        .filter(|(_, (a, b))| **a != 0.0 || **b != 0.0)
        .map(|(j, (&a, &b))| ((j + 1) as f64 * frequency, a, b))
        .collect();
    let d = usize::from(twice_avg != 0.0) + 2 * harmonics.len();
    let mut g = Generator::new(DMatrix::zeros(d, d), Vec::new(), Vec::new());
    let mut o = 0;
    if twice_avg != 0.0 {
        g.c.push(1.0);
        g.z0.push(twice_avg / 2.0);
        o = 1;
    }
    for (w, a, b) in harmonics {
        // z = (a cos wt + b sin wt, a sin wt - b cos wt): a rotation at w.
        let (s, c) = (w * t0).sin_cos();
        g.z0.push(a * c + b * s);
        g.z0.push(a * s - b * c);
        g.c.extend([1.0, 0.0]);
        g.s[(o, o + 1)] = -w;
        g.s[(o + 1, o)] = w;
        o += 2;
    }
    g
}

/// The generator of the double integral y of the generator `g` (y'' = output of g), from
/// y = y' = 0: states (y, y', z). Jumps of g are no Dirac in y'.
pub(super) fn integrate_twice(g: Generator<'_>) -> Generator<'_> {
    let d = g.c.len();
    let mut s = DMatrix::zeros(d + 2, d + 2);
    s[(0, 1)] = 1.0;
    for (j, &cj) in g.c.iter().enumerate() {
        s[(1, 2 + j)] = cj;
    }
    s.view_mut((2, 2), (d, d)).copy_from(&g.s);
    let mut z0 = vec![0.0, 0.0];
    z0.extend(&g.z0);
    Generator {
        s,
        c: unit(d + 2, 0),
        z0,
        sets: g
            .sets
            .into_iter()
            .map(|(t, z)| {
                let mut full = vec![f64::NAN, f64::NAN];
                full.extend(z);
                (t, full)
            })
            .collect(),
        jumps: Vec::new(),
        impulses: g.impulses,
        hold: g.hold,
        hold_offset: g.hold_offset + 2,
    }
}

/// The `i`-th unit vector of length `d`.
fn unit(d: usize, i: usize) -> Vec<f64> {
    let mut v = vec![0.0; d];
    v[i] = 1.0;
    v
}
