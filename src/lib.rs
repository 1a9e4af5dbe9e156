//! resonance: learn and do mechanical vibrations.
//!
//! Build a system from named constants, coordinates and speeds, give it its equations, and
//! get exact responses, periods and trajectories you can print, slice and save. A
//! mass-spring-damper released from 10 cm, its free response and its period:
//!
//! ```
//! use resonance::prelude::*;
//!
//! let mut sys = resonance::systems::mass_spring_damper(); // 1 kg, 100 N/m
//! sys.set_constant("damping", 2.0)?; // kg/s, so zeta = 0.1
//! sys.set_coordinate("position", 0.1)?; // m
//! let trajectory = sys.free_response(5.0)?; // 0..5 s at 100 Hz, exact
//! assert_eq!(trajectory.column("position")?[0], 0.1);
//! assert!((sys.period()? - 2.0 * PI / (10.0 * 0.99_f64.sqrt())).abs() < 1e-12);
//! # Ok::<(), resonance::Error>(())
//! ```
//!
//! `use resonance::prelude::*` brings in what a typical program needs: the system types
//! and their traits, [`by_name`], the named inputs, sampling, trajectories and their
//! tables, the plot types, the symbolic entry points ([`Scope`], [`Lagrange`], [`Expr`])
//! and the systems derived from them ([`LagrangianSystem`](derived::LagrangianSystem)).
//!
//! This crate is the facade of the workspace: everything of `resonance-core` is here at
//! the top level and in its modules ([`linear`], [`nonlinear`], [`derived`], [`plot`],
//! [`systems`], ...), and the symbolic engine `resonance-sym` is [`sym`], with its entry
//! points also at the top level. The guide (`docs/guide/` in the repository) walks through
//! every part with examples that run as tests.

pub use resonance_core as core;
#[doc(inline)]
pub use resonance_sym as sym;

pub use resonance_core::*;

/// Turns an inline module of constants, coordinates, speeds and plain functions into a
/// compiled system whose functions' parameters bind by name; see the guide's chapter
/// "The `#[system]` macro" and [`args!`]. In the energies form (`#[kinetic]`,
/// `#[potential]`, `#[dissipation]`, `#[generalized_force(coordinate = q)]`) the
/// equations are derived from the functions' bodies at compile time: see the guide's
/// chapter "Systems from their energies".
///
/// ```
/// #[resonance::system]
/// mod spring {
///     #[constant(unit = "kg")] const mass: f64 = 1.0;
///     #[constant(unit = "N/m")] const stiffness: f64 = 100.0;
///     #[coordinate(unit = "m", speed = velocity)] const position: f64 = 0.1;
///     #[speed(unit = "m/s")] const velocity: f64 = 0.0;
///     #[canonical_coefficients]
///     fn coefficients(stiffness: f64, mass: f64) -> (f64, f64, f64) { (mass, 0.0, stiffness) }
/// }
/// use resonance::prelude::*;
/// let mut sys = spring::Spring::default();
/// sys.set_mass(4.0)?;
/// assert_eq!(sys.natural_frequency()?, 5.0);
/// # Ok::<(), resonance::Error>(())
/// ```
pub use resonance_macros::system;

/// A closure whose parameter names say what it reads, for every method that attaches a
/// function: `args!(|mass, stiffness| (mass, 0.0, stiffness))` is
/// `by_name(["mass", "stiffness"], |[mass, stiffness]| (mass, 0.0, stiffness))`, so the
/// names cannot be written in another order than the values. A drawing closure puts the
/// canvas after a `;`: `args!(|position, position__hist; canvas| ...)`.
///
/// ```
/// use resonance::prelude::*;
/// use resonance::args;
/// let mut sys = SingleDoFLinearSystem::new();
/// sys.add_constant("mass", 2.0)?;
/// sys.add_constant("stiffness", 8.0)?;
/// sys.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
/// sys.set_canonical_coefficients(args!(|stiffness, mass| (mass, 0.0, stiffness)))?;
/// assert_eq!(sys.natural_frequency()?, 2.0);
/// sys.set_configuration_drawing(args!(|x, x__hist; canvas| {
///     canvas.rectangle((*x, 0.0), 1.0, 1.0, 0.0);
///     assert_eq!(x__hist.values().last(), Some(&*x));
/// }))?;
/// # Ok::<(), resonance::Error>(())
/// ```
pub use resonance_macros::args;

#[doc(inline)]
pub use resonance_sym::{EquationsOfMotion, Expr, Lagrange, Program, Scope, Term};

/// The names a typical program needs: everything of `resonance_core::prelude` (systems,
/// traits, `by_name`, named inputs, sampling, trajectories, tables, plots, derived
/// systems), the symbolic entry points, nalgebra's matrices and `PI`.
pub mod prelude {
    pub use resonance_core::prelude::*;
    pub use resonance_macros::{args, system};
}

/// The README's Rust examples, compiled and run as doc tests so they stay true (they
/// draw pictures and read model files, so with the default features only).
#[doc = include_str!("../README.md")]
#[cfg(all(doctest, feature = "plot", feature = "model-files"))]
pub struct ReadmeDoctests;

/// The "Adding a system type" example of ARCHITECTURE.md, compiled as a doc test.
#[doc = include_str!("../ARCHITECTURE.md")]
#[cfg(doctest)]
pub struct ArchitectureDoctests;

#[cfg(doctest)]
pub mod guide {
    //! The guide's chapters (`docs/guide/`), compiled and run as doc tests like the README:
    //! one item per file, so that each chapter's tests are named after it.

    #[doc = include_str!("../docs/guide/01-systems.md")]
    pub struct Guide01;
    #[doc = include_str!("../docs/guide/02-free-response.md")]
    pub struct Guide02;
    #[doc = include_str!("../docs/guide/03-trajectories.md")]
    pub struct Guide03;
    #[doc = include_str!("../docs/guide/04-forced-one-dof.md")]
    pub struct Guide04;
    #[doc = include_str!("../docs/guide/05-many-dof-forcing.md")]
    pub struct Guide05;
    #[doc = include_str!("../docs/guide/06-modes.md")]
    pub struct Guide06;
    #[doc = include_str!("../docs/guide/07-nonlinear.md")]
    pub struct Guide07;
    #[doc = include_str!("../docs/guide/08-symbolic.md")]
    pub struct Guide08;
    #[doc = include_str!("../docs/guide/09-lagrange.md")]
    pub struct Guide09;
    #[cfg(feature = "plot")]
    #[doc = include_str!("../docs/guide/10-pictures.md")]
    pub struct Guide10;
    #[doc = include_str!("../docs/guide/11-errors.md")]
    pub struct Guide11;
    #[doc = include_str!("../docs/guide/12-benchmarks.md")]
    pub struct Guide12;
    #[doc = include_str!("../docs/guide/13-built-in-systems.md")]
    pub struct Guide13;
    #[doc = include_str!("../docs/guide/14-system-macro.md")]
    pub struct Guide14;
    #[cfg(feature = "plot")]
    #[doc = include_str!("../docs/guide/15-measured-data.md")]
    pub struct Guide15;
    #[doc = include_str!("../docs/guide/16-command-line.md")]
    pub struct Guide16;
    #[cfg(feature = "model-files")]
    #[doc = include_str!("../docs/guide/17-model-files.md")]
    pub struct Guide17;
    #[doc = include_str!("../docs/guide/19-examples.md")]
    pub struct Guide19;
    #[doc = include_str!("../docs/guide/20-energies-macro.md")]
    pub struct Guide20;
}
