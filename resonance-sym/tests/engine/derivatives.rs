//! Derivatives against finite differences, and chain-rule time derivatives.

use crate::common::{close, random_expr, scope, Rng};
use resonance_sym::{Error, Expr, Scope};

/// Central difference of `e` in the direction of variable `k` at `point`.
fn central(e: &Expr, vars: &[Expr], point: &[f64], k: usize, h: f64) -> f64 {
    let mut p = point.to_vec();
    p[k] = point[k] + h;
    let up = e.eval(vars, &p).unwrap();
    p[k] = point[k] - h;
    let down = e.eval(vars, &p).unwrap();
    (up - down) / (2.0 * h)
}

#[test]
fn every_function_matches_finite_differences() {
    let mut s = Scope::new();
    let x = s.coordinate("x").unwrap();
    let y = s.constant("y").unwrap();
    let vars = [x.clone(), y.clone()];
    // (text, where x is drawn from): each function, powers, quotients.
    let cases = [
        ("sin(x)", -3.0, 3.0),
        ("cos(x)", -3.0, 3.0),
        ("tan(x)", -1.2, 1.2),
        ("exp(x)", -3.0, 3.0),
        ("ln(x)", 0.2, 5.0),
        ("log(x)*y", 0.2, 5.0),
        ("sqrt(x)", 0.2, 5.0),
        ("abs(x)", 0.1, 3.0),
        ("abs(x)", -3.0, -0.1),
        ("sign(x)*x^2", -3.0, -0.1),
        ("x^5", -2.0, 2.0),
        ("x^(-3)", 0.3, 2.0),
        ("x^(3/2)", 0.1, 4.0),
        ("x^(-1/3)", 0.1, 4.0),
        ("x^y", 0.3, 3.0),
        ("y^x", -2.0, 2.0),
        ("x^x", 0.3, 2.0),
        ("1/(1 + x^2)", -3.0, 3.0),
        ("sin(x*y)/cos(x)^2", -1.0, 1.0),
        ("exp(-y*x^2)*ln(1 + x^2)", -2.0, 2.0),
        ("tan(sqrt(1 + x^2))", -0.9, 0.9),
    ];
    let mut rng = Rng::new(7);
    for (text, lo, hi) in cases {
        let e = s.parse(text).unwrap();
        let d = e.diff(&x).unwrap();
        for _ in 0..20 {
            let point = [rng.uniform(lo, hi), rng.uniform(0.5, 2.0)];
            let exact = d.eval(&vars, &point).unwrap();
            let numeric = central(&e, &vars, &point, 0, 1e-5);
            assert!(
                close(exact, numeric, 1e-7),
                "d/dx {text} = {d} at {point:?}: {exact} vs finite difference {numeric}"
            );
        }
    }
}

#[test]
fn derivative_formulas_print_as_expected() {
    let mut s = Scope::new();
    let x = s.coordinate("x").unwrap();
    s.constant("y").unwrap();
    let cases = [
        ("sin(x)", "cos(x)"),
        ("cos(x)", "-sin(x)"),
        ("tan(x)", "1 + tan(x)^2"),
        ("exp(2*x)", "2*exp(2*x)"),
        ("ln(x)", "1/x"),
        ("sqrt(x)", "1/(2*sqrt(x))"),
        ("abs(x)", "sign(x)"),
        ("sign(x)", "0"),
        ("x^y", "y*x^(-1 + y)"),
        ("y^x", "y^x*ln(y)"),
        ("1/x^2", "-2/x^3"),
    ];
    for (text, expected) in cases {
        let d = s.parse(text).unwrap().diff(&x).unwrap();
        assert_eq!(d.to_string(), expected, "d/dx {text}");
    }
}

#[test]
fn random_expressions_match_finite_differences() {
    let (_, vars) = scope();
    let mut rng = Rng::new(2024);
    let mut checked = 0;
    for _ in 0..300 {
        let e = random_expr(&mut rng, &vars, 4, true);
        let k = rng.below(vars.len() as u64) as usize;
        let d = e.diff(&vars[k]).unwrap();
        let point: Vec<f64> = (0..vars.len()).map(|_| rng.uniform(-1.5, 1.5)).collect();
        let exact = d.eval(&vars, &point).unwrap();
        let numeric = central(&e, &vars, &point, k, 1e-5);
        assert!(
            close(exact, numeric, 1e-6),
            "d/d{} of {e} = {d} at {point:?}: {exact} vs {numeric}",
            vars[k]
        );
        checked += 1;
    }
    assert_eq!(checked, 300);
}

#[test]
fn diff_refuses_non_variables() {
    let (s, _) = scope();
    let e = s.parse("a*q").unwrap();
    let err = e.diff(&s.parse("2*q").unwrap()).unwrap_err();
    assert_eq!(
        err.to_string(),
        "cannot differentiate with respect to '2*q': it is not a variable (a constant, \
         time, a coordinate or one of its time derivatives)"
    );
    assert!(matches!(err, Error::NotAVariable { .. }));
}

/// A double pendulum: the point velocities by the chain rule, checked in text and against
/// finite differences of the positions along a known motion q_i(t).
#[test]
fn double_pendulum_point_velocities_by_the_chain_rule() {
    let mut s = Scope::new();
    s.constants(["l1", "l2"]).unwrap();
    let q1 = s.coordinate("q1").unwrap();
    let q2 = s.coordinate("q2").unwrap();
    let x1 = s.parse("l1*sin(q1)").unwrap();
    let y1 = s.parse("-l1*cos(q1)").unwrap();
    let x2 = s.parse("l1*sin(q1) + l2*sin(q2)").unwrap();
    let y2 = s.parse("-l1*cos(q1) - l2*cos(q2)").unwrap();
    let v2x = x2.dt().unwrap();
    let v2y = y2.dt().unwrap();
    assert_eq!(x1.dt().unwrap().to_string(), "l1*q1'*cos(q1)");
    assert_eq!(y1.dt().unwrap().to_string(), "l1*q1'*sin(q1)");
    assert_eq!(v2x.to_string(), "l1*q1'*cos(q1) + l2*q2'*cos(q2)");
    assert_eq!(v2y.to_string(), "l1*q1'*sin(q1) + l2*q2'*sin(q2)");
    let speed2 = (v2x.pow(2) + v2y.pow(2)).expand();
    assert_eq!(
        speed2.to_string(),
        "l1^2*q1'^2 + l2^2*q2'^2 + 2*l1*l2*q1'*q2'*cos(q1 - q2)"
    );
    let a2x = v2x.dt().unwrap();
    assert_eq!(
        a2x.to_string(),
        "l1*q1''*cos(q1) + l2*q2''*cos(q2) - l1*q1'^2*sin(q1) - l2*q2'^2*sin(q2)"
    );

    // Motion: q_i(t) = c_i + w_i t + k_i t^2 (so q_i' and q_i'' are known exactly).
    let (l1, l2) = (0.7, 1.3);
    let motion = |t: f64| {
        let q = [0.3 + 1.1 * t - 0.4 * t * t, -0.8 + 0.5 * t + 0.9 * t * t];
        let u = [1.1 - 0.8 * t, 0.5 + 1.8 * t];
        let a = [-0.8, 1.8];
        (q, u, a)
    };
    let vars = [
        s.get("l1").unwrap().clone(),
        s.get("l2").unwrap().clone(),
        q1.clone(),
        q2.clone(),
        q1.dt().unwrap(),
        q2.dt().unwrap(),
        q1.dt().unwrap().dt().unwrap(),
        q2.dt().unwrap().dt().unwrap(),
    ];
    let at = |e: &Expr, t: f64| {
        let (q, u, a) = motion(t);
        e.eval(&vars, &[l1, l2, q[0], q[1], u[0], u[1], a[0], a[1]])
            .unwrap()
    };
    let h = 1e-5;
    for t in [0.0, 0.37, 1.2, 2.5] {
        for (pos, vel) in [(&x2, &v2x), (&y2, &v2y), (&v2x, &a2x)] {
            let numeric = (at(pos, t + h) - at(pos, t - h)) / (2.0 * h);
            assert!(
                close(at(vel, t), numeric, 1e-8),
                "d/dt {pos} at t={t}: {} vs {numeric}",
                at(vel, t)
            );
        }
        let v2 = at(&v2x, t).powi(2) + at(&v2y, t).powi(2);
        assert!(close(at(&speed2, t), v2, 1e-13));
    }
}

#[test]
fn time_derivative_rules() {
    let mut s = Scope::new();
    s.constant("F").unwrap();
    let theta = s.coordinate_with_speed("theta", "omega").unwrap();
    let e = s.parse("F*cos(time)*theta + time^2").unwrap();
    assert_eq!(
        e.dt().unwrap().to_string(),
        "F*omega*cos(time) - F*theta*sin(time) + 2*time"
    );
    assert_eq!(theta.dt().unwrap().dt().unwrap().to_string(), "omega'");
    // ∂/∂time keeps the coordinates fixed; d/dt follows them.
    assert_eq!(
        e.diff(&Expr::time()).unwrap().to_string(),
        "-F*theta*sin(time) + 2*time"
    );
    let mut deep = theta.clone();
    for _ in 0..255 {
        deep = deep.dt().unwrap();
    }
    assert_eq!(
        deep.dt().unwrap_err().to_string(),
        "the time derivative of 'theta' of order above 255 is not supported"
    );
}

#[test]
fn jacobian_hessian_linearize_and_subs() {
    let mut s = Scope::new();
    s.constants(["m1", "m2", "l1", "l2", "g"]).unwrap();
    let q1 = s.coordinate("q1").unwrap();
    let q2 = s.coordinate("q2").unwrap();
    let t = s
        .parse(
            "m1*l1^2*q1'^2/2 + m2*((l1*cos(q1)*q1' + l2*cos(q2)*q2')^2 \
             + (l1*sin(q1)*q1' + l2*sin(q2)*q2')^2)/2",
        )
        .unwrap();
    let speeds = [q1.dt().unwrap(), q2.dt().unwrap()];
    let mass = t.hessian(&speeds).unwrap();
    let text: Vec<Vec<String>> = mass
        .iter()
        .map(|r| r.iter().map(|e| e.to_string()).collect())
        .collect();
    assert_eq!(
        text,
        [
            ["l1^2*m1 + l1^2*m2", "l1*l2*m2*cos(q1 - q2)"],
            ["l1*l2*m2*cos(q1 - q2)", "l2^2*m2"]
        ]
    );
    let v = s
        .parse("-(m1 + m2)*g*l1*cos(q1) - m2*g*l2*cos(q2)")
        .unwrap();
    let stiffness = v
        .hessian(&[q1.clone(), q2.clone()])
        .unwrap()
        .iter()
        .map(|r| {
            r.iter()
                .map(|e| e.subs(&[(q1.clone(), Expr::int(0)), (q2.clone(), Expr::int(0))]))
                .map(|e| e.factor_terms().to_string())
                .collect::<Vec<_>>()
        })
        .collect::<Vec<_>>();
    assert_eq!(stiffness, [["g*l1*(m1 + m2)", "0"], ["0", "g*l2*m2"]]);
    let lin = v
        .diff(&q1)
        .unwrap()
        .linearize(&[(q1.clone(), Expr::int(0)), (q2.clone(), Expr::int(0))])
        .unwrap();
    assert_eq!(lin.to_string(), "g*l1*q1*(m1 + m2)");
    let j = resonance_sym::jacobian(&[t.diff(&speeds[0]).unwrap()], &speeds).unwrap();
    assert_eq!(j[0][0], mass[0][0]);
    assert_eq!(j[0][1], mass[0][1]);
}

/// Reference values from SymPy 1.14 (committed as literals; CI has no Python):
/// `diff(exp(sin(x))*sqrt(1 + x**2)/(2 + cos(x)), x, 2).subs(x, 0.7)` and
/// `diff(x**y*log(1 + x*y), y).subs({x: 1.3, y: 0.6})`, evaluated to 30 digits.
#[test]
fn second_derivatives_match_sympy() {
    let mut s = Scope::new();
    let x = s.coordinate("x").unwrap();
    let y = s.constant("y").unwrap();
    let e = s.parse("exp(sin(x))*sqrt(1 + x^2)/(2 + cos(x))").unwrap();
    let d2 = e.diff(&x).unwrap().diff(&x).unwrap();
    let value = d2.eval(&[x.clone(), y.clone()], &[0.7, 0.0]).unwrap();
    assert!(close(value, SYMPY_D2, 1e-13), "{value}");
    let f = s.parse("x^y*ln(1 + x*y)").unwrap();
    let dy = f.diff(&y).unwrap().eval(&[x, y], &[1.3, 0.6]).unwrap();
    assert!(close(dy, SYMPY_DY, 1e-13), "{dy}");
}

const SYMPY_D2: f64 = 1.7408363356610757;
const SYMPY_DY: f64 = 1.0319231523772707;

/// The double pendulum's equations of motion by Lagrange's method, built from the point
/// positions: the text, and the values against SymPy 1.14 (literals computed with
/// `m1, m2, l1, l2, g = 13/10, 7/10, 9/10, 11/10, 981/100`, `q = (3/10, -8/10)`,
/// `q' = (11/10, -5/10)`, `q'' = (-4/10, 17/10)`, 30 digits).
#[test]
fn double_pendulum_lagrange_equations_match_sympy() {
    let mut s = Scope::new();
    let params = s.constants(["m1", "m2", "l1", "l2", "g"]).unwrap();
    let q1 = s.coordinate("q1").unwrap();
    let q2 = s.coordinate("q2").unwrap();
    let x1 = s.parse("l1*sin(q1)").unwrap();
    let y1 = s.parse("-l1*cos(q1)").unwrap();
    let x2 = &x1 + s.parse("l2*sin(q2)").unwrap();
    let y2 = &y1 - s.parse("l2*cos(q2)").unwrap();
    let (m1, m2, g) = (&params[0], &params[1], &params[4]);
    let kinetic = m1 * (x1.dt().unwrap().pow(2) + y1.dt().unwrap().pow(2)) / 2
        + m2 * (x2.dt().unwrap().pow(2) + y2.dt().unwrap().pow(2)) / 2;
    let potential = m1 * g * &y1 + m2 * g * &y2;
    let lagrangian = &kinetic - &potential;
    let speeds = [q1.dt().unwrap(), q2.dt().unwrap()];
    let momenta: Vec<Expr> = speeds.iter().map(|u| lagrangian.diff(u).unwrap()).collect();
    let rates = resonance_sym::dt_all(&momenta).unwrap();
    let eom: Vec<Expr> = rates
        .iter()
        .zip([&q1, &q2])
        .map(|(r, q)| (r - lagrangian.diff(q).unwrap()).expand())
        .collect();
    assert_eq!(
        eom[0].to_string(),
        "l1^2*m1*q1'' + l1^2*m2*q1'' + l1*l2*m2*q2''*cos(q1 - q2) \
         + l1*l2*m2*q2'^2*sin(q1 - q2) + g*l1*m1*sin(q1) + g*l1*m2*sin(q1)"
    );
    let mut vars = params.clone();
    vars.extend([q1.clone(), q2.clone(), speeds[0].clone(), speeds[1].clone()]);
    vars.extend([speeds[0].dt().unwrap(), speeds[1].dt().unwrap()]);
    let values = [1.3, 0.7, 0.9, 1.1, 9.81, 0.3, -0.8, 1.1, -0.5, -0.4, 1.7];
    let sympy = [5.25907907500805, -4.851833656319211];
    for (e, want) in eom.iter().zip(sympy) {
        let got = e.eval(&vars, &values).unwrap();
        assert!(close(got, want, 1e-13), "{e}: {got} vs SymPy {want}");
    }
}

/// The total time derivative of random expressions equals the finite difference of the
/// expression along a known motion (q, theta polynomials in time; a, b, c constant).
#[test]
fn random_time_derivatives_match_motion() {
    let (_, vars) = scope(); // a, b, c, q, q', theta, omega
    let q2 = vars[3].dt().unwrap().dt().unwrap();
    let theta2 = vars[5].dt().unwrap().dt().unwrap();
    let mut all = vars.clone();
    all.extend([q2, theta2, Expr::time()]);
    let state = |t: f64| -> Vec<f64> {
        vec![
            0.7,
            -0.4,
            1.3,
            0.2 + 0.9 * t - 0.3 * t * t + 0.1 * t * t * t,
            0.9 - 0.6 * t + 0.3 * t * t,
            -0.5 + 0.4 * t + 0.2 * t * t,
            0.4 + 0.4 * t,
            -0.6 + 0.6 * t,
            0.4,
            t,
        ]
    };
    let mut rng = Rng::new(77);
    for i in 0..300 {
        // Expressions of the first derivatives only, so the motion defines them fully.
        let mut e = random_expr(&mut rng, &vars, 4, true);
        if i % 3 == 0 {
            e = e * Expr::time().cos();
        }
        let d = e.dt().unwrap();
        let t = rng.uniform(-1.0, 1.0);
        let h = 1e-5;
        let numeric = (e.eval(&all, &state(t + h)).unwrap() - e.eval(&all, &state(t - h)).unwrap())
            / (2.0 * h);
        let exact = d.eval(&all, &state(t)).unwrap();
        assert!(
            close(exact, numeric, 1e-6),
            "d/dt {e} = {d} at t={t}: {exact} vs {numeric}"
        );
    }
}
