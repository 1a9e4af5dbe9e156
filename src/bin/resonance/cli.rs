//! The command line as clap sees it: subcommands, flags and their help. Syntax is checked
//! here (a malformed `--set`, SPEC or frequency list is a usage error, exit code 2); what
//! the values mean for a system is checked by the subcommands against the library.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use crate::args::{Assignment, Frequencies};
use crate::spec::{Input, Spec};

/// List, inspect, simulate, plot and analyse the built-in vibrating systems of the course.
///
/// Every number is in SI units (s, m, rad, kg, N, rad/s); every table is CSV on stdout
/// unless a file is named. Exit codes: 0 success, 2 a usage error, 1 a model or numerical
/// error (the first line on stderr says what is wrong, the next what to do).
#[derive(Debug, Parser)]
#[command(
    name = "resonance",
    version,
    about = "List, inspect, simulate, plot and analyse the vibrating systems of the course",
    after_help = "Examples:\n  resonance list\n  resonance show mass-spring-damper --set damping=2\n  resonance simulate mass-spring-damper --set position=0.1 --duration 2 --csv x.csv\n  resonance simulate mass-spring-damper --forcing 'sinusoid(amplitude=1, frequency=8)'\n  resonance frequency-response mass-spring-damper --set damping=2 --plot frf.png\n  resonance modes four-story-building --json\n  resonance derive models/sprung-pendulum.toml --latex\n  resonance generate models/double-pendulum.toml --out double-pendulum\n  resonance simulate models/double-pendulum.toml --duration 5 --plot double.png\n  resonance tour --out target/tour"
)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the built-in systems: name, two spaces, what it is.
    List(ListArgs),
    /// Show a system's constants, coordinates, speeds and measurements with their units,
    /// and for a linear system its canonical M, C and K.
    Show(ShowArgs),
    /// Simulate a system: the free response, or forced by --forcing, --base or
    /// --own-input; CSV on stdout unless --csv, --plot or --animate names a file.
    Simulate(SimulateArgs),
    /// The steady-state amplitude and phase lag of a coordinate under a harmonic force,
    /// over a sweep of frequencies: CSV `frequency,amplitude,phase`.
    FrequencyResponse(FrequencyResponseArgs),
    /// All 2n eigenvalues of the state matrix with natural frequencies, damping ratios,
    /// mode shapes and the system's stability.
    Modes(ModesArgs),
    /// Derive a model file's equations of motion (mass matrix and forcing) and their
    /// linearization M, C, K, F(t) about the coordinates' values; as text, JSON or
    /// textbook LaTeX.
    Derive(DeriveArgs),
    /// Write a standalone Rust crate for a model file: its equations as plain Rust, the
    /// system type, an example that simulates and plots it and a test of the code.
    Generate(GenerateArgs),
    /// Draw every built-in system at an instructive moment of an instructive run, with
    /// its time history, and write an index.html showing them.
    Tour(TourArgs),
    /// Estimate the period, natural frequency and damping ratio of a measured free decay
    /// (a CSV time series) by a fit, the log decrement and the spectrum, with their
    /// uncertainties; or the half-power damping ratio of a measured frequency response.
    Fit(crate::commands::fit::FitArgs),
}

/// `resonance list`.
#[derive(Debug, Args)]
pub struct ListArgs {
    /// Print the names only, one a line (for scripts).
    #[arg(long)]
    pub names: bool,
}

/// The system and the values to change, shared by every subcommand that takes a system.
#[derive(Debug, Args)]
pub struct SystemArgs {
    /// A built-in system's name, as `resonance list` prints it (e.g. mass-spring-damper),
    /// or the path of a model file (e.g. models/simple-pendulum.toml).
    #[arg(value_name = "SYSTEM")]
    pub system: String,

    /// Change a constant, or the initial value of a coordinate or speed, before anything
    /// else (repeatable; `resonance show SYSTEM` lists the names).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = crate::args::assignment)]
    pub sets: Vec<Assignment>,
}

/// `resonance show`.
#[derive(Debug, Args)]
pub struct ShowArgs {
    #[command(flatten)]
    pub system: SystemArgs,

    /// Print JSON: {"name", "constants", "coordinates", "speeds", "measurements",
    /// "units", "canonical": {"M", "C", "K"} or null}, objects in the system's order.
    #[arg(long)]
    pub json: bool,
}

/// `resonance simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub system: SystemArgs,

    /// How long to simulate, in seconds.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 10.0,
        allow_negative_numbers = true
    )]
    pub duration: f64,

    /// When the run starts (the initial values hold then), in seconds.
    #[arg(
        long,
        value_name = "T0",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub initial_time: f64,

    /// Samples per second.
    #[arg(
        long,
        value_name = "HZ",
        default_value_t = 100.0,
        allow_negative_numbers = true
    )]
    pub sample_rate: f64,

    /// A force on a coordinate (repeatable): `sinusoid(amplitude=A, frequency=W)` is
    /// A cos(W t); `fourier(a0=A0, a=[A1,..], b=[B1,..], frequency=W)` is A0/2 + sum of
    /// An cos(n W t) + Bn sin(n W t); W in rad/s. Prefix `COORD:` on a system of several
    /// degrees of freedom.
    #[arg(long = "forcing", value_name = "[COORD:]SPEC", value_parser = crate::spec::input)]
    pub forcing: Vec<Input>,

    /// The motion of the base (base-excitation, four-story-building, ...), in the
    /// coordinate's unit: `sinusoid(amplitude=Y, frequency=W)` is Y sin(W t); a `fourier`
    /// SPEC as for --forcing.
    #[arg(long, value_name = "SPEC", value_parser = crate::spec::spec)]
    pub base: Option<Spec>,

    /// Apply the system's own built-in input (the automobile's steering).
    #[arg(long)]
    pub own_input: bool,

    /// Write the trajectory as CSV to this file, or `-` for stdout (the default when no
    /// other output is named): `time,` then the columns in the library's order.
    #[arg(long, value_name = "PATH|-")]
    pub csv: Option<PathBuf>,

    /// Plot the time history (.png or .svg): the coordinates and any input columns, or
    /// the columns named by --columns.
    #[arg(long, value_name = "PATH.png|PATH.svg")]
    pub plot: Option<PathBuf>,

    /// The columns --plot draws, comma-separated (e.g. position,velocity).
    #[arg(long, value_name = "COLUMNS", value_delimiter = ',', requires = "plot")]
    pub columns: Vec<String>,

    /// Animate the system's configuration drawing over the run (.gif, or .html for a
    /// self-contained player).
    #[arg(long, value_name = "PATH.gif|PATH.html")]
    pub animate: Option<PathBuf>,

    /// Frames per second of --animate.
    #[arg(long, value_name = "N", requires = "animate", default_value_t = 30)]
    pub fps: u32,

    /// A model file only: simulate its linearization about the coordinates' values (every
    /// speed 0), the M, C, K and F(t) `resonance derive` prints; the columns are the
    /// deviations from that point. --forcing then adds forces as on a linear system.
    #[arg(long)]
    pub linear: bool,
}

/// `resonance frequency-response`.
#[derive(Debug, Args)]
pub struct FrequencyResponseArgs {
    #[command(flatten)]
    pub system: SystemArgs,

    /// The amplitude of the force F cos(w t), in N (or N·m on an angle).
    #[arg(
        long,
        value_name = "F",
        default_value_t = 1.0,
        allow_negative_numbers = true
    )]
    pub amplitude: f64,

    /// The forcing frequencies in rad/s: a list `W1,W2,..` or `START:STOP:N` (N evenly
    /// spaced, both ends included). Default: 200 from 0 to 5 times the largest natural
    /// frequency.
    #[arg(long, value_name = "W1,W2,..|START:STOP:N", value_parser = crate::args::frequencies)]
    pub frequencies: Option<Frequencies>,

    /// The coordinate the force acts on (needed with several degrees of freedom).
    #[arg(long, value_name = "COORD", requires = "output")]
    pub input: Option<String>,

    /// The coordinate whose amplitude and phase are reported (needed with several
    /// degrees of freedom).
    #[arg(long, value_name = "COORD", requires = "input")]
    pub output: Option<String>,

    /// Write the CSV `frequency,amplitude,phase` (rad/s, the output's unit, lag in rad)
    /// to this file, or `-` for stdout (the default when --plot is not given).
    #[arg(long, value_name = "PATH|-")]
    pub csv: Option<PathBuf>,

    /// Plot amplitude and phase against frequency (.png or .svg).
    #[arg(long, value_name = "PATH.png|PATH.svg")]
    pub plot: Option<PathBuf>,
}

/// `resonance modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub system: SystemArgs,

    /// Print JSON: {"coordinates", "eigenvalues": [{"re", "im"}], "natural_frequencies",
    /// "damping_ratios", "mode_shapes": [[{"re", "im"}]], "stability"}.
    #[arg(long)]
    pub json: bool,
}

/// `resonance derive`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("format").args(["latex", "rust", "json"])))]
pub struct DeriveArgs {
    /// The model file (*.toml; the guide's chapter on model files gives the format).
    #[arg(value_name = "MODEL.toml", required_unless_present = "n_link")]
    pub model: Option<String>,

    /// Change a constant, or the value of a coordinate or speed, before deriving
    /// (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = crate::args::assignment)]
    pub sets: Vec<Assignment>,

    /// Linearize about this value of a coordinate or speed instead of the file's
    /// coordinates' values with every speed 0 (repeatable).
    #[arg(long = "about", value_name = "NAME=VALUE", value_parser = crate::args::assignment)]
    pub about: Vec<Assignment>,

    /// Linearize about a point that is not an equilibrium (the constant forces that
    /// remain there are left out of the linear system).
    #[arg(long)]
    pub allow_non_equilibrium: bool,

    /// Print textbook LaTeX: dotted coordinates for speeds, Greek symbols, subscripts.
    #[arg(long)]
    pub latex: bool,

    /// With --latex: write the speeds by their declared names instead of dotted
    /// coordinates.
    #[arg(long, requires = "latex")]
    pub keep_speed_names: bool,

    /// Print the equations as Rust: M, f, the state derivative, the Jacobians, the
    /// measurements and the linearization as plain functions (what `generate` writes
    /// into src/equations.rs).
    #[arg(long)]
    pub rust: bool,

    /// Print JSON: {"coordinates", "speeds", "mass_matrix": [[str]], "forcing": [str],
    /// "equilibrium", "linear": {"about", "M", "C", "K", "F"}}.
    #[arg(long)]
    pub json: bool,

    /// Print the model file of a pendulum of N equal links (1 to 20) instead, to save
    /// and derive: `resonance derive --n-link 3 > 3-link.toml`.
    #[arg(
        long,
        value_name = "N",
        conflicts_with_all = ["model", "sets", "about", "allow_non_equilibrium", "format"]
    )]
    pub n_link: Option<usize>,
}

/// `resonance generate`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("dependency").args(["resonance_path", "resonance_version"])))]
pub struct GenerateArgs {
    /// The model file (*.toml; the guide's chapter on model files gives the format).
    #[arg(value_name = "MODEL.toml")]
    pub model: String,

    /// The folder to write the crate into (created if missing; a folder holding anything
    /// but an earlier generated crate is refused).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,

    /// The crate's name (default: the model's name).
    #[arg(long, value_name = "CRATE")]
    pub name: Option<String>,

    /// Depend on the resonance-core in this folder (or in this resonance workspace);
    /// the default is the one this program was built from.
    #[arg(long, value_name = "DIR")]
    pub resonance_path: Option<PathBuf>,

    /// Depend on this release of resonance-core from crates.io instead (e.g. 0.1).
    #[arg(long, value_name = "V")]
    pub resonance_version: Option<String>,

    /// Change a constant's value, or a coordinate's or speed's initial value, in the
    /// crate's defaults (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = crate::args::assignment)]
    pub sets: Vec<Assignment>,

    /// Linearize about this value of a coordinate or speed instead of the file's
    /// coordinates' values with every speed 0 (repeatable; it must be an equilibrium).
    #[arg(long = "about", value_name = "NAME=VALUE", value_parser = crate::args::assignment)]
    pub about: Vec<Assignment>,
}

/// `resonance tour`.
#[derive(Debug, Args)]
pub struct TourArgs {
    /// The folder to write into (created if missing).
    #[arg(long, value_name = "DIR", default_value = "target/tour")]
    pub out: PathBuf,
}
