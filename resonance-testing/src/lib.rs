//! What the tests and benchmarks of `resonance` share: the independent reference they are
//! checked against (a classical fixed-step RK4), the reference systems they rebuild, and
//! the error measures they assert on.
//!
//! An unpublished crate rather than a module of `resonance-core`: nothing here is part of
//! the library a student uses, so it needs no cargo feature and no hidden public module, and
//! both crates' tests and benches reach it as an ordinary dev-dependency.

pub mod compare;
pub mod counts;
pub mod draw;
pub mod energies;
pub mod rk4;
pub mod systems;

pub use compare::{max_abs, max_diff, relative_error};
pub use draw::Draw;
pub use energies::n_link_pendulum;
pub use rk4::State;
pub use systems::{building_state, chain, forced_building, msd, tutorial_msd, BUILDING_STATE};
