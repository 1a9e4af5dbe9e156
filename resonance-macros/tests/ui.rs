//! The compile errors of `#[system]` and `args!`, each checked against its `.stderr`; one
//! trybuild run, in its own target directory. Only failures are compiled here (checked,
//! not built), which keeps the run short; that macro systems compile without a warning
//! is the `#![deny(warnings)]` of the root crate's `tests/suite/system_macro.rs`.
//!
//! The `.stderr` files are written for this machine's one toolchain, rustc 1.95.0. With
//! another rustc the messages may differ in details that are not ours, so the test stops:
//! under CI it fails, elsewhere it skips, both saying how to refresh the files.

use std::process::Command;

/// The toolchain the `.stderr` files are written for.
const TOOLCHAIN: &str = "rustc 1.95.0";

#[test]
fn ui() {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string());
    let version = Command::new(&rustc)
        .arg("--version")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|e| format!("unknown ({rustc} --version failed: {e})"));
    if !version.starts_with(&format!("{TOOLCHAIN} ")) {
        let message = format!(
            "the ui tests' .stderr files are written for {TOOLCHAIN}, and this is {version}: rerun with TRYBUILD=overwrite and review the diff"
        );
        if std::env::var("CI").is_ok_and(|v| v == "true") {
            panic!("{message}");
        }
        eprintln!("ui tests skipped: {message}");
        return;
    }
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
