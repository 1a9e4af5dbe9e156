//! From the SYSTEM argument and its `--set`s to a system ready to run: a built-in system
//! by its registry name, or a model file (`*.toml`) as the nonlinear system its equations
//! of motion give.

use std::path::Path;

use resonance::linear::MultiDoFLinearSystem;
use resonance::model_file::{DeriveOptions, ModelFile};
use resonance::systems::{self, BuiltIn};
use resonance::{Error, Group, System};

use crate::args::Assignment;
use crate::cli::SystemArgs;
use crate::failure::{Failure, Outcome};

/// A system SYSTEM names, with its name for messages and titles.
pub struct Loaded {
    /// The system: a built-in, or a model file's derived (nonlinear) system.
    pub system: BuiltIn,
    /// The registry name, or the model file's `name`.
    pub name: String,
    /// The model file, with the `--set`s applied, when SYSTEM is one.
    pub model: Option<ModelFile>,
}

impl Loaded {
    /// A model file's linearization about its coordinates' values with every speed 0 (as
    /// `resonance derive` prints it), with its F(t) as forcing; `None` for a built-in.
    pub fn linear_model(&self) -> Outcome<Option<MultiDoFLinearSystem>> {
        let Some(model) = &self.model else {
            return Ok(None);
        };
        let linear = model
            .linear_system(&DeriveOptions::default())
            .map_err(|e| Failure::from(e).todo(format!(
                "give the coordinates an equilibrium with --set (`resonance derive {} --allow-non-equilibrium` shows the forces that remain there)",
                model.file()
            )))?;
        Ok(Some(linear))
    }

    /// The system to analyse as linear: a model file's [`linear_model`](Self::linear_model),
    /// a built-in as it is.
    pub fn linearized(self) -> Outcome<Loaded> {
        match self.linear_model()? {
            Some(linear) => Ok(Loaded {
                system: BuiltIn::ManyDoF(Box::new(linear)),
                ..self
            }),
            None => Ok(self),
        }
    }

    /// The operating point of [`linearized`](Self::linearized), `q = value` for each
    /// coordinate, for the notes that say what was linearized.
    pub fn operating_point(&self) -> String {
        let Some(model) = &self.model else {
            return String::new();
        };
        let at: Vec<String> = model
            .coordinates()
            .iter()
            .map(|q| format!("{} = {}", q.name, q.value))
            .collect();
        at.join(", ")
    }
}

/// The system SYSTEM names, with every `--set` applied in order.
pub fn system(args: &SystemArgs) -> Outcome<Loaded> {
    if is_model_file(&args.system) {
        return model_file(args);
    }
    let mut sys = systems::by_name(&args.system).map_err(|e| {
        Failure::from(e).todo("run `resonance list` to see every built-in system, or give the path of a model file (*.toml)")
    })?;
    for assignment in &args.sets {
        set(sys.as_system_mut(), assignment).map_err(|f| f.todo(names_hint(&args.system)))?;
    }
    Ok(Loaded {
        name: sys.name().to_string(),
        system: sys,
        model: None,
    })
}

/// Whether SYSTEM is the path of a model file rather than a registry name.
pub fn is_model_file(system: &str) -> bool {
    Path::new(system)
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("toml"))
}

/// A model file read (errors at file:line:column), its `--set`s applied through the file
/// (so an unknown name lists the file's names), and its derived system.
fn model_file(args: &SystemArgs) -> Outcome<Loaded> {
    let file = &args.system;
    let mut model = read(file)?;
    for Assignment { name, value } in &args.sets {
        model
            .set(name, *value)
            .map_err(|e| Failure::from(e).todo(names_hint(file)))?;
    }
    let system = model.system().map_err(|e| {
        Failure::from(e).todo(format!(
            "correct the model file {file} (the guide's chapter on model files gives the format)"
        ))
    })?;
    Ok(Loaded {
        name: model.name().to_string(),
        system: BuiltIn::NonLinear(Box::new(system)),
        model: Some(model),
    })
}

/// Reads a model file; a missing file or a format error says where and what to do.
pub fn read(file: &str) -> Outcome<ModelFile> {
    ModelFile::read(file).map_err(|e| {
        let todo = match e {
            Error::ModelFileRead { .. } => format!("check the path {file}, or run `resonance list` for the built-in systems"),
            _ => format!("correct the model file {file} at that place (the guide's chapter on model files gives the format)"),
        };
        Failure::from(e).todo(todo)
    })
}

/// What to run to see a system's names.
pub fn names_hint(system: &str) -> String {
    format!("run `resonance show {system}` to see its names and values")
}

/// Sets a constant, coordinate or speed through the library's setter for its group; a
/// name in none of them is refused with the settable names and the closest one.
pub fn set(sys: &mut dyn System, assignment: &Assignment) -> Outcome {
    let Assignment { name, value } = assignment;
    let p = sys.model().parameters();
    let result = match p.find(name) {
        Some((Group::Constant, _)) => sys.set_constant(name, *value),
        Some((Group::Coordinate, _)) => sys.set_coordinate(name, *value),
        Some((Group::Speed, _)) => sys.set_speed(name, *value),
        // The setter's own refusal says a measurement is computed, and from what.
        Some((Group::Measurement, _)) => sys.set_constant(name, *value),
        None => {
            let settable: Vec<&str> = [Group::Constant, Group::Coordinate, Group::Speed]
                .into_iter()
                .flat_map(|g| p.names(g))
                .collect();
            Err(Error::unknown_name(
                name,
                "--set (a constant, coordinate or speed)",
                settable,
            ))
        }
    };
    result.map_err(Failure::from)
}
