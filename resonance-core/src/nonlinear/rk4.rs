//! The classic fixed-step RK4 of the course, with every stage at its correct time.
//!
//! The steps end on the grid `t0 + k h`; after an event restart the next step ends on
//! the next grid point, so samples stay step ends. Between step ends (for event
//! location) the state is the cubic Hermite interpolant of the end values and slopes.

use super::ode::{Control, IntegrationStats, OdeProblem, StepObserver};
use crate::error::{Error, Result};

/// One RK4 step of size `h` from `(t, y)`, with `k1 = f(t, y)` given.
fn step(problem: &dyn OdeProblem, t: f64, y: &[f64], k1: &[f64], h: f64, out: &mut [f64]) {
    let n = y.len();
    let mut tmp = vec![0.0; n];
    let mut k2 = vec![0.0; n];
    let mut k3 = vec![0.0; n];
    let mut k4 = vec![0.0; n];
    for i in 0..n {
        tmp[i] = y[i] + 0.5 * h * k1[i];
    }
    problem.rhs(t + 0.5 * h, &tmp, &mut k2);
    for i in 0..n {
        tmp[i] = y[i] + 0.5 * h * k2[i];
    }
    problem.rhs(t + 0.5 * h, &tmp, &mut k3);
    for i in 0..n {
        tmp[i] = y[i] + h * k3[i];
    }
    problem.rhs(t + h, &tmp, &mut k4);
    for i in 0..n {
        out[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

#[allow(clippy::too_many_arguments)]
fn hermite(
    t0: f64,
    t1: f64,
    y0: &[f64],
    y1: &[f64],
    f0: &[f64],
    f1: &[f64],
    t: f64,
    out: &mut [f64],
) {
    let h = t1 - t0;
    let s = (t - t0) / h;
    let (s2, s3) = (s * s, s * s * s);
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
    for (i, o) in out.iter_mut().enumerate() {
        *o = h00 * y0[i] + h10 * h * f0[i] + h01 * y1[i] + h11 * h * f1[i];
    }
}

/// Integrates with steps of `h` on the grid from `t0` (the last one shortened to `tf`).
pub(crate) fn integrate(
    problem: &dyn OdeProblem,
    t0: f64,
    tf: f64,
    y0: &[f64],
    h: f64,
    max_steps: usize,
    observer: &mut dyn StepObserver,
) -> Result<IntegrationStats> {
    let n = problem.dim();
    let mut stats = IntegrationStats::default();
    let (mut t, mut y) = (t0, y0.to_vec());
    let mut f = vec![0.0; n];
    problem.rhs(t, &y, &mut f);
    stats.evaluations += 1;
    let mut y_new = vec![0.0; n];
    let mut f_new = vec![0.0; n];
    let span = tf - t0;
    if h.is_nan() || h <= 0.0 || span <= 0.0 {
        return Ok(stats);
    }
    // Index of the grid point the current step ends on.
    let mut k = 1_usize;
    while t < tf {
        if stats.accepted >= max_steps {
            return Err(Error::IntegrationFailed {
                method: "rk4",
                time: t,
                state: y
                    .iter()
                    .map(|v| format!("{v:e}"))
                    .collect::<Vec<_>>()
                    .join(", "),
                reason: format!(
                    "it took more than {}",
                    crate::error::count(&max_steps, "step", "steps")
                ),
                hint: "lower Solver::rk4_substeps or raise Solver::max_steps".to_string(),
            });
        }
        let mut end = t0 + k as f64 * h;
        while end <= t {
            k += 1;
            end = t0 + k as f64 * h;
        }
        if end > tf || tf - end < 1e-9 * h {
            end = tf;
        }
        let dt = end - t;
        step(problem, t, &y, &f, dt, &mut y_new);
        problem.rhs(end, &y_new, &mut f_new);
        stats.evaluations += 4;
        stats.accepted += 1;
        let (tp, yp, fp, yn, fnew) = (t, &y, &f, &y_new, &f_new);
        let mut dense = |s: f64, out: &mut [f64]| {
            if s >= end {
                out.copy_from_slice(yn);
            } else {
                hermite(tp, end, yp, yn, fp, fnew, s, out);
            }
        };
        let control = observer.step(t, end, &y_new, &mut dense);
        match control {
            Control::Continue => {
                t = end;
                y.copy_from_slice(&y_new);
                f.copy_from_slice(&f_new);
                k += 1;
            }
            Control::Restart(ts, ys) => {
                stats.restarts += 1;
                t = ts;
                y = ys;
                problem.rhs(t, &y, &mut f);
                stats.evaluations += 1;
            }
            Control::Stop => break,
        }
    }
    Ok(stats)
}
