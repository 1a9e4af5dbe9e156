//! One module per subcommand, each with a `run` taking its parsed arguments.

pub mod derive;
pub mod fit;
pub mod frequency_response;
pub mod generate;
pub mod list;
pub mod modes;
pub mod show;
pub mod simulate;
pub mod tour;
