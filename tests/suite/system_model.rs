//! The system model: names, measurements, printing, the tutorial numbers and every error.

use std::f64::consts::PI;

use resonance::prelude::*;
use resonance::systems::{four_story_building, mass_spring_damper};

fn tutorial() -> SingleDoFLinearSystem {
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("m", 1.0).unwrap();
    sys.add_constant("fn", 1.0).unwrap();
    sys.add_constant("zeta", 0.1).unwrap();
    sys.add_coordinate_with_speed("x", 1.0, "v", 0.0).unwrap();
    sys.set_canonical_coefficients(by_name(["m", "fn", "zeta"], |[m, fn_, zeta]| {
        let wn = 2.0 * PI * fn_;
        (m, zeta * 2.0 * wn * m, m * wn * wn)
    }))
    .unwrap();
    sys
}

fn err<T: std::fmt::Debug>(r: Result<T, Error>) -> String {
    r.unwrap_err().to_string()
}

#[test]
fn tutorial_numbers() {
    let mut sys = tutorial();
    assert_eq!(
        sys.canonical_coefficients().unwrap().as_tuple(),
        (1.0, 1.2566370614359172, 39.47841760435743)
    );
    assert_eq!(sys.period().unwrap(), 1.005037815259212);
    assert_eq!(*sys.states(), [("x", 1.0), ("v", 0.0)]);
    assert_eq!(sys.damping_regime().unwrap(), DampingRegime::Underdamped);
    assert!((sys.natural_frequency().unwrap() - 2.0 * PI).abs() < 1e-15);
    assert!((sys.damping_ratio().unwrap() - 0.1).abs() < 1e-15);
    let t = sys.free_response(5.0).unwrap();
    assert_eq!(t.len(), 501);
    assert_eq!(t.column_names(), ["x", "x_acc", "v"]);
    // The system keeps the result it returned, without a copy.
    assert!(std::sync::Arc::ptr_eq(&t, &sys.result().unwrap()));
    for (zeta, regime) in [
        (0.0, DampingRegime::Undamped),
        (0.5, DampingRegime::Underdamped),
        (1.0, DampingRegime::CriticallyDamped),
        (2.0, DampingRegime::Overdamped),
    ] {
        sys.set_constant("zeta", zeta).unwrap();
        assert_eq!(sys.damping_regime().unwrap(), regime);
    }
}

#[test]
fn original_periods() {
    let mut msd = mass_spring_damper();
    assert_eq!(msd.period().unwrap(), 0.6283185307179586);
    msd.set_constant("damping", 0.2).unwrap();
    assert!((msd.period().unwrap() - 0.6283499490008854).abs() < 1e-16);
    // Negative damping still oscillates, so it has a period.
    msd.set_constant("damping", -0.2).unwrap();
    assert!((msd.period().unwrap() - 0.6283499490008854).abs() < 1e-16);
    assert_eq!(msd.damping_regime().unwrap(), DampingRegime::Unstable);
}

#[test]
fn display_matches_the_original_layout() {
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("m", 1.0).unwrap();
    sys.add_constant("c", 2.0).unwrap();
    sys.add_constant("k", 3.0).unwrap();
    sys.add_coordinate_with_speed("x", 1.0, "v", 1.0).unwrap();
    let before = sys.to_string();
    assert!(before.contains("Canonical coefficients function defined: False\n"));
    sys.set_canonical_coefficients(by_name(["m", "c", "k"], |[m, c, k]| (m, c, k)))
        .unwrap();
    assert_eq!(
        sys.to_string(),
        "System name: SingleDoFLinearSystem\n\
         \n\
         Canonical coefficients function defined: True\n\
         Configuration plot function defined: False\n\
         Configuration update function defined: False\n\
         \n\
         Constants\n\
         =========\n\
         m = 1.00000\n\
         c = 2.00000\n\
         k = 3.00000\n\
         \n\
         Coordinates\n\
         ===========\n\
         x = 1.00000\n\
         \n\
         Speeds\n\
         ======\n\
         v = d(x)/dt = 1.00000\n\
         \n\
         Measurements\n\
         ============\n"
    );
    sys.set_unit("m", "kg").unwrap();
    sys.set_unit("x", "m").unwrap();
    sys.add_measurement("KE", by_name(["m", "v"], |[m, v]| m * v * v / 2.0))
        .unwrap();
    sys.set_unit("KE", "J").unwrap();
    let text = sys.to_string();
    assert!(text.contains("\nm = 1.00000 [kg]\n"), "{text}");
    assert!(text.contains("\nv = d(x)/dt = 1.00000 [m/s]\n"), "{text}");
    assert!(
        text.ends_with("Measurements\n============\nKE = 0.50000 [J]\n"),
        "{text}"
    );
}

#[test]
fn multi_dof_display_pairs_speeds_by_position() {
    let building = four_story_building();
    let text = building.to_string();
    assert!(text.starts_with(
        "System name: FourStoryBuildingSystem\n\nCanonical coefficients function defined: True\n"
    ));
    assert!(text.contains("\nm1 = 4000.00000 [kg]\n"));
    assert!(text.contains("\nx4 = 0.02500 [m]\n"));
    assert!(text.contains("\nv3 = d(x3)/dt = 0.00000 [m/s]\n"));
}

#[test]
fn measurements_on_trajectories() {
    let mut sys = tutorial();
    sys.set_speed("v", 2.0).unwrap();
    sys.add_measurement("KE", by_name(["m", "v"], |[m, v]| m * v * v / 2.0))
        .unwrap();
    sys.add_measurement(
        "PE",
        by_name(["m", "fn", "x"], |[m, f, x]| {
            m * (2.0 * PI * f).powi(2) * x * x / 2.0
        }),
    )
    .unwrap();
    sys.add_measurement("E", by_name(["KE", "PE"], |[a, b]| a + b))
        .unwrap();
    sys.add_measurement("t2", by_name(["time"], |[t]| t * t))
        .unwrap();
    sys.add_measurement("wn", by_name(["fn"], |[f]| 2.0 * PI * f))
        .unwrap();
    assert_eq!(sys.measurement("KE").unwrap(), 2.0);
    let t = sys
        .free_response(Sampling::until(3.0).starting_at(1.0))
        .unwrap();
    assert_eq!(
        t.column_names(),
        ["x", "x_acc", "v", "KE", "PE", "E", "t2", "wn"]
    );
    let (x, v, e) = (
        t.column("x").unwrap(),
        t.column("v").unwrap(),
        t.column("E").unwrap(),
    );
    let k = (2.0 * PI).powi(2);
    for i in 0..t.len() {
        assert!((e[i] - (v[i] * v[i] / 2.0 + k * x[i] * x[i] / 2.0)).abs() < 1e-12);
    }
    assert_eq!(t.column("t2").unwrap()[200], 9.0);
    // A coefficient function may read a measurement of constants only.
    sys.set_canonical_coefficients(by_name(["m", "wn", "zeta"], |[m, wn, zeta]| {
        (m, 2.0 * zeta * wn * m, m * wn * wn)
    }))
    .unwrap();
    assert_eq!(sys.period().unwrap(), 1.005037815259212);
}

#[test]
fn removal() {
    let mut sys = tutorial();
    sys.add_constant("unused", 1.0).unwrap();
    sys.add_measurement("KE", by_name(["m", "v"], |[m, v]| m * v * v / 2.0))
        .unwrap();
    // A speed goes with its coordinate: it cannot be removed alone, and removing the
    // coordinate (which removes both) is refused while a measurement reads the speed.
    assert_eq!(
        err(sys.remove("v")),
        "the speed 'v' belongs to the coordinate 'x' and cannot be removed alone; remove 'x', which removes both"
    );
    assert_eq!(
        err(sys.remove("x")),
        "'v' cannot be removed: the measurement 'KE' reads it; remove or replace that first"
    );
    assert_eq!(
        err(sys.remove("zeta")),
        "'zeta' cannot be removed: the canonical coefficients function reads it; remove or replace that first"
    );
    // Removing an earlier name keeps later bindings pointing at the right values.
    sys.remove("unused").unwrap();
    sys.remove("KE").unwrap();
    let mut again = tutorial();
    sys.set_constant("zeta", 0.3).unwrap();
    again.set_constant("zeta", 0.3).unwrap();
    assert_eq!(sys.period().unwrap(), again.period().unwrap());
    // Removing the coordinate removes its speed too; a speed cannot be added alone
    // (set_speed only changes an existing speed), so the pair comes back together.
    sys.remove("x").unwrap();
    assert_eq!(
        err(sys.set_speed("u", 0.0)),
        "there is no speed 'u' to set; the speeds are: none; to add a new one, use add_coordinate_with_speed"
    );
    sys.add_coordinate_with_speed("x", 1.0, "u", 0.0).unwrap();
    assert!(sys.free_response(1.0).is_ok());
}

#[test]
fn naming_errors() {
    let mut sys = tutorial();
    // A system with room for a coordinate (a full single-DoF system refuses any new
    // coordinate before looking at its name).
    let mut fresh = SingleDoFLinearSystem::new();
    fresh.add_constant("m", 1.0).unwrap();
    assert_eq!(
        err(sys.add_constant("ben stiller", 1.0)),
        "'ben stiller' is not a valid constant name: use ASCII letters, digits and '_', starting with a letter or '_' (for example 'ben_stiller')"
    );
    assert_eq!(
        err(fresh.add_coordinate_with_speed("Time", 1.0, "w", 0.0)),
        "'Time' cannot be a coordinate name: 'time' (in any case) is reserved for the simulation time; choose another name such as 't0' or 'duration'"
    );
    assert_eq!(
        err(sys.add_constant("eeeeeee__futr", 1.0)),
        "'eeeeeee__futr' cannot be a constant name: the suffix '__futr' is reserved (the library adds _acc, __hist and __futr to names itself); choose another name"
    );
    assert_eq!(
        err(sys.add_measurement("forcing_function", by_name(["m"], |[m]| m))),
        "'forcing_function' cannot be a measurement name: it is the name of a response column; choose another name"
    );
    // Names are unique across the groups: a speed may not take a constant's name.
    assert_eq!(
        err(fresh.add_coordinate_with_speed("x", 0.0, "m", 1.0)),
        "'m' is already a constant: names must be unique across constants, coordinates, speeds and measurements; choose another name, or remove the constant first"
    );
    assert_eq!(
        err(sys.add_constant("m", 2.0)),
        "'m' is already a constant: names must be unique across constants, coordinates, speeds and measurements; choose another name, or remove the constant first"
    );
    // set_speed changes an existing speed; it does not add one.
    assert_eq!(
        err(sys.set_speed("m", 1.0)),
        "'m' is a constant, not a speed; change it with set_constant"
    );
    assert_eq!(
        err(sys.add_measurement("x", by_name(["m"], |[m]| m))),
        "'x' is already a coordinate: names must be unique across constants, coordinates, speeds and measurements; choose another name, or remove the coordinate first"
    );
    assert_eq!(
        err(sys.add_coordinate_with_speed("y", 0.0, "w", 0.0)),
        "this single degree of freedom system already has the coordinate 'x'; it can have only one, so remove 'x' before adding 'y', or use a multi-DoF system (MultiDoFLinearSystem or MultiDoFNonLinearSystem)"
    );
    // set_coordinate and set_speed change existing names only.
    assert_eq!(
        err(sys.set_coordinate("y", 0.0)),
        "there is no coordinate 'y' to set; the coordinates are: x; to add a new one, use add_coordinate_with_speed"
    );
    assert_eq!(
        err(sys.set_speed("w", 0.0)),
        "there is no speed 'w' to set; the speeds are: v; to add a new one, use add_coordinate_with_speed"
    );
    assert_eq!(
        err(sys.set_constant("m", f64::NAN)),
        "constant 'm' is NaN, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert_eq!(
        err(sys.set_coordinate("x", f64::INFINITY)),
        "coordinate 'x' is inf, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert_eq!(
        err(sys.constant("zeat")),
        "unknown name 'zeat' in the constants (did you mean 'zeta'?); the system has: m, fn, zeta"
    );
    assert_eq!(
        err(sys.set_unit("X", "m")),
        "unknown name 'X' in set_unit (did you mean 'x'?); the system has: m, fn, zeta, x, v"
    );
    assert_eq!(
        err(sys.add_measurement("loop", by_name(["loop"], |[l]| l))),
        "the measurement 'loop' reads itself; a measurement may read only constants, coordinates, speeds, time and measurements added before it"
    );
}

#[test]
fn a_measurement_reads_only_names_added_before_it() {
    let mut sys = tutorial();
    // "PE" comes later: names resolve when a measurement is added, so it is unknown now.
    assert_eq!(
        err(sys.add_measurement("E", by_name(["KE", "PE"], |[a, b]| a + b))),
        "unknown name 'KE' in the measurement 'E'; the system has: m, fn, zeta, x, v, time; a measurement may read only constants, coordinates, speeds, time and measurements added before it"
    );
    sys.add_measurement("KE", by_name(["m", "v"], |[m, v]| m * v * v / 2.0))
        .unwrap();
    assert_eq!(
        err(sys.add_measurement("E", by_name(["KE", "PE"], |[a, b]| a + b))),
        "unknown name 'PE' in the measurement 'E' (did you mean 'KE'?); the system has: m, fn, zeta, x, v, KE, time; a measurement may read only constants, coordinates, speeds, time and measurements added before it"
    );
    // Elsewhere an unknown name has no such note.
    assert_eq!(
        err(sys.measurement("PE")),
        "unknown name 'PE' in the measurements (did you mean 'KE'?); the system has: KE"
    );
}

#[test]
fn counts_and_articles_agree_with_their_numbers() {
    let one = |mass: DMatrix<f64>| {
        let mut sys = MultiDoFLinearSystem::new();
        sys.add_coordinate_with_speed("x", 0.1, "v", 0.0).unwrap();
        sys.set_canonical_matrices(by_name([], move |[]| {
            (mass.clone(), DMatrix::zeros(1, 1), DMatrix::identity(1, 1))
        }))
        .unwrap();
        sys
    };
    assert_eq!(
        err(one(DMatrix::identity(2, 2)).free_response(1.0)),
        "the mass matrix is 2x2, but it must be 1x1 (a row and a column for the 1 coordinate)"
    );
    let ground = GroundMotion::new(Forcing::from(Sine {
        amplitude: 1.0,
        frequency: 1.0,
    }))
    .with_influence(vec![1.0, 1.0]);
    assert_eq!(
        err(one(DMatrix::identity(1, 1)).ground_excitation_response(ground, 1.0)),
        "the ground influence vector has 2 entries, but the system has 1 coordinate; give one entry per coordinate (1 for a coordinate that moves with the ground, 0 for one that does not)"
    );
}

#[test]
fn coefficient_function_errors() {
    let mut sys = tutorial();
    assert_eq!(
        err(sys.set_canonical_coefficients(by_name(["m", "booger"], |[m, _]| (m, 0.0, 1.0)))),
        "unknown name 'booger' in the canonical coefficients function; the system has: m, fn, zeta, x, v, time"
    );
    assert_eq!(
        err(sys.set_canonical_coefficients(by_name(["m", "zeat"], |[m, _]| (m, 0.0, 1.0)))),
        "unknown name 'zeat' in the canonical coefficients function (did you mean 'zeta'?); the system has: m, fn, zeta, x, v, time"
    );
    assert_eq!(
        err(sys.set_canonical_coefficients(by_name(["m", "x"], |[m, _]| (m, 0.0, 1.0)))),
        "the canonical coefficients function reads the coordinate 'x', but coefficients may depend only on constants and on measurements of constants; the state and time enter through the equation itself, so use a nonlinear system if a coefficient must vary"
    );
    assert!(
        err(sys.set_canonical_coefficients(by_name(["v"], |[v]| (1.0, v, 1.0))))
            .contains("reads the speed 'v'")
    );
    assert!(
        err(sys.set_canonical_coefficients(by_name(["time"], |[t]| (1.0, t, 1.0))))
            .contains("reads the time 'time'")
    );
    sys.add_measurement("KE", by_name(["m", "v"], |[m, v]| m * v * v / 2.0))
        .unwrap();
    assert!(
        err(sys.set_canonical_coefficients(by_name(["KE"], |[e]| (1.0, e, 1.0))))
            .contains("reads the measurement of the state 'KE'")
    );
    // A failed attachment leaves the previous function in place.
    assert_eq!(sys.period().unwrap(), 1.005037815259212);

    let mut empty = SingleDoFLinearSystem::new();
    empty.add_coordinate_with_speed("x", 0.0, "v", 0.0).unwrap();
    assert_eq!(
        err(empty.free_response(1.0)),
        "no canonical coefficients function is set; attach one with set_canonical_coefficients (for example `sys.set_canonical_coefficients(by_name([\"m\", \"c\", \"k\"], |[m, c, k]| (m, c, k)))`)"
    );
    let mut none = SingleDoFLinearSystem::new();
    assert_eq!(
        err(none.free_response(1.0)),
        "the system has no coordinates; add one, with its speed, using add_coordinate_with_speed"
    );
}

#[test]
fn analysis_errors() {
    let mut sys = tutorial();
    sys.set_constant("m", 0.0).unwrap();
    assert_eq!(
        err(sys.period()),
        "the mass is 0, but it must be positive; check the mass constant and the canonical coefficients function"
    );
    assert!(err(sys.free_response(1.0)).starts_with("the mass is 0,"));
    sys.set_constant("m", 1.0).unwrap();
    sys.set_constant("zeta", 1.0).unwrap();
    assert_eq!(
        err(sys.period()),
        "the free response does not oscillate (critically damped), so it has no period; it returns to rest without oscillating (lower the damping below critical to see oscillation)"
    );
    sys.set_constant("zeta", 3.0).unwrap();
    assert!(err(sys.period()).starts_with("the free response does not oscillate (overdamped)"));
    sys.set_constant("fn", 0.0).unwrap();
    assert_eq!(
        err(sys.period()),
        "the free response does not oscillate (no stiffness), so it has no period; without stiffness there is no restoring force"
    );
    assert_eq!(
        err(sys.damping_ratio()),
        "the damping ratio is undefined: zeta = c / (2 sqrt(k m)) needs a positive stiffness, and k = 0"
    );

    let mut unstable = SingleDoFLinearSystem::new();
    unstable.add_constant("k", -100.0).unwrap();
    unstable
        .add_coordinate_with_speed("x", 1.0, "v", 0.0)
        .unwrap();
    unstable
        .set_canonical_coefficients(by_name(["k"], |[k]| (1.0, 0.0, k)))
        .unwrap();
    assert_eq!(
        err(unstable.period()),
        "the free response does not oscillate (unstable), so it has no period; it diverges without oscillating"
    );
    assert_eq!(
        err(unstable.natural_frequency()),
        "the natural frequency is undefined: the stiffness k = -100 is negative, so the system diverges instead of oscillating"
    );
    assert_eq!(
        err(unstable.free_response(100.0)),
        "the column 'x' became NaN at t = 71.04 s; the response grows without bound (an unstable system) or a function divides by zero there, so check the equations or simulate a shorter time span"
    );
    assert!(unstable.free_response(10.0).is_ok());
    unstable
        .set_canonical_coefficients(by_name(["k"], |[_]| (1.0, f64::NAN, 1.0)))
        .unwrap();
    assert_eq!(
        err(unstable.free_response(1.0)),
        "the damping computed by the canonical coefficients function is NaN, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert_eq!(
        err(tutorial().free_response(Sampling::until(1e6).at_rate(100.0))),
        "this trajectory would have 100000001 samples of 3 columns (3.00000003e8 values), more than the limit of 2e8; lower the sample rate or shorten the time span"
    );
    let mut nan_measure = tutorial();
    nan_measure
        .add_measurement("ratio", by_name(["x"], |[x]| 1.0 / (x - 1.0) * 0.0))
        .unwrap();
    assert_eq!(
        err(nan_measure.free_response(1.0)),
        "the measurement 'ratio' became NaN at t = 0 s; the response grows without bound (an unstable system) or a function divides by zero there, so check the equations or simulate a shorter time span"
    );
}

#[test]
fn matrix_errors() {
    let build = |mass: DMatrix<f64>, stiffness: DMatrix<f64>| {
        let mut sys = MultiDoFLinearSystem::new();
        for (x, v) in [("x1", "v1"), ("x2", "v2")] {
            sys.add_coordinate_with_speed(x, 0.1, v, 0.0).unwrap();
        }
        sys.set_canonical_matrices(by_name([], move |[]| {
            (mass.clone(), DMatrix::zeros(2, 2), stiffness.clone())
        }))
        .unwrap();
        sys
    };
    let k = dmatrix![2.0, -1.0; -1.0, 1.0];
    assert_eq!(
        err(build(DMatrix::identity(3, 3), k.clone()).free_response(1.0)),
        "the mass matrix is 3x3, but it must be 2x2 (a row and a column for each of the 2 coordinates)"
    );
    assert_eq!(
        err(build(DMatrix::identity(2, 2), DMatrix::identity(2, 1)).free_response(1.0)),
        "the stiffness matrix is 2x1, but it must be 2x2 (a row and a column for each of the 2 coordinates)"
    );
    assert_eq!(
        err(build(dmatrix![1.0, 0.0; 0.0, -2.0], k.clone()).free_response(1.0)),
        "the mass in row 1 of the mass matrix is -2, but it must be positive; check the mass constant and the canonical coefficients function"
    );
    assert_eq!(
        err(build(dmatrix![1.0, 1.0; 1.0, 1.0], k.clone()).free_response(1.0)),
        "the mass matrix is singular or ill-conditioned (reciprocal condition number 0e0, below 1e-12): every coordinate needs inertia; check for a zero row, a missing mass or two coordinates that describe the same motion"
    );
    assert!(
        err(build(dmatrix![1.0, 0.0; 0.0, 1e-14], k.clone()).free_response(1.0)).starts_with(
            "the mass matrix is singular or ill-conditioned (reciprocal condition number 1e-14"
        )
    );
    assert_eq!(
        err(build(DMatrix::identity(2, 2), dmatrix![1.0, f64::INFINITY; 0.0, 1.0]).free_response(1.0)),
        "entry (0, 1) of the stiffness matrix is inf, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert!(build(DMatrix::identity(2, 2), k).free_response(1.0).is_ok());
}

#[test]
fn csv_file_errors_name_the_path() {
    let mut sys = tutorial();
    let t = sys.free_response(0.02).unwrap();
    let missing = std::env::temp_dir()
        .join("resonance-no-such-dir")
        .join("x.csv");
    let message = err(t.write_csv(&missing));
    assert!(
        message.starts_with(&format!("could not write {}: ", missing.display())),
        "{message}"
    );
    let ok = std::env::temp_dir().join(format!("resonance-free-{}.csv", std::process::id()));
    t.write_csv(&ok).unwrap();
    let text = std::fs::read_to_string(&ok).unwrap();
    std::fs::remove_file(&ok).unwrap();
    assert_eq!(text.lines().next(), Some("time,x,x_acc,v"));
    assert_eq!(text.lines().count(), 4);
    assert!(text.lines().nth(1).unwrap().starts_with("0,1,"));
}

/// Traps that used to give an answer without a word: a negative receptance frequency, a
/// measurement that is NaN, a many-DoF system without matrices (told to use the
/// single-DoF method), a time column, swapped slice bounds.
#[test]
fn numeric_traps_are_refused_with_what_to_do() {
    let building = four_story_building();
    assert_eq!(
        building.receptance(&[1.0, -2.0]).unwrap_err().to_string(),
        "the argument `frequencies[1]` is -2 rad/s, but it must be zero or positive (an angular frequency; cos(-w t) = cos(w t), so drop the sign)"
    );
    let mut msd = mass_spring_damper();
    msd.add_measurement("ratio", by_name(["position"], |[x]| x / x))
        .unwrap();
    assert_eq!(
        msd.measurement("ratio").unwrap_err().to_string(),
        "the measurement 'ratio' is NaN at the current state and time 0; check its function and the values it reads (a division by zero, or the square root or logarithm of a negative number)"
    );
    let mut sys = MultiDoFLinearSystem::new();
    sys.add_coordinate_with_speed("x1", 0.0, "v1", 0.0).unwrap();
    assert_eq!(
        err(sys.free_response(1.0)),
        "no canonical matrices function is set; attach one with set_canonical_matrices (for example `sys.set_canonical_matrices(by_name([\"m\", \"k\"], |[m, k]| (mass, damping, stiffness)))` with the three n x n matrices built from the constants)"
    );
    let t = mass_spring_damper().free_response(1.0).unwrap();
    assert_eq!(
        err(t.between(0.5, 0.2)),
        "the time span from 0.5 s to 0.2 s ends before it starts; give the earlier time first"
    );
}
