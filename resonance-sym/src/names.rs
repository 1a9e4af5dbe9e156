//! The naming rules every resonance name obeys, and the "did you mean" suggestion.
//!
//! They live here, in the leaf crate, so that the core library, the `#[system]` macro and
//! the command line refuse the same names with the same words.

use crate::Error;

/// Suffixes that the library appends to names itself: `x_acc` is the acceleration column
/// of coordinate `x`, and `x__hist` / `x__futr` are the past and future of column `x` in a
/// drawing function.
pub const RESERVED_SUFFIXES: [&str; 3] = ["_acc", "__hist", "__futr"];

/// Column names that forced and base-excited responses add to a trajectory.
pub const RESERVED_COLUMNS: [&str; 2] = ["forcing_function", "displacing_function"];

/// Checks that `name` may name a quantity of kind `what` (`"constant"`, `"coordinate"`, ...).
///
/// A name is ASCII `[A-Za-z_][A-Za-z0-9_]*`; Rust keywords such as `fn` are allowed (the
/// course writes the natural frequency as `fn`). `time` in any case, the reserved suffixes
/// and the response column names are refused.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::names::check_name;
/// assert!(check_name("zeta", "constant").is_ok());
/// let err = check_name("x_acc", "coordinate").unwrap_err();
/// assert!(err.to_string().contains("_acc"));
/// ```
pub fn check_name(name: &str, what: &'static str) -> Result<(), Error> {
    if !is_identifier(name) {
        return Err(Error::InvalidName {
            name: name.to_string(),
            what,
        });
    }
    if name.eq_ignore_ascii_case("time") {
        return Err(Error::ReservedTime {
            name: name.to_string(),
            what,
        });
    }
    if let Some(suffix) = RESERVED_SUFFIXES.iter().find(|s| name.ends_with(*s)) {
        return Err(Error::ReservedSuffix {
            name: name.to_string(),
            what,
            suffix,
        });
    }
    if RESERVED_COLUMNS.contains(&name) {
        return Err(Error::ReservedColumn {
            name: name.to_string(),
            what,
        });
    }
    Ok(())
}

/// Whether `name` is an ASCII identifier `[A-Za-z_][A-Za-z0-9_]*` (keywords included).
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::names::is_identifier;
/// assert!(is_identifier("fn") && is_identifier("_x2"));
/// assert!(!is_identifier("2x") && !is_identifier("ben stiller") && !is_identifier(""));
/// ```
pub fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    match chars.next() {
        Some(c) if c.is_ascii_alphabetic() || c == '_' => {}
        _ => return false,
    }
    chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The candidate closest to `name`, if one is close enough to be what was meant.
///
/// Case-insensitive equality wins; otherwise the smallest optimal-string-alignment edit
/// distance, accepted when it is at most a third of the longer name (at least 1) and
/// smaller than the shorter name (so `x` is never "corrected" to `m`).
/// Ties go to the earlier candidate, so suggestions are deterministic.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// use resonance::sym::names::closest;
/// let names = ["mass", "damping", "stiffness"];
/// assert_eq!(closest("stifness", names), Some("stiffness"));
/// assert_eq!(closest("Mass", names), Some("mass"));
/// assert_eq!(closest("booger", names), None);
/// ```
pub fn closest<'a, I>(name: &str, candidates: I) -> Option<&'a str>
where
    I: IntoIterator<Item = &'a str>,
{
    let mut best: Option<(usize, &'a str)> = None;
    for candidate in candidates {
        if candidate.eq_ignore_ascii_case(name) {
            return Some(candidate);
        }
        let distance =
            strsim::osa_distance(&name.to_ascii_lowercase(), &candidate.to_ascii_lowercase());
        let allowed = (name.len().max(candidate.len()) / 3).max(1);
        let shorter = name.len().min(candidate.len());
        if distance <= allowed && distance < shorter && best.is_none_or(|(d, _)| distance < d) {
            best = Some((distance, candidate));
        }
    }
    best.map(|(_, c)| c)
}

/// Formats a list of names for a message: `m, c, k`, or `(none)` when empty.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// assert_eq!(resonance::sym::names::list(["m", "c"]), "m, c");
/// assert_eq!(resonance::sym::names::list(Vec::<&str>::new()), "(none)");
/// ```
pub fn list<I, S>(names: I) -> String
where
    I: IntoIterator<Item = S>,
    S: AsRef<str>,
{
    let joined: Vec<String> = names.into_iter().map(|s| s.as_ref().to_string()).collect();
    if joined.is_empty() {
        "(none)".to_string()
    } else {
        joined.join(", ")
    }
}

/// `word` with its indefinite article, for messages: `a constant`, `an event`.
///
/// ```
/// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
/// assert_eq!(resonance::sym::names::with_article("event"), "an event");
/// assert_eq!(resonance::sym::names::with_article("speed"), "a speed");
/// ```
pub fn with_article(word: &str) -> String {
    let vowel = word
        .chars()
        .next()
        .is_some_and(|c| "aeiouAEIOU".contains(c));
    format!("{} {word}", if vowel { "an" } else { "a" })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refusals_have_full_messages() {
        assert_eq!(
            check_name("ben stiller", "constant")
                .unwrap_err()
                .to_string(),
            "'ben stiller' is not a valid constant name: use ASCII letters, digits and '_', \
             starting with a letter or '_' (for example 'ben_stiller')"
        );
        assert_eq!(
            check_name("Time", "coordinate").unwrap_err().to_string(),
            "'Time' cannot be a coordinate name: 'time' (in any case) is reserved for the \
             simulation time; choose another name such as 't0' or 'duration'"
        );
        assert_eq!(
            check_name("time__hist", "speed").unwrap_err().to_string(),
            "'time__hist' cannot be a speed name: the suffix '__hist' is reserved \
             (the library adds _acc, __hist and __futr to names itself); choose another name"
        );
        assert_eq!(
            check_name("forcing_function", "measurement")
                .unwrap_err()
                .to_string(),
            "'forcing_function' cannot be a measurement name: it is the name of a response \
             column; choose another name"
        );
    }

    #[test]
    fn allowed_names() {
        for ok in ["fn", "x", "_a1", "theta_vel", "Zeta", "timer", "acc"] {
            assert!(check_name(ok, "constant").is_ok(), "{ok}");
        }
        for bad in ["", "1x", "a-b", "é", "a b", "x_acc", "TIME", "y__futr"] {
            assert!(check_name(bad, "constant").is_err(), "{bad}");
        }
    }

    #[test]
    fn suggestions() {
        assert_eq!(closest("zeat", ["m", "fn", "zeta"]), Some("zeta"));
        assert_eq!(closest("x", ["m", "fn", "zeta"]), None);
        assert_eq!(closest("k1", ["k1", "k2"]), Some("k1"));
        assert_eq!(closest("k5", ["k1", "k2"]), Some("k1"));
        assert_eq!(closest("anything", Vec::<&str>::new()), None);
    }
}
