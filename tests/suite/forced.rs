//! Forced responses: closed forms for one DoF, a fine-step RK4 for many, superposition,
//! exactness of sampled data, the hold error bound, ground motion, errors.

use resonance::linear::{forced_response, ground_excitation_response, Forcing, GroundMotion};
use resonance::prelude::*;
use resonance::systems::{four_story_building, mass_spring_damper};
use resonance_testing::{forced_building, rk4, BUILDING_STATE};

/// m = 2, c = 1.2, k = 50 (wn = 5, zeta = 0.06), at rest.
fn damped_sdof() -> SingleDoFLinearSystem {
    let mut sys = mass_spring_damper();
    sys.set_constant("mass", 2.0).unwrap();
    sys.set_constant("damping", 1.2).unwrap();
    sys.set_constant("stiffness", 50.0).unwrap();
    sys
}

#[test]
fn sdof_step_and_impulse_match_closed_forms() {
    let sys = damped_sdof();
    let (m, k, wn, zeta) = (2.0, 50.0, 5.0f64, 0.06f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    // A step of 10 N at t = 0.123 s, between samples: the step is a step boundary.
    let t = forced_response(
        &sys,
        &[("position", Forcing::step(10.0, 0.123))],
        Sampling::until(6.0),
    )
    .unwrap();
    let x = t.column("position").unwrap();
    for (i, &ti) in t.time().iter().enumerate() {
        let tau = ti - 0.123;
        let exact = if tau < 0.0 {
            0.0
        } else {
            10.0 / k
                * (1.0
                    - (-zeta * wn * tau).exp()
                        * ((wd * tau).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * tau).sin()))
        };
        assert!(
            (x[i] - exact).abs() < 1e-13,
            "step at t = {ti}: {} vs {exact}",
            x[i]
        );
    }
    let f = t.column("forcing_function_position").unwrap();
    assert_eq!((f[12], f[13]), (0.0, 10.0));

    // An impulse of 0.5 N s at t = 1 s: x = J/(m wd) e^(-zeta wn tau) sin(wd tau).
    let t = forced_response(
        &sys,
        &[("position", Forcing::impulse(0.5, 1.0))],
        Sampling::until(5.0),
    )
    .unwrap();
    let (x, v) = (t.column("position").unwrap(), t.column("velocity").unwrap());
    assert_eq!((x[99], v[99]), (0.0, 0.0));
    assert!(
        (v[100] - 0.5 / m).abs() < 1e-15,
        "the sample at the impulse shows the jump"
    );
    for (i, &ti) in t.time().iter().enumerate().skip(100) {
        let tau = ti - 1.0;
        let exact = 0.5 / (m * wd) * (-zeta * wn * tau).exp() * (wd * tau).sin();
        assert!((x[i] - exact).abs() < 1e-14, "impulse at t = {ti}");
    }
}

#[test]
fn sdof_ramp_polynomial_and_constant_match_closed_forms() {
    // Undamped m = 1, k = 100: a ramp s t gives x = s/k (t - sin(wn t)/wn).
    let sys = mass_spring_damper();
    let t = forced_response(
        &sys,
        &[("position", Forcing::ramp(3.0, 0.0))],
        Sampling::until(4.0),
    )
    .unwrap();
    let x = t.column("position").unwrap();
    for (i, &ti) in t.time().iter().enumerate() {
        let exact = 3.0 / 100.0 * (ti - (10.0 * ti).sin() / 10.0);
        assert!((x[i] - exact).abs() < 1e-13);
    }
    // Gravity preload on a hanging mass from rest: x = -m g / k (1 - cos wn t); and the
    // same as a degree-0 polynomial plus a zero quadratic term.
    for f in [
        Forcing::constant(-9.81),
        Forcing::polynomial(vec![-9.81, 0.0, 0.0]),
    ] {
        let t = forced_response(&sys, &[("position", f)], Sampling::until(2.0)).unwrap();
        let x = t.column("position").unwrap();
        for (i, &ti) in t.time().iter().enumerate() {
            let exact = -9.81 / 100.0 * (1.0 - (10.0 * ti).cos());
            assert!((x[i] - exact).abs() < 1e-14);
        }
    }
}

/// A 3-DoF chain with non-proportional damping, some initial motion.
fn chain3() -> MultiDoFLinearSystem {
    let mut sys = MultiDoFLinearSystem::new();
    sys.add_constant("m", 1.5).unwrap();
    sys.add_constant("k", 40.0).unwrap();
    sys.add_constant("c", 0.3).unwrap();
    for (x, v, x0) in [("x1", "v1", 0.01), ("x2", "v2", 0.0), ("x3", "v3", -0.02)] {
        sys.add_coordinate_with_speed(x, x0, v, 0.05).unwrap();
    }
    sys.set_canonical_matrices(by_name(["m", "k", "c"], |[m, k, c]| {
        (
            dmatrix![m, 0.0, 0.0; 0.0, 2.0 * m, 0.0; 0.0, 0.0, m],
            dmatrix![3.0 * c, -c, 0.0; -c, c, 0.0; 0.0, 0.0, 0.0],
            dmatrix![2.0 * k, -k, 0.0; -k, 2.0 * k, -k; 0.0, -k, k],
        )
    }))
    .unwrap();
    sys
}

#[test]
fn forced_building_matches_fine_rk4() {
    let mut building = forced_building();
    building
        .add_forcing("x2", Forcing::step(-50.0, 3.3))
        .unwrap();
    let t = building.forced_response(20.0).unwrap();
    let a = building.state_matrix().unwrap();
    let f = |stepped: bool| {
        let a = &a;
        move |time: f64, y: &[f64; 8]| -> [f64; 8] {
            let mut d: [f64; 8] = std::array::from_fn(|i| (0..8).map(|j| a[(i, j)] * y[j]).sum());
            d[7] += 100.0 * (2.0 * time).sin() / 4000.0;
            if stepped {
                d[5] += -50.0 / 4000.0;
            }
            d
        }
    };
    // Integrate in two legs so the step time is a step boundary for RK4 too; 20 steps of
    // 5e-4 s per 0.01 s sample.
    let leg1 = rk4::uniform(f(false), 0.0, BUILDING_STATE, 5e-4, 20, 330);
    let leg2 = rk4::uniform(f(true), 3.3, *leg1.last().unwrap(), 5e-4, 20, 1_670);
    let reference: Vec<&[f64; 8]> = leg1.iter().chain(&leg2[1..]).collect();
    assert_eq!(reference.len(), 2001);
    let mut worst: f64 = 0.0;
    for (i, name) in ["x1", "x2", "x3", "x4", "v1", "v2", "v3", "v4"]
        .iter()
        .enumerate()
    {
        let column = t.column(name).unwrap();
        for (k, y) in reference.iter().enumerate() {
            worst = worst.max((column[k] - y[i]).abs());
        }
    }
    assert!(worst < 1e-10, "worst difference {worst}");
    let x4_acc = t.column("x4_acc").unwrap();
    let f4 = t.column("forcing_function_x4").unwrap();
    assert!((f4[25] - 100.0 * 0.5f64.sin()).abs() < 1e-12);
    // The acceleration column includes the force: x4'' = (k4 (x3 - x4) + F4) / m4.
    let (x3, x4) = (t.column("x3").unwrap(), t.column("x4").unwrap());
    assert!((x4_acc[25] - (5000.0 * (x3[25] - x4[25]) + f4[25]) / 4000.0).abs() < 1e-14);
}

#[test]
fn responses_superpose() {
    let forcing_a = (
        "x1",
        Forcing::from(Cosine {
            amplitude: 3.0,
            frequency: 4.1,
        }),
    );
    let forcing_b = (
        "x3",
        Forcing::from(Fourier {
            a0: 1.0,
            a: vec![0.5, 0.0, -0.2],
            b: vec![0.0, 1.0, 0.3],
            frequency: 2.3,
        }),
    );
    let forcing_c = (
        "x2",
        Forcing::sampled(vec![0.0, 0.7, 1.9, 5.0], vec![0.0, 2.0, -1.0, 0.5]),
    );
    let sys = chain3();
    let mut rest = chain3();
    for name in ["x1", "x2", "x3"] {
        rest.set_coordinate(name, 0.0).unwrap();
    }
    for name in ["v1", "v2", "v3"] {
        rest.set_speed(name, 0.0).unwrap();
    }
    let s = Sampling::until(8.0).starting_at(0.5).at_rate(50.0);
    let all = forced_response(
        &sys,
        &[forcing_a.clone(), forcing_b.clone(), forcing_c.clone()],
        s,
    )
    .unwrap();
    let free = resonance::linear::free_response(&sys, s).unwrap();
    let parts: Vec<Trajectory> = [forcing_a, forcing_b, forcing_c]
        .into_iter()
        .map(|f| forced_response(&rest, &[f], s).unwrap())
        .collect();
    for name in ["x1", "x2", "x3", "v1", "v2", "v3", "x2_acc"] {
        let total = all.column(name).unwrap();
        for (k, &x) in total.iter().enumerate() {
            let sum = free.column(name).unwrap()[k]
                + parts
                    .iter()
                    .map(|p| p.column(name).unwrap()[k])
                    .sum::<f64>();
            assert!((x - sum).abs() < 1e-12, "{name}[{k}]");
        }
    }
    assert_eq!(
        all.column_names()[9..],
        [
            "forcing_function_x1",
            "forcing_function_x2",
            "forcing_function_x3"
        ]
    );
}

#[test]
fn sampled_data_is_exact_and_closures_meet_the_hold_bound() {
    let sys = chain3();
    let s = Sampling::until(10.0);
    // A sampled ramp, with data times off the output grid, equals the exact ramp.
    let exact = forced_response(&sys, &[("x2", Forcing::ramp(0.4, 0.0))], s).unwrap();
    let times: Vec<f64> = (0..=37).map(|i| i as f64 * 0.2777).collect();
    let values: Vec<f64> = times.iter().map(|t| 0.4 * t).collect();
    let data = forced_response(&sys, &[("x2", Forcing::sampled(times, values))], s).unwrap();
    for name in ["x1", "x2", "x3", "v2"] {
        let (a, b) = (exact.column(name).unwrap(), data.column(name).unwrap());
        assert!(
            a.iter().zip(b).all(|(p, q)| (p - q).abs() < 1e-12),
            "{name}"
        );
    }
    // A closure sin(w t) against the exact sine: output at 2 Hz, so the hold grid is set
    // by 20 points per the shortest natural period. Its error must be within the
    // documented amplitude bound (w h)^2/12 of the response.
    let w = 7.0;
    let exact = forced_response(
        &sys,
        &[(
            "x1",
            Forcing::from(Sine {
                amplitude: 1.0,
                frequency: w,
            }),
        )],
        s.at_rate(2.0),
    )
    .unwrap();
    let closure =
        Forcing::function(by_name(["time"], move |[t]| (w * t).sin())).with_shortest_period(0.9);
    let held = forced_response(&sys, &[("x1", closure)], s.at_rate(2.0)).unwrap();
    let peak = exact
        .column("x1")
        .unwrap()
        .iter()
        .fold(0.0f64, |a, x| a.max(x.abs()));
    let error = exact
        .column("x1")
        .unwrap()
        .iter()
        .zip(held.column("x1").unwrap())
        .fold(0.0f64, |a, (p, q)| a.max((p - q).abs()));
    let h = 0.9 / 20.0;
    assert!(
        error > 0.0 && error < (w * h).powi(2) / 12.0 * peak,
        "{error} vs {peak}"
    );
    // Forcing column of the closure is its exact value at the samples.
    let f = held.column("forcing_function_x1").unwrap();
    assert!((f[3] - (w * 1.5).sin()).abs() < 1e-15);
}

#[test]
fn closures_read_constants_and_time_only_measurements() {
    let mut building = four_story_building();
    building.add_constant("amplitude", 100.0).unwrap();
    building.add_constant("frequency", 2.0).unwrap();
    building
        .add_measurement("phase", by_name(["frequency", "time"], |[w, t]| w * t))
        .unwrap();
    building
        .add_forcing(
            "x4",
            Forcing::function(by_name(["amplitude", "phase"], |[a, p]| a * p.sin())),
        )
        .unwrap();
    let held = building.forced_response(30.0).unwrap();
    building.clear_forcing();
    building
        .add_forcing(
            "x4",
            Forcing::from(Sine {
                amplitude: 100.0,
                frequency: 2.0,
            }),
        )
        .unwrap();
    let exact = building.forced_response(30.0).unwrap();
    let (a, b) = (exact.column("x4").unwrap(), held.column("x4").unwrap());
    let error = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
    // 100 Hz output: h = 0.01 s, (2 h)^2/12 = 3.3e-5 relative.
    let peak = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(error < 3.4e-5 * peak, "{error}");
    // Once the closure is cleared, the measurement it read can be removed.
    building.remove("phase").unwrap();
}

#[test]
fn ground_motion_of_a_damped_chain_matches_rk4_and_closed_forms() {
    // Two masses; the first tied to the ground by k1, c1 (absolute coordinates).
    let mut sys = MultiDoFLinearSystem::new();
    for (name, value) in [
        ("m1", 2.0),
        ("m2", 1.0),
        ("k1", 80.0),
        ("k2", 30.0),
        ("c1", 0.8),
        ("c2", 0.2),
    ] {
        sys.add_constant(name, value).unwrap();
    }
    for (x, v) in [("x1", "v1"), ("x2", "v2")] {
        sys.add_coordinate_with_speed(x, 0.0, v, 0.0).unwrap();
    }
    sys.set_canonical_matrices(by_name(
        ["m1", "m2", "k1", "k2", "c1", "c2"],
        |[m1, m2, k1, k2, c1, c2]| {
            (
                dmatrix![m1, 0.0; 0.0, m2],
                dmatrix![c1 + c2, -c2; -c2, c2],
                dmatrix![k1 + k2, -k2; -k2, k2],
            )
        },
    ))
    .unwrap();
    let (y0, w) = (0.02, 3.0);
    let t = sys
        .ground_excitation_response(
            GroundMotion::new(Forcing::from(Sine {
                amplitude: y0,
                frequency: w,
            })),
            10.0,
        )
        .unwrap();
    assert_eq!(
        t.column_names(),
        [
            "x1",
            "x1_acc",
            "x2",
            "x2_acc",
            "v1",
            "v2",
            "forcing_function_x1",
            "displacing_function"
        ]
    );
    // The physical equations: m1 x1'' = -k1 (x1 - y) - c1 (v1 - y') - k2 (x1 - x2) - c2 (v1 - v2).
    let f = |time: f64, s: &[f64; 4]| -> [f64; 4] {
        let (y, dy) = (y0 * (w * time).sin(), y0 * w * (w * time).cos());
        let [x1, x2, v1, v2] = *s;
        [
            v1,
            v2,
            (-80.0 * (x1 - y) - 0.8 * (v1 - dy) - 30.0 * (x1 - x2) - 0.2 * (v1 - v2)) / 2.0,
            (-30.0 * (x2 - x1) - 0.2 * (v2 - v1)) / 1.0,
        ]
    };
    // 100 steps of 1e-4 s per 0.01 s sample.
    let reference = rk4::uniform(f, 0.0, [0.0; 4], 1e-4, 100, 1_000);
    for (i, name) in ["x1", "x2", "v1", "v2"].iter().enumerate() {
        let column = t.column(name).unwrap();
        for (k, y) in reference.iter().enumerate() {
            assert!((column[k] - y[i]).abs() < 1e-11, "{name}[{k}]");
        }
    }
    let y = t.column("displacing_function").unwrap();
    assert!((y[50] - y0 * 1.5f64.sin()).abs() < 1e-15);
    let force = t.column("forcing_function_x1").unwrap();
    let expected = 80.0 * y0 * 1.5f64.sin() + 0.8 * y0 * w * 1.5f64.cos();
    assert!((force[50] - expected).abs() < 1e-12);

    // A ground step Y of a single DoF with a damper: the Dirac c Y delta kicks the speed,
    // x = step response to k Y plus impulse response to c Y.
    let sdof = damped_sdof();
    let (m, c, k, wn, zeta) = (2.0, 1.2, 50.0, 5.0f64, 0.06f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let t = ground_excitation_response(
        &sdof,
        &GroundMotion::new(Forcing::step(0.1, 0.0)),
        &[],
        Sampling::until(3.0),
    )
    .unwrap();
    let x = t.column("position").unwrap();
    for (i, &tau) in t.time().iter().enumerate() {
        let decay = (-zeta * wn * tau).exp();
        let step = 0.1
            * (1.0
                - decay
                    * ((wd * tau).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * tau).sin()));
        let kick = c * 0.1 / (m * wd) * decay * (wd * tau).sin();
        assert!((x[i] - (step + kick)).abs() < 1e-14, "t = {tau}");
    }
    let _ = k;
}

#[test]
fn steady_state_matches_the_receptance() {
    // Started on the steady state the receptance predicts, the forced response stays on it.
    let mut sys = chain3();
    let w = 3.7;
    let h = sys.receptance(&[w]).unwrap();
    let names = ["x1", "x2", "x3"];
    let (mut amplitude, mut lag) = (vec![], vec![]);
    for (i, name) in names.iter().enumerate() {
        amplitude.push(2.0 * h.amplitude(name, "x2").unwrap()[0]);
        lag.push(h.phase(name, "x2").unwrap()[0]);
        sys.set_coordinate(name, amplitude[i] * (-lag[i]).cos())
            .unwrap();
        sys.set_speed(&format!("v{}", i + 1), -w * amplitude[i] * (-lag[i]).sin())
            .unwrap();
    }
    sys.add_forcing(
        "x2",
        Forcing::from(Cosine {
            amplitude: 2.0,
            frequency: w,
        }),
    )
    .unwrap();
    let t = sys.forced_response(40.0).unwrap();
    for (i, name) in names.iter().enumerate() {
        let x = t.column(name).unwrap();
        for (k, &ti) in t.time().iter().enumerate() {
            let expected = amplitude[i] * (w * ti - lag[i]).cos();
            assert!((x[k] - expected).abs() < 1e-12, "{name} at t = {ti}");
        }
    }
}

#[test]
fn forcing_refusals_have_helpful_messages() {
    let mut building = four_story_building();
    assert_eq!(
        building.forced_response(10.0).unwrap_err().to_string(),
        "forced_response needs a forcing, and none is attached; attach one with add_forcing (for example `sys.add_forcing(\"x1\", Sine { amplitude: 1.0, frequency: 2.0 }.into())`), or call free_response for the unforced motion"
    );
    assert_eq!(
        building
            .add_forcing("x3", Forcing::function(by_name(["v1", "time"], |[v, _]| -v)))
            .unwrap_err()
            .to_string(),
        "the forcing on 'x3' reads the speed 'v1', but a forcing may depend only on time, constants and measurements of time and constants; a force that depends on the motion belongs in the damping matrix C or the stiffness matrix K, or, if it is nonlinear, in a nonlinear system"
    );
    building
        .add_measurement("drift", by_name(["x4", "x3"], |[a, b]| a - b))
        .unwrap();
    building
        .add_measurement(
            "double_drift",
            by_name(["drift", "time"], |[d, t]| 2.0 * d * t),
        )
        .unwrap();
    assert_eq!(
        building
            .add_forcing("x1", Forcing::function(by_name(["double_drift"], |[d]| d)))
            .unwrap_err()
            .to_string(),
        "the forcing on 'x1' reads the measurement of the state 'double_drift', but a forcing may depend only on time, constants and measurements of time and constants; a force that depends on the motion belongs in the damping matrix C or the stiffness matrix K, or, if it is nonlinear, in a nonlinear system"
    );
    assert_eq!(
        building.add_forcing("x5", Forcing::constant(1.0)).unwrap_err().to_string(),
        "unknown name 'x5' in the coordinates add_forcing can push (did you mean 'x1'?); the system has: x1, x2, x3, x4"
    );
    assert_eq!(
        building
            .add_forcing("x1", Forcing::function(by_name(["amplitud"], |[a]| a)))
            .unwrap_err()
            .to_string(),
        "unknown name 'amplitud' in the forcing on 'x1'; the system has: m1, m2, m3, m4, k1, k2, k3, k4, x1, x2, x3, x4, v1, v2, v3, v4, drift, double_drift, time"
    );
    assert_eq!(
        building
            .ground_excitation_response(GroundMotion::new(Forcing::impulse(1.0, 0.0)), 1.0)
            .unwrap_err()
            .to_string(),
        "an impulse cannot describe the ground motion (the ground would have to move infinitely fast); give the ground displacement or acceleration as a step, ramp, sinusoid, Fourier series, polynomial, samples or closure, or apply an impulse force to a coordinate with add_forcing"
    );
    assert_eq!(
        building
            .ground_excitation_response(
                GroundMotion::new(Forcing::from(Sine { amplitude: 1.0, frequency: 1.0 })).with_influence(vec![1.0, 1.0]),
                1.0
            )
            .unwrap_err()
            .to_string(),
        "the ground influence vector has 2 entries, but the system has 4 coordinates; give one entry per coordinate (1 for a coordinate that moves with the ground, 0 for one that does not)"
    );
    // A constant read by an attached closure cannot be removed.
    building.add_constant("amplitude", 1.0).unwrap();
    building
        .add_forcing(
            "x4",
            Forcing::function(by_name(["amplitude", "time"], |[a, t]| a * t)),
        )
        .unwrap();
    assert_eq!(
        building.remove("amplitude").unwrap_err().to_string(),
        "'amplitude' cannot be removed: the forcing function 1 on 'x4' reads it; remove or replace that first"
    );
    // A closure that blows up names the time.
    let mut sys = four_story_building();
    sys.add_forcing(
        "x1",
        Forcing::function(by_name(["time"], |[t]| 1.0 / (t - 0.5))),
    )
    .unwrap();
    assert_eq!(
        sys.forced_response(1.0).unwrap_err().to_string(),
        "the forcing on 'x1' at t = 0.5 s is inf, but it must be a finite number; check for a division by zero or an overflow"
    );
}

#[test]
fn absolute_time_initial_time_and_edge_events() {
    let sys = damped_sdof();
    let (m, k, wn, zeta) = (2.0, 50.0, 5.0f64, 0.06f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    // A step before the initial time is already on; an impulse at the initial time acts
    // at once; an impulse at the final time shows in the last sample.
    let s = Sampling::until(3.0).starting_at(1.0);
    let t = forced_response(
        &sys,
        &[
            ("position", Forcing::step(10.0, 0.2)),
            ("position", Forcing::impulse(0.5, 1.0)),
            ("position", Forcing::impulse(0.25, 3.0)),
        ],
        s,
    )
    .unwrap();
    let (x, v) = (t.column("position").unwrap(), t.column("velocity").unwrap());
    assert_eq!((x[0], v[0]), (0.0, 0.5 / m));
    for (i, &ti) in t.time().iter().enumerate().take(200) {
        let tau = ti - 1.0;
        let decay = (-zeta * wn * tau).exp();
        let step = 10.0 / k
            * (1.0
                - decay
                    * ((wd * tau).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * tau).sin()));
        let kick = 0.5 / (m * wd) * decay * (wd * tau).sin();
        assert!((x[i] - (step + kick)).abs() < 1e-14, "t = {ti}");
    }
    let before = forced_response(
        &sys,
        &[
            ("position", Forcing::step(10.0, 0.2)),
            ("position", Forcing::impulse(0.5, 1.0)),
        ],
        s,
    )
    .unwrap();
    let last = v.len() - 1;
    assert!((v[last] - before.column("velocity").unwrap()[last] - 0.25 / m).abs() < 1e-15);
    // A single-sample grid gives the initial state (after an impulse there).
    let one = forced_response(
        &sys,
        &[("position", Forcing::impulse(1.0, 0.0))],
        0.0.into(),
    )
    .unwrap();
    assert_eq!(one.column("velocity").unwrap(), &[0.5]);
    // Forcing time is absolute: from t0 = 2 s at rest, cos(w t) starts at cos(2 w).
    let t = forced_response(
        &sys,
        &[(
            "position",
            Forcing::from(Cosine {
                amplitude: 1.0,
                frequency: 3.0,
            }),
        )],
        Sampling::until(2.5).starting_at(2.0),
    )
    .unwrap();
    assert_eq!(
        t.column("forcing_function_position").unwrap()[0],
        (6.0f64).cos()
    );
    let acc = t.column("position_acc").unwrap();
    assert!((acc[0] - (6.0f64).cos() / m).abs() < 1e-15);
}

#[test]
fn ground_acceleration_is_integrated_exactly() {
    let mut sys = chain3();
    for name in ["x1", "x2", "x3"] {
        sys.set_coordinate(name, 0.0).unwrap();
    }
    for name in ["v1", "v2", "v3"] {
        sys.set_speed(name, 0.0).unwrap();
    }
    let s = Sampling::until(6.0);
    // a = -Y w² sin(w t) from rest: y = Y sin(w t) - Y w t, a sine plus a ramp.
    let (y0, w) = (0.03, 2.5);
    let from_acc = ground_excitation_response(
        &sys,
        &GroundMotion::from_acceleration(Forcing::from(Sine {
            amplitude: -y0 * w * w,
            frequency: w,
        })),
        &[],
        s,
    )
    .unwrap();
    let sine = ground_excitation_response(
        &sys,
        &GroundMotion::new(Forcing::from(Sine {
            amplitude: y0,
            frequency: w,
        })),
        &[],
        s,
    )
    .unwrap();
    let ramp = ground_excitation_response(
        &sys,
        &GroundMotion::new(Forcing::ramp(-y0 * w, 0.0)),
        &[],
        s,
    )
    .unwrap();
    for name in [
        "x1",
        "x3",
        "v2",
        "x1_acc",
        "displacing_function",
        "forcing_function_x1",
    ] {
        let (a, b, c) = (
            from_acc.column(name).unwrap(),
            sine.column(name).unwrap(),
            ramp.column(name).unwrap(),
        );
        for k in 0..a.len() {
            assert!((a[k] - (b[k] + c[k])).abs() < 1e-12, "{name}[{k}]");
        }
    }
    // A sampled accelerogram a = 0.6 t (data off the grid) against y = 0.1 t³, exactly.
    let times: Vec<f64> = (0..=13).map(|i| 0.4567 * i as f64).collect();
    let values: Vec<f64> = times.iter().map(|t| 0.6 * t).collect();
    let record = ground_excitation_response(
        &sys,
        &GroundMotion::from_acceleration(Forcing::sampled(times, values)),
        &[],
        s,
    )
    .unwrap();
    let cubic = ground_excitation_response(
        &sys,
        &GroundMotion::new(Forcing::polynomial(vec![0.0, 0.0, 0.0, 0.1])),
        &[],
        s,
    )
    .unwrap();
    // Compared up to the last data time, 5.9371 s (the last value is held after it).
    for name in ["x1", "x2", "v3", "displacing_function"] {
        let (a, b) = (record.column(name).unwrap(), cubic.column(name).unwrap());
        for k in 0..=593 {
            assert!(
                (a[k] - b[k]).abs() < 1e-11 * (1.0 + b[k].abs()),
                "{name}[{k}]"
            );
        }
    }
}

#[test]
fn steer_torque_on_the_bicycle_matches_rk4() {
    // Non-diagonal, non-symmetric M, C, K: a ramp-then-held steer torque at v = 5 m/s.
    let mut bike = resonance::systems::bicycle();
    bike.set_constant("v", 5.0).unwrap();
    bike.add_forcing("delta", Forcing::sampled(vec![0.0, 0.5], vec![0.0, 2.0]))
        .unwrap();
    let t = bike.forced_response(4.0).unwrap();
    let m = bike.canonical_matrices().unwrap();
    let a = bike.state_matrix().unwrap();
    let b = m.mass.clone().try_inverse().unwrap().column(1).into_owned();
    let f = |time: f64, y: &[f64; 4]| -> [f64; 4] {
        let torque = if time < 0.5 { 4.0 * time } else { 2.0 };
        std::array::from_fn(|i| {
            let free: f64 = (0..4).map(|j| a[(i, j)] * y[j]).sum();
            free + if i >= 2 { b[i - 2] * torque } else { 0.0 }
        })
    };
    // 0.5 s is a multiple of the step, so the kink of the torque is a step boundary; 100
    // steps of 1e-4 s per 0.01 s sample.
    let reference = rk4::uniform(f, 0.0, [0.0, 0.0, 0.5, 0.0], 1e-4, 100, 400);
    for (i, name) in ["phi", "delta", "phidot", "deltadot"].iter().enumerate() {
        let column = t.column(name).unwrap();
        for (k, y) in reference.iter().enumerate() {
            assert!(
                (column[k] - y[i]).abs() < 1e-9,
                "{name}[{k}]: {} vs {}",
                column[k],
                y[i]
            );
        }
    }
}

/// A closure forcing faster than the system's own periods, on a coarse sampling grid:
/// the hold grid is refined until it follows the closure, so the response matches the
/// exact one of the same sinusoid to the hold's documented accuracy (it was 79 % off);
/// a closure that jumps is refused with what to use instead.
#[test]
fn a_fast_closure_forcing_refines_its_hold_grid() {
    let mut exact = four_story_building();
    let mut held = four_story_building();
    for i in 1..=4 {
        for sys in [&mut exact, &mut held] {
            sys.set_coordinate(&format!("x{i}"), 0.0).unwrap();
        }
    }
    exact
        .add_forcing(
            "x4",
            Sine {
                amplitude: 100.0,
                frequency: 20.0,
            }
            .into(),
        )
        .unwrap();
    held.add_forcing(
        "x4",
        Forcing::function(by_name(["time"], |[t]| 100.0 * (20.0 * t).sin())),
    )
    .unwrap();
    let grid = Sampling::until(30.0).at_rate(1.0);
    let a = exact.forced_response(grid).unwrap();
    let b = held.forced_response(grid).unwrap();
    let (xa, xb) = (a.column("x4").unwrap(), b.column("x4").unwrap());
    let scale = xa.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let error = xa
        .iter()
        .zip(xb)
        .fold(0.0_f64, |m, (p, q)| m.max((p - q).abs()));
    assert!(error < 0.01 * scale, "error {error} of {scale}");

    let mut jump = four_story_building();
    jump.add_forcing(
        "x1",
        Forcing::function(by_name(["time"], |[t]| if t < 0.5 { 0.0 } else { 100.0 })),
    )
    .unwrap();
    let message = jump
        .forced_response(Sampling::until(1.0).at_rate(10.0))
        .unwrap_err()
        .to_string();
    assert!(
        message.starts_with(
            "the forcing on 'x1' changes faster than its hold grid can follow even at a step of "
        ),
        "{message}"
    );
    assert!(message.ends_with("a jump belongs in Forcing::step, measured data in Forcing::sampled, and a sinusoid in Sine or Cosine (exact); or declare the forcing's shortest period with with_shortest_period"), "{message}");
}

/// A declared shortest period in the wrong unit, and a measurement named like a forcing
/// column, are refused for what they are (they read as a too-large trajectory and a taken
/// column before).
#[test]
fn a_wrong_unit_period_and_a_column_named_measurement_say_what_they_are() {
    let mut building = four_story_building();
    building
        .add_forcing(
            "x4",
            Forcing::function(by_name(["time"], |[t]| (2000.0 * t).sin()))
                .with_shortest_period(1e-9),
        )
        .unwrap();
    assert_eq!(
        building.forced_response(10.0).unwrap_err().to_string(),
        "the shortest period declared for a closure forcing is 1.00000e-9 s, which needs 2.00200e11 hold points at 20 per period, more than can be computed; with_shortest_period takes seconds, so check its unit (a millisecond is 0.001)"
    );
    let mut building = four_story_building();
    building
        .add_measurement("forcing_function_x4", by_name(["x4"], |[x]| 2.0 * x))
        .unwrap();
    building
        .add_forcing(
            "x4",
            Sine {
                amplitude: 1.0,
                frequency: 1.0,
            }
            .into(),
        )
        .unwrap();
    assert_eq!(
        building.forced_response(1.0).unwrap_err().to_string(),
        "the measurement 'forcing_function_x4' has the name of the column the forced response gives the force on 'x4'; rename the measurement (a forcing column needs that name)"
    );
}
