// Speeds pair with coordinates by name: a coordinate without `speed = ...`, a speed no
// coordinate names, and a misspelt speed, all reported together.
#[resonance::system]
mod two_carts {
    #[constant] const m: f64 = 1.0;
    #[constant] const k: f64 = 1.0;
    #[coordinate] const x1: f64 = 0.0;
    #[coordinate(speed = vv2)] const x2: f64 = 0.0;
    #[speed] const v1: f64 = 0.0;
    #[speed] const v2: f64 = 0.0;
    #[mass_matrix_equations]
    fn equations(m: f64, k: f64, x1: f64, x2: f64) -> ([[f64; 2]; 2], [f64; 2]) {
        ([[m, 0.0], [0.0, m]], [-k * x1, -k * x2])
    }
}

fn main() {}
