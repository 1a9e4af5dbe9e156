//! `resonance`: the command-line tool. List, inspect, simulate, plot, animate and analyse
//! every built-in system, and derive and run model files, without writing Rust; the
//! interface (subcommands, flags, CSV columns, JSON keys, exit codes) is a contract that
//! scripts rely on.
//!
//! - `cli`: the clap definitions and help; `args` and `spec`: the value syntaxes
//!   (`NAME=VALUE`, frequency lists, input SPECs).
//! - `load`: SYSTEM (a registry name or a model file) and its `--set`s to a ready
//!   system; `commands/`: one module per subcommand; `animate`: the configuration
//!   animations.
//! - `output`: CSV, text and the progress spinner; `failure`: what an error prints.
//!
//! Exit codes: 0 success, 2 a usage error (clap's), 1 a model or numerical error.

mod animate;
mod args;
mod cli;
mod commands;
mod failure;
mod load;
mod output;
mod spec;

use std::process::ExitCode;

use clap::Parser;

use cli::{Cli, Command};

/// Where to look when a library message is all there is to say: the flags and the
/// system's names and values.
fn advice(command: &Command) -> String {
    let (name, system) = match command {
        Command::List(_) => return "run `resonance list --help` for its flags".to_string(),
        Command::Tour(_) => {
            return "the tour runs the built-in systems at their defaults, so this is a bug in resonance: please report it with this message".to_string()
        }
        Command::Fit(_) => {
            return "run `resonance fit --help` for the flags, and look at the record with --plot".to_string()
        }
        Command::Show(a) => ("show", &a.system),
        Command::Simulate(a) => ("simulate", &a.system),
        Command::FrequencyResponse(a) => ("frequency-response", &a.system),
        Command::Modes(a) => ("modes", &a.system),
        Command::Generate(a) => {
            return format!("run `resonance show {}` for its names and values and `resonance generate --help` for the flags", a.model)
        }
        Command::Derive(a) => {
            return match &a.model {
                Some(model) => format!("run `resonance show {model}` for its names and values and `resonance derive --help` for the flags"),
                None => "run `resonance derive --help` for the flags".to_string(),
            }
        }
    };
    let changed = if system.sets.is_empty() {
        ""
    } else {
        ", and change the values given with --set"
    };
    format!(
        "run `resonance show {}` for its names and values and `resonance {name} --help` for the flags{changed}",
        system.system
    )
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let outcome = match &cli.command {
        Command::List(args) => commands::list::run(args),
        Command::Show(args) => commands::show::run(args),
        Command::Simulate(args) => commands::simulate::run(args),
        Command::FrequencyResponse(args) => commands::frequency_response::run(args),
        Command::Modes(args) => commands::modes::run(args),
        Command::Derive(args) => commands::derive::run(args),
        Command::Generate(args) => commands::generate::run(args),
        Command::Tour(args) => commands::tour::run(args),
        Command::Fit(args) => commands::fit::run(args),
    }
    .map_err(|failure| failure.or_todo(|| advice(&cli.command)));
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        // The reader of stdout (`| head`) has all it wanted.
        Err(failure) if failure.is_broken_pipe() => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("{failure}");
            ExitCode::FAILURE
        }
    }
}
