//! Model files: every shipped model's derivation against SymPy, the ones with a built-in
//! twin against its canonical matrices, every format error by its full text, the textbook
//! LaTeX as snapshots, the n-link generator against the closed form.

use resonance::model_file::{n_link_pendulum, DeriveOptions, ModelFile};
use resonance::prelude::*;
use resonance::sym::Textbook;
use resonance_testing::compare::relative_error;
use serde_json::Value;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn read(name: &str) -> ModelFile {
    ModelFile::read(format!("{ROOT}/models/{name}.toml")).unwrap()
}

fn derive(model: &ModelFile, about: &[(&str, f64)]) -> resonance::model_file::Derivation {
    let options = DeriveOptions {
        about: about.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        allow_non_equilibrium: false,
    };
    model.derive(&options).unwrap()
}

fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(items) => items.iter().flat_map(numbers).collect(),
        Value::Number(n) => vec![n.as_f64().unwrap()],
        other => panic!("not a number: {other}"),
    }
}

fn strings(v: &Value) -> Vec<String> {
    match v {
        Value::Array(items) => items.iter().flat_map(strings).collect(),
        Value::String(s) => vec![s.clone()],
        other => panic!("not a string: {other}"),
    }
}

/// The model's names as a scope (constants, then coordinates with their speeds), and
/// the variables in the order constants, coordinates, speeds, time.
fn scope_of(model: &ModelFile) -> (Scope, Vec<Expr>) {
    let mut s = Scope::new();
    let mut vars = Vec::new();
    for c in model.constants() {
        vars.push(s.constant(&c.name).unwrap());
    }
    let mut speeds = Vec::new();
    for q in model.coordinates() {
        vars.push(s.coordinate_with_speed(&q.name, &q.speed).unwrap());
        speeds.push(s.get(&q.speed).unwrap().clone());
    }
    vars.extend(speeds);
    vars.push(Expr::time());
    (s, vars)
}

fn eval_all(scope: &Scope, vars: &[Expr], texts: &[String], values: &[f64]) -> Vec<f64> {
    texts
        .iter()
        .map(|t| scope.parse(t).unwrap().eval(vars, values).unwrap())
        .collect()
}

#[test]
fn every_shipped_model_derives_as_sympy_does() {
    let text = std::fs::read_to_string(format!("{ROOT}/tests/fixtures/models_sympy.json")).unwrap();
    let fixtures: Value = serde_json::from_str(&text).unwrap();
    let models = fixtures["models"].as_array().unwrap();
    let shipped = std::fs::read_dir(format!("{ROOT}/models")).unwrap().count();
    assert_eq!(
        models.len(),
        shipped,
        "every shipped model has its SymPy reference"
    );
    for reference in models {
        let file = reference["file"].as_str().unwrap();
        let model = ModelFile::read(format!("{ROOT}/{file}")).unwrap();
        let k = numbers(&reference["K"]);
        let residual = numbers(&reference["residual"]);
        let scale = k
            .iter()
            .chain(&numbers(&reference["M"]))
            .fold(1.0_f64, |s, x| s.max(x.abs()));
        let equilibrium = residual.iter().all(|r| r.abs() <= 1e-12 * scale);
        let options = DeriveOptions {
            about: Vec::new(),
            allow_non_equilibrium: !equilibrium,
        };
        // Through the JSON, as `resonance derive --json` prints it.
        let json: Value = serde_json::from_str(&model.derive(&options).unwrap().to_json()).unwrap();
        assert_eq!(json["equilibrium"], Value::Bool(equilibrium), "{file}");
        assert_eq!(json["coordinates"], reference["coordinates"], "{file}");
        assert_eq!(json["speeds"], reference["speeds"], "{file}");
        let (scope, vars) = scope_of(&model);
        let constants: Vec<f64> = model.constants().iter().map(|c| c.value).collect();
        let mass = strings(&json["mass_matrix"]);
        let forcing = strings(&json["forcing"]);
        for case in reference["cases"].as_array().unwrap() {
            let mut values = constants.clone();
            values.extend(numbers(&case["coordinates"]));
            values.extend(numbers(&case["speeds"]));
            values.push(case["time"].as_f64().unwrap());
            let m = eval_all(&scope, &vars, &mass, &values);
            let f = eval_all(&scope, &vars, &forcing, &values);
            assert!(
                relative_error(&m, &numbers(&case["mass_matrix"])) < 1e-12,
                "{file}: M {m:?}"
            );
            assert!(
                relative_error(&f, &numbers(&case["forcing"])) < 1e-12,
                "{file}: f {f:?}"
            );
        }
        let about = &json["linear"]["about"];
        assert_eq!(
            about.as_object().unwrap().len(),
            2 * model.coordinates().len()
        );
        for (q, value) in model.coordinates().iter().zip(numbers(&reference["about"])) {
            assert_eq!(about[&q.name].as_f64(), Some(value), "{file}");
            assert_eq!(
                about[&q.speed].as_f64(),
                Some(0.0),
                "{file}: speeds at rest"
            );
        }
        for key in ["M", "C", "K"] {
            let ours = numbers(&json["linear"][key]);
            let theirs = numbers(&reference[key]);
            let err = relative_error(&ours, &theirs);
            assert!(
                err < 1e-12,
                "{file}: {key} {ours:?} vs {theirs:?} ({err:e})"
            );
        }
        let f_text = strings(&json["linear"]["F"]);
        for at in reference["F"].as_array().unwrap() {
            let time = at["time"].as_f64().unwrap();
            let mut values = vec![0.0; vars.len()];
            *values.last_mut().unwrap() = time;
            let ours = eval_all(&scope, &vars, &f_text, &values);
            let theirs = numbers(&at["values"]);
            assert!(
                relative_error(&ours, &theirs) < 1e-12,
                "{file}: F({time}) {ours:?} vs {theirs:?}"
            );
        }
    }
}

fn assert_matrix(ours: &[Vec<f64>], theirs: &DMatrix<f64>, what: &str) {
    let flat: Vec<f64> = ours.iter().flatten().copied().collect();
    let reference: Vec<f64> = theirs.transpose().iter().copied().collect();
    let err = relative_error(&flat, &reference);
    assert!(err < 1e-12, "{what}: {flat:?} vs {reference:?}");
}

#[test]
fn the_pendulums_linearize_to_their_built_in_twins() {
    for (file, builtin) in [
        ("simple-pendulum", resonance::systems::simple_pendulum()),
        ("compound-pendulum", resonance::systems::compound_pendulum()),
    ] {
        let model = read(file);
        let d = derive(&model, &[]);
        let c = builtin.canonical_coefficients().unwrap();
        assert_eq!(d.linear.mass, [[c.mass]], "{file}");
        assert_eq!(d.linear.damping, [[c.damping]], "{file}");
        assert!(
            relative_error(&[d.linear.stiffness[0][0]], &[c.stiffness]) < 1e-15,
            "{file}"
        );
    }
    // The file's constants are the built-ins' defaults.
    let simple = resonance::systems::simple_pendulum();
    let model = read("simple-pendulum");
    for (ours, theirs) in [
        ("m", "pendulum_mass"),
        ("l", "pendulum_length"),
        ("g", "acc_due_to_gravity"),
    ] {
        let value = model
            .constants()
            .iter()
            .find(|c| c.name == ours)
            .unwrap()
            .value;
        assert_eq!(value, simple.constant(theirs).unwrap(), "{ours}");
    }
    let compound = resonance::systems::compound_pendulum();
    let model = read("compound-pendulum");
    for (ours, theirs) in [
        ("m", "pendulum_mass"),
        ("I", "inertia_about_joint"),
        ("d", "joint_to_mass_center"),
    ] {
        let value = model
            .constants()
            .iter()
            .find(|c| c.name == ours)
            .unwrap()
            .value;
        assert_eq!(value, compound.constant(theirs).unwrap(), "{ours}");
    }
}

#[test]
fn the_book_on_a_cup_linearizes_to_its_built_in_twin_times_the_mass() {
    let model = read("book-on-cup");
    let d = derive(&model, &[]);
    let builtin = resonance::systems::book_on_cup();
    // The built-in divides the equation by the book's mass; the file keeps it.
    let m = builtin.constant("mass").unwrap();
    let c = builtin.canonical_coefficients().unwrap();
    assert!(relative_error(&[d.linear.mass[0][0] / m], &[c.mass]) < 1e-14);
    assert!(relative_error(&[d.linear.stiffness[0][0] / m], &[c.stiffness]) < 1e-14);
    assert_eq!(d.linear.damping, [[0.0]]);
    for (ours, theirs) in [
        ("d", "thickness"),
        ("l", "length"),
        ("r", "radius"),
        ("m", "mass"),
    ] {
        let value = model
            .constants()
            .iter()
            .find(|c| c.name == ours)
            .unwrap()
            .value;
        assert_eq!(value, builtin.constant(theirs).unwrap(), "{ours}");
    }
    // Nonlinear: the rolling contact's r² θ² ω²/2 is in the mass matrix away from rest.
    assert_eq!(d.mass_matrix, [["m*(12*r^2*theta^2 + 4*d^2 + l^2)/12"]]);
}

#[test]
fn the_ball_channel_pendulum_linearizes_to_its_built_in_twin_and_moves_like_it() {
    let model = read("ball-channel-pendulum");
    let d = derive(&model, &[]);
    let builtin = resonance::systems::ball_channel_pendulum();
    let m = builtin.canonical_matrices().unwrap();
    assert_matrix(&d.linear.mass, &m.mass, "M");
    assert_matrix(&d.linear.damping, &m.damping, "C");
    assert_matrix(&d.linear.stiffness, &m.stiffness, "K");
    // Simulated from the built-in's initial state, the derived nonlinear system follows
    // the built-in nonlinear one (written by hand, an independent route).
    let mut reference = resonance::systems::ball_channel_pendulum_nonlinear();
    let mut derived = model.system().unwrap();
    for name in ["theta", "phi"] {
        derived
            .set_coordinate(name, reference.coordinate(name).unwrap())
            .unwrap();
    }
    for name in ["alpha", "beta"] {
        derived
            .set_speed(name, reference.speed(name).unwrap())
            .unwrap();
    }
    let a = derived.free_response(2.0).unwrap();
    let b = reference.free_response(2.0).unwrap();
    for name in ["theta", "phi", "alpha", "beta"] {
        let err = relative_error(a.column(name).unwrap(), b.column(name).unwrap());
        assert!(err < 1e-6, "{name}: {err:e}");
    }
}

#[test]
fn the_n_link_pendulum_linearizes_to_the_closed_form() {
    let model = ModelFile::parse(&n_link_pendulum(3).unwrap(), "three.toml").unwrap();
    let d = derive(&model, &[]);
    // Unit masses and lengths at rest: M_ij = number of bobs at or below link max(i, j),
    // K = diag(3, 2, 1) g.
    assert_eq!(
        d.linear.mass,
        [[3.0, 2.0, 1.0], [2.0, 2.0, 1.0], [1.0, 1.0, 1.0]]
    );
    let g = 9.81;
    let k: Vec<f64> = d.linear.stiffness.iter().flatten().copied().collect();
    let exact = [3.0 * g, 0.0, 0.0, 0.0, 2.0 * g, 0.0, 0.0, 0.0, g];
    assert!(relative_error(&k, &exact) < 1e-15);
    assert_eq!(model.measurements().len(), 6);
    assert_eq!(
        n_link_pendulum(0).unwrap_err().to_string(),
        "an n-link pendulum needs 1 to 20 links, but 0 were asked for"
    );
}

#[test]
fn set_and_about_change_the_derivation() {
    let mut model = read("simple-pendulum");
    model.set("l", 2.0).unwrap();
    let d = derive(&model, &[]);
    assert_eq!(d.linear.mass, [[4.0]]);
    assert!((d.linear.stiffness[0][0] - 2.0 * 9.81).abs() < 1e-14);
    // Upside down is an equilibrium too, with negative stiffness.
    let d = derive(&model, &[("theta", PI)]);
    assert!((d.linear.stiffness[0][0] + 2.0 * 9.81).abs() < 1e-13);
    let err = model
        .derive(&DeriveOptions {
            about: vec![("thta".into(), 0.0)],
            allow_non_equilibrium: false,
        })
        .unwrap_err();
    assert!(err.to_string().ends_with(
        "unknown name 'thta' in the operating point (coordinates and speeds only) (did you mean 'theta'?); the system has: theta, omega"
    ), "{err}");
}

#[test]
fn a_point_that_is_not_an_equilibrium_is_refused_unless_allowed() {
    let model = read("sprung-pendulum");
    let err = model.derive(&DeriveOptions::default()).unwrap_err();
    let file = format!("{ROOT}/models/sprung-pendulum.toml");
    assert_eq!(
        err.to_string(),
        format!("{file}: the operating point theta = 0.1, omega = 0 is not an equilibrium for the current constants: the generalized forces there do not vanish (on theta: -1.1793658173053843); choose an equilibrium (--about NAME=VALUE, or the coordinates' values in the file), or pass --allow-non-equilibrium to linearize about it all the same")
    );
    let d = model
        .derive(&DeriveOptions {
            about: Vec::new(),
            allow_non_equilibrium: true,
        })
        .unwrap();
    assert!(!d.equilibrium);
    // K = k + m g l cos(0.1); the driving torque stays the input.
    let k = 2.0 + 9.81 * 0.1_f64.cos();
    assert!((d.linear.stiffness[0][0] - k).abs() < 1e-14);
    assert_eq!(d.linear.forcing, ["0.5*cos(3*time)"]);
    let d = derive(&model, &[("theta", 0.0)]);
    assert!(d.equilibrium);
    assert_eq!(d.linear.damping, [[0.1]]);
}

// --- The format's errors, each by its full text ---

const GOOD: &str = r#"name = "pendulum"
constants = [
  { name = "m", value = 1.0, unit = "kg" },
  { name = "l", value = 1.0 },
  { name = "g", value = 9.81 },
]
coordinates = [ { name = "theta", value = 0.0, speed = "omega" } ]
kinetic = "m*l^2*omega^2/2"
potential = "-m*g*l*cos(theta)"
"#;

fn error_of(text: &str) -> String {
    ModelFile::parse(text, "p.toml").unwrap_err().to_string()
}

#[test]
fn the_reference_text_reads() {
    let model = ModelFile::parse(GOOD, "p.toml").unwrap();
    assert_eq!(model.name(), "pendulum");
    assert_eq!(model.constants()[0].unit.as_deref(), Some("kg"));
}

#[test]
fn missing_keys_are_named_with_what_the_table_needs() {
    assert_eq!(
        error_of(&GOOD.replace("kinetic = \"m*l^2*omega^2/2\"\n", "")),
        "p.toml:1:1: the model has no 'kinetic'; a model file needs name, constants, coordinates, kinetic and potential (description, dissipation, forces and measurements are optional)"
    );
    assert_eq!(
        error_of(&GOOD.replace("{ name = \"l\", value = 1.0 }", "{ name = \"l\" }")),
        "p.toml:4:3: constant 2 ('l') has no 'value'; a constant needs name and value (unit and doc are optional), for example { name = \"m\", value = 1.0, unit = \"kg\" }"
    );
    assert_eq!(
        error_of(&GOOD.replace(", speed = \"omega\"", "")),
        "p.toml:7:17: coordinate 1 ('theta') has no 'speed'; a coordinate needs name, value and speed (unit and speed_value are optional), for example { name = \"theta\", value = 0.1, unit = \"rad\", speed = \"omega\" }"
    );
}

#[test]
fn unknown_keys_list_the_valid_ones_and_the_closest() {
    assert_eq!(
        error_of(&GOOD.replace("kinetic =", "kinetc =")),
        "p.toml:8:1: unknown key 'kinetc' in the model; did you mean 'kinetic'?; valid keys: name, description, constants, coordinates, kinetic, potential, dissipation, forces, measurements"
    );
    assert_eq!(
        error_of(&GOOD.replace("unit = \"kg\"", "units = \"kg\"")),
        "p.toml:3:30: unknown key 'units' in constant 1; did you mean 'unit'?; valid keys: name, value, unit, doc"
    );
}

#[test]
fn a_bad_expression_points_at_its_column_in_the_file() {
    // Column 7 of the string is column 18 of line 8.
    assert_eq!(
        error_of(&GOOD.replace("omega^2/2", "omgea^2/2")),
        "p.toml:8:18: in 'kinetic', column 7: unknown name 'omgea'; did you mean 'omega'?; declared names: m, l, g, theta, omega"
    );
    assert_eq!(
        error_of(&GOOD.replace("-m*g*l*cos(theta)", "-m*g*(l + )")),
        "p.toml:9:24: in 'potential', column 11: expected a number, a name or '(', found ')'"
    );
    assert_eq!(
        error_of(&GOOD.replace("-m*g*l*cos(theta)", "-m*g*l*cos(theta)*omega")),
        "p.toml:9:13: in 'potential': the potential energy uses the speed 'omega', but a potential energy depends only on the coordinates, constants and time; put terms with speeds in the kinetic energy, or in the dissipation function if they dissipate energy"
    );
}

#[test]
fn a_speed_without_its_coordinate_is_refused() {
    assert_eq!(
        error_of(&GOOD.replace("{ name = \"theta\", value = 0.0, speed = \"omega\" }", "{ value = 0.0, speed = \"omega\" }")),
        "p.toml:7:40: coordinate 1 has the speed 'omega' but no coordinate name: a speed belongs to the coordinate declared with it; add name, for example { name = \"theta\", value = 0.1, speed = \"omega\" }"
    );
    assert_eq!(
        error_of(&format!("{GOOD}forces = {{ omega = \"0.1\" }}\n")),
        "p.toml:10:12: in 'forces': 'omega' is the speed of the coordinate 'theta', but the generalized force on 'omega' needs a coordinate; use 'theta'"
    );
    assert_eq!(
        error_of(&format!("{GOOD}forces = {{ thta = \"0.1\" }}\n")),
        "p.toml:10:12: in 'forces': the generalized force on 'thta' uses 'thta', which is not declared; did you mean 'theta'?; declared names: theta"
    );
}

#[test]
fn a_name_declared_twice_is_refused_where_it_is_repeated() {
    assert_eq!(
        error_of(&GOOD.replace("{ name = \"g\", value = 9.81 }", "{ name = \"m\", value = 9.81 }")),
        "p.toml:5:12: 'm' is declared twice: as a constant on line 3 again here; each name names one quantity, so rename one of them"
    );
    assert_eq!(
        error_of(&GOOD.replace("speed = \"omega\"", "speed = \"l\"")),
        "p.toml:7:56: 'l' is declared twice: as a constant on line 4 and as a speed here; each name names one quantity, so rename one of them"
    );
}

#[test]
fn values_of_the_wrong_kind_are_refused() {
    assert_eq!(
        error_of(&GOOD.replace("value = 9.81", "value = \"9.81\"")),
        "p.toml:5:25: 'value' of constant 3 ('g') must be a number, found a string \"9.81\""
    );
    assert_eq!(
        error_of(&GOOD.replace("value = 9.81", "value = inf")),
        "p.toml:5:25: 'value' of constant 3 ('g') must be a finite number, found inf"
    );
    assert_eq!(
        error_of(&GOOD.replace("coordinates = [ { name = \"theta\", value = 0.0, speed = \"omega\" } ]", "coordinates = []")),
        "p.toml:7:15: 'coordinates' is empty, but Lagrange's method needs at least one generalized coordinate; a coordinate needs name, value and speed (unit and speed_value are optional), for example { name = \"theta\", value = 0.1, unit = \"rad\", speed = \"omega\" }"
    );
    assert_eq!(
        error_of(&GOOD.replace("name = \"pendulum\"", "name = \"pendulum")),
        "p.toml:1:17: this is not valid TOML: invalid basic string, expected `\"`"
    );
    assert_eq!(
        error_of(&GOOD.replace("name = \"l\"", "name = \"time\"")),
        "p.toml:4:12: 'time' cannot be a constant name: 'time' (in any case) is reserved for the simulation time; choose another name such as 't0' or 'duration'"
    );
}

#[test]
fn an_integer_value_reads_as_a_number() {
    let model = ModelFile::parse(&GOOD.replace("value = 9.81", "value = 10"), "p.toml").unwrap();
    assert_eq!(model.constants()[2].value, 10.0);
}

// --- Textbook LaTeX snapshots ---

#[test]
fn latex_of_the_sprung_pendulum_is_a_textbook_s() {
    let model = read("sprung-pendulum");
    let d = derive(&model, &[("theta", 0.0)]);
    assert_eq!(
        d.to_latex(Textbook::default()),
        concat!(
            "% sprung-pendulum: pendulum with a torsional spring at the pivot\n",
            "% Equations of motion\n",
            r"\begin{bmatrix} l^{2} m \end{bmatrix} \begin{bmatrix} \ddot{\theta} \end{bmatrix} = \begin{bmatrix} -c \dot{\theta} - k \theta - g l m \sin\left(\theta\right) + T_{0} \cos\left(w t\right) \end{bmatrix}",
            "\n% Linearized about theta = 0, omega = 0\n",
            r"\begin{bmatrix} l^{2} m \end{bmatrix} \begin{bmatrix} \ddot{\theta} \end{bmatrix} + \begin{bmatrix} c \end{bmatrix} \begin{bmatrix} \dot{\theta} \end{bmatrix} + \begin{bmatrix} k + g l m \end{bmatrix} \begin{bmatrix} \theta \end{bmatrix} = \begin{bmatrix} T_{0} \cos\left(w t\right) \end{bmatrix}",
            "\n"
        )
    );
    let named = d.to_latex(Textbook {
        keep_speed_names: true,
    });
    assert!(
        named.contains(
            r"\begin{bmatrix} \dot{\omega} \end{bmatrix} = \begin{bmatrix} -c \omega - k \theta"
        ),
        "{named}"
    );
}

#[test]
fn latex_of_the_double_pendulum_has_subscripts_and_of_the_ball_channel_italics() {
    let d = derive(&read("double-pendulum"), &[]);
    assert_eq!(
        d.linearization().to_textbook_latex(Textbook::default()),
        concat!(
            r"\begin{bmatrix} l_{1}^{2} \left(m_{1} + m_{2}\right) & l_{1} l_{2} m_{2} \\ l_{1} l_{2} m_{2} & l_{2}^{2} m_{2} \end{bmatrix} \begin{bmatrix} \ddot{q}_{1} \\ \ddot{q}_{2} \end{bmatrix}",
            r" + \begin{bmatrix} g l_{1} \left(m_{1} + m_{2}\right) & 0 \\ 0 & g l_{2} m_{2} \end{bmatrix} \begin{bmatrix} q_{1} \\ q_{2} \end{bmatrix} = \begin{bmatrix} 0 \\ 0 \end{bmatrix}"
        )
    );
    let d = derive(&read("ball-channel-pendulum"), &[]);
    assert_eq!(
        d.linearization().to_textbook_latex(Textbook::default()),
        concat!(
            r"\begin{bmatrix} l^{2} \mathit{mp} + \mathit{mb} r^{2} & -\mathit{mb} r^{2} \\ -\mathit{mb} r^{2} & \mathit{mb} r^{2} \end{bmatrix} \begin{bmatrix} \ddot{\theta} \\ \ddot{\phi} \end{bmatrix}",
            r" + \begin{bmatrix} g l \mathit{mp} & g \mathit{mb} r \\ g \mathit{mb} r & g \mathit{mb} r \end{bmatrix} \begin{bmatrix} \theta \\ \phi \end{bmatrix} = \begin{bmatrix} 0 \\ 0 \end{bmatrix}"
        )
    );
    // Away from zero the coordinates are deviations.
    let d = derive(&read("spring-pendulum"), &[]);
    assert!(d
        .linearization()
        .to_textbook_latex(Textbook::default())
        .contains(r"\begin{bmatrix} \delta \ddot{r} \\ \ddot{\theta} \end{bmatrix}"));
}

#[test]
fn the_plain_latex_printer_is_unchanged() {
    let d = derive(&read("ball-channel-pendulum"), &[]);
    assert_eq!(
        d.linearization().mass()[0][0].to_latex(),
        r"l^{2} \mathrm{mp} + \mathrm{mb} r^{2}"
    );
}

#[test]
fn the_derived_system_keeps_the_files_values_units_and_measurements() {
    let sys = read("sprung-pendulum").system().unwrap();
    assert_eq!(sys.coordinate("theta").unwrap(), 0.1);
    assert_eq!(sys.constant("T0").unwrap(), 0.5);
    let p = sys.model().parameters();
    assert_eq!(p.unit("theta").unwrap().as_deref(), Some("rad"));
    assert_eq!(p.unit("omega").unwrap().as_deref(), Some("rad/s"));
    assert_eq!(sys.measurement("bob_x").unwrap(), 0.1_f64.sin());
}
