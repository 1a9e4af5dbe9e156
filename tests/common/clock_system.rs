//! The built-in nonlinear clock pendulum written with `#[system]`, shared by the suite
//! (bit-identical to `resonance::systems::nonlinear_clock_pendulum()`) and the benches.

#[resonance::system(name = "ClockPendulumSystem")]
pub mod clock {
    #[constant(unit = "kg")]
    const bob_mass: f64 = 0.1;
    #[constant(unit = "m")]
    const bob_radius: f64 = 0.03;
    #[constant(unit = "kg")]
    const rod_mass: f64 = 0.1;
    #[constant(unit = "m")]
    const rod_length: f64 = 0.2799;
    #[constant(unit = "1")]
    const coeff_of_friction: f64 = 0.0;
    #[constant(unit = "m")]
    const joint_friction_radius: f64 = 0.03;
    #[constant(unit = "N")]
    const joint_clamp_force: f64 = 1.0;
    #[constant(unit = "m/s^2")]
    const acc_due_to_gravity: f64 = 9.81;
    #[coordinate(unit = "rad", speed = angle_vel)]
    const angle: f64 = 0.0;
    #[speed]
    const angle_vel: f64 = 0.0;

    #[mass_matrix_equations]
    fn equations(
        bob_mass: f64,
        bob_radius: f64,
        rod_mass: f64,
        rod_length: f64,
        acc_due_to_gravity: f64,
        angle: f64,
    ) -> ([[f64; 1]; 1], [f64; 1]) {
        let (mb, rb, mr, l, g) = (
            bob_mass,
            bob_radius,
            rod_mass,
            rod_length,
            acc_due_to_gravity,
        );
        let inertia = mr * l * l / 3.0 + mb * rb * rb / 2.0 + mb * l * l;
        ([[inertia]], [-(g * l * (mb + mr / 2.0)) * angle.sin()])
    }

    #[friction(speed = angle_vel)]
    fn joint(joint_friction_radius: f64, coeff_of_friction: f64, joint_clamp_force: f64) -> f64 {
        2.0 / 3.0 * joint_friction_radius * coeff_of_friction * joint_clamp_force
    }

    // The built-in's five measurements, so both runs compute the same columns.
    #[measurement(unit = "m")]
    fn bob_height(rod_length: f64, angle: f64) -> f64 {
        -rod_length * angle.cos()
    }

    #[measurement(unit = "m")]
    fn bob_sway(rod_length: f64, angle: f64) -> f64 {
        rod_length * angle.sin()
    }

    #[measurement(unit = "J")]
    fn kinetic_energy(
        bob_mass: f64,
        bob_radius: f64,
        rod_mass: f64,
        rod_length: f64,
        angle_vel: f64,
    ) -> f64 {
        let (mb, r, mr, l, w) = (bob_mass, bob_radius, rod_mass, rod_length, angle_vel);
        mr * (l * w / 2.0).powi(2) / 2.0
            + (mr * l * l / 12.0) * w * w / 2.0
            + mb * (l * w).powi(2) / 2.0
            + (mb * r * r / 2.0) * w * w / 2.0
    }

    #[measurement(unit = "J")]
    fn potential_energy(
        bob_mass: f64,
        rod_mass: f64,
        rod_length: f64,
        acc_due_to_gravity: f64,
        angle: f64,
    ) -> f64 {
        let (mb, mr, l, g, a) = (bob_mass, rod_mass, rod_length, acc_due_to_gravity, angle);
        mb * g * (l - l * a.cos()) + mr * g * (l / 2.0 - l / 2.0 * a.cos())
    }

    #[measurement(unit = "J")]
    fn total_energy(kinetic_energy: f64, potential_energy: f64) -> f64 {
        kinetic_energy + potential_energy
    }
}
