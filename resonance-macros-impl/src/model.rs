//! What a `#[system]` module declares: its named quantities and its functions with their
//! roles, as read from the source, before any check.

use proc_macro2::Span;
use syn::{Expr, Ident, Type};

/// The kinds of declared quantity (measurements are functions).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// `#[constant]`.
    Constant,
    /// `#[coordinate(speed = ...)]`.
    Coordinate,
    /// `#[speed]`.
    Speed,
}

impl Group {
    /// The word of messages and of `resonance_sym::names::check_name`.
    pub fn word(self) -> &'static str {
        match self {
            Group::Constant => "constant",
            Group::Coordinate => "coordinate",
            Group::Speed => "speed",
        }
    }
}

/// A `const` declared as a constant, coordinate or speed.
pub struct Quantity {
    /// The name as the core knows it (`fn` for `r#fn`).
    pub name: String,
    /// The identifier as written, for spans and accessors.
    pub ident: Ident,
    /// What it is.
    pub group: Group,
    /// Its default value (the `const`'s expression).
    pub value: Expr,
    /// Its declared type (`f64`).
    pub ty: Type,
    /// Its unit, if given.
    pub unit: Option<String>,
    /// Its doc comment lines.
    pub doc: Vec<String>,
    /// A coordinate's speed, as written in `speed = ...`.
    pub speed: Option<Ident>,
    /// Where the attribute is (for errors about it).
    pub attr_span: Span,
}

/// Which way an event's function crosses zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Crossing {
    /// From positive to negative.
    Falling,
    /// From negative to positive.
    Rising,
    /// Either way.
    Either,
}

/// What an event does when it happens.
pub enum Action {
    /// Writes it in the log and goes on.
    Record,
    /// Ends the run.
    Stop,
    /// Reverses `speed`, times the restitution.
    Reflect { speed: Ident, restitution: Expr },
    /// Gives `constant` a new value.
    Switch { constant: Ident, value: Expr },
}

/// Which energy an energies-form function gives (see [`Role::Energy`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Energy {
    /// `#[kinetic]`: T, of the constants, coordinates, speeds and time.
    Kinetic,
    /// `#[potential]`: V, of the constants, coordinates and time.
    Potential,
    /// `#[dissipation]`: Rayleigh's dissipation function R.
    Dissipation,
}

/// What an attached function does.
pub enum Role {
    /// `#[canonical_coefficients]`: `(m, c, k)` of one degree of freedom.
    Coefficients,
    /// `#[canonical_matrices]`: `(M, C, K)` as fixed-size arrays.
    Matrices,
    /// `#[equations]`: every state's derivative, `[f64; 2N]` in state order.
    Equations,
    /// `#[mass_matrix_equations]`: `(M, f)` of `M v' = f`.
    MassMatrix,
    /// `#[measurement(unit = ...)]`: a named function of the others.
    Measurement { unit: Option<String> },
    /// `#[forcing(coordinate = x)]`: a force of time and constants on `x`.
    Forcing { coordinate: Ident },
    /// `#[friction(speed = v)]`: Coulomb friction levels on `v`.
    Friction { speed: Ident },
    /// `#[event(crossing = ..., action = ...)]`.
    Event { crossing: Crossing, action: Action },
    /// `#[configuration_drawing]`: draws on the canvas it is given.
    Drawing,
    /// `#[kinetic]`, `#[potential]`, `#[dissipation]`: an energy the equations of motion
    /// are derived from at expansion; its body is read symbolically. It is a measurement
    /// too, named by its function.
    Energy {
        /// Which energy.
        kind: Energy,
        /// The measurement's unit, if given.
        unit: Option<String>,
        /// The body, read by [`crate::energies`].
        body: Box<syn::Block>,
    },
    /// `#[generalized_force(coordinate = q)]`: a generalized force on `q` in the energies
    /// form (it may read the state and `time`); its body is read symbolically.
    GeneralizedForce {
        /// The coordinate it acts on.
        coordinate: Ident,
        /// The body, read by [`crate::energies`].
        body: Box<syn::Block>,
    },
}

impl Role {
    /// How messages name the role.
    pub fn label(&self) -> &'static str {
        match self {
            Role::Coefficients => "canonical coefficients function",
            Role::Matrices => "canonical matrices function",
            Role::Equations => "equations of motion",
            Role::MassMatrix => "mass matrix equations",
            Role::Measurement { .. } => "measurement",
            Role::Forcing { .. } => "forcing function",
            Role::Friction { .. } => "friction function",
            Role::Event { .. } => "event function",
            Role::Drawing => "configuration drawing function",
            Role::Energy { kind, .. } => kind.label(),
            Role::GeneralizedForce { .. } => "generalized force",
        }
    }

    /// The attribute that gives the role.
    pub fn attribute(&self) -> &'static str {
        match self {
            Role::Coefficients => "canonical_coefficients",
            Role::Matrices => "canonical_matrices",
            Role::Equations => "equations",
            Role::MassMatrix => "mass_matrix_equations",
            Role::Measurement { .. } => "measurement",
            Role::Forcing { .. } => "forcing",
            Role::Friction { .. } => "friction",
            Role::Event { .. } => "event",
            Role::Drawing => "configuration_drawing",
            Role::Energy { kind, .. } => kind.attribute(),
            Role::GeneralizedForce { .. } => "generalized_force",
        }
    }

    /// Whether the role is a system's equations (a system has exactly one).
    pub fn is_equations(&self) -> bool {
        matches!(
            self,
            Role::Coefficients
                | Role::Matrices
                | Role::Equations
                | Role::MassMatrix
                | Role::Energy {
                    kind: Energy::Kinetic,
                    ..
                }
        )
    }

    /// Whether the function is a measurement (named by the function): a
    /// `#[measurement]`, and the energies of the energies form.
    pub fn is_measurement(&self) -> bool {
        matches!(self, Role::Measurement { .. } | Role::Energy { .. })
    }

    /// A measurement's unit, when it has one.
    pub fn measurement_unit(&self) -> Option<&str> {
        match self {
            Role::Measurement { unit } | Role::Energy { unit, .. } => unit.as_deref(),
            _ => None,
        }
    }

    /// Whether the function is read symbolically (the energies form).
    pub fn is_symbolic(&self) -> bool {
        matches!(self, Role::Energy { .. } | Role::GeneralizedForce { .. })
    }
}

impl Energy {
    /// How messages name it.
    pub fn label(self) -> &'static str {
        match self {
            Energy::Kinetic => "kinetic energy",
            Energy::Potential => "potential energy",
            Energy::Dissipation => "dissipation function",
        }
    }

    /// The attribute that gives it.
    pub fn attribute(self) -> &'static str {
        match self {
            Energy::Kinetic => "kinetic",
            Energy::Potential => "potential",
            Energy::Dissipation => "dissipation",
        }
    }
}

/// One parameter of an attached function.
pub struct Param {
    /// The name it binds to (`fn` for `r#fn`; `x__hist` as written).
    pub name: String,
    /// The identifier as written.
    pub ident: Ident,
    /// Its type as written.
    pub ty: Type,
    /// Whether it is a drawing's canvas (`&mut Canvas`), which binds to no name.
    pub canvas: bool,
}

/// A function with a role attribute.
pub struct Function {
    /// The function's name (a measurement's name too).
    pub name: String,
    /// The identifier as written.
    pub ident: Ident,
    /// What it does.
    pub role: Role,
    /// Where its role attribute is.
    pub role_span: Span,
    /// Its parameters, in order.
    pub params: Vec<Param>,
    /// Its return type (`None` for `()`).
    pub output: Option<Type>,
    /// Its doc comment lines.
    pub doc: Vec<String>,
    /// The number type `D` of equations written generically over dual numbers
    /// (`fn f<D: DualNum>(x: D, ...)`), so that their linearization is exact.
    pub number_type: Option<Ident>,
}

/// Everything a `#[system]` module declares.
pub struct Definition {
    /// The module's name.
    pub module: Ident,
    /// Constants, coordinates and speeds, in declaration order.
    pub quantities: Vec<Quantity>,
    /// Functions with a role, in declaration order.
    pub functions: Vec<Function>,
}

impl Definition {
    /// The quantities of one group, in order.
    pub fn group(&self, group: Group) -> impl Iterator<Item = &Quantity> {
        self.quantities.iter().filter(move |q| q.group == group)
    }

    /// The measurements, in order (the energies of the energies form included).
    pub fn measurements(&self) -> impl Iterator<Item = &Function> {
        self.functions.iter().filter(|f| f.role.is_measurement())
    }
}
