// What the energies' reader does not accept, each reported on its token with what is
// accepted: a branch, a function the symbolic engine lacks, a power that is not an integer
// literal, a name that is neither a parameter nor a `let`, a statement that is not a `let`.
#[resonance::system]
mod pendulum {
    #[constant(unit = "kg")] const m: f64 = 1.0;
    #[constant(unit = "m")] const l: f64 = 1.0;
    #[constant(unit = "m/s^2")] const g: f64 = 9.81;
    #[coordinate(unit = "rad", speed = omega)] const theta: f64 = 0.1;
    #[speed(unit = "rad/s")] const omega: f64 = 0.0;
    #[kinetic]
    fn kinetic_energy(m: f64, l: f64, omega: f64) -> f64 {
        let n = 2;
        let speed = if omega > 0.0 { l * omega } else { -l * omega };
        m * speed.powi(n) / 2.0
    }
    #[potential]
    fn potential_energy(m: f64, g: f64, l: f64, theta: f64) -> f64 {
        println!("{theta}");
        m * g * l * (1.0 - theta.cos().floor()) + mass
    }
}

fn main() {
    let sys = pendulum::Pendulum::default();
    let _ = (sys.m(), sys.linear_system(&[]));
}
