// A student's crate with every warning an error: raw identifiers, `__hist` names and a
// drawing compile cleanly, through the macro and through `args!`.
#![deny(warnings)]

use resonance::prelude::*;

#[resonance::system]
mod quickstart {
    #[constant(unit = "kg")] const m: f64 = 1.0;
    #[constant(unit = "Hz")] const r#fn: f64 = 1.0;
    #[constant] const zeta: f64 = 0.1;
    #[coordinate(unit = "m", speed = v)] const x: f64 = 1.0;
    #[speed] const v: f64 = 0.0;
    #[canonical_coefficients]
    fn coefficients(m: f64, r#fn: f64, zeta: f64) -> (f64, f64, f64) {
        let wn = 2.0 * std::f64::consts::PI * r#fn;
        (m, zeta * 2.0 * wn * m, m * wn * wn)
    }
    #[configuration_drawing]
    fn draw(x: f64, x__hist: &[f64], canvas: &mut resonance::plot::Canvas) {
        canvas.rectangle((x, 0.0), 0.2, 0.2, 0.0);
        canvas.polyline(x__hist.iter().map(|&h| (h, -0.2)));
    }
}

fn main() -> Result<(), Error> {
    let mut sys = quickstart::Quickstart::default();
    sys.set_fn(2.0)?;
    let mut dynamic = SingleDoFLinearSystem::new();
    dynamic.add_constant("m", 1.0)?;
    dynamic.add_constant("fn", 2.0)?;
    dynamic.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
    dynamic.set_canonical_coefficients(resonance::args!(|m, r#fn| {
        let wn = 2.0 * PI * r#fn;
        (m, 0.0, m * wn * wn)
    }))?;
    dynamic.set_configuration_drawing(resonance::args!(|x, x__hist; canvas| {
        canvas.polyline(x__hist.values().iter().map(|&h| (h, *x)));
    }))?;
    assert_eq!(sys.natural_frequency()?, dynamic.natural_frequency()?);
    Ok(())
}
