//! What the worked examples share: where they write, their short mode, and the check of
//! their headline number.
//!
//! Each example writes its pictures into `target/examples/<name>/`. With the environment
//! variable `RESONANCE_SHORT=1` (CI sets it) it runs short spans and few frames, and it
//! still checks its headline number; a failed check ends the example with an error, so
//! the process exits non-zero.

#![allow(dead_code)] // each example uses the helpers it needs

use std::path::PathBuf;

/// What an example's `main` returns: a library error or a failed check.
pub type Outcome = Result<(), Box<dyn std::error::Error>>;

/// True when `RESONANCE_SHORT` is set to anything but empty or `0`.
pub fn short() -> bool {
    std::env::var("RESONANCE_SHORT").is_ok_and(|v| !v.is_empty() && v != "0")
}

/// `full` normally, `short` in the short mode.
pub fn pick<T>(full: T, short_value: T) -> T {
    if short() {
        short_value
    } else {
        full
    }
}

/// `target/examples/<name>/`, created if missing.
pub fn out_dir(name: &str) -> Result<PathBuf, resonance::Error> {
    let dir = PathBuf::from("target/examples").join(name);
    std::fs::create_dir_all(&dir).map_err(|source| resonance::Error::Io {
        path: dir.display().to_string(),
        source,
    })?;
    Ok(dir)
}

/// The headline check: `got` within `tolerance` of `expected` (from a closed form or a
/// published value named in `what`), printed either way; outside it, an error.
pub fn check(what: &str, got: f64, expected: f64, tolerance: f64) -> Outcome {
    let error = (got - expected).abs();
    if error <= tolerance {
        println!("check: {what}: {got:.6} vs {expected:.6} (off by {error:.2e}, allowed {tolerance:.1e}) ok");
        Ok(())
    } else {
        Err(format!(
            "check failed: {what}: got {got}, expected {expected} within {tolerance} (off by {error:e})"
        )
        .into())
    }
}

/// The largest |value| in `values`.
pub fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
}

/// Where a picture went, for the report.
pub fn wrote(path: &std::path::Path) {
    println!("wrote {}", path.display());
}
