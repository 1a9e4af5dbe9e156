//! The built-in systems written with `#[system]` (mass-spring-damper, four-story
//! building, torsional pendulum, linear and nonlinear clock pendulum) against the same
//! systems built by hand on the dynamic model API, as they were before: the same printed
//! form and bit-identical trajectories, free and forced, and the same exact linearization.

use resonance::linear::{MultiDoFLinearSystem, SingleDoFLinearSystem};
use resonance::nonlinear::MassMatrixEquations;
use resonance::plot::builtin::{
    draw_base_excitation, draw_clock_pendulum, draw_four_story_building, draw_mass_spring_damper,
    draw_torsional_pendulum,
};
use resonance::prelude::*;

/// A single-DoF linear system built on the dynamic API: constants `(name, value, unit)`,
/// one coordinate (unit `coordinate_unit`) with its speed, and canonical coefficients
/// from the constants in order.
fn dynamic_single<const N: usize>(
    type_name: &str,
    constants: [(&str, f64, &str); N],
    (coordinate, coordinate_unit, speed): (&str, &str, &str),
    coefficients: fn([f64; N]) -> (f64, f64, f64),
) -> Result<SingleDoFLinearSystem, Error> {
    let mut sys = SingleDoFLinearSystem::named(type_name);
    for (name, value, unit) in constants {
        sys.add_constant(name, value)?;
        sys.set_unit(name, unit)?;
    }
    sys.add_coordinate_with_speed(coordinate, 0.0, speed, 0.0)?;
    sys.set_unit(coordinate, coordinate_unit)?;
    sys.set_canonical_coefficients(by_name(constants.map(|c| c.0), coefficients))?;
    Ok(sys)
}

/// Every column of two trajectories, bit for bit (`assert_eq!` on `f64` slices).
fn assert_identical(a: &Trajectory, b: &Trajectory, what: &str) -> Result<(), Error> {
    assert_eq!(a.column_names(), b.column_names(), "{what}");
    assert_eq!(a.time(), b.time(), "{what}: time");
    for column in a.column_names() {
        assert_eq!(a.column(column)?, b.column(column)?, "{what}: {column}");
    }
    Ok(())
}

/// The macro-built and the dynamic single-DoF system: same printed form, and the same
/// free response (underdamped, from a displaced and moving start) and sinusoidal forcing
/// response, bit for bit.
fn assert_same_single(
    mut made: SingleDoFLinearSystem,
    mut dynamic: SingleDoFLinearSystem,
    (coordinate, speed, damping): (&str, &str, &str),
) -> Result<(), Error> {
    assert_eq!(made.to_string(), dynamic.to_string());
    for sys in [&mut made, &mut dynamic] {
        sys.set_coordinate(coordinate, 0.1)?;
        sys.set_speed(speed, -0.3)?;
        let k = sys.canonical_coefficients()?.stiffness;
        // A damping that makes the run underdamped in each system's own scale.
        sys.set_constant(damping, 0.02 * k.sqrt() * sys.constant(damping)?.max(1.0))?;
    }
    assert!(made.damping_ratio()? > 0.0 && made.damping_ratio()? < 1.0);
    assert_eq!(
        made.canonical_coefficients()?,
        dynamic.canonical_coefficients()?
    );
    assert_identical(
        &*made.free_response(5.0)?,
        &*dynamic.free_response(5.0)?,
        "free response",
    )?;
    let forcing = Sine {
        amplitude: 0.5,
        frequency: 3.0,
    };
    assert_identical(
        &*made.sinusoidal_forcing_response(forcing, 5.0)?,
        &*dynamic.sinusoidal_forcing_response(forcing, 5.0)?,
        "sinusoidal forcing response",
    )
}

/// The mass-spring-damper on the dynamic API, printed as `type_name` (without drawing).
fn dynamic_mass_spring_damper(type_name: &str) -> Result<SingleDoFLinearSystem, Error> {
    dynamic_single(
        type_name,
        [
            ("mass", 1.0, "kg"),
            ("damping", 0.0, "kg/s"),
            ("stiffness", 100.0, "N/m"),
        ],
        ("position", "m", "velocity"),
        |[m, c, k]| (m, c, k),
    )
}

#[test]
fn mass_spring_damper_macro_and_dynamic_are_identical() -> Result<(), Error> {
    let mut dynamic = dynamic_mass_spring_damper("MassSpringDamperSystem")?;
    draw_mass_spring_damper(&mut dynamic)?;
    let made = resonance::systems::mass_spring_damper();
    assert_eq!(made.period()?, 2.0 * std::f64::consts::PI / 10.0);
    assert_same_single(made, dynamic, ("position", "velocity", "damping"))
}

/// The base-excitation system is the mass-spring-damper's declaration under its own name:
/// against the one built by hand, the same printed form, base response and free and
/// forced responses.
#[test]
fn base_excitation_macro_and_dynamic_are_identical() -> Result<(), Error> {
    let mut dynamic = dynamic_mass_spring_damper("BaseExcitationSystem")?;
    draw_base_excitation(&mut dynamic)?;
    let mut made = resonance::systems::base_excitation();
    assert!(made
        .to_string()
        .starts_with("System name: BaseExcitationSystem"));
    assert!(resonance::systems::mass_spring_damper()
        .to_string()
        .starts_with("System name: MassSpringDamperSystem"));
    let ground = Sine {
        amplitude: 0.01,
        frequency: 5.0,
    };
    for sys in [&mut made, &mut dynamic] {
        sys.set_constant("damping", 0.4)?;
    }
    assert_identical(
        &*made.sinusoidal_base_displacing_response(ground, 3.0)?,
        &*dynamic.sinusoidal_base_displacing_response(ground, 3.0)?,
        "base displacing response",
    )?;
    assert_same_single(made, dynamic, ("position", "velocity", "damping"))
}

#[test]
fn torsional_pendulum_macro_and_dynamic_are_identical() -> Result<(), Error> {
    let dynamic = dynamic_single(
        "TorsionalPendulumSystem",
        [
            ("rotational_inertia", 2.0, "kg m^2"),
            ("torsional_damping", 1.0, "N m s/rad"),
            ("torsional_stiffness", 8.0, "N m/rad"),
        ],
        ("torsion_angle", "rad", "torsion_angle_vel"),
        |[i, c, k]| (i, c, k),
    )?;
    let mut dynamic = dynamic;
    draw_torsional_pendulum(&mut dynamic)?;
    let made = resonance::systems::torsional_pendulum();
    assert_eq!(made.natural_frequency()?, 2.0);
    assert_same_single(
        made,
        dynamic,
        ("torsion_angle", "torsion_angle_vel", "torsional_damping"),
    )
}

#[test]
fn clock_pendulum_macro_and_dynamic_are_identical() -> Result<(), Error> {
    let mut dynamic = dynamic_single(
        "ClockPendulumSystem",
        [
            ("bob_mass", 0.1, "kg"),
            ("bob_radius", 0.03, "m"),
            ("rod_mass", 0.1, "kg"),
            ("rod_length", 0.2799, "m"),
            ("viscous_damping", 0.0, "N s/m"),
            ("acc_due_to_gravity", 9.81, "m/s^2"),
        ],
        ("angle", "rad", "angle_vel"),
        |[mb, r, mr, l, c, g]| {
            let inertia = mr * l * l / 3.0 + mb * r * r / 2.0 + mb * l * l;
            (inertia, c * l * l, g * l * (mb + mr / 2.0))
        },
    )?;
    dynamic.add_measurement(
        "bob_height",
        by_name(["rod_length", "angle"], |[l, a]| -l * a.cos()),
    )?;
    dynamic.add_measurement(
        "bob_sway",
        by_name(["rod_length", "angle"], |[l, a]| l * a.sin()),
    )?;
    dynamic.set_unit("bob_height", "m")?;
    dynamic.set_unit("bob_sway", "m")?;
    draw_clock_pendulum(&mut dynamic)?;
    let made = resonance::systems::clock_pendulum();
    assert!((made.period()? - 1.002776152425384).abs() < 1e-14);
    assert_same_single(made, dynamic, ("angle", "angle_vel", "viscous_damping"))
}

#[test]
fn four_story_building_macro_and_dynamic_are_identical() -> Result<(), Error> {
    let mut dynamic = MultiDoFLinearSystem::named("FourStoryBuildingSystem");
    for i in 1..=4 {
        dynamic.add_constant(&format!("m{i}"), 4000.0)?;
        dynamic.set_unit(&format!("m{i}"), "kg")?;
    }
    for i in 1..=4 {
        dynamic.add_constant(&format!("k{i}"), 5000.0)?;
        dynamic.set_unit(&format!("k{i}"), "N/m")?;
    }
    for (i, x0) in [0.001, 0.010, 0.020, 0.025].into_iter().enumerate() {
        let (x, v) = (format!("x{}", i + 1), format!("v{}", i + 1));
        dynamic.add_coordinate_with_speed(&x, x0, &v, 0.0)?;
        dynamic.set_unit(&x, "m")?;
    }
    dynamic.set_canonical_matrices(by_name(
        ["m1", "m2", "m3", "m4", "k1", "k2", "k3", "k4"],
        |[m1, m2, m3, m4, k1, k2, k3, k4]| {
            let mass = nalgebra::DMatrix::from_diagonal(&nalgebra::dvector![m1, m2, m3, m4]);
            #[rustfmt::skip]
            let stiffness = nalgebra::DMatrix::from_row_slice(4, 4, &[
                k1 + k2, -k2, 0.0, 0.0,
                -k2, k2 + k3, -k3, 0.0,
                0.0, -k3, k3 + k4, -k4,
                0.0, 0.0, -k4, k4,
            ]);
            (mass, nalgebra::DMatrix::zeros(4, 4), stiffness)
        },
    ))?;
    draw_four_story_building(&mut dynamic)?;
    let mut made = resonance::systems::four_story_building();
    assert_eq!(made.to_string(), dynamic.to_string());
    assert_eq!(made.canonical_matrices()?, dynamic.canonical_matrices()?);
    // A floor set moving, and different stiffnesses, so no symmetry hides a swapped term.
    for sys in [&mut made, &mut dynamic] {
        sys.set_speed("v2", 0.01)?;
        sys.set_constant("k3", 7000.0)?;
        sys.set_constant("m1", 3000.0)?;
    }
    assert_identical(
        &*made.free_response(30.0)?,
        &*dynamic.free_response(30.0)?,
        "free response",
    )?;
    for sys in [&mut made, &mut dynamic] {
        sys.set_at_rest();
        sys.add_forcing("x4", Forcing::step(100.0, 0.5))?;
    }
    assert_identical(
        &*made.forced_response(30.0)?,
        &*dynamic.forced_response(30.0)?,
        "forced response",
    )
}

#[path = "../common/clock_dynamic.rs"]
mod clock_dynamic;

#[test]
fn nonlinear_clock_pendulum_macro_and_dynamic_are_identical() -> Result<(), Error> {
    let mut made = resonance::systems::clock_pendulum_nonlinear();
    let mut dynamic = clock_dynamic::hand_written()?;
    assert_eq!(made.to_string(), dynamic.to_string());
    // Friction off and on, from rest at 5 degrees and from a large, moving start; with
    // friction the joint sticks, so the runs cross the stick-slip switches too.
    for (mu, angle, rate) in [(0.0, 5.0, 0.0), (0.1, 5.0, 0.0), (0.1, 60.0, -2.0)] {
        for sys in [&mut made, &mut dynamic] {
            sys.set_constant("coeff_of_friction", mu)?;
            sys.set_coordinate("angle", f64::to_radians(angle))?;
            sys.set_speed("angle_vel", rate)?;
        }
        let what = format!("mu = {mu}, angle = {angle} deg, rate = {rate} rad/s");
        assert_identical(
            &*made.free_response(10.0)?,
            &*dynamic.free_response(10.0)?,
            &what,
        )?;
        let times = |s: &SingleDoFNonLinearSystem| -> Vec<f64> {
            s.events().iter().map(|e| e.time).collect()
        };
        assert_eq!(times(&made), times(&dynamic), "{what}: events");
        assert_eq!(mu > 0.0, !made.events().is_empty(), "{what}: sticking");
    }
    Ok(())
}

#[test]
fn nonlinear_clock_pendulum_linearizes_exactly_to_the_linear_clock() -> Result<(), Error> {
    let mut made = resonance::systems::clock_pendulum_nonlinear();
    let mut dynamic = clock_dynamic::hand_written()?;
    // The same equations attached as a plain `f64` closure.
    let mut plain = clock_dynamic::hand_written()?;
    plain.set_mass_matrix_equations(by_name(clock_dynamic::EQUATION_NAMES, |a| {
        clock_dynamic::ClockEquations.mass_and_forces(a)
    }))?;
    // Away from the defaults, so that a constant bound to the wrong name would show.
    let (mb, r, mr, l, g) = (0.25, 0.04, 0.07, 0.5, 9.79);
    for sys in [&mut made as &mut dyn System, &mut dynamic, &mut plain] {
        for (name, value) in [
            ("bob_mass", mb),
            ("bob_radius", r),
            ("rod_mass", mr),
            ("rod_length", l),
            ("acc_due_to_gravity", g),
            ("coeff_of_friction", 0.1),
        ] {
            sys.set_constant(name, value)?;
        }
    }
    let a = made.linearize(&[0.0])?;
    let b = dynamic.linearize(&[0.0])?;
    assert!(a.exact && b.exact, "dual-number derivatives in both");
    assert_eq!(a.error_estimate, 0.0);
    assert_eq!(a.matrices, b.matrices);
    // The closed form: I θ'' + g L (m_b + m_r / 2) θ = 0, no damping (friction is left out).
    let inertia = mr * l * l / 3.0 + mb * r * r / 2.0 + mb * l * l;
    let stiffness = g * l * (mb + mr / 2.0);
    assert_eq!(a.matrices.mass[(0, 0)], inertia);
    assert_eq!(a.matrices.damping[(0, 0)], 0.0);
    assert_eq!(a.matrices.stiffness[(0, 0)], stiffness);
    // The linear built-in clock has the same coefficients, exactly.
    let mut linear = resonance::systems::clock_pendulum();
    for (name, value) in [
        ("bob_mass", mb),
        ("bob_radius", r),
        ("rod_mass", mr),
        ("rod_length", l),
        ("acc_due_to_gravity", g),
    ] {
        linear.set_constant(name, value)?;
    }
    let c = linear.canonical_coefficients()?;
    assert_eq!((c.mass, c.damping, c.stiffness), (inertia, 0.0, stiffness));
    // The same equations written on `f64` are differentiated numerically: close, not exact.
    let numeric = plain.linearize(&[0.0])?;
    assert!(!numeric.exact);
    let k = numeric.matrices.stiffness[(0, 0)];
    assert!(
        (k - stiffness).abs() < 1e-7 * stiffness,
        "{k} vs {stiffness}"
    );
    assert!(numeric.error_estimate > 0.0);
    Ok(())
}
