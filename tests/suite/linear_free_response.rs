//! Exact linear free responses against independent methods and closed forms.

use nalgebra::{DMatrix, DVector};
use resonance::linear::exact;
use resonance::prelude::*;
use resonance::systems::four_story_building;
use resonance_testing::{building_state, max_abs, max_diff, msd, rk4};

/// The same system through the matrix exponential of its 2x2 state matrix.
fn by_expm(m: f64, c: f64, k: f64, x0: f64, v0: f64, times: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let a = exact::state_matrix(
        &DMatrix::from_element(1, 1, k / m),
        &DMatrix::from_element(1, 1, c / m),
    );
    let mut states = exact::transition_free(&a, &DVector::from_vec(vec![x0, v0]), times);
    let v = states.pop().unwrap();
    (states.pop().unwrap(), v)
}

#[test]
fn closed_forms_match_matrix_exponential_in_every_regime() {
    let (m, k): (f64, f64) = (2.0, 8.0); // wn = 2 rad/s
    let critical = 2.0 * (k * m).sqrt();
    let mut cases: Vec<(String, f64, f64)> = Vec::new();
    for zeta in [0.0, 0.05, 0.5, 0.9999, 1.0, 1.0001, 2.0, 10.0] {
        cases.push((format!("zeta = {zeta}"), zeta * critical, k));
    }
    for eps in [1e-4, 1e-8, 1e-12] {
        cases.push((format!("zeta = 1 - {eps}"), (1.0 - eps) * critical, k));
        cases.push((format!("zeta = 1 + {eps}"), (1.0 + eps) * critical, k));
    }
    cases.push(("k = 0, damped".into(), 3.0, 0.0));
    cases.push(("k = 0, c = 0".into(), 0.0, 0.0));
    cases.push(("negative damping".into(), -0.4, k));
    cases.push(("negative stiffness".into(), 0.0, -k));
    cases.push(("negative stiffness, damped".into(), 1.0, -k));
    for (label, c, k) in cases {
        for (x0, v0) in [(3.0, 5.0), (1.0, 0.0), (0.0, -2.0)] {
            let mut sys = msd(m, c, k, x0, v0);
            let t = sys
                .free_response(Sampling::until(6.0).starting_at(1.0).at_rate(50.0))
                .unwrap();
            let (x_ref, v_ref) = by_expm(m, c, k, x0, v0, t.time());
            let x = t.column("x").unwrap();
            let v = t.column("v").unwrap();
            let scale = max_abs(&x_ref).max(1e-300);
            assert!(
                max_diff(x, &x_ref) <= 1e-10 * scale,
                "{label}: x error {} of {scale}",
                max_diff(x, &x_ref)
            );
            assert!(
                max_diff(v, &v_ref) <= 1e-10 * max_abs(&v_ref).max(scale),
                "{label}: v error"
            );
            assert_eq!(
                (x[0], v[0]),
                (x0, v0),
                "{label}: initial conditions at the initial time"
            );
            // The acceleration column obeys the equation of motion.
            let a = t.column("x_acc").unwrap();
            for i in 0..t.len() {
                let residual = m * a[i] + c * v[i] + k * x[i];
                assert!(
                    residual.abs()
                        <= 1e-9 * (m * a[i].abs() + (c * v[i]).abs() + (k * x[i]).abs() + 1e-300)
                );
            }
        }
    }
}

#[test]
fn regime_label_never_changes_the_numbers() {
    // Across zeta = 1 the response is continuous in zeta: neighbours agree to O(eps).
    let (m, k) = (1.0, 100.0);
    let c1 = 20.0;
    let times = Sampling::until(2.0).times().unwrap();
    let below = msd(m, c1 * (1.0 - 1e-10), k, 1.0, 0.5)
        .free_response(2.0)
        .unwrap();
    let at = msd(m, c1, k, 1.0, 0.5).free_response(2.0).unwrap();
    let above = msd(m, c1 * (1.0 + 1e-10), k, 1.0, 0.5)
        .free_response(2.0)
        .unwrap();
    let x_at = at.column("x").unwrap();
    // Critical closed form: (x0 + (v0 + wn x0) t) e^(-wn t).
    let exact: Vec<f64> = times
        .iter()
        .map(|t| (1.0 + (0.5 + 10.0) * t) * (-10.0 * t).exp())
        .collect();
    assert!(max_diff(x_at, &exact) < 1e-14);
    assert!(max_diff(below.column("x").unwrap(), x_at) < 1e-9);
    assert!(max_diff(above.column("x").unwrap(), x_at) < 1e-9);
}

#[test]
fn textbook_closed_forms() {
    // The original's torsional pendulum test: I = 2, k = 8, x0 = 3, v0 = 5.
    let t = msd(2.0, 0.0, 8.0, 3.0, 5.0).free_response(1.0).unwrap();
    let expected: Vec<f64> = t
        .time()
        .iter()
        .map(|t| 2.5 * (2.0 * t).sin() + 3.0 * (2.0 * t).cos())
        .collect();
    assert!(max_diff(t.column("x").unwrap(), &expected) < 1e-14);
    let t = msd(2.0, 0.0, -8.0, 3.0, 5.0).free_response(1.0).unwrap();
    let expected: Vec<f64> = t
        .time()
        .iter()
        .map(|t| 2.5 * (2.0 * t).sinh() + 3.0 * (2.0 * t).cosh())
        .collect();
    assert!(max_diff(t.column("x").unwrap(), &expected) < 1e-13);
    // Underdamped, c = 1: x = A e^(-zeta wn t) sin(wd t + phi).
    let (zeta, wn) = (0.125_f64, 2.0_f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let amp = (((5.0 + zeta * wn * 3.0_f64).powi(2) + (3.0 * wd).powi(2)) / (wd * wd)).sqrt();
    let phi = (3.0 * wd).atan2(5.0 + zeta * wn * 3.0);
    let t = msd(2.0, 1.0, 8.0, 3.0, 5.0).free_response(1.0).unwrap();
    let expected: Vec<f64> = t
        .time()
        .iter()
        .map(|t| amp * (-zeta * wn * t).exp() * (wd * t + phi).sin())
        .collect();
    assert!(max_diff(t.column("x").unwrap(), &expected) < 1e-14);
}

#[test]
fn initial_conditions_hold_at_initial_time() {
    let mut sys = msd(1.0, 0.2, 100.0, 0.1, 0.0);
    let late = sys
        .free_response(Sampling::until(6.0).starting_at(1.0))
        .unwrap();
    let early = sys.free_response(5.0).unwrap();
    assert_eq!(late.len(), early.len());
    assert!(max_diff(late.column("x").unwrap(), early.column("x").unwrap()) < 1e-15);
    assert_eq!(late.time()[0], 1.0);
}

#[test]
fn four_story_building_against_fine_rk4() {
    let mut building = four_story_building();
    let t = building.free_response(30.0).unwrap();
    let a = building.state_matrix().unwrap();
    // Four RK4 steps per 0.01 s sample.
    let rate = |_: f64, x: &DVector<f64>| &a * x;
    let reference = rk4::uniform(rate, 0.0, building_state(), 0.01 / 4.0, 4, t.len() - 1);
    for (i, name) in ["x1", "x2", "x3", "x4", "v1", "v2", "v3", "v4"]
        .iter()
        .enumerate()
    {
        let r: Vec<f64> = reference.iter().map(|s| s[i]).collect();
        let err = max_diff(t.column(name).unwrap(), &r);
        assert!(err < 1e-12, "{name}: {err}");
    }
    assert_eq!(
        t.column_names(),
        ["x1", "x1_acc", "x2", "x2_acc", "x3", "x3_acc", "x4", "x4_acc", "v1", "v2", "v3", "v4"]
    );
    assert_eq!(t.unit("x3_acc").unwrap(), Some("m/s^2"));
    assert_eq!(t.unit("v2").unwrap(), Some("m/s"));
}

#[test]
fn non_proportionally_damped_three_dof_against_fine_rk4() {
    let mut sys = MultiDoFLinearSystem::new();
    for (name, value) in [
        ("m1", 1.0),
        ("m2", 2.0),
        ("m3", 0.5),
        ("k", 50.0),
        ("c", 0.8),
    ] {
        sys.add_constant(name, value).unwrap();
    }
    for (i, x0) in [0.1, -0.05, 0.02].iter().enumerate() {
        sys.add_coordinate_with_speed(
            &format!("x{}", i + 1),
            *x0,
            &format!("v{}", i + 1),
            0.3 * i as f64,
        )
        .unwrap();
    }
    // Damping only on the first mass and between 2 and 3: C is not a combination of M and K.
    sys.set_canonical_matrices(by_name(
        ["m1", "m2", "m3", "k", "c"],
        |[m1, m2, m3, k, c]| {
            let mass = DMatrix::from_diagonal(&nalgebra::dvector![m1, m2, m3]);
            let damping = dmatrix![c, 0.0, 0.0; 0.0, 0.2 * c, -0.2 * c; 0.0, -0.2 * c, 0.2 * c];
            let stiffness = dmatrix![2.0 * k, -k, 0.0; -k, 2.0 * k, -k; 0.0, -k, k];
            (mass, damping, stiffness)
        },
    ))
    .unwrap();
    let t = sys
        .free_response(Sampling::until(20.0).at_rate(200.0))
        .unwrap();
    let a = sys.state_matrix().unwrap();
    let x0 = DVector::from_vec(vec![0.1, -0.05, 0.02, 0.0, 0.3, 0.6]);
    // Sixteen RK4 steps per 1/200 s sample.
    let rate = |_: f64, x: &DVector<f64>| &a * x;
    let reference = rk4::uniform(rate, 0.0, x0, 1.0 / 200.0 / 16.0, 16, t.len() - 1);
    for (i, name) in ["x1", "x2", "x3", "v1", "v2", "v3"].iter().enumerate() {
        let r: Vec<f64> = reference.iter().map(|s| s[i]).collect();
        let err = max_diff(t.column(name).unwrap(), &r);
        assert!(err < 1e-10, "{name}: {err}");
    }
    // The acceleration columns satisfy M a + C v + K x = 0.
    let at = |name: &str, k: usize| t.column(name).unwrap()[k];
    for k in [0, 100, 4000] {
        let residual =
            1.0 * at("x1_acc", k) + 0.8 * at("v1", k) + 100.0 * at("x1", k) - 50.0 * at("x2", k);
        assert!(residual.abs() < 1e-12, "{residual}");
    }
}
