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
use resonance_testing::Draw;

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
    let per_cycle = d.between(16.0, 24.0);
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
    Noise::seeded(seed ^ 0x5eed ^ (u64::from(offset) << 40))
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
/// worst coverage of each estimator over the cases and its coverage over all records
/// are returned.
fn calibrate(per_case: u64, fit: bool, zetas: &[f64]) -> ([f64; 6], [f64; 6]) {
    let mut worst = [1.0f64; 6];
    let mut all = [Tally::default(); 6];
    println!(
        "case (ζ, noise, offset): coverage within 3σ (refused) for {}",
        NAMES.join(", ")
    );
    for &zeta in zetas {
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
                        all[k].inside += tally[k].inside;
                        all[k].refused += tally[k].refused;
                        all[k].outside += tally[k].outside;
                    }
                }
            }
        }
    }
    let mut pooled = [1.0f64; 6];
    for k in 0..6 {
        if fit || k < 5 {
            pooled[k] = all[k].coverage();
        }
    }
    (worst, pooled)
}

/// Prints the errors of every estimator on a few records of one case.
#[test]
#[ignore = "a probe"]
fn probe() {
    let zeta: f64 = std::env::var("Z").map_or(0.03, |v| v.parse().unwrap());
    let noise: f64 = std::env::var("N").map_or(0.0, |v| v.parse().unwrap());
    let seeds: u64 = std::env::var("SEEDS").map_or(8, |v| v.parse().unwrap());
    let only_refused = std::env::var("REFUSED").is_ok();
    for seed in 0..seeds {
        let case = record(seed, zeta, noise, std::env::var("O").is_ok(), None);
        if only_refused {
            let r = Record::prepare(&case.time, &case.signal, &Preparation::default()).unwrap();
            if let Err(e) = r.log_decrement() {
                println!("seed {seed}: {} samples, {e}", r.len());
                println!(
                    "  truth Td {} noise {} offset {} spectrum {:?}",
                    case.damped_period,
                    r.noise,
                    r.offset,
                    r.period_from_spectrum().map(|p| p.period)
                );
                println!("  peaks {:?}", r.peaks().map(|p| p.len()));
            }
            continue;
        }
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
    // CALIBRATE_ZETA=0.1 runs one damping ratio only.
    let zetas: Vec<f64> = std::env::var("CALIBRATE_ZETA")
        .map_or(vec![0.005, 0.03, 0.1], |z| vec![z.parse().unwrap()]);
    let (worst, pooled) = calibrate(200, true, &zetas);
    for k in 0..6 {
        println!(
            "{}: {:.1} % of all records, {:.1} % in the worst case",
            NAMES[k],
            100.0 * pooled[k],
            100.0 * worst[k]
        );
        assert!(worst[k] >= 0.97, "{}", NAMES[k]);
    }
}

/// 20 records per case: every estimator within 3σ (or refused) in at least 97 % of the
/// 120 records of each damping ratio, and in at least 90 % of each case's 20 (one record
/// in 20 is 5 %; the 200-record calibration holds each case to 97 %).
fn seeded(zeta: f64) {
    let (worst, pooled) = calibrate(20, true, &[zeta]);
    for k in 0..6 {
        assert!(
            pooled[k] >= 0.97,
            "{}: {:.1} %",
            NAMES[k],
            100.0 * pooled[k]
        );
        assert!(worst[k] >= 0.90, "{}: {:.1} %", NAMES[k], 100.0 * worst[k]);
    }
}

#[test]
fn seeded_records_within_three_sigma_zeta_0_005() {
    seeded(0.005);
}

#[test]
fn seeded_records_within_three_sigma_zeta_0_03() {
    seeded(0.03);
}

#[test]
fn seeded_records_within_three_sigma_zeta_0_1() {
    seeded(0.1);
}

/// Noise-free records: the log decrement's ζ to 1e-6, the spectrum's to 1e-6 relative
/// (when the decay dies out in the record), the crossings' period to their documented
/// second-order error, the peaks of a damped sinusoid to 1e-9.
#[test]
fn noise_free_accuracy() {
    for (seed, zeta, cycles) in [(1, 0.005, 12.0), (2, 0.03, 30.0), (3, 0.1, 8.0)] {
        let case = record(seed, zeta, 0.0, true, Some(cycles));
        let r = Record::prepare(&case.time, &case.signal, &Preparation::default()).unwrap();
        let d = r.log_decrement().unwrap();
        assert!(
            (d.damping_ratio.unwrap() - zeta).abs() < 1e-6,
            "{zeta}: {d:?}"
        );
        assert!((d.damped_period - case.damped_period).abs() < 1e-9 * case.damped_period);
        let s = r.decay_from_spectrum().unwrap();
        let e = (s.damped_period - case.damped_period).abs();
        match s.damping_ratio {
            Some(z) => {
                assert!((z - zeta).abs() < 1e-6 * zeta, "{zeta}: {z}");
                assert!(e < 1e-6 * case.damped_period, "{zeta}: {e}");
            }
            // The decay unknown below the peak's width: its effect is in the σ.
            None => assert!(e < 3.0 * s.damped_period_sigma, "{zeta}: {e}"),
        }
        let p = r.period_from_crossings().unwrap();
        let dt = r.step();
        // |x''/x'| = 2 ζ ωn at a crossing: each off by at most ζ ωn dt² / 4.
        let wn = 2.0 * PI / case.damped_period / (1.0 - zeta * zeta).sqrt();
        let bound = zeta * wn * dt * dt / 4.0 * 2.0 / (p.crossings.len() - 1) as f64;
        assert!(
            (p.period - case.damped_period).abs() <= bound + 1e-12,
            "{zeta}"
        );
        let (_, fit) = r.fit().unwrap();
        assert!((fit.parameters.damping_ratio - zeta).abs() < 1e-9);
        // Each peak's value (plus the offset removed) is the record's at its time: the
        // largest sample is at most a sample interval away, so within 1 - cos(ωd dt) of it.
        for p in &d.peaks {
            let near = case.signal[p.index];
            let wd = 2.0 * PI / case.damped_period;
            let gap = (p.value + r.offset - near) / p.height;
            assert!(
                (-1e-9..1.0 - (wd * dt).cos()).contains(&gap),
                "{p:?} {near}"
            );
        }
        // The peaks of e^(-σ τ) cos(ωd τ - φ): tan(ωd τ - φ) = -σ / ωd, one period apart.
        for pair in d.peaks.windows(2) {
            let gap = pair[1].time - pair[0].time;
            let k = (gap / case.damped_period).round();
            assert!((gap - k * case.damped_period).abs() < 1e-9 * case.damped_period);
            let ratio = pair[0].height / pair[1].height;
            let expected = (zeta * wn * k * case.damped_period).exp();
            assert!((ratio / expected - 1.0).abs() < 1e-9, "{ratio} {expected}");
        }
    }
}

/// The check: ζ = 0.03, 5 % noise, 10 cycles, 20 samples a cycle, a 10 % offset:
/// the log decrement within 10 % of the truth, over 20 seeds.
#[test]
fn log_decrement_within_ten_percent_at_five_percent_noise() {
    let (wn, zeta) = (12.0, 0.03f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let dt = 2.0 * PI / wd / 20.0;
    let t: Vec<f64> = (0..200).map(|i| i as f64 * dt).collect();
    let mut worst = 0.0f64;
    for seed in 0..20 {
        let mut x: Vec<f64> = t
            .iter()
            .map(|t| 0.1 + (-zeta * wn * t).exp() * (wd * t).cos())
            .collect();
        Noise::seeded(seed).add_gaussian(&mut x, 0.05).unwrap();
        let r = Record::prepare(&t, &x, &Preparation::default()).unwrap();
        assert!(
            (r.offset - 0.1).abs() < 3.0 * r.offset_sigma + 0.005,
            "{}",
            r.offset
        );
        let d = r.log_decrement().unwrap();
        worst = worst.max((d.damping_ratio.unwrap() / zeta - 1.0).abs());
    }
    println!("worst relative error of the log decrement's ζ over 20 seeds: {worst:.3}");
    assert!(worst < 0.1, "{worst}");
}

/// Real records: a start time other than 0, starting mid-swing, uneven sampling resampled
/// on request (refused otherwise), a linear drift warned about and removed on request,
/// and too short or too noisy a record refused.
#[test]
fn real_records() {
    let (wn, zeta) = (8.0, 0.02f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let truth = |t: f64| (-zeta * wn * t).exp() * (wd * t + 1.0).sin();
    // Uneven: jittered steps of 0.01 s ± 30 %.
    let mut draw = Draw(9);
    let mut t = vec![12.0];
    for _ in 1..1500 {
        let last = *t.last().unwrap();
        t.push(last + 0.01 * draw.between(0.7, 1.3));
    }
    let x: Vec<f64> = t
        .iter()
        .map(|&s| truth(s - 12.0) + 0.002 * (s - 12.0))
        .collect();
    let e = Record::prepare(&t, &x, &Preparation::default()).unwrap_err();
    assert!(matches!(e, Error::UnevenSampling { .. }), "{e}");
    let resample = Preparation {
        resample: true,
        ..Preparation::default()
    };
    let r = Record::prepare(&t, &x, &resample).unwrap();
    let how = r.resampled.clone().unwrap();
    assert!(
        how.starts_with("linear interpolation onto 1500 evenly spaced times"),
        "{how}"
    );
    assert!(
        r.warnings
            .iter()
            .any(|w| matches!(w, resonance_core::measured::Warning::Drift { .. })),
        "{:?}",
        r.warnings
    );
    let linear = Preparation {
        resample: true,
        detrend: resonance_core::measured::Detrend::Linear,
    };
    let r = Record::prepare(&t, &x, &linear).unwrap();
    // Through the cycles' means, which the decay itself tilts: the sign and size only.
    assert!((0.001..0.004).contains(&r.drift), "{}", r.drift);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let d = r.log_decrement().unwrap();
    // Linear interpolation between jittered samples: ζ within 2 % here.
    assert!(
        (d.damping_ratio.unwrap() / zeta - 1.0).abs() < 0.02,
        "{d:?}"
    );
    // Too short: one and a half cycles.
    let short: Vec<f64> = (0..60).map(|i| i as f64 * 0.02).collect();
    let xs: Vec<f64> = short.iter().map(|&s| truth(s)).collect();
    let r = Record::prepare(&short, &xs, &Preparation::default()).unwrap();
    assert!(matches!(
        r.log_decrement(),
        Err(Error::TooFewFeatures { .. })
    ));
    // Noise ten times the amplitude: refused, not a number.
    let long: Vec<f64> = (0..800).map(|i| i as f64 * 0.02).collect();
    let mut xn: Vec<f64> = long.iter().map(|&s| truth(s)).collect();
    Noise::seeded(4).add_gaussian(&mut xn, 10.0).unwrap();
    let refused = Record::prepare(&long, &xn, &Preparation::default())
        .and_then(|r| r.log_decrement())
        .unwrap_err();
    assert!(matches!(refused, Error::TooFewFeatures { .. }), "{refused}");
}

/// The legacy estimators refuse a noisy record instead of giving a wrong number; the
/// original's `estimate_period` keeps its behaviour (the suite checks its spec cases).
#[test]
fn legacy_estimators_refuse_noisy_records() {
    let case = record(3, 0.03, 0.02, false, Some(20.0));
    let e = resonance_core::measured::logarithmic_decrement(&case.time, &case.signal).unwrap_err();
    assert!(matches!(e, Error::IrregularFeatures { .. }), "{e}");
    let e = resonance_core::measured::estimate_period_interpolated(&case.time, &case.signal)
        .unwrap_err();
    assert!(
        e.to_string().contains("Record::period_from_crossings"),
        "{e}"
    );
}
