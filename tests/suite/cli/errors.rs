//! Every way a run can be refused: usage errors exit with 2 (clap's), model and
//! numerical errors with 1, each with a first line saying what is wrong and a second
//! saying what to do; and a closed pipe is not an error.

use std::io::{BufRead, BufReader};
use std::process::Stdio;

use super::{model_error, run_fails, temp};

#[test]
fn usage_errors_exit_with_2() {
    run_fails(&[], 2);
    run_fails(&["simulat", "mass-spring-damper"], 2);
    run_fails(&["simulate"], 2);
    run_fails(&["simulate", "mass-spring-damper", "--duraton", "2"], 2);
    let e = run_fails(&["simulate", "mass-spring-damper", "--set", "damping"], 2);
    assert!(e.contains("expected NAME=VALUE"), "{e}");
    let e = run_fails(
        &["simulate", "mass-spring-damper", "--set", "damping=lots"],
        2,
    );
    assert!(e.contains("'lots' is not a number"), "{e}");
    let e = run_fails(
        &[
            "simulate",
            "mass-spring-damper",
            "--forcing",
            "sinusoid(amplitde=1, frequency=2)",
        ],
        2,
    );
    assert!(
        e.contains("unknown key 'amplitde' in sinusoid(...) (did you mean 'amplitude'?); the keys of sinusoid are: amplitude, frequency"),
        "{e}"
    );
    let e = run_fails(
        &[
            "simulate",
            "mass-spring-damper",
            "--base",
            "cosine(amplitude=1)",
        ],
        2,
    );
    assert!(e.contains("unknown input kind 'cosine'"), "{e}");
    let e = run_fails(
        &[
            "frequency-response",
            "mass-spring-damper",
            "--frequencies",
            "0:10",
        ],
        2,
    );
    assert!(e.contains("START:STOP:N"), "{e}");
    run_fails(
        &["frequency-response", "four-story-building", "--input", "x1"],
        2,
    );
    run_fails(&["simulate", "mass-spring-damper", "--fps", "10"], 2);
    run_fails(
        &["simulate", "mass-spring-damper", "--columns", "position"],
        2,
    );
}

#[test]
fn unknown_systems_and_names_suggest_the_closest() {
    let e = model_error(
        &["show", "mass-sprung-damper"],
        "did you mean 'mass-spring-damper'?",
    );
    assert!(e.contains("resonance list"), "{e}");
    model_error(&["show", "my_model.toml"], "model file");
    let e = model_error(
        &["simulate", "mass-spring-damper", "--set", "dampng=2"],
        "unknown name 'dampng' in --set (a constant, coordinate or speed) (did you mean 'damping'?); the system has: mass, damping, stiffness, position, velocity",
    );
    assert!(e.contains("resonance show mass-spring-damper"), "{e}");
    model_error(
        &[
            "show",
            "clock-pendulum-nonlinear",
            "--set",
            "total_energy=1",
        ],
        "'total_energy' is a measurement",
    );
    model_error(
        &["show", "mass-spring-damper", "--set", "mass=inf"],
        "finite",
    );
    model_error(&["show", "mass-spring-damper", "--set", "mass=0"], "mass");
}

#[test]
fn simulation_mistakes_are_model_errors() {
    let msd = ["simulate", "mass-spring-damper"];
    let with = |extra: &[&'static str]| [&msd[..], extra].concat();
    model_error(&with(&["--duration", "-1"]), "--duration is -1 s");
    model_error(&with(&["--sample-rate", "0"]), "sample rate");
    model_error(
        &with(&["--base", "sinusoid(amplitude=1, frequency=2)"]),
        "'mass-spring-damper' has no moving base for --base to move (only base-excitation, quarter-car, four-story-building have one)",
    );
    model_error(&with(&["--own-input"]), "has no input of its own");
    model_error(
        &with(&["--forcing", "x1:sinusoid(amplitude=1, frequency=2)"]),
        "unknown name 'x1' in --forcing",
    );
    model_error(
        &with(&["--forcing", "fourier(a0=0, a=[1, 2], b=[1], frequency=2)"]),
        "Fourier series",
    );
    model_error(
        &with(&["--forcing", "sinusoid(amplitude=1, frequency=-2)"]),
        "-2",
    );
    let e = model_error(
        &[
            "simulate",
            "four-story-building",
            "--forcing",
            "sinusoid(amplitude=1, frequency=2)",
        ],
        "'four-story-building' has 4 coordinates, so --forcing must say which one it pushes",
    );
    assert!(e.contains("COORD one of x1, x2, x3, x4"), "{e}");
    model_error(
        &[
            "simulate",
            "four-story-building",
            "--forcing",
            "x9:sinusoid(amplitude=1, frequency=2)",
        ],
        "'x9'",
    );
    model_error(
        &[
            "simulate",
            "clock-pendulum-nonlinear",
            "--forcing",
            "sinusoid(amplitude=1, frequency=2)",
        ],
        "nonlinear",
    );
    model_error(&with(&["--plot", "x.jpg"]), ".png");
    model_error(&with(&["--animate", "x.mp4", "--duration", "0.1"]), "x.mp4");
    model_error(
        &[
            "simulate",
            "bicycle",
            "--animate",
            "b.gif",
            "--fps",
            "0",
            "--duration",
            "0.1",
        ],
        "0",
    );
    let picture = temp("c.png");
    let picture = picture.to_str().unwrap();
    model_error(
        &[&msd[..], &["--plot", picture, "--columns", "positon"]].concat(),
        "did you mean 'position'?",
    );
    let missing = temp("no-such-folder").join("x.csv");
    let missing = missing.to_str().unwrap();
    model_error(&[&msd[..], &["--csv", missing]].concat(), "could not write");
}

#[test]
fn frequency_response_and_modes_mistakes_are_model_errors() {
    model_error(
        &["frequency-response", "clock-pendulum-nonlinear"],
        "nonlinear, and a frequency response needs a linear system",
    );
    let e = model_error(
        &["frequency-response", "four-story-building"],
        "'four-story-building' has 4 coordinates",
    );
    assert!(e.contains("--input COORD --output COORD"), "{e}");
    model_error(
        &[
            "frequency-response",
            "four-story-building",
            "--input",
            "x1",
            "--output",
            "x5",
        ],
        "'x5'",
    );
    model_error(
        &[
            "frequency-response",
            "mass-spring-damper",
            "--input",
            "x",
            "--output",
            "position",
        ],
        "unknown name 'x' in --input",
    );
    model_error(
        &[
            "frequency-response",
            "mass-spring-damper",
            "--frequencies",
            "1,-2",
        ],
        "the frequency at position 2 is -2 rad/s",
    );
    model_error(
        &[
            "frequency-response",
            "mass-spring-damper",
            "--set",
            "stiffness=0",
        ],
        "no positive natural frequency",
    );
    model_error(
        &[
            "frequency-response",
            "mass-spring-damper",
            "--set",
            "damping=-1",
            "--frequencies",
            "1",
        ],
        "unstable",
    );
    model_error(&["modes", "mass-spring-damper", "--set", "mass=-1"], "mass");
}

#[test]
fn a_closed_pipe_ends_the_run_quietly() {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_resonance"))
        .args(["simulate", "four-story-building", "--duration", "200"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.starts_with("time,x1"));
    // The reader is dropped here, as `| head -1` closes the pipe.
    let output = child.wait_with_output().unwrap();
    assert_eq!(output.status.code(), Some(0));
    assert!(
        output.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}
