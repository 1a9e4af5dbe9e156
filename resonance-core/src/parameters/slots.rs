//! Where a name lives: its [`Group`], and the [`Slot`] an attached function reads it from.

/// The four kinds of named quantity a system holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Group {
    /// A parameter that does not change during a simulation (mass, stiffness, ...).
    Constant,
    /// A generalized coordinate (a position or an angle).
    Coordinate,
    /// The time derivative of the coordinate at the same position.
    Speed,
    /// A named function of the other quantities and `time`.
    Measurement,
}

impl Group {
    /// The word used in messages.
    pub fn word(self) -> &'static str {
        match self {
            Group::Constant => "constant",
            Group::Coordinate => "coordinate",
            Group::Speed => "speed",
            Group::Measurement => "measurement",
        }
    }
}

/// Where an argument of an attached function comes from: resolved once, read many times.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// The constant at this position.
    Constant(usize),
    /// The coordinate at this position.
    Coordinate(usize),
    /// The speed at this position.
    Speed(usize),
    /// The measurement at this position.
    Measurement(usize),
    /// The simulation time.
    Time,
}

impl Slot {
    /// The group and position, or `None` for `time`.
    pub fn group(self) -> Option<(Group, usize)> {
        match self {
            Slot::Constant(i) => Some((Group::Constant, i)),
            Slot::Coordinate(i) => Some((Group::Coordinate, i)),
            Slot::Speed(i) => Some((Group::Speed, i)),
            Slot::Measurement(i) => Some((Group::Measurement, i)),
            Slot::Time => None,
        }
    }

    /// The same kind of slot at position `i`.
    pub(super) fn with_index(self, i: usize) -> Slot {
        match self {
            Slot::Constant(_) => Slot::Constant(i),
            Slot::Coordinate(_) => Slot::Coordinate(i),
            Slot::Speed(_) => Slot::Speed(i),
            Slot::Measurement(_) => Slot::Measurement(i),
            Slot::Time => Slot::Time,
        }
    }
}
