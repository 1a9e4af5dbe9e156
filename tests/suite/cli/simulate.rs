//! `resonance simulate`: the CSV is the library's trajectory to the byte, the time grid
//! follows --initial-time, --duration and --sample-rate, and every SPEC kind, as a force
//! and as a base motion, matches its closed form.

use resonance::linear::{GroundMotion, Harmonic};
use resonance::prelude::*;
use resonance::systems::{self, BuiltIn};

use super::{column, parse_csv, png_size, run_ok, temp};

/// The largest difference between `values` and `f(time)`, relative to `scale`.
fn worst(times: &[f64], values: &[f64], scale: f64, f: impl Fn(f64) -> f64) -> f64 {
    times
        .iter()
        .zip(values)
        .map(|(&t, &x)| (x - f(t)).abs() / scale)
        .fold(0.0, f64::max)
}

#[test]
fn the_free_response_is_the_librarys_csv_with_its_grid() {
    let (out, _) = run_ok(&[
        "simulate",
        "mass-spring-damper",
        "--set",
        "damping=2",
        "--set",
        "position=0.1",
        "--set",
        "velocity=-0.5",
        "--duration",
        "1.5",
        "--initial-time",
        "0.5",
        "--sample-rate",
        "40",
    ]);
    let mut sys = systems::mass_spring_damper();
    sys.set_constant("damping", 2.0).unwrap();
    sys.set_coordinate("position", 0.1).unwrap();
    sys.set_speed("velocity", -0.5).unwrap();
    let t = sys
        .free_response(Sampling::until(2.0).starting_at(0.5).at_rate(40.0))
        .unwrap();
    assert_eq!(out, t.to_csv_string().unwrap());
    let csv = parse_csv(&out);
    assert_eq!(csv.0, ["time", "position", "position_acc", "velocity"]);
    let time = column(&csv, "time");
    assert_eq!((time.len(), time[0], time[60]), (61, 0.5, 2.0));
    // Shortest round-trip floats: every number reads back to the library's value.
    assert_eq!(column(&csv, "velocity"), t.column("velocity").unwrap());
}

#[test]
fn defaults_are_ten_seconds_at_100_hz_and_csv_files_are_written() {
    let path = temp("free.csv");
    let (out, _) = run_ok(&["simulate", "bicycle", "--csv", path.to_str().unwrap()]);
    assert!(out.is_empty(), "--csv PATH writes nothing to stdout");
    let mut bicycle = systems::bicycle();
    let t = bicycle.free_response(10.0).unwrap();
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        t.to_csv_string().unwrap()
    );
    assert_eq!(t.len(), 1001);
    let (dash, _) = run_ok(&["simulate", "bicycle", "--csv", "-", "--duration", "0.2"]);
    assert_eq!(
        dash,
        bicycle.free_response(0.2).unwrap().to_csv_string().unwrap()
    );
}

#[test]
fn a_sinusoidal_force_is_a_cosine() {
    // Undamped, from rest, under A cos(W t): x = A / (k - m W²) (cos W t - cos wn t).
    let (m, k, a, w): (f64, f64, f64, f64) = (2.0, 50.0, 3.0, 7.0);
    let (out, _) = run_ok(&[
        "simulate",
        "mass-spring-damper",
        "--set",
        "mass=2",
        "--set",
        "stiffness=50",
        "--forcing",
        "sinusoid(amplitude=3, frequency=7)",
        "--duration",
        "4",
    ]);
    let csv = parse_csv(&out);
    assert_eq!(
        csv.0,
        [
            "time",
            "position",
            "position_acc",
            "velocity",
            "forcing_function"
        ]
    );
    let (time, x) = (column(&csv, "time"), column(&csv, "position"));
    let wn = (k / m).sqrt();
    let amplitude = a / (k - m * w * w);
    let error = worst(&time, &x, amplitude.abs(), |t| {
        amplitude * ((w * t).cos() - (wn * t).cos())
    });
    assert!(error < 1e-12, "relative error {error}");
    let f = column(&csv, "forcing_function");
    assert!(worst(&time, &f, a, |t| a * (w * t).cos()) < 1e-15);
}

#[test]
fn a_fourier_force_has_its_mean_a0_over_2_and_its_harmonics() {
    // a0 = 4 alone: a constant 2 N from rest, x = 2/k (1 - cos wn t).
    let (out, _) = run_ok(&[
        "simulate",
        "mass-spring-damper",
        "--forcing",
        "fourier(a0=4, frequency=3)",
        "--duration",
        "2",
    ]);
    let csv = parse_csv(&out);
    let (time, x) = (column(&csv, "time"), column(&csv, "position"));
    assert!(worst(&time, &x, 0.02, |t| 0.02 * (1.0 - (10.0 * t).cos())) < 1e-12);
    assert!(column(&csv, "forcing_function").iter().all(|&f| f == 2.0));

    // A second harmonic alone, with the forces of two flags added: a0/2 + 1.5 cos(2 W t)
    // + 0.5 cos(4 t).
    let (out, _) = run_ok(&[
        "simulate",
        "mass-spring-damper",
        "--forcing",
        "fourier(a0=1, a=[0, 1.5], b=[0, 0], frequency=3)",
        "--forcing",
        "sinusoid(amplitude=0.5, frequency=4)",
        "--duration",
        "2",
    ]);
    let csv = parse_csv(&out);
    let (time, x) = (column(&csv, "time"), column(&csv, "position"));
    let k = 100.0;
    let closed = |t: f64| {
        let cosine = |a: f64, w: f64| a / (k - w * w) * ((w * t).cos() - (10.0 * t).cos());
        0.5 / k * (1.0 - (10.0 * t).cos()) + cosine(1.5, 6.0) + cosine(0.5, 4.0)
    };
    assert!(worst(&time, &x, 0.02, closed) < 1e-12);
    let f = column(&csv, "forcing_function");
    let force = |t: f64| 0.5 + 1.5 * (6.0 * t).cos() + 0.5 * (4.0 * t).cos();
    assert!(worst(&time, &f, 1.0, force) < 1e-14);
}

#[test]
fn a_sinusoidal_base_motion_is_a_sine() {
    // Undamped, from rest, base y = Y sin(W t): m x'' + k x = k Y sin(W t), so
    // x = k Y / (k - m W²) (sin W t - (W / wn) sin wn t).
    let (y, w, k) = (0.02, 6.0, 100.0);
    let (out, _) = run_ok(&[
        "simulate",
        "base-excitation",
        "--base",
        "sinusoid(amplitude=0.02, frequency=6)",
        "--duration",
        "3",
    ]);
    let csv = parse_csv(&out);
    assert_eq!(
        csv.0,
        [
            "time",
            "position",
            "position_acc",
            "velocity",
            "forcing_function",
            "displacing_function"
        ]
    );
    let (time, x) = (column(&csv, "time"), column(&csv, "position"));
    let wn = 10.0;
    let amplitude = k * y / (k - w * w);
    let closed = |t: f64| amplitude * ((w * t).sin() - w / wn * (wn * t).sin());
    assert!(worst(&time, &x, amplitude, closed) < 1e-12);
    let base = column(&csv, "displacing_function");
    assert!(worst(&time, &base, y, |t| y * (w * t).sin()) < 1e-15);
}

#[test]
fn a_base_and_a_force_together_superpose() {
    // Base 0.01 sin(8 t) and force 2 cos(3 t) on base-excitation with damping: the sum
    // of the two responses the library gives one at a time.
    let args = ["--set", "damping=1.5", "--duration", "2"];
    let run = |extra: &[&str]| {
        let mut all = vec!["simulate", "base-excitation"];
        all.extend(args);
        all.extend(extra);
        parse_csv(&run_ok(&all).0)
    };
    let both = run(&[
        "--base",
        "sinusoid(amplitude=0.01, frequency=8)",
        "--forcing",
        "sinusoid(amplitude=2, frequency=3)",
    ]);
    let mut sys = systems::base_excitation();
    sys.set_constant("damping", 1.5).unwrap();
    let base = sys
        .sinusoidal_base_displacing_response(
            Sine {
                amplitude: 0.01,
                frequency: 8.0,
            },
            2.0,
        )
        .unwrap();
    let force = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: 2.0,
                frequency: 3.0,
            },
            2.0,
        )
        .unwrap();
    let x = column(&both, "position");
    for (i, &xi) in x.iter().enumerate() {
        let sum = base.column("position").unwrap()[i] + force.column("position").unwrap()[i];
        assert!((xi - sum).abs() < 1e-14, "sample {i}: {xi} vs {sum}");
    }
    assert_eq!(
        column(&both, "displacing_function"),
        base.column("displacing_function").unwrap()
    );
}

#[test]
fn many_dof_forcing_and_ground_motion_are_the_librarys() {
    let (out, _) = run_ok(&[
        "simulate",
        "four-story-building",
        "--forcing",
        "x4:sinusoid(amplitude=100, frequency=2)",
        "--forcing",
        "x2:fourier(a0=10, a=[1], b=[2], frequency=0.5)",
        "--duration",
        "3",
        "--sample-rate",
        "20",
    ]);
    let mut building = systems::four_story_building();
    building
        .add_forcing(
            "x4",
            Cosine {
                amplitude: 100.0,
                frequency: 2.0,
            }
            .into(),
        )
        .unwrap();
    let series = Fourier {
        a0: 10.0,
        a: vec![1.0],
        b: vec![2.0],
        frequency: 0.5,
    };
    building.add_forcing("x2", series.into()).unwrap();
    let grid = Sampling::until(3.0).at_rate(20.0);
    let t = building.forced_response(grid).unwrap();
    assert_eq!(out, t.to_csv_string().unwrap());
    let csv = parse_csv(&out);
    let f4 = column(&csv, "forcing_function_x4");
    assert!((f4[20] - 100.0 * 2.0f64.cos()).abs() < 1e-12); // t = 1 s

    let (out, _) = run_ok(&[
        "simulate",
        "four-story-building",
        "--base",
        "sinusoid(amplitude=0.01, frequency=1.1)",
        "--duration",
        "3",
        "--sample-rate",
        "20",
    ]);
    let mut building = systems::four_story_building();
    let ground = GroundMotion::new(
        Sine {
            amplitude: 0.01,
            frequency: 1.1,
        }
        .into(),
    );
    let t = building.ground_excitation_response(ground, grid).unwrap();
    assert_eq!(out, t.to_csv_string().unwrap());
    let y = column(&parse_csv(&out), "displacing_function");
    assert!((y[20] - 0.01 * 1.1f64.sin()).abs() < 1e-15);
}

#[test]
fn a_nonlinear_free_response_is_the_librarys() {
    let (out, _) = run_ok(&[
        "simulate",
        "clock-pendulum-nonlinear",
        "--set",
        "angle=0.3",
        "--duration",
        "0.5",
        "--sample-rate",
        "50",
    ]);
    let BuiltIn::NonLinear(mut pendulum) = systems::by_name("clock-pendulum-nonlinear").unwrap()
    else {
        unreachable!()
    };
    pendulum.set_coordinate("angle", 0.3).unwrap();
    let t = pendulum
        .free_response_on(Sampling::until(0.5).at_rate(50.0))
        .unwrap();
    assert_eq!(out, t.to_csv_string().unwrap());
}

#[test]
fn plots_are_written_as_png_and_svg() {
    let png = temp("forced.png");
    let svg = temp("forced.svg");
    let (out, _) = run_ok(&[
        "simulate",
        "mass-spring-damper",
        "--forcing",
        "sinusoid(amplitude=1, frequency=8)",
        "--duration",
        "2",
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert!(out.is_empty(), "--plot alone writes no CSV");
    // Two panels: the coordinate and the force.
    let (width, height) = png_size(&png);
    assert_eq!((width, height), (1000, 450));
    let (out, _) = run_ok(&[
        "simulate",
        "four-story-building",
        "--duration",
        "5",
        "--sample-rate",
        "20",
        "--plot",
        svg.to_str().unwrap(),
        "--columns",
        "x1,x4",
        "--csv",
        "-",
    ]);
    assert!(
        out.starts_with("time,x1,x1_acc"),
        "--csv - with --plot still prints"
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("x1 [m]") && text.contains("x4 [m]") && !text.contains("x2 [m]"));
    assert!(text.contains("four-story-building: free response"));
}

#[test]
fn own_inputs_and_road_profiles_are_the_librarys() {
    let grid = Sampling::until(1.0).at_rate(20.0);
    let (out, _) = run_ok(&[
        "simulate",
        "automobile-lateral",
        "--own-input",
        "--duration",
        "1",
        "--sample-rate",
        "20",
    ]);
    let mut car = systems::by_name("automobile-lateral").unwrap();
    let t = car.own_input_response(grid).unwrap();
    assert_eq!(out, t.to_csv_string().unwrap());

    // Without --own-input a force replaces the steering, it does not add to it.
    let (out, _) = run_ok(&[
        "simulate",
        "automobile-lateral",
        "--forcing",
        "y:sinusoid(amplitude=500, frequency=1)",
        "--duration",
        "1",
        "--sample-rate",
        "20",
    ]);
    let BuiltIn::ManyDoF(mut car) = systems::by_name("automobile-lateral").unwrap() else {
        unreachable!()
    };
    car.clear_forcing();
    car.add_forcing(
        "y",
        Cosine {
            amplitude: 500.0,
            frequency: 1.0,
        }
        .into(),
    )
    .unwrap();
    assert_eq!(
        out,
        car.forced_response_on(grid)
            .unwrap()
            .to_csv_string()
            .unwrap()
    );

    // The quarter car over a road 0.05 sin(W t).
    let (out, _) = run_ok(&[
        "simulate",
        "quarter-car",
        "--base",
        "sinusoid(amplitude=0.05, frequency=4.7)",
        "--duration",
        "1",
        "--sample-rate",
        "20",
    ]);
    let BuiltIn::SingleDoF(mut car) = systems::by_name("quarter-car").unwrap() else {
        unreachable!()
    };
    let road = Harmonic::from(Sine {
        amplitude: 0.05,
        frequency: 4.7,
    });
    let t = car
        .base_displacing_response_on(&[road], ForcingOptions::new(grid))
        .unwrap();
    assert_eq!(out, t.to_csv_string().unwrap());
}

#[test]
fn animations_are_written_as_gif_and_html() {
    let gif = temp("msd.gif");
    let html = temp("msd.html");
    for (path, fps) in [(&gif, "10"), (&html, "5")] {
        let (out, _) = run_ok(&[
            "simulate",
            "mass-spring-damper",
            "--set",
            "position=0.1",
            "--duration",
            "1",
            "--animate",
            path.to_str().unwrap(),
            "--fps",
            fps,
        ]);
        assert!(out.is_empty(), "--animate alone writes no CSV");
    }
    assert!(std::fs::read(&gif).unwrap().starts_with(b"GIF89a"));
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.contains("<html") && page.contains("</html>"));
}
