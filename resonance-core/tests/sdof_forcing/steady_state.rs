//! Long simulations against the steady-state formulas: the frequency response, the
//! transmissibilities and the rotating unbalance, for zeta in {0.05, 0.2, 0.7, 1, 2}; the
//! undamped particular solution; the undamped resonance.

use resonance_core::linear::frequency::{
    displacement_transmissibility, force_transmissibility, magnification_factor,
    rotating_unbalance_ratio,
};
use resonance_core::prelude::*;
use resonance_testing::{msd, relative_error};

use crate::fit_sinusoid;

const WN: f64 = 2.0 * PI; // 1 Hz, as in the original's transmissibility test
const ZETAS: [f64; 5] = [0.05, 0.2, 0.7, 1.0, 2.0];
const RATIOS: [f64; 4] = [0.3, 1.0, 1.5, 3.0];

/// A unit mass with natural frequency WN and damping ratio zeta.
fn system(zeta: f64, x0: f64, v0: f64) -> SingleDoFLinearSystem {
    msd(1.0, 2.0 * zeta * WN, WN * WN, x0, v0)
}

/// Long enough that the slowest transient, started at about the steady amplitude, is
/// below 1e-10 of it (with margin for the t e^(-wn t) of critical damping), plus the
/// fitting window of 10 forcing periods.
fn settle_time(zeta: f64, w: f64) -> f64 {
    let slowest = if zeta < 1.0 {
        zeta * WN
    } else {
        WN * (zeta - (zeta * zeta - 1.0).sqrt())
    };
    (10.0 * 10f64.ln() + 8.0) / slowest + 10.0 * 2.0 * PI / w
}

/// The fitted (amplitude, lag) of `values` over the last 10 periods for an input
/// `cos(w t)`, and the largest residual relative to the amplitude.
fn fitted(t: &Trajectory, column: &str, w: f64) -> (f64, f64, f64) {
    let times = t.time();
    let end = times[times.len() - 1];
    let values = t.column(column).unwrap();
    let (a, b, residual) = fit_sinusoid(times, values, w, end - 10.0 * 2.0 * PI / w);
    let amplitude = a.hypot(b);
    (amplitude, b.atan2(a), residual / amplitude)
}

fn assert_relative(got: f64, expected: f64, what: &str) {
    assert!(
        (got - expected).abs() <= 1e-6 * expected.abs(),
        "{what}: {got} vs {expected}"
    );
}

#[test]
fn forced_steady_state_matches_frequency_response() {
    for zeta in ZETAS {
        let mut sys = system(zeta, 0.0, 0.0);
        for r in RATIOS {
            let w = r * WN;
            let f0 = 3.0;
            let t = sys
                .sinusoidal_forcing_response(
                    Cosine {
                        amplitude: f0,
                        frequency: w,
                    },
                    Sampling::until(settle_time(zeta, w)).at_rate(200.0),
                )
                .unwrap();
            let (amplitude, lag, residual) = fitted(&t, "x", w);
            assert!(
                residual < 1e-9,
                "zeta {zeta}, r {r}: transient left {residual}"
            );
            let response = sys.frequency_response(&[w], f0).unwrap();
            assert_relative(amplitude, response.amplitudes[0], "amplitude");
            assert_relative(lag, response.phases[0], "phase");
            let magnification = magnification_factor(r, zeta).unwrap();
            assert_relative(
                amplitude * WN * WN / f0,
                magnification.amplitude,
                "magnification",
            );
            assert_relative(lag, magnification.phase, "magnification phase");
        }
    }
}

#[test]
fn base_steady_state_matches_transmissibility() {
    let y = 0.1;
    for zeta in ZETAS {
        let mut sys = system(zeta, 0.0, 0.0);
        let k = WN * WN;
        // The original's way of measuring the transmitted force: a measurement of time.
        sys.add_constant("Y", y).unwrap();
        sys.add_constant("w", 1.0).unwrap();
        sys.add_measurement(
            "transmitted_force",
            by_name(
                ["c", "k", "x", "v", "Y", "w", "time"],
                |[c, k, x, v, y, w, t]| {
                    c * (v - y * w * (w * t).cos()) + k * (x - y * (w * t).sin())
                },
            ),
        )
        .unwrap();
        for r in RATIOS {
            let w = r * WN;
            sys.set_constant("w", w).unwrap();
            let t = sys
                .sinusoidal_base_displacing_response(
                    Sine {
                        amplitude: y,
                        frequency: w,
                    },
                    Sampling::until(settle_time(zeta, w)).at_rate(200.0),
                )
                .unwrap();
            // y = Y sin(w t) = Y cos(w t - pi/2): lags are measured from the base.
            let (amplitude, lag, residual) = fitted(&t, "x", w);
            let lag = lag.rem_euclid(2.0 * PI) - PI / 2.0;
            assert!(
                residual < 1e-9,
                "zeta {zeta}, r {r}: transient left {residual}"
            );
            let formula = displacement_transmissibility(r, zeta).unwrap();
            assert_relative(
                amplitude / y,
                formula.amplitude,
                "displacement transmissibility",
            );
            assert_relative(lag, formula.phase, "displacement transmissibility phase");
            let of_system = sys.displacement_transmissibility(&[w]).unwrap();
            assert_relative(
                of_system.amplitudes[0],
                formula.amplitude,
                "system transmissibility",
            );
            assert_relative(
                of_system.phases[0],
                formula.phase,
                "system transmissibility phase",
            );

            let (force, force_lag, residual) = fitted(&t, "transmitted_force", w);
            assert!(residual < 1e-9);
            let formula = force_transmissibility(r, zeta).unwrap();
            assert_relative(force / (k * y), formula.amplitude, "force transmissibility");
            let force_lag = force_lag.rem_euclid(2.0 * PI) - PI / 2.0;
            assert_relative(force_lag, formula.phase, "force transmissibility phase");
            let of_system = sys.force_transmissibility(&[w]).unwrap();
            assert_relative(
                of_system.amplitudes[0],
                formula.amplitude,
                "system force transmissibility",
            );
        }
    }
}

#[test]
fn rotating_unbalance_steady_state_matches_the_normalized_response() {
    let (m0, e) = (0.05, 0.1);
    for zeta in ZETAS {
        let mut sys = system(zeta, 0.0, 0.0);
        for r in RATIOS {
            let w = r * WN;
            let t = sys
                .rotating_unbalance_response(
                    m0,
                    e,
                    w,
                    Sampling::until(settle_time(zeta, w)).at_rate(200.0),
                )
                .unwrap();
            let (amplitude, lag, _) = fitted(&t, "x", w);
            let normalized = rotating_unbalance_ratio(r, zeta).unwrap();
            assert_relative(amplitude / (m0 * e), normalized.amplitude, "m X / (m0 e)");
            assert_relative(lag, normalized.phase, "unbalance phase");
            let of_system = sys
                .rotating_unbalance_frequency_response(&[w], m0, e)
                .unwrap();
            assert_relative(
                of_system.amplitudes[0],
                amplitude,
                "system unbalance amplitude",
            );
        }
    }
}

#[test]
fn undamped_particular_solution_alone() {
    for r in [0.3, 0.9, 1.1, 3.0] {
        let w = r * WN;
        let f0 = 2.0;
        // Start on the particular solution X cos(w t): no transient at all.
        let x_p = f0 / (WN * WN - w * w);
        let mut sys = system(0.0, x_p, 0.0);
        let t = sys
            .sinusoidal_forcing_response(
                Cosine {
                    amplitude: f0,
                    frequency: w,
                },
                20.0,
            )
            .unwrap();
        let (amplitude, lag, residual) = fitted(&t, "x", w);
        assert!(residual < 1e-12, "r {r}: {residual}");
        let response = sys.frequency_response(&[w], f0).unwrap();
        assert_relative(amplitude, response.amplitudes[0], "undamped amplitude");
        assert!(
            (lag.abs() - response.phases[0]).abs() < 1e-9,
            "r {r}: {lag}"
        );
        // Base: x_p = k / (k - m w^2) Y sin(w t), so x0 = 0 and v0 = x_p amplitude * w.
        let y = 0.1;
        let ratio = WN * WN / (WN * WN - w * w);
        let mut sys = system(0.0, 0.0, ratio * y * w);
        let t = sys
            .sinusoidal_base_displacing_response(
                Sine {
                    amplitude: y,
                    frequency: w,
                },
                20.0,
            )
            .unwrap();
        let (amplitude, _, residual) = fitted(&t, "x", w);
        assert!(residual < 1e-12);
        assert_relative(
            amplitude / y,
            displacement_transmissibility(r, 0.0).unwrap().amplitude,
            "undamped transmissibility",
        );
    }
}

#[test]
fn undamped_resonance_grows_as_t_sin() {
    let (m, k, f0) = (2.0, 800.0, 5.0); // wn = 20
    let wn = 20.0;
    let mut sys = msd(m, 0.0, k, 0.0, 0.0);
    let t = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: f0,
                frequency: wn,
            },
            Sampling::until(100.0).at_rate(500.0),
        )
        .unwrap();
    let x = t.column("x").unwrap();
    let v = t.column("v").unwrap();
    let growth = f0 / (2.0 * m * wn); // X in X t sin(w t)
    let scale = growth * 100.0;
    for (i, &time) in t.time().iter().enumerate() {
        let exact = growth * time * (wn * time).sin();
        let rate = growth * ((wn * time).sin() + wn * time * (wn * time).cos());
        assert!(
            (x[i] - exact).abs() < 1e-13 * scale,
            "t = {time}: {} vs {exact}",
            x[i]
        );
        assert!((v[i] - rate).abs() < 1e-13 * scale * wn);
    }
    // The frequency response refuses exactly this frequency, by name.
    let error = sys.frequency_response(&[wn], f0).unwrap_err();
    assert!(error
        .to_string()
        .starts_with("the steady-state amplitude at 20 rad/s is unbounded"));
    // sqrt(k/m) is the natural frequency to rounding: the same answer.
    let w = sys.natural_frequency().unwrap();
    let again = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: f0,
                frequency: w,
            },
            Sampling::until(100.0).at_rate(500.0),
        )
        .unwrap();
    assert!(relative_error(again.column("x").unwrap(), x) < 1e-12);
}
