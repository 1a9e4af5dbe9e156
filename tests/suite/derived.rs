//! Systems derived by Lagrange's method, run through the core: against hand-written
//! nonlinear systems, the built-in ball-channel pendulum, closed-form linearizations,
//! and the messages of bad input.

use resonance::derived::{ExpressionMeasurements, LagrangianSystem};
use resonance::prelude::*;
use resonance::sym::{Expr, Lagrange, Scope};
use resonance::systems::nonlinear_ball_channel_pendulum;
use resonance_testing::max_diff;

type R = Result<(), Box<dyn std::error::Error>>;

fn derived_pendulum() -> Result<LagrangianSystem, Box<dyn std::error::Error>> {
    let mut s = Scope::new();
    s.constants(["m", "g", "l"])?;
    s.coordinate_with_speed("theta", "omega")?;
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy("m*l^2*omega^2/2")?
        .potential_energy("m*g*l*(1 - cos(theta))")?;
    Ok(LagrangianSystem::new(
        lm.equations_of_motion()?,
        &[("m", 1.0), ("g", 9.81), ("l", 1.0)],
    )?)
}

fn hand_written_pendulum(l: f64) -> Result<SingleDoFNonLinearSystem, Error> {
    let mut sys = SingleDoFNonLinearSystem::new();
    sys.add_constant("g", 9.81)?;
    sys.add_constant("l", l)?;
    sys.add_coordinate_with_speed("theta", 1.0, "omega", 0.0)?;
    sys.set_equations(by_name(
        ["g", "l", "theta", "omega"],
        |[g, l, theta, omega]| [omega, -g / l * theta.sin()],
    ))?;
    Ok(sys)
}

#[test]
fn derived_pendulum_equals_the_hand_written_one() -> R {
    let mut derived = derived_pendulum()?;
    derived.set_coordinate("theta", 1.0)?;
    let a = derived.free_response(5.0)?;
    let b = hand_written_pendulum(1.0)?.free_response(5.0)?;
    assert_eq!(a.column_names(), b.column_names());
    for column in ["theta", "theta_acc", "omega"] {
        let d = max_diff(a.column(column)?, b.column(column)?);
        assert!(d < 1e-8, "{column}: {d}");
    }
    // Constants stay settable by name: a longer pendulum, and the mass drops out.
    derived.set_constant("l", 2.5)?;
    derived.set_constant("m", 7.0)?;
    let a = derived.free_response(5.0)?;
    let b = hand_written_pendulum(2.5)?.free_response(5.0)?;
    let d = max_diff(a.column("theta")?, b.column("theta")?);
    assert!(d < 1e-8, "after set_constant: {d}");
    Ok(())
}

fn derived_ball_channel() -> Result<LagrangianSystem, Box<dyn std::error::Error>> {
    let mut s = Scope::new();
    s.constants(["mp", "mb", "r", "l", "g"])?;
    s.coordinate_with_speed("theta", "alpha")?;
    s.coordinate_with_speed("phi", "beta")?;
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy(
        "mp*(l*alpha)^2/2 + mb/2*((-r*alpha*cos(theta) + r*beta*cos(theta + phi))^2 \
         + (-r*alpha*sin(theta) + r*beta*sin(theta + phi))^2)",
    )?
    .potential_energy("mp*g*(l - l*cos(theta)) + mb*g*(l + r*cos(theta) - r*cos(theta + phi))")?;
    let mut sys = LagrangianSystem::new(
        lm.equations_of_motion()?,
        &[
            ("mp", 0.012),
            ("mb", 0.0035),
            ("r", 0.1),
            ("l", 0.2),
            ("g", 9.81),
        ],
    )?;
    sys.set_coordinate("theta", 10.0_f64.to_radians())?;
    sys.set_coordinate("phi", -10.0_f64.to_radians())?;
    Ok(sys)
}

#[test]
fn derived_ball_channel_pendulum_equals_the_built_in_one() -> R {
    let mut derived = derived_ball_channel()?;
    derived.add_measurement_expression("ball_x", "-r*sin(theta) + r*sin(theta + phi)")?;
    let a = derived.free_response(3.0)?;
    let mut built_in = nonlinear_ball_channel_pendulum();
    let b = built_in.free_response(3.0)?;
    for column in ["theta", "phi", "alpha", "beta", "ball_x"] {
        let d = max_diff(a.column(column)?, b.column(column)?);
        assert!(d < 1e-8, "{column}: {d}");
    }
    // The linear system about the bottom: the M and K of the original's linear ball-channel
    // pendulum, and the same as the core's own (dual-number) linearization of the built-in
    // system.
    let linear = derived.linear_system(&[])?;
    let mine = linear.canonical_matrices()?;
    let theirs = built_in.linearize(&[0.0, 0.0])?.matrices;
    let (mp, mb, r, l, g) = (0.012, 0.0035, 0.1, 0.2, 9.81);
    let mass = dmatrix![mp * l * l + mb * r * r, -mb * r * r; -mb * r * r, mb * r * r];
    let stiffness = dmatrix![g * l * mp, g * mb * r; g * mb * r, g * mb * r];
    assert!(
        (&mine.mass - &mass).abs().max() < 1e-15,
        "{} vs {mass}",
        mine.mass
    );
    assert!(
        (&mine.stiffness - &stiffness).abs().max() < 1e-15,
        "{} vs {stiffness}",
        mine.stiffness
    );
    assert!((&mine.stiffness - &theirs.stiffness).abs().max() < 1e-12);
    assert!((&mine.mass - &theirs.mass).abs().max() < 1e-12);
    assert_eq!(mine.damping, DMatrix::zeros(2, 2));
    // The core's own linearization works on the derived system too, exactly: the
    // derived equations come with dual numbers (their compiled directional derivatives).
    let dual = derived.linearize(&[0.0, 0.0])?;
    assert!(dual.exact);
    assert!((&dual.matrices.stiffness - &mine.stiffness).abs().max() < 1e-15);
    assert!((&dual.matrices.mass - &mine.mass).abs().max() < 1e-15);
    // And its Newton search finds the bottom from nearby.
    derived.set_coordinate("theta", 0.05)?;
    derived.set_coordinate("phi", -0.04)?;
    let bottom = derived.equilibrium()?;
    assert!(bottom.iter().all(|q| q.abs() < 1e-12), "{bottom:?}");
    // The deviations start at the current coordinates (the operating point is 0).
    assert_eq!(
        linear.model().parameters().coordinate("phi")?,
        -10.0_f64.to_radians()
    );
    Ok(())
}

#[test]
fn linearized_double_pendulum_matches_small_swings() -> R {
    let mut s = Scope::new();
    s.constants(["m1", "m2", "l1", "l2", "g"])?;
    s.coordinate_with_speed("q1", "u1")?;
    s.coordinate_with_speed("q2", "u2")?;
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy(
        "m1*(l1*u1)^2/2 + m2*((l1*cos(q1)*u1 + l2*cos(q2)*u2)^2 \
         + (l1*sin(q1)*u1 + l2*sin(q2)*u2)^2)/2",
    )?
    .potential_energy("-m1*g*l1*cos(q1) - m2*g*(l1*cos(q1) + l2*cos(q2))")?;
    let values = [
        ("m1", 2.0),
        ("m2", 1.0),
        ("l1", 1.5),
        ("l2", 1.0),
        ("g", 9.81),
    ];
    let mut sys = LagrangianSystem::new(lm.equations_of_motion()?, &values)?;
    let (a, b) = (1e-5, -2e-5);
    sys.set_coordinate("q1", a)?;
    sys.set_coordinate("q2", b)?;
    let mut linear = sys.linear_system(&[])?;
    let m = linear.canonical_matrices()?;
    let (m1, m2, l1, l2, g) = (2.0, 1.0, 1.5, 1.0, 9.81);
    let mass = dmatrix![(m1 + m2) * l1 * l1, m2 * l1 * l2; m2 * l1 * l2, m2 * l2 * l2];
    let stiffness = dmatrix![(m1 + m2) * g * l1, 0.0; 0.0, m2 * g * l2];
    assert!((&m.mass - &mass).abs().max() < 1e-14);
    assert!((&m.stiffness - &stiffness).abs().max() < 1e-14);
    // Small swings: the exact linear response and the nonlinear integration agree to
    // the order of the neglected terms (amplitude cubed).
    let lin = linear.free_response(4.0)?;
    let non = sys.free_response(4.0)?;
    for column in ["q1", "q2"] {
        let d = max_diff(lin.column(column)?, non.column(column)?);
        assert!(d < 1e-10, "{column}: {d}");
    }
    // Upside down is an equilibrium too, and an unstable one: K is negative definite.
    let upright = sys.linear_system(&[("q1", Expr::pi()), ("q2", Expr::pi())])?;
    let k = upright.canonical_matrices()?.stiffness;
    assert!((&k + &stiffness).abs().max() < 1e-14);
    Ok(())
}

#[test]
fn expression_measurements_are_columns() -> R {
    let mut sys = derived_pendulum()?;
    sys.set_coordinate("theta", 0.4)?;
    sys.add_measurement_expression("x", "l*sin(theta)")?;
    sys.add_measurement_expression("energy", "m*l^2*omega^2/2 + m*g*l*(1 - cos(theta))")?;
    sys.add_measurement_expression("drift", "x + time")?;
    let t = sys.free_response(2.0)?;
    let theta = t.column("theta")?;
    let x = t.column("x")?;
    for (x, th) in x.iter().zip(theta) {
        assert!((x - th.sin()).abs() < 1e-15);
    }
    let e0 = 9.81 * (1.0 - 0.4_f64.cos());
    for e in t.column("energy")? {
        assert!((e - e0).abs() < 1e-9 * e0, "energy {e} vs {e0}");
    }
    let drift = t.column("drift")?;
    assert!((drift[100] - (x[100] + 1.0)).abs() < 1e-15);
    Ok(())
}

#[test]
fn messages_of_bad_input() -> R {
    let mut s = Scope::new();
    s.constants(["m", "g", "l"])?;
    s.coordinate_with_speed("theta", "omega")?;
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy("m*l^2*omega^2/2")?
        .potential_energy("-m*g*l*cos(theta)")?;
    let eom = lm.equations_of_motion()?;
    let err = LagrangianSystem::new(eom.clone(), &[("m", 1.0)]).unwrap_err();
    assert_eq!(
        err.to_string(),
        "no value was given for the constants g, l; the equations of motion use them, so \
         give each a value (for example `(\"g\", 1.0)`)"
    );
    let err = LagrangianSystem::new(eom.clone(), &[("mass", 1.0)]).unwrap_err();
    assert_eq!(
        err.to_string(),
        "unknown name 'mass' in the constants of the equations of motion; the system has: \
         m, g, l"
    );
    let sys = LagrangianSystem::new(eom, &[("m", 1.0), ("g", 9.81), ("l", 1.0)])?;
    let err = sys
        .linear_system(&[("theta", Expr::float(0.5)?)])
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "the operating point theta = 0.5, omega = 0 is not an equilibrium for the current \
         constants: the generalized forces there do not vanish (on theta: \
         -4.703164533707231); choose an equilibrium, or call linear_system_anyway to \
         linearize about it all the same"
    );
    let anyway = sys.linear_system_anyway(&[("theta", Expr::float(0.5)?)])?;
    let k = anyway.canonical_matrices()?.stiffness[(0, 0)];
    assert!((k - 9.81 * 0.5_f64.cos()).abs() < 1e-14);
    let err = sys.linear_system(&[("omega'", Expr::int(0))]).unwrap_err();
    assert_eq!(
        err.to_string(),
        "'omega'' is an acceleration, but the operating point needs coordinates and speeds \
         (its accelerations are zero)"
    );

    // A generalized force that depends on the coordinate and time: a parametrically
    // excited pendulum has no time-invariant linearization.
    let mut s = Scope::new();
    s.constants(["m", "g", "l", "a", "w"])?;
    s.coordinate_with_speed("theta", "omega")?;
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy("m*l^2*omega^2/2")?
        .potential_energy("-m*(g + a*cos(w*time))*l*cos(theta)")?;
    let values = [("m", 1.0), ("g", 9.81), ("l", 1.0), ("a", 2.0), ("w", 3.0)];
    let sys = LagrangianSystem::new(lm.equations_of_motion()?, &values)?;
    let err = sys.linear_system(&[]).unwrap_err();
    assert_eq!(
        err.to_string(),
        "entry (0, 0) of the linearized stiffness matrix depends on time \
         (l*m*(g + a*cos(w*time))), so the linear system would have time-varying \
         coefficients, which a MultiDoFLinearSystem cannot hold; simulate the nonlinear \
         system, or keep the time dependence in generalized forces that do not depend on \
         the coordinates"
    );
    Ok(())
}

#[test]
fn clones_run_in_parallel_threads() -> R {
    // Clones share the compiled program; an evaluation that finds it busy runs a copy.
    let mut sys = derived_ball_channel()?;
    let reference = sys.free_response(2.0)?;
    let runs: Vec<Vec<f64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..3)
            .map(|_| {
                let mut clone = sys.clone();
                scope.spawn(move || {
                    clone
                        .free_response(2.0)
                        .map(|t| t.column("phi").map(<[f64]>::to_vec))
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("no panic").expect("run").expect("column"))
            .collect()
    });
    for phi in runs {
        assert_eq!(phi, reference.column("phi")?);
    }
    Ok(())
}

#[test]
fn forced_damped_cart_pendulum_equals_the_hand_written_one() -> R {
    // A pendulum on a cart on a spring, with viscous damping on the cart (Rayleigh's
    // function) and a harmonic force on it (a generalized force that depends on time).
    let mut s = Scope::new();
    s.constants(["M", "m", "l", "g", "k", "c", "F", "w"])?;
    s.coordinate_with_speed("x", "v")?;
    s.coordinate_with_speed("theta", "omega")?;
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy("M*v^2/2 + m*((v + l*cos(theta)*omega)^2 + (l*sin(theta)*omega)^2)/2")?
        .potential_energy("k*x^2/2 - m*g*l*cos(theta)")?
        .dissipation("c*v^2/2")?
        .generalized_force("x", "F*sin(w*time)")?;
    let values = [
        ("M", 2.0),
        ("m", 0.5),
        ("l", 0.8),
        ("g", 9.81),
        ("k", 30.0),
        ("c", 0.7),
        ("F", 3.0),
        ("w", 4.0),
    ];
    let mut derived = LagrangianSystem::new(lm.equations_of_motion()?, &values)?;
    derived.set_coordinate("theta", 0.9)?;

    let mut hand = MultiDoFNonLinearSystem::new();
    for (name, value) in values {
        hand.add_constant(name, value)?;
    }
    hand.add_coordinate_with_speed("x", 0.0, "v", 0.0)?;
    hand.add_coordinate_with_speed("theta", 0.9, "omega", 0.0)?;
    hand.set_mass_matrix_equations(by_name(
        [
            "M", "m", "l", "g", "k", "c", "F", "w", "x", "theta", "v", "omega", "time",
        ],
        |[big, m, l, g, k, c, f, w, x, th, v, om, t]| {
            let (s, co) = th.sin_cos();
            let mass = [[big + m, m * l * co], [m * l * co, m * l * l]];
            let forces = [
                m * l * s * om * om - k * x - c * v + f * (w * t).sin(),
                -m * g * l * s,
            ];
            (mass, forces)
        },
    ))?;
    let a = derived.free_response(5.0)?;
    let b = hand.free_response(5.0)?;
    for column in ["x", "theta", "v", "omega", "x_acc"] {
        let d = max_diff(a.column(column)?, b.column(column)?);
        assert!(d < 1e-8, "{column}: {d}");
    }
    // Linearized: C holds the cart damping, K the spring and gravity.
    let linear = derived.linear_system(&[])?.canonical_matrices()?;
    assert_eq!(linear.damping, dmatrix![0.7, 0.0; 0.0, 0.0]);
    let k = dmatrix![30.0, 0.0; 0.0, 0.5 * 9.81 * 0.8];
    assert!((&linear.stiffness - &k).abs().max() < 1e-14);
    Ok(())
}

#[test]
fn speeds_without_names_of_their_own() -> R {
    // A coordinate declared without a speed name: its speed is x' in the equations and
    // x_dot in the system, and either name works in an operating point.
    let mut s = Scope::new();
    s.constants(["m", "k"])?;
    s.coordinate("x")?;
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy("m*x'^2/2")?.potential_energy("k*x^2/2")?;
    let mut sys = LagrangianSystem::new(lm.equations_of_motion()?, &[("m", 2.0), ("k", 8.0)])?;
    sys.set_coordinate("x", 1.0)?;
    let t = sys.free_response(Sampling::until(1.0).at_rate(1.0))?;
    assert_eq!(t.column_names(), ["x", "x_acc", "x_dot"]);
    assert!((t.column("x")?[1] - 2.0_f64.cos()).abs() < 1e-9); // wn = 2 rad/s
    for name in ["x_dot", "x'"] {
        let linear = sys.linear_system(&[(name, Expr::int(0))])?;
        assert_eq!(linear.canonical_matrices()?.stiffness[(0, 0)], 8.0);
    }
    Ok(())
}

/// A pendulum on a spring (stretch x, angle theta) driven by the torque T0 cos(w t).
fn driven_sprung_pendulum() -> Result<LagrangianSystem, Box<dyn std::error::Error>> {
    let mut s = Scope::new();
    s.constants(["m", "k", "l", "g", "T0", "w"])?;
    s.coordinate("x")?;
    s.coordinate("theta")?;
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy("m*(x'^2 + (l + x)^2*theta'^2)/2")?
        .potential_energy("k*x^2/2 - m*g*(l + x)*cos(theta)")?
        .generalized_force("theta", "T0*cos(w*time)")?;
    Ok(LagrangianSystem::new(
        lm.equations_of_motion()?,
        &[
            ("m", 2.0),
            ("k", 200.0),
            ("l", 0.5),
            ("g", 9.81),
            ("T0", 0.3),
            ("w", 3.0),
        ],
    )?)
}

#[test]
fn time_dependent_forces_survive_linearization() -> R {
    let mut sys = driven_sprung_pendulum()?;
    let (m, k, l, g, t0, w) = (2.0, 200.0, 0.5, 9.81, 0.3, 3.0);
    let x0 = m * g / k;
    // The torque is the input, not a static load: the equilibrium is the hanging one.
    sys.set_coordinate("x", 0.05)?;
    let eq = sys.equilibrium()?;
    assert!((eq[0] - x0).abs() < 1e-12 && eq[1].abs() < 1e-12, "{eq:?}");
    let linearized = sys.linearize(&eq)?;
    assert!(linearized.exact);
    // The linear system keeps the torque as an exact harmonic input and drives
    // m L² θ'' + m g L θ = T0 cos(w t), L = l + x0, from rest.
    sys.set_coordinate("x", x0)?;
    let mut linear = sys.linear_system(&[("x", Expr::float(x0)?)])?;
    let forcing = linear.forcing();
    assert_eq!(forcing.len(), 1);
    assert_eq!(forcing[0].0, "theta");
    assert_eq!(forcing[0].1.value(0.7), Some(t0 * (w * 0.7_f64).cos()));
    let t = linear.forced_response(4.0)?;
    let big_l = l + x0;
    let (mass, stiffness) = (m * big_l * big_l, m * g * big_l);
    let wn = (stiffness / mass).sqrt();
    let theta = t.column("theta")?;
    let worst = t
        .time()
        .iter()
        .zip(theta)
        .map(|(&tt, &th)| {
            let exact = t0 / (stiffness - mass * w * w) * ((w * tt).cos() - (wn * tt).cos());
            (th - exact).abs()
        })
        .fold(0.0, f64::max);
    assert!(worst < 1e-12, "{worst}");
    assert!(t.column("x")?.iter().all(|x| x.abs() < 1e-15));
    Ok(())
}

#[test]
fn forces_of_other_shapes_become_polynomial_and_closure_inputs() -> R {
    let mut s = Scope::new();
    s.constants(["m", "k", "F0", "a", "b"])?;
    s.coordinate("x")?;
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy("m*x'^2/2")?.potential_energy("k*x^2/2")?;
    lm.generalized_force("x", "F0 + b*time^2 + F0*sin(a*time + 1) + exp(-a*time)")?;
    let sys = LagrangianSystem::new(
        lm.equations_of_motion()?,
        &[("m", 1.0), ("k", 4.0), ("F0", 0.5), ("a", 2.0), ("b", 0.25)],
    )?;
    // The constant F0 is a static load (x = F0/k is the equilibrium); the rest is input.
    let mut linear = sys.linear_system(&[("x", Expr::rational(1, 8)?)])?;
    let forcing = linear.forcing();
    assert_eq!(forcing.len(), 3, "a polynomial, a harmonic and a closure");
    let t = 0.3;
    assert_eq!(forcing[0].1.value(t), Some(0.25 * t * t));
    let harmonic = forcing[1].1.value(t).ok_or("exact")?;
    assert!((harmonic - 0.5 * (2.0 * t + 1.0).sin()).abs() < 1e-15);
    assert_eq!(forcing[2].1.value(t), None, "a closure needs the constants");
    // The closure's column in the response is the remaining force.
    let r = linear.forced_response(1.0)?;
    let total = r.column("forcing_function_x")?;
    let i = 30;
    let ti = r.time()[i];
    let expected = 0.25 * ti * ti + 0.5 * (2.0 * ti + 1.0).sin() + (-2.0 * ti).exp();
    assert!(
        (total[i] - expected).abs() < 1e-12,
        "{} vs {expected}",
        total[i]
    );
    Ok(())
}

#[test]
fn measurements_carry_over_to_the_linear_system() -> R {
    let mut sys = driven_sprung_pendulum()?;
    sys.add_measurement_expression("bob_x", "(l + x)*sin(theta)")?;
    let x0 = 2.0 * 9.81 / 200.0;
    sys.set_coordinate("x", x0 + 0.01)?;
    sys.set_coordinate("theta", 0.02)?;
    let linear = sys.linear_system(&[("x", Expr::float(x0)?)])?;
    // The linear system's coordinates are deviations; the measurement reads the point plus them.
    assert!((linear.coordinate("x")? - 0.01).abs() < 1e-15);
    let expected = (0.5 + x0 + 0.01) * 0.02_f64.sin();
    assert!((linear.measurement("bob_x")? - expected).abs() < 1e-15);
    Ok(())
}

#[test]
fn closure_equations_that_change_with_time_are_refused_by_equilibrium() -> R {
    let mut sys = SingleDoFNonLinearSystem::new();
    sys.add_constant("k", 4.0)?;
    sys.add_coordinate_with_speed("x", 0.0, "v", 0.0)?;
    sys.set_equations(by_name(["k", "x", "v", "time"], |[k, x, v, t]| {
        [v, -k * x + (2.0 * t).cos()]
    }))?;
    let expected = "the equations of motion change with time at the state x = 0, v = 0 (the \
                    generalized forces on x: 1 at 0 s, -0.4161468365471424 at 1 s): a \
                    time-dependent input was found, and equilibrium() and linearize() need \
                    equations that do not depend on time (read at t = 0 it would be a static \
                    load); leave the input out of the equations, linearize, and give it to the \
                    linear system as forcing, for example `linear.system.add_forcing(\"x\", \
                    Cosine { amplitude, frequency }.into())`";
    assert_eq!(sys.equilibrium().unwrap_err().to_string(), expected);
    assert_eq!(sys.linearize(&[0.0]).unwrap_err().to_string(), expected);
    Ok(())
}

#[test]
fn a_kinetic_energy_that_is_not_positive_is_refused_at_the_constants_values() -> R {
    let mut s = Scope::new();
    s.constants(["m1", "m2"])?;
    s.coordinate("x")?;
    let mut lm = Lagrange::new(&s)?;
    // Positive for m1 > m2 only: the values decide.
    lm.kinetic_energy("(m1 - m2)*x'^2/2")?;
    let eom = lm.equations_of_motion()?;
    assert!(LagrangianSystem::new(eom.clone(), &[("m1", 2.0), ("m2", 1.0)]).is_ok());
    let err = LagrangianSystem::new(eom, &[("m1", 1.0), ("m2", 2.0)]).unwrap_err();
    assert_eq!(
        err.to_string(),
        "the kinetic energy is not positive for every motion at m1 = 1, m2 = 2, x = 0.77: its \
         mass matrix there is not positive definite (M = [[-1]]), so the accelerations cannot \
         be found (or the motion is not physical); check the kinetic energy's terms and the \
         constants' values (masses and inertias positive), or choose coordinates that are not \
         singular there"
    );
    Ok(())
}

#[test]
fn the_new_functions_linearize_exactly() -> R {
    // V = k x²/2 + c F(x) for each new function: Newton finds the equilibrium with the
    // exact (dual-number) Jacobian; its stiffness matches central differences of the
    // compiled force and the symbolic linear system.
    for f in [
        "sinh(x)",
        "cosh(x)",
        "tanh(2*x)",
        "asin(x/2)",
        "acos(x/2)",
        "atan(3*x)",
        "atan2(x, 2 + x^2)",
    ] {
        let mut s = Scope::new();
        s.constants(["m", "k", "c"])?;
        s.coordinate("x")?;
        let mut lm = Lagrange::new(&s)?;
        lm.kinetic_energy("m*x'^2/2")?
            .potential_energy(format!("k*x^2/2 + c*{f}").as_str())?;
        let eom = lm.equations_of_motion()?;
        let mut sys = LagrangianSystem::new(eom.clone(), &[("m", 1.5), ("k", 2.0), ("c", 0.3)])?;
        sys.set_coordinate("x", 0.1)?;
        let eq = sys.equilibrium()?;
        let lin = sys.linearize(&eq)?;
        assert!(lin.exact, "{f}");
        let mut vars: Vec<Expr> = eom.constants().to_vec();
        vars.push(eom.coordinates()[0].clone());
        let force = |x: f64| eom.forcing()[0].eval(&vars, &[1.5, 2.0, 0.3, x]);
        let h = 1e-5;
        let fd = -(force(eq[0] + h)? - force(eq[0] - h)?) / (2.0 * h);
        let exact = lin.matrices.stiffness[(0, 0)];
        assert!(
            (exact - fd).abs() < 1e-8 * exact.abs(),
            "{f}: {exact} vs {fd}"
        );
        let symbolic = sys.linear_system_anyway(&[("x", Expr::float(eq[0])?)])?;
        let k = symbolic.canonical_matrices()?.stiffness[(0, 0)];
        assert!(
            (k - exact).abs() < 1e-13 * exact.abs(),
            "{f}: {k} vs {exact}"
        );
    }
    Ok(())
}
