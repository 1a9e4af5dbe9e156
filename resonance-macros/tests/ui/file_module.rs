// A module in its own file cannot be read by an attribute macro.
#[resonance::system]
mod elsewhere;

fn main() {}
