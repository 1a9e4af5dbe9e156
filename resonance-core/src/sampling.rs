//! The time grid every response is computed on.

use crate::error::{Error, Result};

/// Largest number of values (samples x columns) one trajectory may hold.
pub const MAX_CELLS: f64 = 2e8;

/// When and how often a response is sampled: from `initial_time` to `final_time`
/// inclusive, at `sample_rate` samples per second.
///
/// A plain number converts into `Sampling::until(number)`, so `free_response(5.0)` means
/// five seconds from 0 s at 100 Hz.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::Sampling;
/// let times = Sampling::until(2.5).starting_at(0.0).at_rate(1.0).times().unwrap();
/// assert_eq!(times, vec![0.0, 1.25, 2.5]); // round(2.5) = 2 intervals: halves go to even
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// First sample time in seconds, where the initial conditions hold (default 0).
    pub initial_time: f64,
    /// Last sample time in seconds.
    pub final_time: f64,
    /// Samples per second (default 100).
    pub sample_rate: f64,
}

impl Sampling {
    /// From 0 s to `final_time` at 100 Hz.
    pub fn until(final_time: f64) -> Self {
        Self {
            initial_time: 0.0,
            final_time,
            sample_rate: 100.0,
        }
    }

    /// The same grid starting at `initial_time`.
    pub fn starting_at(self, initial_time: f64) -> Self {
        Self {
            initial_time,
            ..self
        }
    }

    /// The same grid at `sample_rate` Hz.
    pub fn at_rate(self, sample_rate: f64) -> Self {
        Self {
            sample_rate,
            ..self
        }
    }

    /// The number of samples: `round_half_even(rate * (tf - t0)) + 1`, at least 2 when the
    /// span is not empty (the original's 1-sample result for, e.g., 0.125 s at 4 Hz is a
    /// bug), and 1 when `tf == t0`.
    pub fn len(&self) -> Result<usize> {
        let count = self.count()?;
        Ok(count as usize)
    }

    /// Whether the grid has no samples (never: it has at least one).
    pub fn is_empty(&self) -> bool {
        false
    }

    fn count(&self) -> Result<f64> {
        for (which, value) in [("initial", self.initial_time), ("final", self.final_time)] {
            if !value.is_finite() {
                return Err(Error::BadTime { which, value });
            }
        }
        if !(self.sample_rate.is_finite() && self.sample_rate > 0.0) {
            return Err(Error::BadSampleRate {
                rate: self.sample_rate,
            });
        }
        let span = self.final_time - self.initial_time;
        if span < 0.0 {
            return Err(Error::FinalBeforeInitial {
                initial_time: self.initial_time,
                final_time: self.final_time,
            });
        }
        let intervals = (self.sample_rate * span).round_ties_even();
        let count = if span > 0.0 {
            intervals.max(1.0) + 1.0
        } else {
            1.0
        };
        if !count.is_finite() || count > MAX_CELLS {
            return Err(Error::TooLarge {
                samples: count,
                columns: 1,
                cells: count,
            });
        }
        Ok(count)
    }

    /// Checks that a trajectory of `columns` columns on this grid stays under [`MAX_CELLS`].
    pub fn check_size(&self, columns: usize) -> Result<usize> {
        let samples = self.count()?;
        let cells = samples * columns.max(1) as f64;
        if cells > MAX_CELLS {
            return Err(Error::TooLarge {
                samples,
                columns,
                cells,
            });
        }
        Ok(samples as usize)
    }

    /// The sample times, evenly spaced with both ends included.
    pub fn times(&self) -> Result<Vec<f64>> {
        let n = self.len()?;
        Ok(linspace(self.initial_time, self.final_time, n))
    }
}

impl From<f64> for Sampling {
    fn from(final_time: f64) -> Self {
        Sampling::until(final_time)
    }
}

/// `n` evenly spaced values from `a` to `b`, both included (exactly `b` last).
pub(crate) fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    if n == 1 {
        return vec![a];
    }
    let step = (b - a) / (n - 1) as f64;
    let mut out: Vec<f64> = (0..n).map(|i| a + step * i as f64).collect();
    out[n - 1] = b;
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn n(tf: f64, rate: f64) -> usize {
        Sampling::until(tf).at_rate(rate).len().unwrap()
    }

    #[test]
    fn original_edge_cases() {
        assert_eq!(n(5.0, 100.0), 501);
        assert_eq!(n(2.5, 1.0), 3);
        assert_eq!(n(3.5, 1.0), 5);
        assert_eq!(n(0.123, 100.0), 13);
        // The original gives 1 sample here; a non-empty span always has both ends.
        assert_eq!(
            Sampling::until(0.125).at_rate(4.0).times().unwrap(),
            vec![0.0, 0.125]
        );
        assert_eq!(
            Sampling::until(1.0).starting_at(1.0).times().unwrap(),
            vec![1.0]
        );
    }

    #[test]
    fn ends_are_exact() {
        let t = Sampling::until(6.0)
            .starting_at(1.0)
            .at_rate(50.0)
            .times()
            .unwrap();
        assert_eq!(t.len(), 251);
        assert_eq!((t[0], t[250]), (1.0, 6.0));
        assert!((t[1] - 1.02).abs() < 1e-15);
    }

    #[test]
    fn refusals() {
        let e = |s: Sampling| s.times().unwrap_err().to_string();
        assert_eq!(
            e(Sampling::until(1.0).starting_at(1.5)),
            "the final time 1 s is before the initial time 1.5 s; give a final time at or after the initial time"
        );
        assert_eq!(
            e(Sampling::until(1.0).at_rate(0.0)),
            "the sample rate is 0 Hz, but it must be a positive finite number of samples per second (the default is 100)"
        );
        assert_eq!(
            e(Sampling::until(f64::NAN)),
            "the final time is NaN, but it must be a finite number of seconds"
        );
        assert_eq!(
            e(Sampling::until(1e7).at_rate(100.0)),
            "this trajectory would have 1000000001 samples of 1 columns (1.000000001e9 values), more than the limit of 2e8; lower the sample rate or shorten the time span"
        );
        assert_eq!(
            Sampling::until(1e6).check_size(3).unwrap_err().to_string(),
            "this trajectory would have 100000001 samples of 3 columns (3.00000003e8 values), more than the limit of 2e8; lower the sample rate or shorten the time span"
        );
    }
}
