//! The builder: the generalized coordinates, then the energies, the dissipation function
//! and the generalized forces, each checked against the scope as it is given.

use super::term::Term;
use crate::expr::{Expr, Node};
use crate::names::{closest, list};
use crate::parse::Scope;
use crate::Error;

/// Lagrange's method for the generalized coordinates of a [`Scope`]: give the energies,
/// the dissipation function and the generalized forces, then ask for the
/// [equations of motion](Lagrange::equations_of_motion).
///
/// Every name an input uses must be declared in the scope: a constant, one of the
/// generalized coordinates or its speed, or `time`. Accelerations may not appear (they
/// belong to the equations, not to the energies).
#[derive(Clone, Debug)]
pub struct Lagrange {
    scope: Scope,
    pub(super) coordinates: Vec<Expr>,
    pub(super) speeds: Vec<Expr>,
    pub(super) constants: Vec<Expr>,
    pub(super) kinetic: Expr,
    pub(super) potential: Expr,
    pub(super) dissipation: Expr,
    pub(super) forces: Vec<Expr>,
}

fn wrap(place: &str) -> impl Fn(Error) -> Error + '_ {
    move |error| match error {
        e @ Error::In { .. } => e,
        e => Error::In {
            place: place.to_string(),
            error: Box::new(e),
        },
    }
}

impl Lagrange {
    /// Lagrange's method with every coordinate declared in `scope` as a generalized
    /// coordinate, in declaration order.
    pub fn new(scope: &Scope) -> Result<Lagrange, Error> {
        let names = declared_coordinates(scope);
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        Lagrange::with_coordinates(scope, &names)
    }

    /// Lagrange's method with the named coordinates of `scope` as the generalized
    /// coordinates, in this order (the order of the rows of the mass matrix).
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Lagrange, Scope};
    /// let mut s = Scope::new();
    /// s.coordinate_with_speed("x", "v")?;
    /// let err = Lagrange::with_coordinates(&s, &["v"]).unwrap_err();
    /// assert_eq!(err.to_string(), "'v' is the speed of the coordinate 'x', but the list \
    ///     of generalized coordinates needs a coordinate; use 'x'");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn with_coordinates(scope: &Scope, names: &[&str]) -> Result<Lagrange, Error> {
        if names.is_empty() {
            return Err(Error::NoCoordinates);
        }
        let mut coordinates: Vec<Expr> = Vec::with_capacity(names.len());
        for &name in names {
            let q = coordinate_named(scope, name, "the list of generalized coordinates")?;
            if coordinates.contains(&q) {
                return Err(Error::Repeated {
                    name: name.to_string(),
                    place: "the list of generalized coordinates",
                });
            }
            coordinates.push(q);
        }
        let speeds = coordinates
            .iter()
            .map(Expr::dt)
            .collect::<Result<Vec<_>, _>>()?;
        let constants = scope
            .names()
            .filter_map(|n| scope.get(n))
            .filter(|e| matches!(e.node(), Node::Constant(_)))
            .cloned()
            .collect();
        let n = coordinates.len();
        Ok(Lagrange {
            scope: scope.clone(),
            coordinates,
            speeds,
            constants,
            kinetic: Expr::int(0),
            potential: Expr::int(0),
            dissipation: Expr::int(0),
            forces: vec![Expr::int(0); n],
        })
    }

    /// The generalized coordinates, in order.
    pub fn coordinates(&self) -> &[Expr] {
        &self.coordinates
    }

    /// Checks that `e` uses only declared names and no acceleration (nor a speed, when
    /// `speeds` is false), naming `place` in the message.
    fn check(&self, e: &Expr, place: &str, speeds: bool) -> Result<(), Error> {
        for v in e.variables() {
            match v.node() {
                Node::Time => {}
                Node::Constant(_) if self.constants.contains(&v) => {}
                Node::Coordinate { order: 0, .. } if self.coordinates.contains(&v) => {}
                Node::Coordinate { order: 1, .. } if self.speeds.contains(&v) => {
                    if !speeds {
                        return Err(Error::SpeedInPotential {
                            name: v.to_string(),
                        });
                    }
                }
                Node::Coordinate { order, .. }
                    if *order >= 2
                        && v.coordinate_base()
                            .is_some_and(|b| self.coordinates.contains(&b)) =>
                {
                    return Err(Error::AccelerationInInput {
                        name: v.to_string(),
                        place: place.to_string(),
                    });
                }
                _ => {
                    let name = v.to_string();
                    let declared: Vec<String> = self.declared();
                    return Err(Error::Undeclared {
                        suggestion: closest(&name, declared.iter().map(String::as_str))
                            .map(Into::into),
                        declared: list(&declared).into(),
                        place: place.into(),
                        name,
                    });
                }
            }
        }
        Ok(())
    }

    /// The names inputs may use, for messages.
    fn declared(&self) -> Vec<String> {
        let mut out: Vec<String> = self.constants.iter().map(Expr::to_string).collect();
        for (q, u) in self.coordinates.iter().zip(&self.speeds) {
            out.push(q.to_string());
            out.push(u.to_string());
        }
        out.push("time".to_string());
        out
    }

    fn input(&self, term: impl Term, place: &str, speeds: bool) -> Result<Expr, Error> {
        let e = term.to_expr(&self.scope).map_err(wrap(place))?;
        self.check(&e, place, speeds)?;
        Ok(e)
    }

    /// Adds to the kinetic energy T (a function of the coordinates, speeds, constants and
    /// time; usually quadratic in the speeds).
    pub fn kinetic_energy(&mut self, t: impl Term) -> Result<&mut Lagrange, Error> {
        let t = self.input(t, "kinetic energy", true)?;
        self.kinetic = &self.kinetic + t;
        Ok(self)
    }

    /// Adds to the potential energy V (a function of the coordinates, constants and time,
    /// not of the speeds).
    pub fn potential_energy(&mut self, v: impl Term) -> Result<&mut Lagrange, Error> {
        let v = self.input(v, "potential energy", false)?;
        self.potential = &self.potential + v;
        Ok(self)
    }

    /// Adds to Rayleigh's dissipation function R, whose derivative by a speed is the
    /// damping force on that coordinate (`c v²/2` gives the force `c v`).
    ///
    /// Every term must use a speed: a term of the coordinates alone (`c*x^2/2`) adds no
    /// force and is refused.
    pub fn dissipation(&mut self, r: impl Term) -> Result<&mut Lagrange, Error> {
        let r = self.input(r, "dissipation function", true)?;
        let terms = match r.node() {
            Node::Add(terms) => terms.clone(),
            _ if r.is_zero() => Vec::new(),
            _ => vec![r.clone()],
        };
        if let Some(term) = terms
            .iter()
            .find(|t| !self.speeds.iter().any(|u| t.depends_on(u)))
        {
            return Err(Error::DissipationWithoutSpeed {
                term: term.to_string(),
                speed: self.speeds[0].to_string(),
            });
        }
        self.dissipation = &self.dissipation + r;
        Ok(self)
    }

    /// Adds the generalized force `q` on the named coordinate (the virtual work of the
    /// applied forces per unit virtual displacement of it). It may depend on time, the
    /// constants, the coordinates and the speeds.
    ///
    /// ```
    /// # mod resonance { pub mod sym { pub use resonance_sym::*; } }
    /// use resonance::sym::{Lagrange, Scope};
    /// let mut s = Scope::new();
    /// s.constants(["m", "k", "F", "w"])?;
    /// s.coordinate_with_speed("x", "v")?;
    /// let mut lm = Lagrange::new(&s)?;
    /// lm.kinetic_energy("m*v^2/2")?.potential_energy("k*x^2/2")?;
    /// lm.generalized_force("x", "F*cos(w*time)")?;
    /// assert_eq!(lm.equations_of_motion()?.forcing()[0].to_string(), "-k*x + F*cos(w*time)");
    /// # Ok::<(), resonance::sym::Error>(())
    /// ```
    pub fn generalized_force(
        &mut self,
        coordinate: &str,
        q: impl Term,
    ) -> Result<&mut Lagrange, Error> {
        let place = format!("generalized force on '{coordinate}'");
        let c = coordinate_named(&self.scope, coordinate, &format!("the {place}"))?;
        let k = match self.coordinates.iter().position(|x| *x == c) {
            Some(k) => k,
            None => {
                let declared: Vec<String> = self.coordinates.iter().map(Expr::to_string).collect();
                return Err(Error::Undeclared {
                    name: coordinate.to_string(),
                    place: place.into(),
                    suggestion: None,
                    declared: list(&declared).into(),
                });
            }
        };
        let q = self.input(q, &place, true)?;
        self.forces[k] = &self.forces[k] + q;
        Ok(self)
    }
}

/// The coordinate a name stands for in `scope`, or why it is not one.
fn coordinate_named(scope: &Scope, name: &str, place: &str) -> Result<Expr, Error> {
    match scope.get(name) {
        Some(e) => match e.node() {
            Node::Coordinate { order: 0, .. } => Ok(e.clone()),
            Node::Coordinate { .. } if e.derivative_order() == Some(1) => {
                Err(Error::SpeedAsCoordinate {
                    name: name.to_string(),
                    coordinate: e
                        .coordinate_base()
                        .map(|b| b.to_string())
                        .unwrap_or_default(),
                    place: place.to_string(),
                })
            }
            _ => Err(Error::WrongKind {
                name: name.to_string(),
                kind: "a constant",
                place: place.into(),
                needed: "a coordinate",
            }),
        },
        None => {
            let coordinates = declared_coordinates(scope);
            Err(Error::Undeclared {
                name: name.to_string(),
                place: place.trim_start_matches("the ").into(),
                suggestion: closest(name, coordinates.iter().map(String::as_str)).map(Into::into),
                declared: list(&coordinates).into(),
            })
        }
    }
}

/// The coordinates declared in `scope`, in declaration order.
fn declared_coordinates(scope: &Scope) -> Vec<String> {
    scope
        .names()
        .filter(|n| {
            scope
                .get(n)
                .is_some_and(|e| e.derivative_order() == Some(0))
        })
        .map(str::to_string)
        .collect()
}
