//! A chain of n masses (1 kg, 1000 N/m springs, fixed-free) released from a displaced tip:
//! the exact free response for 10 s at 100 Hz, with the time it took and the size of the
//! output. Case `a`: 1 % stiffness-proportional damping (C = 0.01 K, modal superposition
//! is exact); case `b`: the same plus a 10 N s/m damper at the tip (non-proportional).
//!
//! Run with `cargo run --release --example chain -- 500 b`; measure memory with
//! `/usr/bin/time -v target/release/examples/chain 500 b`. `scripts/scipy_chain.py`
//! computes the same response with SciPy for comparison.

use std::time::Instant;

use resonance::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().as_deref().unwrap_or("100").parse()?;
    let case = args.next().unwrap_or_else(|| "a".to_string());
    let c_tip = match case.as_str() {
        "a" => 0.0,
        "b" => 10.0,
        other => return Err(format!("case '{other}' is neither 'a' nor 'b'").into()),
    };
    let mut chain = resonance_testing::chain(n, 0.01, c_tip);

    let start = Instant::now();
    let trajectory = chain.free_response(Sampling::until(10.0).at_rate(100.0))?;
    let seconds = start.elapsed().as_secs_f64();

    let samples = trajectory.len();
    let columns = trajectory.columns().len() + 1;
    let output = (columns * samples * 8) as f64;
    let bound = 3.0 * output + 8.0 * (2.0 * n as f64).powi(2) * 8.0;
    let last = |name: &str| trajectory.column(name).map(|x| x[samples - 1]);
    println!(
        "n = {n}, case {case}: {samples} samples x {columns} columns in {seconds:.3} s; \
         output {:.1} MB, memory bound {:.1} MB; at 10 s x1 = {:.12e} m, tip = {:.12e} m",
        output / 1e6,
        bound / 1e6,
        last("x1")?,
        last(&format!("x{n}"))?,
    );
    Ok(())
}
