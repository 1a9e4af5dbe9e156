//! From the SYSTEM argument and its `--set`s to a system ready to run.

use resonance::systems::{self, BuiltIn};
use resonance::{Error, Group, System};

use crate::args::Assignment;
use crate::cli::SystemArgs;
use crate::failure::{Failure, Outcome};

/// The system SYSTEM names, with every `--set` applied in order.
pub fn system(args: &SystemArgs) -> Outcome<BuiltIn> {
    let mut sys = built_in(&args.system)?;
    for assignment in &args.sets {
        set(sys.as_system_mut(), assignment).map_err(|f| f.todo(names_hint(&args.system)))?;
    }
    Ok(sys)
}

/// What to run to see a system's names.
pub fn names_hint(system: &str) -> String {
    format!("run `resonance show {system}` to see its names and values")
}

/// The built-in system called `name`; a model file's path is refused for now, saying so.
fn built_in(name: &str) -> Outcome<BuiltIn> {
    if name.ends_with(".toml") {
        return Err(Failure::new(
            format!("'{name}' looks like a model file, but this build of resonance reads only the built-in systems"),
            "run `resonance list` for the built-in systems, or build the system in Rust (see the guide's first chapter)",
        ));
    }
    systems::by_name(name)
        .map_err(|e| Failure::from(e).todo("run `resonance list` to see every built-in system"))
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
