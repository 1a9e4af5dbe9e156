// A misspelt parameter name: the one error, on the name, with the closest name and the
// list; the struct is still generated, so its use in `main` shows no follow-on error.
#[resonance::system]
mod mass_spring_damper {
    #[constant(unit = "kg")] const mass: f64 = 1.0;
    #[constant(unit = "kg/s")] const damping: f64 = 0.0;
    #[constant(unit = "N/m")] const stiffness: f64 = 100.0;
    #[coordinate(unit = "m", speed = velocity)] const position: f64 = 0.0;
    #[speed(unit = "m/s")] const velocity: f64 = 0.0;
    #[canonical_coefficients]
    fn coefficients(stifness: f64, mass: f64, damping: f64) -> (f64, f64, f64) {
        (mass, damping, stifness)
    }
}

fn main() {
    use resonance::prelude::*;
    let sys = mass_spring_damper::MassSpringDamper::default();
    let _ = (sys.mass(), sys.natural_frequency());
}
