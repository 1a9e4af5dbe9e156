//! Every damping regime's forced response against an independent fine-step RK4, with the
//! initial conditions at an initial time other than zero.

use resonance_core::prelude::*;
use resonance_testing::{msd, relative_error, rk4};

/// (label, m, c, k)
const REGIMES: [(&str, f64, f64, f64); 13] = [
    ("undamped", 1.0, 0.0, 100.0),
    ("underdamped", 1.0, 2.0, 100.0),
    ("lightly damped (zeta = 1e-9)", 1.0, 2e-8, 100.0),
    ("critically damped", 1.0, 20.0, 100.0),
    (
        "nearly critical (zeta = 1 + 1e-8)",
        1.0,
        20.0 * (1.0 + 1e-8),
        100.0,
    ),
    (
        "nearly critical (zeta = 1 - 1e-8)",
        1.0,
        20.0 * (1.0 - 1e-8),
        100.0,
    ),
    ("overdamped", 1.0, 50.0, 100.0),
    ("heavily overdamped (zeta = 7.9)", 0.1, 50.0, 100.0),
    ("no stiffness", 2.0, 3.0, 0.0),
    ("free mass", 2.0, 0.0, 0.0),
    ("unstable (k < 0)", 1.0, 1.0, -25.0),
    ("unstable (c < 0)", 1.0, -0.5, 100.0),
    ("unstable (c < 0, k = 0)", 1.0, -0.5, 0.0),
];

const T0: f64 = 0.5;
const X0: f64 = 0.1;
const V0: f64 = -0.3;

fn sampling() -> Sampling {
    Sampling::until(4.0).starting_at(T0).at_rate(100.0)
}

fn check(label: &str, (m, c, k): (f64, f64, f64), t: &Trajectory, force: impl Fn(f64) -> f64) {
    let times = t.time();
    // 200 RK4 steps between consecutive samples.
    let rate = |t: f64, &[x, v]: &[f64; 2]| [v, (force(t) - c * v - k * x) / m];
    let (x_ref, v_ref): (Vec<f64>, Vec<f64>) = rk4::at_times(rate, [X0, V0], times, 200)
        .into_iter()
        .map(|[x, v]| (x, v))
        .unzip();
    let x = t.column("x").unwrap();
    let v = t.column("v").unwrap();
    let a = t.column("x_acc").unwrap();
    assert!(
        (x[0] - X0).abs() < 1e-15 && (v[0] - V0).abs() < 1e-15,
        "{label}: initial conditions"
    );
    let a_ref: Vec<f64> = times
        .iter()
        .zip(x_ref.iter().zip(&v_ref))
        .map(|(&t, (x, v))| (force(t) - c * v - k * x) / m)
        .collect();
    for (what, got, expected) in [("x", x, &x_ref), ("v", v, &v_ref), ("x_acc", a, &a_ref)] {
        let error = relative_error(got, expected);
        assert!(
            error < 1e-9,
            "{label}: {what} differs from RK4 by {error:e}"
        );
    }
    let forcing = t.column("forcing_function").unwrap();
    for (i, &time) in times.iter().enumerate() {
        assert!(
            (forcing[i] - force(time)).abs() < 1e-13,
            "{label}: forcing at {time}"
        );
    }
}

#[test]
fn periodic_forcing_in_every_regime() {
    let (a0, an, bn, w) = (0.6, [1.0, 0.3], [0.5, 0.0], 7.0);
    let force = |t: f64| {
        a0 / 2.0 + an[0] * (w * t).cos() + bn[0] * (w * t).sin() + an[1] * (2.0 * w * t).cos()
    };
    for (label, m, c, k) in REGIMES {
        let mut sys = msd(m, c, k, X0, V0);
        let t = sys
            .periodic_forcing_response(
                Fourier {
                    a0,
                    a: an.to_vec(),
                    b: bn.to_vec(),
                    frequency: w,
                },
                sampling(),
            )
            .unwrap();
        check(label, (m, c, k), &t, force);
    }
}

#[test]
fn sinusoidal_forcing_at_and_near_resonance_in_every_regime() {
    for (label, m, c, k) in REGIMES {
        let wn = (k / m).abs().sqrt();
        for w in [
            wn,
            wn * (1.0 + 1e-12),
            wn * (1.0 + 1e-9),
            wn * (1.0 - 1e-6),
            0.0,
        ] {
            let mut sys = msd(m, c, k, X0, V0);
            let t = sys
                .sinusoidal_forcing_response(
                    Cosine {
                        amplitude: 1.5,
                        frequency: w,
                    },
                    sampling(),
                )
                .unwrap();
            check(&format!("{label} at {w} rad/s"), (m, c, k), &t, |t| {
                1.5 * (w * t).cos()
            });
        }
    }
}

#[test]
fn base_excitation_in_every_regime() {
    let (y0, y1, w) = (0.02, 0.05, 9.0); // y = y0 / 2 + y1 sin(w t)
    for (label, m, c, k) in REGIMES {
        let mut sys = msd(m, c, k, X0, V0);
        let t = sys
            .periodic_base_displacing_response(
                Fourier {
                    a0: y0,
                    a: vec![0.0],
                    b: vec![y1],
                    frequency: w,
                },
                sampling(),
            )
            .unwrap();
        check(label, (m, c, k), &t, |t| {
            c * y1 * w * (w * t).cos() + k * (y0 / 2.0 + y1 * (w * t).sin())
        });
        let y = t.column("displacing_function").unwrap();
        assert!((y[7] - (y0 / 2.0 + y1 * (w * t.time()[7]).sin())).abs() < 1e-17);
    }
}

#[test]
fn rotating_unbalance_in_every_regime() {
    for (label, m, c, k) in REGIMES {
        let mut sys = msd(m, c, k, X0, V0);
        let w = 6.0;
        let t = sys
            .rotating_unbalance_response(0.2, 0.05, w, sampling())
            .unwrap();
        check(label, (m, c, k), &t, |t| 0.2 * 0.05 * w * w * (w * t).cos());
    }
}

#[test]
fn two_tones_beat_near_resonance() {
    let harmonics = [
        Harmonic {
            frequency: 9.9,
            cosine: 1.0,
            sine: 0.0,
        },
        Harmonic {
            frequency: 10.0,
            cosine: 0.0,
            sine: 0.5,
        },
        Harmonic::constant(0.3),
    ];
    for (label, m, c, k) in REGIMES {
        let mut sys = msd(m, c, k, X0, V0);
        let t = sys
            .harmonic_forcing_response(&harmonics, sampling())
            .unwrap();
        check(label, (m, c, k), &t, |t| {
            harmonics.iter().map(|h| h.value(t)).sum()
        });
    }
}

#[test]
fn long_undamped_near_resonance_has_no_cancellation() {
    // wn = 10 and w = wn (1 + 1e-11) over 1000 s: the beat period is ~6e10 s, so the
    // response is the resonant growth; a particular + homogeneous sum would lose ~5 digits.
    let (m, k) = (1.0, 100.0);
    let w = 10.0 * (1.0 + 1e-11);
    let mut sys = msd(m, 0.0, k, 0.0, 0.0);
    let t = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: 1.0,
                frequency: w,
            },
            Sampling::until(1000.0).at_rate(20.0),
        )
        .unwrap();
    // Exact: x = (cos(wn t) - cos(w t)) / (w^2 - wn^2) = 2 sin((w+wn)t/2) sin((w-wn)t/2) / (w^2 - wn^2)
    let x = t.column("x").unwrap();
    let exact: Vec<f64> = t
        .time()
        .iter()
        .map(|&t| {
            let (sum, diff) = (w + 10.0, w - 10.0);
            2.0 * (sum * t / 2.0).sin() * (diff * t / 2.0).sin() / (diff * sum)
        })
        .collect();
    assert!(
        relative_error(x, &exact) < 1e-11,
        "{:e}",
        relative_error(x, &exact)
    );
}
