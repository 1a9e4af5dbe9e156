//! The instruction-count guard (docs/guide/12-benchmarks.md): the headline workloads,
//! each counted by callgrind, beside the counts blessed in `resonance-testing/counts.txt`.
//!
//! `scripts/counts` builds this and runs `counts check`; `scripts/counts --bless` writes
//! the counts file. Each workload's measured call runs inside its own `#[no_mangle]
//! #[inline(never)]` function, and callgrind collects only inside it
//! (`--collect-atstart=no --toggle-collect=<function>`), so the process's start, the
//! building of the system and any warm-up call are left out. The command-line `simulate`
//! is counted as a whole process, as a student runs it.
//!
//! ```text
//! counts list             the workloads
//! counts run NAME         one workload (what callgrind runs)
//! counts check [--bless]  count every workload, print the table, fail on a rise > 5 %
//! ```
//!
//! An example rather than a binary of its own: `cargo test --workspace` already builds
//! examples with the test profile's artifacts (dependencies optimized), so the guard adds
//! no build; and it is not a test target, so the test run does not execute it.

use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

use resonance_core::linear::{Cosine, LinearSystem, Receptance, SingleDoFLinear};
use resonance_core::nonlinear::{NonLinearSystem, SingleDoFNonLinearSystem, Solver};
use resonance_core::systems::{bicycle, four_story_building, nonlinear_clock_pendulum};
use resonance_core::System;
use resonance_sym::{Lagrange, Scope};
use resonance_testing::counts::{self, Counts, TOLERANCE};
use resonance_testing::{forced_building, n_link_pendulum, tutorial_msd};

/// The emitted 10-link pendulum (the file `emitted_rhs` benchmarks).
#[allow(dead_code, clippy::all)]
mod ten_link {
    include!("../../benches/generated/ten_link.rs");
}

/// The blessed counts.
const BLESSED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/counts.txt");

/// The counts file's header.
const HEADER: &str = "Instruction counts (callgrind Ir) of the headline workloads, test profile.
Written by `scripts/counts --bless`; a commit that re-blesses says why.
See docs/guide/12-benchmarks.md.";

/// The command-line run counted as a whole process.
const SIMULATE: [&str; 8] = [
    "simulate",
    "mass-spring-damper",
    "--set",
    "damping=2",
    "--set",
    "position=0.1",
    "--duration",
    "5",
];

/// A workload: its name (the counted function is `counts_<name>`) and what `run` does.
struct Workload {
    name: &'static str,
    run: fn(),
}

/// The workloads, in the table's order. `cli_simulate` has no function: the whole
/// `resonance` process is counted.
const WORKLOADS: &[Workload] = &[
    w("msd_free_10s", msd_free_10s),
    w("msd_free_1000s", msd_free_1000s),
    w("msd_sinusoidal_10s", msd_sinusoidal_10s),
    w("msd_sinusoidal_1000s", msd_sinusoidal_1000s),
    w("msd_frequency_response_1000", msd_frequency_response_1000),
    w("building_free_1000s", building_free_1000s),
    w("building_forced_1000s", building_forced_1000s),
    w("building_receptance_1000", building_receptance_1000),
    w("clock_10s", clock_10s),
    w("clock_1000s", clock_1000s),
    w("clock_friction_10s", clock_friction_10s),
    w("bicycle_modes", bicycle_modes),
    w("lagrange_5", lagrange_5),
    w("lagrange_20", lagrange_20),
    w("ten_link_rhs_1000", ten_link_rhs_1000),
    w("cli_simulate", || {}),
];

const fn w(name: &'static str, run: fn()) -> Workload {
    Workload { name, run }
}

// The workloads. Each builds its system, makes one warm-up call where a benchmark's
// iterations would repeat it, then makes the counted call.

/// The course tutorial's mass-spring-damper (c = 0.2 kg/s) released from 10 cm.
fn msd() -> resonance_core::linear::SingleDoFLinearSystem {
    let mut sys = tutorial_msd();
    sys.set_coordinate("position", 0.1).unwrap();
    sys
}

fn msd_free_10s() {
    let mut sys = msd();
    sys.free_response(10.0).unwrap();
    counts_msd_free_10s(&mut sys);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_msd_free_10s(sys: &mut resonance_core::linear::SingleDoFLinearSystem) {
    black_box(sys.free_response(black_box(10.0)).unwrap());
}

fn msd_free_1000s() {
    let mut sys = msd();
    sys.free_response(10.0).unwrap();
    counts_msd_free_1000s(&mut sys);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_msd_free_1000s(sys: &mut resonance_core::linear::SingleDoFLinearSystem) {
    black_box(sys.free_response(black_box(1000.0)).unwrap());
}

/// 10 N at 3 Hz, as the `forcing` benchmark.
const FORCE: Cosine = Cosine {
    amplitude: 10.0,
    frequency: 2.0 * std::f64::consts::PI * 3.0,
};

fn msd_sinusoidal_10s() {
    let mut sys = tutorial_msd();
    sys.sinusoidal_forcing_response(FORCE, 10.0).unwrap();
    counts_msd_sinusoidal_10s(&mut sys);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_msd_sinusoidal_10s(sys: &mut resonance_core::linear::SingleDoFLinearSystem) {
    black_box(
        sys.sinusoidal_forcing_response(black_box(FORCE), 10.0)
            .unwrap(),
    );
}

fn msd_sinusoidal_1000s() {
    let mut sys = tutorial_msd();
    sys.sinusoidal_forcing_response(FORCE, 10.0).unwrap();
    counts_msd_sinusoidal_1000s(&mut sys);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_msd_sinusoidal_1000s(sys: &mut resonance_core::linear::SingleDoFLinearSystem) {
    black_box(
        sys.sinusoidal_forcing_response(black_box(FORCE), 1000.0)
            .unwrap(),
    );
}

fn msd_frequency_response_1000() {
    let sys = tutorial_msd();
    let wn = sys.natural_frequency().unwrap();
    let w: Vec<f64> = (0..1000).map(|i| 5.0 * wn * i as f64 / 999.0).collect();
    sys.frequency_response(&w, 10.0).unwrap();
    counts_msd_frequency_response_1000(&sys, &w);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_msd_frequency_response_1000(
    sys: &resonance_core::linear::SingleDoFLinearSystem,
    w: &[f64],
) {
    black_box(sys.frequency_response(black_box(w), 10.0).unwrap());
}

fn building_free_1000s() {
    let mut sys = four_story_building();
    sys.free_response(10.0).unwrap();
    counts_building_free_1000s(&mut sys);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_building_free_1000s(sys: &mut resonance_core::linear::MultiDoFLinearSystem) {
    black_box(sys.free_response(black_box(1000.0)).unwrap());
}

fn building_forced_1000s() {
    let mut sys = forced_building();
    sys.forced_response(10.0).unwrap();
    counts_building_forced_1000s(&mut sys);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_building_forced_1000s(sys: &mut resonance_core::linear::MultiDoFLinearSystem) {
    black_box(sys.forced_response(black_box(1000.0)).unwrap());
}

fn building_receptance_1000() {
    let sys = four_story_building();
    let w: Vec<f64> = (0..1000).map(|i| 0.0015 + 0.003 * i as f64).collect();
    Receptance::of(&sys, &w).unwrap();
    counts_building_receptance_1000(&sys, &w);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_building_receptance_1000(sys: &resonance_core::linear::MultiDoFLinearSystem, w: &[f64]) {
    black_box(Receptance::of(sys, black_box(w)).unwrap());
}

/// The clock pendulum at 5 degrees with `mu`, DOP853 at rtol 1e-8 (the `nonlinear`
/// benchmark's).
fn clock(mu: f64) -> SingleDoFNonLinearSystem {
    let mut sys = nonlinear_clock_pendulum();
    sys.set_coordinate("angle", 5.0_f64.to_radians()).unwrap();
    sys.set_constant("coeff_of_friction", mu).unwrap();
    sys.set_solver(Solver::default().tolerances(1e-8, 1e-10))
        .unwrap();
    sys.free_response(10.0).unwrap();
    sys
}

fn clock_10s() {
    counts_clock_10s(&mut clock(0.0));
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_clock_10s(sys: &mut SingleDoFNonLinearSystem) {
    black_box(sys.free_response(black_box(10.0)).unwrap());
}

fn clock_1000s() {
    counts_clock_1000s(&mut clock(0.0));
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_clock_1000s(sys: &mut SingleDoFNonLinearSystem) {
    black_box(sys.free_response(black_box(1000.0)).unwrap());
}

fn clock_friction_10s() {
    counts_clock_friction_10s(&mut clock(0.1));
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_clock_friction_10s(sys: &mut SingleDoFNonLinearSystem) {
    black_box(sys.free_response(black_box(10.0)).unwrap());
}

fn bicycle_modes() {
    let mut sys = bicycle();
    sys.set_constant("v", 5.0).unwrap();
    sys.damped_modes().unwrap();
    counts_bicycle_modes(&sys);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_bicycle_modes(sys: &resonance_core::linear::MultiDoFLinearSystem) {
    black_box(sys.damped_modes().unwrap());
}

fn lagrange_5() {
    let (s, t, v) = n_link_pendulum(5);
    counts_lagrange_5(&s, &t, &v);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_lagrange_5(s: &Scope, t: &str, v: &str) {
    derive_and_linearize(s, t, v);
}

fn lagrange_20() {
    let (s, t, v) = n_link_pendulum(20);
    counts_lagrange_20(&s, &t, &v);
}

#[unsafe(no_mangle)]
#[inline(never)]
fn counts_lagrange_20(s: &Scope, t: &str, v: &str) {
    derive_and_linearize(s, t, v);
}

/// Lagrange's method: parse the energies, derive M(q) q'' = f, linearize about q = 0.
fn derive_and_linearize(s: &Scope, t: &str, v: &str) {
    let mut lm = Lagrange::new(s).unwrap();
    lm.kinetic_energy(t).unwrap().potential_energy(v).unwrap();
    let eom = lm.equations_of_motion().unwrap();
    black_box(eom.linearize(&[]).unwrap());
}

fn ten_link_rhs_1000() {
    let p: [f64; 21] = std::array::from_fn(|i| if i == 20 { 9.81 } else { 1.0 });
    let q: [f64; 10] = std::array::from_fn(|i| 0.5 - 0.1 * i as f64);
    let u: [f64; 10] = std::array::from_fn(|i| 0.3 * (i as f64).sin());
    counts_ten_link_rhs_1000(&p, &q, &u);
}

/// A thousand evaluations of the emitted right-hand side (M and f, M v' = f solved).
#[unsafe(no_mangle)]
#[inline(never)]
fn counts_ten_link_rhs_1000(p: &[f64; 21], q: &[f64; 10], u: &[f64; 10]) {
    for _ in 0..1000 {
        black_box(ten_link::rhs(black_box(p), 0.0, black_box(q), u));
    }
}

/// Why a check could not produce its table.
#[derive(Debug)]
enum Failure {
    Usage(String),
    Io(PathBuf, std::io::Error),
    Counts(PathBuf, counts::CountsError),
    Valgrind { workload: String, detail: String },
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::Usage(m) => write!(f, "{m}\nusage: counts list | run NAME | check [--bless]"),
            Failure::Io(p, e) => write!(f, "{}: {e}", p.display()),
            Failure::Counts(p, e) => write!(f, "{}: {e}", p.display()),
            Failure::Valgrind { workload, detail } => {
                write!(f, "callgrind could not count {workload}: {detail}")
            }
        }
    }
}

/// Counts one workload under callgrind; its output file is kept in `dir` for
/// `callgrind_annotate`.
fn measure(exe: &Path, cli: &Path, dir: &Path, name: &str) -> Result<u64, Failure> {
    let out = dir.join(format!("{name}.callgrind"));
    let mut cmd = Command::new("valgrind");
    cmd.args(["--tool=callgrind", "--quiet"])
        .arg(format!("--callgrind-out-file={}", out.display()));
    if name == "cli_simulate" {
        cmd.arg(cli).args(SIMULATE);
    } else {
        cmd.args([
            "--collect-atstart=no",
            &format!("--toggle-collect=counts_{name}"),
        ])
        .arg(exe)
        .args(["run", name]);
    }
    let failed = |detail: String| Failure::Valgrind {
        workload: name.to_string(),
        detail,
    };
    let output = cmd
        .stdout(Stdio::null())
        .output()
        .map_err(|e| failed(format!("valgrind did not start ({e}); is it installed?")))?;
    if !output.status.success() {
        let stderr = String::from_utf8_lossy(&output.stderr);
        return Err(failed(format!("{}\n{stderr}", output.status)));
    }
    let text = std::fs::read_to_string(&out).map_err(|e| Failure::Io(out.clone(), e))?;
    let total = counts::callgrind_total(&text).map_err(|e| Failure::Counts(out.clone(), e))?;
    if total == 0 {
        return Err(failed(format!(
            "nothing collected: is counts_{name} still a symbol of the binary?"
        )));
    }
    Ok(total)
}

/// Counts every workload, as many at a time as there are cores, the largest blessed
/// first so that the longest run does not start last.
fn measure_all(exe: &Path, cli: &Path, dir: &Path, blessed: &Counts) -> Result<Counts, Failure> {
    let jobs = std::thread::available_parallelism().map_or(2, |n| n.get());
    let size = |w: &Workload| blessed.iter().find(|(n, _)| n == w.name).map(|(_, c)| *c);
    let mut order: Vec<usize> = (0..WORKLOADS.len()).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(size(&WORKLOADS[i])));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<Result<u64, Failure>> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..jobs)
            .map(|_| {
                s.spawn(|| {
                    let mut done = Vec::new();
                    loop {
                        let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(&i) = order.get(k) else {
                            return done;
                        };
                        done.push((i, measure(exe, cli, dir, WORKLOADS[i].name)));
                    }
                })
            })
            .collect();
        let mut all: Vec<(usize, Result<u64, Failure>)> = workers
            .into_iter()
            .flat_map(|h| h.join().expect("a measuring thread panicked"))
            .collect();
        all.sort_by_key(|(i, _)| *i);
        all.into_iter().map(|(_, r)| r).collect()
    });
    WORKLOADS
        .iter()
        .zip(results)
        .map(|(w, r)| r.map(|c| (w.name.to_string(), c)))
        .collect()
}

fn check(bless: bool) -> Result<bool, Failure> {
    let exe = std::env::current_exe().map_err(|e| Failure::Io("counts".into(), e))?;
    // target/<profile>/examples/counts: the CLI is target/<profile>/resonance, the
    // callgrind files go to target/counts.
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .unwrap_or(Path::new("."));
    let cli = profile_dir.join("resonance");
    let dir = profile_dir
        .parent()
        .unwrap_or(Path::new("."))
        .join("counts");
    std::fs::create_dir_all(&dir).map_err(|e| Failure::Io(dir.clone(), e))?;
    if !cli.exists() {
        return Err(Failure::Usage(format!(
            "{} is missing: build it with `cargo build --bin resonance`",
            cli.display()
        )));
    }
    let blessed_path = PathBuf::from(BLESSED);
    let blessed = match std::fs::read_to_string(&blessed_path) {
        Ok(text) => counts::parse(&text).map_err(|e| Failure::Counts(blessed_path.clone(), e))?,
        Err(e) if bless && e.kind() == std::io::ErrorKind::NotFound => Vec::new(),
        Err(e) => return Err(Failure::Io(blessed_path, e)),
    };
    let measured = measure_all(&exe, &cli, &dir, &blessed)?;
    let rows = counts::compare(&blessed, &measured, TOLERANCE);
    print!("{}", counts::table(&rows, TOLERANCE));
    if bless {
        std::fs::write(&blessed_path, counts::write(HEADER, &measured))
            .map_err(|e| Failure::Io(blessed_path.clone(), e))?;
        println!(
            "blessed {} counts in {}; say why in the commit message",
            measured.len(),
            blessed_path.display()
        );
        return Ok(true);
    }
    let failed = counts::fails(&rows);
    if failed {
        println!(
            "instruction counts rose more than {TOLERANCE} % (or the workloads changed); find \
             the cause (callgrind_annotate {}/NAME.callgrind), or re-bless with \
             `scripts/counts --bless` and say why in the commit message",
            dir.display()
        );
    } else {
        println!(
            "instruction counts within +{TOLERANCE} % of {}",
            blessed_path.display()
        );
    }
    Ok(!failed)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let result = match args.as_slice() {
        ["list"] => {
            for w in WORKLOADS {
                println!("{}", w.name);
            }
            Ok(true)
        }
        ["run", name] => match WORKLOADS.iter().find(|w| w.name == *name) {
            Some(w) => {
                (w.run)();
                Ok(true)
            }
            None => Err(Failure::Usage(format!("no workload named {name}"))),
        },
        ["check"] => check(false),
        ["check", "--bless"] => check(true),
        _ => Err(Failure::Usage(format!("unknown arguments {args:?}"))),
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("counts: {e}");
            ExitCode::from(2)
        }
    }
}
