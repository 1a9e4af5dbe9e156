//! Unicode and LaTeX printing, and plain text, of one set of expressions.

use resonance_sym::Scope;

fn s() -> Scope {
    let mut s = Scope::new();
    s.constants([
        "m", "g", "l", "k", "m1", "m2", "l1", "l2", "zeta", "Omega", "m_cart", "mass",
    ])
    .unwrap();
    s.coordinate_with_speed("theta", "omega").unwrap();
    s.coordinates(["x", "q1", "q2", "phi_1"]).unwrap();
    s
}

/// (input, text, Unicode, LaTeX)
const CASES: [(&str, &str, &str, &str); 10] = [
    (
        r#"m*l^2*omega^2/2 - m*g*l*(1 - cos(theta))"#,
        r#"l^2*m*omega^2/2 - g*l*m*(1 - cos(theta))"#,
        r#"l²·m·ω²/2 − g·l·m·(1 − cos(θ))"#,
        r#"\frac{l^{2} m \omega^{2}}{2} - g l m \left(1 - \cos\left(\theta\right)\right)"#,
    ),
    (
        r#"l1*l2*m2*cos(q1 - q2)*q1''"#,
        r#"l1*l2*m2*q1''*cos(q1 - q2)"#,
        r#"l₁·l₂·m₂·q̈₁·cos(q₁ − q₂)"#,
        r#"l_{1} l_{2} m_{2} \ddot{q}_{1} \cos\left(q_{1} - q_{2}\right)"#,
    ),
    (
        r#"-k*x/m - 2*zeta*Omega*x'"#,
        r#"-2*Omega*zeta*x' - k*x/m"#,
        r#"−2·Ω·ζ·ẋ − k·x/m"#,
        r#"-2 \Omega \zeta \dot{x} - \frac{k x}{m}"#,
    ),
    (
        r#"sqrt(k/m) + sqrt(x^2 + 1) + 1/sqrt(x)"#,
        r#"1/sqrt(x) + sqrt(x^2 + 1) + sqrt(k/m)"#,
        r#"1/√x + √(x² + 1) + √(k/m)"#,
        r#"\frac{1}{\sqrt{x}} + \sqrt{x^{2} + 1} + \sqrt{\frac{k}{m}}"#,
    ),
    (
        r#"abs(x)^3 + sign(x) + exp(-x/2) + ln(x)"#,
        r#"exp(-x/2) + ln(x) + abs(x)^3 + sign(x)"#,
        r#"exp(−x/2) + ln(x) + |x|³ + sgn(x)"#,
        r#"e^{-\frac{x}{2}} + \ln\left(x\right) + \left|x\right|^{3} + \operatorname{sgn}\left(x\right)"#,
    ),
    (
        r#"sin(theta)^2*omega' + tan(x)^3"#,
        r#"omega'*sin(theta)^2 + tan(x)^3"#,
        r#"ω̇·sin²(θ) + tan³(x)"#,
        r#"\dot{\omega} \sin^{2}\left(\theta\right) + \tan^{3}\left(x\right)"#,
    ),
    (
        r#"x''' + q1'''' + phi_1' + m_cart*mass"#,
        r#"q1'''' + x''' + phi_1' + m_cart*mass"#,
        r#"q₁′′′′ + x′′′ + φ̇₁ + m_cart·mass"#,
        r#"q^{(4)}_{1} + \dddot{x} + \dot{\phi}_{1} + m_{cart} \mathrm{mass}"#,
    ),
    (
        r#"x^(3/2) + x^(-3/2) + x^k + 2^x + (1/2)^x"#,
        r#"1/x^(3/2) + x^(3/2) + x^k + (1/2)^x + 2^x"#,
        r#"1/x^(3/2) + x^(3/2) + x^k + (1/2)^x + 2^x"#,
        r#"\frac{1}{x^{\frac{3}{2}}} + x^{\frac{3}{2}} + x^{k} + \left(\frac{1}{2}\right)^{x} + 2^{x}"#,
    ),
    (
        r#"-3/4*x + 1.5e-7*x^2 - 2.5 + pi*time"#,
        r#"1.5e-7*x^2 - 3*x/4 - 2.5 + pi*time"#,
        r#"1.5e-7·x² − 3·x/4 − 2.5 + π·t"#,
        r#"1.5 \cdot 10^{-7} x^{2} - \frac{3 x}{4} - 2.5 + \pi t"#,
    ),
    (
        r#"(m1 + m2)*l1^2*q1'' + sin(q1)/(m1*l2)"#,
        r#"l1^2*q1''*(m1 + m2) + sin(q1)/(l2*m1)"#,
        r#"l₁²·q̈₁·(m₁ + m₂) + sin(q₁)/(l₂·m₁)"#,
        r#"l_{1}^{2} \ddot{q}_{1} \left(m_{1} + m_{2}\right) + \frac{\sin\left(q_{1}\right)}{l_{2} m_{1}}"#,
    ),
];

#[test]
fn text_unicode_and_latex() {
    let sc = s();
    for (input, text, unicode, latex) in CASES {
        let e = sc.parse(input).unwrap();
        assert_eq!(e.to_string(), text, "text of {input}");
        assert_eq!(e.to_unicode(), unicode, "Unicode of {input}");
        assert_eq!(e.to_latex(), latex, "LaTeX of {input}");
        // The text and Unicode forms read back to the same expression.
        assert_eq!(sc.parse(text).unwrap(), e, "{text}");
        assert_eq!(sc.parse(unicode).unwrap(), e, "{unicode}");
    }
}
