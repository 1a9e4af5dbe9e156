//! Nonlinear systems: accuracy against closed forms, declared switching, linearization,
//! state hygiene and error messages.

use resonance::nonlinear::{Equations, Method, Solver};
use resonance::prelude::*;
use resonance::systems::{nonlinear_ball_channel_pendulum, nonlinear_clock_pendulum};

use resonance::nonlinear::DualNum;

type R = Result<(), Error>;

/// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
fn elliptic_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0_f64, (1.0 - k * k).sqrt());
    for _ in 0..40 {
        let (an, bn) = ((a + b) / 2.0, (a * b).sqrt());
        a = an;
        b = bn;
    }
    PI / (2.0 * a)
}

fn pendulum(theta0: f64) -> Result<SingleDoFNonLinearSystem, Error> {
    let mut sys = SingleDoFNonLinearSystem::new();
    sys.add_constant("m", 1.0)?;
    sys.add_constant("g", 9.81)?;
    sys.add_constant("l", 1.0)?;
    sys.add_coordinate_with_speed("theta", theta0, "omega", 0.0)?;
    sys.set_equations(by_name(
        ["g", "l", "theta", "omega"],
        |[g, l, theta, omega]| [omega, -g / l * theta.sin()],
    ))?;
    Ok(sys)
}

#[test]
fn pendulum_period_matches_the_elliptic_integral() -> R {
    let wn = 9.81_f64.sqrt();
    for degrees in [10.0_f64, 90.0, 170.0] {
        let theta0 = degrees.to_radians();
        let exact = 4.0 * elliptic_k((theta0 / 2.0).sin()) / wn;
        let mut sys = pendulum(theta0)?;
        // omega returns to zero from above once per period (at the release side).
        sys.add_event(
            "back",
            by_name(["omega"], |[w]| w),
            Crossing::Falling,
            EventAction::record(),
        )?;
        sys.free_response(Sampling::until(1.2 * exact).at_rate(10.0))?;
        let period = sys.events()[0].time;
        assert!(
            ((period - exact) / exact).abs() < 1e-8,
            "{degrees} deg: {period} vs {exact}"
        );
    }
    Ok(())
}

#[test]
fn undamped_pendulum_conserves_energy_for_1000_s() -> R {
    let mut sys = pendulum(1.0)?;
    sys.add_measurement(
        "E",
        by_name(
            ["m", "g", "l", "theta", "omega"],
            |[m, g, l, theta, omega]| {
                m * l * l * omega * omega / 2.0 + m * g * l * (1.0 - theta.cos())
            },
        ),
    )?;
    let t = sys.free_response(Sampling::until(1000.0).at_rate(1.0))?;
    let e = t.column("E")?;
    let drift = e
        .iter()
        .map(|v| ((v - e[0]) / e[0]).abs())
        .fold(0.0, f64::max);
    assert!(drift < 1e-8, "relative energy drift {drift}");
    assert!(drift > 0.0); // a real integration, not a copy of the start
    Ok(())
}

/// x'' = -(k x + F sign(v)) / m with m = 1, k = (2 pi)^2 (period 1 s), F = 1, x0 = 0.5.
fn coulomb_oscillator() -> Result<SingleDoFNonLinearSystem, Error> {
    let mut sys = SingleDoFNonLinearSystem::new();
    sys.add_constant("m", 1.0)?;
    sys.add_constant("k", 4.0 * PI * PI)?;
    sys.add_constant("F", 1.0)?;
    sys.add_coordinate_with_speed("x", 0.5, "v", 0.0)?;
    sys.set_mass_matrix_equations(by_name(["m", "k", "x"], |[m, k, x]| ([[m]], [-k * x])))?;
    sys.add_coulomb_friction("v", by_name(["F"], |[f]| f))?;
    Ok(sys)
}

/// The exact piecewise solution: half cycles of length T/2 about +-F/k, the amplitude
/// dropping by 2F/k each, until the spring no longer beats the friction.
fn coulomb_exact(t: f64, x0: f64, k: f64, f: f64) -> (f64, f64) {
    let (w, d) = (k.sqrt(), f / k);
    let half = PI / w;
    let (mut start, mut x) = (0.0, x0);
    loop {
        if x.abs() <= d {
            return (x, start); // stuck from `start` on
        }
        let center = d * x.signum(); // moving towards the other side
        let end = start + half;
        if t <= end {
            return (center + (x - center) * (w * (t - start)).cos(), f64::NAN);
        }
        x = 2.0 * center - x;
        start = end;
    }
}

#[test]
fn coulomb_oscillator_matches_its_piecewise_solution() -> R {
    let mut sys = coulomb_oscillator()?;
    let t = sys.free_response(10.0)?;
    let k = 4.0 * PI * PI;
    let x = t.column("x")?;
    let mut worst = 0.0_f64;
    for (i, &ti) in t.time().iter().enumerate() {
        let (exact, _) = coulomb_exact(ti, 0.5, k, 1.0);
        worst = worst.max((x[i] - exact).abs());
    }
    assert!(worst < 1e-6, "largest position error {worst}");
    // Ten half cycles: 0.5 -> -0.449 -> ... -> -0.0066, within F/k = 0.0253.
    let (rest, stop) = coulomb_exact(100.0, 0.5, k, 1.0);
    assert!((stop - 5.0).abs() < 1e-12 && (rest + 0.006_605_8).abs() < 1e-6);
    let names: Vec<&str> = sys.events().iter().map(|e| e.name.as_str()).collect();
    assert_eq!(names[..9], ["v reverses"; 9]);
    assert_eq!(names[9..], ["v sticks"]);
    for (n, event) in sys.events().iter().enumerate() {
        assert!(
            (event.time - 0.5 * (n + 1) as f64).abs() < 1e-9,
            "{event:?}"
        );
    }
    let last = &sys.events()[9];
    assert!((last.time - stop).abs() < 1e-6, "stop at {}", last.time);
    assert!((x[1000] - rest).abs() < 1e-6);
    assert_eq!(t.column("v")?[900], 0.0); // exactly at rest, no chatter
    assert_eq!(t.column("x_acc")?[900], 0.0);
    let stats = sys.run_stats().expect("it ran");
    assert!(stats.evaluations < 10_000, "{stats:?}");
    Ok(())
}

#[test]
fn static_friction_holds_until_the_force_exceeds_it() -> R {
    // A block pulled by a force growing as a t, static level 2, kinetic level 1:
    // it breaks away at t = 2 / a and then accelerates with (a t - 1) / m.
    let mut sys = SingleDoFNonLinearSystem::new();
    sys.add_constant("m", 2.0)?;
    sys.add_constant("a", 4.0)?;
    sys.add_coordinate_with_speed("x", 0.0, "v", 0.0)?;
    sys.set_mass_matrix_equations(by_name(["m", "a", "time"], |[m, a, t]| ([[m]], [a * t])))?;
    sys.add_stick_slip_friction("v", by_name([], |[]| (1.0, 2.0)))?;
    let t = sys.free_response(Sampling::until(1.0).at_rate(10.0))?;
    assert_eq!(sys.events()[0].name, "v slips");
    assert!((sys.events()[0].time - 0.5).abs() < 1e-12);
    // v(t) = integral from 0.5 to t of (4 s - 1) / 2 ds = t^2 - t / 2, x likewise.
    let v_exact = |t: f64| t * t - t / 2.0;
    let x_exact = |t: f64| t.powi(3) / 3.0 - t * t / 4.0 + 1.0 / 48.0;
    for (i, &ti) in t.time().iter().enumerate() {
        let (v, x) = if ti <= 0.5 {
            (0.0, 0.0)
        } else {
            (v_exact(ti), x_exact(ti))
        };
        assert!(
            (t.column("v")?[i] - v).abs() < 1e-10,
            "v at {ti}: {} vs {v}",
            t.column("v")?[i]
        );
        assert!((t.column("x")?[i] - x).abs() < 1e-10, "x at {ti}");
    }
    Ok(())
}

#[test]
fn bouncing_ball_matches_the_closed_form_impact_times() -> R {
    let (g, h, e) = (9.81, 1.0, 0.8);
    let mut ball = SingleDoFNonLinearSystem::new();
    ball.add_constant("g", g)?;
    ball.add_coordinate_with_speed("y", h, "v", 0.0)?;
    ball.set_equations(by_name(["v", "g"], |[v, g]| [v, -g]))?;
    ball.add_event(
        "bounce",
        by_name(["y"], |[y]| y),
        Crossing::Falling,
        EventAction::reflect("v", e),
    )?;
    let t = ball.free_response(3.9)?;
    // t1 = sqrt(2h/g); each flight after bounce k lasts 2 e^k v1 / g.
    let v1 = (2.0 * g * h).sqrt();
    let mut expected = vec![(2.0 * h / g).sqrt()];
    for k in 1..ball.events().len() {
        let last = expected[k - 1];
        expected.push(last + 2.0 * e.powi(k as i32) * v1 / g);
    }
    assert!(ball.events().len() >= 14, "{}", ball.events().len());
    for (event, exact) in ball.events().iter().zip(&expected) {
        assert!(
            (event.time - exact).abs() < 1e-9,
            "{} vs {exact}",
            event.time
        );
    }
    assert!(t.column("y")?.iter().all(|&y| y > -1e-9));
    Ok(())
}

#[test]
fn stop_and_jump_actions() -> R {
    // Falling from 1 m, stop on reaching 0.5 m: the trajectory ends before t = sqrt(1/g).
    let mut ball = SingleDoFNonLinearSystem::new();
    ball.add_constant("g", 9.81)?;
    ball.add_constant("floor", 0.5)?;
    ball.add_coordinate_with_speed("y", 1.0, "v", 0.0)?;
    ball.set_equations(by_name(["v", "g"], |[v, g]| [v, -g]))?;
    ball.add_event(
        "halfway",
        by_name(["y", "floor"], |[y, f]| y - f),
        Crossing::Falling,
        EventAction::stop(),
    )?;
    let t = ball.free_response(2.0)?;
    let t_stop = (1.0 / 9.81_f64).sqrt();
    assert!((ball.events()[0].time - t_stop).abs() < 1e-12);
    assert_eq!(t.len(), (t_stop * 100.0).ceil() as usize);
    // A jump that resets the height: every time y reaches 0 it is put back to 1 at rest.
    let mut reset = SingleDoFNonLinearSystem::new();
    reset.add_constant("g", 9.81)?;
    reset.add_coordinate_with_speed("y", 1.0, "v", 0.0)?;
    reset.set_equations(by_name(["v", "g"], |[v, g]| [v, -g]))?;
    reset.add_event(
        "reset",
        by_name(["y"], |[y]| y),
        Crossing::Falling,
        EventAction::jump(["y", "v"], by_name([], |[]| [1.0, 0.0])),
    )?;
    reset.free_response(2.0)?;
    let fall = (2.0 / 9.81_f64).sqrt();
    let times: Vec<f64> = reset.events().iter().map(|e| e.time).collect();
    assert_eq!(times.len(), 4);
    for (k, time) in times.iter().enumerate() {
        assert!((time - (k + 1) as f64 * fall).abs() < 1e-11);
    }
    // A switch of a constant for the rest of the run, leaving the system's own value.
    let mut switched = SingleDoFNonLinearSystem::new();
    switched.add_constant("g", 9.81)?;
    switched.add_coordinate_with_speed("y", 0.0, "v", 0.0)?;
    switched.set_equations(by_name(["v", "g"], |[v, g]| [v, -g]))?;
    switched.add_event(
        "weightless",
        by_name(["time"], |[t]| t - 1.0),
        Crossing::Rising,
        EventAction::switch("g", 0.0),
    )?;
    let t = switched.free_response(2.0)?;
    assert!((t.column("v")?[200] + 9.81).abs() < 1e-9);
    assert!((t.column("y")?[200] - (-9.81 / 2.0 - 9.81)).abs() < 1e-9);
    assert_eq!(switched.constant("g")?, 9.81);
    Ok(())
}

#[test]
fn time_dependent_forcing_is_evaluated_at_the_right_time() -> R {
    for method in [Method::Rk4, Method::Dop853, Method::Dopri5, Method::Radau5] {
        let mut sys = SingleDoFNonLinearSystem::new();
        sys.add_coordinate_with_speed("x", 0.0, "v", 0.0)?;
        sys.set_equations(by_name(["v", "time"], |[v, t]| [v, t]))?;
        sys.set_solver(Solver::new(method))?;
        let t = sys.free_response(1.0)?;
        let (x, v) = (t.column("x")?[100], t.column("v")?[100]);
        assert!((x - 1.0 / 6.0).abs() < 1e-9, "{method}: x(1) = {x}");
        assert!((v - 0.5).abs() < 1e-9, "{method}: v(1) = {v}");
        assert!((t.column("x_acc")?[50] - 0.5).abs() < 1e-15);
    }
    Ok(())
}

#[test]
fn methods_agree_on_the_pendulum_and_rk4_converges_at_fourth_order() -> R {
    let reference = pendulum(1.0)?.free_response(2.0)?;
    let x_ref = reference.column("theta")?[200];
    let rk4_error = |substeps: usize| -> Result<f64, Error> {
        let mut sys = pendulum(1.0)?;
        sys.set_solver(Solver::new(Method::Rk4).rk4_substeps(substeps))?;
        Ok((sys.free_response(2.0)?.column("theta")?[200] - x_ref).abs())
    };
    let (coarse, fine) = (rk4_error(1)?, rk4_error(2)?);
    let ratio = coarse / fine;
    assert!((14.0..18.0).contains(&ratio), "error ratio {ratio}");
    let mut radau = pendulum(1.0)?;
    radau.set_solver(Solver::new(Method::Radau5))?;
    let x = radau.free_response(2.0)?.column("theta")?[200];
    assert!((x - x_ref).abs() < 1e-7, "radau5 {x} vs {x_ref}");
    Ok(())
}

#[test]
fn mass_matrix_form_equals_the_explicit_form() -> R {
    let mut explicit = nonlinear_ball_channel_pendulum();
    let mass = explicit.free_response(2.0)?;
    // The same equations solved for the accelerations by hand (Cramer's rule).
    explicit.set_equations(by_name(
        ["mp", "mb", "r", "l", "g", "theta", "phi", "alpha", "beta"],
        |[mp, mb, r, l, g, th, ph, al, be]| {
            let (a, b, c, d) = (
                mp * l * l + mb * r * r,
                -mb * r * r * ph.cos(),
                -mb * r * r * ph.cos(),
                mb * r * r,
            );
            let f1 = -(mb * r * r * ph.sin() * be * be
                + g * l * mp * th.sin()
                + g * mb * r * (th + ph).sin()
                - g * mb * r * th.sin());
            let f2 = -(g * mb * r * (th + ph).sin());
            let det = a * d - b * c;
            [al, be, (f1 * d - b * f2) / det, (a * f2 - c * f1) / det]
        },
    ))?;
    let direct = explicit.free_response(2.0)?;
    for name in ["theta", "phi", "alpha", "beta", "ball_y"] {
        let (p, q) = (mass.column(name)?, direct.column(name)?);
        let worst = p
            .iter()
            .zip(q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-8, "{name}: {worst}");
    }
    Ok(())
}

struct DualPendulum;

impl Equations<3, 2> for DualPendulum {
    fn derivatives<D: DualNum<Primitive = f64> + Copy>(&self, [g, l, theta]: [D; 3]) -> [D; 2] {
        [D::from(0.0), -g / l * theta.sin()]
    }
}

#[test]
fn linearized_pendulums_have_the_known_matrices() -> R {
    // Exact (dual numbers) and by finite differences: K = g / l, M = 1, C = 0.
    let mut plain = pendulum(0.2)?;
    let lin = plain.linearize(&[0.0])?;
    assert!(!lin.exact && lin.error_estimate < 1e-9);
    assert_eq!(lin.matrices.mass[(0, 0)], 1.0);
    assert!((lin.matrices.stiffness[(0, 0)] - 9.81).abs() < 1e-9);
    assert!(lin.matrices.damping[(0, 0)].abs() < 1e-9);
    // Linearized about pi it is unstable: K = -g / l.
    let upside = plain.linearize(&[PI])?;
    assert!((upside.matrices.stiffness[(0, 0)] + 9.81).abs() < 1e-9);
    plain.set_differentiable_equations(ByName::new(["g", "l", "theta"], DualPendulum))?;
    let exact = plain.linearize(&[0.0])?;
    assert!(exact.exact && exact.error_estimate == 0.0);
    assert_eq!(exact.matrices.stiffness[(0, 0)], 9.81);
    // The clock pendulum's linearization is the linear clock of the course.
    let clock = nonlinear_clock_pendulum();
    let lin = clock.linearize(&[0.0])?;
    let (mb, r, mr, l, g) = (0.1, 0.03, 0.1, 0.2799, 9.81);
    let inertia = mr * l * l / 3.0 + mb * r * r / 2.0 + mb * l * l;
    assert!((lin.matrices.mass[(0, 0)] - inertia).abs() < 1e-15);
    assert!((lin.matrices.stiffness[(0, 0)] - g * l * (mb + mr / 2.0)).abs() < 1e-15);
    assert!((lin.matrices.stiffness[(0, 0)] - 0.41187285).abs() < 1e-8);
    Ok(())
}

#[test]
fn linearized_ball_channel_pendulum_equals_the_linear_model() -> R {
    let mut sys = nonlinear_ball_channel_pendulum();
    let (mp, mb, r, l, g) = (0.012, 0.0035, 0.1, 0.2, 9.81);
    let m = dmatrix![mp * l * l + mb * r * r, -mb * r * r; -mb * r * r, mb * r * r];
    let k = dmatrix![g * l * mp, g * mb * r; g * mb * r, g * mb * r];
    let equilibrium = sys.equilibrium()?;
    assert!(
        equilibrium.iter().all(|q| q.abs() < 1e-12),
        "{equilibrium:?}"
    );
    let mut lin = sys.linearize(&equilibrium)?;
    assert!(lin.exact);
    assert!((&lin.matrices.mass - &m).abs().max() < 1e-15);
    assert!((&lin.matrices.stiffness - &k).abs().max() < 1e-15);
    assert_eq!(lin.matrices.damping, DMatrix::zeros(2, 2));
    // Its undamped frequencies are the spec's.
    let free = lin.system.free_response(1.0)?;
    assert_eq!(
        free.column_names(),
        ["theta", "theta_acc", "phi", "phi_acc", "alpha", "beta"]
    );
    let a = lin.system.state_matrix()?;
    let mut w: Vec<f64> = a.complex_eigenvalues().iter().map(|z| z.im.abs()).collect();
    w.sort_by(f64::total_cmp);
    assert!((w[0] - 5.43672938835891).abs() < 1e-9 && (w[3] - 11.79200358538593).abs() < 1e-9);
    // A small motion of the nonlinear system follows the linear one.
    sys.set_coordinate("theta", 1e-4)?;
    sys.set_coordinate("phi", -1e-4)?;
    let nonlinear = sys.free_response(1.0)?;
    lin.system.set_coordinate("theta", 1e-4)?;
    lin.system.set_coordinate("phi", -1e-4)?;
    let linear = lin.system.free_response(1.0)?;
    let gap = nonlinear
        .column("phi")?
        .iter()
        .zip(linear.column("phi")?)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(gap < 1e-10, "{gap}");
    Ok(())
}

#[test]
fn a_run_leaves_the_system_alone_and_sees_changed_constants() -> R {
    let mut sys = nonlinear_clock_pendulum();
    sys.set_coordinate("angle", 0.1)?;
    let first = sys.free_response(2.0)?;
    assert_eq!(sys.coordinate("angle")?, 0.1);
    assert_eq!(sys.speed("angle_vel")?, 0.0);
    assert_eq!(first.column("angle")?[0], 0.1);
    sys.set_constant("rod_length", 0.5)?;
    let second = sys.free_response(2.0)?;
    assert!((first.column("angle")?[100] - second.column("angle")?[100]).abs() > 1e-3);
    assert!(std::sync::Arc::ptr_eq(
        &second,
        &sys.result().expect("kept")
    ));
    // Energy is conserved without friction, and only lost with it.
    let e = second.column("total_energy")?;
    assert!(e.iter().all(|v| (v - e[0]).abs() < 1e-9 * e[0]));
    sys.set_constant("coeff_of_friction", 0.1)?;
    let damped = sys.free_response(2.0)?;
    let e = damped.column("total_energy")?;
    assert!(e.windows(2).all(|w| w[1] <= w[0] + 1e-12));
    Ok(())
}

#[test]
fn initial_conditions_hold_at_the_initial_time() -> R {
    let mut sys = SingleDoFNonLinearSystem::new();
    sys.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
    // x' = v, v' = time: from x(2) = 1 at rest, x(3) = 1 + (t^3/6 - 2t^2 + ...) ...
    sys.set_equations(by_name(["v", "time"], |[v, t]| [v, t]))?;
    let t = sys.free_response(Sampling::until(3.0).starting_at(2.0))?;
    let exact = |t: f64| 1.0 + (t.powi(3) - 8.0) / 6.0 - 2.0 * (t - 2.0);
    assert_eq!(t.time()[0], 2.0);
    assert_eq!(t.column("x")?[0], 1.0);
    assert!((t.column("x")?[100] - exact(3.0)).abs() < 1e-10);
    Ok(())
}

#[test]
fn bad_input_gives_typed_errors_with_the_full_story() -> R {
    let message = |e: Error| e.to_string();
    let mut sys = SingleDoFNonLinearSystem::new();
    sys.add_constant("g", 9.81)?;
    sys.add_coordinate_with_speed("theta", 1.0, "omega", 0.0)?;
    assert_eq!(
        message(sys.free_response(1.0).unwrap_err()),
        "no equations of motion are set; attach them with set_equations (for example `sys.set_equations(by_name([\"g\", \"l\", \"theta\", \"omega\"], |[g, l, theta, omega]| [omega, -g / l * theta.sin()]))`) or with set_mass_matrix_equations"
    );
    assert_eq!(
        message(sys.set_equations(by_name(["omega"], |[w]| [w])).unwrap_err()),
        "the equations return 1 value, but the system has 2 states (theta, omega); return one derivative per state, in state order: the derivatives of the coordinates first, then those of the speeds"
    );
    assert_eq!(
        message(sys.set_equations(by_name(["omgea"], |[w]| [w, w])).unwrap_err()),
        "unknown name 'omgea' in the equations of motion (did you mean 'omega'?); the system has: g, theta, omega, time"
    );
    // NaN at some time: the time, the state and what to check.
    sys.set_equations(by_name(["omega", "time"], |[w, t]| [w, (0.5 - t).sqrt()]))?;
    let e = message(sys.free_response(1.0).unwrap_err());
    assert!(
        e.starts_with("the equations gave NaN for the derivative of 'omega' at t = 0.5"),
        "{e}"
    );
    assert!(e.contains(" s (state: theta = 1.0"), "{e}");
    assert!(e.ends_with("omega = 0.2357; check for a division by zero, a square root or logarithm of a negative number, or an overflow at that state") || e.contains("; check for a division by zero, a square root or logarithm of a negative number, or an overflow at that state"), "{e}");
    // A singular mass matrix at some state.
    let mut singular = SingleDoFNonLinearSystem::new();
    singular.add_coordinate_with_speed("x", 1.0, "v", -1.0)?;
    singular.set_mass_matrix_equations(by_name(["x"], |[x]| ([[x.max(0.0)]], [0.0])))?;
    let e = message(singular.free_response(2.0).unwrap_err());
    assert!(e.starts_with("the mass matrix is singular at t = 1"), "{e}");
    assert!(e.contains(" s (state: x = "), "{e}");
    assert!(e.ends_with("every coordinate needs inertia at every state, so check the mass matrix for a zero row or a configuration where two coordinates describe the same motion"));
    // A solver that cannot finish within its step budget.
    let mut tight = pendulum(1.0)?;
    tight.set_solver(Solver::default().max_steps(10))?;
    let e = message(tight.free_response(10.0).unwrap_err());
    assert!(e.starts_with("the dop853 solver failed at t = "), "{e}");
    assert!(e.contains("(state: theta = "), "{e}");
    assert!(e.ends_with("it took more than 10 steps; the equations may be stiff (try Method::Radau5) or the time span very long; raise Solver::max_steps if the steps are needed"), "{e}");
    assert_eq!(
        message(tight.set_solver(Solver::default().tolerances(0.0, 1e-12)).unwrap_err()),
        "the relative tolerance rtol is 0, but it must be a positive number (the defaults: rtol 1e-10, atol 1e-12, no maximum step, 1e7 steps, 1 RK4 step per sample)"
    );
    assert_eq!(
        message("lsodaa".parse::<Method>().unwrap_err()),
        "unknown integration method 'lsodaa'; the methods are: dop853, dopri5, radau5, rk4"
    );
    assert_eq!(
        message(
            pendulum(1.0)?
                .add_event(
                    "hit",
                    by_name(["theta"], |[x]| x),
                    Crossing::Falling,
                    EventAction::reflect("theta", 0.5)
                )
                .unwrap_err()
        ),
        "'theta' is a coordinate, but the event 'hit' needs a speed"
    );
    assert_eq!(
        message(
            pendulum(1.0)?
                .add_event("hit", by_name(["theta"], |[x]| x), Crossing::Falling, EventAction::reflect("omega", 1.5))
                .unwrap_err()
        ),
        "the coefficient of restitution is 1.5, but it must be between 0 (a dead stop) and 1 (a perfectly elastic bounce)"
    );
    // A coordinate added after the equations: refused, not a panic.
    assert_eq!(
        message(pendulum(1.0)?
                .add_coordinate_with_speed("extra", 0.0, "extra_speed", 0.0)
                .unwrap_err()),
        "this single degree of freedom system already has the coordinate 'theta'; it can have only one, so remove 'theta' before adding 'extra', or use a multi-DoF system (MultiDoFLinearSystem or MultiDoFNonLinearSystem)"
    );
    let mut multi = MultiDoFNonLinearSystem::new();
    multi.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
    multi.set_equations(by_name(["x", "v"], |[x, v]| [v, -x]))?;
    multi.add_coordinate_with_speed("y", 0.0, "w", 0.0)?;
    let expected = "the equations return 2 values, but the system has 4 states (x, y, v, w); return one derivative per state, in state order: the derivatives of the coordinates first, then those of the speeds";
    assert_eq!(message(multi.linearize(&[0.0, 0.0]).unwrap_err()), expected);
    assert_eq!(message(multi.free_response(1.0).unwrap_err()), expected);
    assert_eq!(message(multi.derivatives(0.0).unwrap_err()), expected);
    assert_eq!(
        message(pendulum(1.0)?.linearize(&[0.5]).unwrap_err()),
        format!("the operating point theta = 0.5, omega = 0 is not an equilibrium for the current constants: the generalized forces there do not vanish (on theta: {}); linearize about an equilibrium, for example the one `equilibrium()` finds", -9.81 * 0.5_f64.sin())
    );
    Ok(())
}

#[test]
fn zeno_bouncing_is_refused_rather_than_looping() -> R {
    let mut ball = SingleDoFNonLinearSystem::new();
    ball.add_constant("g", 9.81)?;
    ball.add_coordinate_with_speed("y", 1.0, "v", 0.0)?;
    ball.set_equations(by_name(["v", "g"], |[v, g]| [v, -g]))?;
    ball.add_event(
        "bounce",
        by_name(["y"], |[y]| y),
        Crossing::Falling,
        EventAction::reflect("v", 0.8),
    )?;
    // The impacts accumulate at t = 4.06 s.
    let e = ball.free_response(5.0).unwrap_err().to_string();
    assert!(e.starts_with("the run had "), "{e}");
    assert!(e.contains(" events by t = 4.06"), "{e}");
    assert!(e.ends_with(" s and was stopped: events that come ever faster (a ball bouncing with restitution below 1 makes infinitely many impacts in a finite time) never let it finish; end the run earlier, or add an event with EventAction::stop()"), "{e}");
    Ok(())
}

#[test]
fn samples_between_steps_are_as_accurate_as_the_steps() -> R {
    // x'' = -x: DOP853 steps of about 0.3 s at rtol 1e-10, so nearly every 100 Hz sample
    // comes from the dense output (the crate's own DOP853 interpolant is off by 5e-7).
    for (method, tolerance) in [(Method::Dop853, 2e-10), (Method::Dopri5, 1e-8)] {
        let mut sys = SingleDoFNonLinearSystem::new();
        sys.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
        sys.set_equations(by_name(["x", "v"], |[x, v]| [v, -x]))?;
        sys.set_solver(Solver::new(method))?;
        let t = sys.free_response(10.0)?;
        let stats = sys.run_stats().expect("it ran");
        let worst = t
            .time()
            .iter()
            .zip(t.column("x")?)
            .map(|(t, x)| (x - t.cos()).abs())
            .fold(0.0, f64::max);
        assert!(worst < tolerance, "{method}: {worst:e} with {stats:?}");
        if method == Method::Dop853 {
            assert!(stats.accepted_steps < 100, "{stats:?}");
        }
    }
    Ok(())
}

#[test]
fn friction_with_a_coupled_mass_matrix_equals_the_diagonal_form() -> R {
    // Two masses on springs, the first rubbing on the ground (Coulomb level F): once in
    // absolute coordinates (diagonal M), once in (x1, r = x2 - x1), where M is full and
    // the stuck phase needs the constraint force through the coupling.
    let constants = [
        ("m1", 1.0),
        ("m2", 0.5),
        ("k1", 40.0),
        ("k2", 15.0),
        ("F", 2.0),
    ];
    let mut absolute = MultiDoFNonLinearSystem::new();
    let mut relative = MultiDoFNonLinearSystem::new();
    for sys in [&mut absolute, &mut relative] {
        for (name, value) in constants {
            sys.add_constant(name, value)?;
        }
    }
    absolute.add_coordinate_with_speed("x1", 0.2, "v1", 0.0)?;
    absolute.add_coordinate_with_speed("x2", -0.1, "v2", 0.0)?;
    absolute.set_mass_matrix_equations(by_name(
        ["m1", "m2", "k1", "k2", "x1", "x2"],
        |[m1, m2, k1, k2, x1, x2]| {
            (
                [[m1, 0.0], [0.0, m2]],
                [-k1 * x1 + k2 * (x2 - x1), -k2 * (x2 - x1)],
            )
        },
    ))?;
    absolute.add_coulomb_friction("v1", by_name(["F"], |[f]| f))?;
    relative.add_coordinate_with_speed("x1", 0.2, "v1", 0.0)?;
    relative.add_coordinate_with_speed("r", -0.3, "vr", 0.0)?;
    relative.set_mass_matrix_equations(by_name(
        ["m1", "m2", "k1", "k2", "x1", "r"],
        |[m1, m2, k1, k2, x1, r]| ([[m1 + m2, m2], [m2, m2]], [-k1 * x1, -k2 * r]),
    ))?;
    relative.add_coulomb_friction("v1", by_name(["F"], |[f]| f))?;
    let a = absolute.free_response(5.0)?;
    let b = relative.free_response(5.0)?;
    let (x1a, x2a) = (a.column("x1")?, a.column("x2")?);
    let (x1b, rb) = (b.column("x1")?, b.column("r")?);
    let mut worst = 0.0_f64;
    for i in 0..a.len() {
        worst = worst
            .max((x1a[i] - x1b[i]).abs())
            .max((x2a[i] - (x1b[i] + rb[i])).abs());
    }
    assert!(worst < 1e-8, "{worst:e}");
    let sticks = absolute
        .events()
        .iter()
        .filter(|e| e.name == "v1 sticks")
        .count();
    assert!(sticks >= 1, "{:?}", absolute.events());
    assert_eq!(
        sticks,
        relative
            .events()
            .iter()
            .filter(|e| e.name == "v1 sticks")
            .count()
    );
    Ok(())
}

#[test]
fn equations_may_read_measurements() -> R {
    // The original's test_measurements_in_diff_eq_func: the same motion either way.
    let direct = pendulum(0.5)?.free_response(3.0)?;
    let mut via = pendulum(0.5)?;
    via.add_measurement(
        "pull",
        by_name(["g", "l", "theta"], |[g, l, theta]| -g / l * theta.sin()),
    )?;
    via.set_equations(by_name(["omega", "pull"], |[omega, pull]| [omega, pull]))?;
    let through = via.free_response(3.0)?;
    assert_eq!(
        through.column_names(),
        ["theta", "theta_acc", "omega", "pull"]
    );
    let gap = direct
        .column("theta")?
        .iter()
        .zip(through.column("theta")?)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(gap < 1e-14, "{gap:e}");
    assert_eq!(through.column("pull")?, through.column("theta_acc")?);
    Ok(())
}

#[test]
fn period_of_nonlinear_motion() -> R {
    let wn = 9.81_f64.sqrt();
    let theta0 = 170.0_f64.to_radians();
    let exact = 4.0 * elliptic_k((theta0 / 2.0).sin()) / wn;
    let sys = pendulum(theta0)?;
    assert!((sys.period(20.0)? / exact - 1.0).abs() < 1e-8);
    assert!(sys.result().is_none() && sys.events().is_empty());
    // Coulomb friction shifts each half cycle's center but keeps its length: T = 1 s.
    let coulomb = coulomb_oscillator()?;
    assert!((coulomb.period(10.0)? - 1.0).abs() < 1e-9);
    // At rest at the bottom there is nothing to time.
    let still = pendulum(0.0)?;
    assert_eq!(
        still.period(5.0).unwrap_err().to_string(),
        "the period is undefined: the speed 'omega' did not pass through zero three times within 5 s, so the motion does not oscillate there (friction may have stopped it); search longer, or check the initial state"
    );
    Ok(())
}

#[test]
fn stiff_problems_need_radau5() -> R {
    // A heavily overdamped oscillator (rates 1e-4 and 1e4 per second): Radau5 against
    // the exact linear free response, and against DOP853's step count.
    let (m, c, k) = (1.0, 1e4, 1.0);
    let mut exact = SingleDoFLinearSystem::new();
    let mut stiff = SingleDoFNonLinearSystem::new();
    exact.add_constant("m", m)?;
    exact.add_constant("c", c)?;
    exact.add_constant("k", k)?;
    exact.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
    exact.set_canonical_coefficients(by_name(["m", "c", "k"], |[m, c, k]| (m, c, k)))?;
    let reference = exact.free_response(Sampling::until(10.0).at_rate(10.0))?;
    for (name, value) in [("m", m), ("c", c), ("k", k)] {
        stiff.add_constant(name, value)?;
    }
    stiff.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
    stiff.set_mass_matrix_equations(by_name(["m", "c", "k", "x", "v"], |[m, c, k, x, v]| {
        ([[m]], [-c * v - k * x])
    }))?;
    stiff.set_solver(Solver::new(Method::Radau5))?;
    let t = stiff.free_response(Sampling::until(10.0).at_rate(10.0))?;
    let worst = t
        .column("x")?
        .iter()
        .zip(reference.column("x")?)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-8, "{worst:e}");
    let implicit = stiff.run_stats().expect("it ran").accepted_steps;
    // An explicit method is held to steps of about 3.3 / 1e4 s by stability alone.
    stiff.set_solver(Solver::default().tolerances(1e-6, 1e-8))?;
    stiff.free_response(Sampling::until(10.0).at_rate(10.0))?;
    let explicit = stiff.run_stats().expect("it ran").accepted_steps;
    assert!(
        explicit > 10_000 && implicit < 1_000,
        "{explicit} vs {implicit}"
    );
    Ok(())
}

/// Derivatives returned out of state order (the acceleration first) are refused before
/// the run, naming the coordinate, the speed and both values, even from rest, where
/// both happen to be zero.
#[test]
fn derivatives_out_of_state_order_are_refused() {
    let mut sys = SingleDoFNonLinearSystem::new();
    sys.add_constant("g", 9.81).unwrap();
    sys.add_coordinate_with_speed("theta", 0.0, "omega", 0.0)
        .unwrap();
    sys.set_equations(by_name(["g", "theta", "omega"], |[g, theta, omega]| {
        [-g * theta.sin(), omega]
    }))
    .unwrap();
    let moved = 1e-3_f64;
    let got = -9.81 * moved.sin();
    assert_eq!(
        sys.free_response(1.0).unwrap_err().to_string(),
        format!("the equations give d(theta)/dt = {got} at theta = {moved}, omega = {moved}, but d(theta)/dt is the speed omega = {moved}; return the derivatives in state order: first every speed, then the accelerations (for example `[omega, -g / l * theta.sin()]`)")
    );
    sys.set_equations(by_name(["g", "theta", "omega"], |[g, theta, omega]| {
        [omega, -g * theta.sin()]
    }))
    .unwrap();
    assert!(sys.free_response(1.0).is_ok());
}

/// A ball released on the floor would fall through it unseen (its event function starts
/// at zero, and a crossing needs a positive value before it): refused, naming the event.
/// Thrown upwards from the floor it moves away from the crossing, and runs.
#[test]
fn an_event_leaving_zero_at_the_start_is_refused() {
    let mut ball = SingleDoFNonLinearSystem::new();
    ball.add_constant("g", 9.81).unwrap();
    ball.add_coordinate_with_speed("y", 0.0, "v", 0.0).unwrap();
    ball.set_equations(by_name(["v", "g"], |[v, g]| [v, -g]))
        .unwrap();
    let floor = by_name(["y"], |[y]| y);
    ball.add_event(
        "bounce",
        floor,
        Crossing::Falling,
        EventAction::reflect("v", 0.8),
    )
    .unwrap();
    assert_eq!(
        ball.free_response(1.0).unwrap_err().to_string(),
        "the event 'bounce' is zero at the initial time 0 s (y = 0, v = 0) and moves on in its direction from there, so its crossing would be missed (a crossing needs a value of the other sign before it); start where the event function is not zero, for example a small distance above the floor"
    );
    ball.set_speed("v", 3.0).unwrap();
    let t = ball.free_response(1.0).unwrap();
    // Up and back down: the first bounce at 2 v0 / g.
    let first = &ball.events()[0];
    assert!(
        (first.time - 2.0 * 3.0 / 9.81).abs() < 1e-9,
        "{}",
        first.time
    );
    assert!(t.column("y").unwrap().iter().all(|&y| y >= -1e-9));
}

#[test]
fn an_rk4_blow_up_blames_the_step_and_names_the_fix() -> R {
    // |λ| = sqrt(k/m) = 1000 rad/s, and the default 100 Hz sampling makes h = 0.01 s:
    // h |λ| = 10, far past RK4's stability limit of about 2.8.
    let mut sys = SingleDoFNonLinearSystem::new();
    sys.add_constant("m", 1.0)?;
    sys.add_constant("k", 1e6)?;
    sys.add_coordinate_with_speed("x", 0.1, "v", 0.0)?;
    sys.set_equations(by_name(["m", "k", "x", "v"], |[m, k, x, v]| {
        [v, -k / m * x]
    }))?;
    sys.set_solver(Solver::new(Method::Rk4))?;
    let e = sys.free_response(2.0).unwrap_err();
    let Error::Rk4Unstable { time, state, .. } = &e else {
        panic!("{e}");
    };
    assert!(
        state.starts_with("x = -") && state.contains(", v = -"),
        "{state}"
    );
    assert_eq!(
        e.to_string(),
        format!("the RK4 solution blew up: the equations gave inf for the derivative of 'v' at t = {time} s (state: {state}); the fixed step h = 0.01 s is probably too long for the system's fastest rate |λ| (RK4 is stable only while h |λ| is below about 2.8, and a mass m on a spring k has |λ| = sqrt(k/m)), so shorten it with Solver::new(Method::Rk4).rk4_substeps(n), which makes h = 0.01 s / n, or with a higher sample rate, or let Method::Dop853 (the default) choose its own step; if a step well below 2.8 / |λ| fails the same way, the system itself is unstable")
    );
    // The fix the message names: 4 steps per sample make h |λ| = 2.5.
    sys.set_solver(Solver::new(Method::Rk4).rk4_substeps(4))?;
    let t = sys.free_response(2.0)?;
    assert!(t.column("x")?.iter().all(|x| x.abs() <= 0.1 + 1e-12));
    // A derivative that is not finite at an ordinary state is not blamed on the step.
    let mut root = SingleDoFNonLinearSystem::new();
    root.add_coordinate_with_speed("theta", 1.0, "omega", 0.0)?;
    root.set_equations(by_name(["omega", "time"], |[w, t]| [w, (0.5 - t).sqrt()]))?;
    root.set_solver(Solver::new(Method::Rk4))?;
    let e = root.free_response(1.0).unwrap_err().to_string();
    assert!(
        e.starts_with("the equations gave NaN for the derivative of 'omega' at t = 0.5"),
        "{e}"
    );
    Ok(())
}

#[test]
fn a_second_event_or_friction_element_is_refused_without_suggesting_a_removal() -> R {
    let mut ball = SingleDoFNonLinearSystem::new();
    ball.add_constant("g", 9.81)?;
    ball.add_constant("F", 0.1)?;
    ball.add_coordinate_with_speed("y", 1.0, "v", 0.0)?;
    ball.set_equations(by_name(["v", "g"], |[v, g]| [v, -g]))?;
    let floor = || by_name(["y"], |[y]| y);
    ball.add_event(
        "bounce",
        floor(),
        Crossing::Falling,
        EventAction::reflect("v", 0.8),
    )?;
    assert_eq!(
        ball.add_event("bounce", floor(), Crossing::Falling, EventAction::stop())
            .unwrap_err()
            .to_string(),
        "the event 'bounce' is already attached, and an event cannot be replaced or removed; give this one another name"
    );
    ball.add_coulomb_friction("v", by_name(["F"], |[f]| f))?;
    assert_eq!(
        ball.add_stick_slip_friction("v", by_name(["F"], |[f]| (f, 2.0 * f)))
            .unwrap_err()
            .to_string(),
        "the speed 'v' already has a friction element, and a speed can have only one; give its kinetic and static levels together in one add_stick_slip_friction call (or add the levels of several contacts in one function)"
    );
    // An event name takes "an".
    assert_eq!(
        ball.add_event("Time", floor(), Crossing::Falling, EventAction::stop())
            .unwrap_err()
            .to_string(),
        "'Time' cannot be an event name: 'time' (in any case) is reserved for the simulation time; choose another name such as 't0' or 'duration'"
    );
    Ok(())
}

/// A step cap too small for the span runs out the steps; the message blames the cap,
/// not stiffness.
#[test]
fn a_too_small_max_step_is_named_as_the_cause() {
    let mut sys = SingleDoFNonLinearSystem::new();
    sys.add_constant("g", 9.81).unwrap();
    sys.add_coordinate_with_speed("theta", 0.1, "omega", 0.0)
        .unwrap();
    sys.set_equations(by_name(["g", "theta", "omega"], |[g, theta, omega]| {
        [omega, -g * theta.sin()]
    }))
    .unwrap();
    sys.set_solver(Solver::default().max_step(1e-5).max_steps(1000))
        .unwrap();
    let message = sys.free_response(1.0).unwrap_err().to_string();
    assert!(
        message.ends_with("it took more than 1000 steps; the largest step allowed, Solver::max_step = 1.00000e-5 s, times Solver::max_steps = 1000 covers only 0.01 s of the 1 s to go; raise max_step (by default it has no limit) or max_steps"),
        "{message}"
    );
    assert!(!message.contains("stiff"), "{message}");
}
