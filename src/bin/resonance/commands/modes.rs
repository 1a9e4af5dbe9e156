//! `resonance modes`: every eigenvalue of the state matrix with its natural frequency,
//! damping ratio and mode shape, and the system's stability; as text or JSON.
//!
//! The numbers are the library's `DampedModes`: all 2n eigenvalues sorted by |λ|, then
//! by imaginary part descending; natural frequency |λ|; damping ratio −Re λ/|λ| (none for
//! λ = 0); each shape the coordinate part of the eigenvector scaled so that its largest
//! component is 1 + 0i. Stability: a real part within `STABILITY_TOLERANCE` (1e-9) times
//! the spectral radius of zero counts as zero ("marginally stable"), since rounding
//! leaves undamped modes real parts of about 1e-15 times it. A nonlinear system gives
//! the modes of its linearization about the equilibrium found from its current state.

use resonance::linear::{DampedModes, LinearSystem};
use resonance::systems::BuiltIn;
use serde_json::{json, Value};

use crate::cli::ModesArgs;
use crate::failure::Outcome;
use crate::{load, output};

/// Computes the modes and prints them.
pub fn run(args: &ModesArgs) -> Outcome {
    let loaded = load::system(&args.system)?;
    if let Some(linear) = loaded.linear_model()? {
        eprintln!(
            "note: '{}' is a model file; these are the modes of its linearization about {} with every speed 0 (the M, C, K of `resonance derive`)",
            loaded.name,
            loaded.operating_point()
        );
        return print(args, &loaded.name, &linear.damped_modes()?);
    }
    let (name, sys) = (loaded.name.as_str(), &loaded.system);
    let modes = match sys {
        BuiltIn::SingleDoF(s) => s.damped_modes()?,
        BuiltIn::ManyDoF(s) => s.damped_modes()?,
        BuiltIn::NonLinear(s) => {
            let equilibrium = s.equilibrium()?;
            let linearization = s.linearize(&equilibrium)?;
            let modes = linearization.system.damped_modes()?;
            let at: Vec<String> = modes
                .coordinates()
                .iter()
                .zip(&equilibrium)
                .map(|(c, q)| format!("{c} = {q}"))
                .collect();
            eprintln!(
                "note: '{name}' is nonlinear; these are the modes of its linearization about the equilibrium {} found from its current coordinates",
                at.join(", ")
            );
            modes
        }
    };
    print(args, name, &modes)
}

/// Prints the modes as text or JSON.
fn print(args: &ModesArgs, name: &str, modes: &DampedModes) -> Outcome {
    if args.json {
        let text = serde_json::to_string_pretty(&json(modes)).unwrap_or_default();
        output::print(&text)
    } else {
        output::print(&text(name, modes))
    }
}

/// `{"coordinates", "eigenvalues", "natural_frequencies", "damping_ratios",
/// "mode_shapes", "stability"}`.
fn json(modes: &DampedModes) -> Value {
    let list = modes.modes();
    json!({
        "coordinates": modes.coordinates(),
        "eigenvalues": list
            .iter()
            .map(|m| json!({"re": m.eigenvalue.re, "im": m.eigenvalue.im}))
            .collect::<Vec<_>>(),
        "natural_frequencies": list.iter().map(|m| m.natural_frequency()).collect::<Vec<_>>(),
        "damping_ratios": list.iter().map(|m| m.damping_ratio()).collect::<Vec<_>>(),
        "mode_shapes": list
            .iter()
            .map(|m| {
                let shape = m.shape();
                shape.iter().map(|z| json!({"re": z.re, "im": z.im})).collect::<Vec<_>>()
            })
            .collect::<Vec<_>>(),
        "stability": modes.stability().to_string(),
    })
}

/// The text form: the stability, then one block per eigenvalue.
fn text(name: &str, modes: &DampedModes) -> String {
    let mut out = format!(
        "{name}: {} ({} eigenvalues of the state matrix; coordinates {})\n",
        modes.stability(),
        modes.modes().len(),
        modes.coordinates().join(", ")
    );
    for (i, m) in modes.modes().iter().enumerate() {
        let l = m.eigenvalue;
        let wn = m.natural_frequency();
        let zeta = m.damping_ratio().map_or("none (λ = 0)".to_string(), fixed6);
        out.push_str(&format!(
            "\n{}: λ = {} 1/s, natural frequency {} rad/s ({} Hz), damping ratio {zeta}, {}\n",
            i + 1,
            complex_text(l.re, l.im),
            fixed6(wn),
            fixed6(wn / std::f64::consts::TAU),
            m.stability()
        ));
        let shape: Vec<String> = modes
            .coordinates()
            .iter()
            .zip(m.shape().iter())
            .map(|(c, z)| format!("{c} {}", complex_text(z.re, z.im)))
            .collect();
        out.push_str(&format!("   shape: {}\n", shape.join(", ")));
    }
    out
}

/// `a + bi` with 6 decimals.
fn complex_text(re: f64, im: f64) -> String {
    let im_text = fixed6(im.abs());
    let sign = if im < 0.0 && im_text != "0.000000" {
        '-'
    } else {
        '+'
    };
    format!("{} {sign} {im_text}i", fixed6(re))
}

/// `x` with 6 decimals, without the sign of a value that rounds to zero: a part of
/// `-3e-12` (round-off of an exact zero) prints as `0.000000`, not `-0.000000`.
fn fixed6(x: f64) -> String {
    let text = format!("{x:.6}");
    match text.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
        _ => text,
    }
}

#[cfg(test)]
mod tests {
    use super::{complex_text, fixed6};

    #[test]
    fn round_off_of_zero_prints_without_a_sign() {
        assert_eq!(fixed6(-3e-12), "0.000000");
        assert_eq!(fixed6(-0.0), "0.000000");
        assert_eq!(fixed6(-0.0000004), "0.000000");
        assert_eq!(fixed6(-0.0000006), "-0.000001");
        assert_eq!(fixed6(-12.5), "-12.500000");
        assert_eq!(complex_text(-1e-13, -1e-13), "0.000000 + 0.000000i");
        assert_eq!(complex_text(-0.5, -2.0), "-0.500000 - 2.000000i");
    }
}
