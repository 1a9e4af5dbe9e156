// Equations generic over the number type: a parameter that is not of that type, a wrong
// return shape, a bound the macro does not supply, two number types, and a generic
// function whose role reads plain numbers.
#[resonance::system]
mod pendulum {
    #[constant] const g: f64 = 9.81;
    #[constant] const l: f64 = 1.0;
    #[coordinate(speed = omega)] const theta: f64 = 0.1;
    #[speed] const omega: f64 = 0.0;
    #[mass_matrix_equations]
    fn equations<D: DualNum>(g: D, l: f64, theta: D) -> ([[D; 1]; 1], [f64; 1]) {
        let _ = (g, theta);
        ([[D::from(l)]], [0.0])
    }
    #[measurement]
    fn height<D: DualNum>(l: D, theta: D) -> D {
        -l * theta.cos()
    }
}

#[resonance::system]
mod spring {
    #[constant] const k: f64 = 1.0;
    #[coordinate(speed = v)] const x: f64 = 0.0;
    #[speed] const v: f64 = 0.0;
    #[equations]
    fn equations<D: DualNum + std::fmt::Debug, E>(k: D, x: D, v: D) -> [D; 2] {
        [v, -k * x]
    }
}

fn main() {}
