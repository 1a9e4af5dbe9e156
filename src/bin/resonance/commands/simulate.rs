//! `resonance simulate`: the free response, or the response to forces, base motion or
//! the system's own input, written as CSV, plotted or animated.
//!
//! One degree of freedom goes through the closed forms of `SingleDoFLinear` (column
//! `forcing_function`), several through `LinearSystem::add_forcing` and the augmented
//! exact response (columns `forcing_function_<coordinate>`), base motion through the base
//! or ground excitation response (column `displacing_function`): the columns a Rust user
//! of the same call gets.

use std::path::Path;
use std::sync::Arc;

use resonance::linear::{base_forcing, GroundMotion, Harmonic, DISPLACING_COLUMN};
use resonance::model_file::ModelFile;
use resonance::systems::BuiltIn;
use resonance::{Error, ForcingOptions, Group, Sampling, System, Trajectory};

use crate::cli::SimulateArgs;
use crate::failure::{Failure, Outcome};
use crate::spec::Input;
use crate::{animate, load, output};

/// The built-in systems that ride on a moving base, which `--base` moves.
const MOVING_BASE: &[&str] = &["base-excitation", "quarter-car", "four-story-building"];

/// Runs the simulation and writes what was asked (CSV on stdout by default).
pub fn run(args: &SimulateArgs) -> Outcome {
    if !(args.duration >= 0.0 && args.duration.is_finite()) {
        return Err(Failure::new(
            format!(
                "--duration is {} s, but it must be a finite number of seconds, zero or more",
                args.duration
            ),
            "give how long to simulate, for example --duration 5",
        ));
    }
    let loaded = load::system(&args.system)?;
    let loaded = match (&loaded.model, args.linear) {
        (None, true) => {
            return Err(Failure::new(
                format!("--linear linearizes a model file, and '{}' is a built-in system", loaded.name),
                "leave out --linear (the linear built-ins are linear already), or give a model file (*.toml)",
            ))
        }
        (Some(_), true) => loaded.linearized()?,
        (_, false) => loaded,
    };
    if let (Some(m), Some(_)) = (&loaded.model, &args.animate) {
        return Err(Failure::new(
            format!("--animate draws a system's configuration, and the model file {} has no drawing (the format has none)", m.file()),
            "plot its time history with --plot PATH.png instead, or animate a built-in system (`resonance list`)",
        ));
    }
    let (mut sys, name, model) = (loaded.system, loaded.name.as_str(), loaded.model.as_ref());
    let sampling = Sampling::until(args.initial_time + args.duration)
        .starting_at(args.initial_time)
        .at_rate(args.sample_rate);
    let (trajectory, what) = output::busy("simulating", || {
        respond(&mut sys, name, model, args, sampling)
    })?;
    let no_file = args.csv.is_none() && args.plot.is_none() && args.animate.is_none();
    if let Some(path) = &args.plot {
        plot(&sys, name, &trajectory, args, what, path)?;
    }
    if let Some(path) = &args.animate {
        animate::configuration(&sys, &trajectory, path, args.fps, None)?;
    }
    match &args.csv {
        Some(path) => output::csv(trajectory.as_ref(), path),
        None if no_file => output::csv(trajectory.as_ref(), Path::new("-")),
        None => Ok(()),
    }
}

/// The response the flags ask for, and its name for titles.
fn respond(
    sys: &mut BuiltIn,
    name: &str,
    model: Option<&ModelFile>,
    args: &SimulateArgs,
    sampling: Sampling,
) -> Outcome<(Arc<Trajectory>, &'static str)> {
    let inputs = !args.forcing.is_empty() || args.base.is_some();
    if let (BuiltIn::NonLinear(_), true, Some(m)) = (&*sys, inputs, model) {
        return Err(Failure::new(
            format!("'{name}' is a model file simulated as its nonlinear equations, where --forcing and --base do not apply"),
            format!("add --linear to force its linearization, or write the force in the file's `forces` table (a function of `time`, e.g. forces = {{ {} = \"A*cos(w*time)\" }})", m.coordinates()[0].name),
        ));
    }
    if let (Some(_), Some(_)) = (model, &args.base) {
        return Err(Failure::new(
            format!("'{name}' is a model file, which has no moving base for --base to move"),
            "push a coordinate with --forcing COORD:SPEC (with --linear), or write the base's effect in the file's `forces` table",
        ));
    }
    if let (BuiltIn::NonLinear(_), true) = (&*sys, inputs) {
        return Err(Failure::new(
            format!("'{name}' is nonlinear, and --forcing and --base apply to linear systems only"),
            "simulate its free response (leave out --forcing and --base), or pick a linear system from `resonance list`",
        ));
    }
    if args.base.is_some() && !MOVING_BASE.contains(&name) {
        let with_base: Vec<&str> = resonance::systems::list()
            .iter()
            .map(|e| e.name)
            .filter(|n| MOVING_BASE.contains(n))
            .collect();
        return Err(Failure::new(
            format!(
                "'{name}' has no moving base for --base to move (only {} have one)",
                resonance::sym::names::list(with_base)
            ),
            "push a coordinate with --forcing instead, or pick one of those systems",
        ));
    }
    if args.own_input && !sys.has_own_input() {
        // Refused by the library, which names the systems that have an input of their own.
        sys.own_input_response(sampling).map_err(|e| {
            Failure::from(e).todo("leave out --own-input, or give an input with --forcing")
        })?;
    }
    // A model file's forces F(t) are part of it, so they act in every run.
    let own_forces = model.is_some_and(|m| !m.forces().is_empty());
    let label = if args.base.is_some() {
        "base motion"
    } else if args.own_input {
        "its own input"
    } else if inputs || own_forces {
        "forced response"
    } else {
        "free response"
    };
    let trajectory = match sys {
        BuiltIn::SingleDoF(s) => {
            let coordinate = coordinates(s.as_ref()).remove(0);
            let mut forces: Vec<Harmonic> = Vec::new();
            for input in &args.forcing {
                check_only_coordinate(input, &coordinate)?;
                forces.extend(input.spec.force_harmonics()?);
            }
            let base = args.base.as_ref().map(|b| b.base_harmonics()).transpose()?;
            let options = ForcingOptions::new(sampling);
            if args.own_input {
                if inputs {
                    return Err(Failure::new(
                        format!("'{name}' has one degree of freedom, where --own-input cannot be combined with --forcing or --base"),
                        "run its own input alone, or leave out --own-input",
                    ));
                }
                return Ok((sys.own_input_response(sampling)?, label));
            }
            match base {
                None if forces.is_empty() => s.free_response_on(sampling)?,
                None => s.harmonic_forcing_response_on(&forces, options)?,
                Some(base) if forces.is_empty() => s.base_displacing_response_on(&base, options)?,
                Some(base) => {
                    // Linear: the base acts through the spring and damper as c y' + k y,
                    // added to the forces; the base's own column is added after.
                    let (_, c, k) = s.canonical_coefficients()?.as_tuple();
                    forces.extend(base_forcing(c, k, &base));
                    let t = s.harmonic_forcing_response_on(&forces, options)?;
                    with_displacing_column(&t, &base, s.as_ref(), &coordinate)?
                }
            }
        }
        BuiltIn::ManyDoF(s) => {
            if !args.own_input && model.is_none() {
                s.clear_forcing();
            }
            let names = coordinates(s.as_ref());
            for input in &args.forcing {
                let coordinate = match (&input.coordinate, names.len()) {
                    (Some(c), _) => c.clone(),
                    (None, 1) => names[0].clone(),
                    (None, _) => {
                        return Err(Failure::new(
                            format!("'{name}' has {} coordinates, so --forcing must say which one it pushes", names.len()),
                            format!("write COORD:SPEC with COORD one of {}, for example --forcing '{}:sinusoid(amplitude=1, frequency=2)'", resonance::sym::names::list(&names), names[names.len() - 1]),
                        ))
                    }
                };
                s.add_forcing(&coordinate, input.spec.force())
                    .map_err(|e| Failure::from(e).todo(load::names_hint(name)))?;
            }
            match &args.base {
                Some(base) => {
                    let ground = GroundMotion::new(base.base_motion());
                    s.ground_excitation_response_on(&ground, sampling)?
                }
                None if args.own_input || own_forces || !args.forcing.is_empty() => {
                    s.forced_response_on(sampling)?
                }
                None => s.free_response_on(sampling)?,
            }
        }
        BuiltIn::NonLinear(s) => s.free_response_on(sampling)?,
    };
    Ok((trajectory, label))
}

/// The coordinate names of a system, in order.
fn coordinates(sys: &dyn System) -> Vec<String> {
    let p = sys.model().parameters();
    p.names(Group::Coordinate).map(str::to_string).collect()
}

/// Refuses a `COORD:` on a one-DoF system that is not its coordinate.
fn check_only_coordinate(input: &Input, coordinate: &str) -> Outcome {
    match &input.coordinate {
        Some(c) if c != coordinate => {
            let e = Error::unknown_name(c, "--forcing (the coordinate pushed)", [coordinate]);
            Err(Failure::from(e).todo(format!(
                "write {coordinate}:SPEC, or leave out the coordinate: the system has only one"
            )))
        }
        _ => Ok(()),
    }
}

/// `t` with the `displacing_function` column of the base motion `base` appended.
fn with_displacing_column(
    t: &Trajectory,
    base: &[Harmonic],
    sys: &dyn System,
    coordinate: &str,
) -> Outcome<Arc<Trajectory>> {
    let mut t = t.clone();
    let y: Vec<f64> = t
        .time()
        .iter()
        .map(|&time| base.iter().map(|h| h.value(time)).sum())
        .collect();
    let unit = sys.model().parameters().unit(coordinate)?;
    t.push_column(DISPLACING_COLUMN, unit.as_deref(), y)?;
    Ok(Arc::new(t))
}

/// Plots the time history: `--columns`, or the coordinates and the input columns.
fn plot(
    sys: &BuiltIn,
    name: &str,
    trajectory: &Trajectory,
    args: &SimulateArgs,
    what: &str,
    path: &Path,
) -> Outcome {
    let p = sys.as_system().model().parameters();
    let columns: Vec<&str> = if args.columns.is_empty() {
        let inputs = trajectory
            .column_names()
            .into_iter()
            .filter(|c| c.starts_with("forcing_function") || *c == DISPLACING_COLUMN);
        p.names(Group::Coordinate).chain(inputs).collect()
    } else {
        args.columns.iter().map(String::as_str).collect()
    };
    trajectory
        .time_history(&columns)?
        .title(format!("{name}: {what}"))
        .save(path)?;
    Ok(())
}
