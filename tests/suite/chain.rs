//! Many degrees of freedom at scale: the routes large systems take (modal superposition,
//! strided stepping) against closed-form modes, complex-mode superposition and the
//! blocked readout small systems keep.

use resonance::linear::exact::Strategy;
use resonance::linear::{forced_response_with, free_response_with, Forcing};
use resonance::prelude::*;
use resonance::systems::{bicycle, four_story_building};
use resonance_testing::{chain, forced_building};

/// Forces on named coordinates.
type Pushes = Vec<(&'static str, Forcing)>;

/// Samples compared against a slower reference.
const SAMPLING: Sampling = Sampling {
    initial_time: 0.0,
    final_time: 2.0,
    sample_rate: 100.0,
};

/// The fixed-free chain of `resonance_testing::chain` (m = 1 kg, k = 1000 N/m, C = beta
/// K, tip displaced 1 cm) by superposing its closed-form modes: w_j = 2 sqrt(k/m)
/// sin((2j - 1) pi / (2 (2n + 1))), shape sin(i (2j - 1) pi / (2n + 1)), each mode a
/// damped oscillator with 2 zeta_j w_j = beta w_j². Coordinates and speeds at time t.
fn closed_form_chain(n: usize, beta: f64, t: f64) -> (Vec<f64>, Vec<f64>) {
    let (m, k, tip) = (1.0, 1000.0, 0.01);
    let (mut x, mut v) = (vec![0.0; n], vec![0.0; n]);
    for j in 1..=n {
        let angle = (2 * j - 1) as f64 * PI / (2 * n + 1) as f64;
        let shape: Vec<f64> = (1..=n).map(|i| (i as f64 * angle).sin()).collect();
        let norm2: f64 = shape.iter().map(|s| s * s).sum::<f64>() * m;
        let w = 2.0 * (k / m).sqrt() * (angle / 2.0).sin();
        // Modal coordinate of the tip displacement, from rest.
        let q0 = m * shape[n - 1] * tip / norm2;
        let sigma = beta * w * w / 2.0;
        let wd = (w * w - sigma * sigma).sqrt();
        let e = (-sigma * t).exp();
        let (s, c) = (wd * t).sin_cos();
        let q = q0 * e * (c + sigma / wd * s);
        let dq = -q0 * e * (w * w / wd) * s;
        for i in 0..n {
            x[i] += shape[i] * q;
            v[i] += shape[i] * dq;
        }
    }
    (x, v)
}

/// The largest difference over every column of two trajectories with the same layout,
/// relative to each column's largest magnitude.
fn worst_relative(a: &Trajectory, b: &Trajectory) -> f64 {
    assert_eq!(a.column_names(), b.column_names());
    let mut worst = 0.0f64;
    for (x, y) in a.columns().iter().zip(b.columns()) {
        let scale = x.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (p, q) in x.values.iter().zip(&y.values) {
            worst = worst.max((p - q).abs() / scale.max(f64::MIN_POSITIVE));
        }
    }
    worst
}

#[test]
fn a_large_proportional_chain_matches_its_closed_form_modes_by_every_route() {
    let n = 60;
    let sys = chain(n, 0.01, 0.0);
    for strategy in [Strategy::Automatic, Strategy::Modal, Strategy::Stepped] {
        let t = free_response_with(&sys, SAMPLING, strategy).unwrap();
        for k in (0..t.len()).step_by(7) {
            let (x, v) = closed_form_chain(n, 0.01, t.time()[k]);
            for i in [0, n / 2, n - 1] {
                let xi = t.column(&format!("x{}", i + 1)).unwrap()[k];
                let vi = t.column(&format!("v{}", i + 1)).unwrap()[k];
                // 1e-12 of the 1 cm release; speeds reach about 0.3 m/s.
                assert!(
                    (xi - x[i]).abs() < 1e-14 && (vi - v[i]).abs() < 1e-12,
                    "{strategy:?}, x{} at t = {}: {xi} vs {}, {vi} vs {}",
                    i + 1,
                    t.time()[k],
                    x[i],
                    v[i]
                );
            }
        }
    }
}

#[test]
fn a_large_chain_with_a_tip_damper_matches_complex_mode_superposition() {
    // Non-proportional: the automatic route steps the exponential in strides.
    let mut sys = chain(60, 0.01, 10.0);
    let stepped = free_response_with(&sys, SAMPLING, Strategy::Automatic).unwrap();
    let modal = sys.modal_free_response(SAMPLING).unwrap();
    let worst = worst_relative(&stepped, &modal);
    assert!(worst < 1e-9, "{worst}");
    // The modal route refuses it, naming the way out.
    let err = free_response_with(&sys, SAMPLING, Strategy::Modal).unwrap_err();
    assert!(err.to_string().contains("free_response"), "{err}");
}

#[test]
fn the_large_system_routes_match_the_blocked_readout_on_the_building_and_the_bicycle() {
    let mut bike = bicycle();
    bike.set_constant("v", 5.0).unwrap();
    let sampling = Sampling::until(12.0).starting_at(0.5).at_rate(100.0);
    let cases: [(&str, MultiDoFLinearSystem, &[Strategy]); 2] = [
        (
            "building",
            four_story_building(),
            &[Strategy::Stepped, Strategy::Modal],
        ),
        ("bicycle", bike, &[Strategy::Stepped]),
    ];
    for (name, sys, routes) in cases {
        let blocked = free_response_with(&sys, sampling, Strategy::Blocked).unwrap();
        for &route in routes {
            let other = free_response_with(&sys, sampling, route).unwrap();
            let worst = worst_relative(&blocked, &other);
            assert!(worst < 1e-12, "{name}, {route:?}: {worst}");
        }
    }
    // Forced, with events on samples: a step and an impulse restart the runs.
    let building = forced_building();
    let mut bike = bicycle();
    bike.set_constant("v", 5.0).unwrap();
    let pushes: [(&str, MultiDoFLinearSystem, Pushes); 2] = [
        (
            "building",
            building.clone(),
            vec![
                (
                    "x4",
                    Sine {
                        amplitude: 100.0,
                        frequency: 2.0,
                    }
                    .into(),
                ),
                ("x1", Forcing::step(50.0, 3.0)),
                ("x2", Forcing::impulse(20.0, 7.5)),
            ],
        ),
        (
            "bicycle",
            bike,
            vec![
                ("delta", Forcing::step(0.5, 2.0)),
                (
                    "phi",
                    Cosine {
                        amplitude: 1.0,
                        frequency: 3.0,
                    }
                    .into(),
                ),
            ],
        ),
    ];
    for (name, sys, forcing) in pushes {
        let blocked = forced_response_with(&sys, &forcing, sampling, Strategy::Blocked).unwrap();
        let stepped = forced_response_with(&sys, &forcing, sampling, Strategy::Stepped).unwrap();
        let worst = worst_relative(&blocked, &stepped);
        assert!(worst < 1e-12, "forced {name}: {worst}");
    }
}

#[test]
fn a_forced_large_chain_steps_the_same_response_as_the_blocked_readout() {
    // 40 masses: past the blocked readout's budget, so the automatic route is strided.
    let sys = chain(40, 0.01, 10.0);
    let forcing = [
        ("x40", Forcing::step(1.0, 0.25)),
        (
            "x20",
            Sine {
                amplitude: 2.0,
                frequency: 30.0,
            }
            .into(),
        ),
    ];
    let blocked = forced_response_with(&sys, &forcing, SAMPLING, Strategy::Blocked).unwrap();
    let automatic = forced_response_with(&sys, &forcing, SAMPLING, Strategy::Automatic).unwrap();
    let worst = worst_relative(&blocked, &automatic);
    assert!(worst < 1e-11, "{worst}");
}
