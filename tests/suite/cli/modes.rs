//! `resonance modes`: closed-form eigenvalues, the order, the scaling of the shapes and
//! the stability verdicts, and nonlinear systems through their linearization.

use resonance::prelude::*;
use resonance::systems::{self, BuiltIn};
use serde_json::Value;

use super::run_ok;

fn modes_json(args: &[&str]) -> (Value, String) {
    let mut all = vec!["modes"];
    all.extend(args);
    all.push("--json");
    let (out, err) = run_ok(&all);
    (serde_json::from_str(&out).unwrap(), err)
}

fn complex(v: &Value) -> (f64, f64) {
    (v["re"].as_f64().unwrap(), v["im"].as_f64().unwrap())
}

#[test]
fn one_dof_eigenvalues_are_minus_zeta_wn_plus_minus_i_wd() {
    let (json, _) = modes_json(&[
        "mass-spring-damper",
        "--set",
        "damping=4",
        "--set",
        "mass=4",
    ]);
    let keys: Vec<&str> = json
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(
        keys,
        [
            "coordinates",
            "eigenvalues",
            "natural_frequencies",
            "damping_ratios",
            "mode_shapes",
            "stability"
        ]
    );
    // m = 4, c = 4, k = 100: wn = 5, zeta = c / (2 sqrt(k m)) = 0.1.
    let (wn, zeta) = (5.0, 0.1);
    let wd = wn * (1.0f64 - zeta * zeta).sqrt();
    let l: Vec<(f64, f64)> = json["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(complex)
        .collect();
    assert_eq!(l.len(), 2);
    for (lambda, im) in l.iter().zip([wd, -wd]) {
        assert!(
            (lambda.0 - -zeta * wn).abs() < 1e-13 && (lambda.1 - im).abs() < 1e-13,
            "{lambda:?}"
        );
    }
    for i in 0..2 {
        assert!((json["natural_frequencies"][i].as_f64().unwrap() - wn).abs() < 1e-13);
        assert!((json["damping_ratios"][i].as_f64().unwrap() - zeta).abs() < 1e-13);
        assert_eq!(complex(&json["mode_shapes"][i][0]), (1.0, 0.0));
    }
    assert_eq!(json["coordinates"], serde_json::json!(["position"]));
    assert_eq!(json["stability"], "stable");
}

#[test]
fn the_building_has_the_chain_frequencies_in_order_with_shapes_scaled_to_one() {
    let (json, _) = modes_json(&["four-story-building"]);
    // Four equal masses and springs, fixed at the ground: w_j = 2 sqrt(k/m) sin((2j - 1) pi / 18).
    let ratio: f64 = 5000.0 / 4000.0;
    let l: Vec<(f64, f64)> = json["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(complex)
        .collect();
    assert_eq!(l.len(), 8);
    for j in 0..4 {
        let w = 2.0 * ratio.sqrt() * ((2 * j + 1) as f64 * std::f64::consts::PI / 18.0).sin();
        // Sorted by |lambda|, the positive imaginary part first.
        assert!(
            (l[2 * j].1 - w).abs() < 1e-12 && (l[2 * j + 1].1 + w).abs() < 1e-12,
            "mode {j}"
        );
        assert!(l[2 * j].0.abs() < 1e-12);
        let natural = json["natural_frequencies"][2 * j].as_f64().unwrap();
        assert!((natural - w).abs() < 1e-12);
    }
    for shape in json["mode_shapes"].as_array().unwrap() {
        let parts: Vec<(f64, f64)> = shape.as_array().unwrap().iter().map(complex).collect();
        let largest = parts
            .iter()
            .map(|(re, im)| re.hypot(*im))
            .fold(0.0, f64::max);
        assert_eq!(largest, 1.0);
        assert!(parts.contains(&(1.0, 0.0)), "{parts:?}");
    }
    assert_eq!(json["stability"], "marginally stable");
    // The library's modes, number for number.
    let modes = systems::four_story_building().damped_modes().unwrap();
    for (i, m) in modes.modes().iter().enumerate() {
        assert_eq!(l[i], (m.eigenvalue.re, m.eigenvalue.im));
    }
}

#[test]
fn zero_eigenvalues_have_no_damping_ratio() {
    // No stiffness: lambda = 0 (a drift) and -c/m.
    let (json, _) = modes_json(&[
        "mass-spring-damper",
        "--set",
        "stiffness=0",
        "--set",
        "damping=2",
    ]);
    let ratios = json["damping_ratios"].as_array().unwrap();
    assert!(ratios[0].is_null(), "{ratios:?}");
    assert_eq!(ratios[1].as_f64(), Some(1.0));
    assert_eq!(json["natural_frequencies"][1].as_f64(), Some(2.0));
    assert_eq!(json["stability"], "marginally stable");
}

#[test]
fn the_bicycle_is_stable_only_in_its_speed_range() {
    // Meijaard et al. (2007): self-stable between 4.292 and 6.024 m/s.
    for (speed, verdict) in [("2", "unstable"), ("5", "stable"), ("8", "unstable")] {
        let (json, _) = modes_json(&["bicycle", "--set", &format!("v={speed}")]);
        assert_eq!(json["stability"], verdict, "at {speed} m/s");
    }
    let (json, _) = modes_json(&["bicycle", "--set", "v=5"]);
    let weave = complex(&json["eigenvalues"][1]);
    assert!(
        (weave.0 - -0.7753).abs() < 1e-4 && (weave.1 - 4.4649).abs() < 1e-4,
        "{weave:?}"
    );
}

#[test]
fn nonlinear_systems_give_the_modes_of_their_linearization_and_say_so() {
    let (json, err) = modes_json(&["ball-channel-pendulum-nonlinear"]);
    assert!(
        err.starts_with("note: 'ball-channel-pendulum-nonlinear' is nonlinear"),
        "{err}"
    );
    assert!(err.contains("equilibrium theta = 0, phi = 0"), "{err}");
    let BuiltIn::NonLinear(sys) = systems::by_name("ball-channel-pendulum-nonlinear").unwrap()
    else {
        unreachable!()
    };
    let linear = sys.linearize(&sys.equilibrium().unwrap()).unwrap().system;
    let modes = linear.damped_modes().unwrap();
    let l: Vec<(f64, f64)> = json["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(complex)
        .collect();
    assert_eq!(l.len(), 4);
    for (i, m) in modes.modes().iter().enumerate() {
        assert_eq!(l[i], (m.eigenvalue.re, m.eigenvalue.im));
    }
    assert_eq!(json["coordinates"], serde_json::json!(["theta", "phi"]));
}

#[test]
fn the_text_form_names_each_mode() {
    let (out, _) = run_ok(&["modes", "four-story-building"]);
    assert!(
        out.starts_with("four-story-building: marginally stable (8 eigenvalues"),
        "{out}"
    );
    assert!(out.contains("natural frequency 0.388289 rad/s"), "{out}");
    assert!(out.contains("shape: x1 0.347296"), "{out}");
}
