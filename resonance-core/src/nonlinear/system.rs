//! The [`NonLinearSystem`] trait: the behaviour every nonlinear system shares (equations,
//! friction, events, solver settings, period, equilibrium and linearization).

use std::sync::Arc;

use super::equations::{
    explicit_from_fn, explicit_generic, mass_from_fn, mass_generic, Equations, Form, LevelsFn,
    MassMatrixEquations, Rhs,
};
use super::events::{ActionKind, Crossing, EventAction, EventFn, EventRecord};
use super::linearize::{self, Linearization};
use super::ode::Solver;
use super::run::RunStats;
use crate::error::{Error, Result};
use crate::model::{Attached, ByName, Role};
use crate::parameters::Group;
use crate::sampling::Sampling;
use crate::system::System;

/// A system whose equations of motion are nonlinear, integrated numerically.
///
/// Implemented by [`SingleDoFNonLinearSystem`](super::SingleDoFNonLinearSystem),
/// [`MultiDoFNonLinearSystem`](super::MultiDoFNonLinearSystem) and any type holding a
/// nonlinear [`Model`](crate::Model); the prelude brings it in scope. The free response is
/// [`System::free_response`].
pub trait NonLinearSystem: System {
    /// Sets the equations as explicit state derivatives: `f` returns the derivative of
    /// every state, in state order (coordinates, then speeds), from the named
    /// `arguments` (constants, coordinates, speeds, measurements, `time`).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// sys.add_constant("g", 9.81)?;
    /// sys.add_constant("l", 1.0)?;
    /// sys.add_coordinate_with_speed("theta", 0.5, "omega", 0.0)?;
    /// sys.set_equations(by_name(["g", "l", "theta", "omega"], |[g, l, theta, omega]| {
    ///     [omega, -g / l * theta.sin()]
    /// }))?;
    /// let t = sys.free_response(2.0)?;
    /// assert_eq!(t.column_names(), ["theta", "theta_acc", "omega"]);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn set_equations<const N: usize, const S: usize, F>(&mut self, f: ByName<N, F>) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> [f64; S] + Send + Sync + 'static,
    {
        let (arguments, f) = f.into_parts();
        let form = Form::Explicit {
            f: explicit_from_fn(f),
            dual: None,
            outputs: S,
        };
        self.model_mut().attach_equations(&arguments, form)
    }

    /// Sets explicit equations written generically ([`Equations`]), so that
    /// [`linearize`](NonLinearSystem::linearize) differentiates them exactly.
    fn set_differentiable_equations<const N: usize, const S: usize, E>(
        &mut self,
        equations: ByName<N, E>,
    ) -> Result<()>
    where
        Self: Sized,
        E: Equations<N, S>,
    {
        let (arguments, equations) = equations.into_parts();
        let (f, dual) = explicit_generic(equations);
        let form = Form::Explicit {
            f,
            dual: Some(dual),
            outputs: S,
        };
        self.model_mut().attach_equations(&arguments, form)
    }

    /// Sets the equations in mass matrix form `M(q, t) v' = f(q, v, t)` (with `q' = v`):
    /// `f` returns `(M, f)` for the `D` coordinates. M is solved for every evaluation,
    /// so it may depend on the coordinates.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// sys.add_constant("m", 2.0)?;
    /// sys.add_constant("k", 8.0)?;
    /// sys.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
    /// sys.set_mass_matrix_equations(by_name(["m", "k", "x"], |[m, k, x]| ([[m]], [-k * x])))?;
    /// let t = sys.free_response(Sampling::until(1.0).at_rate(1.0))?;
    /// assert!((t.column("x")?[1] - 2.0_f64.cos()).abs() < 1e-9); // wn = 2 rad/s
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn set_mass_matrix_equations<const N: usize, const D: usize, F>(
        &mut self,
        f: ByName<N, F>,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> ([[f64; D]; D], [f64; D]) + Send + Sync + 'static,
    {
        let (arguments, f) = f.into_parts();
        let form = Form::MassMatrix {
            f: mass_from_fn(f),
            dual: None,
            dof: D,
        };
        self.model_mut().attach_equations(&arguments, form)
    }

    /// Sets mass matrix equations written generically ([`MassMatrixEquations`]), so
    /// that [`linearize`](NonLinearSystem::linearize) differentiates them exactly.
    fn set_differentiable_mass_matrix_equations<const N: usize, const D: usize, E>(
        &mut self,
        equations: ByName<N, E>,
    ) -> Result<()>
    where
        Self: Sized,
        E: MassMatrixEquations<N, D>,
    {
        let (arguments, equations) = equations.into_parts();
        let (f, dual) = mass_generic(equations);
        let form = Form::MassMatrix {
            f,
            dual: Some(dual),
            dof: D,
        };
        self.model_mut().attach_equations(&arguments, form)
    }

    /// Adds Coulomb friction on `speed` with one level (static = kinetic), computed by
    /// `level` from the named `arguments`: a force of that size opposing the speed while
    /// it slips, and whatever force holds it at rest while the other forces stay within
    /// the level. In mass matrix form the level is a generalized force; in explicit form
    /// it is the deceleration it causes (force over inertia).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// for (name, value) in [("m", 1.0), ("k", 100.0), ("F", 3.0)] {
    ///     sys.add_constant(name, value)?;
    /// }
    /// sys.add_coordinate_with_speed("x", 0.1, "v", 0.0)?;
    /// sys.set_mass_matrix_equations(by_name(["m", "k", "x"], |[m, k, x]| ([[m]], [-k * x])))?;
    /// sys.add_coulomb_friction("v", by_name(["F"], |[f]| f))?;
    /// let t = sys.free_response(2.0)?;
    /// // 0.1 -> -0.04 -> -0.02, and there |k x| = 2 N no longer beats the 3 N friction.
    /// assert!((t.column("x")?[200] + 0.02).abs() < 1e-9);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn add_coulomb_friction<const N: usize, F>(
        &mut self,
        speed: &str,
        level: ByName<N, F>,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        let (names, level) = level.into_parts();
        let levels: LevelsFn = Arc::new(move |args: &[f64]| {
            let l = level(crate::parameters::array(args));
            (l, l)
        });
        self.model_mut().attach_friction(speed, &names, levels)
    }

    /// Adds Coulomb friction on `speed` with separate `(kinetic, static)` levels: it
    /// sticks while the other forces stay within the static level and slips against the
    /// kinetic level otherwise.
    fn add_stick_slip_friction<const N: usize, F>(
        &mut self,
        speed: &str,
        levels: ByName<N, F>,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> (f64, f64) + Send + Sync + 'static,
    {
        let (names, levels) = levels.into_parts();
        let levels: LevelsFn = Arc::new(move |args: &[f64]| levels(crate::parameters::array(args)));
        self.model_mut().attach_friction(speed, &names, levels)
    }

    /// Adds event `name`: when `g` of the named `arguments` crosses zero in `direction`,
    /// the run locates the time to machine precision and applies `action`.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut ball = SingleDoFNonLinearSystem::new();
    /// ball.add_constant("g", 9.81)?;
    /// ball.add_coordinate_with_speed("y", 1.0, "v", 0.0)?;
    /// ball.set_equations(by_name(["v", "g"], |[v, g]| [v, -g]))?;
    /// let floor = by_name(["y"], |[y]| y);
    /// ball.add_event("bounce", floor, Crossing::Falling, EventAction::reflect("v", 0.8))?;
    /// ball.free_response(1.0)?;
    /// let first = &ball.events()[0];
    /// assert!((first.time - (2.0 / 9.81_f64).sqrt()).abs() < 1e-12);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn add_event<const N: usize, F>(
        &mut self,
        name: &str,
        g: ByName<N, F>,
        direction: Crossing,
        action: EventAction,
    ) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> f64 + Send + Sync + 'static,
    {
        let (names, g) = g.into_parts();
        let g: EventFn = Arc::new(move |args: &[f64]| g(crate::parameters::array(args)));
        self.model_mut()
            .attach_event(name, &names, g, direction, action)
    }

    /// Sets the method, tolerances and step limits (see [`Solver`] for the defaults).
    fn set_solver(&mut self, solver: Solver) -> Result<()> {
        solver.check()?;
        self.model_mut().solver = solver;
        Ok(())
    }

    /// The current solver settings.
    fn solver(&self) -> Solver {
        self.model().solver
    }

    /// The period of the free motion from the current state: the time between the first
    /// and third zero crossings of the first speed (turning points come twice a period),
    /// located to machine precision on the dense output. `longest` bounds the search in
    /// seconds. The latest trajectory and events are left as they were.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = SingleDoFNonLinearSystem::new();
    /// sys.add_constant("g", 9.81)?;
    /// sys.add_coordinate_with_speed("theta", 0.01, "omega", 0.0)?;
    /// sys.set_equations(by_name(["g", "theta", "omega"], |[g, theta, omega]| {
    ///     [omega, -g * theta.sin()]
    /// }))?;
    /// // Small swings: nearly 2 pi / sqrt(g), longer by theta0^2 / 16.
    /// let small = 2.0 * PI / 9.81_f64.sqrt() * (1.0 + 0.01_f64.powi(2) / 16.0);
    /// assert!((sys.period(10.0)? - small).abs() < 1e-8);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn period(&self, longest: f64) -> Result<f64> {
        if !(longest.is_finite() && longest > 0.0) {
            return Err(Error::BadDuration {
                argument: "longest",
                value: longest,
                meaning: "how long to search for three turning points",
            });
        }
        let mut model = self.model().clone();
        let speed = model
            .parameters
            .names(Group::Speed)
            .next()
            .map(str::to_string)
            .ok_or(Error::NoCoordinates)?;
        let slots = model.resolve("the period's speed crossing", std::slice::from_ref(&speed))?;
        let turning = Role::Event {
            name: "turning point".to_string(),
            g: Arc::new(|args: &[f64]| args[0]),
            direction: Crossing::Either,
            action: ActionKind::Record,
        };
        model.attach(Attached::new(turning, slots), |_| false);
        model.run(Sampling::until(longest).at_rate(1.0 / longest.abs().max(1e-300)))?;
        let turns: Vec<f64> = model
            .log
            .iter()
            .filter(|e| e.name == "turning point")
            .map(|e| e.time)
            .collect();
        match turns.as_slice() {
            [first, _, third, ..] => Ok(third - first),
            _ => Err(Error::Undefined {
                what: "the period",
                why: format!(
                    "the speed '{speed}' did not pass through zero three times within {longest} s, so the motion does not oscillate there (friction may have stopped it); search longer, or check the initial state"
                ),
            }),
        }
    }

    /// The events and friction switches of the latest run, in time order.
    fn events(&self) -> &[EventRecord] {
        &self.model().log
    }

    /// The counts of the latest run.
    fn run_stats(&self) -> Option<RunStats> {
        self.model().stats
    }

    /// The state derivatives at the current state and `time` (friction left out).
    fn derivatives(&self, time: f64) -> Result<Vec<f64>> {
        let model = self.model();
        let (form, slots) = model.equations()?;
        model.check_count(form)?;
        let (q, u) = model.parameters.state_values();
        let y: Vec<f64> = q.into_iter().chain(u).collect();
        let rhs = Rhs::new(&model.parameters, form, slots.to_vec(), Vec::new());
        let mut dy = vec![0.0; y.len()];
        rhs.eval(time, &y, &mut dy);
        if let Some(fatal) = rhs.fatal.borrow().clone() {
            return Err(model.fatal_error(fatal, None));
        }
        Ok(dy)
    }

    /// The equations as an [`OdeProblem`](super::OdeProblem) at the current constants, to
    /// evaluate `y' = f(t, y)` at any time and state as a run does (friction left out).
    fn right_hand_side(&self) -> Result<super::RightHandSide<'_>> {
        super::RightHandSide::new(self.model())
    }

    /// Finds an equilibrium (zero speeds, zero accelerations at `time = 0`) by Newton's
    /// method from the current coordinates; returns its coordinates.
    fn equilibrium(&self) -> Result<Vec<f64>> {
        linearize::equilibrium(self.model())
    }

    /// Linearizes about the equilibrium at `coordinates` (zero speeds, `time = 0`) into
    /// `M x'' + C x' + K x = 0`, exactly (dual numbers) when the equations were set with
    /// a `set_differentiable_*` method, else by checked finite differences. Friction
    /// elements are left out (Coulomb friction has no linearization).
    fn linearize(&self, coordinates: &[f64]) -> Result<Linearization> {
        linearize::linearize(self.model(), coordinates)
    }
}
