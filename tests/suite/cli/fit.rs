//! `resonance fit`: the JSON against the library's `analyse` on the same file, the text,
//! a frequency-response record's half-power ζ against the closed form, the plot, and the
//! refusals with their flags.

use resonance::measured::{analyse, read_csv, DecayEstimate, Noise, Preparation};
use serde_json::Value;

use super::{model_error, run_fails, run_ok};

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/data/pendulum_decay.csv");

fn check(json: &Value, e: &resonance::Result<DecayEstimate>) {
    match e {
        Err(_) => assert!(json["refused"].is_string(), "{json}"),
        Ok(d) => {
            assert_eq!(json["damped_period"].as_f64(), Some(d.damped_period));
            assert_eq!(
                json["damped_period_sigma"].as_f64(),
                Some(d.damped_period_sigma)
            );
            assert_eq!(
                json["natural_frequency"].as_f64(),
                Some(d.natural_frequency)
            );
            assert_eq!(
                json["natural_frequency_sigma"].as_f64(),
                Some(d.natural_frequency_sigma)
            );
            assert_eq!(
                json["natural_frequency_hz"].as_f64(),
                Some(d.natural_frequency_hz())
            );
            assert_eq!(
                json["natural_frequency_hz_sigma"].as_f64(),
                Some(d.natural_frequency_hz_sigma())
            );
            assert_eq!(json["damping_ratio"].as_f64(), d.damping_ratio);
            assert_eq!(json["damping_ratio_sigma"].as_f64(), d.damping_ratio_sigma);
            assert_eq!(
                json["warnings"].as_array().map(Vec::len),
                Some(d.warnings.len())
            );
        }
    }
}

#[test]
fn json_is_the_librarys_analysis() {
    let (stdout, _) = run_ok(&["fit", DATA, "--json"]);
    let json: Value = serde_json::from_str(&stdout).unwrap();
    let keys: Vec<&str> = json
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(
        keys[..6],
        [
            "column",
            "samples",
            "offset",
            "fit",
            "log_decrement",
            "spectrum"
        ]
    );
    let data = read_csv(DATA).unwrap();
    let a = analyse(
        data.time(),
        data.column("angle").unwrap(),
        &Preparation::default(),
    )
    .unwrap();
    assert_eq!(json["column"], "angle");
    assert_eq!(json["samples"].as_u64(), Some(501));
    assert_eq!(json["offset"].as_f64(), Some(a.record.offset));
    check(&json["fit"], &a.fit);
    check(&json["log_decrement"], &a.log_decrement);
    check(&json["spectrum"], &a.spectrum);
    // The file: ζ = 0.03, ωn = 2π 0.8 rad/s, within 3σ by the fit and the log decrement.
    for key in ["fit", "log_decrement"] {
        let z = json[key]["damping_ratio"].as_f64().unwrap();
        let s = json[key]["damping_ratio_sigma"].as_f64().unwrap();
        assert!((z - 0.03).abs() < 3.0 * s, "{key}: {z} ± {s}");
        let w = json[key]["natural_frequency"].as_f64().unwrap();
        let s = json[key]["natural_frequency_sigma"].as_f64().unwrap();
        assert!(
            (w - 1.6 * std::f64::consts::PI).abs() < 3.0 * s,
            "{key}: {w} ± {s}"
        );
    }
    // 10 s at ζ ωn = 0.15 1/s decays to 22 %: the spectrum cannot measure ζ, and says so.
    assert!(json["spectrum"]["damping_ratio"].is_null());
    assert_eq!(json["spectrum"]["warnings"].as_array().unwrap().len(), 1);
}

#[test]
fn text_and_plot() {
    let png = std::env::temp_dir().join("resonance-cli-fit.png");
    let (stdout, _) = run_ok(&["fit", DATA, "--plot", png.to_str().unwrap()]);
    assert!(
        stdout.contains("column 'angle': 501 samples from 0 s to 10 s"),
        "{stdout}"
    );
    for row in ["fit ", "log decrement ", "spectrum ", "crossings "] {
        assert!(
            stdout.lines().any(|l| l.starts_with(row)),
            "{row}: {stdout}"
        );
    }
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
}

/// A noisy record with another time column, a start time other than 0 and two columns.
#[test]
fn noisy_record_with_named_columns() {
    let (wn, zeta) = (12.0, 0.03f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let dt = 2.0 * std::f64::consts::PI / wd / 20.0;
    let t: Vec<f64> = (0..400).map(|i| 3.0 + i as f64 * dt).collect();
    let mut x: Vec<f64> = t
        .iter()
        .map(|t| 0.1 + (-zeta * wn * (t - 3.0)).exp() * (wd * (t - 3.0)).cos())
        .collect();
    Noise::seeded(2).add_gaussian(&mut x, 0.05).unwrap();
    let mut csv = String::from("t [s],x [m],other\n");
    for (t, x) in t.iter().zip(&x) {
        csv += &format!("{t},{x},1\n");
    }
    let path = std::env::temp_dir().join("resonance-cli-fit-noisy.csv");
    std::fs::write(&path, csv).unwrap();
    let p = path.to_str().unwrap();
    model_error(&["fit", p, "--column", "x"], "has no time column 'time'");
    let e = model_error(&["fit", p, "--time", "t"], "has 2 columns besides the time");
    assert!(e.contains("--column"), "{e}");
    let (stdout, _) = run_ok(&["fit", p, "--time", "t", "--column", "x", "--json"]);
    let json: Value = serde_json::from_str(&stdout).unwrap();
    let z = json["log_decrement"]["damping_ratio"].as_f64().unwrap();
    assert!((z / zeta - 1.0).abs() < 0.1, "{z}");
    assert!((json["offset"].as_f64().unwrap() - 0.1).abs() < 0.01);
}

#[test]
fn uneven_sampling_needs_resample() {
    let mut csv = String::from("time,x\n");
    let mut t = 0.0f64;
    for i in 0..600 {
        t += if i % 2 == 0 { 0.008 } else { 0.012 };
        csv += &format!("{t},{}\n", (-0.1 * t).exp() * (7.0 * t).cos());
    }
    let path = std::env::temp_dir().join("resonance-cli-fit-uneven.csv");
    std::fs::write(&path, csv).unwrap();
    let p = path.to_str().unwrap();
    let e = model_error(&["fit", p], "not evenly spaced");
    assert!(e.contains("--resample") && !e.contains("::"), "{e}");
    let (stdout, _) = run_ok(&["fit", p, "--resample", "--json"]);
    let json: Value = serde_json::from_str(&stdout).unwrap();
    assert!(json["resampled"]
        .as_str()
        .unwrap()
        .starts_with("linear interpolation"));
}

/// A frequency response in Hz: the half-power ζ of 1 / (k - m ω² + i c ω) exactly.
#[test]
fn frequency_response_gives_the_half_power_damping() {
    let (m, c, k) = (1.0, 0.8, 100.0); // ζ = 0.04
    let mut csv = String::from("frequency [Hz],amplitude [m],phase [rad]\n");
    for i in 0..400 {
        let f = 0.5 + 0.005 * i as f64;
        let w = 2.0 * std::f64::consts::PI * f;
        let h = 1.0 / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt();
        csv += &format!("{f},{h},0\n");
    }
    let path = std::env::temp_dir().join("resonance-cli-fit-frf.csv");
    std::fs::write(&path, csv).unwrap();
    let (stdout, _) = run_ok(&["fit", path.to_str().unwrap(), "--json"]);
    let json: Value = serde_json::from_str(&stdout).unwrap();
    let h = &json["half_power"];
    assert!(
        (h["damping_ratio"].as_f64().unwrap() - 0.04).abs() < 1e-6,
        "{h}"
    );
    assert!(
        (h["natural_frequency"].as_f64().unwrap() - 10.0).abs() < 1e-5,
        "{h}"
    );
    run_fails(&["fit", "no-such-file.csv"], 1);
}
