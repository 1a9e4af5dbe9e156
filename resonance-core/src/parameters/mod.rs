//! The named quantities of a system: constants, coordinates, speeds and measurements.
//!
//! Values live in plain vectors indexed by position. A function attached to a system
//! names its arguments once; they are resolved here to [`Slot`]s at that moment, so an
//! evaluation only copies numbers from known positions and never looks a name up.
//!
//! - `slots`: [`Group`] and [`Slot`], where a name lives.
//! - `store`: [`Parameters`], the storage and its changes (add, change, remove, units).
//! - `lookup`: names to groups, values by name, argument names to slots.
//! - `arguments`: gathering arguments at a [`Frame`] and computing the measurements.
//! - `display`: the lines a printed system shows.

mod arguments;
mod display;
mod lookup;
mod slots;
mod store;

pub use arguments::Frame;
pub(crate) use arguments::{array, Arguments, Measurer};
pub use slots::{Group, Slot};
pub use store::{Parameters, ScalarFn};
