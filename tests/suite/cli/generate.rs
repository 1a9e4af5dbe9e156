//! `resonance generate MODEL.toml --out DIR [--name CRATE] [--resonance-path DIR |
//! --resonance-version V]`: the crate the library writes, its report, and the exit codes
//! (2 usage, 1 a model or generation error). Building the crate is the library test's
//! (tests/suite/generated_crate.rs).

use std::path::{Path, PathBuf};

use resonance::model_file::{generate_crate, CrateOptions, ModelFile, ResonanceDependency};

use super::{model_error, run_fails, run_ok};

fn model(name: &str) -> String {
    format!("{}/models/{name}.toml", env!("CARGO_MANIFEST_DIR"))
}

/// An empty folder of this test's own.
fn folder(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-generate-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn generate_writes_the_librarys_crate_and_says_what_to_run() {
    let out = folder("double");
    let (stdout, _) = run_ok(&[
        "generate",
        &model("double-pendulum"),
        "--out",
        out.to_str().unwrap(),
        "--name",
        "pendulum2",
    ]);
    assert!(stdout.starts_with(&format!("wrote the crate pendulum2 (the system Pendulum2) into {}:\n  Cargo.toml\n  src/lib.rs\n  src/equations.rs\n", out.display())), "{stdout}");
    assert!(
        stdout.trim_end().ends_with(&format!(
            "next: cd {} && cargo test && cargo run --example simulate",
            out.display()
        )),
        "{stdout}"
    );
    // The same files as the library writes.
    let library = folder("double-library");
    let options = CrateOptions {
        name: Some("pendulum2".into()),
        ..CrateOptions::default()
    };
    let written = generate_crate(
        &ModelFile::read(model("double-pendulum")).unwrap(),
        &options,
        &library,
    )
    .unwrap();
    for file in &written.files {
        let read = |dir: &Path| std::fs::read_to_string(dir.join(file)).unwrap();
        assert_eq!(read(&out), read(&library), "{}", file.display());
    }

    // A version dependency and --set: the defaults change, the dependency is the release.
    let out = folder("version");
    run_ok(&[
        "generate",
        &model("simple-pendulum"),
        "--out",
        out.to_str().unwrap(),
        "--resonance-version",
        "0.1",
        "--set",
        "l=2",
    ]);
    let cargo = std::fs::read_to_string(out.join("Cargo.toml")).unwrap();
    assert!(cargo.contains("\nresonance-core = \"0.1\"\n"), "{cargo}");
    let lib = std::fs::read_to_string(out.join("src/lib.rs")).unwrap();
    assert!(
        lib.contains("(\"l\", 2.00000000000000000e0, \"m\")"),
        "{lib}"
    );
    // A workspace folder is accepted for --resonance-path and means its resonance-core.
    let out = folder("path");
    run_ok(&[
        "generate",
        &model("simple-pendulum"),
        "--out",
        out.to_str().unwrap(),
        "--resonance-path",
        env!("CARGO_MANIFEST_DIR"),
    ]);
    let cargo = std::fs::read_to_string(out.join("Cargo.toml")).unwrap();
    let ResonanceDependency::Path(core) = ResonanceDependency::default() else {
        unreachable!()
    };
    let core = core.canonicalize().unwrap();
    assert!(
        cargo.contains(&format!(
            "resonance-core = {{ path = {:?} }}",
            core.display().to_string()
        )),
        "{cargo}"
    );
}

#[test]
fn generate_errors_have_their_exit_codes_and_advice() {
    let file = model("double-pendulum");
    let out = folder("errors");
    let dir = out.to_str().unwrap();
    // Usage errors: no --out, both dependencies, no model.
    run_fails(&["generate", &file], 2);
    run_fails(
        &[
            "generate",
            &file,
            "--out",
            dir,
            "--resonance-path",
            ".",
            "--resonance-version",
            "0.1",
        ],
        2,
    );
    run_fails(&["generate", "--out", dir], 2);
    // Model and generation errors.
    let stderr = model_error(
        &["generate", &file, "--out", dir, "--name", "2nd"],
        "cannot name the generated crate",
    );
    assert!(stderr.contains("give another --name"), "{stderr}");
    let stderr = model_error(
        &["generate", &file, "--out", dir, "--resonance-path", "/"],
        "cannot depend on resonance-core at /",
    );
    assert!(stderr.contains("--resonance-version"), "{stderr}");
    let stderr = model_error(
        &["generate", &file, "--out", dir, "--about", "q1=0.5"],
        "is not an equilibrium",
    );
    assert!(stderr.contains("--about NAME=VALUE"), "{stderr}");
    model_error(
        &["generate", &file, "--out", dir, "--about", "q3=0"],
        "unknown name 'q3'",
    );
    model_error(
        &["generate", &file, "--out", dir, "--set", "mass=2"],
        "unknown name 'mass'",
    );
    model_error(
        &["generate", "no-such.toml", "--out", dir],
        "could not read the model file",
    );
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("thesis.tex"), "mine").unwrap();
    let stderr = model_error(&["generate", &file, "--out", dir], "it is not empty");
    assert!(stderr.contains("new or empty folder"), "{stderr}");
    assert_eq!(
        std::fs::read_to_string(out.join("thesis.tex")).unwrap(),
        "mine"
    );
}
