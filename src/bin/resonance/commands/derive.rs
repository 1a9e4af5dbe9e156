//! `resonance derive`: a model file's equations of motion and their linearization, as
//! aligned text, JSON, textbook LaTeX (the library's `ModelFile::derive`) or Rust
//! (`ModelFile::rust_source`); or, with `--n-link N`, the model file of an n-link
//! pendulum to save and derive.

use resonance::model_file::{n_link_pendulum, DeriveOptions};
use resonance::sym::Textbook;
use resonance::Error;

use crate::args::Assignment;
use crate::cli::DeriveArgs;
use crate::failure::{Failure, Outcome};
use crate::{load, output};

/// Derives the model file (with its `--set`s, about `--about`) and prints the result.
pub fn run(args: &DeriveArgs) -> Outcome {
    if let Some(n) = args.n_link {
        return output::print(&n_link_pendulum(n)?);
    }
    // Required by clap unless --n-link is given.
    let file = args.model.as_deref().unwrap_or_default();
    let mut model = load::read(file)?;
    for Assignment { name, value } in &args.sets {
        model
            .set(name, *value)
            .map_err(|e| Failure::from(e).todo(load::names_hint(file)))?;
    }
    let options = DeriveOptions {
        about: args
            .about
            .iter()
            .map(|a| (a.name.clone(), a.value))
            .collect(),
        allow_non_equilibrium: args.allow_non_equilibrium,
    };
    if args.rust {
        let code = model
            .rust_source(&options)
            .map_err(|e| derive_failure(e, file))?;
        return output::print(&code);
    }
    let derivation = model
        .derive(&options)
        .map_err(|e| derive_failure(e, file))?;
    let text = if args.json {
        derivation.to_json()
    } else if args.latex {
        derivation.to_latex(Textbook {
            keep_speed_names: args.keep_speed_names,
        })
    } else {
        derivation.to_text()
    };
    output::print(&text)
}

/// A derivation's error with what to do: an equilibrium for `--about`, its names, or the
/// file's format. `generate` says the same.
pub fn derive_failure(e: Error, file: &str) -> Failure {
    let inner = match &e {
        Error::InModelFile { error, .. } => error.as_ref(),
        e => e,
    };
    let todo = match inner {
        Error::NotAnEquilibrium { .. } => "give an equilibrium with --about NAME=VALUE (or --set the coordinates), or add --allow-non-equilibrium to linearize there all the same".to_string(),
        Error::UnknownName { .. } => format!("--about takes the coordinates and speeds of {file}; {}", load::names_hint(file)),
        _ => format!("correct the model file {file} (the guide's chapter on model files gives the format)"),
    };
    Failure::from(e).todo(todo)
}
