// Two sets of equations at once.
#[resonance::system]
mod spring {
    #[constant] const k: f64 = 1.0;
    #[coordinate(speed = v)] const x: f64 = 0.0;
    #[speed] const v: f64 = 0.0;
    #[canonical_coefficients]
    fn coefficients(k: f64) -> (f64, f64, f64) {
        (1.0, 0.0, k)
    }
    #[equations]
    fn equations(k: f64, x: f64, v: f64) -> [f64; 2] {
        [v, -k * x]
    }
}

fn main() {}
