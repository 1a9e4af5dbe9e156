// Names the library uses itself (`time`, the `_acc` suffix), a name declared twice and a
// measurement named like a constant.
#[resonance::system]
mod spring {
    #[constant] const time: f64 = 1.0;
    #[constant] const k: f64 = 100.0;
    #[constant] const k_acc: f64 = 1.0;
    #[constant] const m: f64 = 1.0;
    #[coordinate(speed = v)] const m: f64 = 0.0;
    #[coordinate(speed = v)] const x: f64 = 0.0;
    #[speed] const v: f64 = 0.0;
    #[canonical_coefficients]
    fn coefficients(k: f64) -> (f64, f64, f64) {
        (1.0, 0.0, k)
    }
    #[measurement]
    fn k(x: f64) -> f64 {
        x
    }
}

fn main() {}
