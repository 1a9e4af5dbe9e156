//! The built-in systems against the original's numbers (its defaults, coefficients and
//! periods), closed forms, their nonlinear versions and the Meijaard bicycle benchmark;
//! the registry; every drawing.

use resonance::prelude::*;
use resonance::systems::{self, BuiltIn};

fn constants(sys: &dyn System) -> Vec<(String, f64)> {
    let p = sys.model().parameters();
    p.names(resonance::Group::Constant)
        .map(str::to_string)
        .zip(p.values(resonance::Group::Constant))
        .collect()
}

fn names(sys: &dyn System, group: resonance::Group) -> Vec<String> {
    sys.model()
        .parameters()
        .names(group)
        .map(str::to_string)
        .collect()
}

fn assert_constants(sys: &dyn System, expected: &[(&str, f64)]) {
    let got = constants(sys);
    let want: Vec<(String, f64)> = expected.iter().map(|(n, v)| (n.to_string(), *v)).collect();
    assert_eq!(got, want, "{}", sys.type_name());
}

fn close(a: f64, b: f64, tol: f64) {
    assert!(
        (a - b).abs() <= tol * b.abs().max(1.0),
        "{a} != {b} (tol {tol})"
    );
}

#[test]
fn registry_lists_the_fourteen_in_the_course_order() {
    let got: Vec<&str> = systems::list().iter().map(|e| e.name).collect();
    assert_eq!(
        got,
        [
            "book-on-cup",
            "torsional-pendulum",
            "compound-pendulum",
            "simple-pendulum",
            "clock-pendulum",
            "clock-pendulum-nonlinear",
            "mass-spring-damper",
            "base-excitation",
            "quarter-car",
            "ball-channel-pendulum",
            "ball-channel-pendulum-nonlinear",
            "four-story-building",
            "bicycle",
            "automobile-lateral",
        ]
    );
    for entry in systems::list() {
        let sys = systems::by_name(entry.name).unwrap();
        assert_eq!(sys.name(), entry.name);
        assert!(!entry.description.is_empty());
        assert_eq!(sys.has_own_input(), entry.name == "automobile-lateral");
        assert!(
            sys.as_system().model().has_configuration_drawing(),
            "{}",
            entry.name
        );
    }
    let families = |name| match systems::by_name(name).unwrap() {
        BuiltIn::SingleDoF(_) => "single",
        BuiltIn::ManyDoF(_) => "many",
        BuiltIn::NonLinear(_) => "nonlinear",
    };
    assert_eq!(families("quarter-car"), "single");
    assert_eq!(families("ball-channel-pendulum"), "many");
    assert_eq!(families("ball-channel-pendulum-nonlinear"), "nonlinear");
}

#[test]
fn an_unknown_system_suggests_the_closest_and_lists_all() {
    let err = systems::by_name("clock_pendulum_nonlinear").unwrap_err();
    let text = err.to_string();
    assert!(
        text.starts_with("there is no built-in system 'clock_pendulum_nonlinear' (did you mean 'clock-pendulum-nonlinear'?); the built-in systems are: book-on-cup, "),
        "{text}"
    );
    assert!(text.ends_with("bicycle, automobile-lateral"), "{text}");
    let err = systems::by_name("bicycel").unwrap_err().to_string();
    assert!(err.contains("did you mean 'bicycle'?"), "{err}");
}

#[test]
fn book_on_cup_matches_the_original() {
    let sys = systems::book_on_cup();
    assert_constants(
        &sys,
        &[
            ("thickness", 0.029),
            ("length", 0.238),
            ("radius", 0.042),
            ("mass", 1.058),
        ],
    );
    assert_eq!(names(&sys, resonance::Group::Coordinate), ["book_angle"]);
    assert_eq!(names(&sys, resonance::Group::Speed), ["book_angle_vel"]);
    let (m, c, k) = sys.canonical_coefficients().unwrap().as_tuple();
    close(m, 0.005000666666666665, 1e-15);
    assert_eq!(c, 0.0);
    close(k, 0.269775, 1e-15);
    close(sys.natural_frequency().unwrap(), 7.344917083199248, 1e-14);
    close(sys.period().unwrap(), 0.855446730848975, 1e-14);
}

#[test]
fn torsional_compound_and_simple_pendulums_use_working_defaults() {
    let disc = systems::torsional_pendulum();
    assert_constants(
        &disc,
        &[
            ("rotational_inertia", 2.0),
            ("torsional_damping", 1.0),
            ("torsional_stiffness", 8.0),
        ],
    );
    assert_eq!(
        names(&disc, resonance::Group::Coordinate),
        ["torsion_angle"]
    );
    assert_eq!(
        disc.canonical_coefficients().unwrap().as_tuple(),
        (2.0, 1.0, 8.0)
    );
    assert_eq!(disc.damping_ratio().unwrap(), 0.125);
    // The original's test: wd = 2 sqrt(1 - 1/64).
    close(
        disc.period().unwrap(),
        2.0 * PI / (2.0 * (1.0 - 0.015625f64).sqrt()),
        1e-14,
    );

    let rod = systems::compound_pendulum();
    let i = 4.0 / 3.0 * 1.55 * 0.296 * 0.296;
    assert_constants(
        &rod,
        &[
            ("pendulum_mass", 1.55),
            ("inertia_about_joint", i),
            ("joint_to_mass_center", 0.296),
            ("acc_due_to_gravity", 9.81),
        ],
    );
    close(i, 0.18107306666666664, 1e-15);
    let (m, c, k) = rod.canonical_coefficients().unwrap().as_tuple();
    assert_eq!((m, c), (i, 0.0));
    close(k, 1.55 * 9.81 * 0.296, 1e-15);
    close(rod.period().unwrap(), 1.2602612661018087, 1e-14);

    let pendulum = systems::simple_pendulum();
    assert_constants(
        &pendulum,
        &[
            ("pendulum_mass", 1.0),
            ("pendulum_length", 1.0),
            ("acc_due_to_gravity", 9.81),
        ],
    );
    assert_eq!(
        pendulum.canonical_coefficients().unwrap().as_tuple(),
        (1.0, 0.0, 9.81)
    );
    close(pendulum.period().unwrap(), 2.006066680710647, 1e-14);
}

#[test]
fn clock_pendulums_match_the_original() {
    let clock = systems::clock_pendulum();
    assert_constants(
        &clock,
        &[
            ("bob_mass", 0.1),
            ("bob_radius", 0.03),
            ("rod_mass", 0.1),
            ("rod_length", 0.2799),
            ("viscous_damping", 0.0),
            ("acc_due_to_gravity", 9.81),
        ],
    );
    let (i, c, k) = clock.canonical_coefficients().unwrap().as_tuple();
    close(i, 0.010490868, 1e-9);
    assert_eq!(c, 0.0);
    close(k, 0.41187285, 1e-9);
    close(clock.natural_frequency().unwrap(), 6.265790517637099, 1e-14);
    close(clock.period().unwrap(), 1.002776152425384, 1e-14);
    assert_eq!(clock.measurement("bob_height").unwrap(), -0.2799);
    // Notebook 04: c = 0.2 gives zeta = 0.11918414990734784 and period 1.0099750869895276.
    let mut damped = systems::clock_pendulum();
    damped.set_constant("viscous_damping", 0.2).unwrap();
    close(damped.damping_ratio().unwrap(), 0.11918414990734784, 1e-13);
    close(damped.period().unwrap(), 1.0099750869895276, 1e-13);

    let nonlinear = systems::clock_pendulum_nonlinear();
    assert_constants(
        &nonlinear,
        &[
            ("bob_mass", 0.1),
            ("bob_radius", 0.03),
            ("rod_mass", 0.1),
            ("rod_length", 0.2799),
            ("coeff_of_friction", 0.0),
            ("joint_friction_radius", 0.03),
            ("joint_clamp_force", 1.0),
            ("acc_due_to_gravity", 9.81),
        ],
    );
    assert_eq!(
        names(&nonlinear, resonance::Group::Measurement),
        [
            "bob_height",
            "bob_sway",
            "kinetic_energy",
            "potential_energy",
            "total_energy"
        ]
    );
}

/// The largest |difference| between the linear and nonlinear `column` over 5 s from
/// `angle`, relative to the linear amplitude.
fn linear_vs_nonlinear(
    mut linear: BuiltIn,
    mut nonlinear: BuiltIn,
    set: &dyn Fn(&mut dyn System, f64),
    angle: f64,
    column: &str,
) -> f64 {
    set(linear.as_system_mut(), angle);
    set(nonlinear.as_system_mut(), angle);
    let BuiltIn::NonLinear(n) = &mut nonlinear else {
        unreachable!()
    };
    n.set_solver(Solver::default().tolerances(1e-12, 1e-14))
        .unwrap();
    let sampling = Sampling::until(5.0);
    let a = linear.as_system_mut().free_response_on(sampling).unwrap();
    let b = nonlinear
        .as_system_mut()
        .free_response_on(sampling)
        .unwrap();
    let (a, b) = (a.column(column).unwrap(), b.column(column).unwrap());
    let amplitude = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let difference = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    difference / amplitude
}

#[test]
fn linear_clock_and_ball_channel_are_the_small_angle_limits() {
    let clock = |angle| {
        linear_vs_nonlinear(
            systems::by_name("clock-pendulum").unwrap(),
            systems::by_name("clock-pendulum-nonlinear").unwrap(),
            &|s, a| s.set_coordinate("angle", a).unwrap(),
            angle,
            "angle",
        )
    };
    let ball = |angle| {
        linear_vs_nonlinear(
            systems::by_name("ball-channel-pendulum").unwrap(),
            systems::by_name("ball-channel-pendulum-nonlinear").unwrap(),
            &|s, a| {
                s.set_coordinate("theta", a).unwrap();
                s.set_coordinate("phi", -a).unwrap();
            },
            angle,
            "theta",
        )
    };
    for (name, f) in [("clock", &clock as &dyn Fn(f64) -> f64), ("ball", &ball)] {
        let (big, small) = (f(0.02), f(0.01));
        assert!(big <= 2e-3, "{name}: {big}");
        let factor = big / small;
        assert!(
            (factor - 4.0).abs() <= 0.5,
            "{name}: {big} / {small} = {factor}"
        );
    }
}

#[test]
fn ball_channel_pendulum_has_the_notebook_matrices() {
    let sys = systems::ball_channel_pendulum();
    assert_constants(
        &sys,
        &[
            ("mp", 0.012),
            ("mb", 0.0035),
            ("r", 0.1),
            ("l", 0.2),
            ("g", 9.81),
        ],
    );
    assert_eq!(sys.coordinate("theta").unwrap(), 10f64.to_radians());
    assert_eq!(sys.coordinate("phi").unwrap(), -10f64.to_radians());
    let w = sys.undamped_modes().unwrap().frequencies().to_vec();
    close(w[0], 5.43672938835891, 1e-12);
    close(w[1], 11.79200358538593, 1e-12);
    let m = sys.canonical_matrices().unwrap();
    close(m.mass[(0, 0)], 0.012 * 0.04 + 0.0035 * 0.01, 1e-15);
    close(m.stiffness[(0, 1)], 9.81 * 0.0035 * 0.1, 1e-15);
    // The linear system is the nonlinear one's linearization at 0.
    let lin = systems::ball_channel_pendulum_nonlinear()
        .linearize(&[0.0, 0.0])
        .unwrap();
    assert!((&lin.matrices.stiffness - &m.stiffness).abs().max() < 1e-15);
}

#[test]
fn mass_spring_damper_base_excitation_and_quarter_car() {
    for name in ["mass-spring-damper", "base-excitation"] {
        let BuiltIn::SingleDoF(s) = systems::by_name(name).unwrap() else {
            unreachable!()
        };
        assert_constants(
            s.as_ref(),
            &[("mass", 1.0), ("damping", 0.0), ("stiffness", 100.0)],
        );
        close(s.period().unwrap(), 0.6283185307179586, 1e-15);
    }
    let mut car = systems::quarter_car();
    assert_constants(
        &car,
        &[
            ("sprung_mass", 1007.0),
            ("suspension_damping", 2000.0),
            ("suspension_stiffness", 40000.0),
            ("travel_speed", 7.5),
        ],
    );
    assert_eq!(car.coordinate("car_vertical_position").unwrap(), -0.05);
    close(car.natural_frequency().unwrap(), 6.302534916632544, 1e-14);
    close(car.damping_ratio().unwrap(), 0.15756337291581363, 1e-14);
    close(
        car.damped_natural_frequency().unwrap(),
        6.223809182122104,
        1e-14,
    );
    close(car.period().unwrap(), 1.0095401583371226, 1e-14);
    let road = Sine {
        amplitude: 0.05,
        frequency: 4.0,
    };
    let t = car.sinusoidal_base_displacing_response(road, 20.0).unwrap();
    let y = t.column("road_height").unwrap();
    close(y[150], 0.05 * (4.0f64 * 1.5).sin(), 1e-12);
    assert!(t.column("displacing_function").is_err());
    // After the transient, the steady state has the displacement transmissibility.
    let (r, z): (f64, f64) = (4.0 / 6.302534916632544, 0.15756337291581363);
    let tr =
        ((1.0 + (2.0 * z * r).powi(2)) / ((1.0 - r * r).powi(2) + (2.0 * z * r).powi(2))).sqrt();
    let x = t.column("car_vertical_position").unwrap();
    let steady = x[1500..].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    close(steady, 0.05 * tr, 1e-3);
    // A column name the student chooses is honoured (the original ignored it).
    let options = ForcingOptions::new(1.0).displacing_column("road");
    let t = car
        .sinusoidal_base_displacing_response(road, options)
        .unwrap();
    assert!(t.column("road").is_ok());
}

#[test]
fn building_starts_displaced_and_at_rest_zeroes_it() {
    let b = systems::four_story_building();
    assert_eq!(b.coordinate("x1").unwrap(), 0.001);
    assert_eq!(b.coordinate("x4").unwrap(), 0.025);
    let w = b.undamped_modes().unwrap().frequencies().to_vec();
    for (got, want) in w.iter().zip([
        0.38828912943221683,
        1.1180339887498947,
        1.7129274486000057,
        2.101216578032223,
    ]) {
        close(*got, want, 1e-13);
    }
    let rest = b.at_rest();
    assert!(rest.states().iter().all(|(_, v)| *v == 0.0));
    let mut any = systems::by_name("bicycle").unwrap().at_rest();
    assert_eq!(any.as_system().speed("phidot").unwrap(), 0.0);
    let t = any
        .as_system_mut()
        .free_response_on(Sampling::until(1.0))
        .unwrap();
    assert!(t.column("phi").unwrap().iter().all(|&v| v == 0.0));
}

#[test]
fn bicycle_matches_the_original_and_the_benchmark() {
    let bike = systems::bicycle();
    let got: Vec<String> = constants(&bike).into_iter().map(|(n, _)| n).collect();
    assert_eq!(
        got,
        [
            "v", "w", "c", "lam", "g", "rR", "mR", "IRxx", "IRyy", "xB", "zB", "mB", "IBxx",
            "IByy", "IBzz", "IBxz", "xH", "zH", "mH", "IHxx", "IHyy", "IHzz", "IHxz", "rF", "mF",
            "IFxx", "IFyy"
        ]
    );
    assert_eq!(bike.speed("phidot").unwrap(), 0.5);
    let m = bike.canonical_matrices().unwrap();
    close(m.mass[(0, 1)], 2.3194133220870907, 1e-13);
    close(m.damping[(0, 1)], 155.78550400865473, 1e-13);
    close(m.damping[(1, 0)], -3.9116395070210084, 1e-13);
    close(m.stiffness[(0, 1)], 1595.298578830681, 1e-13);
    close(m.stiffness[(1, 1)], 48.2849876171478, 1e-13);
    // Still 27 constants after evaluating (the original gained IRzz and IFzz).
    assert_eq!(constants(&bike).len(), 27);

    // The stable speed range, through the public API: bisect on the stability.
    let stable = |v: f64| {
        let mut b = systems::bicycle();
        b.set_constant("v", v).unwrap();
        b.damped_modes().unwrap().stability_within(0.0) == Stability::Stable
    };
    let bisect = |mut lo: f64, mut hi: f64, stable_above: bool| {
        while hi - lo > 1e-9 {
            let mid = 0.5 * (lo + hi);
            if stable(mid) == stable_above {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let weave = bisect(4.0, 4.6, true);
    let capsize = bisect(5.0, 7.0, false);
    assert!((weave - 4.292382).abs() < 1e-6, "weave {weave}");
    assert!((capsize - 6.024262).abs() < 1e-6, "capsize {capsize}");
}

#[test]
fn automobile_steers_itself_only_when_forced() {
    let mut car = systems::by_name("automobile-lateral").unwrap();
    let s = car.as_system();
    let got: Vec<String> = constants(s).into_iter().map(|(n, _)| n).collect();
    assert_eq!(got, ["U", "m", "a", "b", "I", "Cf", "Cr"]);
    close(s.constant("m").unwrap(), 1249.1743119266057, 1e-15);
    close(s.constant("I").unwrap(), 1005.7518776758411, 1e-15);
    close(s.constant("Cf").unwrap(), 50553.02883348836, 1e-14);
    close(s.constant("Cr").unwrap(), 33702.01922232558, 1e-14);
    close(s.measurement("deltaf").unwrap(), 0.13962634015954636, 1e-15);
    let BuiltIn::ManyDoF(linear) = &mut car else {
        unreachable!()
    };
    let modes = linear.damped_modes().unwrap();
    let mut oscillating: Vec<_> = modes
        .modes()
        .iter()
        .map(|m| m.eigenvalue)
        .filter(|l| l.norm() > 1e-6)
        .collect();
    oscillating.sort_by(|a, b| a.im.total_cmp(&b.im));
    close(oscillating[0].re, -5.96116, 1e-5);
    close(oscillating[1].im, 5.86659, 1e-5);
    let free = linear.free_response_on(Sampling::until(3.0)).unwrap();
    assert!(free.column("y").unwrap().iter().all(|&y| y == 0.0));
    let forced = car.own_input_response(3.0).unwrap();
    // From rest, the yaw acceleration at t = 0 is the front tyres' moment over I.
    let acc = forced.column("psi_acc").unwrap()[0];
    close(
        acc,
        0.54 * 50553.02883348836 * 0.13962634015954636 / 1005.7518776758411,
        1e-9,
    );
    assert!(forced.column("psi").unwrap()[300] > 0.0);
    let err = systems::by_name("bicycle")
        .unwrap()
        .own_input_response(1.0)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("'bicycle' has no input of its own (only automobile-lateral)"),
        "{err}"
    );
}

#[cfg(feature = "plot")]
#[test]
fn every_drawing_renders_and_the_tour_writes_them_all() {
    for entry in systems::list() {
        let sys = entry.build();
        let png = sys
            .as_system()
            .configuration_drawing()
            .unwrap()
            .to_png()
            .unwrap();
        assert!(png.len() > 1000, "{}", entry.name);
    }
    let dir = std::env::temp_dir().join("resonance-tour-test");
    let report = resonance::tour::write(&dir).unwrap();
    assert_eq!(report.stops.len(), 14);
    for file in report.files() {
        assert!(
            std::fs::metadata(file).unwrap().len() > 1000,
            "{}",
            file.display()
        );
    }
}
