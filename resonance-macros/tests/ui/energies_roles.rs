// The energies form's binding rules: a potential energy reads no speed, an energy reads no
// measurement, a generalized force acts on a declared coordinate, and the energies form
// does not mix with explicit equations.
#[resonance::system]
mod cart {
    #[constant(unit = "kg")] const m: f64 = 1.0;
    #[constant(unit = "N/m")] const k: f64 = 4.0;
    #[coordinate(unit = "m", speed = v)] const x: f64 = 0.1;
    #[speed(unit = "m/s")] const v: f64 = 0.0;
    #[measurement(unit = "m")]
    fn stretch(x: f64) -> f64 { x }
    #[kinetic]
    fn kinetic_energy(m: f64, v: f64) -> f64 { m * v * v / 2.0 }
    #[potential]
    fn potential_energy(k: f64, stretch: f64, v: f64) -> f64 { k * stretch * stretch / 2.0 + v }
    #[generalized_force(coordinate = y)]
    fn push(time: f64) -> f64 { time.sin() }
}

#[resonance::system]
mod mixed {
    #[constant(unit = "N/m")] const k: f64 = 4.0;
    #[coordinate(unit = "m", speed = v)] const x: f64 = 0.1;
    #[speed(unit = "m/s")] const v: f64 = 0.0;
    #[equations]
    fn f(k: f64, x: f64, v: f64) -> [f64; 2] { [v, -k * x] }
    #[potential]
    fn potential_energy(k: f64, x: f64) -> f64 { k * x * x / 2.0 }
}

#[resonance::system]
mod no_kinetic {
    #[constant(unit = "N/m")] const k: f64 = 4.0;
    #[coordinate(unit = "m", speed = v)] const x: f64 = 0.1;
    #[speed(unit = "m/s")] const v: f64 = 0.0;
    #[potential]
    fn potential_energy(k: f64, x: f64) -> f64 { k * x * x / 2.0 }
}

fn main() {
    let _ = cart::Cart::default();
    let _ = mixed::Mixed::default();
    let _ = no_kinetic::NoKinetic::default();
}
