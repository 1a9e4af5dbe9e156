//! The Jupyter notebook `docs/notebooks/introduction.ipynb` against the example
//! `examples/introduction_to_jupyter.rs` that holds its code: the notebook's code cells are
//! the example's `// cell N` sections, so the notebook runs what CI compiles and runs.

use std::path::Path;

use serde_json::Value;

const NOTEBOOK: &str = "docs/notebooks/introduction.ipynb";
const EXAMPLE: &str = "examples/introduction_to_jupyter.rs";
/// How the example writes a notebook line that is not Rust (`:dep`, a bare value shown).
const NOTEBOOK_ONLY: &str = "// evcxr: ";

fn read(path: &str) -> String {
    let full = Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("cannot read {path}: {e}"))
}

/// The example's cells as the notebook has them: the lines after each `// cell N` up to
/// the next cell or `// end of cells`, the function body's indent removed and the
/// `// evcxr: ` prefix taken off.
fn example_cells(source: &str) -> Vec<String> {
    let mut cells: Vec<Vec<String>> = Vec::new();
    let mut open = false;
    for line in source.lines() {
        let trimmed = line.trim_start();
        if let Some(number) = trimmed.strip_prefix("// cell ") {
            assert_eq!(
                number.parse::<usize>().ok(),
                Some(cells.len() + 1),
                "{EXAMPLE}: cells are numbered 1, 2, ... in order; found `{trimmed}`"
            );
            cells.push(Vec::new());
            open = true;
        } else if trimmed == "// end of cells" {
            open = false;
        } else if open {
            let line = line.strip_prefix("    ").unwrap_or(line);
            let line = line.strip_prefix(NOTEBOOK_ONLY).unwrap_or(line);
            if let Some(cell) = cells.last_mut() {
                cell.push(line.to_string());
            }
        }
    }
    assert!(
        !open,
        "{EXAMPLE}: the last cell needs `// end of cells` after it"
    );
    cells.into_iter().map(|lines| lines.join("\n")).collect()
}

fn source(cell: &Value) -> String {
    match &cell["source"] {
        Value::String(s) => s.clone(),
        Value::Array(lines) => lines.iter().filter_map(Value::as_str).collect(),
        other => panic!("{NOTEBOOK}: a cell's source is text or a list of lines, not {other}"),
    }
}

fn notebook() -> Value {
    serde_json::from_str(&read(NOTEBOOK)).unwrap_or_else(|e| panic!("{NOTEBOOK} is not JSON: {e}"))
}

#[test]
fn the_notebooks_code_cells_are_the_examples_cells() {
    let notebook = notebook();
    let code: Vec<String> = notebook["cells"]
        .as_array()
        .expect("a notebook has a list of cells")
        .iter()
        .filter(|cell| cell["cell_type"] == "code")
        .map(source)
        .collect();
    let example = example_cells(&read(EXAMPLE));
    assert_eq!(
        code.len(),
        example.len(),
        "{NOTEBOOK} has {} code cells, {EXAMPLE} {} `// cell N` sections",
        code.len(),
        example.len()
    );
    for (i, (cell, expected)) in code.iter().zip(&example).enumerate() {
        assert_eq!(
            cell.trim_end(),
            expected.trim_end(),
            "code cell {} of {NOTEBOOK} differs from `// cell {}` of {EXAMPLE}",
            i + 1,
            i + 1
        );
    }
    // The first cell fetches the library from this repository, two folders up.
    assert!(
        code[0].starts_with(":dep resonance = { path = \"../..\""),
        "{}",
        code[0]
    );
}

#[test]
fn the_notebook_is_an_evcxr_notebook_without_stale_outputs() {
    let notebook = notebook();
    assert_eq!(notebook["nbformat"], 4);
    assert_eq!(notebook["metadata"]["kernelspec"]["name"], "rust");
    assert_eq!(notebook["metadata"]["language_info"]["name"], "Rust");
    for cell in notebook["cells"].as_array().expect("cells") {
        assert!(
            cell["id"].is_string(),
            "nbformat 4.5 wants an id on every cell"
        );
        if cell["cell_type"] == "code" {
            // Outputs would not be checked against the code; the notebook is committed clean.
            assert_eq!(
                cell["outputs"],
                Value::Array(Vec::new()),
                "{}",
                source(cell)
            );
            assert!(cell["execution_count"].is_null());
        }
    }
}

#[test]
fn the_sections_are_read_as_the_notebook_writes_them() {
    let cells = example_cells(
        "fn main() {\n    // cell 1\n    // evcxr: :dep x = \"1\"\n    // cell 2\n    let a = 1;\n    // evcxr: a\n    // end of cells\n    let b = 2;\n}\n",
    );
    assert_eq!(cells, [":dep x = \"1\"", "let a = 1;\na"]);
}
