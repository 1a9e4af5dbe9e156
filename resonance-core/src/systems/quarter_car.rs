use std::sync::Arc;

use crate::error::Result;
use crate::linear::{
    ForcingOptions, Harmonic, LinearSystem, SingleDoFLinear, SingleDoFLinearSystem,
    DISPLACING_COLUMN,
};
use crate::model::Model;
use crate::system::System;
use crate::trajectory::Trajectory;

/// The name of the quarter car's base motion column, as the original's.
pub const ROAD_HEIGHT: &str = "road_height";

/// A quarter of a car on its suspension, driven over a road (the original's
/// `SimpleQuarterCarSystem`): `sprung_mass` m 1007 kg, `suspension_damping` c 2000 kg/s,
/// `suspension_stiffness` k 40000 N/m and `travel_speed` 7.5 m/s (for the drawing);
/// coordinate `car_vertical_position` x −0.05 m (absolute), speed `car_vertical_velocity`
/// 0 m/s.
///
/// ```text
///      x ^   +---------+  car body m
///            |  k   c  |  suspension
///      y ^ ~~~~~~~~~~~~~~ road, travelled at travel_speed
/// ```
///
/// `m x'' + c (x' − y') + k (x − y) = 0` with the road height y: the base responses
/// (`sinusoidal_base_displacing_response`, ...) name its column `road_height` unless the
/// options name another (the original ignored the name given). Period 1.0095401583371226
/// s, damping ratio 0.15756337291581363.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut car = resonance::systems::quarter_car();
/// let t = car.sinusoidal_base_displacing_response(Sine { amplitude: 0.05, frequency: 4.7 }, 3.0)?;
/// assert_eq!(t.column("road_height")?[0], 0.0);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn quarter_car() -> SimpleQuarterCarSystem {
    build().expect("the built-in defaults are valid")
}

/// The quarter car's type: a one degree of freedom linear system whose base column is
/// [`ROAD_HEIGHT`].
#[derive(Clone)]
pub struct SimpleQuarterCarSystem {
    inner: SingleDoFLinearSystem,
}

impl System for SimpleQuarterCarSystem {
    fn model(&self) -> &Model {
        self.inner.model()
    }
    fn model_mut(&mut self) -> &mut Model {
        self.inner.model_mut()
    }
}

impl LinearSystem for SimpleQuarterCarSystem {}

impl SingleDoFLinear for SimpleQuarterCarSystem {
    fn base_displacing_response_on(
        &mut self,
        base: &[Harmonic],
        mut options: ForcingOptions,
    ) -> Result<Arc<Trajectory>> {
        if options.displacing_column == DISPLACING_COLUMN {
            options.displacing_column = ROAD_HEIGHT.to_string();
        }
        self.inner.base_displacing_response_on(base, options)
    }
}

crate::system::printed_as_system!(SimpleQuarterCarSystem);

fn build() -> Result<SimpleQuarterCarSystem> {
    let mut sys = SingleDoFLinearSystem::named("SimpleQuarterCarSystem");
    super::add_constants(
        &mut sys,
        &[
            ("sprung_mass", 1007.0, "kg"),
            ("suspension_damping", 2000.0, "kg/s"),
            ("suspension_stiffness", 40000.0, "N/m"),
            ("travel_speed", 7.5, "m/s"),
        ],
    )?;
    sys.add_coordinate_with_speed("car_vertical_position", -0.05, "car_vertical_velocity", 0.0)?;
    sys.set_unit("car_vertical_position", "m")?;
    sys.set_canonical_coefficients(crate::binding::by_name(
        ["sprung_mass", "suspension_damping", "suspension_stiffness"],
        |[m, c, k]| (m, c, k),
    ))?;
    crate::plot::builtin::draw_quarter_car(&mut sys)?;
    Ok(SimpleQuarterCarSystem { inner: sys })
}
