//! The `resonance` command-line tool, run as a user runs it: every subcommand and flag,
//! every error path and its exit code, CSV and JSON parsed back and checked against the
//! library's results and against closed forms written here. Each run is short (a few
//! hundred samples), since every test spawns the binary.

mod errors;
mod fit;
mod frequency_response;
mod generate;
mod list_show;
mod models;
mod modes;
mod simulate;
mod tour;

use std::path::PathBuf;

use assert_cmd::Command;

/// The binary, with a clean environment for what it reads (no CI variable, so output is
/// the same as on a developer's machine; stderr is a pipe here, so no spinner either).
fn resonance() -> Command {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_resonance"));
    cmd.env_remove("CI");
    cmd
}

/// Runs `args`, expecting success, and returns stdout and stderr.
fn run_ok(args: &[&str]) -> (String, String) {
    let output = resonance().args(args).output().unwrap();
    let (stdout, stderr) = (
        String::from_utf8(output.stdout).unwrap(),
        String::from_utf8(output.stderr).unwrap(),
    );
    assert!(
        output.status.success(),
        "resonance {args:?} failed ({:?}):\n{stderr}",
        output.status.code()
    );
    (stdout, stderr)
}

/// Runs `args`, expecting the exit code `code`, and returns stderr.
fn run_fails(args: &[&str], code: i32) -> String {
    let output = resonance().args(args).output().unwrap();
    let stderr = String::from_utf8(output.stderr).unwrap();
    assert_eq!(
        output.status.code(),
        Some(code),
        "resonance {args:?} gave {:?}, not {code}; stderr:\n{stderr}",
        output.status.code()
    );
    assert!(output.stdout.is_empty(), "a failed run printed to stdout");
    stderr
}

/// Runs `args`, expecting a model error (exit code 1), and checks the message: a first
/// line `error: ...` containing `what`, then a line saying what to do.
fn model_error(args: &[&str], what: &str) -> String {
    let stderr = run_fails(args, 1);
    let mut lines = stderr.lines();
    let first = lines.next().unwrap_or_default();
    assert!(first.starts_with("error: "), "first line: {first}");
    assert!(first.contains(what), "'{what}' is not in: {first}");
    let todo = lines.next().unwrap_or_default();
    assert!(!todo.trim().is_empty(), "no advice after: {first}");
    stderr
}

/// A CSV text as its header and rows of numbers.
fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header = reader
        .headers()
        .unwrap()
        .iter()
        .map(str::to_string)
        .collect();
    let rows = reader
        .records()
        .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// The column `name` of a parsed CSV.
fn column(csv: &(Vec<String>, Vec<Vec<f64>>), name: &str) -> Vec<f64> {
    let i = csv.0.iter().position(|h| h == name).unwrap();
    csv.1.iter().map(|r| r[i]).collect()
}

/// A fresh file path for this test process.
fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("resonance-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

/// The width and height of a PNG file.
fn png_size(path: &std::path::Path) -> (u32, u32) {
    let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    let reader = decoder.read_info().unwrap();
    let info = reader.info();
    (info.width, info.height)
}
