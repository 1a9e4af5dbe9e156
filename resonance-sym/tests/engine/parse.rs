//! The parser: syntax, round trips, error positions and messages, and no panic on any text.

use crate::common::{random_expr, scope, Rng};
use resonance_sym::{Error, Scope};

fn s() -> Scope {
    let mut s = Scope::new();
    s.constants(["m", "g", "l", "k"]).unwrap();
    s.coordinate_with_speed("theta", "omega").unwrap();
    s.coordinate("x").unwrap();
    s
}

fn err(text: &str) -> String {
    s().parse(text).unwrap_err().to_string()
}

#[test]
fn syntax() {
    let sc = s();
    let cases = [
        (
            "m*l^2*omega^2/2 - m*g*l*(1 - cos(theta))",
            "l^2*m*omega^2/2 - g*l*m*(1 - cos(theta))",
        ),
        ("m*l**2*omega**2/2", "l^2*m*omega^2/2"),
        ("2^3^2", "512"),
        ("-x^2", "-x^2"),
        ("(-x)^2", "x^2"),
        ("x^-2", "1/x^2"),
        ("2**-1", "1/2"),
        ("+x - -x", "2*x"),
        ("k/m/x", "k/(m*x)"),
        ("x'' + theta' + omega' + theta''", "2*omega' + x'' + omega"),
        ("sqrt(k/m)", "sqrt(k/m)"),
        ("log(x) + ln(x)", "2*ln(x)"),
        ("abs(x)*sign(x)", "abs(x)*sign(x)"),
        ("tan(time)*pi", "pi*tan(time)"),
        (" 1.5e3 *x + .25 + 2E-1", "1500.0*x + 0.45"),
        ("m·g × l − k", "-k + g*l*m"),
        ("exp( x )", "exp(x)"),
    ];
    for (text, expected) in cases {
        assert_eq!(sc.parse(text).unwrap().to_string(), expected, "{text}");
    }
}

#[test]
fn error_positions_and_messages() {
    let cases = [
        (
            "m*g*l*cos(thta)",
            "column 11: unknown name 'thta'; did you mean 'theta'?; declared names: m, g, l, k, theta, omega, x",
        ),
        (
            "m*zzz",
            "column 3: unknown name 'zzz'; declared names: m, g, l, k, theta, omega, x",
        ),
        (
            "OMEGA + 1",
            "column 1: unknown name 'OMEGA'; did you mean 'omega'?; declared names: m, g, l, k, theta, omega, x",
        ),
        (
            "2*sine(x)",
            "column 3: unknown function 'sine'; did you mean 'sin'?; functions: sin, cos, tan, exp, ln, log, sqrt, abs, sign, sinh, cosh, tanh, asin, acos, atan, atan2",
        ),
        (
            "frobnicate(x)",
            "column 1: unknown function 'frobnicate'; functions: sin, cos, tan, exp, ln, log, sqrt, abs, sign, sinh, cosh, tanh, asin, acos, atan, atan2",
        ),
        ("2*(m + )", "column 8: expected a number, a name or '(', found ')'"),
        ("x +* m", "column 4: expected a number, a name or '(', found '*'"),
        ("(x", "column 3: expected ')', found the end of the text"),
        ("x)", "column 2: this ')' closes no '('; remove it, or open it with '(' where the group starts"),
        (
            "x m",
            "column 3: expected an operator or the end of the text (write '*' to multiply), found 'm'",
        ),
        (
            "2x",
            "column 2: expected an operator or the end of the text (write '*' to multiply), found 'x'",
        ),
        ("sin x", "column 5: expected '(' after the function 'sin', found 'x'"),
        ("m(x)", "column 2: expected an operator such as '*' after 'm', found '('"),
        ("sin(x, m)", "column 6: expected ')' (sin takes one argument), found ','"),
        ("", "column 1: expected a number, a name or '(', found the end of the text"),
        ("   ", "column 4: expected a number, a name or '(', found the end of the text"),
        ("x − é", "column 5: expected a number, a name or '(', found 'é'"),
        ("x^", "column 3: expected a number, a name or '(', found the end of the text"),
        ("1e999*x", "column 1: expected a number that fits in a float, found '1e999'"),
        ("k/(x - x)", "column 2: division by zero"),
        ("m + 0^-1", "column 6: division by zero"),
        ("x + 10.0^400", "column 9: the result of this operation is not a finite number"),
        ("2*exp(1000.0)", "column 3: the result of this operation is not a finite number"),
        ("1e300*1e300", "column 6: the result of this operation is not a finite number"),
        (
            "m'",
            "column 2: ' (time derivative) follows 'm', which is a constant; only a coordinate or one of its derivatives takes '",
        ),
        (
            "time'",
            "column 5: ' (time derivative) follows 'time', which is the time variable; only a coordinate or one of its derivatives takes '",
        ),
    ];
    for (text, expected) in cases {
        assert_eq!(err(text), expected, "{text:?}");
    }
    let deep = format!("{}x{}", "(".repeat(500), ")".repeat(500));
    assert_eq!(
        s().parse(&deep).unwrap_err(),
        Error::TooDeep {
            column: 201,
            limit: 200
        }
    );
    let minus = format!("{}x", "-".repeat(100_000));
    assert!(matches!(
        s().parse(&minus).unwrap_err(),
        Error::TooDeep { .. }
    ));
    // Nesting within the limit is fine.
    let ok = format!("{}x{}", "(".repeat(150), ")".repeat(150));
    assert_eq!(s().parse(&ok).unwrap().to_string(), "x");
}

#[test]
fn declarations() {
    let mut sc = Scope::new();
    sc.constant("m").unwrap();
    assert_eq!(
        sc.coordinate("m").unwrap_err().to_string(),
        "'m' is declared twice; each name may name one quantity only"
    );
    assert_eq!(
        sc.coordinate_with_speed("x", "m").unwrap_err().to_string(),
        "'m' is declared twice; each name may name one quantity only"
    );
    assert_eq!(
        sc.constant("pi").unwrap_err().to_string(),
        "'pi' cannot be a constant name: it is the built-in constant π; choose another name"
    );
    assert_eq!(
        sc.coordinate("x_acc").unwrap_err().to_string(),
        "'x_acc' cannot be a coordinate name: the suffix '_acc' is reserved (the library adds \
         _acc, __hist and __futr to names itself); choose another name"
    );
    assert_eq!(sc.names().collect::<Vec<_>>(), ["m"]);
    assert_eq!(
        resonance_sym::Expr::float(f64::INFINITY)
            .unwrap_err()
            .to_string(),
        "inf is not a finite number; expressions hold finite numbers only"
    );
    assert_eq!(
        resonance_sym::Expr::constant("x y")
            .unwrap_err()
            .to_string(),
        "'x y' is not a valid constant name: use ASCII letters, digits and '_', starting \
         with a letter or '_' (for example 'x_y')"
    );
}

/// print → parse gives back the same node, for random expressions (floats included: the
/// printer writes the shortest text that reads back to the same float).
#[test]
fn round_trip_random_expressions() {
    let (sc, vars) = scope();
    let mut rng = Rng::new(31337);
    for i in 0..2000 {
        let e = random_expr(&mut rng, &vars, 1 + i % 5, i % 2 == 0);
        let text = e.to_string();
        let back = sc
            .parse(&text)
            .unwrap_or_else(|err| panic!("{text}: {err}"));
        assert_eq!(back, e, "{text} read back as {back}");
    }
}

/// The Unicode printer's output reads back too (Greek letters, dots for derivatives,
/// superscript powers, `√`, `|x|`, `·` and `−`).
#[test]
fn round_trip_unicode() {
    let (sc, vars) = scope();
    let mut rng = Rng::new(8);
    for i in 0..2000 {
        let e = random_expr(&mut rng, &vars, 1 + i % 5, i % 2 == 0);
        let text = e.to_unicode();
        let back = sc
            .parse(&text)
            .unwrap_or_else(|err| panic!("{text}: {err}"));
        assert_eq!(back, e, "{text} read back as {back}");
    }
    assert_eq!(
        sc.parse("θ̈ + ω̇ + q̈ + q′′′ + sin²(θ) + |q|³ + √(a + b) + π·t")
            .unwrap()
            .to_string(),
        "q''' + q'' + 2*omega' + pi*time + sin(theta)^2 + abs(q)^3 + sqrt(a + b)"
    );
    assert_eq!(
        sc.parse("a·θ₂").unwrap_err().to_string(),
        "column 3: unknown name 'θ₂'; did you mean 'θ'?; declared names: a, b, c, q, theta, omega"
    );
}

/// Arbitrary text never panics; whatever parses also round-trips.
#[test]
fn arbitrary_text_never_panics() {
    let (sc, _) = scope();
    let pieces = [
        "a",
        "b",
        "c",
        "q",
        "theta",
        "omega",
        "time",
        "pi",
        "sin",
        "cos",
        "tan",
        "exp",
        "ln",
        "log",
        "sqrt",
        "abs",
        "sign",
        "(",
        ")",
        "(",
        ")",
        "+",
        "-",
        "*",
        "/",
        "^",
        "**",
        "'",
        "0",
        "1",
        "2",
        "0.5",
        "1e3",
        "1e400",
        ".",
        "e",
        " ",
        ",",
        "·",
        "−",
        "é",
        "θ",
        "\u{307}",
        "99999999999999999999",
        "/0",
        "^-1",
        "_",
        "x1",
        "\t",
        "\n",
        "²",
        "⁻",
        "¹",
        "|",
        "√",
        "ω",
        "₁",
        "\u{308}",
        "′",
        "π",
        "sgn",
    ];
    let mut rng = Rng::new(1);
    let mut parsed = 0;
    for _ in 0..30_000 {
        let n = rng.below(12) as usize;
        let text: String = (0..n)
            .map(|_| pieces[rng.below(pieces.len() as u64) as usize])
            .collect();
        if let Ok(e) = sc.parse(&text) {
            parsed += 1;
            let printed = e.to_string();
            if printed != "nan" {
                assert_eq!(sc.parse(&printed).as_ref(), Ok(&e), "{text:?} -> {printed}");
            }
        }
    }
    assert!(parsed > 500, "only {parsed} of the random texts parsed");
    // Random bytes, read as (lossy) UTF-8.
    for _ in 0..5_000 {
        let n = rng.below(40) as usize;
        let bytes: Vec<u8> = (0..n).map(|_| rng.below(256) as u8).collect();
        let _ = sc.parse(&String::from_utf8_lossy(&bytes));
    }
}

/// A generated text with thousands of terms parses in one pass over the sum.
#[test]
fn long_sums_parse() {
    let sc = s();
    let text: Vec<String> = (1..=5000).map(|i| format!("{i}*x^{i}")).collect();
    let started = std::time::Instant::now();
    let e = sc.parse(&text.join(" + ")).unwrap();
    assert_eq!(e.children().len(), 5000);
    assert_eq!(e.children()[0].to_string(), "5000*x^5000");
    assert!(started.elapsed().as_secs_f64() < 20.0);
}
