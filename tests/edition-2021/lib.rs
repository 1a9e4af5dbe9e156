//! Three forms of `#[resonance::system]` (canonical coefficients, equations, energies)
//! compiled as edition 2021, every warning an error, and checked against closed forms.
#![deny(warnings)]

#[resonance::system]
pub mod mass_spring_damper {
    #[constant(unit = "kg")]
    const mass: f64 = 1.0;
    #[constant(unit = "kg/s")]
    const damping: f64 = 2.0;
    #[constant(unit = "N/m")]
    const stiffness: f64 = 100.0;
    #[coordinate(unit = "m", speed = velocity)]
    const position: f64 = 0.1;
    #[speed(unit = "m/s")]
    const velocity: f64 = 0.0;
    #[canonical_coefficients]
    fn coefficients(stiffness: f64, mass: f64, damping: f64) -> (f64, f64, f64) {
        (mass, damping, stiffness)
    }
    #[measurement(unit = "J")]
    fn kinetic_energy(mass: f64, velocity: f64) -> f64 {
        0.5 * mass * velocity * velocity
    }
}

#[resonance::system]
pub mod pendulum {
    #[constant(unit = "m")]
    const l: f64 = 1.0;
    #[constant(unit = "m/s^2")]
    const g: f64 = 9.81;
    #[coordinate(unit = "rad", speed = omega)]
    const theta: f64 = 0.1;
    #[speed(unit = "rad/s")]
    const omega: f64 = 0.0;
    #[equations]
    fn equations(omega: f64, theta: f64, l: f64, g: f64) -> [f64; 2] {
        [omega, -g / l * theta.sin()]
    }
}

#[resonance::system]
pub mod pendulum_from_energies {
    #[constant(unit = "kg")]
    const m: f64 = 2.0;
    #[constant(unit = "m")]
    const l: f64 = 0.5;
    #[constant(unit = "m/s^2")]
    const g: f64 = 9.81;
    #[coordinate(unit = "rad", speed = omega)]
    const theta: f64 = 0.0;
    #[speed(unit = "rad/s")]
    const omega: f64 = 0.0;
    #[kinetic]
    fn kinetic(m: f64, l: f64, omega: f64) -> f64 {
        m * l * l * omega * omega / 2.0
    }
    #[potential]
    fn potential(m: f64, g: f64, l: f64, theta: f64) -> f64 {
        -m * g * l * theta.cos()
    }
}

#[cfg(test)]
mod tests {
    use resonance::prelude::*;

    #[test]
    fn the_three_forms_give_their_closed_forms() -> Result<(), resonance::Error> {
        // Canonical coefficients: zeta = 0.1, wn = 10 rad/s.
        let mut sys = super::mass_spring_damper::MassSpringDamper::default();
        let wd = 10.0 * (1.0f64 - 0.01).sqrt();
        assert!((sys.period()? - 2.0 * std::f64::consts::PI / wd).abs() < 1e-12);
        let free = sys.free_response(1.0)?;
        let x = free.column("position")?;
        let t = free.time();
        let i = t.len() - 1;
        let exact = 0.1 * (-t[i]).exp() * ((wd * t[i]).cos() + (wd * t[i]).sin() / wd);
        assert!((x[i] - exact).abs() < 1e-12, "{} vs {exact}", x[i]);

        // Equations: a 0.1 rad swing keeps its small-angle period to 0.1 %.
        let mut pendulum = super::pendulum::Pendulum::default();
        let run = pendulum.free_response(2.0)?;
        let theta = run.column("theta")?;
        assert!((theta[0] - 0.1).abs() < 1e-15);
        let quarter = (0.5 * std::f64::consts::PI / 9.81f64.sqrt() * 100.0).round() as usize;
        assert!(theta[quarter].abs() < 2e-3, "{}", theta[quarter]);

        // Energies: M = m l^2, K = m g l about theta = 0.
        let sys = super::pendulum_from_energies::PendulumFromEnergies::default();
        let linear = sys.linear_system(&[("theta", 0.0)])?;
        let m = linear.canonical_matrices()?;
        assert!((m.mass[(0, 0)] - 0.5).abs() < 1e-14);
        assert!((m.stiffness[(0, 0)] - 2.0 * 9.81 * 0.5).abs() < 1e-13);
        Ok(())
    }
}
