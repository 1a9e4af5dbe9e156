//! The nonlinear clock pendulum as the built-in was written before `#[system]`: on the
//! dynamic model API, with its equations implementing `MassMatrixEquations` by hand. The
//! reference the macro-built clock is checked against (bit for bit) and benchmarked with.

use resonance::nonlinear::{DualNum, MassMatrixEquations};
use resonance::prelude::*;

/// `I angle'' = -g L (m_b + m_r/2) sin(angle)`, written once for any number type, of
/// [`EQUATION_NAMES`].
pub struct ClockEquations;

/// The names [`ClockEquations`] reads, in order.
pub const EQUATION_NAMES: [&str; 6] = [
    "bob_mass",
    "bob_radius",
    "rod_mass",
    "rod_length",
    "acc_due_to_gravity",
    "angle",
];

impl MassMatrixEquations<6, 1> for ClockEquations {
    fn mass_and_forces<D: DualNum<Primitive = f64> + Copy>(
        &self,
        [mb, rb, mr, l, g, angle]: [D; 6],
    ) -> ([[D; 1]; 1], [D; 1]) {
        let inertia = mr * l * l / 3.0 + mb * rb * rb / 2.0 + mb * l * l;
        ([[inertia]], [-(g * l * (mb + mr / 2.0)) * angle.sin()])
    }
}

/// The clock with its joint friction, five measurements and drawing, built by hand.
pub fn hand_written() -> Result<SingleDoFNonLinearSystem, Error> {
    let mut sys = SingleDoFNonLinearSystem::named("ClockPendulumSystem");
    for (name, value, unit) in [
        ("bob_mass", 0.1, "kg"),
        ("bob_radius", 0.03, "m"),
        ("rod_mass", 0.1, "kg"),
        ("rod_length", 0.2799, "m"),
        ("coeff_of_friction", 0.0, "1"),
        ("joint_friction_radius", 0.03, "m"),
        ("joint_clamp_force", 1.0, "N"),
        ("acc_due_to_gravity", 9.81, "m/s^2"),
    ] {
        sys.add_constant(name, value)?;
        sys.set_unit(name, unit)?;
    }
    sys.add_coordinate_with_speed("angle", 0.0, "angle_vel", 0.0)?;
    sys.set_unit("angle", "rad")?;
    sys.set_differentiable_mass_matrix_equations(ByName::new(EQUATION_NAMES, ClockEquations))?;
    let names = [
        "joint_friction_radius",
        "coeff_of_friction",
        "joint_clamp_force",
    ];
    sys.add_coulomb_friction(
        "angle_vel",
        by_name(names, |[r, mu, n]| 2.0 / 3.0 * r * mu * n),
    )?;
    let names = ["rod_length", "angle"];
    sys.add_measurement("bob_height", by_name(names, |[l, a]| -l * a.cos()))?;
    sys.add_measurement("bob_sway", by_name(names, |[l, a]| l * a.sin()))?;
    let names = [
        "bob_mass",
        "bob_radius",
        "rod_mass",
        "rod_length",
        "angle_vel",
    ];
    sys.add_measurement(
        "kinetic_energy",
        by_name(names, |[mb, r, mr, l, w]| {
            mr * (l * w / 2.0).powi(2) / 2.0
                + (mr * l * l / 12.0) * w * w / 2.0
                + mb * (l * w).powi(2) / 2.0
                + (mb * r * r / 2.0) * w * w / 2.0
        }),
    )?;
    let names = [
        "bob_mass",
        "rod_mass",
        "rod_length",
        "acc_due_to_gravity",
        "angle",
    ];
    sys.add_measurement(
        "potential_energy",
        by_name(names, |[mb, mr, l, g, a]| {
            mb * g * (l - l * a.cos()) + mr * g * (l / 2.0 - l / 2.0 * a.cos())
        }),
    )?;
    sys.add_measurement(
        "total_energy",
        by_name(["kinetic_energy", "potential_energy"], |[k, p]| k + p),
    )?;
    for (name, unit) in [
        ("bob_height", "m"),
        ("bob_sway", "m"),
        ("kinetic_energy", "J"),
        ("potential_energy", "J"),
        ("total_energy", "J"),
    ] {
        sys.set_unit(name, unit)?;
    }
    resonance::plot::builtin::draw_clock_pendulum(&mut sys)?;
    Ok(sys)
}
