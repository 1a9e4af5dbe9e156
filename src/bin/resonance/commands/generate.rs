//! `resonance generate`: a standalone crate for a model file (the library's
//! `model_file::generate_crate`), and what to run in it next.

use std::fmt::Write as _;

use resonance::model_file::{generate_crate, CrateOptions, ResonanceDependency};
use resonance::Error;

use crate::args::Assignment;
use crate::cli::GenerateArgs;
use crate::commands::derive::derive_failure;
use crate::failure::{Failure, Outcome};
use crate::{load, output};

/// Writes the crate and prints its files and the commands that build, test and run it.
pub fn run(args: &GenerateArgs) -> Outcome {
    let file = args.model.as_str();
    let mut model = load::read(file)?;
    for Assignment { name, value } in &args.sets {
        model
            .set(name, *value)
            .map_err(|e| Failure::from(e).todo(load::names_hint(file)))?;
    }
    let dependency = match (&args.resonance_path, &args.resonance_version) {
        (_, Some(version)) => ResonanceDependency::Version(version.clone()),
        (Some(path), None) => ResonanceDependency::Path(path.clone()),
        (None, None) => ResonanceDependency::default(),
    };
    let options = CrateOptions {
        name: args.name.clone(),
        dependency,
        about: args
            .about
            .iter()
            .map(|a| (a.name.clone(), a.value))
            .collect(),
    };
    let generated = generate_crate(&model, &options, &args.out).map_err(|e| failure(e, file))?;
    let mut text = format!(
        "wrote the crate {} (the system {}) into {}:\n",
        generated.name,
        generated.type_name,
        generated.dir.display()
    );
    for f in &generated.files {
        let _ = writeln!(text, "  {}", f.display());
    }
    let _ = write!(
        text,
        "next: cd {} && cargo test && cargo run --example simulate",
        generated.dir.display()
    );
    output::print(&text)
}

/// The library's error with what to do about it on this command line.
fn failure(e: Error, file: &str) -> Failure {
    let inner = match &e {
        Error::InModelFile { error, .. } => error.as_ref(),
        e => e,
    };
    let todo = match inner {
        Error::CrateName { .. } => "give another --name".to_string(),
        Error::CrateFolder { .. } => "give --out a new or empty folder (or one an earlier `resonance generate` wrote)".to_string(),
        Error::CoreDependency { .. } => "give --resonance-path the folder of resonance-core or of the resonance workspace, or --resonance-version a release such as 0.1".to_string(),
        Error::Io { .. } => "check that the --out folder can be written".to_string(),
        Error::NotAnEquilibrium { .. } => "the crate's linear_system starts from an equilibrium: give one with --about NAME=VALUE (or --set the coordinates); `resonance derive --allow-non-equilibrium` shows the forces that remain".to_string(),
        _ => return derive_failure(e, file),
    };
    Failure::from(e).todo(todo)
}
