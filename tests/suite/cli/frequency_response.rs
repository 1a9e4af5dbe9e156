//! `resonance frequency-response`: the default sweep, lists and ranges, the undamped
//! resonance row, many degrees of freedom through the receptance.

use std::f64::consts::FRAC_PI_2;

use resonance::prelude::*;
use resonance::systems;

use super::{column, parse_csv, png_size, run_ok, temp};

#[test]
fn the_default_sweep_is_200_points_to_5_wn_and_the_librarys() {
    let (out, _) = run_ok(&[
        "frequency-response",
        "mass-spring-damper",
        "--set",
        "damping=2",
        "--amplitude",
        "3",
    ]);
    let csv = parse_csv(&out);
    assert_eq!(csv.0, ["frequency", "amplitude", "phase"]);
    let w = column(&csv, "frequency");
    assert_eq!((w.len(), w[0], w[199]), (200, 0.0, 50.0));
    let mut sys = systems::mass_spring_damper();
    sys.set_constant("damping", 2.0).unwrap();
    let library = sys.frequency_response(&w, 3.0).unwrap();
    assert_eq!(out, library.to_csv_string().unwrap());
    // The closed form: X = F / sqrt((k - m w²)² + (c w)²), lag atan2(c w, k - m w²).
    for (i, &wi) in w.iter().enumerate() {
        let (re, im) = (100.0 - wi * wi, 2.0 * wi);
        let x = 3.0 / (re * re + im * im).sqrt();
        assert!((csv.1[i][1] - x).abs() <= 1e-14 * x, "{wi} rad/s");
        assert!((csv.1[i][2] - im.atan2(re)).abs() <= 1e-14, "{wi} rad/s");
    }
}

#[test]
fn an_undamped_resonance_is_a_row_of_inf_and_the_sweep_goes_on() {
    let (out, err) = run_ok(&[
        "frequency-response",
        "mass-spring-damper",
        "--frequencies",
        "5,10,15",
    ]);
    assert_eq!(
        out,
        "frequency,amplitude,phase\n5,0.013333333333333334,0\n10,inf,1.5707963267948966\n15,0.008,3.141592653589793\n"
    );
    let csv = parse_csv(&out);
    assert_eq!(csv.1[1][2], FRAC_PI_2);
    assert!(csv.1[1][1].is_infinite());
    assert_eq!(err.lines().count(), 1, "one line on stderr: {err}");
    assert!(
        err.contains("10 rad/s") && err.contains("undamped natural frequency"),
        "{err}"
    );
}

#[test]
fn ranges_give_n_points_with_both_ends() {
    let (out, _) = run_ok(&[
        "frequency-response",
        "base-excitation",
        "--set",
        "damping=4",
        "--frequencies",
        "1:21:5",
        "--input",
        "position",
        "--output",
        "position",
    ]);
    let w = column(&parse_csv(&out), "frequency");
    assert_eq!(w, [1.0, 6.0, 11.0, 16.0, 21.0]);
}

#[test]
fn many_dof_uses_the_receptance_between_input_and_output() {
    let (out, _) = run_ok(&[
        "frequency-response",
        "four-story-building",
        "--input",
        "x1",
        "--output",
        "x4",
        "--amplitude",
        "-200",
        "--frequencies",
        "0:2:41",
    ]);
    let csv = parse_csv(&out);
    let w = column(&csv, "frequency");
    let building = systems::four_story_building();
    let h = building.receptance(&w).unwrap();
    let (amplitude, lag) = (
        h.amplitude("x4", "x1").unwrap(),
        h.phase("x4", "x1").unwrap(),
    );
    for i in 0..w.len() {
        assert_eq!(csv.1[i][1], 200.0 * amplitude[i], "{} rad/s", w[i]);
        assert_eq!(csv.1[i][2], lag[i]);
    }
    // Static deflection of the top under a force on the first floor: F / k1.
    assert!((csv.1[0][1] - 200.0 / 5000.0).abs() < 1e-15);

    // The default sweep: 0 to 5 times the highest natural frequency.
    let (out, _) = run_ok(&[
        "frequency-response",
        "four-story-building",
        "--input",
        "x4",
        "--output",
        "x4",
    ]);
    let w = column(&parse_csv(&out), "frequency");
    let highest = building.undamped_modes().unwrap().frequencies()[3];
    assert_eq!(w.len(), 200);
    assert!((w[199] - 5.0 * highest).abs() < 1e-12);
}

#[test]
fn plots_leave_out_unbounded_points() {
    let path = temp("frf.png");
    let (out, err) = run_ok(&[
        "frequency-response",
        "mass-spring-damper",
        "--frequencies",
        "0:20:41",
        "--plot",
        path.to_str().unwrap(),
    ]);
    assert!(out.is_empty() && err.contains("10 rad/s"), "{err}");
    let (width, height) = png_size(&path);
    assert!(width >= 400 && height >= 300);
    let path = temp("frf.svg");
    run_ok(&[
        "frequency-response",
        "four-story-building",
        "--input",
        "x1",
        "--output",
        "x2",
        "--plot",
        path.to_str().unwrap(),
    ]);
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(
        svg.contains("x2 amplitude [m]"),
        "the amplitude axis names the output and unit"
    );
}
