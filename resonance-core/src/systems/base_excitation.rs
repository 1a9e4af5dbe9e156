use crate::error::Result;
use crate::linear::SingleDoFLinearSystem;

/// A mass on a spring and a damper whose other ends ride on a moving base: `mass` 1 kg,
/// `damping` 0 kg/s, `stiffness` 100 N/m, coordinate `position` 0 m (the absolute position
/// of the mass) and speed `velocity` 0 m/s (the original's `BaseExcitationSystem`).
///
/// ```text
///      x ^   +-----+
///        |   |  m  |
///            +-----+
///            |     |
///            k     c
///            |     |
///      y ^ ==========  base
/// ```
///
/// `m x'' + c (x' − y') + k (x − y) = 0` for the base motion y (`displacing_function`).
/// The base responses (`sinusoidal_base_displacing_response`, ...) work in every damping
/// regime, the default undamped one included:
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut sys = resonance::systems::base_excitation();
/// let t = sys.sinusoidal_base_displacing_response(Sine { amplitude: 0.01, frequency: 5.0 }, 2.0)?;
/// assert_eq!(t.column("displacing_function")?[0], 0.0);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn base_excitation() -> SingleDoFLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<SingleDoFLinearSystem> {
    let mut sys = super::mass_spring_damper::mass_on_spring_and_damper("BaseExcitationSystem");
    crate::plot::builtin::draw_base_excitation(&mut sys)?;
    Ok(sys)
}
