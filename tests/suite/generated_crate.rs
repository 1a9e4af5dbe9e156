//! Generated crates (`resonance::model_file::generate_crate`): the double pendulum of
//! models/ written as a standalone crate, checked as text here, then built and tested by
//! Cargo with this test's target directory (so the registry dependencies, plotters and
//! nalgebra among them, are reused).
//!
//! The build compiles the resonance crates again (Cargo keys a path crate's build by its
//! path relative to the workspace root, so the workspace's own build cannot be shared):
//! about a minute on two cores, so it runs when `RESONANCE_GENERATED_CRATE=1` (CI sets
//! it) and is skipped with a message otherwise.

use std::path::{Path, PathBuf};
use std::process::Command;

use resonance::model_file::{generate_crate, CrateOptions, ModelFile, ResonanceDependency};
use resonance::Error;

fn double_pendulum() -> ModelFile {
    ModelFile::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/double-pendulum.toml"
    ))
    .unwrap()
}

/// A folder of this test's own under the target directory, emptied: the same place on
/// every run, so that a second build finds the first one's compiled files.
fn fresh(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn the_double_pendulum_crate_holds_plain_rust_of_its_equations() -> Result<(), Error> {
    let dir = fresh("generated-text");
    let generated = generate_crate(&double_pendulum(), &CrateOptions::default(), &dir)?;
    assert_eq!(generated.name, "double-pendulum");
    assert_eq!(generated.library, "double_pendulum");
    assert_eq!(generated.type_name, "DoublePendulum");
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).unwrap();
    let cargo = read("Cargo.toml");
    let core = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("resonance-core")
        .canonicalize()
        .unwrap();
    assert!(
        cargo.contains(&format!(
            "resonance-core = {{ path = {:?} }}",
            core.display().to_string()
        )),
        "{cargo}"
    );
    assert!(cargo.contains("\n[workspace]\n"), "{cargo}");
    assert!(
        cargo.contains("[profile.dev.package.\"*\"]\nopt-level = 2\n"),
        "{cargo}"
    );
    // resonance-core is the one dependency.
    let deps: Vec<&str> = cargo
        .split("[dependencies]")
        .nth(1)
        .unwrap()
        .split("\n[")
        .next()
        .unwrap()
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .collect();
    assert_eq!(
        deps,
        [format!(
            "resonance-core = {{ path = {:?} }}",
            core.display().to_string()
        )]
    );
    // Nothing symbolic at run time: the library names no expression, parser or program.
    let lib = read("src/lib.rs");
    for symbolic in [
        "resonance_sym",
        "Expr::",
        "Program",
        "Lagrange::",
        "Scope::",
        "model_file",
    ] {
        assert!(!lib.contains(symbolic), "src/lib.rs names {symbolic}");
    }
    let equations = read("src/equations.rs");
    assert!(equations
        .contains("pub fn rhs(p: &[f64; 5], _t: f64, q: &[f64; 2], u: &[f64; 2]) -> [f64; 4]"));
    assert!(equations.contains("pub const MEASUREMENTS: [&str; 2] = [\"x2\", \"y2\"];"));
    // The reference numbers carry 17 significant digits.
    let test = read("tests/generated.rs");
    assert!(
        test.contains("9.81000000000000050e0"),
        "g is written with 17 digits"
    );

    // A version dependency, and a second generation over the first.
    let options = CrateOptions {
        name: Some("my_pendulum".into()),
        dependency: ResonanceDependency::Version("0.1".into()),
        ..CrateOptions::default()
    };
    let again = generate_crate(&double_pendulum(), &options, &dir)?;
    assert_eq!(again.type_name, "MyPendulum");
    let cargo = read("Cargo.toml");
    assert!(cargo.contains("name = \"my_pendulum\"\n"), "{cargo}");
    assert!(cargo.contains("\nresonance-core = \"0.1\"\n"), "{cargo}");
    assert!(
        !cargo.contains("[profile.dev.package.resonance-core]"),
        "{cargo}"
    );
    Ok(())
}

#[test]
fn generation_errors_say_what_to_change() {
    let model = double_pendulum();
    let named = |name: &str| CrateOptions {
        name: Some(name.into()),
        ..CrateOptions::default()
    };
    let dir = fresh("generated-errors");
    let err = generate_crate(&model, &named("2-links"), &dir)
        .unwrap_err()
        .to_string();
    assert_eq!(err, "'2-links' cannot name the generated crate: a crate name starts with a letter; choose a name of ASCII letters, digits, '-' and '_' that starts with a letter, for example 'double-pendulum'");
    let err = generate_crate(&model, &named("resonance-core"), &dir)
        .unwrap_err()
        .to_string();
    assert!(err.contains("taken by the dependency"), "{err}");

    let elsewhere = CrateOptions {
        dependency: ResonanceDependency::Path(dir.clone()),
        ..CrateOptions::default()
    };
    let err = generate_crate(&model, &elsewhere, &dir)
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with(&format!(
            "the generated crate cannot depend on resonance-core at {}: that folder holds neither",
            dir.display()
        )),
        "{err}"
    );
    let version = CrateOptions {
        dependency: ResonanceDependency::Version("latest".into()),
        ..CrateOptions::default()
    };
    let err = generate_crate(&model, &version, &dir)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("version 'latest': that is not a Cargo version requirement"),
        "{err}"
    );

    // A folder with someone's files is not written over.
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    let err = generate_crate(&model, &CrateOptions::default(), &dir)
        .unwrap_err()
        .to_string();
    assert!(err.ends_with("it is not empty and holds no crate generated by resonance, so writing there could overwrite your files; give a new or empty folder"), "{err}");

    // Not an equilibrium: the derivation's message, with the point.
    let about = CrateOptions {
        about: vec![("q1".into(), 0.5)],
        ..CrateOptions::default()
    };
    let err = generate_crate(&model, &about, fresh("generated-errors-2"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("is not an equilibrium"), "{err}");
    let about = CrateOptions {
        about: vec![("q3".into(), 0.0)],
        ..CrateOptions::default()
    };
    let err = generate_crate(&model, &about, fresh("generated-errors-3"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("unknown name 'q3'") && err.contains("did you mean"),
        "{err}"
    );
}

/// The target directory this test was built in: the parent of `CARGO_TARGET_TMPDIR`.
fn target_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// Writes `model`'s crate into `name` under this test's folder, with the workspace's
/// Cargo.lock, as a crate of `edition` (generated crates are 2024; a student may move one
/// into a 2021 crate), and runs its `cargo test` with this test's target directory.
fn build_and_test(
    model: &ModelFile,
    options: &CrateOptions,
    name: &str,
    edition: &str,
) -> Result<(), Error> {
    let dir = fresh(name);
    generate_crate(model, options, &dir)?;
    let manifest = std::fs::read_to_string(dir.join("Cargo.toml")).unwrap();
    assert!(manifest.contains("\nedition = \"2024\"\n"), "{manifest}");
    std::fs::write(
        dir.join("Cargo.toml"),
        manifest.replace(
            "\nedition = \"2024\"\n",
            &format!("\nedition = \"{edition}\"\n"),
        ),
    )
    .unwrap();
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.lock"),
        dir.join("Cargo.lock"),
    )
    .unwrap();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(cargo)
        .args(["test", "--offline", "--color", "never"])
        .current_dir(&dir)
        .env("CARGO_TARGET_DIR", target_dir())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "cargo test in {} failed:\n{stderr}\n{stdout}",
        dir.display()
    );
    // Its profile names only packages it has.
    assert!(!stderr.contains("did not match any packages"), "{stderr}");
    // The registry dependencies were reused, not compiled again. (Those above a proc
    // macro whose parser the workspace's own proc macros build with more features, such
    // as differential-equations over syn 3 with clap_derive's "full", are built again.)
    for reused in ["plotters", "nalgebra", "rustfft"] {
        assert!(
            !stderr.contains(&format!("Compiling {reused} v")),
            "{reused} was compiled again:\n{stderr}"
        );
    }
    // Its three tests and its doc test ran and passed.
    assert!(stdout.contains("test result: ok. 3 passed"), "{stdout}");
    assert!(stdout.contains("test result: ok. 1 passed"), "{stdout}");
    Ok(())
}

#[test]
fn generated_crates_build_and_pass_their_tests() -> Result<(), Error> {
    if std::env::var_os("RESONANCE_GENERATED_CRATE").is_none() {
        eprintln!("skipped: building the generated crates takes about a minute; set RESONANCE_GENERATED_CRATE=1 to run it (CI does)");
        return Ok(());
    }
    build_and_test(
        &double_pendulum(),
        &CrateOptions::default(),
        "generated-double-pendulum",
        "2024",
    )?;
    // Damped and driven, with no measurements: the sprung pendulum of models/ without its
    // measurement, about its equilibrium theta = 0.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/sprung-pendulum.toml");
    let text = std::fs::read_to_string(path).unwrap();
    let text: String = text
        .lines()
        .filter(|l| !l.starts_with("measurements"))
        .map(|l| format!("{l}\n"))
        .collect();
    let driven = ModelFile::parse(&text, "driven-pendulum.toml")?;
    assert!(driven.measurements().is_empty() && !driven.forces().is_empty());
    let about = CrateOptions {
        name: Some("driven-pendulum".into()),
        about: vec![("theta".into(), 0.0)],
        ..CrateOptions::default()
    };
    build_and_test(&driven, &about, "generated-driven-pendulum", "2021")
}

/// benches/generated/ten_link.rs, which the emitted-code benchmark includes, is what the
/// emitter writes today for the 10-link pendulum (`RESONANCE_BLESS=1` rewrites it).
#[test]
fn the_benchmarks_ten_link_code_is_todays_emitter_output() -> Result<(), Error> {
    let model = ModelFile::parse(&resonance::model_file::n_link_pendulum(10)?, "10-link.toml")?;
    let code = model.rust_source(&resonance::model_file::DeriveOptions::default())?;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/generated/ten_link.rs");
    if std::env::var_os("RESONANCE_BLESS").is_some() {
        std::fs::write(&path, &code).unwrap();
    }
    let golden = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        golden == code,
        "{} differs from what RustSource emits now; if the change is intended, rewrite it with RESONANCE_BLESS=1 cargo test --test suite generated_crate",
        path.display()
    );
    Ok(())
}
