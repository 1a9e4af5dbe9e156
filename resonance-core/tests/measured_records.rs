//! The robust estimators of measured data on seeded records: damping ratios 0.005, 0.03
//! and 0.1; noise of 0, 1 % and 5 % of the initial amplitude; 5 to 50 cycles; with and
//! without an offset of 10 % of the amplitude; start times other than 0, random phases.
//! Each estimate must lie within 3 of its own reported standard deviations of the truth
//! (plus the noise-free accuracy its docs state) in at least 97 % of the records, or be
//! refused with the documented error.
//!
//! The suite runs 20 records per case; `cargo test -p resonance-core --test
//! measured_records -- --ignored --nocapture` runs the 200-record calibration and prints
//! the coverage table the guide quotes.

use std::f64::consts::PI;

use resonance_core::measured::{DecayEstimate, Noise, PeriodEstimate, Preparation, Record};
use resonance_core::Error;

/// SplitMix64: uniform draws for the record parameters.
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn between(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// One seeded record and its truth.
struct Case {
    time: Vec<f64>,
    signal: Vec<f64>,
    damped_period: f64,
    zeta: f64,
}

fn record(seed: u64, zeta: f64, noise: f64, offset: bool, cycles: Option<f64>) -> Case {
    let mut d = Draw(seed.wrapping_mul(7919).wrapping_add((zeta * 1e4) as u64));
    let wn = d.between(3.0, 30.0);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let td = 2.0 * PI / wd;
    let cycles = cycles.unwrap_or_else(|| d.between(5.0, 50.0));
    let per_cycle = d.between(16.0, 40.0);
    let dt = td / per_cycle;
    let n = (cycles * per_cycle).round() as usize;
    let start = d.between(0.0, 3.0);
    let phase = d.between(-PI, PI);
    let c = if offset { 0.1 } else { 0.0 };
    let time: Vec<f64> = (0..n).map(|i| start + i as f64 * dt).collect();
    // Amplitude 1 at the first sample's envelope.
    let mut signal: Vec<f64> = time
        .iter()
        .map(|t| {
            let tau = t - start;
            c + (-zeta * wn * tau).exp() * (wd * tau - phase).cos()
        })
        .collect();
    Noise::seeded(seed ^ 0x5eed)
        .add_gaussian(&mut signal, noise)
        .unwrap();
    Case {
        time,
        signal,
        damped_period: td,
        zeta,
    }
}

/// Pass (within 3σ + tol, or a documented refusal), refused, total.
#[derive(Default, Clone, Copy)]
struct Tally {
    inside: usize,
    refused: usize,
    outside: usize,
}

impl Tally {
    fn add(&mut self, ok: Option<bool>) {
        match ok {
            None => self.refused += 1,
            Some(true) => self.inside += 1,
            Some(false) => self.outside += 1,
        }
    }

    fn coverage(&self) -> f64 {
        let n = self.inside + self.refused + self.outside;
        (self.inside + self.refused) as f64 / n as f64
    }
}

fn within(estimate: f64, sigma: f64, truth: f64, tolerance: f64) -> bool {
    (estimate - truth).abs() <= 3.0 * sigma + tolerance
}

/// Whether a refusal is one of the documented ones.
fn documented(e: &Error) -> bool {
    matches!(e, Error::TooFewFeatures { .. } | Error::FitFailed { .. })
}

fn decay(
    result: &Result<DecayEstimate, Error>,
    case: &Case,
    zeta_tol: f64,
    period_tol: f64,
) -> (Option<bool>, Option<bool>) {
    match result {
        Err(e) => {
            assert!(documented(e), "undocumented refusal: {e}");
            (None, None)
        }
        Ok(d) => {
            let period = within(
                d.damped_period,
                d.damped_period_sigma,
                case.damped_period,
                period_tol * case.damped_period,
            );
            let zeta = match (d.damping_ratio, d.damping_ratio_sigma) {
                (Some(z), Some(s)) => Some(within(z, s, case.zeta, zeta_tol * case.zeta)),
                _ => None,
            };
            (zeta, Some(period))
        }
    }
}

fn period(result: &Result<PeriodEstimate, Error>, case: &Case, tol: f64) -> Option<bool> {
    match result {
        Err(e) => {
            assert!(documented(e), "undocumented refusal: {e}");
            None
        }
        Ok(p) => Some(within(
            p.period,
            p.period_sigma,
            case.damped_period,
            tol * case.damped_period,
        )),
    }
}

const NAMES: [&str; 6] = [
    "log decrement ζ",
    "log decrement Td",
    "spectrum ζ",
    "spectrum Td",
    "crossings Td",
    "fit ζ",
];

/// The coverage of every estimator over `per_case` records of each case, printed; the
/// worst coverage of each estimator is returned.
fn calibrate(per_case: u64, fit: bool) -> [f64; 6] {
    let mut worst = [1.0f64; 6];
    println!(
        "case (ζ, noise, offset): coverage within 3σ (refused) for {}",
        NAMES.join(", ")
    );
    for zeta in [0.005, 0.03, 0.1] {
        for noise in [0.0, 0.01, 0.05] {
            for offset in [false, true] {
                let mut tally = [Tally::default(); 6];
                for seed in 0..per_case {
                    let case = record(seed, zeta, noise, offset, None);
                    let r =
                        Record::prepare(&case.time, &case.signal, &Preparation::default()).unwrap();
                    let (z, t) = decay(&r.log_decrement(), &case, 1e-6, 1e-9);
                    tally[0].add(z);
                    tally[1].add(t);
                    let (z, t) = decay(&r.decay_from_spectrum(), &case, 1e-6, 1e-6);
                    tally[2].add(z);
                    tally[3].add(t);
                    tally[4].add(period(&r.period_from_crossings(), &case, 1e-5));
                    if fit {
                        let f = r.fit().map(|(e, _)| e);
                        tally[5].add(decay(&f, &case, 1e-9, 1e-9).0);
                    }
                }
                let cells: Vec<String> = tally
                    .iter()
                    .take(if fit { 6 } else { 5 })
                    .map(|t| format!("{:5.1} % ({:3})", 100.0 * t.coverage(), t.refused))
                    .collect();
                println!(
                    "ζ = {zeta:<5} noise {:>2} % offset {:<5}: {}",
                    (noise * 100.0) as u32,
                    offset,
                    cells.join("  ")
                );
                for k in 0..6 {
                    if fit || k < 5 {
                        worst[k] = worst[k].min(tally[k].coverage());
                    }
                }
            }
        }
    }
    worst
}

/// Prints the errors of every estimator on a few records of one case.
#[test]
#[ignore = "a probe"]
fn probe() {
    let zeta: f64 = std::env::var("Z").map_or(0.03, |v| v.parse().unwrap());
    let noise: f64 = std::env::var("N").map_or(0.0, |v| v.parse().unwrap());
    for seed in 0..8 {
        let case = record(seed, zeta, noise, std::env::var("O").is_ok(), None);
        let r = Record::prepare(&case.time, &case.signal, &Preparation::default()).unwrap();
        println!(
            "seed {seed}: {} samples, noise {:.3e}, offset {:.4}",
            r.len(),
            r.noise,
            r.offset
        );
        for (name, d) in [
            ("logdec", r.log_decrement()),
            ("spectrum", r.decay_from_spectrum()),
            ("fit", r.fit().map(|f| f.0)),
        ] {
            match d {
                Ok(d) => println!(
                    "  {name:8} zeta {:+.3e} ± {:.3e}   Td {:+.3e} ± {:.3e}",
                    d.damping_ratio.map_or(f64::NAN, |z| z / zeta - 1.0),
                    d.damping_ratio_sigma.map_or(f64::NAN, |s| s / zeta),
                    d.damped_period / case.damped_period - 1.0,
                    d.damped_period_sigma / case.damped_period
                ),
                Err(e) => println!("  {name:8} refused: {e}"),
            }
        }
        match r.period_from_crossings() {
            Ok(p) => println!(
                "  crossing Td {:+.3e} ± {:.3e}",
                p.period / case.damped_period - 1.0,
                p.period_sigma / case.damped_period
            ),
            Err(e) => println!("  crossing refused: {e}"),
        }
    }
}

#[test]
#[ignore = "the 200-record calibration: run with --ignored --nocapture"]
fn calibration_200_records_per_case() {
    let worst = calibrate(200, true);
    for (k, w) in worst.iter().enumerate() {
        println!("{}: worst case {:.1} %", NAMES[k], 100.0 * w);
    }
}

#[test]
fn seeded_records_within_three_sigma() {
    let worst = calibrate(20, true);
    for (k, w) in worst.iter().enumerate() {
        assert!(*w >= 0.97, "{}: {:.1} %", NAMES[k], 100.0 * w);
    }
}
