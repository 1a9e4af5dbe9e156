//! The emitted Rust source: a golden file, determinism, rustfmt, and the strong test: the
//! emitted functions compiled in a throwaway crate agree with `Program` to 1e-14.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::common::Rng;
use resonance_sym::emit::RustSource;
use resonance_sym::{jacobian, EquationsOfMotion, Expr, Lagrange, Program, Scope};

/// A damped, driven pendulum on a spring-mounted pivot: every output kind, small enough to
/// read in a golden file.
fn driven_pendulum() -> (Scope, EquationsOfMotion) {
    let mut s = Scope::new();
    s.constants(["mc", "m", "l", "g", "c", "k", "a", "w"])
        .unwrap();
    s.coordinate_with_speed("x", "v").unwrap();
    s.coordinate_with_speed("theta", "omega").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy("mc*v^2/2 + m*((v + l*cos(theta)*omega)^2 + (l*sin(theta)*omega)^2)/2")
        .unwrap()
        .potential_energy("k*x^2/2 - m*g*l*cos(theta)")
        .unwrap()
        .dissipation("c*v^2/2")
        .unwrap()
        .generalized_force("x", "a*cos(w*time)")
        .unwrap();
    let eom = lm.equations_of_motion().unwrap();
    (s, eom)
}

fn double_pendulum() -> (Scope, EquationsOfMotion) {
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
    let eom = lm.equations_of_motion().unwrap();
    (s, eom)
}

/// The n-link pendulum (absolute angles, equal links of mass m, length l).
fn chain(n: usize) -> (Scope, EquationsOfMotion) {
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
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy(t.join(" + ").as_str())
        .unwrap()
        .potential_energy(v.join(" + ").as_str())
        .unwrap();
    let eom = lm.equations_of_motion().unwrap();
    (s, eom)
}

/// Measurements of the double pendulum that use every function the engine has.
const FUNCTIONS: [(&str, &str); 8] = [
    ("x2", "l1*sin(q1) + l2*sin(q2)"),
    (
        "angle",
        "atan2(l1*sin(q1) + l2*sin(q2), -l1*cos(q1) - l2*cos(q2))",
    ),
    ("inverse", "asin(sin(q1)/2) + acos(cos(q2)/3) + atan(u1)"),
    ("hyperbolic", "sinh(q1/3) + cosh(u2/4) - tanh(q2)"),
    ("exp_ln", "exp(-u1^2) + ln(l1 + q1^2) + sqrt(l2 + u2^2)"),
    (
        "powers",
        "l1^q2 + (l2 + q1^2)^(1/3) + u1^5/l2^3 + tan(q1/5)",
    ),
    ("signs", "sign(u1)*abs(u2) + sign(q2)"),
    ("drive", "cos(time) + sin(2*time)*sin(q1)"),
];

fn source(s: &Scope, eom: &EquationsOfMotion, measurements: &[(&str, &str)]) -> String {
    let lin = eom.linearize(&[]).unwrap();
    let mut src = RustSource::new(eom);
    src.linearization(&lin).unwrap();
    for (name, text) in measurements {
        src.measurement(name, s.parse(text).unwrap()).unwrap();
    }
    src.emit().unwrap()
}

fn golden_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/engine/golden/driven_pendulum.rs")
}

#[test]
fn driven_pendulum_matches_the_golden_file() {
    let (s, eom) = driven_pendulum();
    let got = source(&s, &eom, &[("pivot_x", "x"), ("bob_y", "-l*cos(theta)")]);
    let path = golden_path();
    if std::env::var_os("RESONANCE_BLESS").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &got).unwrap();
    }
    let want = std::fs::read_to_string(&path)
        .expect("tests/engine/golden/driven_pendulum.rs is missing: run with RESONANCE_BLESS=1");
    assert_eq!(
        got, want,
        "the emitted source changed; if on purpose, rerun with RESONANCE_BLESS=1 and review the diff"
    );
    // What the design promises, visible in the text.
    assert!(
        got.contains(".sin_cos();"),
        "sin and cos of theta share one call"
    );
    assert!(!got.contains("theta.sin()"));
    assert!(got.contains("pub fn linear_forcing(p: &[f64; 8], t: f64) -> [f64; 2]"));
    assert!(
        !got.contains("Vec") && !got.contains("vec!"),
        "no allocation"
    );
}

#[test]
fn emission_is_deterministic() {
    let (s1, e1) = double_pendulum();
    let a = source(&s1, &e1, &FUNCTIONS);
    // Built again from scratch, in a different order of work.
    let (_, e5) = chain(5);
    let _ = RustSource::new(&e5).emit().unwrap();
    let (s2, e2) = double_pendulum();
    let b = source(&s2, &e2, &FUNCTIONS);
    assert_eq!(a, b);
}

#[test]
fn shared_subexpressions_are_hoisted() {
    let (s, eom) = chain(5);
    let src = source(&s, &eom, &[]);
    // Every `let` right-hand side is distinct within a function (value numbering).
    for f in src.split("\npub fn ").skip(1) {
        let body: Vec<&str> = f
            .lines()
            .take_while(|l| *l != "}")
            .filter_map(|l| l.trim().strip_prefix("let x"))
            .filter_map(|l| l.split_once(" = ").map(|(_, rhs)| rhs))
            .collect();
        let mut sorted = body.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), body.len(), "a repeated let in {}", &f[..40]);
        // Each angle's sine and cosine come from one sin_cos call.
        assert!(!f.contains(".sin()") || !f.contains(".cos()") || f.contains("sin_cos"));
    }
}

#[test]
fn angle_differences_share_one_sin_cos_per_angle() {
    // The 5-link chain's mass matrix holds cos(qi - qj) for all 10 pairs: expanded over
    // the 5 angles' own sin_cos, not 10 calls of their own.
    let (s, eom) = chain(5);
    let src = source(&s, &eom, &[]);
    let function = |name: &str| -> String {
        let start = src.find(&format!("pub fn {name}(")).unwrap();
        let end = start + src[start..].find("\n}\n").unwrap();
        src[start..end].to_string()
    };
    for name in ["mass_matrix", "forcing", "rhs"] {
        let body = function(name);
        assert_eq!(body.matches(".sin_cos()").count(), 5, "{name}:\n{body}");
        for i in 0..5 {
            assert!(
                body.contains(&format!("q[{i}].sin_cos()")),
                "{name}: q[{i}]"
            );
        }
        assert!(
            !body.contains(" - q["),
            "{name} still takes a difference of angles"
        );
    }
    // A lone difference with no other use of its angles stays one call.
    let mut s = Scope::new();
    s.constants(["k"]).unwrap();
    s.coordinate_with_speed("a", "ua").unwrap();
    s.coordinate_with_speed("b", "ub").unwrap();
    let mut lm = Lagrange::new(&s).unwrap();
    lm.kinetic_energy("(ua^2 + ub^2)/2")
        .unwrap()
        .potential_energy("-k*cos(a - b)")
        .unwrap();
    let eom = lm.equations_of_motion().unwrap();
    let src = source(&s, &eom, &[]);
    assert!(src.contains("let x0 = q[0] - q[1];"), "{src}");
}

#[test]
fn a_measurement_of_an_unknown_variable_is_refused_with_a_suggestion() {
    let (mut s, eom) = double_pendulum();
    let stray = s.constant("l3").unwrap();
    let err = RustSource::new(&eom)
        .measurement("tip", stray)
        .unwrap_err()
        .to_string();
    assert!(err.contains("measurement 'tip'"), "{err}");
    assert!(
        err.contains("'l3'") && err.contains("did you mean 'l1'"),
        "{err}"
    );
    let q1 = s.get("q1").unwrap().clone();
    let err = RustSource::new(&eom)
        .measurement("a", q1.clone())
        .unwrap()
        .measurement("a", q1)
        .unwrap_err()
        .to_string();
    assert!(err.contains("'a' is declared twice"), "{err}");
}

#[test]
fn emitted_files_are_rustfmt_clean() {
    let Ok(status) = Command::new("rustfmt").arg("--version").output() else {
        eprintln!("skipped: rustfmt is not on PATH");
        return;
    };
    assert!(status.status.success());
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emit-rustfmt");
    std::fs::create_dir_all(&dir).unwrap();
    let (s1, e1) = double_pendulum();
    let (s5, e5) = chain(5);
    let (s0, e0) = driven_pendulum();
    let (s20, e20) = chain(20);
    for (name, src) in [
        ("double.rs", source(&s1, &e1, &FUNCTIONS)),
        ("chain5.rs", source(&s5, &e5, &[])),
        ("chain20.rs", source(&s20, &e20, &[])),
        ("driven.rs", source(&s0, &e0, &[("pivot_x", "x")])),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, src).unwrap();
        let out = Command::new("rustfmt")
            .args(["--edition", "2021", "--check"])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{name} is not rustfmt-clean:\n{}",
            String::from_utf8_lossy(&out.stdout)
        );
    }
}

/// One system of the compiled check: its emitted module and the values to compare.
struct Case {
    module: &'static str,
    scope: Scope,
    eom: EquationsOfMotion,
    measurements: Vec<(&'static str, &'static str)>,
    /// Constants and the five states (q, u, t), the same in the crate and here.
    constants: Vec<f64>,
    states: Vec<(Vec<f64>, Vec<f64>, f64)>,
}

fn case(module: &'static str, (scope, eom): (Scope, EquationsOfMotion), rng: &mut Rng) -> Case {
    let nc = eom.constants().len();
    let n = eom.coordinates().len();
    let constants = (0..nc).map(|_| rng.uniform(0.5, 2.0)).collect();
    let states = (0..5)
        .map(|_| {
            let q = (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect();
            let u = (0..n).map(|_| rng.uniform(-3.0, 3.0)).collect();
            (q, u, rng.uniform(0.0, 10.0))
        })
        .collect();
    Case {
        module,
        scope,
        eom,
        measurements: Vec::new(),
        constants,
        states,
    }
}

fn array(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
    format!("[{}]", items.join(", "))
}

/// The values printed by the crate's main, in order, for one case.
fn main_calls(c: &Case) -> String {
    let mut text = String::new();
    // Inside a block of main: eight spaces.
    let m = c.module;
    text.push_str(&format!("        let p = {};\n", array(&c.constants)));
    for (q, u, t) in &c.states {
        text.push_str(&format!(
            "        let (q, u, t) = ({}, {}, {t:?});\n",
            array(q),
            array(u)
        ));
        for f in [
            "mass_matrix(&p, t, &q, &u).iter().flatten().copied().collect::<Vec<f64>>()",
            "forcing(&p, t, &q, &u).to_vec()",
            "rhs(&p, t, &q, &u).to_vec()",
            "jacobian_q(&p, t, &q, &u).iter().flatten().copied().collect::<Vec<f64>>()",
            "jacobian_u(&p, t, &q, &u).iter().flatten().copied().collect::<Vec<f64>>()",
        ] {
            text.push_str(&format!("        show(&{m}::{f});\n"));
        }
        if !c.measurements.is_empty() {
            text.push_str(&format!(
                "        show(&{m}::measurements(&p, t, &q, &u));\n"
            ));
        }
    }
    for f in [
        "linear_mass(&p)",
        "linear_damping(&p)",
        "linear_stiffness(&p)",
    ] {
        text.push_str(&format!(
            "        show(&{m}::{f}.iter().flatten().copied().collect::<Vec<f64>>());\n"
        ));
    }
    text.push_str(&format!("        show(&{m}::linear_forcing(&p, 1.5));\n"));
    text
}

fn flat(m: &[Vec<Expr>]) -> Vec<Expr> {
    m.iter().flatten().cloned().collect()
}

/// The same values, computed at run time by `Program` (and M v' = f by a textbook LU).
fn expected(c: &Case) -> Vec<Vec<f64>> {
    let eom = &c.eom;
    let n = eom.coordinates().len();
    let mut inputs = eom.constants().to_vec();
    inputs.extend(eom.coordinates().iter().cloned());
    inputs.extend(eom.speeds().iter().cloned());
    inputs.push(Expr::time());
    let compile = |e: &[Expr]| Program::compile(e, &inputs).unwrap();
    let mut m = compile(&flat(eom.mass_matrix()));
    let mut f = compile(eom.forcing());
    let mut jq = compile(&flat(&jacobian(eom.forcing(), eom.coordinates()).unwrap()));
    let mut ju = compile(&flat(&jacobian(eom.forcing(), eom.speeds()).unwrap()));
    let ys: Vec<Expr> = c
        .measurements
        .iter()
        .map(|(_, t)| c.scope.parse(t).unwrap())
        .collect();
    let mut y = compile(&ys);
    let mut out = Vec::new();
    let run = |p: &mut Program, x: &[f64]| {
        let mut o = vec![0.0; p.n_outputs()];
        p.eval(x, &mut o).unwrap();
        o
    };
    for (q, u, t) in &c.states {
        let mut x = c.constants.clone();
        x.extend(q);
        x.extend(u);
        x.push(*t);
        let mv = run(&mut m, &x);
        let fv = run(&mut f, &x);
        let mut dx = u.clone();
        dx.extend(lu_solve(&mv, &fv, n));
        out.extend([mv, fv, dx, run(&mut jq, &x), run(&mut ju, &x)]);
        if !ys.is_empty() {
            out.push(run(&mut y, &x));
        }
    }
    let lin = eom.linearize(&[]).unwrap();
    let mut lin_inputs = eom.constants().to_vec();
    lin_inputs.push(Expr::time());
    let mut x = c.constants.clone();
    x.push(1.5);
    for mat in [lin.mass(), lin.damping(), lin.stiffness()] {
        out.push(run(
            &mut Program::compile(&flat(mat), &lin_inputs).unwrap(),
            &x,
        ));
    }
    out.push(run(
        &mut Program::compile(lin.forcing(), &lin_inputs).unwrap(),
        &x,
    ));
    out
}

/// Doolittle LU without pivoting (M is symmetric positive definite): a different
/// elimination order from the emitted solver's.
fn lu_solve(m: &[f64], b: &[f64], n: usize) -> Vec<f64> {
    let mut a = m.to_vec();
    for k in 0..n {
        for i in k + 1..n {
            a[i * n + k] /= a[k * n + k];
            for j in k + 1..n {
                a[i * n + j] -= a[i * n + k] * a[k * n + j];
            }
        }
    }
    let mut y = b.to_vec();
    for i in 0..n {
        for j in 0..i {
            y[i] -= a[i * n + j] * y[j];
        }
    }
    for i in (0..n).rev() {
        for j in i + 1..n {
            y[i] -= a[i * n + j] * y[j];
        }
        y[i] /= a[i * n + i];
    }
    y
}

/// The strong test: the emitted code, compiled by rustc, computes what `Program` computes.
#[test]
fn compiled_emission_agrees_with_the_program() {
    let mut rng = Rng::new(22);
    let mut double = case("double", double_pendulum(), &mut rng);
    double.measurements = FUNCTIONS.to_vec();
    let chain5 = case("chain5", chain(5), &mut rng);
    let cases = [double, chain5];

    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emit-check");
    std::fs::create_dir_all(dir.join("src")).unwrap();
    std::fs::write(
        dir.join("Cargo.toml"),
        "[package]\nname = \"emit-check\"\nversion = \"0.0.0\"\nedition = \"2021\"\n\
         publish = false\n\n[workspace]\n",
    )
    .unwrap();
    let mut main = String::from(
        "fn show(v: &[f64]) {\n    let t: Vec<String> = v.iter().map(|x| format!(\"{x:.16e}\")).collect();\n    println!(\"{}\", t.join(\" \"));\n}\n\n",
    );
    for c in &cases {
        let measurements: Vec<(&str, &str)> = c.measurements.clone();
        let src = source(&c.scope, &c.eom, &measurements);
        std::fs::write(dir.join(format!("src/{}.rs", c.module)), src).unwrap();
        main.push_str(&format!("mod {};\n", c.module));
    }
    main.push_str("\nfn main() {\n");
    for c in &cases {
        main.push_str("    {\n");
        main.push_str(&main_calls(c));
        main.push_str("    }\n");
    }
    main.push_str("}\n");
    std::fs::write(dir.join("src/main.rs"), main).unwrap();

    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["run", "--offline", "--quiet"])
        .current_dir(&dir)
        .env("CARGO_TARGET_DIR", dir.join("target"))
        .env_remove("RUSTFLAGS")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "the emitted crate failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    let got: Vec<Vec<f64>> = stdout
        .lines()
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect();
    let want: Vec<Vec<f64>> = cases.iter().flat_map(expected).collect();
    assert_eq!(got.len(), want.len(), "{stdout}");
    let mut compared = 0;
    for (row, (g, w)) in got.iter().zip(&want).enumerate() {
        assert_eq!(g.len(), w.len(), "row {row}");
        // Relative to the row's size: an entry that cancels to near zero is judged
        // against the magnitudes it came from.
        let scale = w.iter().fold(0.0_f64, |a, x| a.max(x.abs())).max(1e-300);
        for (k, (a, b)) in g.iter().zip(w).enumerate() {
            assert!(
                (a - b).abs() <= 1e-14 * scale,
                "row {row} entry {k}: emitted {a:e}, Program {b:e}"
            );
            compared += 1;
        }
    }
    assert!(compared > 500, "only {compared} numbers compared");
}
