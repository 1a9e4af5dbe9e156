//! Gathering the arguments of attached functions at an instant, and computing the
//! measurements from them: the only work done per evaluation.

use super::{Parameters, Slot};

/// The values of the time-varying quantities at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Frame<'a> {
    /// The time in seconds.
    pub time: f64,
    /// The coordinates, in order.
    pub coordinates: &'a [f64],
    /// The speeds, in order.
    pub speeds: &'a [f64],
    /// The measurements computed so far, in order.
    pub measurements: &'a [f64],
}

/// The argument list of one function with its constants filled in once (per run), so
/// that evaluating it at an instant copies only the values that vary. Built by
/// [`Parameters::arguments`]; rebuild it when a constant changes.
#[derive(Clone, Debug, Default)]
pub(crate) struct Arguments {
    values: Vec<f64>,
    /// Positions in `values` that take the frame's values, and from where.
    varying: Vec<(usize, Slot)>,
}

impl Arguments {
    /// The arguments at `frame`, as [`Parameters::gather`] would give them.
    #[inline]
    pub(crate) fn at(&mut self, frame: &Frame<'_>) -> &[f64] {
        for &(k, slot) in &self.varying {
            self.values[k] = match slot {
                // Filled in by `Parameters::arguments`, never listed here.
                Slot::Constant(_) => continue,
                Slot::Coordinate(i) => frame.coordinates[i],
                Slot::Speed(i) => frame.speeds[i],
                Slot::Measurement(i) => frame.measurements[i],
                Slot::Time => frame.time,
            };
        }
        &self.values
    }
}

/// Every measurement's [`Arguments`], in order.
#[derive(Clone, Debug, Default)]
pub(crate) struct Measurer(Vec<Arguments>);

impl Parameters {
    /// The values of a constants-only function's arguments (coefficients, matrices,
    /// constant friction levels): the current state at time 0.
    pub(crate) fn constant_arguments(&self, slots: &[Slot]) -> Vec<f64> {
        let measurements = self.values(super::Group::Measurement);
        let (q, u) = self.state_values();
        let frame = Frame {
            time: 0.0,
            coordinates: &q,
            speeds: &u,
            measurements: &measurements,
        };
        let mut out = Vec::new();
        self.gather(slots, &frame, &mut out);
        out
    }

    /// Copies the values of `slots` at `frame` into `out` (cleared first).
    pub fn gather(&self, slots: &[Slot], frame: &Frame<'_>, out: &mut Vec<f64>) {
        out.clear();
        out.extend(slots.iter().map(|&slot| match slot {
            Slot::Constant(i) => self.constants[i].value,
            Slot::Coordinate(i) => frame.coordinates[i],
            Slot::Speed(i) => frame.speeds[i],
            Slot::Measurement(i) => frame.measurements[i],
            Slot::Time => frame.time,
        }));
    }

    /// The arguments of `slots` with the constants filled in now, for evaluating one
    /// function at many instants (see [`Arguments`]).
    pub(crate) fn arguments(&self, slots: &[Slot]) -> Arguments {
        let mut values = Vec::with_capacity(slots.len());
        let mut varying = Vec::new();
        for (k, &slot) in slots.iter().enumerate() {
            match slot {
                Slot::Constant(i) => values.push(self.constants[i].value),
                other => {
                    values.push(0.0);
                    varying.push((k, other));
                }
            }
        }
        Arguments { values, varying }
    }

    /// Every measurement's [`Arguments`], for [`Parameters::measure_with`].
    pub(crate) fn measurer(&self) -> Measurer {
        Measurer(
            self.measurements
                .iter()
                .map(|m| self.arguments(&m.slots))
                .collect(),
        )
    }

    /// [`Parameters::measure`] with arguments prepared by [`Parameters::measurer`] (with
    /// the current constants): the same values, without re-gathering the constants.
    pub(crate) fn measure_with(
        &self,
        measurer: &mut Measurer,
        time: f64,
        coordinates: &[f64],
        speeds: &[f64],
        out: &mut [f64],
    ) {
        for (i, (m, args)) in self.measurements.iter().zip(&mut measurer.0).enumerate() {
            let (done, rest) = out.split_at_mut(i);
            let frame = Frame {
                time,
                coordinates,
                speeds,
                measurements: done,
            };
            rest[0] = (m.func)(args.at(&frame));
        }
    }

    /// Every measurement at the current state and `time = 0`.
    pub(super) fn measure_now(&self) -> Vec<f64> {
        let (q, u) = self.state_values();
        let mut out = vec![0.0; self.measurements.len()];
        self.measure(0.0, &q, &u, &mut out, &mut Vec::new());
        out
    }

    /// Computes every measurement at one instant into `out`, in order.
    ///
    /// Measurements read only names that existed when they were added, so insertion order
    /// is an evaluation order.
    pub fn measure(
        &self,
        time: f64,
        coordinates: &[f64],
        speeds: &[f64],
        out: &mut [f64],
        scratch: &mut Vec<f64>,
    ) {
        for (i, m) in self.measurements.iter().enumerate() {
            let frame = Frame {
                time,
                coordinates,
                speeds,
                measurements: &out[..i],
            };
            self.gather(&m.slots, &frame, scratch);
            out[i] = (m.func)(scratch);
        }
    }
}

/// The first `N` gathered arguments as the array a typed function takes: one length
/// check, where `std::array::from_fn(|i| args[i])` checks every index (3 % of the clock
/// pendulum's 10 s run in release: five measurements a sample, the equations each step).
#[inline]
pub(crate) fn array<T: Copy, const N: usize>(args: &[T]) -> [T; N] {
    args[..N].try_into().expect("a slice of N values")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Result;
    use crate::parameters::Group;

    /// The prepared arguments give what `gather` and `measure` give, at any instant, and
    /// take a changed constant only when prepared again.
    #[test]
    fn prepared_arguments_match_gathering() -> Result<()> {
        let mut p = Parameters::new();
        p.add(Group::Constant, "k", 3.0)?;
        p.add(Group::Coordinate, "x", 0.5)?;
        p.add(Group::Speed, "v", -2.0)?;
        p.add_measurement("spring", ["k", "x"], |[k, x]| -k * x)?;
        p.add_measurement("power", ["spring", "v", "time"], |[f, v, t]| f * v + t)?;
        let slots = p.resolve("a test", &["v", "k", "time", "spring", "x", "k"])?;
        let mut args = p.arguments(&slots);
        let mut measurer = p.measurer();
        let (mut gathered, mut scratch) = (Vec::new(), Vec::new());
        for (t, x, v) in [(0.0, 0.5, -2.0), (1.5, -0.25, 4.0)] {
            let (mut m1, mut m2) = ([0.0; 2], [0.0; 2]);
            p.measure(t, &[x], &[v], &mut m1, &mut scratch);
            p.measure_with(&mut measurer, t, &[x], &[v], &mut m2);
            assert_eq!(m1, m2);
            assert_eq!(m1, [-3.0 * x, -3.0 * x * v + t]);
            let frame = Frame {
                time: t,
                coordinates: &[x],
                speeds: &[v],
                measurements: &m1,
            };
            p.gather(&slots, &frame, &mut gathered);
            assert_eq!(args.at(&frame), gathered.as_slice());
        }
        p.change(Group::Constant, "k", 5.0)?;
        let frame = Frame {
            time: 0.0,
            coordinates: &[1.0],
            speeds: &[0.0],
            measurements: &[0.0, 0.0],
        };
        assert_eq!(args.at(&frame)[1], 3.0);
        assert_eq!(p.arguments(&slots).at(&frame)[1], 5.0);
        Ok(())
    }
}
