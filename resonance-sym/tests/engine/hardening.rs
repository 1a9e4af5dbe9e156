//! Traps a student falls into, refused with what to do (inertia that cannot be, a
//! dissipation function without speeds, `t` as a name, operating points named wrong,
//! Python and textbook notation), and the inverse and hyperbolic functions.

use resonance_sym::{Expr, Func, Lagrange, Program, Scope};

fn text<T: std::fmt::Debug>(r: Result<T, resonance_sym::Error>) -> String {
    r.unwrap_err().to_string()
}

#[test]
fn inertia_that_cannot_be_is_refused_naming_the_speed() {
    let mut s = Scope::new();
    s.constants(["m"]).unwrap();
    s.coordinate_with_speed("x", "v").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy("-m*v^2/2").unwrap();
    assert_eq!(
        text(lm.equations_of_motion()),
        "the kinetic energy gives the speed 'v' the inertia -m (its diagonal entry of the mass \
         matrix), which is negative or zero for every positive value of the constants: a \
         kinetic energy is positive for every motion; check the signs of the terms of the \
         kinetic energy with 'v' (a mass m at speed v has m*v^2/2)"
    );
    let mut s = Scope::new();
    s.constants(["m"]).unwrap();
    s.coordinate_with_speed("x1", "v1").unwrap();
    s.coordinate_with_speed("x2", "v2").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy("m*(v1^2 - v2^2)/2").unwrap();
    let err = text(lm.equations_of_motion());
    assert!(
        err.starts_with("the kinetic energy gives the speed 'v2' the inertia -m "),
        "{err}"
    );
}

#[test]
fn a_spherical_pendulum_is_not_linearized_at_its_pole() {
    let mut s = Scope::new();
    s.constants(["m", "g", "l"]).unwrap();
    s.coordinate("theta").unwrap();
    s.coordinate("phi").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy("m*l^2*(theta'^2 + sin(theta)^2*phi'^2)/2")
        .unwrap()
        .potential_energy("-m*g*l*cos(theta)")
        .unwrap();
    let eom = lm.equations_of_motion().unwrap();
    assert_eq!(
        text(eom.linearize(&[])),
        "the mass matrix is singular at the operating point theta = 0, phi = 0, theta' = 0, \
         phi' = 0 (smallest to largest pivot 0e0 for generic positive constants): the \
         accelerations there cannot be found from the kinetic energy, so no linear system \
         describes the motion near it; choose another operating point, or coordinates that \
         are not singular there (a spherical pendulum at its pole, for example)"
    );
    // Away from the pole it linearizes (theta = pi/2 is not an equilibrium; anyway is).
    let half_pi = Expr::pi() / 2;
    let lin = eom.linearize_anyway(&[("theta", half_pi)]).unwrap();
    assert_eq!(lin.mass()[1][1].to_string(), "l^2*m");
}

#[test]
fn physics_traps_are_refused() {
    let mut s = Scope::new();
    s.constants(["m", "c", "k"]).unwrap();
    s.coordinate("x").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    assert_eq!(
        text(lm.dissipation("c*x^2/2")),
        "the dissipation function has the term c*x^2/2, which uses no speed: Rayleigh's \
         dissipation function is a function of the speeds (c*x'^2/2 gives the damping force \
         c*x'); write the term with a speed, or put a force of the coordinates in the \
         potential energy or a generalized force"
    );
    assert!(lm.dissipation("c*x'^2/2").is_ok());
    let mut s = Scope::new();
    assert_eq!(
        text(s.constant("t")),
        "'t' cannot be a constant name: `t` means time in expressions (cos(w*t) is \
         cos(w*time)); name the constant 'thickness' or 't0'"
    );
    assert_eq!(
        text(s.coordinate("t")),
        "'t' cannot be a coordinate name: `t` means time in expressions (cos(w*t) is \
         cos(w*time)); name the coordinate 'thickness' or 't0'"
    );
    s.constant("w").unwrap();
    assert_eq!(s.parse("cos(w*t)").unwrap().to_string(), "cos(w*time)");
}

#[test]
fn operating_points_name_things_right() {
    let mut s = Scope::new();
    s.constants(["m", "g", "l"]).unwrap();
    s.coordinate_with_speed("theta", "omega").unwrap();
    s.coordinate("x").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy("m*l^2*omega^2/2 + m*x'^2/2")
        .unwrap()
        .potential_energy("-m*g*l*cos(theta)")
        .unwrap();
    let eom = lm.equations_of_motion().unwrap();
    // The speed of theta by its other spelling is the speed, not an acceleration.
    let lin = eom.linearize_anyway(&[("theta'", Expr::int(1))]).unwrap();
    assert_eq!(lin.operating_point()[2].0.to_string(), "omega");
    assert!(eom.linearize(&[("x_dot", Expr::int(2))]).is_ok());
    assert_eq!(
        text(eom.linearize(&[("omega'", Expr::int(0))])),
        "'omega'' is an acceleration, but the operating point needs coordinates and speeds \
         (its accelerations are zero)"
    );
    let theta = s.get("theta").unwrap().clone();
    assert_eq!(
        text(eom.linearize(&[("x", theta)])),
        "the value of 'x' in the operating point uses the coordinate 'theta', but a value \
         there may use only the constants (m, g, l); give the number or an expression of the \
         constants"
    );
    assert_eq!(
        text(eom.linearize(&[("x", Expr::time())])),
        "the value of 'x' in the operating point uses time 'time', but a value there may use \
         only the constants (m, g, l); give the number or an expression of the constants"
    );
    assert_eq!(
        text(eom.linearize(&[("theta", Expr::int(0)), ("theta", Expr::int(0))])),
        "'theta' is given twice in the operating point; give each once"
    );
    assert_eq!(
        text(eom.linearize(&[("omega", Expr::int(0)), ("theta'", Expr::int(0))])),
        "'omega' is given twice in the operating point; give each once"
    );
    assert_eq!(
        text(Lagrange::with_coordinates(&s, &["x", "x"])),
        "'x' is given twice in the list of generalized coordinates; give each once"
    );
}

#[test]
fn parser_hints_for_common_student_inputs() {
    let mut s = Scope::new();
    s.constants(["m", "k"]).unwrap();
    s.coordinate("x").unwrap();
    s.coordinate_with_speed("theta", "omega").unwrap();
    // The core's default speed name reads as the speed.
    assert_eq!(
        s.parse("m*x_dot^2/2").unwrap(),
        s.parse("m*x'^2/2").unwrap()
    );
    assert_eq!(
        text(s.parse("m*xdot^2/2")),
        "column 3: unknown name 'xdot'; the speed of the coordinate 'x' is written x' (or \
         x_dot)"
    );
    assert_eq!(
        text(s.parse("thetadot")),
        "column 1: unknown name 'thetadot'; the speed of the coordinate 'theta' is named \
         'omega' (or written theta')"
    );
    // Powers of functions as textbooks write them.
    assert_eq!(
        s.parse("sin^2(theta)").unwrap(),
        s.parse("sin(theta)^2").unwrap()
    );
    assert_eq!(s.parse("cos**2(x) + sin²(x)").unwrap(), Expr::int(1));
    assert_eq!(
        text(s.parse("sin^-1(x)")),
        "column 4: sin^-1(x) could mean the inverse function or 1/sin(x); write asin(x) for \
         the inverse, or 1/sin(x) for the reciprocal"
    );
    // The en dash of a word processor is a minus.
    assert_eq!(s.parse("k – m").unwrap(), s.parse("k - m").unwrap());
    assert_eq!(s.parse("–x").unwrap().to_string(), "-x");
    assert_eq!(
        text(s.parse("0,5*k*x^2")),
        "column 2: '0,5' has a decimal comma; write 0.5 (the decimal separator is '.')"
    );
    assert_eq!(
        text(s.parse("sin(0,5)")),
        "column 6: '0,5' has a decimal comma; write 0.5 (the decimal separator is '.')"
    );
    assert_eq!(
        text(s.parse("np.sin(x)")),
        "column 1: 'np.' is a Python module prefix; write the function without it (sin(x), \
         not np.sin(x))"
    );
    assert_eq!(
        text(s.parse("k*math.cos(x)")),
        "column 3: 'math.' is a Python module prefix; write the function without it (sin(x), \
         not math.sin(x))"
    );
    assert_eq!(
        text(s.parse("e^(-k*time)")),
        "column 1: 'e' is not declared (e^x is not the exponential here); write the \
         exponential as exp(x)"
    );
    assert_eq!(
        text(s.parse("x//2")),
        "column 2: '//' is Python's floor division; write '/' to divide (floor(x) is not a \
         function here)"
    );
    assert_eq!(
        text(s.parse("(k*x))")),
        "column 6: this ')' closes no '('; remove it, or open it with '(' where the group \
         starts"
    );
    // A declared `e` stays a constant; a comma between two arguments is no decimal comma.
    let mut s2 = Scope::new();
    s2.constants(["e"]).unwrap();
    assert_eq!(s2.parse("e^2").unwrap().to_string(), "e^2");
    assert_eq!(s.parse("atan2(0,5)").unwrap(), s.parse("atan(0)").unwrap());
}

#[test]
fn the_new_functions_parse_print_and_differentiate() {
    let mut s = Scope::new();
    s.constants(["a"]).unwrap();
    let x = s.coordinate("x").unwrap();
    let y = s.coordinate("y").unwrap();
    // d/dx, written as SymPy writes them (scripts/sympy_reference.py, 'functions').
    let cases = [
        ("sinh(a*x)", "a*cosh(a*x)"),
        ("cosh(a*x)", "a*sinh(a*x)"),
        ("tanh(x)", "1 - tanh(x)^2"),
        ("asin(x)", "1/sqrt(1 - x^2)"),
        ("acos(x)", "-1/sqrt(1 - x^2)"),
        ("atan(a*x)", "a/(1 + a^2*x^2)"),
        ("atan2(y, x)", "-y/(x^2 + y^2)"),
    ];
    for (e, d) in cases {
        let e = s.parse(e).unwrap();
        assert_eq!(e.diff(&x).unwrap(), s.parse(d).unwrap(), "d/dx {e}");
        // Printing reads back.
        assert_eq!(s.parse(&e.to_string()).unwrap(), e);
        assert_eq!(s.parse(&e.to_unicode()).unwrap(), e);
    }
    assert_eq!(
        s.parse("atan2(y, x)").unwrap().diff(&y).unwrap(),
        s.parse("x/(x^2 + y^2)").unwrap()
    );
    // Exact values and symmetries.
    assert_eq!(s.parse("acos(0)").unwrap(), Expr::pi() / 2);
    assert_eq!(s.parse("asin(-1)").unwrap(), -Expr::pi() / 2);
    assert_eq!(s.parse("atan(1)").unwrap(), Expr::pi() / 4);
    assert_eq!(s.parse("acos(-1)").unwrap(), Expr::pi());
    assert_eq!(
        s.parse("acos(-x)").unwrap(),
        s.parse("pi - acos(x)").unwrap()
    );
    assert_eq!(s.parse("sinh(-x) + sinh(x)").unwrap(), Expr::int(0));
    assert_eq!(s.parse("cosh(-x)").unwrap(), s.parse("cosh(x)").unwrap());
    assert_eq!(s.parse("cos(acos(x))").unwrap(), x);
    assert_eq!(s.parse("atan2(0, -1)").unwrap(), Expr::pi());
    assert_eq!(s.parse("atan2(-2, 0)").unwrap(), -Expr::pi() / 2);
    assert_eq!(s.parse("arctan(x)").unwrap(), x.atan());
    assert_eq!(
        text(s.parse("atan2(y)")),
        "column 8: expected ',' (atan2 takes two arguments: y, x), found ')'"
    );
    assert_eq!(
        text(s.parse("asinh(x)")),
        "column 1: unknown function 'asinh'; did you mean 'sinh'?; functions: sin, cos, tan, \
         exp, ln, log, sqrt, abs, sign, sinh, cosh, tanh, asin, acos, atan, atan2"
    );
    // LaTeX and Unicode.
    let e = s
        .parse("asin(x)^2 + acos(x) + atan2(y, x) + tanh(a)")
        .unwrap();
    assert_eq!(
        e.to_latex(),
        "\\tanh\\left(a\\right) + \\arcsin^{2}\\left(x\\right) + \\arccos\\left(x\\right) + \
         \\operatorname{atan2}\\left(y, x\\right)"
    );
    assert_eq!(e.to_unicode(), "tanh(a) + asin²(x) + acos(x) + atan2(y, x)");
}

#[test]
fn the_new_functions_evaluate_alike_compiled_and_walked() {
    let mut s = Scope::new();
    let a = s.constant("a").unwrap();
    let x = s.coordinate("x").unwrap();
    let y = s.coordinate("y").unwrap();
    let exprs: Vec<Expr> = [
        "sinh(a*x)",
        "cosh(x)",
        "tanh(x)",
        "asin(x/2)",
        "acos(x/2)",
        "atan(a*x)",
        "atan2(y, x)",
        "atan2(-y, -x)",
    ]
    .iter()
    .map(|e| s.parse(e).unwrap())
    .collect();
    let vars = [a, x, y];
    let mut p = Program::compile(&exprs, &vars).unwrap();
    let values = [1.3, 0.7, -0.4];
    let mut out = vec![0.0; exprs.len()];
    p.eval(&values, &mut out).unwrap();
    let expected = [
        (1.3_f64 * 0.7).sinh(),
        0.7_f64.cosh(),
        0.7_f64.tanh(),
        0.35_f64.asin(),
        0.35_f64.acos(),
        (1.3_f64 * 0.7).atan(),
        (-0.4_f64).atan2(0.7),
        0.4_f64.atan2(-0.7),
    ];
    for ((e, got), want) in exprs.iter().zip(&out).zip(expected) {
        assert_eq!(*got, want, "{e}");
        assert_eq!(e.eval(&vars, &values).unwrap(), want, "{e}");
    }
    // The batch evaluator agrees lane by lane.
    let batch: Vec<f64> = (0..9).flat_map(|i| [1.3, 0.1 * i as f64, -0.4]).collect();
    let mut many = vec![0.0; 9 * exprs.len()];
    p.eval_batch(&batch, &mut many).unwrap();
    assert_eq!(
        many[6 * exprs.len() + 6],
        (-0.4_f64).atan2(0.6000000000000001)
    );
    assert!(Func::ALL.contains(&Func::Atan));
}
