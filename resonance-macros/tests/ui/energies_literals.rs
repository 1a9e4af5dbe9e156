// An integer literal where the energy needs an f64: the error is on the literal and says
// how to write it; `powi` keeps its integer power.
#[resonance::system]
mod pendulum {
    #[constant(unit = "kg")] const m: f64 = 1.0;
    #[constant(unit = "m")] const l: f64 = 1.0;
    #[constant(unit = "m/s^2")] const g: f64 = 9.81;
    #[coordinate(unit = "rad", speed = omega)] const theta: f64 = 0.1;
    #[speed(unit = "rad/s")] const omega: f64 = 0.0;
    #[kinetic]
    fn kinetic_energy(m: f64, l: f64, omega: f64) -> f64 {
        m * (l * omega).powi(2) / 2
    }
    #[potential]
    fn potential_energy(m: f64, g: f64, l: f64, theta: f64) -> f64 {
        m * g * l * (1.0 - theta.cos())
    }
}

fn main() {
    let sys = pendulum::Pendulum::default();
    let _ = (sys.m(), sys.linear_system(&[]));
}
