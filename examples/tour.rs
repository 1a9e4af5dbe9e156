//! The tour of the built-in systems: each one drawn at an instructive state, with the time
//! history of an instructive run, written into `docs/images/tour/` (or the folder given as
//! the first argument).
//!
//! Run with `cargo run --release --example tour`.

fn main() -> Result<(), resonance::Error> {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/images/tour".to_string());
    let report = resonance::tour::write(&dir)?;
    for stop in &report.stops {
        println!("{:32} {}", stop.system, stop.run);
    }
    println!("wrote {} files into {dir}", report.files().count());
    Ok(())
}
