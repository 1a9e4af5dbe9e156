//! core
pub mod prelude {}
