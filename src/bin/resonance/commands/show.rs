//! `resonance show`: a system's names, values and units, and for a linear system its
//! canonical M, C and K at those values; as text or as JSON.

use resonance::model_file::ModelFile;
use resonance::prelude::DMatrix;
use resonance::systems::BuiltIn;
use resonance::{CanonicalMatrices, Group};
use serde_json::{json, Map, Value};

use crate::cli::ShowArgs;
use crate::failure::Outcome;
use crate::{load, output};

/// The groups in the order they are shown, with their JSON keys.
const GROUPS: [(Group, &str); 4] = [
    (Group::Constant, "constants"),
    (Group::Coordinate, "coordinates"),
    (Group::Speed, "speeds"),
    (Group::Measurement, "measurements"),
];

/// Prints the system, as text or (`--json`) as the JSON object of the interface.
pub fn run(args: &ShowArgs) -> Outcome {
    let loaded = load::system(&args.system)?;
    let mut sys = loaded.system;
    let canonical = match sys.as_linear_mut() {
        Some(linear) => Some(linear.canonical_matrices()?),
        None => None,
    };
    let text = if args.json {
        let mut text = serde_json::to_string_pretty(&json(&sys, &loaded.name, canonical.as_ref()))
            .unwrap_or_default();
        text.push('\n');
        text
    } else {
        text(
            &sys,
            &loaded.name,
            loaded.model.as_ref(),
            canonical.as_ref(),
        )
    };
    output::print(&text)
}

/// `{"name", "constants", "coordinates", "speeds", "measurements", "units", "canonical"}`.
fn json(sys: &BuiltIn, name: &str, canonical: Option<&CanonicalMatrices>) -> Value {
    let p = sys.as_system().model().parameters();
    let mut object = Map::new();
    object.insert("name".into(), json!(name));
    let mut units = Map::new();
    for (group, key) in GROUPS {
        let values: Map<String, Value> = p
            .names(group)
            .zip(p.values(group))
            .map(|(name, value)| (name.to_string(), json!(value)))
            .collect();
        for name in p.names(group) {
            units.insert(name.to_string(), json!(p.unit(name).ok().flatten()));
        }
        object.insert(key.into(), Value::Object(values));
    }
    object.insert("units".into(), Value::Object(units));
    let canonical = canonical
        .map(|m| json!({"M": rows(&m.mass), "C": rows(&m.damping), "K": rows(&m.stiffness)}));
    object.insert("canonical".into(), canonical.unwrap_or(Value::Null));
    Value::Object(object)
}

/// A matrix as a JSON array of rows.
fn rows(m: &DMatrix<f64>) -> Value {
    Value::Array(
        m.row_iter()
            .map(|r| Value::Array(r.iter().map(|&x| json!(x)).collect()))
            .collect(),
    )
}

/// The text form: a heading, one aligned `name  value  unit` line per name, the matrices.
fn text(
    sys: &BuiltIn,
    name: &str,
    model: Option<&ModelFile>,
    canonical: Option<&CanonicalMatrices>,
) -> String {
    let system = sys.as_system();
    let p = system.model().parameters();
    let description = match model {
        Some(m) => m.description().unwrap_or("a model file"),
        None => resonance::systems::list()
            .iter()
            .find(|e| e.name == name)
            .map_or("", |e| e.description),
    };
    let n = p.count(Group::Coordinate);
    let family = match sys {
        BuiltIn::NonLinear(_) => "nonlinear",
        _ => "linear",
    };
    let dof = if n == 1 { "degree" } else { "degrees" };
    let mut out = format!(
        "{name}: {description}\n{}, {family}, {n} {dof} of freedom\n",
        match model {
            Some(m) => format!("the model file {}", m.file()),
            None => system.type_name().to_string(),
        }
    );
    let width = GROUPS
        .iter()
        .flat_map(|(g, _)| p.names(*g))
        .map(str::len)
        .max()
        .unwrap_or(0);
    for (group, title) in GROUPS {
        if p.count(group) == 0 {
            continue;
        }
        out.push_str(&format!("\n{title}\n"));
        let values: Vec<String> = p.values(group).iter().map(|v| v.to_string()).collect();
        let value_width = values.iter().map(String::len).max().unwrap_or(0);
        for (name, value) in p.names(group).zip(&values) {
            let unit = p.unit(name).ok().flatten().unwrap_or_default();
            let line = format!("  {name:width$}  {value:>value_width$}  {unit}");
            out.push_str(line.trim_end());
            out.push('\n');
        }
    }
    match canonical {
        Some(m) => {
            out.push_str("\ncanonical matrices at these values (M x'' + C x' + K x = F)\n");
            for (label, matrix) in [("M", &m.mass), ("C", &m.damping), ("K", &m.stiffness)] {
                out.push_str(&matrix_lines(label, matrix));
            }
        }
        None if model.is_some() => out.push_str(
            "\nnonlinear: `resonance derive` prints its equations and their linearization about these coordinates, `resonance modes` that linearization's modes\n",
        ),
        None => out.push_str(
            "\nnonlinear: `resonance modes` linearizes it about the equilibrium near these coordinates\n",
        ),
    }
    out
}

/// `  M = [a, b]` with the rows below aligned under the first.
fn matrix_lines(label: &str, m: &DMatrix<f64>) -> String {
    let cells: Vec<String> = m.iter().map(|x| x.to_string()).collect();
    let width = cells.iter().map(String::len).max().unwrap_or(1);
    let mut out = String::new();
    for (i, row) in m.row_iter().enumerate() {
        let row: Vec<String> = row
            .iter()
            .map(|x| format!("{:>width$}", x.to_string()))
            .collect();
        let lead = if i == 0 {
            format!("  {label} = ")
        } else {
            " ".repeat(label.len() + 5)
        };
        out.push_str(&format!("{lead}[{}]\n", row.join(", ")));
    }
    out
}
