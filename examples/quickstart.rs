//! The course's chapter 2 tutorial: a custom single degree of freedom system described by
//! its mass, natural frequency and damping ratio, its coefficients, period and free
//! responses in the four damping regimes, written to CSV.
//!
//! Run with `cargo run --release --example quickstart`.

use std::f64::consts::PI;

use resonance::prelude::*;

fn main() -> Result<(), resonance::Error> {
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("m", 1.0)?;
    sys.set_unit("m", "kg")?;
    sys.add_constant("fn", 1.0)?;
    sys.set_unit("fn", "Hz")?;
    sys.add_constant("zeta", 0.1)?;
    sys.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
    sys.set_unit("x", "m")?;

    // The coefficients of m v' + c v + k x = 0 from the constants, by name.
    sys.set_canonical_coefficients(args!(|m, r#fn, zeta| {
        let wn = 2.0 * PI * r#fn;
        (m, zeta * 2.0 * wn * m, m * wn * wn)
    }))?;
    sys.add_measurement("KE", args!(|m, v| m * v * v / 2.0))?;
    sys.set_unit("KE", "J")?;

    println!("{sys}");
    println!(
        "canonical coefficients (m, c, k) = {:?}",
        sys.canonical_coefficients()?.as_tuple()
    );
    println!("period = {} s", sys.period()?);

    let out = std::path::Path::new("target/quickstart");
    std::fs::create_dir_all(out).map_err(|source| resonance::Error::Io {
        path: out.display().to_string(),
        source,
    })?;
    for (label, zeta) in [
        ("undamped", 0.0),
        ("underdamped", 0.5),
        ("critically_damped", 1.0),
        ("overdamped", 2.0),
    ] {
        sys.set_constant("zeta", zeta)?;
        let trajectory = sys.free_response(5.0)?;
        let path = out.join(format!("free_response_{label}.csv"));
        trajectory.write_csv(&path)?;
        let x = trajectory.column("x")?;
        println!(
            "zeta = {zeta}: {} ({} samples, x(5 s) = {:.4e} m) -> {}",
            sys.damping_regime()?,
            trajectory.len(),
            x[x.len() - 1],
            path.display()
        );
    }
    Ok(())
}
