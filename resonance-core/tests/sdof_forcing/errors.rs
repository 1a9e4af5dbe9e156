//! Bad input gives typed errors that name the argument; no NaN trajectory, ever.

use resonance_core::prelude::*;
use resonance_core::systems::mass_spring_damper;
use resonance_testing::msd;

fn message<T: std::fmt::Debug>(r: Result<T, Error>) -> String {
    r.unwrap_err().to_string()
}

#[test]
fn mismatched_fourier_coefficients() {
    let mut sys = mass_spring_damper();
    assert_eq!(
        message(sys.periodic_forcing_response(
            Fourier {
                a0: 0.0,
                a: vec![1.0, 2.0],
                b: vec![1.0],
                frequency: 3.0
            },
            1.0
        )),
        "the Fourier series has 2 cosine coefficients (`a`) but 1 sine coefficient (`b`); give one of each per harmonic, padding the shorter list with zeros"
    );
    assert!(matches!(
        sys.periodic_base_displacing_response(
            Fourier {
                a0: 0.0,
                a: Vec::new(),
                b: vec![1.0],
                frequency: 3.0
            },
            1.0
        ),
        Err(Error::FourierLengths {
            on: None,
            cosine: 0,
            sine: 1
        })
    ));
    // No harmonics at all is a constant (or zero) force.
    assert!(sys
        .periodic_forcing_response(
            Fourier {
                a0: 1.0,
                a: Vec::new(),
                b: Vec::new(),
                frequency: 3.0
            },
            1.0
        )
        .is_ok());
}

#[test]
fn non_finite_values_are_named() {
    let mut sys = mass_spring_damper();
    assert_eq!(
        message(sys.sinusoidal_forcing_response(
            Cosine {
                amplitude: f64::NAN,
                frequency: 3.0
            },
            1.0
        )),
        "the argument `amplitude` is NaN, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert_eq!(
        message(sys.sinusoidal_forcing_response(
            Cosine {
                amplitude: 1.0,
                frequency: f64::INFINITY
            },
            1.0
        )),
        "the argument `frequency` is inf, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert_eq!(
        message(sys.periodic_forcing_response(
            Fourier {
                a0: f64::NEG_INFINITY,
                a: vec![1.0],
                b: vec![1.0],
                frequency: 3.0
            },
            1.0
        )),
        "the argument `a0` is -inf, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert_eq!(
        message(sys.periodic_base_displacing_response(
            Fourier {
                a0: 0.0,
                a: vec![0.0, 1.0],
                b: vec![0.0, f64::NAN],
                frequency: 3.0
            },
            1.0
        )),
        "the argument `b` (element 1) is NaN, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert_eq!(
        message(sys.frequency_response(&[1.0], f64::NAN)),
        "the argument `amplitude` is NaN, but it must be a finite number; check for a division by zero or an overflow"
    );
    // A coefficient function that divides by a zero damping.
    let mut sys = msd(1.0, 0.0, 100.0, 0.0, 0.0);
    sys.set_canonical_coefficients(by_name(["m", "c", "k"], |[m, c, k]| (m, c, k / c)))
        .unwrap();
    assert_eq!(
        message(sys.sinusoidal_forcing_response(
            Cosine {
                amplitude: 1.0,
                frequency: 3.0
            },
            1.0
        )),
        "the stiffness computed by the canonical coefficients function is inf, but it must be a finite number; check for a division by zero or an overflow"
    );
}

#[test]
fn frequencies_must_be_positive_where_a_period_is_needed() {
    let mut sys = mass_spring_damper();
    assert_eq!(
        message(sys.periodic_forcing_response(
            Fourier {
                a0: 0.0,
                a: vec![1.0],
                b: vec![0.0],
                frequency: 0.0
            },
            1.0
        )),
        "the argument `frequency` is 0 rad/s, but it must be positive: it is the fundamental angular frequency, whose period 2 pi / w the series repeats with"
    );
    assert_eq!(
        message(sys.sinusoidal_base_displacing_response(
            Sine {
                amplitude: 0.1,
                frequency: -2.0
            },
            1.0
        )),
        "the argument `frequency` is -2 rad/s, but it must be positive: it is the fundamental angular frequency, whose period 2 pi / w the series repeats with"
    );
    assert_eq!(
        message(sys.sinusoidal_forcing_response(
            Cosine {
                amplitude: 1.0,
                frequency: -3.0
            },
            1.0
        )),
        "the argument `frequency` is -3 rad/s, but it must be zero or positive (an angular frequency; cos(-w t) = cos(w t), so drop the sign)"
    );
    // 0 rad/s is a constant force switched on at t = 0: the step response.
    let t = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: 1.0,
                frequency: 0.0,
            },
            1.0,
        )
        .unwrap();
    assert_eq!(t.column("forcing_function").unwrap()[50], 1.0);
    assert_eq!(
        message(sys.frequency_response(&[1.0, -1.0], 1.0)),
        "the argument `frequencies[1]` is -1 rad/s, but it must be zero or positive (an angular frequency; cos(-w t) = cos(w t), so drop the sign)"
    );
    assert_eq!(
        message(sys.rotating_unbalance_response(-0.1, 0.01, 3.0, 1.0)),
        "the argument `unbalance_mass` is -0.1, but it must be zero or positive (a mass in kg)"
    );
    assert_eq!(
        message(sys.rotating_unbalance_response(0.1, -0.01, 3.0, 1.0)),
        "the argument `eccentricity` is -0.01, but it must be zero or positive (a distance in m)"
    );
}

#[test]
fn custom_column_names_are_checked_before_anything_runs() {
    let mut sys = msd(1.0, 0.5, 100.0, 0.0, 0.0);
    sys.add_measurement("KE", by_name(["m", "v"], |[m, v]| m * v * v / 2.0))
        .unwrap();
    let tone = || Cosine {
        amplitude: 1.0,
        frequency: 3.0,
    };
    let before = sys.sinusoidal_forcing_response(tone(), 1.0).unwrap();
    let named = |f: &str| ForcingOptions::new(1.0).forcing_column(f);
    assert_eq!(
        message(sys.sinusoidal_forcing_response(tone(), named("2F"))),
        "'2F' is not a valid forcing column name: use ASCII letters, digits and '_', starting with a letter or '_' (for example '_2F')"
    );
    assert_eq!(
        message(sys.sinusoidal_forcing_response(tone(), named("force applied"))),
        "'force applied' is not a valid forcing column name: use ASCII letters, digits and '_', starting with a letter or '_' (for example 'force_applied')"
    );
    assert!(
        message(sys.sinusoidal_forcing_response(tone(), named("Time"))).starts_with(
            "'Time' cannot be a forcing column name: 'time' (in any case) is reserved"
        )
    );
    assert!(
        message(sys.sinusoidal_forcing_response(tone(), named("F_acc")))
            .starts_with("'F_acc' cannot be a forcing column name: the suffix '_acc' is reserved")
    );
    assert!(
        message(sys.sinusoidal_forcing_response(tone(), named("x_acc")))
            .starts_with("'x_acc' cannot be a forcing column name: the suffix '_acc' is reserved")
    );
    for taken in ["x", "v", "KE"] {
        assert_eq!(
            message(sys.sinusoidal_forcing_response(tone(), named(taken))),
            format!(
                "the trajectory already has a column '{taken}'; give the new column another name"
            )
        );
    }
    let both = ForcingOptions::new(1.0)
        .forcing_column("F")
        .displacing_column("F");
    assert_eq!(
        message(sys.sinusoidal_base_displacing_response(
            Sine {
                amplitude: 0.1,
                frequency: 3.0
            },
            both
        )),
        "the trajectory already has a column 'F'; give the new column another name"
    );
    assert_eq!(
        message(sys.sinusoidal_base_displacing_response(
            Sine {
                amplitude: 0.1,
                frequency: 3.0
            },
            ForcingOptions::new(1.0).displacing_column("road height")
        )),
        "'road height' is not a valid displacing column name: use ASCII letters, digits and '_', starting with a letter or '_' (for example 'road_height')"
    );
    // A refused call leaves the previous result in place (the original overwrote it).
    assert!(std::sync::Arc::ptr_eq(&before, &sys.result().unwrap()));
    let road = ForcingOptions::new(1.0).displacing_column("road_height");
    let t = sys
        .sinusoidal_base_displacing_response(
            Sine {
                amplitude: 0.1,
                frequency: 3.0,
            },
            road,
        )
        .unwrap();
    assert_eq!(
        t.column_names(),
        ["x", "x_acc", "v", "KE", "forcing_function", "road_height"]
    );
}

#[test]
fn the_originals_nan_case_is_the_free_response() {
    // Spec 2.7: F0 = 0 with x0 = 0 and damping gave NaN everywhere.
    let mut sys = mass_spring_damper();
    sys.set_constant("damping", 1.0).unwrap();
    let silent = || Cosine {
        amplitude: 0.0,
        frequency: 5.0,
    };
    let t = sys.sinusoidal_forcing_response(silent(), 5.0).unwrap();
    assert!(t.column("position").unwrap().iter().all(|&x| x == 0.0));
    sys.set_coordinate("position", 0.1).unwrap();
    let forced = sys.sinusoidal_forcing_response(silent(), 5.0).unwrap();
    let free = sys.free_response(5.0).unwrap();
    for name in ["position", "velocity", "position_acc"] {
        let (a, b) = (forced.column(name).unwrap(), free.column(name).unwrap());
        let scale = b.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        // The free response steps blocks of closed-form transitions; rounding only.
        assert!(
            a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-14 * scale),
            "{name}"
        );
    }
}

#[test]
fn unstable_growth_is_an_error_not_nan() {
    let mut sys = msd(1.0, 0.0, -1e4, 0.01, 0.0); // grows as e^(100 t)
    let tone = || Cosine {
        amplitude: 1.0,
        frequency: 3.0,
    };
    let error = sys.sinusoidal_forcing_response(tone(), 10.0).unwrap_err();
    assert!(matches!(error, Error::Overflow { .. }), "{error}");
    assert!(error.to_string().contains("grows without bound"), "{error}");
    // A shorter span is fine.
    assert!(sys.sinusoidal_forcing_response(tone(), 1.0).is_ok());
}

#[test]
fn missing_pieces() {
    let mut sys = SingleDoFLinearSystem::new();
    let unit = || Cosine {
        amplitude: 1.0,
        frequency: 1.0,
    };
    assert!(matches!(
        sys.sinusoidal_forcing_response(unit(), 1.0),
        Err(Error::MissingCoefficients)
    ));
    sys.add_constant("m", 1.0).unwrap();
    sys.set_canonical_coefficients(by_name(["m"], |[m]| (m, 0.0, 1.0)))
        .unwrap();
    assert!(matches!(
        sys.sinusoidal_forcing_response(unit(), 1.0),
        Err(Error::NoCoordinates)
    ));
    // A coordinate comes with its speed, and the speed cannot be removed alone: a
    // coordinate without a speed (the original's SpeedCountMismatch) cannot be built.
    sys.add_coordinate_with_speed("x", 0.0, "v", 0.0).unwrap();
    assert!(matches!(
        sys.remove("v"),
        Err(Error::SpeedRemovedAlone { .. })
    ));
    assert_eq!(
        message(sys.sinusoidal_forcing_response(unit(), Sampling::until(1.0).starting_at(2.0))),
        "the final time 1 s is before the initial time 2 s; give a final time at or after the initial time"
    );
    let one = sys
        .sinusoidal_forcing_response(unit(), Sampling::until(2.0).starting_at(2.0))
        .unwrap();
    assert_eq!((one.len(), one.column("x").unwrap()[0]), (1, 0.0));
}

#[test]
fn frequency_response_refusals_name_the_frequency() {
    let mut sys = mass_spring_damper();
    assert_eq!(
        message(sys.frequency_response(&[2.0, 10.0, 12.0], 1.0)),
        "the steady-state amplitude at 10 rad/s is unbounded: the system is undamped and this is its natural frequency, where the response grows as t sin(w t) without limit; add damping, or leave this frequency out (sinusoidal_forcing_response shows the growth)"
    );
    assert!(message(sys.displacement_transmissibility(&[10.0]))
        .starts_with("the steady-state displacement transmissibility at 10 rad/s is unbounded"));
    sys.set_constant("stiffness", -1.0).unwrap();
    assert!(matches!(
        sys.frequency_response(&[1.0], 1.0),
        Err(Error::NoSteadyState { .. })
    ));
    sys.set_constant("stiffness", 0.0).unwrap();
    sys.set_constant("damping", 1.0).unwrap();
    assert!(matches!(
        sys.frequency_response(&[0.0], 1.0),
        Err(Error::UnboundedStatic {
            quantity: "amplitude"
        })
    ));
    assert!(sys.frequency_response(&[0.5], 1.0).is_ok());
    assert!(matches!(
        sys.resonant_frequency(),
        Err(Error::Undefined { .. })
    ));
}
