//! The textbook cases of the original's test suite.

use resonance_core::prelude::*;
use resonance_core::systems::{base_excitation, mass_spring_damper};
use resonance_testing::msd;

use crate::fit_sinusoid;

/// Inman, Example 2.1.1: m = 10 kg, k = 1000 N/m, x0 = 0, v0 = 0.2 m/s, F0 = 23 N,
/// w = 20 rad/s.
fn inman_2_1_1(c: f64) -> SingleDoFLinearSystem {
    msd(10.0, c, 1000.0, 0.0, 0.2)
}

#[test]
fn inman_2_1_1_undamped_matches_the_book() {
    let mut sys = inman_2_1_1(0.0);
    let t = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: 23.0,
                frequency: 20.0,
            },
            5.0,
        )
        .unwrap();
    // x = (v0/wn) sin(wn t) + (x0 - f0/(wn^2 - w^2)) cos(wn t) + f0/(wn^2 - w^2) cos(w t)
    let (wn, w, f0, v0) = (10.0_f64, 20.0_f64, 2.3, 0.2);
    let x_ss = f0 / (wn * wn - w * w);
    for (i, &time) in t.time().iter().enumerate() {
        let book = v0 / wn * (wn * time).sin() - x_ss * (wn * time).cos() + x_ss * (w * time).cos();
        assert!(
            (t.column("x").unwrap()[i] - book).abs() < 1e-15,
            "t = {time}"
        );
    }
    assert_eq!(t.column_names(), ["x", "x_acc", "v", "forcing_function"]);
    let forcing = t.column("forcing_function").unwrap();
    assert_eq!(forcing[0], 23.0);
    assert!((forcing[17] - 23.0 * (20.0 * t.time()[17]).cos()).abs() < 1e-15);
}

#[test]
fn inman_2_1_1_damped_sinusoidal_equals_periodic_with_one_cosine() {
    let mut sys = inman_2_1_1(10.0);
    let sinusoidal = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: 23.0,
                frequency: 20.0,
            },
            5.0,
        )
        .unwrap();
    let periodic = sys
        .periodic_forcing_response(
            Fourier {
                a0: 0.0,
                a: vec![23.0],
                b: vec![0.0],
                frequency: 20.0,
            },
            5.0,
        )
        .unwrap();
    assert_eq!(sinusoidal, periodic);
    // Coefficients collected from a slice: the same series.
    let listed = sys
        .periodic_forcing_response(
            Fourier {
                a0: 0.0,
                a: [23.0][..].to_vec(),
                b: [0.0][..].to_vec(),
                frequency: 20.0,
            },
            5.0,
        )
        .unwrap();
    assert_eq!(sinusoidal, listed);
    // N = 1 and N = 2 with a mean force (the original's a0 = 0.1, w = 4 pi).
    let w = 4.0 * PI;
    for (an, bn) in [(vec![0.1], vec![0.2]), (vec![0.1, 0.02], vec![0.2, 0.03])] {
        let t = sys
            .periodic_forcing_response(
                Fourier {
                    a0: 0.1,
                    a: an.clone(),
                    b: bn.clone(),
                    frequency: w,
                },
                5.0,
            )
            .unwrap();
        let forcing = t.column("forcing_function").unwrap();
        for (i, &time) in t.time().iter().enumerate() {
            let expected: f64 = 0.05
                + an.iter().zip(&bn).enumerate().fold(0.0, |s, (n, (a, b))| {
                    let nw = (n + 1) as f64 * w;
                    s + a * (nw * time).cos() + b * (nw * time).sin()
                });
            assert!((forcing[i] - expected).abs() < 1e-15);
        }
    }
}

/// Inman, Example 3.3.2: m = 1, c = 10, k = 1000, x0 = 0.01, v0 = 3, base y = 0.05 sin(3 t),
/// 4 s at 100 Hz.
#[test]
fn inman_3_3_2_base_excitation() {
    let mut sys = base_excitation();
    sys.set_constant("damping", 10.0).unwrap();
    sys.set_constant("stiffness", 1000.0).unwrap();
    sys.set_coordinate("position", 0.01).unwrap();
    sys.set_speed("velocity", 3.0).unwrap();
    let (y, wb) = (0.05, 3.0);
    let sinusoidal = sys
        .sinusoidal_base_displacing_response(
            Sine {
                amplitude: y,
                frequency: wb,
            },
            4.0,
        )
        .unwrap();
    let periodic = sys
        .periodic_base_displacing_response(
            Fourier {
                a0: 0.0,
                a: vec![0.0],
                b: vec![y],
                frequency: wb,
            },
            4.0,
        )
        .unwrap();
    assert_eq!(sinusoidal, periodic);

    let zeta = sys.damping_ratio().unwrap();
    let wn = sys.natural_frequency().unwrap();
    let wd = sys.damped_natural_frequency().unwrap();
    assert!((zeta - 0.15811388300841897).abs() < 1e-16);
    assert!((wn - 31.622776601683793).abs() < 1e-14);
    assert!((wd - 31.22498999199199).abs() < 1e-14);

    // The book's steady state: X cos(wb t - theta1 - theta2).
    let x_amp = wn
        * y
        * ((wn * wn + (2.0 * zeta * wb).powi(2))
            / ((wn * wn - wb * wb).powi(2) + (2.0 * zeta * wn * wb).powi(2)))
        .sqrt();
    assert!((x_amp - 0.05045367289640671).abs() < 1e-16);
    let theta1 = (2.0 * zeta * wn * wb).atan2(wn * wn - wb * wb);
    let theta2 = wn.atan2(2.0 * zeta * wb);
    assert!((theta1 - 0.03026320970951567).abs() < 1e-16);
    assert!((theta2 - 1.5408053219380187).abs() < 1e-15);
    let transmissibility = sys.displacement_transmissibility(&[wb]).unwrap();
    assert!((transmissibility.amplitudes[0] * y - x_amp).abs() < 1e-15);
    // x = X cos(w t - theta) = X sin(w t - (theta - pi/2)): the lag behind y = Y sin(w t).
    assert!((transmissibility.phases[0] - (theta1 + theta2 - PI / 2.0)).abs() < 1e-15);

    // The transient A e^(-zeta wn t) sin(wd t + phi), fitted from the computed response.
    let times = sinusoidal.time();
    let x = sinusoidal.column("position").unwrap();
    let steady = |t: f64| x_amp * (wb * t - theta1 - theta2).cos();
    let scaled: Vec<f64> = times
        .iter()
        .zip(x)
        .map(|(&t, &x)| (x - steady(t)) * (zeta * wn * t).exp())
        .collect();
    // A sin(wd t + phi) = (A sin phi) cos(wd t) + (A cos phi) sin(wd t)
    // Over the first second, where e^(zeta wn t) amplifies rounding by at most e^5.
    let (a_sin, a_cos, residual) = fit_sinusoid(&times[..=100], &scaled[..=100], wd, 0.0);
    let (a, phi) = (a_sin.hypot(a_cos), a_sin.atan2(a_cos));
    assert!(residual < 1e-14, "{residual}");
    assert!((a - 0.0934).abs() < 1e-4, "A = {a}");
    assert!((phi - 0.1074).abs() < 1e-4, "phi = {phi}");
    assert!((a - 0.09337146).abs() < 1e-8 && (phi - 0.10745285).abs() < 1e-8);

    // The full book solution, point by point.
    for (i, &t) in times.iter().enumerate() {
        let book = a * (-zeta * wn * t).exp() * (wd * t + phi).sin() + steady(t);
        assert!((x[i] - book).abs() <= 1e-7 * book.abs() + 1e-15, "t = {t}");
    }
    let displacing = sinusoidal.column("displacing_function").unwrap();
    assert!((displacing[50] - y * (wb * 0.5).sin()).abs() < 1e-17);
    assert_eq!(sinusoidal.unit("displacing_function").unwrap(), Some("m"));
    let forcing = sinusoidal.column("forcing_function").unwrap();
    assert!(
        (forcing[50] - (10.0 * y * wb * 1.5_f64.cos() + 1000.0 * y * 1.5_f64.sin())).abs() < 1e-13
    );
}

/// The original's base-excitation test: m = 100, c = 30, k = 100 (its `stifness` typo
/// leaves k at the default), Y = 0.03, w = 6.
#[test]
fn original_base_excitation_sinusoidal_equals_periodic() {
    let mut sys = base_excitation();
    sys.set_constant("mass", 100.0).unwrap();
    sys.set_constant("damping", 30.0).unwrap();
    let sinusoidal = sys
        .sinusoidal_base_displacing_response(
            Sine {
                amplitude: 0.03,
                frequency: 6.0,
            },
            10.0,
        )
        .unwrap();
    let periodic = sys
        .periodic_base_displacing_response(
            Fourier {
                a0: 0.0,
                a: vec![0.0],
                b: vec![0.03],
                frequency: 6.0,
            },
            10.0,
        )
        .unwrap();
    assert_eq!(sinusoidal, periodic);
    // The default base excitation system is undamped; the original refuses it.
    let mut undamped = base_excitation();
    assert!(undamped
        .sinusoidal_base_displacing_response(
            Sine {
                amplitude: 0.03,
                frequency: 6.0
            },
            10.0
        )
        .is_ok());
    assert!(undamped
        .sinusoidal_base_displacing_response(
            Sine {
                amplitude: 0.03,
                frequency: 10.0
            },
            10.0
        )
        .is_ok());
}

#[test]
fn tutorial_forced_response_and_result() {
    // The course tutorial (chapter 2.6): 10 N at 3 Hz on the default mass-spring-damper.
    let mut sys = mass_spring_damper();
    let t = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: 10.0,
                frequency: 2.0 * PI * 3.0,
            },
            5.0,
        )
        .unwrap();
    assert_eq!(t.len(), 501);
    assert!(std::sync::Arc::ptr_eq(&t, &sys.result().unwrap()));
    // A custom column name, as the original's col_name.
    let named = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: 10.0,
                frequency: 6.0,
            },
            ForcingOptions::new(5.0).forcing_column("F"),
        )
        .unwrap();
    assert_eq!(
        named.column_names(),
        ["position", "position_acc", "velocity", "F"]
    );
}
