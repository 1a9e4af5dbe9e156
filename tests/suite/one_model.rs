//! "One model under every system": a system type defined outside the crate gets every
//! response, analysis and plot from its `Model`; every built-in fits in one
//! `Vec<Box<dyn System>>`; the two verbs (`add_*` adds, `set_*` changes) refuse typos with
//! the closest name and leave the system as it was; and the model stays consistent
//! through clones, re-attachments and slot access.

use std::f64::consts::PI;
use std::fmt::Display;
#[cfg(feature = "plot")]
use std::path::PathBuf;

use resonance::linear::frequency::{displacement_transmissibility, force_transmissibility};
use resonance::prelude::*;
use resonance::systems::{
    base_excitation, bicycle, four_story_building, mass_spring_damper,
    nonlinear_ball_channel_pendulum, nonlinear_clock_pendulum,
};
use resonance::Slot;

// ---------------------------------------------------------------------------------------
// 1. System types defined outside the crate.
// ---------------------------------------------------------------------------------------

/// A linearized pendulum defined by a user: a model, two accessors, two marker impls.
#[derive(Clone)]
struct Pendulum {
    model: Model,
}
impl System for Pendulum {
    fn model(&self) -> &Model {
        &self.model
    }
    fn model_mut(&mut self) -> &mut Model {
        &mut self.model
    }
}
impl LinearSystem for Pendulum {}
impl SingleDoFLinear for Pendulum {}

// Bob mass, rod length, gravity, joint damping; inertia M = m l^2, stiffness K = m g l.
const M_BOB: f64 = 2.0;
const L_ROD: f64 = 0.5;
const G: f64 = 9.81;
const THETA0: f64 = 0.1;

fn pendulum(damping: f64) -> Pendulum {
    let mut sys = Pendulum {
        model: Model::single_dof_linear("Pendulum"),
    };
    for (name, value) in [("m", M_BOB), ("l", L_ROD), ("g", G), ("c", damping)] {
        sys.add_constant(name, value).unwrap();
    }
    sys.add_coordinate_with_speed("theta", THETA0, "omega", 0.0)
        .unwrap();
    sys.set_canonical_coefficients(by_name(["m", "l", "g", "c"], |[m, l, g, c]| {
        (m * l * l, c, m * g * l)
    }))
    .unwrap();
    sys
}

/// (M, K, wn) of the pendulum.
fn mk() -> (f64, f64, f64) {
    let (mm, kk) = (M_BOB * L_ROD * L_ROD, M_BOB * G * L_ROD);
    (mm, kk, (kk / mm).sqrt())
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol,
        "{what}: {a} vs {b} (difference {:e}, tolerance {tol:e})",
        (a - b).abs()
    );
}

fn columns_close(a: &Trajectory, b: &Trajectory, tol: f64) {
    assert_eq!(a.column_names(), b.column_names());
    assert_eq!(a.time(), b.time());
    for name in a.column_names() {
        for (k, (x, y)) in a
            .column(name)
            .unwrap()
            .iter()
            .zip(b.column(name).unwrap())
            .enumerate()
        {
            close(*x, *y, tol, &format!("{name}[{k}]"));
        }
    }
}

/// A fresh directory under the system's temp dir for the pictures of one test.
#[cfg(feature = "plot")]
fn picture_dir(test: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("resonance-one-model-{}-{test}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[cfg(feature = "plot")]
fn non_empty_file(path: &PathBuf) {
    let meta = std::fs::metadata(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(meta.len() > 0, "{} is empty", path.display());
}

#[test]
fn outside_single_dof_linear_runs_every_response_family() {
    let (mm, kk, wn) = mk();
    let mut sys = pendulum(0.0);
    assert_eq!(sys.type_name(), "Pendulum");
    assert!(format!("{}", sys.model()).starts_with("System name: Pendulum"));
    assert_eq!(
        sys.canonical_coefficients().unwrap(),
        CanonicalCoefficients {
            mass: mm,
            damping: 0.0,
            stiffness: kk
        }
    );

    // Free response: x0 cos(wn t).
    let free = sys.free_response(Sampling::until(3.0)).unwrap();
    assert_eq!(free.column_names(), ["theta", "theta_acc", "omega"]);
    assert_eq!(free.len(), 301);
    for (k, &t) in free.time().iter().enumerate() {
        close(
            free.column("theta").unwrap()[k],
            THETA0 * (wn * t).cos(),
            1e-12,
            "free theta",
        );
        close(
            free.column("omega").unwrap()[k],
            -THETA0 * wn * (wn * t).sin(),
            1e-12,
            "free omega",
        );
    }
    assert!(std::sync::Arc::ptr_eq(&free, &sys.result().unwrap()));

    // Sinusoidal forcing from rest + x0: F0/(K - M w^2)(cos wt - cos wn t) + x0 cos wn t.
    let (f0, w) = (0.3, 3.0);
    let sin = sys
        .sinusoidal_forcing_response(
            Cosine {
                amplitude: f0,
                frequency: w,
            },
            3.0,
        )
        .unwrap();
    for (k, &t) in sin.time().iter().enumerate() {
        let book =
            f0 / (kk - mm * w * w) * ((w * t).cos() - (wn * t).cos()) + THETA0 * (wn * t).cos();
        close(
            sin.column("theta").unwrap()[k],
            book,
            1e-12,
            "sinusoidal theta",
        );
        close(
            sin.column("forcing_function").unwrap()[k],
            f0 * (w * t).cos(),
            1e-12,
            "forcing",
        );
    }

    // Periodic forcing of a single cosine is the sinusoidal forcing.
    let periodic = sys
        .periodic_forcing_response(
            Fourier {
                a0: 0.0,
                a: vec![f0],
                b: vec![0.0],
                frequency: w,
            },
            3.0,
        )
        .unwrap();
    columns_close(&periodic, &sin, 1e-15);

    // Base excitation y = Y sin(wt), undamped: M x'' + K x = K Y sin(w t).
    let y_amp = 0.02;
    let base = sys
        .sinusoidal_base_displacing_response(
            Sine {
                amplitude: y_amp,
                frequency: w,
            },
            3.0,
        )
        .unwrap();
    assert_eq!(
        base.column_names(),
        [
            "theta",
            "theta_acc",
            "omega",
            "forcing_function",
            "displacing_function"
        ]
    );
    let xp = kk * y_amp / (kk - mm * w * w);
    for (k, &t) in base.time().iter().enumerate() {
        let book = THETA0 * (wn * t).cos() + xp * ((w * t).sin() - w / wn * (wn * t).sin());
        close(base.column("theta").unwrap()[k], book, 1e-12, "base theta");
        close(
            base.column("displacing_function").unwrap()[k],
            y_amp * (w * t).sin(),
            1e-15,
            "y",
        );
        close(
            base.column("forcing_function").unwrap()[k],
            kk * y_amp * (w * t).sin(),
            1e-12,
            "k y",
        );
    }

    // Forced response with an attached step F0 from t0: x0 cos wn t + F0/K (1 - cos wn (t - t0)).
    let (step, t0) = (0.4, 0.25);
    sys.add_forcing("theta", Forcing::step(step, t0)).unwrap();
    assert_eq!(sys.forcing().len(), 1);
    assert_eq!(sys.forcing()[0].0, "theta");
    let forced = sys.forced_response(Sampling::until(3.0)).unwrap();
    assert_eq!(
        forced.column_names(),
        ["theta", "theta_acc", "omega", "forcing_function_theta"]
    );
    for (k, &t) in forced.time().iter().enumerate() {
        let pushed = if t >= t0 {
            step / kk * (1.0 - (wn * (t - t0)).cos())
        } else {
            0.0
        };
        let book = THETA0 * (wn * t).cos() + pushed;
        close(
            forced.column("theta").unwrap()[k],
            book,
            1e-12,
            "step theta",
        );
        let f = if t >= t0 { step } else { 0.0 };
        assert_eq!(
            forced.column("forcing_function_theta").unwrap()[k],
            f,
            "step value at t = {t}"
        );
    }
    // The free response stays unforced.
    let again = sys.free_response(Sampling::until(3.0)).unwrap();
    assert_eq!(*again, *free);

    // Modes and period, undamped.
    let modes = sys.undamped_modes().unwrap();
    assert_eq!(modes.frequencies().len(), 1);
    close(
        modes.frequencies()[0],
        (kk / mm).sqrt(),
        1e-12,
        "undamped mode",
    );
    close(
        sys.natural_frequency().unwrap(),
        (G / L_ROD).sqrt(),
        1e-12,
        "wn",
    );
    close(sys.period().unwrap(), 2.0 * PI / wn, 1e-14, "period");

    // Now with damping: frequency responses, receptance, damped modes, modal response.
    let c = 0.3;
    sys.set_constant("c", c).unwrap();
    let zeta = c / (2.0 * (kk * mm).sqrt());
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    close(sys.damping_ratio().unwrap(), zeta, 1e-15, "zeta");
    close(sys.period().unwrap(), 2.0 * PI / wd, 1e-14, "damped period");
    let freqs = [0.5, 2.0, wn, 7.5, 20.0];
    let fr = sys.frequency_response(&freqs, f0).unwrap();
    for (i, &w) in freqs.iter().enumerate() {
        let (re, im) = (kk - mm * w * w, c * w);
        close(
            fr.amplitudes[i],
            f0 / re.hypot(im),
            1e-12,
            "frequency response amplitude",
        );
        close(fr.phases[i], im.atan2(re), 1e-12, "frequency response lag");
    }
    let dt = sys.displacement_transmissibility(&freqs).unwrap();
    let ft = sys.force_transmissibility(&freqs).unwrap();
    for (i, &w) in freqs.iter().enumerate() {
        let d = displacement_transmissibility(w / wn, zeta).unwrap();
        close(
            dt.amplitudes[i],
            d.amplitude,
            1e-12,
            "displacement transmissibility",
        );
        close(
            dt.phases[i],
            d.phase,
            1e-12,
            "displacement transmissibility lag",
        );
        let f = force_transmissibility(w / wn, zeta).unwrap();
        close(
            ft.amplitudes[i],
            f.amplitude,
            1e-12,
            "force transmissibility",
        );
        close(ft.phases[i], f.phase, 1e-12, "force transmissibility lag");
    }
    let h = sys.receptance(&freqs).unwrap();
    assert_eq!(h.coordinates(), ["theta"]);
    let entry = h.entry("theta", "theta").unwrap();
    for (i, &w) in freqs.iter().enumerate() {
        // 1 / (K - M w^2 + i C w) = (a - i b) / (a^2 + b^2).
        let (a, b) = (kk - mm * w * w, c * w);
        let d = a * a + b * b;
        close(entry[i].re, a / d, 1e-12, "receptance re");
        close(entry[i].im, -b / d, 1e-12, "receptance im");
    }
    let damped = sys.damped_modes().unwrap();
    assert_eq!(damped.modes().len(), 2);
    for mode in damped.modes() {
        close(mode.eigenvalue.re, -zeta * wn, 1e-12, "damped mode decay");
        close(mode.eigenvalue.im.abs(), wd, 1e-12, "damped mode frequency");
        close(mode.natural_frequency(), wn, 1e-12, "damped mode |lambda|");
        close(
            mode.damping_ratio().unwrap(),
            zeta,
            1e-12,
            "damped mode zeta",
        );
    }
    sys.set_speed("omega", -0.2).unwrap();
    let exact = sys.free_response(Sampling::until(4.0)).unwrap();
    let modal = sys.modal_free_response(Sampling::until(4.0)).unwrap();
    columns_close(&modal, &exact, 1e-10);

    // Pictures.
    #[cfg(feature = "plot")]
    {
        let dir = picture_dir("sdof");
        let bode = dir.join("bode.png");
        sys.bode_plot("theta", "theta")
            .unwrap()
            .save(&bode)
            .unwrap();
        non_empty_file(&bode);
        let frf = dir.join("frf.svg");
        sys.frequency_response_plot(1.0)
            .unwrap()
            .save(&frf)
            .unwrap();
        non_empty_file(&frf);
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// Two floors on springs, defined outside the crate on a multi-DoF linear model.
struct TwoFloors {
    model: Model,
}
impl System for TwoFloors {
    fn model(&self) -> &Model {
        &self.model
    }
    fn model_mut(&mut self) -> &mut Model {
        &mut self.model
    }
}
impl LinearSystem for TwoFloors {}

fn two_floors() -> TwoFloors {
    let mut sys = TwoFloors {
        model: Model::multi_dof_linear("TwoFloors"),
    };
    sys.add_constant("m", 2.0).unwrap();
    sys.add_constant("k", 50.0).unwrap();
    sys.add_coordinate_with_speed("x1", 0.01, "v1", 0.0)
        .unwrap();
    sys.add_coordinate_with_speed("x2", 0.03, "v2", -0.1)
        .unwrap();
    sys.set_canonical_matrices(by_name(["m", "k"], |[m, k]| {
        (
            DMatrix::from_diagonal_element(2, 2, m),
            DMatrix::zeros(2, 2),
            dmatrix![2.0 * k, -k; -k, k],
        )
    }))
    .unwrap();
    sys
}

#[test]
fn outside_multi_dof_linear() {
    let (m, k) = (2.0, 50.0);
    let mut sys = two_floors();
    assert!(format!("{}", sys.model()).starts_with("System name: TwoFloors"));
    // K u = w^2 M u: w^2 = (k/m)(3 -+ sqrt 5)/2.
    let modes = sys.undamped_modes().unwrap();
    let expected = [
        (k / m * (3.0 - 5f64.sqrt()) / 2.0).sqrt(),
        (k / m * (3.0 + 5f64.sqrt()) / 2.0).sqrt(),
    ];
    for (got, want) in modes.frequencies().iter().zip(expected) {
        close(*got, want, 1e-12, "two-floor natural frequency");
    }
    // The exact free response against the superposition of the undamped modes.
    let free = sys.free_response(Sampling::until(2.0)).unwrap();
    assert_eq!(
        free.column_names(),
        ["x1", "x1_acc", "x2", "x2_acc", "v1", "v2"]
    );
    let (x0, v0) = ([0.01, 0.03], [0.0, -0.1]);
    for (kk, &t) in free.time().iter().enumerate() {
        let mut x = [0.0; 2];
        for (w, u) in modes.iter() {
            // Mass-normalized: q_j = u^T M x0, qdot_j = u^T M v0.
            let q = m * (u[0] * x0[0] + u[1] * x0[1]);
            let qd = m * (u[0] * v0[0] + u[1] * v0[1]);
            let qt = q * (w * t).cos() + qd / w * (w * t).sin();
            x[0] += u[0] * qt;
            x[1] += u[1] * qt;
        }
        close(free.column("x1").unwrap()[kk], x[0], 1e-12, "x1");
        close(free.column("x2").unwrap()[kk], x[1], 1e-12, "x2");
    }
    let modal = sys.modal_free_response(Sampling::until(2.0)).unwrap();
    columns_close(&modal, &free, 1e-10);
    // The receptance of the 2x2 chain in closed form.
    let w = 3.0;
    let h = sys.receptance(&[w]).unwrap();
    let det = (2.0 * k - m * w * w) * (k - m * w * w) - k * k;
    for (out, inp, want) in [
        ("x1", "x1", (k - m * w * w) / det),
        ("x1", "x2", k / det),
        ("x2", "x1", k / det),
        ("x2", "x2", (2.0 * k - m * w * w) / det),
    ] {
        let got = h.entry(out, inp).unwrap()[0];
        close(got.re, want, 1e-12, &format!("H_{out},{inp}"));
        assert_eq!(got.im, 0.0);
    }
    assert_eq!(sys.damped_modes().unwrap().modes().len(), 4);
    // A forced response with a force on the top floor.
    sys.add_forcing(
        "x2",
        Sine {
            amplitude: 1.0,
            frequency: 2.0,
        }
        .into(),
    )
    .unwrap();
    let forced = sys.forced_response(Sampling::until(1.0)).unwrap();
    assert_eq!(forced.len(), 101);
    assert_eq!(forced.column("x1").unwrap()[0], 0.01);
    assert_eq!(forced.time()[50], 0.5);
    // The forcing column comes out of the exact generator, to rounding.
    close(
        forced.column("forcing_function_x2").unwrap()[50],
        1f64.sin(),
        1e-13,
        "F",
    );
    #[cfg(feature = "plot")]
    {
        let dir = picture_dir("mdof");
        let bode = dir.join("bode.png");
        sys.bode_plot("x2", "x1").unwrap().save(&bode).unwrap();
        non_empty_file(&bode);
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// A nonlinear pendulum defined outside the crate.
struct SwingingPendulum {
    model: Model,
}
impl System for SwingingPendulum {
    fn model(&self) -> &Model {
        &self.model
    }
    fn model_mut(&mut self) -> &mut Model {
        &mut self.model
    }
}
impl NonLinearSystem for SwingingPendulum {}

#[test]
fn outside_nonlinear_pendulum_small_angle_period() {
    let (g, l, theta0) = (9.81, 0.75, 1e-3);
    let mut sys = SwingingPendulum {
        model: Model::single_dof_nonlinear("SwingingPendulum"),
    };
    sys.add_constant("g", g).unwrap();
    sys.add_constant("l", l).unwrap();
    sys.add_coordinate_with_speed("theta", theta0, "omega", 0.0)
        .unwrap();
    sys.set_equations(by_name(
        ["g", "l", "theta", "omega"],
        |[g, l, theta, omega]| [omega, -g / l * theta.sin()],
    ))
    .unwrap();
    assert!(format!("{}", sys.model()).starts_with("System name: SwingingPendulum"));
    let small = 2.0 * PI * (l / g).sqrt();
    let period = sys.period(10.0).unwrap();
    assert!(
        ((period - small) / small).abs() < 1e-4,
        "period {period} vs small-angle {small}"
    );
    let t = sys.free_response(Sampling::until(1.0)).unwrap();
    assert_eq!(t.column_names(), ["theta", "theta_acc", "omega"]);
    let wn = (g / l).sqrt();
    for (k, &time) in t.time().iter().enumerate() {
        close(
            t.column("theta").unwrap()[k],
            theta0 * (wn * time).cos(),
            1e-8,
            "small swing",
        );
    }
    // The period leaves the latest trajectory as it was.
    sys.period(10.0).unwrap();
    assert!(std::sync::Arc::ptr_eq(&t, &sys.result().unwrap()));
}

// ---------------------------------------------------------------------------------------
// 2. Every built-in behind one trait object.
// ---------------------------------------------------------------------------------------

#[test]
fn every_builtin_in_one_vec_of_dyn_system() {
    let mut systems: Vec<Box<dyn System>> = vec![
        Box::new(mass_spring_damper()),
        Box::new(base_excitation()),
        Box::new(four_story_building()),
        Box::new(bicycle()),
        Box::new(nonlinear_clock_pendulum()),
        Box::new(nonlinear_ball_channel_pendulum()),
    ];
    for sys in &mut systems {
        let initial: Vec<(String, f64)> = sys
            .states()
            .iter()
            .map(|(n, v)| (n.to_string(), *v))
            .collect();
        assert!(!initial.is_empty(), "{} has no states", sys.type_name());
        let t = sys
            .free_response_on(Sampling::until(1.0).at_rate(100.0))
            .unwrap_or_else(|e| panic!("{}: {e}", sys.type_name()));
        assert_eq!(t.len(), 101, "{}", sys.type_name());
        assert_eq!(t.time()[0], 0.0);
        assert_eq!(t.time()[100], 1.0);
        for (name, value) in &initial {
            assert_eq!(
                t.column(name).unwrap()[0],
                *value,
                "{}: first sample of {name}",
                sys.type_name()
            );
        }
        assert!(std::sync::Arc::ptr_eq(&t, &sys.result().unwrap()));
    }
}

#[test]
fn linear_builtins_as_dyn_linear_system() {
    let mut systems: Vec<Box<dyn LinearSystem>> = vec![
        Box::new(mass_spring_damper()),
        Box::new(base_excitation()),
        Box::new(four_story_building()),
        Box::new(bicycle()),
    ];
    for sys in &mut systems {
        let name = sys.type_name().to_string();
        let coordinates: Vec<String> = sys
            .model()
            .parameters()
            .names(resonance::Group::Coordinate)
            .map(str::to_string)
            .collect();
        let n = coordinates.len();
        let first = coordinates[0].clone();
        assert!(matches!(
            sys.forced_response_on(Sampling::until(0.5)).unwrap_err(),
            Error::NoForcing
        ));
        sys.add_forcing(&first, Forcing::step(1.0, 0.0)).unwrap();
        let t = sys
            .forced_response_on(Sampling::until(0.5))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(t.len(), 51);
        let f = t.column(&format!("forcing_function_{first}")).unwrap();
        assert!(f.iter().all(|&v| v == 1.0), "{name}: {f:?}");
        let h = sys
            .receptance(&[3.7])
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(h.coordinates(), coordinates.as_slice());
        assert!(h.get(0, n - 1, n - 1).unwrap().norm().is_finite());
        let modes = sys.damped_modes().unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(modes.modes().len(), 2 * n, "{name}");
        let a = sys.state_matrix().unwrap();
        assert_eq!(a.shape(), (2 * n, 2 * n));
    }
}

#[test]
fn single_dof_builtin_as_dyn_single_dof_linear() {
    let mut sys: Box<dyn SingleDoFLinear> = Box::new(mass_spring_damper());
    sys.set_coordinate("position", 0.05).unwrap();
    let (f0, w, wn) = (2.0, 3.0, 10.0);
    let t = sys
        .harmonic_forcing_response_on(
            &[Cosine {
                amplitude: f0,
                frequency: w,
            }
            .into()],
            ForcingOptions::new(1.0),
        )
        .unwrap();
    assert_eq!(t.len(), 101);
    assert_eq!(t.column("forcing_function").unwrap()[0], f0);
    for (k, &time) in t.time().iter().enumerate() {
        let book = f0 / (100.0 - w * w) * ((w * time).cos() - (wn * time).cos())
            + 0.05 * (wn * time).cos();
        close(
            t.column("position").unwrap()[k],
            book,
            1e-12,
            "dyn harmonic",
        );
    }
    assert_eq!(sys.period().unwrap(), 0.6283185307179586);
}

// ---------------------------------------------------------------------------------------
// 3. The two verbs: typos are refused with the closest name, and change nothing.
// ---------------------------------------------------------------------------------------

/// `op` fails with exactly `expected`, and the printed system is the same afterwards.
fn refused<S: Display>(sys: &mut S, op: impl FnOnce(&mut S) -> Result<(), Error>, expected: &str) {
    let before = sys.to_string();
    let message = op(sys)
        .expect_err("the call should have been refused")
        .to_string();
    assert_eq!(message, expected);
    assert_eq!(sys.to_string(), before, "a refused call changed the system");
}

const ADD_COORD: &str = "to add a new one, use add_coordinate_with_speed";

#[test]
fn typos_on_builtin_mass_spring_damper() {
    let mut sys = mass_spring_damper();
    refused(
        &mut sys,
        |s| s.set_constant("dampng", 2.0),
        "there is no constant 'dampng' to set (did you mean 'damping'?); the constants are: mass, damping, stiffness; to add a new one, use add_constant",
    );
    refused(
        &mut sys,
        |s| s.set_coordinate("positon", 0.1),
        &format!("there is no coordinate 'positon' to set (did you mean 'position'?); the coordinates are: position; {ADD_COORD}"),
    );
    refused(
        &mut sys,
        |s| s.set_speed("velocty", 0.1),
        &format!("there is no speed 'velocty' to set (did you mean 'velocity'?); the speeds are: velocity; {ADD_COORD}"),
    );
}

#[test]
fn typos_on_builtin_four_story_building() {
    let mut sys = four_story_building();
    refused(
        &mut sys,
        |s| s.set_constant("M1", 1.0),
        "there is no constant 'M1' to set (did you mean 'm1'?); the constants are: m1, m2, m3, m4, k1, k2, k3, k4; to add a new one, use add_constant",
    );
    refused(
        &mut sys,
        |s| s.set_coordinate("X1", 0.1),
        &format!("there is no coordinate 'X1' to set (did you mean 'x1'?); the coordinates are: x1, x2, x3, x4; {ADD_COORD}"),
    );
    refused(
        &mut sys,
        |s| s.set_speed("V2", 0.1),
        &format!("there is no speed 'V2' to set (did you mean 'v2'?); the speeds are: v1, v2, v3, v4; {ADD_COORD}"),
    );
    // No close name: the did-you-mean part is left out.
    refused(
        &mut sys,
        |s| s.set_speed("velocity", 0.1),
        &format!(
            "there is no speed 'velocity' to set; the speeds are: v1, v2, v3, v4; {ADD_COORD}"
        ),
    );
}

#[test]
fn typos_on_builtin_clock_pendulum() {
    let mut sys = nonlinear_clock_pendulum();
    refused(
        &mut sys,
        |s| s.set_constant("bob_mas", 1.0),
        "there is no constant 'bob_mas' to set (did you mean 'bob_mass'?); the constants are: bob_mass, bob_radius, rod_mass, rod_length, coeff_of_friction, joint_friction_radius, joint_clamp_force, acc_due_to_gravity; to add a new one, use add_constant",
    );
    refused(
        &mut sys,
        |s| s.set_coordinate("angel", 0.1),
        &format!("there is no coordinate 'angel' to set (did you mean 'angle'?); the coordinates are: angle; {ADD_COORD}"),
    );
    refused(
        &mut sys,
        |s| s.set_speed("angle_vl", 0.1),
        &format!("there is no speed 'angle_vl' to set (did you mean 'angle_vel'?); the speeds are: angle_vel; {ADD_COORD}"),
    );
}

fn hand_built_single() -> SingleDoFLinearSystem {
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("m", 1.0).unwrap();
    sys.add_constant("zeta", 0.1).unwrap();
    sys.add_constant("fn", 1.0).unwrap();
    sys.add_coordinate_with_speed("x", 1.0, "v", 0.0).unwrap();
    sys.set_canonical_coefficients(by_name(["m", "fn", "zeta"], |[m, f, zeta]| {
        let wn = 2.0 * PI * f;
        (m, 2.0 * zeta * wn * m, m * wn * wn)
    }))
    .unwrap();
    sys
}

#[test]
fn typos_on_hand_built_single_dof_linear() {
    let mut sys = hand_built_single();
    refused(
        &mut sys,
        |s| s.set_constant("zeat", 0.2),
        "there is no constant 'zeat' to set (did you mean 'zeta'?); the constants are: m, zeta, fn; to add a new one, use add_constant",
    );
    refused(
        &mut sys,
        |s| s.set_coordinate("X", 0.2),
        &format!("there is no coordinate 'X' to set (did you mean 'x'?); the coordinates are: x; {ADD_COORD}"),
    );
    refused(
        &mut sys,
        |s| s.set_speed("V", 0.2),
        &format!(
            "there is no speed 'V' to set (did you mean 'v'?); the speeds are: v; {ADD_COORD}"
        ),
    );
    // The old habit of adding with set_constant, on an empty system: "none".
    let mut empty = SingleDoFLinearSystem::new();
    refused(
        &mut empty,
        |s| s.set_constant("m", 1.0),
        "there is no constant 'm' to set; the constants are: none; to add a new one, use add_constant",
    );
    refused(
        &mut empty,
        |s| s.set_coordinate("x", 1.0),
        &format!("there is no coordinate 'x' to set; the coordinates are: none; {ADD_COORD}"),
    );
    refused(
        &mut empty,
        |s| s.set_speed("v", 1.0),
        &format!("there is no speed 'v' to set; the speeds are: none; {ADD_COORD}"),
    );
}

fn double_pendulum() -> MultiDoFNonLinearSystem {
    let mut sys = MultiDoFNonLinearSystem::new();
    for (name, value) in [("g", 9.81), ("l1", 1.0), ("l2", 0.5)] {
        sys.add_constant(name, value).unwrap();
    }
    sys.add_coordinate_with_speed("theta1", 0.1, "omega1", 0.0)
        .unwrap();
    sys.add_coordinate_with_speed("theta2", -0.1, "omega2", 0.0)
        .unwrap();
    // Two uncoupled pendulums, enough for names.
    sys.set_equations(by_name(
        ["g", "l1", "l2", "theta1", "theta2", "omega1", "omega2"],
        |[g, l1, l2, a, b, wa, wb]| [wa, wb, -g / l1 * a.sin(), -g / l2 * b.sin()],
    ))
    .unwrap();
    sys
}

#[test]
fn typos_on_hand_built_multi_dof_nonlinear() {
    let mut sys = double_pendulum();
    refused(
        &mut sys,
        |s| s.set_constant("L1", 2.0),
        "there is no constant 'L1' to set (did you mean 'l1'?); the constants are: g, l1, l2; to add a new one, use add_constant",
    );
    refused(
        &mut sys,
        |s| s.set_coordinate("teta1", 0.2),
        &format!("there is no coordinate 'teta1' to set (did you mean 'theta1'?); the coordinates are: theta1, theta2; {ADD_COORD}"),
    );
    refused(
        &mut sys,
        |s| s.set_speed("omgea2", 0.2),
        &format!("there is no speed 'omgea2' to set (did you mean 'omega2'?); the speeds are: omega1, omega2; {ADD_COORD}"),
    );
    // It still runs.
    assert_eq!(sys.free_response(Sampling::until(0.1)).unwrap().len(), 11);
}

fn derived_pendulum() -> resonance::derived::LagrangianSystem {
    use resonance::sym::{Lagrange, Scope};
    let mut s = Scope::new();
    s.constants(["m", "g", "l"]).unwrap();
    s.coordinate_with_speed("theta", "omega").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy("m*l^2*omega^2/2")
        .unwrap()
        .potential_energy("-m*g*l*cos(theta)")
        .unwrap();
    resonance::derived::LagrangianSystem::new(
        lm.equations_of_motion().unwrap(),
        &[("m", 1.0), ("g", 9.81), ("l", 1.0)],
    )
    .unwrap()
}

#[test]
fn typos_on_derived_lagrangian_system() {
    let mut sys = derived_pendulum();
    sys.set_coordinate("theta", 0.1).unwrap();
    refused(
        &mut sys,
        |s| s.set_constant("G", 9.8),
        "there is no constant 'G' to set (did you mean 'g'?); the constants are: m, g, l; to add a new one, use add_constant",
    );
    refused(
        &mut sys,
        |s| s.set_coordinate("thetta", 0.2),
        &format!("there is no coordinate 'thetta' to set (did you mean 'theta'?); the coordinates are: theta; {ADD_COORD}"),
    );
    refused(
        &mut sys,
        |s| s.set_speed("omega1", 0.2),
        &format!("there is no speed 'omega1' to set (did you mean 'omega'?); the speeds are: omega; {ADD_COORD}"),
    );
    assert_eq!(sys.coordinate("theta").unwrap(), 0.1);
    assert_eq!(
        sys.free_response(Sampling::until(0.1))
            .unwrap()
            .column_names(),
        ["theta", "theta_acc", "omega"]
    );
}

#[test]
fn name_taken_second_coordinate_and_setter_group() {
    let mut msd = mass_spring_damper();
    refused(
        &mut msd,
        |s| s.add_constant("mass", 2.0),
        "'mass' is already a constant: names must be unique across constants, coordinates, speeds and measurements; choose another name, or remove the constant first",
    );
    refused(
        &mut msd,
        |s| s.add_constant("velocity", 2.0),
        "'velocity' is already a speed: names must be unique across constants, coordinates, speeds and measurements; choose another name, or remove the speed first",
    );
    let mut hand = hand_built_single();
    hand.add_constant("c", 1.0).unwrap();
    refused(
        &mut hand,
        |s| s.add_constant("c", 2.0),
        "'c' is already a constant: names must be unique across constants, coordinates, speeds and measurements; choose another name, or remove the constant first",
    );
    refused(
        &mut msd,
        |s| s.add_coordinate_with_speed("x2", 0.0, "v2", 0.0),
        "this single degree of freedom system already has the coordinate 'position'; it can have only one, so remove 'position' before adding 'x2', or use a multi-DoF system (MultiDoFLinearSystem or MultiDoFNonLinearSystem)",
    );
    let mut clock = nonlinear_clock_pendulum();
    refused(
        &mut clock,
        |s| s.add_coordinate_with_speed("x2", 0.0, "v2", 0.0),
        "this single degree of freedom system already has the coordinate 'angle'; it can have only one, so remove 'angle' before adding 'x2', or use a multi-DoF system (MultiDoFLinearSystem or MultiDoFNonLinearSystem)",
    );
    // The speed of a new coordinate is checked before anything is added.
    let mut building = four_story_building();
    refused(
        &mut building,
        |s| s.add_coordinate_with_speed("x5", 0.0, "m1", 0.0),
        "'m1' is already a constant: names must be unique across constants, coordinates, speeds and measurements; choose another name, or remove the constant first",
    );
    refused(
        &mut msd,
        |s| s.set_constant("position", 1.0),
        "'position' is a coordinate, not a constant; change it with set_coordinate",
    );
    refused(
        &mut msd,
        |s| s.set_speed("mass", 1.0),
        "'mass' is a constant, not a speed; change it with set_constant",
    );
    refused(
        &mut msd,
        |s| s.set_coordinate("velocity", 1.0),
        "'velocity' is a speed, not a coordinate; change it with set_speed",
    );
    refused(
        &mut clock,
        |s| s.set_constant("total_energy", 1.0),
        "'total_energy' is a measurement, not a constant; change it with the constants, coordinates and speeds it reads (a measurement is computed)",
    );
    // A value that is not finite is refused too, and changes nothing.
    refused(
        &mut msd,
        |s| s.set_constant("mass", f64::NAN),
        "constant 'mass' is NaN, but it must be a finite number; check for a division by zero or an overflow",
    );
}

#[test]
fn removals() {
    let mut msd = mass_spring_damper();
    refused(
        &mut msd,
        |s| s.remove("velocity"),
        "the speed 'velocity' belongs to the coordinate 'position' and cannot be removed alone; remove 'position', which removes both",
    );
    refused(
        &mut msd,
        |s| s.remove("mass"),
        "'mass' cannot be removed: the canonical coefficients function reads it; remove or replace that first",
    );
    refused(
        &mut msd,
        |s| s.remove("position"),
        "'position' cannot be removed: the configuration drawing function reads it; remove or replace that first",
    );
    let mut clock = nonlinear_clock_pendulum();
    refused(
        &mut clock,
        |s| s.remove("bob_mass"),
        "'bob_mass' cannot be removed: the measurement 'kinetic_energy' reads it; remove or replace that first",
    );
    let mut pendulum = double_pendulum();
    refused(
        &mut pendulum,
        |s| s.remove("l2"),
        "'l2' cannot be removed: the equations of motion reads it; remove or replace that first",
    );

    // Removing an unbound coordinate removes its speed too; a later response works.
    let mut sys = hand_built_single();
    sys.remove("x").unwrap();
    assert!(sys.states().is_empty());
    assert!(sys.speed("v").is_err());
    assert!(matches!(sys.free_response(1.0), Err(Error::NoCoordinates)));
    sys.add_coordinate_with_speed("y", 0.5, "w", 0.0).unwrap();
    let t = sys.free_response(1.0).unwrap();
    assert_eq!(t.column_names(), ["y", "y_acc", "w"]);
    assert_eq!(t.column("y").unwrap()[0], 0.5);

    // Multi-DoF: a third coordinate breaks the 2x2 matrices; removing it repairs them.
    let mut floors = two_floors();
    let before = floors.free_response(1.0).unwrap();
    floors
        .add_coordinate_with_speed("z", 1.0, "vz", 0.0)
        .unwrap();
    assert!(floors.free_response(1.0).is_err());
    floors.remove("z").unwrap();
    assert_eq!(
        floors.model().parameters().count(resonance::Group::Speed),
        2
    );
    assert_eq!(*floors.free_response(1.0).unwrap(), *before);
    // A constant nobody reads can go (and one the coefficients read cannot).
    let mut hand = hand_built_single();
    let period = hand.period().unwrap();
    hand.add_constant("unused", 3.0).unwrap();
    assert!(matches!(hand.remove("m"), Err(Error::InUse { .. })));
    hand.remove("unused").unwrap();
    assert!(hand.constant("unused").is_err());
    assert_eq!(hand.period().unwrap(), period);
}

#[test]
fn removing_a_constant_before_bound_ones_keeps_the_binding_by_name() {
    // "a" sits before the constants the coefficients read; removing it moves their slots.
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("a", 7.0).unwrap();
    sys.add_constant("m", 1.0).unwrap();
    sys.add_constant("k", 100.0).unwrap();
    sys.add_coordinate_with_speed("x", 1.0, "v", 0.0).unwrap();
    sys.set_canonical_coefficients(by_name(["m", "k"], |[m, k]| (m, 0.0, k)))
        .unwrap();
    sys.add_measurement("spring", by_name(["k", "x"], |[k, x]| k * x))
        .unwrap();
    sys.remove("a").unwrap();
    assert_eq!(
        sys.canonical_coefficients().unwrap().as_tuple(),
        (1.0, 0.0, 100.0)
    );
    assert_eq!(sys.measurement("spring").unwrap(), 100.0);
    assert_eq!(sys.period().unwrap(), 0.6283185307179586);
}

// ---------------------------------------------------------------------------------------
// 4. Robustness of the model.
// ---------------------------------------------------------------------------------------

#[test]
fn clear_forcing_then_forced_response_is_no_forcing() {
    let mut building = four_story_building();
    building
        .add_forcing(
            "x4",
            Sine {
                amplitude: 100.0,
                frequency: 2.0,
            }
            .into(),
        )
        .unwrap();
    building.add_forcing("x1", Forcing::step(1.0, 0.0)).unwrap();
    assert_eq!(building.forcing().len(), 2);
    building.forced_response(1.0).unwrap();
    building.clear_forcing();
    assert!(building.forcing().is_empty());
    let before = building.to_string();
    assert_eq!(
        building.forced_response(1.0).unwrap_err().to_string(),
        "forced_response needs a forcing, and none is attached; attach one with add_forcing (for example `sys.add_forcing(\"x1\", Sine { amplitude: 1.0, frequency: 2.0 }.into())`), or call free_response for the unforced motion"
    );
    assert_eq!(building.to_string(), before);
}

#[test]
fn a_clone_is_independent() {
    let mut original = mass_spring_damper();
    original.set_constant("damping", 0.5).unwrap();
    original.set_coordinate("position", 0.1).unwrap();
    let before = original.free_response(2.0).unwrap();
    let period = original.period().unwrap();
    let mut copy = original.clone();
    copy.set_constant("stiffness", 400.0).unwrap();
    copy.set_constant("mass", 4.0).unwrap();
    copy.set_coordinate("position", 1.0).unwrap();
    copy.add_constant("extra", 1.0).unwrap();
    copy.add_forcing("position", Forcing::step(1.0, 0.0))
        .unwrap();
    copy.forced_response(1.0).unwrap();
    assert_eq!(original.constant("stiffness").unwrap(), 100.0);
    assert!(original.constant("extra").is_err());
    assert!(original.forcing().is_empty());
    assert_eq!(original.period().unwrap(), period);
    assert_eq!(*original.free_response(2.0).unwrap(), *before);
    // And the copy has what it was given.
    assert_eq!(
        copy.canonical_coefficients().unwrap().as_tuple(),
        (4.0, 0.5, 400.0)
    );
    let wd = (400.0f64 / 4.0 - (0.5f64 / 8.0).powi(2)).sqrt();
    assert_eq!(copy.period().unwrap(), 2.0 * PI / wd);
}

#[test]
fn set_after_attach_changes_the_next_response() {
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("m", 2.0).unwrap();
    sys.add_constant("c", 0.4).unwrap();
    sys.add_constant("k", 50.0).unwrap();
    sys.add_coordinate_with_speed("x", 1.0, "v", 0.0).unwrap();
    sys.set_canonical_coefficients(by_name(["m", "c", "k"], |[m, c, k]| (m, c, k)))
        .unwrap();
    let formula = |m: f64, c: f64, k: f64| 2.0 * PI / (k / m - (c / (2.0 * m)).powi(2)).sqrt();
    assert_eq!(sys.period().unwrap(), formula(2.0, 0.4, 50.0));
    sys.set_constant("k", 250.0).unwrap();
    assert_eq!(sys.period().unwrap(), formula(2.0, 0.4, 250.0));
    sys.set_constant("m", 0.5).unwrap();
    sys.set_constant("c", 1.0).unwrap();
    assert_eq!(sys.period().unwrap(), formula(0.5, 1.0, 250.0));
    // The next free response uses the new constants: x(T) = x0 e^{-zeta wn T}.
    let (m, c, k) = (0.5, 1.0, 250.0);
    let period = formula(m, c, k);
    let t = sys
        .free_response(Sampling::until(period).at_rate(1000.0 / period))
        .unwrap();
    let x = t.column("x").unwrap();
    close(
        x[x.len() - 1],
        (-c / (2.0 * m) * period).exp(),
        1e-12,
        "x after one period",
    );
    // Re-attaching replaces the coefficients.
    sys.set_canonical_coefficients(by_name(["k"], |[k]| (1.0, 0.0, k)))
        .unwrap();
    assert_eq!(sys.period().unwrap(), 2.0 * PI / 250f64.sqrt());
}

#[test]
fn model_slots_round_trip_and_errors() {
    let mut model = Model::single_dof_linear("Spring");
    model.add_constant("k", 100.0).unwrap();
    model.add_constant("m", 1.0).unwrap();
    model.add_coordinate_with_speed("x", 0.1, "v", 0.0).unwrap();
    model
        .add_measurement("spring", by_name(["k", "x"], |[k, x]| -k * x))
        .unwrap();
    let k = model.slot("k").unwrap();
    assert_eq!(k, Slot::Constant(0));
    assert_eq!(model.slot("m").unwrap(), Slot::Constant(1));
    assert_eq!(model.slot("x").unwrap(), Slot::Coordinate(0));
    assert_eq!(model.slot("v").unwrap(), Slot::Speed(0));
    assert_eq!(model.slot("spring").unwrap(), Slot::Measurement(0));
    assert_eq!(model.slot("time").unwrap(), Slot::Time);
    model.set_value(k, 250.0).unwrap();
    assert_eq!(model.value(k).unwrap(), 250.0);
    assert_eq!(model.parameters().constant("k").unwrap(), 250.0);
    let x = model.slot("x").unwrap();
    model.set_value(x, -0.2).unwrap();
    assert_eq!(model.value(Slot::Measurement(0)).unwrap(), 50.0);
    assert_eq!(*model.states(), [("x", -0.2), ("v", 0.0)]);

    let text = |r: Result<f64, Error>| r.unwrap_err().to_string();
    assert_eq!(
        model.slot("sprign").unwrap_err().to_string(),
        "unknown name 'sprign' in Model::slot (did you mean 'spring'?); the system has: k, m, x, v, spring, time"
    );
    assert_eq!(
        text(model.value(Slot::Constant(2))),
        "the model has no constant at position 2 (it has 2); slots come from Model::slot and stay valid until a name is removed"
    );
    assert_eq!(
        text(model.value(Slot::Measurement(3))),
        "the model has no measurement at position 3 (it has 1); slots come from Model::slot and stay valid until a name is removed"
    );
    let before = model.to_string();
    assert_eq!(
        model.set_value(Slot::Speed(1), 1.0).unwrap_err().to_string(),
        "the model has no speed at position 1 (it has 1); slots come from Model::slot and stay valid until a name is removed"
    );
    assert_eq!(
        model.set_value(Slot::Measurement(0), 1.0).unwrap_err().to_string(),
        "a measurement cannot be set: it is computed (a measurement from its function, time by the simulation)"
    );
    assert_eq!(
        model.set_value(Slot::Time, 1.0).unwrap_err().to_string(),
        "time cannot be set: it is computed (a measurement from its function, time by the simulation)"
    );
    assert_eq!(
        model.set_value(k, f64::INFINITY).unwrap_err().to_string(),
        "constant 'k' is inf, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert_eq!(model.to_string(), before);
    assert_eq!(
        model.value(Slot::Time).unwrap(),
        0.0,
        "values are at time 0, as measurements are"
    );
}

#[test]
fn states_are_read_only_values() {
    let mut msd = mass_spring_damper();
    assert_eq!(*msd.states(), [("position", 0.0), ("velocity", 0.0)]);
    msd.set_coordinate("position", 0.1).unwrap();
    msd.set_speed("velocity", -0.2).unwrap();
    assert_eq!(*msd.states(), [("position", 0.1), ("velocity", -0.2)]);
    assert_eq!(msd.states().len(), 2);
    let building = four_story_building();
    let names: Vec<&str> = building.states().iter().map(|(n, _)| *n).collect();
    assert_eq!(names, ["x1", "x2", "x3", "x4", "v1", "v2", "v3", "v4"]);
    let values: Vec<f64> = building.states().iter().map(|(_, v)| *v).collect();
    assert_eq!(values, [0.001, 0.010, 0.020, 0.025, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(building.states(), building.model().states());
}

#[test]
fn binding_is_by_name_not_by_position() {
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("mass", 1.0).unwrap();
    sys.add_constant("damping", 0.0).unwrap();
    sys.add_constant("stiffness", 100.0).unwrap();
    sys.add_coordinate_with_speed("x", 1.0, "v", 0.0).unwrap();
    sys.set_canonical_coefficients(by_name(["stiffness", "mass", "damping"], |[k, m, c]| {
        (m, c, k)
    }))
    .unwrap();
    assert_eq!(sys.period().unwrap(), 0.6283185307179586);
    assert_eq!(
        sys.canonical_coefficients().unwrap(),
        CanonicalCoefficients {
            mass: 1.0,
            damping: 0.0,
            stiffness: 100.0
        }
    );
    // A measurement bound by name too.
    sys.add_measurement(
        "omega_n",
        by_name(["stiffness", "mass"], |[k, m]| (k / m).sqrt()),
    )
    .unwrap();
    assert_eq!(sys.measurement("omega_n").unwrap(), 10.0);
}

/// Names of the wrong group, a speed named like its coordinate, a bad search time and a
/// wrong-length equilibrium each say what was wrong and what to call instead.
#[test]
fn wrong_kinds_of_names_and_arguments_say_what_to_do() {
    let msd = mass_spring_damper();
    assert_eq!(
        msd.constant("position").unwrap_err().to_string(),
        "'position' is a coordinate, not a constant; read it with coordinate()"
    );
    assert_eq!(
        msd.measurement("mass").unwrap_err().to_string(),
        "'mass' is a constant, not a measurement; read it with constant()"
    );
    let mut building = four_story_building();
    assert_eq!(
        building
            .add_forcing("v1", Forcing::step(1.0, 0.0))
            .unwrap_err()
            .to_string(),
        "'v1' is a speed, but add_forcing needs a coordinate (a forcing pushes on a coordinate)"
    );
    let mut sys = MultiDoFNonLinearSystem::new();
    assert_eq!(
        sys.add_coordinate_with_speed("y", 0.0, "y", 0.0)
            .unwrap_err()
            .to_string(),
        "the coordinate and its speed are both called 'y'; give the speed a name of its own (for example 'y_dot')"
    );
    let mut pendulum = SingleDoFNonLinearSystem::new();
    pendulum.add_constant("g", 9.81).unwrap();
    pendulum
        .add_coordinate_with_speed("theta", 0.1, "omega", 0.0)
        .unwrap();
    pendulum
        .set_equations(by_name(["g", "theta", "omega"], |[g, theta, omega]| {
            [omega, -g * theta.sin()]
        }))
        .unwrap();
    for longest in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        assert_eq!(
            pendulum.period(longest).unwrap_err().to_string(),
            format!("the argument `longest` is {longest} s, but it must be a positive, finite number of seconds (how long to search for three turning points)")
        );
    }
    assert_eq!(
        pendulum.linearize(&[0.0, 0.0]).unwrap_err().to_string(),
        "the equilibrium given to linearize has 2 values, but it needs 1: one per coordinate, in the system's order"
    );
}
