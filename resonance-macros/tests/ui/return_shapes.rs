// Return shapes in the words of each role; a coefficient that reads the state.
#[resonance::system]
mod pendulum {
    #[constant] const g: f64 = 9.81;
    #[coordinate(speed = omega)] const theta: f64 = 0.1;
    #[speed] const omega: f64 = 0.0;
    #[equations]
    fn equations(g: f64, theta: f64, omega: f64) -> [f64; 3] {
        [omega, -g * theta.sin(), 0.0]
    }
    #[measurement]
    fn height(theta: f64) -> (f64, f64) {
        (theta.cos(), theta.sin())
    }
}

#[resonance::system]
mod spring {
    #[constant] const k: f64 = 1.0;
    #[coordinate(speed = v)] const x: f64 = 0.0;
    #[speed] const v: f64 = 0.0;
    #[canonical_coefficients]
    fn coefficients(k: f64, x: f64) -> f64 {
        k * x
    }
}

fn main() {}
