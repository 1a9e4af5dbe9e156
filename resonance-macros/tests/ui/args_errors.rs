// `args!` takes names only.
fn main() {
    let _ = resonance::args!(|m: f64, k| m * k);
    let _ = resonance::args!(m, k);
}
