//! Model files written by program: the n-link pendulum, whose energies grow with n.

use std::fmt::Write as _;

use crate::error::{Error, Result};

/// The most links [`n_link_pendulum`] writes: the derivation grows quickly with n.
pub const MAX_LINKS: usize = 20;

/// The model file of a planar pendulum of `n` rigid massless links with a point mass at
/// each joint (`m1`..`mn` 1 kg, `l1`..`ln` 1 m, `g` 9.81 m/s²), absolute angles `q1`..`qn`
/// from the downward vertical with speeds `u1`..`un`, hanging at rest; each bob's position
/// is a measurement (`x1`, `y1`, ...).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::model_file::{n_link_pendulum, DeriveOptions, ModelFile};
/// let model = ModelFile::parse(&n_link_pendulum(2)?, "double.toml")?;
/// let derived = model.derive(&DeriveOptions::default())?;
/// // About the hanging rest: M = [[m1 + m2, m2], [m2, m2]] l², K = diag(m1 + m2, m2) g l.
/// assert_eq!(derived.linear.mass, [[2.0, 1.0], [1.0, 1.0]]);
/// assert_eq!(derived.linear.stiffness, [[2.0 * 9.81, 0.0], [0.0, 9.81]]);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn n_link_pendulum(n: usize) -> Result<String> {
    if !(1..=MAX_LINKS).contains(&n) {
        return Err(Error::LinkCount { n, max: MAX_LINKS });
    }
    let mut out = String::new();
    let _ = writeln!(out, "name = \"{n}-link-pendulum\"");
    let _ = writeln!(
        out,
        "description = \"planar pendulum of {n} massless links with a point mass at each joint, absolute angles from the downward vertical\""
    );
    out.push_str("constants = [\n");
    for i in 1..=n {
        let _ = writeln!(
            out,
            "  {{ name = \"m{i}\", value = 1.0, unit = \"kg\", doc = \"mass of bob {i}\" }},"
        );
    }
    for i in 1..=n {
        let _ = writeln!(
            out,
            "  {{ name = \"l{i}\", value = 1.0, unit = \"m\", doc = \"length of link {i}\" }},"
        );
    }
    out.push_str("  { name = \"g\", value = 9.81, unit = \"m/s^2\" },\n]\n");
    out.push_str("coordinates = [\n");
    for i in 1..=n {
        let _ = writeln!(
            out,
            "  {{ name = \"q{i}\", value = 0.0, unit = \"rad\", speed = \"u{i}\" }},"
        );
    }
    out.push_str("]\n");
    let (mut kinetic, mut potential) = (Vec::new(), Vec::new());
    for i in 1..=n {
        let vx: Vec<String> = (1..=i).map(|j| format!("l{j}*cos(q{j})*u{j}")).collect();
        let vy: Vec<String> = (1..=i).map(|j| format!("l{j}*sin(q{j})*u{j}")).collect();
        kinetic.push(format!(
            "m{i}*(({})^2 + ({})^2)/2",
            vx.join(" + "),
            vy.join(" + ")
        ));
        let y: Vec<String> = (1..=i).map(|j| format!("l{j}*cos(q{j})")).collect();
        potential.push(format!("m{i}*g*({})", y.join(" + ")));
    }
    let _ = writeln!(out, "kinetic = \"{}\"", kinetic.join(" + "));
    let _ = writeln!(out, "potential = \"-({})\"", potential.join(" + "));
    out.push_str("measurements = [\n");
    for i in 1..=n {
        let x: Vec<String> = (1..=i).map(|j| format!("l{j}*sin(q{j})")).collect();
        let y: Vec<String> = (1..=i).map(|j| format!("l{j}*cos(q{j})")).collect();
        let _ = writeln!(
            out,
            "  {{ name = \"x{i}\", expr = \"{}\", unit = \"m\" }},",
            x.join(" + ")
        );
        let _ = writeln!(
            out,
            "  {{ name = \"y{i}\", expr = \"-({})\", unit = \"m\" }},",
            y.join(" + ")
        );
    }
    out.push_str("]\n");
    Ok(out)
}
