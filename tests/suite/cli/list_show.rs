//! `resonance list` and `resonance show`, text and JSON, against the registry and the
//! library's values, units and canonical matrices.

use resonance::prelude::*;
use resonance::systems::{self, BuiltIn};
use resonance::Group;
use serde_json::Value;

use super::run_ok;

#[test]
fn list_prints_the_registry_in_order() {
    let (names_only, _) = run_ok(&["list", "--names"]);
    let (full, _) = run_ok(&["list"]);
    let entries = systems::list();
    assert_eq!(names_only.lines().count(), entries.len());
    for ((name, line), entry) in names_only.lines().zip(full.lines()).zip(entries) {
        assert_eq!(name, entry.name);
        assert_eq!(line, format!("{}  {}", entry.name, entry.description));
    }
}

#[test]
fn show_json_is_the_system_in_its_order_with_units_and_matrices() {
    let (out, _) = run_ok(&[
        "show",
        "four-story-building",
        "--set",
        "k2=6000",
        "--set",
        "x1=0.5",
        "--set",
        "v3=-1",
        "--json",
    ]);
    let json: Value = serde_json::from_str(&out).unwrap();
    let keys: Vec<&str> = json
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(
        keys,
        [
            "name",
            "constants",
            "coordinates",
            "speeds",
            "measurements",
            "units",
            "canonical"
        ]
    );
    let mut sys = systems::four_story_building();
    sys.set_constant("k2", 6000.0).unwrap();
    sys.set_coordinate("x1", 0.5).unwrap();
    sys.set_speed("v3", -1.0).unwrap();
    assert_eq!(json["name"], "four-story-building");
    let p = sys.model().parameters();
    for (group, key) in [
        (Group::Constant, "constants"),
        (Group::Coordinate, "coordinates"),
        (Group::Speed, "speeds"),
    ] {
        let object = json[key].as_object().unwrap();
        let names: Vec<&str> = object.keys().map(String::as_str).collect();
        assert_eq!(
            names,
            p.names(group).collect::<Vec<_>>(),
            "{key} in system order"
        );
        for (name, value) in p.names(group).zip(p.values(group)) {
            assert_eq!(object[name].as_f64(), Some(value), "{name}");
            let unit = p.unit(name).unwrap();
            assert_eq!(
                json["units"][name].as_str(),
                unit.as_deref(),
                "unit of {name}"
            );
        }
    }
    let m = sys.canonical_matrices().unwrap();
    for (key, matrix) in [("M", &m.mass), ("C", &m.damping), ("K", &m.stiffness)] {
        let rows = json["canonical"][key].as_array().unwrap();
        assert_eq!(rows.len(), 4);
        for (i, row) in rows.iter().enumerate() {
            for (j, x) in row.as_array().unwrap().iter().enumerate() {
                assert_eq!(x.as_f64(), Some(matrix[(i, j)]), "{key}[{i}][{j}]");
            }
        }
    }
    // The changed spring shows in K: k2 + k3 on the diagonal of the second floor.
    assert_eq!(json["canonical"]["K"][1][1].as_f64(), Some(11000.0));
}

#[test]
fn show_json_of_one_dof_has_1x1_matrices_and_of_a_nonlinear_system_null() {
    let (out, _) = run_ok(&["show", "mass-spring-damper", "--set", "damping=2", "--json"]);
    let json: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(json["canonical"]["M"], serde_json::json!([[1.0]]));
    assert_eq!(json["canonical"]["C"], serde_json::json!([[2.0]]));
    assert_eq!(json["canonical"]["K"], serde_json::json!([[100.0]]));
    assert_eq!(json["units"]["damping"], "kg/s");

    let (out, _) = run_ok(&[
        "show",
        "clock-pendulum-nonlinear",
        "--set",
        "angle=0.5",
        "--json",
    ]);
    let json: Value = serde_json::from_str(&out).unwrap();
    assert!(json["canonical"].is_null());
    let mut sys = systems::clock_pendulum_nonlinear();
    sys.set_coordinate("angle", 0.5).unwrap();
    let p = sys.model().parameters();
    let measured = json["measurements"].as_object().unwrap();
    let names: Vec<&str> = measured.keys().map(String::as_str).collect();
    assert_eq!(names, p.names(Group::Measurement).collect::<Vec<_>>());
    for name in names {
        assert_eq!(
            measured[name].as_f64(),
            Some(sys.measurement(name).unwrap()),
            "{name}"
        );
    }
    // The bob hangs at the rod's length below the pivot, swung by 0.5 rad.
    let height = measured["bob_height"].as_f64().unwrap();
    assert!((height - -0.2799 * 0.5f64.cos()).abs() < 1e-12, "{height}");
}

#[test]
fn show_text_lists_values_units_and_matrices() {
    let (out, _) = run_ok(&["show", "mass-spring-damper", "--set", "damping=2.5"]);
    let lines: Vec<&str> = out.lines().collect();
    let entry = systems::list()
        .iter()
        .find(|e| e.name == "mass-spring-damper")
        .unwrap();
    assert_eq!(
        lines[0],
        format!("mass-spring-damper: {}", entry.description)
    );
    assert!(lines
        .iter()
        .any(|l| l.split_whitespace().collect::<Vec<_>>() == ["damping", "2.5", "kg/s"]));
    assert!(lines
        .iter()
        .any(|l| l.split_whitespace().collect::<Vec<_>>() == ["position", "0", "m"]));
    assert!(lines.contains(&"  C = [2.5]"), "{out}");

    let (out, _) = run_ok(&["show", "bicycle"]);
    let BuiltIn::ManyDoF(bicycle) = systems::by_name("bicycle").unwrap() else {
        unreachable!()
    };
    let k = bicycle.canonical_matrices().unwrap().stiffness;
    // Both rows of K, every entry in its shortest round-trip form.
    let k_lines: Vec<&str> = out
        .lines()
        .skip_while(|l| !l.starts_with("  K = "))
        .take(2)
        .collect();
    for (i, line) in k_lines.iter().enumerate() {
        for j in 0..2 {
            assert!(
                line.contains(&k[(i, j)].to_string()),
                "K[{i}][{j}] in {line}"
            );
        }
    }
}
