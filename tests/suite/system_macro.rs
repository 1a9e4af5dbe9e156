//! Systems written with `#[resonance::system]`, in a crate that depends only on
//! `resonance`: their accessors, printed form and responses against closed forms, and
//! against the same systems built with the dynamic API (bit for bit). Every warning is an
//! error here, so raw identifiers, `__hist` names and the generated code stay lint-free
//! in a student's crate.
#![deny(warnings)]

use resonance::args;
use resonance::prelude::*;

#[resonance::system]
mod mass_spring_damper {
    /// Mass of the block.
    #[constant(unit = "kg")]
    const mass: f64 = 1.0;
    #[constant(unit = "kg/s")]
    const damping: f64 = 0.0;
    #[constant(unit = "N/m")]
    const stiffness: f64 = 100.0;
    #[coordinate(unit = "m", speed = velocity)]
    const position: f64 = 0.0;
    #[speed(unit = "m/s")]
    const velocity: f64 = 0.0;
    #[canonical_coefficients]
    pub fn coefficients(stiffness: f64, mass: f64, damping: f64) -> (f64, f64, f64) {
        (mass, damping, stiffness)
    }
    #[measurement(unit = "J")]
    fn kinetic_energy(mass: f64, velocity: f64) -> f64 {
        0.5 * mass * velocity * velocity
    }
}
use mass_spring_damper::MassSpringDamper;

/// Parameters bind by name in any order: the period is 2 pi / 10 s, not the 62.8 s of
/// (k, c, m) taken by position.
#[test]
fn parameters_bind_by_name_in_any_order() -> Result<(), Error> {
    let sys = MassSpringDamper::default();
    assert!((sys.period()? - 2.0 * PI / 10.0).abs() < 1e-15);
    assert_eq!(sys.canonical_coefficients()?.as_tuple(), (1.0, 0.0, 100.0));
    // The module's functions stay callable.
    assert_eq!(
        mass_spring_damper::coefficients(3.0, 1.0, 2.0),
        (1.0, 2.0, 3.0)
    );
    Ok(())
}

/// Typed accessors and the dynamic setters read and write the one value in the model.
#[test]
fn accessors_and_dynamic_setters_share_one_value() -> Result<(), Error> {
    let mut sys = MassSpringDamper::default();
    assert_eq!(
        (sys.mass(), sys.stiffness(), sys.position()),
        (1.0, 100.0, 0.0)
    );
    sys.set_mass(4.0)?;
    assert_eq!(sys.constant("mass")?, 4.0);
    assert_eq!(sys.natural_frequency()?, 5.0);
    sys.set_constant("stiffness", 400.0)?;
    assert_eq!(sys.stiffness(), 400.0);
    sys.set_velocity(2.0)?;
    assert_eq!(sys.kinetic_energy()?, 8.0);
    let err = sys.set_damping(f64::NAN).unwrap_err().to_string();
    assert!(err.contains("damping"), "{err}");
    assert_eq!(sys.damping(), 0.0, "a refused value leaves the old one");
    let err = sys.set_constant("dampng", 2.0).unwrap_err().to_string();
    assert!(err.contains("did you mean 'damping'?"), "{err}");
    Ok(())
}

/// Declared names cannot be removed (the accessors read them); names added later can.
#[test]
fn declared_names_stay() -> Result<(), Error> {
    let mut sys = MassSpringDamper::default();
    let err = sys.remove("mass").unwrap_err().to_string();
    assert_eq!(err, "'mass' is declared in the #[system] definition of MassSpringDamper, so it cannot be removed: its accessors and functions read it; change its value with set_mass, or take it out of the definition");
    sys.add_constant("extra", 1.0)?;
    sys.remove("extra")?;
    assert_eq!(sys.mass(), 1.0);
    Ok(())
}

#[test]
fn prints_in_the_original_layout() {
    let mut sys = MassSpringDamper::default();
    sys.set_position(0.1).unwrap();
    let printed = sys.to_string();
    let expected = "\
System name: MassSpringDamper

Canonical coefficients function defined: True
Configuration plot function defined: False
Configuration update function defined: False

Constants
=========
mass = 1.00000 [kg]
damping = 0.00000 [kg/s]
stiffness = 100.00000 [N/m]

Coordinates
===========
position = 0.10000 [m]

Speeds
======
velocity = d(position)/dt = 0.00000 [m/s]

Measurements
============
kinetic_energy = 0.00000 [J]
";
    assert_eq!(printed, expected);
}

/// The exact free response is the closed form x0 cos(wn t) with its energy column.
#[test]
fn free_response_is_the_closed_form() -> Result<(), Error> {
    let mut sys = MassSpringDamper::default();
    sys.set_position(0.1)?;
    let t = sys.free_response(2.0)?;
    let (x, ke) = (t.column("position")?, t.column("kinetic_energy")?);
    for (i, &time) in t.time().iter().enumerate() {
        let v = -0.1 * 10.0 * (10.0 * time).sin();
        assert!((x[i] - 0.1 * (10.0 * time).cos()).abs() < 1e-14);
        assert!((ke[i] - 0.5 * v * v).abs() < 1e-13);
    }
    assert_eq!(t.unit("kinetic_energy")?, Some("J"));
    Ok(())
}

/// The course's quickstart names the natural frequency `fn`: a raw identifier.
#[resonance::system(name = "Tutorial")]
mod quickstart {
    #[constant(unit = "kg")]
    const m: f64 = 1.0;
    #[constant(unit = "Hz")]
    const r#fn: f64 = 1.0;
    #[constant]
    const zeta: f64 = 0.1;
    #[coordinate(unit = "m", speed = v)]
    const x: f64 = 1.0;
    #[speed]
    const v: f64 = 0.0;
    #[canonical_coefficients]
    fn coefficients(m: f64, r#fn: f64, zeta: f64) -> (f64, f64, f64) {
        let wn = 2.0 * std::f64::consts::PI * r#fn;
        (m, zeta * 2.0 * wn * m, m * wn * wn)
    }
    /// Where the block is drawn, and the path it took.
    #[configuration_drawing]
    fn draw(x: f64, x__hist: &[f64], canvas: &mut resonance::plot::Canvas) {
        canvas.rectangle((x, 0.0), 0.2, 0.2, 0.0);
        if x__hist.len() > 1 {
            canvas.polyline(x__hist.iter().map(|&h| (h, -0.2)));
        }
    }
}

#[test]
fn raw_identifiers_and_names_override() -> Result<(), Error> {
    let mut sys = quickstart::Tutorial::default();
    assert_eq!(sys.type_name(), "Tutorial");
    assert_eq!(sys.r#fn(), 1.0);
    sys.set_fn(2.0)?;
    assert_eq!(sys.constant("fn")?, 2.0);
    let wn = 4.0 * PI;
    let wd = wn * (1.0 - 0.01_f64).sqrt();
    assert!((sys.period()? - 2.0 * PI / wd).abs() < 1e-14);
    assert!(sys.model().has_configuration_drawing());
    Ok(())
}

/// A pendulum with explicit equations, a measurement and an event, against the same
/// definition written with `args!`.
#[resonance::system]
mod pendulum {
    #[constant(unit = "m/s^2")]
    const g: f64 = 9.81;
    #[constant(unit = "m")]
    const l: f64 = 1.0;
    #[coordinate(unit = "rad", speed = omega)]
    const theta: f64 = 0.5;
    #[speed(unit = "rad/s")]
    const omega: f64 = 0.0;
    #[equations]
    fn equations(omega: f64, theta: f64, l: f64, g: f64) -> [f64; 2] {
        [omega, -g / l * theta.sin()]
    }
    #[measurement(unit = "m")]
    fn height(l: f64, theta: f64) -> f64 {
        -l * theta.cos()
    }
    #[event(crossing = rising, action = record)]
    fn upright(theta: f64) -> f64 {
        theta
    }
}

fn dynamic_pendulum() -> Result<SingleDoFNonLinearSystem, Error> {
    let mut sys = SingleDoFNonLinearSystem::named("Pendulum");
    sys.add_constant("g", 9.81)?;
    sys.add_constant("l", 1.0)?;
    sys.add_coordinate_with_speed("theta", 0.5, "omega", 0.0)?;
    sys.set_equations(args!(|omega, theta, l, g| [omega, -g / l * theta.sin()]))?;
    sys.add_measurement("height", args!(|l, theta| -l * theta.cos()))?;
    sys.add_event(
        "upright",
        args!(|theta| theta),
        Crossing::Rising,
        EventAction::record(),
    )?;
    // A drawing closure reading a series, bound by its parameter names.
    sys.set_configuration_drawing(args!(|theta, theta__hist, l; canvas| {
        canvas.polyline(theta__hist.values().iter().map(|&a| (l * a.sin(), -l * a.cos())));
        canvas.circle((l * theta.sin(), -l * theta.cos()), 0.05);
    }))?;
    Ok(sys)
}

#[test]
fn macro_and_dynamic_pendulums_agree_bit_for_bit() -> Result<(), Error> {
    let mut made = pendulum::Pendulum::default();
    let mut dynamic = dynamic_pendulum()?;
    let (a, b) = (made.free_response(10.0)?, dynamic.free_response(10.0)?);
    for column in ["theta", "theta_acc", "omega", "height"] {
        assert_eq!(a.column(column)?, b.column(column)?, "{column}");
    }
    let times = |s: &dyn Fn() -> Vec<f64>| s();
    let ta = times(&|| made.events().iter().map(|e| e.time).collect());
    let tb = times(&|| dynamic.events().iter().map(|e| e.time).collect());
    assert_eq!(ta, tb);
    // Rising through zero once a period: the small-swing period is longer by the
    // amplitude's series 1 + theta0^2 / 16 + 11 theta0^4 / 3072.
    let t0 = 2.0 * PI / 9.81_f64.sqrt() * (1.0 + 0.25 / 16.0 + 11.0 * 0.0625 / 3072.0);
    assert!((ta[1] - ta[0] - t0).abs() < 2e-4, "{ta:?}");
    Ok(())
}

/// The clock pendulum (mass matrix form, joint friction, five measurements) against the
/// built-in one.
#[path = "../common/clock_system.rs"]
mod clock_system;
use clock_system::clock;

#[test]
fn clock_pendulum_matches_the_built_in_bit_for_bit() -> Result<(), Error> {
    let mut made = clock::ClockPendulumSystem::default();
    let mut built_in = resonance::systems::nonlinear_clock_pendulum();
    for sys in [&mut made as &mut dyn System, &mut built_in] {
        sys.set_coordinate("angle", 5.0_f64.to_radians())?;
        sys.set_constant("coeff_of_friction", 0.1)?;
    }
    let (a, b) = (
        made.free_response_on(10.0.into())?,
        built_in.free_response_on(10.0.into())?,
    );
    assert_eq!(a.column_names(), b.column_names());
    for column in a.column_names() {
        assert_eq!(a.column(column)?, b.column(column)?, "{column}");
    }
    assert_eq!(made.events().len(), built_in.events().len());
    assert!(!made.events().is_empty(), "the friction sticks within 10 s");
    Ok(())
}

/// Two masses between walls with canonical matrices and a forcing closure: the natural
/// frequencies sqrt(k/m) and sqrt(3k/m), and the response to a steady force by modes.
#[resonance::system]
mod two_masses {
    #[constant(unit = "kg")]
    const m: f64 = 1.0;
    #[constant(unit = "N/m")]
    const k: f64 = 100.0;
    #[constant(unit = "N")]
    const push: f64 = 10.0;
    #[coordinate(unit = "m", speed = v1)]
    const x1: f64 = 0.0;
    #[coordinate(unit = "m", speed = v2)]
    const x2: f64 = 0.0;
    #[speed]
    const v1: f64 = 0.0;
    #[speed]
    const v2: f64 = 0.0;
    #[canonical_matrices]
    #[allow(clippy::type_complexity)]
    fn matrices(m: f64, k: f64) -> ([[f64; 2]; 2], [[f64; 2]; 2], [[f64; 2]; 2]) {
        (
            [[m, 0.0], [0.0, m]],
            [[0.0, 0.0], [0.0, 0.0]],
            [[2.0 * k, -k], [-k, 2.0 * k]],
        )
    }
    #[forcing(coordinate = x1)]
    fn steady(push: f64, time: f64) -> f64 {
        if time >= 0.0 {
            push
        } else {
            0.0
        }
    }
}

#[test]
fn many_coordinates_with_matrices_and_forcing() -> Result<(), Error> {
    let mut sys = two_masses::TwoMasses::default();
    let modes = sys.undamped_modes()?;
    let w = modes.frequencies();
    assert!(
        (w[0] - 10.0).abs() < 1e-12 && (w[1] - 300.0_f64.sqrt()).abs() < 1e-12,
        "{w:?}"
    );
    assert_eq!(sys.forcing().len(), 1);
    // From rest under a steady 10 N on x1, by modes (1, 1) at 10 rad/s and (1, -1) at
    // sqrt(300) rad/s: x = 0.05 (1 - cos 10t) (1, 1) + (1/60) (1 - cos sqrt(300) t) (1, -1).
    let t = sys.forced_response(2.0)?;
    let (x1, x2) = (t.column("x1")?, t.column("x2")?);
    for (i, &time) in t.time().iter().enumerate() {
        let slow = 0.05 * (1.0 - (10.0 * time).cos());
        let fast = (1.0 - (300.0_f64.sqrt() * time).cos()) / 60.0;
        assert!((x1[i] - slow - fast).abs() < 1e-9, "x1 at {time} s");
        assert!((x2[i] - slow + fast).abs() < 1e-9, "x2 at {time} s");
    }
    Ok(())
}
