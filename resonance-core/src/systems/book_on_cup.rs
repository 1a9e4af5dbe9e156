use crate::binding::by_name;
use crate::error::Result;
use crate::linear::{SingleDoFLinear, SingleDoFLinearSystem};

/// Standard gravity, which the original hard-codes in the book's coefficients.
const G: f64 = 9.81;

/// A book of `thickness` t 0.029 m and `length` l 0.238 m rocking without slipping on a
/// cup of `radius` r 0.042 m (the original's `BookOnCupSystem`; `mass` 1.058 kg is listed
/// but cancels out). Coordinate `book_angle` 0 rad, speed `book_angle_vel` 0 rad/s.
///
/// ```text
///        ____________________  book (t x l), tilted by book_angle
///       |__________o_________|
///                 (  )         cup of radius r, contact point o
///                 |  |
/// ```
///
/// Per unit mass, `(t²/3 + l²/12) θ'' + (g r − g t / 2) θ = 0` with g = 9.81 m/s²:
/// m = 0.005000666666666665 m², k = 0.269775 m²/s², period 0.855446730848975 s. It is
/// stable only while the cup's radius exceeds half the book's thickness.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let book = resonance::systems::book_on_cup();
/// assert!((book.period()? - 0.855446730848975).abs() < 1e-14);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn book_on_cup() -> SingleDoFLinearSystem {
    build().expect("the built-in defaults are valid")
}

fn build() -> Result<SingleDoFLinearSystem> {
    let mut sys = SingleDoFLinearSystem::named("BookOnCupSystem");
    super::add_constants(
        &mut sys,
        &[
            ("thickness", 0.029, "m"),
            ("length", 0.238, "m"),
            ("radius", 0.042, "m"),
            ("mass", 1.058, "kg"),
        ],
    )?;
    super::add_angle(&mut sys, "book_angle", "book_angle_vel")?;
    sys.set_canonical_coefficients(by_name(["thickness", "length", "radius"], |[t, l, r]| {
        (t * t / 3.0 + l * l / 12.0, 0.0, G * r - G * t / 2.0)
    }))?;
    crate::plot::builtin::draw_book_on_cup(&mut sys)?;
    Ok(sys)
}
