//! Attaching equations, friction and events to a [`Model`]: their names resolved once and
//! checked against the states, so a run only reads slots.

use super::equations::{Form, LevelsFn, MassFn, EQUATIONS};
use super::events::{ActionKind, Crossing, EventAction, EventFn};
use crate::error::{finite, Error, Result};
use crate::model::{Attached, Model, Role};
use crate::parameters::{Group, Slot};

impl Model {
    /// The attached equations with their slots.
    pub(crate) fn equations(&self) -> Result<(&Form, &[Slot])> {
        match self.find(|r| matches!(r, Role::Equations(_))) {
            Some(Attached {
                role: Role::Equations(form),
                slots,
                ..
            }) => Ok((form, slots)),
            _ => Err(Error::MissingEquations),
        }
    }

    /// Coordinates and speeds together.
    fn state_count(&self) -> usize {
        2 * self.parameters.count(Group::Coordinate)
    }

    /// Every coordinate, then every speed.
    pub(super) fn state_names(&self) -> Vec<String> {
        let p = &self.parameters;
        p.names(Group::Coordinate)
            .chain(p.names(Group::Speed))
            .map(str::to_string)
            .collect()
    }

    /// `name = value, ...` of a state vector, for messages.
    pub(crate) fn describe(&self, y: &[f64]) -> String {
        self.state_names()
            .iter()
            .zip(y)
            .map(|(n, v)| format!("{n} = {}", crate::error::num(*v)))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Refuses equations whose size does not match the states, naming them.
    pub(crate) fn check_count(&self, form: &Form) -> Result<()> {
        let expected = self.state_count();
        if form.outputs() != expected {
            let names = self.state_names();
            return Err(match form {
                Form::Explicit { outputs, .. } => Error::DerivativeCount {
                    got: *outputs,
                    expected,
                    states: resonance_sym::names::list(&names),
                },
                Form::MassMatrix { dof, .. } => Error::MassMatrixSize {
                    got: *dof,
                    expected: expected / 2,
                    coordinates: resonance_sym::names::list(
                        self.parameters
                            .names(Group::Coordinate)
                            .map(str::to_string)
                            .collect::<Vec<_>>(),
                    ),
                },
            });
        }
        Ok(())
    }

    /// Attaches equations after checking their state count (replacing earlier ones).
    pub(super) fn attach_equations(&mut self, arguments: &[String], form: Form) -> Result<()> {
        let slots = self.resolve(&format!("the {EQUATIONS}"), arguments)?;
        self.check_count(&form)?;
        let equations = |r: &Role| matches!(r, Role::Equations(_));
        self.attach(Attached::new(Role::Equations(form), slots), equations);
        Ok(())
    }

    /// Attaches mass-matrix equations of any size (for systems derived symbolically,
    /// whose argument count is known only at run time).
    pub(crate) fn attach_mass_matrix(
        &mut self,
        arguments: &[String],
        dof: usize,
        f: MassFn<f64>,
        dual: Option<MassFn<num_dual::Dual64>>,
    ) -> Result<()> {
        self.attach_equations(arguments, Form::MassMatrix { f, dual, dof })
    }

    /// The position of speed `name`, refusing a name of another group.
    fn speed_index(&self, name: &str, context: &str) -> Result<usize> {
        match self.parameters.find(name) {
            Some((Group::Speed, i)) => Ok(i),
            Some((group, _)) => Err(Error::WrongGroup {
                name: name.to_string(),
                group: group.word(),
                context: context.to_string(),
                needed: "speed",
            }),
            None => Err(self.unknown(name, context, Group::Speed)),
        }
    }

    /// An unknown `name`, with the closest of `group`'s names.
    fn unknown(&self, name: &str, context: &str, group: Group) -> Error {
        Error::unknown_name(name, context, self.parameters.names(group))
    }

    /// The state position of coordinate or speed `name` (speeds after the coordinates).
    fn state_index(&self, name: &str, context: &str) -> Result<usize> {
        let n = self.parameters.count(Group::Coordinate);
        match self.parameters.find(name) {
            Some((Group::Coordinate, i)) => Ok(i),
            Some((Group::Speed, i)) => Ok(n + i),
            Some((group, _)) => Err(Error::WrongGroup {
                name: name.to_string(),
                group: group.word(),
                context: context.to_string(),
                needed: "coordinate or speed",
            }),
            None => {
                let p = &self.parameters;
                let available = p.names(Group::Coordinate).chain(p.names(Group::Speed));
                Err(Error::unknown_name(name, context, available))
            }
        }
    }

    /// Resolves the names an event's action acts on (`targets`) and reads (`extra`).
    fn action_slots(&self, name: &str, action: &ActionKind) -> Result<(Vec<Slot>, Vec<Slot>)> {
        let context = format!("the event '{name}'");
        Ok(match action {
            ActionKind::Record | ActionKind::Stop => (Vec::new(), Vec::new()),
            ActionKind::Reflect { speed, .. } => (
                vec![Slot::Speed(self.speed_index(speed, &context)?)],
                Vec::new(),
            ),
            ActionKind::Switch { constant, .. } => match self.parameters.find(constant) {
                Some((Group::Constant, i)) => (vec![Slot::Constant(i)], Vec::new()),
                Some((group, _)) => {
                    return Err(Error::WrongGroup {
                        name: constant.clone(),
                        group: group.word(),
                        context,
                        needed: "constant",
                    })
                }
                None => return Err(self.unknown(constant, &context, Group::Constant)),
            },
            ActionKind::Jump {
                targets, arguments, ..
            } => {
                let n = self.parameters.count(Group::Coordinate);
                let targets = targets
                    .iter()
                    .map(|t| {
                        let i = self.state_index(t, &context)?;
                        Ok(if i < n {
                            Slot::Coordinate(i)
                        } else {
                            Slot::Speed(i - n)
                        })
                    })
                    .collect::<Result<Vec<_>>>()?;
                (targets, self.resolve(&context, arguments)?)
            }
        })
    }

    /// Attaches Coulomb friction levels on `speed` (one element per speed).
    pub(crate) fn attach_friction(
        &mut self,
        speed: &str,
        names: &[String],
        levels: LevelsFn,
    ) -> Result<()> {
        let context = format!("friction on '{speed}'");
        let i = self.speed_index(speed, &context)?;
        let taken = self
            .functions
            .iter()
            .any(|f| matches!(f.role, Role::Friction(_)) && f.targets == [Slot::Speed(i)]);
        if taken {
            return Err(Error::FrictionTaken {
                speed: speed.to_string(),
            });
        }
        let slots = self.resolve(&format!("the {context}"), names)?;
        let mut attached = Attached::new(Role::Friction(levels), slots);
        attached.targets = vec![Slot::Speed(i)];
        self.attach(attached, |_| false);
        Ok(())
    }

    /// Attaches the event `name`.
    pub(crate) fn attach_event(
        &mut self,
        name: &str,
        names: &[String],
        g: EventFn,
        direction: Crossing,
        action: EventAction,
    ) -> Result<()> {
        resonance_sym::names::check_name(name, "event")?;
        let taken = self
            .functions
            .iter()
            .any(|f| matches!(&f.role, Role::Event { name: n, .. } if n == name));
        if taken {
            return Err(Error::EventTaken {
                name: name.to_string(),
            });
        }
        let slots = self.resolve(&format!("the event '{name}'"), names)?;
        match &action.0 {
            ActionKind::Reflect { restitution, .. } if !(0.0..=1.0).contains(restitution) => {
                return Err(Error::BadRestitution {
                    value: *restitution,
                });
            }
            ActionKind::Switch { constant, value } => {
                finite(
                    || format!("the value event '{name}' gives '{constant}'"),
                    *value,
                )?;
            }
            _ => {}
        }
        let (targets, extra) = self.action_slots(name, &action.0)?;
        let role = Role::Event {
            name: name.to_string(),
            g,
            direction,
            action: action.0,
        };
        self.attach(
            Attached {
                role,
                slots,
                extra,
                targets,
            },
            |_| false,
        );
        Ok(())
    }
}
