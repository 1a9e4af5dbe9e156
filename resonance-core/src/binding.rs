//! `ByName`: a function together with the names of its arguments, the one argument of
//! every method that attaches a function to a system.
//!
//! It sits below the model and every role, so inputs (`Forcing::function`), events and
//! drawings can take one without depending on the model.

use crate::plot::{Arg, Canvas};

/// A function together with the names of its arguments: the one argument of every method
/// that attaches a function to a system.
///
/// The closure receives the values of `names` in the order written, so the names, not the
/// positions, say what each argument is. Build one with [`by_name`] (closures of numbers),
/// [`drawing_by_name`] (drawing closures) or [`ByName::new`] (any value, for example a type
/// implementing [`Equations`](crate::nonlinear::Equations)).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let kinetic = by_name(["m", "v"], |[m, v]| m * v * v / 2.0);
/// assert_eq!(kinetic.names(), ["m", "v"]);
/// ```
#[derive(Clone)]
pub struct ByName<const N: usize, F> {
    names: Vec<String>,
    f: F,
}

impl<const N: usize, F> ByName<N, F> {
    /// `f` with the names of its `N` arguments; the attaching method says what `f` must be.
    pub fn new(names: [&str; N], f: F) -> Self {
        Self {
            names: names.iter().map(|s| s.to_string()).collect(),
            f,
        }
    }

    /// The names of the arguments, in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The function.
    pub fn function(&self) -> &F {
        &self.f
    }

    pub(crate) fn into_parts(self) -> (Vec<String>, F) {
        (self.names, self.f)
    }
}

/// A closure of numbers with the names of its arguments (constants, coordinates, speeds,
/// measurements, `time`), for coefficients, matrices, equations, measurements, forcing,
/// events and friction.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut sys = SingleDoFLinearSystem::new();
/// sys.add_constant("mass", 2.0)?;
/// sys.add_constant("stiffness", 8.0)?;
/// sys.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
/// // Any order: the names say which is which.
/// sys.set_canonical_coefficients(by_name(["stiffness", "mass"], |[k, m]| (m, 0.0, k)))?;
/// assert_eq!(sys.natural_frequency()?, 2.0);
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn by_name<const N: usize, R, F>(names: [&str; N], f: F) -> ByName<N, F>
where
    F: Fn([f64; N]) -> R,
{
    ByName::new(names, f)
}

/// A drawing closure with the names of its arguments (as for [`by_name`], plus `X__hist`
/// and `X__futr` series); it draws on the [`Canvas`] it is given.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let mut sys = resonance::systems::mass_spring_damper();
/// sys.set_configuration_drawing(drawing_by_name(["position"], |[x], canvas| {
///     canvas.rectangle((*x, 0.0), 1.0, 1.0, 0.0);
/// }))?;
/// assert!(sys.model().has_configuration_drawing());
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn drawing_by_name<const N: usize, F>(names: [&str; N], f: F) -> ByName<N, F>
where
    F: for<'a> Fn([Arg<'a>; N], &mut Canvas),
{
    ByName::new(names, f)
}
