//! Model files on the command line: `resonance derive` (text, JSON, LaTeX, Rust,
//! `--about`, `--allow-non-equilibrium`, `--set`, `--n-link`), and a model file as SYSTEM
//! of `show`, `simulate` (nonlinear and `--linear`), `frequency-response` and `modes`,
//! checked against the library's `model_file` results and against closed forms.

use resonance::linear::LinearSystem;
use resonance::model_file::{n_link_pendulum, DeriveOptions, ModelFile};
use resonance::prelude::*;
use serde_json::Value;

use super::{column, model_error, parse_csv, png_size, run_fails, run_ok, temp};

/// The path of a shipped model file.
fn shipped(name: &str) -> String {
    format!("{}/models/{name}.toml", env!("CARGO_MANIFEST_DIR"))
}

/// The file's values of the simple pendulum: m, l, g.
const M: f64 = 1.0;
const L: f64 = 1.0;
const G: f64 = 9.81;

/// A JSON array of numbers (or of rows of them).
fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(items) => items.iter().flat_map(numbers).collect(),
        v => vec![v.as_f64().unwrap()],
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

#[test]
fn derive_prints_the_librarys_text_and_json() {
    let file = shipped("double-pendulum");
    let library = ModelFile::read(&file)
        .unwrap()
        .derive(&DeriveOptions::default())
        .unwrap();
    let (text, _) = run_ok(&["derive", &file]);
    assert_eq!(text, format!("{}\n", library.to_text().trim_end()));
    let (json, _) = run_ok(&["derive", &file, "--json"]);
    let cli: Value = serde_json::from_str(&json).unwrap();
    let lib: Value = serde_json::from_str(&library.to_json()).unwrap();
    assert_eq!(cli, lib);
    assert_eq!(cli["coordinates"], serde_json::json!(["q1", "q2"]));
    assert_eq!(cli["equilibrium"], Value::Bool(true));
    // Equal masses and lengths, 1 kg and 1 m: M = [[2, 1], [1, 1]], K = g [[2, 0], [0, 1]].
    assert_eq!(numbers(&cli["linear"]["M"]), [2.0, 1.0, 1.0, 1.0]);
    assert_eq!(numbers(&cli["linear"]["K"]), [2.0 * G, 0.0, 0.0, G]);
    assert_eq!(numbers(&cli["linear"]["C"]), [0.0; 4]);
}

#[test]
fn derive_latex_is_the_textbook_form() {
    let (latex, _) = run_ok(&["derive", &shipped("simple-pendulum"), "--latex"]);
    assert_eq!(
        latex,
        "% simple-pendulum: point mass on a massless rod, swinging in a vertical plane\n\
         % Equations of motion\n\
         \\begin{bmatrix} l^{2} m \\end{bmatrix} \\begin{bmatrix} \\ddot{\\theta} \\end{bmatrix} = \\begin{bmatrix} -g l m \\sin\\left(\\theta\\right) \\end{bmatrix}\n\
         % Linearized about theta = 0, omega = 0\n\
         \\begin{bmatrix} l^{2} m \\end{bmatrix} \\begin{bmatrix} \\ddot{\\theta} \\end{bmatrix} + \\begin{bmatrix} g l m \\end{bmatrix} \\begin{bmatrix} \\theta \\end{bmatrix} = \\begin{bmatrix} 0 \\end{bmatrix}\n"
    );
    let (kept, _) = run_ok(&[
        "derive",
        &shipped("simple-pendulum"),
        "--latex",
        "--keep-speed-names",
    ]);
    assert!(kept.contains("\\dot{\\omega}") && !kept.contains("\\ddot{\\theta}"));
    // --keep-speed-names belongs to --latex.
    run_fails(
        &["derive", &shipped("simple-pendulum"), "--keep-speed-names"],
        2,
    );
}

#[test]
fn derive_about_the_inverted_pendulum_flips_the_stiffness() {
    let pi = std::f64::consts::PI.to_string();
    let (json, _) = run_ok(&[
        "derive",
        &shipped("simple-pendulum"),
        "--json",
        "--about",
        &format!("theta={pi}"),
        "--set",
        "l=2",
    ]);
    let v: Value = serde_json::from_str(&json).unwrap();
    // About θ = π: m l² δθ'' − m g l δθ = 0, with l = 2.
    assert_eq!(
        v["linear"]["about"]["theta"].as_f64(),
        Some(std::f64::consts::PI)
    );
    assert!(close(numbers(&v["linear"]["M"])[0], M * 4.0, 1e-12));
    assert!(close(numbers(&v["linear"]["K"])[0], -M * G * 2.0, 1e-12));
    let stderr = model_error(
        &["derive", &shipped("simple-pendulum"), "--about", "phi=1"],
        "unknown name 'phi'",
    );
    assert!(stderr.contains("theta, omega"), "{stderr}");
}

#[test]
fn a_point_that_is_not_an_equilibrium_is_refused_unless_allowed() {
    let file = shipped("sprung-pendulum");
    let stderr = model_error(&["derive", &file], "is not an equilibrium");
    assert!(stderr.contains("theta = 0.1"), "{stderr}");
    assert!(stderr.contains("--allow-non-equilibrium"), "{stderr}");
    let (json, _) = run_ok(&["derive", &file, "--json", "--allow-non-equilibrium"]);
    let v: Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["equilibrium"], Value::Bool(false));
    // m l² θ'' + c θ' + (m g l cos θ0 + k) δθ = T0 cos(w t), at θ0 = 0.1.
    assert!(close(numbers(&v["linear"]["C"])[0], 0.1, 1e-12));
    let k = G * 0.1_f64.cos() + 2.0;
    assert!(close(numbers(&v["linear"]["K"])[0], k, 1e-12));
    assert_eq!(v["linear"]["F"], serde_json::json!(["0.5*cos(3*time)"]));
}

#[test]
fn set_and_file_errors_say_where_and_what_to_do() {
    let stderr = model_error(
        &["derive", &shipped("simple-pendulum"), "--set", "M=2"],
        "unknown name 'M' in the model file",
    );
    assert!(stderr.contains("did you mean 'm'?"), "{stderr}");
    let bad = temp("bad.toml");
    std::fs::write(
        &bad,
        "name = \"bad\"\nconstants = [{ name = \"m\", value = 1.0 }]\n\
         coordinates = [{ name = \"x\", value = 0.0, speed = \"v\" }]\n\
         kinetic = \"m*v^2/2\"\npotential = \"x^2/2 + mm*x\"\n",
    )
    .unwrap();
    let path = bad.to_str().unwrap();
    // Line 5, column 22 is the 'mm' inside the string (its column 9).
    for command in ["derive", "simulate", "show", "modes"] {
        let stderr = model_error(
            &[command, path],
            &format!("{path}:5:22: in 'potential', column 9: unknown name 'mm'"),
        );
        assert!(stderr.contains("correct the model file"), "{stderr}");
    }
    model_error(
        &["derive", "no/such/model.toml"],
        "could not read the model file",
    );
}

#[test]
fn derive_rust_prints_the_emitted_equations() {
    let file = shipped("double-pendulum");
    let library = ModelFile::read(&file)
        .unwrap()
        .rust_source(&DeriveOptions::default())
        .unwrap();
    let (code, _) = run_ok(&["derive", &file, "--rust"]);
    assert_eq!(code.trim_end(), library.trim_end());
    assert!(code.contains("pub fn linear_stiffness(p: &[f64; 5]) -> [[f64; 2]; 2]"));
    assert!(code.contains("pub const MEASUREMENTS: [&str; 2] = [\"x2\", \"y2\"];"));
    // About another point: the linearization moves with it (or is refused there).
    let (about, _) = run_ok(&[
        "derive",
        &file,
        "--rust",
        "--about",
        "q2=3.141592653589793",
        "--allow-non-equilibrium",
    ]);
    assert_ne!(about, code);
    let stderr = model_error(
        &["derive", &file, "--rust", "--about", "q1=0.5"],
        "is not an equilibrium",
    );
    assert!(stderr.contains("--allow-non-equilibrium"), "{stderr}");
    run_fails(&["derive", &file, "--rust", "--json"], 2);
}

#[test]
fn n_link_prints_the_generators_model_file() {
    let (text, _) = run_ok(&["derive", "--n-link", "3"]);
    assert_eq!(text.trim_end(), n_link_pendulum(3).unwrap().trim_end());
    let model = ModelFile::parse(&text, "3-link.toml").unwrap();
    assert_eq!(model.coordinates().len(), 3);
    model_error(&["derive", "--n-link", "0"], "");
    run_fails(&["derive", "--n-link", "2", "--json"], 2);
    run_fails(&["derive"], 2);
}

#[test]
fn show_reads_a_model_file() {
    let (json, _) = run_ok(&[
        "show",
        &shipped("sprung-pendulum"),
        "--json",
        "--set",
        "k=3",
    ]);
    let v: Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["name"], "sprung-pendulum");
    assert_eq!(v["constants"]["k"], 3.0);
    assert_eq!(v["coordinates"]["theta"], 0.1);
    assert_eq!(v["units"]["omega"], "rad/s");
    assert_eq!(v["canonical"], Value::Null);
}

#[test]
fn simulate_runs_the_derived_nonlinear_system() {
    let file = shipped("simple-pendulum");
    let (out, _) = run_ok(&["simulate", &file, "--duration", "2", "--sample-rate", "20"]);
    let mut sys = ModelFile::read(&file).unwrap().system().unwrap();
    let t = sys
        .free_response(Sampling::until(2.0).at_rate(20.0))
        .unwrap();
    assert_eq!(out, t.to_csv_string().unwrap());
    // Independently: the energy m l² ω²/2 + m g l (1 − cos θ) stays m l² ω0²/2.
    let csv = parse_csv(&out);
    let (theta, omega) = (column(&csv, "theta"), column(&csv, "omega"));
    let e0 = M * L * L / 2.0;
    for (q, u) in theta.iter().zip(&omega) {
        let e = M * L * L * u * u / 2.0 + M * G * L * (1.0 - q.cos());
        assert!((e - e0).abs() < 1e-6 * e0, "energy {e} vs {e0}");
    }
    let stderr = model_error(
        &[
            "simulate",
            &file,
            "--forcing",
            "sinusoid(amplitude=1, frequency=2)",
        ],
        "simulated as its nonlinear equations",
    );
    assert!(stderr.contains("--linear"), "{stderr}");
    model_error(
        &["simulate", "simple-pendulum", "--linear"],
        "--linear linearizes a model file",
    );
}

#[test]
fn simulate_linear_runs_the_librarys_linear_system() {
    let file = shipped("sprung-pendulum");
    let args = ["--set", "theta=0", "--duration", "3", "--sample-rate", "10"];
    let (out, _) = run_ok(&[&["simulate", &file, "--linear"][..], &args].concat());
    let mut model = ModelFile::read(&file).unwrap();
    model.set("theta", 0.0).unwrap();
    let mut linear = model.linear_system(&DeriveOptions::default()).unwrap();
    let t = linear
        .forced_response(Sampling::until(3.0).at_rate(10.0))
        .unwrap();
    assert_eq!(out, t.to_csv_string().unwrap());
    assert!(parse_csv(&out)
        .0
        .contains(&"forcing_function_theta".to_string()));

    // The simple pendulum from θ = 0 with ω0 = 1: θ = (ω0/ωn) sin(ωn t), ωn = √(g/l).
    let (out, _) = run_ok(&[
        "simulate",
        &shipped("simple-pendulum"),
        "--linear",
        "--duration",
        "2",
        "--sample-rate",
        "10",
    ]);
    let csv = parse_csv(&out);
    let wn = (G / L).sqrt();
    for (t, q) in column(&csv, "time").iter().zip(column(&csv, "theta")) {
        assert!((q - (wn * t).sin() / wn).abs() < 1e-9, "t = {t}: {q}");
    }
}

#[test]
fn simulate_plots_a_model_file() {
    let path = temp("double.png");
    run_ok(&[
        "simulate",
        &shipped("double-pendulum"),
        "--duration",
        "1",
        "--sample-rate",
        "20",
        "--plot",
        path.to_str().unwrap(),
    ]);
    assert!(png_size(&path).0 > 100);
    model_error(
        &[
            "simulate",
            &shipped("double-pendulum"),
            "--animate",
            "x.gif",
        ],
        "has no drawing",
    );
}

#[test]
fn modes_and_frequency_response_use_the_linearization() {
    let (json, stderr) = run_ok(&["modes", &shipped("double-pendulum"), "--json"]);
    assert!(
        stderr.contains("linearization about q1 = 0, q2 = 0"),
        "{stderr}"
    );
    let v: Value = serde_json::from_str(&json).unwrap();
    // Equal masses and lengths: ω² = (g/l)(2 ∓ √2), each twice (±i).
    let wn = numbers(&v["natural_frequencies"]);
    let slow = (G * (2.0 - 2f64.sqrt())).sqrt();
    let fast = (G * (2.0 + 2f64.sqrt())).sqrt();
    for (got, want) in wn.iter().zip([slow, slow, fast, fast]) {
        assert!(close(*got, want, 1e-10), "{got} vs {want}");
    }
    assert_eq!(v["stability"], "marginally stable");

    // l²m θ'' + c θ' + (m g l + k) θ = F cos(w t): |Θ| = F / √((mgl + k − ml² w²)² + (c w)²).
    let (csv, _) = run_ok(&[
        "frequency-response",
        &shipped("sprung-pendulum"),
        "--set",
        "theta=0",
        "--frequencies",
        "1,3,5",
        "--amplitude",
        "2",
    ]);
    let csv = parse_csv(&csv);
    let k = M * G * L + 2.0;
    for (w, a) in column(&csv, "frequency")
        .iter()
        .zip(column(&csv, "amplitude"))
    {
        let exact = 2.0 / ((k - M * L * L * w * w).powi(2) + (0.1 * w).powi(2)).sqrt();
        assert!(close(a, exact, 1e-12), "w = {w}: {a} vs {exact}");
    }
    model_error(
        &["frequency-response", &shipped("sprung-pendulum")],
        "is not an equilibrium",
    );
}
