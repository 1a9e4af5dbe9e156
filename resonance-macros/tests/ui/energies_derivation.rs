// A derivation that fails is reported on the kinetic energy with the symbolic engine's
// message: here the kinetic energy does not depend on the speed `w`, so the mass matrix
// has a zero row.
#[resonance::system]
mod two_carts {
    #[constant(unit = "kg")] const m: f64 = 1.0;
    #[constant(unit = "N/m")] const k: f64 = 4.0;
    #[coordinate(unit = "m", speed = v)] const x: f64 = 0.1;
    #[speed(unit = "m/s")] const v: f64 = 0.0;
    #[coordinate(unit = "m", speed = w)] const y: f64 = 0.0;
    #[speed(unit = "m/s")] const w: f64 = 0.0;
    #[kinetic]
    fn kinetic_energy(m: f64, v: f64) -> f64 { m * v * v / 2.0 }
    #[potential]
    fn potential_energy(k: f64, x: f64, y: f64) -> f64 { k * (x - y).powi(2) / 2.0 }
}

fn main() {
    let _ = two_carts::TwoCarts::default();
}
