//! The one error type of `resonance-sym`.

use thiserror::Error;

/// What can go wrong in the symbolic crate. Messages name the offending item and the fix.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A name that is not an ASCII identifier.
    #[error("'{name}' is not a valid {what} name: use ASCII letters, digits and '_', starting with a letter or '_' (for example '{}')", suggest_identifier(.name))]
    InvalidName {
        /// The refused name.
        name: String,
        /// What it was to name: "constant", "coordinate", ...
        what: &'static str,
    },
    /// `time`, in any case, is the simulation time.
    #[error("'{name}' cannot be a {what} name: 'time' (in any case) is reserved for the simulation time; choose another name such as 't0' or 'duration'")]
    ReservedTime {
        /// The refused name.
        name: String,
        /// What it was to name.
        what: &'static str,
    },
    /// A name ending in a suffix the library appends itself.
    #[error("'{name}' cannot be a {what} name: the suffix '{suffix}' is reserved (the library adds _acc, __hist and __futr to names itself); choose another name")]
    ReservedSuffix {
        /// The refused name.
        name: String,
        /// What it was to name.
        what: &'static str,
        /// The reserved suffix it ends with.
        suffix: &'static str,
    },
    /// A name that a response uses for one of its columns.
    #[error("'{name}' cannot be a {what} name: it is the name of a response column; choose another name")]
    ReservedColumn {
        /// The refused name.
        name: String,
        /// What it was to name.
        what: &'static str,
    },
}

/// A valid identifier close to `name`, for the example in the message.
fn suggest_identifier(name: &str) -> String {
    let mut out: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, '_');
    }
    out
}
