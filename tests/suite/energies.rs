//! Systems written from their energies with `#[system]` (`#[kinetic]`, `#[potential]`,
//! `#[dissipation]`, `#[generalized_force]`): equations derived at compile time, checked
//! against closed-form linearizations (the book on a cup, the ball-channel pendulum, the
//! n-link pendulum) and against the run-time derivation (`LagrangianSystem`) of the same
//! energies, at random states and along a simulation.

use resonance::derived::LagrangianSystem;
use resonance::prelude::*;
use resonance::sym::{Lagrange, Scope};
use resonance::Group;

type R = Result<(), Box<dyn std::error::Error>>;

// A seeded generator (SplitMix64) of reproducible random states.
use resonance_testing::Draw as Rng;

/// The run-time derivation of the same energies, with the same constants.
fn run_time(
    constants: &[(&str, f64)],
    coordinates: &[(&str, &str)],
    kinetic: &str,
    potential: &str,
) -> Result<LagrangianSystem, Box<dyn std::error::Error>> {
    let mut s = Scope::new();
    s.constants(constants.iter().map(|(n, _)| *n))?;
    for (q, u) in coordinates {
        s.coordinate_with_speed(q, u)?;
    }
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy(kinetic)?.potential_energy(potential)?;
    Ok(LagrangianSystem::new(lm.equations_of_motion()?, constants)?)
}

/// The right-hand sides of `a` and `b` agree at five random states: to 1e-14 relative to
/// the larger of 1 and the entry (the entries are O(1) to O(100)).
fn same_right_hand_sides(
    a: &mut impl NonLinearSystem,
    b: &mut impl NonLinearSystem,
    seed: u64,
) -> R {
    let mut rng = Rng(seed);
    let names = |group| -> Vec<String> {
        let p = a.model().parameters();
        p.names(group).map(str::to_string).collect()
    };
    let (coordinates, speeds) = (names(Group::Coordinate), names(Group::Speed));
    for _ in 0..5 {
        for q in &coordinates {
            let x = rng.within(std::f64::consts::PI);
            a.set_coordinate(q, x)?;
            b.set_coordinate(q, x)?;
        }
        for u in &speeds {
            let v = rng.within(3.0);
            a.set_speed(u, v)?;
            b.set_speed(u, v)?;
        }
        let (da, db) = (a.derivatives(0.3)?, b.derivatives(0.3)?);
        assert_eq!(da.len(), db.len());
        for (i, (x, y)) in da.iter().zip(&db).enumerate() {
            let tolerance = 1e-14 * y.abs().max(1.0);
            assert!((x - y).abs() <= tolerance, "entry {i}: {x} against {y}");
        }
    }
    Ok(())
}

/// `|a - b| <= 1e-12 |b|` for every entry; a zero entry within 1e-12 of the largest.
fn close_matrix(name: &str, got: &DMatrix<f64>, expected: &DMatrix<f64>) {
    assert_eq!(got.shape(), expected.shape(), "{name}");
    let largest = expected.abs().max();
    for (g, e) in got.iter().zip(expected.iter()) {
        let scale = if *e == 0.0 { largest } else { e.abs() };
        assert!(
            (g - e).abs() <= 1e-12 * scale,
            "{name}: {got} against {expected}"
        );
    }
}

/// The double pendulum: two equal links of mass m at their ends, absolute angles.
#[resonance::system]
mod double_pendulum {
    #[constant(unit = "kg")]
    const m: f64 = 1.0;
    #[constant(unit = "m")]
    const l: f64 = 0.8;
    #[constant(unit = "m/s^2")]
    const g: f64 = 9.81;
    #[coordinate(unit = "rad", speed = u1)]
    const q1: f64 = 0.0;
    #[speed(unit = "rad/s")]
    const u1: f64 = 0.0;
    #[coordinate(unit = "rad", speed = u2)]
    const q2: f64 = 0.0;
    #[speed(unit = "rad/s")]
    const u2: f64 = 0.0;

    #[kinetic(unit = "J")]
    fn kinetic_energy(m: f64, l: f64, q1: f64, q2: f64, u1: f64, u2: f64) -> f64 {
        let vx1 = l * q1.cos() * u1;
        let vy1 = l * q1.sin() * u1;
        let vx2 = vx1 + l * q2.cos() * u2;
        let vy2 = vy1 + l * q2.sin() * u2;
        m * (vx1.powi(2) + vy1.powi(2) + vx2.powi(2) + vy2.powi(2)) / 2.0
    }

    #[potential(unit = "J")]
    pub fn potential_energy(m: f64, g: f64, l: f64, q1: f64, q2: f64) -> f64 {
        let y1 = -l * f64::cos(q1);
        let y2 = y1 - l * f64::cos(q2);
        m * g * (y1 + y2)
    }
}

use double_pendulum::DoublePendulum;

const DOUBLE_KINETIC: &str = "m*((l*cos(q1)*u1)^2 + (l*sin(q1)*u1)^2 \
    + (l*cos(q1)*u1 + l*cos(q2)*u2)^2 + (l*sin(q1)*u1 + l*sin(q2)*u2)^2)/2";
const DOUBLE_POTENTIAL: &str = "m*g*(-l*cos(q1) - l*cos(q1) - l*cos(q2))";

fn run_time_double() -> Result<LagrangianSystem, Box<dyn std::error::Error>> {
    run_time(
        &[("m", 1.0), ("l", 0.8), ("g", 9.81)],
        &[("q1", "u1"), ("q2", "u2")],
        DOUBLE_KINETIC,
        DOUBLE_POTENTIAL,
    )
}

/// M_ij = m l² (n − max(i, j) + 1), K = diag(m g l (n − i + 1)), 1-based.
fn chain_matrices(n: usize, m: f64, l: f64, g: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let mass = DMatrix::from_fn(n, n, |i, j| m * l * l * (n - i.max(j)) as f64);
    let stiffness = DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            m * g * l * (n - i) as f64
        } else {
            0.0
        }
    });
    (mass, stiffness)
}

#[test]
fn double_pendulum_linearizes_to_the_closed_form() -> R {
    let sys = DoublePendulum::default();
    let linear = sys.linear_system(&[])?;
    let matrices = linear.canonical_matrices()?;
    let (mass, stiffness) = chain_matrices(2, 1.0, 0.8, 9.81);
    close_matrix("M", &matrices.mass, &mass);
    close_matrix("K", &matrices.stiffness, &stiffness);
    assert_eq!(matrices.damping.abs().max(), 0.0);
    let modes = linear.undamped_modes()?;
    let (g, l) = (9.81, 0.8);
    let sqrt2 = 2.0_f64.sqrt();
    for (got, expected) in modes.frequencies().iter().zip([
        ((2.0 - sqrt2) * g / l).sqrt(),
        ((2.0 + sqrt2) * g / l).sqrt(),
    ]) {
        assert!(
            (got - expected).abs() <= 1e-12 * expected,
            "{got} against {expected}"
        );
    }
    // The constants stay settable: a longer pendulum, the frequencies scale with 1/√l.
    let mut sys = sys;
    sys.set_l(3.2)?;
    let slow = sys.linear_system(&[])?.undamped_modes()?.frequencies()[0];
    assert!((slow - ((2.0 - sqrt2) * g / 3.2).sqrt()).abs() <= 1e-12 * slow);
    // Upside down is an equilibrium too, an unstable one: K changes sign.
    let up = sys.linear_system(&[("q1", std::f64::consts::PI), ("q2", std::f64::consts::PI)])?;
    let (_, stiffness) = chain_matrices(2, 1.0, 3.2, 9.81);
    close_matrix(
        "K upright",
        &(-up.canonical_matrices()?.stiffness),
        &stiffness,
    );
    Ok(())
}

#[test]
fn double_pendulum_right_hand_side_equals_the_run_time_derivation() -> R {
    same_right_hand_sides(&mut DoublePendulum::default(), &mut run_time_double()?, 7)
}

#[test]
fn double_pendulum_simulation_equals_the_run_time_one() -> R {
    let mut a = DoublePendulum::default();
    let mut b = run_time_double()?;
    for (name, value) in [("q1", 1.2), ("q2", -0.7)] {
        a.set_coordinate(name, value)?;
        b.set_coordinate(name, value)?;
    }
    a.set_speed("u2", 0.5)?;
    b.set_speed("u2", 0.5)?;
    let (ta, tb) = (a.free_response(5.0)?, b.free_response(5.0)?);
    for column in ["q1", "q2", "u1", "u2"] {
        let d = resonance_testing::max_diff(ta.column(column)?, tb.column(column)?);
        assert!(d < 1e-9, "{column}: {d}");
    }
    // The energies are measurements, and their sum is conserved by the motion.
    let (t, v) = (ta.column("kinetic_energy")?, ta.column("potential_energy")?);
    let e0 = t[0] + v[0];
    let drift = t
        .iter()
        .zip(v)
        .map(|(t, v)| (t + v - e0).abs())
        .fold(0.0, f64::max);
    assert!(drift < 1e-5 * e0.abs(), "energy drift {drift}");
    assert_eq!(
        a.potential_energy()?,
        double_pendulum::potential_energy(1.0, 9.81, 0.8, 1.2, -0.7)
    );
    Ok(())
}

#[test]
fn the_derived_equations_and_the_generated_source_can_be_read() {
    // The textbook equations of the double pendulum with equal links.
    assert_eq!(
        DoublePendulum::EQUATIONS.trim_end(),
        "2*l^2*m*u1' + l^2*m*u2'*cos(q1 - q2) + l^2*m*u2^2*sin(q1 - q2) + 2*g*l*m*sin(q1) = 0\n\
         l^2*m*u2' + l^2*m*u1'*cos(q1 - q2) - l^2*m*u1^2*sin(q1 - q2) + g*l*m*sin(q2) = 0"
    );
    assert!(DoublePendulum::EQUATIONS_LATEX.contains(r"\cos"));
    assert!(DoublePendulum::GENERATED_SOURCE.contains("pub fn rhs("));
}

#[test]
fn an_operating_point_that_is_no_equilibrium_is_refused() {
    let sys = DoublePendulum::default();
    let e = sys.linear_system(&[("q1", 0.3)]).unwrap_err().to_string();
    assert!(
        e.starts_with("the operating point q1 = 0.3, q2 = 0, u1 = 0, u2 = 0 is not an equilibrium for the current constants: the generalized forces there do not vanish (on q1: -"),
        "{e}"
    );
    let e = sys.linear_system(&[("q3", 0.0)]).unwrap_err().to_string();
    assert!(e.contains("'q3'") && e.contains("did you mean"), "{e}");
}

/// The book rocking on a cup (spec 1.1): T and V of a book of thickness t and length l
/// rolling without slip on a cylinder of radius r.
#[resonance::system]
mod book_on_cup {
    #[constant(unit = "m")]
    const thickness: f64 = 0.029;
    #[constant(unit = "m")]
    const length: f64 = 0.238;
    #[constant(unit = "m")]
    const radius: f64 = 0.042;
    #[constant(unit = "kg")]
    const mass: f64 = 1.058;
    #[constant(unit = "m/s^2")]
    const g: f64 = 9.81;
    #[coordinate(unit = "rad", speed = book_angle_vel)]
    const book_angle: f64 = 0.0;
    #[speed(unit = "rad/s")]
    const book_angle_vel: f64 = 0.0;

    #[kinetic]
    fn kinetic(
        mass: f64,
        thickness: f64,
        length: f64,
        radius: f64,
        book_angle: f64,
        book_angle_vel: f64,
    ) -> f64 {
        let inertia =
            thickness.powi(2) / 3.0 + length.powi(2) / 12.0 + (radius * book_angle).powi(2);
        mass * inertia * book_angle_vel.powi(2) / 2.0
    }

    #[potential]
    fn potential(mass: f64, g: f64, thickness: f64, radius: f64, book_angle: f64) -> f64 {
        let height =
            (radius + thickness / 2.0) * book_angle.cos() + radius * book_angle * book_angle.sin();
        mass * g * height
    }
}

#[test]
fn book_on_cup_linearizes_to_the_original_coefficients() -> R {
    let mut sys = book_on_cup::BookOnCup::default();
    let linear = sys.linear_system(&[])?;
    let m = linear.canonical_matrices()?;
    let (t, l, r, mass, g) = (0.029, 0.238, 0.042, 1.058, 9.81);
    close_matrix(
        "M",
        &m.mass,
        &DMatrix::from_element(1, 1, mass * (t * t / 3.0 + l * l / 12.0)),
    );
    close_matrix(
        "K",
        &m.stiffness,
        &DMatrix::from_element(1, 1, mass * g * (r - t / 2.0)),
    );
    // The original's natural frequency and period at the defaults.
    let wn = linear.undamped_modes()?.frequencies()[0];
    assert!((wn - 7.344917083199248).abs() <= 1e-12 * wn, "{wn}");
    let mut run = run_time(
        &[
            ("thickness", t),
            ("length", l),
            ("radius", r),
            ("mass", mass),
            ("g", g),
        ],
        &[("book_angle", "book_angle_vel")],
        "mass*(thickness^2/3 + length^2/12 + (radius*book_angle)^2)*book_angle_vel^2/2",
        "mass*g*((radius + thickness/2)*cos(book_angle) + radius*book_angle*sin(book_angle))",
    )?;
    same_right_hand_sides(&mut sys, &mut run, 11)
}

/// The ball-channel pendulum (spec 1.9, 1.10), from notebook 10's Lagrangian.
#[resonance::system]
mod ball_channel {
    #[constant(unit = "kg")]
    const mp: f64 = 0.012;
    #[constant(unit = "kg")]
    const mb: f64 = 0.0035;
    #[constant(unit = "m")]
    const r: f64 = 0.1;
    #[constant(unit = "m")]
    const l: f64 = 0.2;
    #[constant(unit = "m/s^2")]
    const g: f64 = 9.81;
    #[coordinate(unit = "rad", speed = alpha)]
    const theta: f64 = 0.17453292519943295;
    #[speed(unit = "rad/s")]
    const alpha: f64 = 0.0;
    #[coordinate(unit = "rad", speed = beta)]
    const phi: f64 = -0.17453292519943295;
    #[speed(unit = "rad/s")]
    const beta: f64 = 0.0;

    #[kinetic]
    fn kinetic(
        mp: f64,
        mb: f64,
        r: f64,
        l: f64,
        theta: f64,
        phi: f64,
        alpha: f64,
        beta: f64,
    ) -> f64 {
        let vx = -r * alpha * theta.cos() + r * beta * (theta + phi).cos();
        let vy = -r * alpha * theta.sin() + r * beta * (theta + phi).sin();
        mp * (l * alpha).powi(2) / 2.0 + mb / 2.0 * (vx.powi(2) + vy.powi(2))
    }

    #[potential]
    fn potential(mp: f64, mb: f64, r: f64, l: f64, g: f64, theta: f64, phi: f64) -> f64 {
        mp * g * (l - l * theta.cos()) + mb * g * (l + r * theta.cos() - r * (theta + phi).cos())
    }
}

#[test]
fn ball_channel_pendulum_linearizes_to_the_original_matrices() -> R {
    let mut sys = ball_channel::BallChannel::default();
    let linear = sys.linear_system(&[])?;
    let m = linear.canonical_matrices()?;
    let (mp, mb, r, l, g) = (0.012, 0.0035, 0.1, 0.2, 9.81);
    let mass = DMatrix::from_row_slice(
        2,
        2,
        &[
            mp * l * l + mb * r * r,
            -mb * r * r,
            -mb * r * r,
            mb * r * r,
        ],
    );
    let stiffness =
        DMatrix::from_row_slice(2, 2, &[g * l * mp, g * mb * r, g * mb * r, g * mb * r]);
    close_matrix("M", &m.mass, &mass);
    close_matrix("K", &m.stiffness, &stiffness);
    let w = linear.undamped_modes()?.frequencies().to_vec();
    for (got, expected) in w.iter().zip([5.43672938835891, 11.79200358538593]) {
        assert!(
            (got - expected).abs() <= 1e-12 * expected,
            "{got} against {expected}"
        );
    }
    // The deviations start from the defaults (the operating point is the bottom).
    assert_eq!(linear.coordinate("phi")?, -10.0_f64.to_radians());
    let mut run = run_time(
        &[("mp", mp), ("mb", mb), ("r", r), ("l", l), ("g", g)],
        &[("theta", "alpha"), ("phi", "beta")],
        "mp*(l*alpha)^2/2 + mb/2*((-r*alpha*cos(theta) + r*beta*cos(theta + phi))^2 \
         + (-r*alpha*sin(theta) + r*beta*sin(theta + phi))^2)",
        "mp*g*(l - l*cos(theta)) + mb*g*(l + r*cos(theta) - r*cos(theta + phi))",
    )?;
    same_right_hand_sides(&mut sys, &mut run, 13)
}

/// The 5-link pendulum: equal links, absolute angles.
#[resonance::system]
mod five_link {
    #[constant(unit = "kg")]
    const m: f64 = 0.5;
    #[constant(unit = "m")]
    const l: f64 = 0.3;
    #[constant(unit = "m/s^2")]
    const g: f64 = 9.81;
    #[coordinate(speed = u1)]
    const q1: f64 = 0.0;
    #[speed]
    const u1: f64 = 0.0;
    #[coordinate(speed = u2)]
    const q2: f64 = 0.0;
    #[speed]
    const u2: f64 = 0.0;
    #[coordinate(speed = u3)]
    const q3: f64 = 0.0;
    #[speed]
    const u3: f64 = 0.0;
    #[coordinate(speed = u4)]
    const q4: f64 = 0.0;
    #[speed]
    const u4: f64 = 0.0;
    #[coordinate(speed = u5)]
    const q5: f64 = 0.0;
    #[speed]
    const u5: f64 = 0.0;

    #[kinetic]
    fn kinetic(
        m: f64,
        l: f64,
        q1: f64,
        q2: f64,
        q3: f64,
        q4: f64,
        q5: f64,
        u1: f64,
        u2: f64,
        u3: f64,
        u4: f64,
        u5: f64,
    ) -> f64 {
        let x1 = l * q1.cos() * u1;
        let y1 = l * q1.sin() * u1;
        let x2 = x1 + l * q2.cos() * u2;
        let y2 = y1 + l * q2.sin() * u2;
        let x3 = x2 + l * q3.cos() * u3;
        let y3 = y2 + l * q3.sin() * u3;
        let x4 = x3 + l * q4.cos() * u4;
        let y4 = y3 + l * q4.sin() * u4;
        let x5 = x4 + l * q5.cos() * u5;
        let y5 = y4 + l * q5.sin() * u5;
        m / 2.0
            * (x1 * x1
                + y1 * y1
                + x2 * x2
                + y2 * y2
                + x3 * x3
                + y3 * y3
                + x4 * x4
                + y4 * y4
                + x5 * x5
                + y5 * y5)
    }

    #[potential]
    fn potential(m: f64, l: f64, g: f64, q1: f64, q2: f64, q3: f64, q4: f64, q5: f64) -> f64 {
        let y1 = -l * q1.cos();
        let y2 = y1 - l * q2.cos();
        let y3 = y2 - l * q3.cos();
        let y4 = y3 - l * q4.cos();
        let y5 = y4 - l * q5.cos();
        m * g * (y1 + y2 + y3 + y4 + y5)
    }
}

/// The n-link pendulum's energies as text for the run-time derivation.
fn chain_energies(n: usize) -> (String, String) {
    let (mut t, mut v) = (Vec::new(), Vec::new());
    for i in 1..=n {
        let vx: Vec<String> = (1..=i).map(|j| format!("l*cos(q{j})*u{j}")).collect();
        let vy: Vec<String> = (1..=i).map(|j| format!("l*sin(q{j})*u{j}")).collect();
        t.push(format!("({})^2 + ({})^2", vx.join(" + "), vy.join(" + ")));
        let y: Vec<String> = (1..=i).map(|j| format!("l*cos(q{j})")).collect();
        v.push(format!("-({})", y.join(" + ")));
    }
    (
        format!("m/2*({})", t.join(" + ")),
        format!("m*g*({})", v.join(" + ")),
    )
}

#[test]
fn five_link_pendulum_linearizes_to_the_closed_form() -> R {
    let mut sys = five_link::FiveLink::default();
    let linear = sys.linear_system(&[])?;
    let m = linear.canonical_matrices()?;
    let (mass, stiffness) = chain_matrices(5, 0.5, 0.3, 9.81);
    close_matrix("M", &m.mass, &mass);
    close_matrix("K", &m.stiffness, &stiffness);
    let (t, v) = chain_energies(5);
    let names: Vec<(String, String)> = (1..=5)
        .map(|i| (format!("q{i}"), format!("u{i}")))
        .collect();
    let names: Vec<(&str, &str)> = names
        .iter()
        .map(|(q, u)| (q.as_str(), u.as_str()))
        .collect();
    let mut run = run_time(&[("m", 0.5), ("l", 0.3), ("g", 9.81)], &names, &t, &v)?;
    same_right_hand_sides(&mut sys, &mut run, 17)
}

/// A damped pendulum driven by a torque: Rayleigh's dissipation function and a
/// time-dependent generalized force.
#[resonance::system]
mod driven_pendulum {
    #[constant(unit = "kg")]
    const m: f64 = 0.7;
    #[constant(unit = "m")]
    const l: f64 = 0.5;
    #[constant(unit = "m/s^2")]
    const g: f64 = 9.81;
    #[constant(unit = "N m s/rad")]
    const c: f64 = 0.05;
    #[constant(unit = "N m")]
    const torque: f64 = 0.2;
    #[constant(unit = "rad/s")]
    const w: f64 = 3.0;
    #[coordinate(unit = "rad", speed = omega)]
    const theta: f64 = 0.0;
    #[speed(unit = "rad/s")]
    const omega: f64 = 0.0;

    #[kinetic]
    fn kinetic(m: f64, l: f64, omega: f64) -> f64 {
        m * (l * omega).powi(2) / 2.0
    }

    #[potential]
    fn potential(m: f64, g: f64, l: f64, theta: f64) -> f64 {
        -m * g * l * theta.cos()
    }

    #[dissipation]
    fn dissipation(c: f64, omega: f64) -> f64 {
        c * omega.powi(2) / 2.0
    }

    #[generalized_force(coordinate = theta)]
    fn drive(torque: f64, w: f64, time: f64) -> f64 {
        torque * (w * time).cos()
    }
}

#[test]
fn dissipation_and_a_driving_torque_reach_the_linear_system() -> R {
    let mut sys = driven_pendulum::DrivenPendulum::default();
    let (m, l, g, c, torque, w) = (0.7, 0.5, 9.81, 0.05, 0.2, 3.0);
    let mut linear = sys.linear_system(&[])?;
    let matrices = linear.canonical_matrices()?;
    close_matrix("M", &matrices.mass, &DMatrix::from_element(1, 1, m * l * l));
    close_matrix("C", &matrices.damping, &DMatrix::from_element(1, 1, c));
    close_matrix(
        "K",
        &matrices.stiffness,
        &DMatrix::from_element(1, 1, m * g * l),
    );
    // The torque is the linear system's forcing, and its forced response from rest is
    // the closed form of a damped oscillator driven at w.
    let t = linear.forced_response(8.0)?;
    let mut reference = resonance_testing::msd(m * l * l, c, m * g * l, 0.0, 0.0);
    reference.add_forcing(
        "x",
        Forcing::function(by_name(["time"], move |[t]| torque * (w * t).cos())),
    )?;
    let r = reference.forced_response(8.0)?;
    let d = resonance_testing::max_diff(t.column("theta")?, r.column("x")?);
    assert!(d < 1e-9, "{d}");
    // The nonlinear equations against the run-time derivation, at random states and times.
    let mut s = Scope::new();
    s.constants(["m", "l", "g", "c", "torque", "w"])?;
    s.coordinate_with_speed("theta", "omega")?;
    let mut lm = Lagrange::new(&s)?;
    lm.kinetic_energy("m*(l*omega)^2/2")?
        .potential_energy("-m*g*l*cos(theta)")?
        .dissipation("c*omega^2/2")?
        .generalized_force("theta", "torque*cos(w*time)")?;
    let values = [
        ("m", m),
        ("l", l),
        ("g", g),
        ("c", c),
        ("torque", torque),
        ("w", w),
    ];
    let mut run = LagrangianSystem::new(lm.equations_of_motion()?, &values)?;
    same_right_hand_sides(&mut sys, &mut run, 19)
}
