//! Damping regimes of a single degree of freedom `m x'' + c x' + k x = 0`.
//!
//! A plain classification of three numbers, depending on nothing: it sits below the
//! `linear` layer (which re-exports it) because the error type names it too
//! (`Error::NoPeriod`), and errors may not reach up into the layers that raise them.

use std::fmt;

/// How the free response of `m x'' + c x' + k x = 0` (m > 0) behaves.
///
/// The label is for people: the responses use formulas valid in every regime, so the
/// numbers never jump at a boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DampingRegime {
    /// c = 0, k > 0: a sinusoid forever.
    Undamped,
    /// 0 < zeta < 1: a decaying sinusoid.
    Underdamped,
    /// |zeta - 1| <= 1e-9: the fastest return to rest without crossing.
    CriticallyDamped,
    /// zeta > 1: a sum of two decaying exponentials.
    Overdamped,
    /// k = 0 with c >= 0: no restoring force; the mass drifts to a new position.
    NoStiffness,
    /// k < 0 or c < 0: the motion grows without bound.
    Unstable,
}

/// Tolerance on |zeta - 1| under which the regime is called critical.
pub const CRITICAL_TOLERANCE: f64 = 1e-9;

impl DampingRegime {
    /// Classifies (m, c, k); `m` must be positive.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::DampingRegime;
    /// assert_eq!(DampingRegime::classify(1.0, 2.0, 1.0), DampingRegime::CriticallyDamped);
    /// assert_eq!(DampingRegime::classify(1.0, -0.1, 1.0), DampingRegime::Unstable);
    /// ```
    pub fn classify(m: f64, c: f64, k: f64) -> Self {
        if k < 0.0 || c < 0.0 {
            return DampingRegime::Unstable;
        }
        if k == 0.0 {
            return DampingRegime::NoStiffness;
        }
        if c == 0.0 {
            return DampingRegime::Undamped;
        }
        let zeta = c / (2.0 * (k * m).sqrt());
        if (zeta - 1.0).abs() <= CRITICAL_TOLERANCE {
            DampingRegime::CriticallyDamped
        } else if zeta < 1.0 {
            DampingRegime::Underdamped
        } else {
            DampingRegime::Overdamped
        }
    }
}

impl fmt::Display for DampingRegime {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            DampingRegime::Undamped => "undamped",
            DampingRegime::Underdamped => "underdamped",
            DampingRegime::CriticallyDamped => "critically damped",
            DampingRegime::Overdamped => "overdamped",
            DampingRegime::NoStiffness => "no stiffness",
            DampingRegime::Unstable => "unstable",
        })
    }
}
