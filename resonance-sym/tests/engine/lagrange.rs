//! Lagrange's method against SymPy's LagrangesMethod (fixtures written by
//! scripts/sympy_reference.py), the n-link pendulum's closed-form linearization, printing,
//! and the messages of bad input.

use resonance_sym::{EquationsOfMotion, Error, Expr, Lagrange, Program, Scope};
use serde_json::Value;

const FIXTURES: &str = include_str!("../../../tests/fixtures/lagrange_sympy.json");

fn strings(v: &Value) -> Vec<String> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_str().unwrap().to_string())
        .collect()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(numbers).collect()
}

/// |a - b| <= 1e-12 max|b| over the whole matrix.
fn assert_close(what: &str, got: &[Vec<f64>], want: &[Vec<f64>]) {
    let scale = want.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert_eq!(g.len(), w.len(), "{what}: row {i} length");
        for (j, (a, b)) in g.iter().zip(w).enumerate() {
            assert!(
                (a - b).abs() <= 1e-12 * scale,
                "{what} ({i}, {j}): {a} vs SymPy {b} (scale {scale})"
            );
        }
    }
    assert_eq!(got.len(), want.len(), "{what}: rows");
}

/// Derives the fixture system's equations from its text.
fn derive(system: &Value) -> (EquationsOfMotion, Vec<Expr>, Vec<String>) {
    let mut s = Scope::new();
    let constants = strings(&system["constants"]);
    let c = s.constants(constants.iter().map(String::as_str)).unwrap();
    let q = strings(&system["coordinates"]);
    let u = strings(&system["speeds"]);
    for (q, u) in q.iter().zip(&u) {
        s.coordinate_with_speed(q, u).unwrap();
    }
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy(system["kinetic"].as_str().unwrap())
        .unwrap()
        .potential_energy(system["potential"].as_str().unwrap())
        .unwrap()
        .dissipation(system["dissipation"].as_str().unwrap())
        .unwrap();
    for (name, force) in system["forces"].as_object().unwrap() {
        lm.generalized_force(name, force.as_str().unwrap()).unwrap();
    }
    (lm.equations_of_motion().unwrap(), c, q)
}

fn square(flat: &[f64], n: usize) -> Vec<Vec<f64>> {
    flat.chunks(n).map(<[f64]>::to_vec).collect()
}

#[test]
fn equations_of_motion_match_sympy() {
    let fixtures: Value = serde_json::from_str(FIXTURES).unwrap();
    let systems = fixtures["systems"].as_array().unwrap();
    assert_eq!(systems.len(), 8);
    for system in systems {
        let name = system["name"].as_str().unwrap();
        let (eom, constants, _) = derive(system);
        let n = eom.coordinates().len();
        let mut inputs = constants.clone();
        inputs.extend(eom.coordinates().iter().cloned());
        inputs.extend(eom.speeds().iter().cloned());
        inputs.push(Expr::time());
        let mut outputs: Vec<Expr> = eom.mass_matrix().iter().flatten().cloned().collect();
        outputs.extend(eom.forcing().iter().cloned());
        let mut program = Program::compile(&outputs, &inputs).unwrap();
        let cases = system["cases"].as_array().unwrap();
        assert!(cases.len() >= 3);
        for case in cases {
            let mut x = numbers(&case["constants"]);
            x.extend(numbers(&case["coordinates"]));
            x.extend(numbers(&case["speeds"]));
            x.push(case["time"].as_f64().unwrap());
            let mut out = vec![0.0; n * n + n];
            program.eval(&x, &mut out).unwrap();
            assert_close(
                &format!("{name}: mass matrix"),
                &square(&out[..n * n], n),
                &matrix(&case["mass_matrix"]),
            );
            assert_close(
                &format!("{name}: forcing"),
                &[out[n * n..].to_vec()],
                &[numbers(&case["forcing"])],
            );
        }
    }
}

#[test]
fn linearizations_match_sympy() {
    let fixtures: Value = serde_json::from_str(FIXTURES).unwrap();
    for system in fixtures["systems"].as_array().unwrap() {
        let name = system["name"].as_str().unwrap();
        let (eom, constants, coordinates) = derive(system);
        let speeds = strings(&system["speeds"]);
        let n = coordinates.len();
        for case in system["linearizations"].as_array().unwrap() {
            // Random operating points (not equilibria): SymPy linearizes about them with
            // the accelerations zero, as linearize_anyway does.
            let qv = numbers(&case["coordinates"]);
            let uv = numbers(&case["speeds"]);
            let point: Vec<(&str, Expr)> = coordinates
                .iter()
                .chain(&speeds)
                .zip(qv.iter().chain(&uv))
                .map(|(name, &x)| (name.as_str(), Expr::float(x).unwrap()))
                .collect();
            let lin = eom.linearize_anyway(&point).unwrap();
            assert!(!lin.is_equilibrium() || lin.is_time_varying());
            // The fixture's matrices are at time 0 (only the varying-length pendulum's
            // depend on time).
            let mut c = numbers(&case["constants"]);
            c.push(0.0);
            let mut vars = constants.clone();
            vars.push(Expr::time());
            let eval = |m: &[Vec<Expr>]| -> Vec<Vec<f64>> {
                m.iter()
                    .map(|row| row.iter().map(|e| e.eval(&vars, &c).unwrap()).collect())
                    .collect()
            };
            assert_close(
                &format!("{name}: M"),
                &eval(lin.mass()),
                &matrix(&case["mass"]),
            );
            assert_close(
                &format!("{name}: C"),
                &eval(lin.damping()),
                &matrix(&case["damping"]),
            );
            assert_close(
                &format!("{name}: K"),
                &eval(lin.stiffness()),
                &matrix(&case["stiffness"]),
            );
            assert_eq!(lin.mass().len(), n);
        }
    }
}

/// Energies of the n-link pendulum (absolute angles, equal links of mass m, length l).
fn chain(n: usize) -> (Scope, String, String) {
    let mut s = Scope::new();
    s.constants(["m", "l", "g"]).unwrap();
    for i in 1..=n {
        s.coordinate_with_speed(&format!("q{i}"), &format!("u{i}"))
            .unwrap();
    }
    let (mut t, mut v) = (Vec::new(), Vec::new());
    for i in 1..=n {
        let vx: Vec<String> = (1..=i).map(|j| format!("cos(q{j})*u{j}")).collect();
        let vy: Vec<String> = (1..=i).map(|j| format!("sin(q{j})*u{j}")).collect();
        t.push(format!(
            "m*l^2*(({})^2 + ({})^2)/2",
            vx.join(" + "),
            vy.join(" + ")
        ));
        let y: Vec<String> = (1..=i).map(|j| format!("cos(q{j})")).collect();
        v.push(format!("-m*g*l*({})", y.join(" + ")));
    }
    (s, t.join(" + "), v.join(" + "))
}

#[test]
fn n_link_pendulum_linearization_is_the_closed_form() {
    for n in [1usize, 2, 3, 5, 8, 13, 20] {
        let (s, t, v) = chain(n);
        let mut lm = Lagrange::new(&s).unwrap();
        lm.kinetic_energy(&t).unwrap().potential_energy(&v).unwrap();
        let eom = lm.equations_of_motion().unwrap();
        let lin = eom.linearize(&[]).unwrap();
        let (m, l, g) = (1.3, 0.7, 9.81);
        let vars = [
            s.get("m").unwrap().clone(),
            s.get("l").unwrap().clone(),
            s.get("g").unwrap().clone(),
        ];
        for i in 0..n {
            for j in 0..n {
                let mass = lin.mass()[i][j].eval(&vars, &[m, l, g]).unwrap();
                let want = m * l * l * (n - i.max(j)) as f64; // 1-based: n - max + 1
                assert!(
                    (mass - want).abs() <= 1e-12 * m * l * l * n as f64,
                    "n = {n}: M({i}, {j}) = {mass}, want {want}"
                );
                let k = lin.stiffness()[i][j].eval(&vars, &[m, l, g]).unwrap();
                let want = if i == j {
                    m * g * l * (n - i) as f64
                } else {
                    0.0
                };
                assert!(
                    (k - want).abs() <= 1e-12 * m * g * l * n as f64,
                    "n = {n}: K({i}, {j}) = {k}, want {want}"
                );
                assert!(lin.damping()[i][j].is_zero());
            }
        }
        // Symbolically exact, too: M(1, 1) = n m l^2.
        assert_eq!(
            lin.mass()[0][0].to_string(),
            if n == 1 {
                "l^2*m".to_string()
            } else {
                format!("{n}*l^2*m")
            }
        );
    }
}

fn double_pendulum() -> (Scope, Lagrange) {
    let mut s = Scope::new();
    s.constants(["m1", "m2", "l1", "l2", "g"]).unwrap();
    s.coordinate_with_speed("q1", "u1").unwrap();
    s.coordinate_with_speed("q2", "u2").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy(
        "m1*(l1*u1)^2/2 + m2*((l1*cos(q1)*u1 + l2*cos(q2)*u2)^2 \
         + (l1*sin(q1)*u1 + l2*sin(q2)*u2)^2)/2",
    )
    .unwrap()
    .potential_energy("-m1*g*l1*cos(q1) - m2*g*(l1*cos(q1) + l2*cos(q2))")
    .unwrap();
    (s, lm)
}

#[test]
fn double_pendulum_prints_cos_of_the_difference() {
    let (_, lm) = double_pendulum();
    let eom = lm.equations_of_motion().unwrap();
    let m = eom.mass_matrix();
    assert_eq!(m[0][0].to_string(), "l1^2*(m1 + m2)");
    assert_eq!(m[0][1].to_string(), "l1*l2*m2*cos(q1 - q2)");
    assert_eq!(m[1][0], m[0][1]);
    assert_eq!(m[1][1].to_string(), "l2^2*m2");
    assert_eq!(m[0][1].to_unicode(), "l₁·l₂·m₂·cos(q₁ − q₂)");
    assert_eq!(
        eom.forcing()[0].to_string(),
        "-l1*l2*m2*u2^2*sin(q1 - q2) - g*l1*m1*sin(q1) - g*l1*m2*sin(q1)"
    );
    let latex = eom.to_latex();
    assert!(latex.contains(r"\cos\left(q_{1} - q_{2}\right)"), "{latex}");
    let lin = eom.linearize(&[]).unwrap();
    assert_eq!(lin.mass()[0][1].to_string(), "l1*l2*m2");
    assert_eq!(lin.stiffness()[0][0].to_string(), "g*l1*(m1 + m2)");
    assert_eq!(lin.stiffness()[1][1].to_string(), "g*l2*m2");
    let latex = lin.to_latex();
    assert!(
        latex.starts_with(
            r"M = \begin{pmatrix} l_{1}^{2} \left(m_{1} + m_{2}\right) & l_{1} l_{2} m_{2}"
        ),
        "{latex}"
    );
    assert!(latex.contains("\nK = "), "{latex}");
    assert!(lin.stiffness()[0][1].is_zero());
}

#[test]
fn forcing_and_equilibrium_with_symbolic_values() {
    // A hanging mass on a spring: equilibrium at the static deflection m g / k, and a
    // harmonic force becomes the forcing F(t) of the linear equations.
    let mut s = Scope::new();
    s.constants(["m", "k", "c", "g", "F", "w"]).unwrap();
    s.coordinate_with_speed("x", "v").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy("m*v^2/2")
        .unwrap()
        .potential_energy("k*x^2/2 - m*g*x")
        .unwrap()
        .dissipation("c*v^2/2")
        .unwrap()
        .generalized_force("x", "F*sin(w*time)")
        .unwrap();
    let eom = lm.equations_of_motion().unwrap();
    assert_eq!(
        eom.to_string(),
        "m*v' + c*v + k*x - g*m - F*sin(w*time) = 0"
    );
    let deflection = s.parse("m*g/k").unwrap();
    let lin = eom.linearize(&[("x", deflection.clone())]).unwrap();
    assert_eq!(lin.stiffness()[0][0].to_string(), "k");
    assert_eq!(lin.damping()[0][0].to_string(), "c");
    assert_eq!(lin.forcing()[0].to_string(), "F*sin(w*time)");
    assert_eq!(lin.time_forcing(), lin.forcing());
    assert!(lin.is_equilibrium() && !lin.is_time_varying());
    assert_eq!(
        eom.equilibrium_residual(&[("x", Expr::int(0))]).unwrap()[0].to_string(),
        "g*m"
    );
    let printed = lin.to_string();
    assert_eq!(
        printed,
        "M = [ m ]\nC = [ c ]\nK = [ k ]\nF = [ F·sin(w·t) ]\n"
    );
}

#[test]
fn not_an_equilibrium_is_said_plainly_and_linearize_anyway_works() {
    let (_, lm) = double_pendulum();
    let eom = lm.equations_of_motion().unwrap();
    let err = eom
        .linearize(&[("q1", Expr::int(1)), ("u2", Expr::int(0))])
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "the operating point q1 = 1, q2 = 0, u1 = 0, u2 = 0 is not an equilibrium: the \
         generalized forces there do not vanish (on q1: -g*l1*m1*sin(1) - g*l1*m2*sin(1)); \
         choose an equilibrium, or call linearize_anyway to linearize about it all the same"
    );
    let lin = eom.linearize_anyway(&[("q1", Expr::int(1))]).unwrap();
    assert_eq!(
        lin.residual()[0].to_string(),
        "-g*l1*m1*sin(1) - g*l1*m2*sin(1)"
    );
    assert_eq!(lin.forcing(), lin.residual());
    // Upright is an equilibrium.
    assert!(eom
        .linearize(&[("q1", Expr::pi()), ("q2", Expr::pi())])
        .is_ok());
}

#[test]
fn bad_input_messages() {
    let mut s = Scope::new();
    s.constants(["m", "k"]).unwrap();
    s.coordinate_with_speed("x", "v").unwrap();
    s.coordinate("y").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    let text = |e: Error| e.to_string();

    assert_eq!(
        text(lm.kinetic_energy("mass*v^2/2").unwrap_err()),
        "in the kinetic energy: column 1: unknown name 'mass'; declared names: m, k, x, v, y"
    );
    assert_eq!(
        text(lm.potential_energy("k*x^2/2 + m*v").unwrap_err()),
        "the potential energy uses the speed 'v', but a potential energy depends only on the \
         coordinates, constants and time; put terms with speeds in the kinetic energy, or in \
         the dissipation function if they dissipate energy"
    );
    assert_eq!(
        text(lm.kinetic_energy("m*v'^2").unwrap_err()),
        "the kinetic energy uses the acceleration 'v''; energies, the dissipation function \
         and generalized forces may use the coordinates, their speeds, constants and time, \
         but not accelerations"
    );
    // An expression built outside the scope, with a constant the scope does not know.
    let stray = Expr::constant("kk").unwrap() * s.get("x").unwrap();
    assert_eq!(
        text(lm.potential_energy(stray).unwrap_err()),
        "the potential energy uses 'kk', which is not declared; \
         declared names: m, k, x, v, y, y', time"
    );
    assert_eq!(
        text(lm.generalized_force("v", "1").unwrap_err()),
        "'v' is the speed of the coordinate 'x', but the generalized force on 'v' needs a \
         coordinate; use 'x'"
    );
    assert_eq!(
        text(lm.generalized_force("m", "1").unwrap_err()),
        "'m' is a constant, but the generalized force on 'm' needs a coordinate"
    );
    assert_eq!(
        text(lm.generalized_force("z", "1").unwrap_err()),
        "the generalized force on 'z' uses 'z', which is not declared; declared names: x, y"
    );
    // A coordinate without inertia.
    lm.kinetic_energy("m*v^2/2").unwrap();
    assert_eq!(
        text(lm.equations_of_motion().unwrap_err()),
        "the kinetic energy does not depend on the speed 'y'', so row 'y'' of the mass matrix \
         is zero and its acceleration cannot be found: every coordinate needs inertia; check \
         the kinetic energy for a missing term"
    );
    // Two coordinates describing one motion.
    lm.kinetic_energy("m*(v + y')^2/2 - m*v^2/2").unwrap();
    assert_eq!(
        text(lm.equations_of_motion().unwrap_err()),
        "the mass matrix is singular (smallest to largest pivot 0e0 at generic states): the \
         accelerations cannot be found; check the kinetic energy for two coordinates that \
         describe the same motion"
    );
    assert_eq!(
        text(Lagrange::with_coordinates(&s, &[]).unwrap_err()),
        "Lagrange's method needs at least one generalized coordinate; declare one in the \
         scope, for example `s.coordinate_with_speed(\"theta\", \"omega\")`"
    );
    // Operating points name coordinates and speeds.
    let (_, dp) = double_pendulum();
    let eom = dp.equations_of_motion().unwrap();
    assert_eq!(
        text(eom.linearize(&[("q3", Expr::int(0))]).unwrap_err()),
        "the operating point uses 'q3', which is not declared; did you mean 'q1'?; declared \
         names: q1, q2, u1, u2"
    );
    let x = s.get("x").unwrap().clone();
    assert_eq!(
        text(eom.linearize(&[("q1", x)]).unwrap_err()),
        "the value of 'q1' in the operating point uses the coordinate 'x', but a value there \
         may use only the constants (m1, m2, l1, l2, g); give the number or an expression of \
         the constants"
    );
}

#[test]
fn kinetic_energy_that_is_not_quadratic_in_the_speeds() {
    // A relativistic oscillator, T = m c² (1 − √(1 − v²/c²)): the general route
    // (differentiation) gives M = m γ³ and f = −k x.
    let mut s = Scope::new();
    let vars = s.constants(["m", "c", "k"]).unwrap();
    let x = s.coordinate_with_speed("x", "v").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy("m*c^2*(1 - sqrt(1 - v^2/c^2))")
        .unwrap()
        .potential_energy("k*x^2/2")
        .unwrap();
    let eom = lm.equations_of_motion().unwrap();
    let mut inputs = vars.clone();
    inputs.extend([x.clone(), x.dt().unwrap()]);
    let (m, c, k, xv, v) = (1.5, 3.0, 2.0, 0.3, 2.2);
    let values = [m, c, k, xv, v];
    let mass = eom.mass_matrix()[0][0].eval(&inputs, &values).unwrap();
    let gamma = 1.0 / (1.0 - v * v / (c * c)).sqrt();
    assert!((mass - m * gamma.powi(3)).abs() < 1e-13 * mass, "{mass}");
    let f = eom.forcing()[0].eval(&inputs, &values).unwrap();
    assert!((f + k * xv).abs() < 1e-14, "{f}");
    // Linearized at rest: the classical oscillator.
    let lin = eom.linearize(&[]).unwrap();
    assert_eq!(lin.mass()[0][0].to_string(), "m");
    assert_eq!(lin.stiffness()[0][0].to_string(), "k");
}

#[test]
fn the_new_error_variants_keep_the_error_small() {
    // The recursive parser returns Result<Expr, Error> at every level; a larger error
    // makes each frame larger, and the deep-nesting test of the parser runs out of stack
    // in debug builds. The variants of Lagrange's method box their longer texts.
    assert!(std::mem::size_of::<Error>() <= 80);
}
