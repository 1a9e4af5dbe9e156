//! Measured data: reading CSV, estimating period, damping and natural frequency from
//! samples, fitting a damped sinusoid, half-power bandwidth, spectrum, Fourier
//! coefficients, seeded noise; reading and printing trajectories and mode tables in Hz.
//!
//! Estimators on samples are checked against closed forms at two sample rates, and the
//! ratio of their errors shows the order each one states.

use std::f64::consts::{PI, TAU};

use resonance::measured::{
    estimate_period, estimate_period_interpolated, find_peaks, fit_damped_sinusoid,
    fit_damped_sinusoid_from, half_power_bandwidth, logarithmic_decrement, read_csv,
    read_csv_with_time, DampedSinusoid, Noise, Spectrum,
};
use resonance::prelude::*;
use resonance::systems::{four_story_building, mass_spring_damper};
use resonance_testing::systems::msd;

type R = Result<(), Error>;

/// `0, 1/rate, ..., end` (as numpy's linspace with `end * rate + 1` points).
fn grid(rate: f64, end: f64) -> Vec<f64> {
    let n = (end * rate).round() as usize;
    (0..=n).map(|i| i as f64 / rate).collect()
}

/// The damped sinusoid the estimators are tried on: ζ ωn = 0.3 1/s, the given damped
/// period, a phase of 0.3 rad.
fn decay(t: &[f64], period: f64) -> Vec<f64> {
    let wd = TAU / period;
    t.iter()
        .map(|t| (-0.3 * t).exp() * (wd * t + 0.3).cos())
        .collect()
}

/// The largest error of `estimate` over 40 damped periods from 0.5 s to 2 s, at `rate`.
fn worst(rate: f64, estimate: impl Fn(&[f64], &[f64], f64) -> f64) -> f64 {
    let t = grid(rate, 10.0);
    (0..40)
        .map(|k| {
            let period = 0.5 + 0.0373 * k as f64;
            estimate(&t, &decay(&t, period), period).abs()
        })
        .fold(0.0, f64::max)
}

/// The order p of an error that falls by `coarse / fine` when the step falls by `factor`.
fn order(coarse: f64, fine: f64, factor: f64) -> f64 {
    (coarse / fine).ln() / factor.ln()
}

// --- estimate_period: the original's cases (spec 3.3) -------------------------------

#[test]
fn estimate_period_matches_the_originals_cases() -> R {
    let t = grid(100.0, 5.0); // linspace(0, 5, 501)
    let cosine: Vec<f64> = t.iter().map(|t| (TAU * t / 0.7).cos()).collect();
    assert!((estimate_period(&t, &cosine)? - 0.7).abs() < 1e-12);
    let sine: Vec<f64> = t.iter().map(|t| (TAU * t / 1.3).sin()).collect();
    assert!((estimate_period(&t, &sine)? - 1.3).abs() < 1e-12);
    let damped: Vec<f64> = t
        .iter()
        .map(|t| (-0.5 * t).exp() * (TAU * t / 0.9).cos())
        .collect();
    assert!((estimate_period(&t, &damped)? - 0.9).abs() < 1e-12);
    // The simple pendulum m = l = 1, g = 9.81, released from 1 rad, 5 s at 3000 Hz.
    let mut pendulum = msd(1.0, 0.0, 9.81, 1.0, 0.0);
    let period = pendulum.period()?;
    assert_eq!(period, 2.006066680710647);
    let r = pendulum.free_response(Sampling::until(5.0).at_rate(3000.0))?;
    let estimate = estimate_period(r.time(), r.column("x")?)?;
    assert!((estimate - 2.006).abs() < 1e-12, "{estimate}"); // the original's 2.006
    assert!((estimate - period).abs() / period < 1e-3);
    // Interpolation finds the exact period to a few parts in 1e10.
    let interpolated = estimate_period_interpolated(r.time(), r.column("x")?)?;
    assert!((interpolated - period).abs() < 1e-9, "{interpolated}");
    Ok(())
}

#[test]
fn estimate_period_refuses_what_has_no_period() {
    let t = grid(100.0, 1.0);
    let offset: Vec<f64> = t.iter().map(|t| 0.1 + 0.01 * (TAU * t).cos()).collect();
    assert_eq!(
        estimate_period(&t, &offset).unwrap_err().to_string(),
        "estimate_period needs at least 2 downward zero crossings, and the signal has 0; record at least one full period, and subtract the mean first if the signal does not swing through zero"
    );
    assert_eq!(
        estimate_period(&t, &offset[..10]).unwrap_err().to_string(),
        "the signal has 10 values, but there are 101 sample times; give one value per sample time"
    );
    let mut back = t.clone();
    back[5] = back[4];
    assert_eq!(
        estimate_period_interpolated(&back, &offset).unwrap_err().to_string(),
        "sample time 5 is 0.04 s, which is not after the time before it, 0.04 s; sample times must increase from one sample to the next (sort the rows, or remove the repeated sample)"
    );
}

// --- Error orders, each at two sample rates ------------------------------------------

/// The original's estimate: off by less than dt / (n - 1) with n crossings, first order
/// in dt (a quarter of the step gives a quarter of the error).
#[test]
fn estimate_period_is_first_order() {
    for rate in [100.0, 400.0] {
        let t = grid(rate, 10.0);
        for k in 0..40 {
            let period = 0.5 + 0.0373 * k as f64;
            let crossings = (10.0 / period).floor() - 1.0;
            let e = estimate_period(&t, &decay(&t, period)).unwrap() - period;
            assert!(
                e.abs() < 1.0 / rate / (crossings - 1.0),
                "{rate} {period}: {e}"
            );
        }
    }
    let e = |t: &[f64], x: &[f64], p: f64| estimate_period(t, x).unwrap() - p;
    let p = order(worst(100.0, e), worst(400.0, e), 4.0);
    assert!((0.7..1.3).contains(&p), "order {p}");
}

/// Linear interpolation of the crossings: second order in dt.
#[test]
fn interpolated_period_is_second_order() {
    let e = |t: &[f64], x: &[f64], p: f64| estimate_period_interpolated(t, x).unwrap() - p;
    let (coarse, fine) = (worst(100.0, e), worst(400.0, e));
    assert!(coarse < 2e-6, "{coarse}");
    let p = order(coarse, fine, 4.0);
    assert!((1.7..2.3).contains(&p), "order {p}");
}

/// Peaks refined by a parabola: the damping ratio from their decrement is third order in
/// dt, the damped period from their spacing second order.
#[test]
fn logarithmic_decrement_is_third_order_in_zeta() {
    let zeta_error = |t: &[f64], x: &[f64], period: f64| {
        let wd = TAU / period;
        logarithmic_decrement(t, x).unwrap().damping_ratio - 0.3 / 0.3f64.hypot(wd)
    };
    let (coarse, fine) = (worst(100.0, zeta_error), worst(400.0, zeta_error));
    assert!(coarse < 1e-7, "{coarse}");
    let p = order(coarse, fine, 4.0);
    assert!((2.7..3.5).contains(&p), "order {p}");
    let period_error = |t: &[f64], x: &[f64], period: f64| {
        logarithmic_decrement(t, x).unwrap().damped_period - period
    };
    let p = order(worst(100.0, period_error), worst(400.0, period_error), 4.0);
    assert!((1.6..2.4).contains(&p), "order {p}");
}

/// Half-power points of a measured frequency response (cubic interpolation between its
/// points): fourth order in the grid spacing.
#[test]
fn half_power_of_sampled_responses_is_fourth_order() -> R {
    let zeta_error = |h: f64| -> Result<f64, Error> {
        let w: Vec<f64> = (0..(10.0 / h).round() as usize)
            .map(|i| 5.0 + h * i as f64)
            .collect();
        let r = resonance::linear::frequency::sdof_frequency_response(1.0, 0.4, 100.0, &w, 1.0)?;
        Ok(r.half_power_bandwidth()?.damping_ratio() - 0.02)
    };
    let (coarse, fine) = (zeta_error(0.0125)?.abs(), zeta_error(0.003125)?.abs());
    assert!(coarse < 1e-6, "{coarse}");
    let p = order(coarse, fine, 4.0);
    assert!((3.5..4.6).contains(&p), "order {p}");
    Ok(())
}

#[test]
fn peaks_are_one_per_positive_half_cycle() -> R {
    let t = grid(50.0, 4.0);
    let mut x = decay(&t, 1.0);
    Noise::seeded(3).add_gaussian(&mut x, 1e-3)?;
    let peaks = find_peaks(&t, &x)?;
    // Noise makes many local maxima, but one peak per cycle is found: at wd t + 0.3 = 2 pi k.
    assert_eq!(peaks.len(), 4);
    for (k, p) in peaks.iter().enumerate() {
        let exact = (TAU * (k + 1) as f64 - 0.3) / TAU; // within 0.01 s of the cosine's top
        assert!((p.time - exact).abs() < 0.01, "{k}: {}", p.time);
    }
    assert_eq!(
        logarithmic_decrement(&t[..30], &x[..30]).unwrap_err().to_string(),
        "the logarithmic decrement needs at least 2 peaks, and the signal has 0; record at least two cycles of the decay, and subtract its offset first so that it swings through zero"
    );
    Ok(())
}

// --- The damped-sinusoid fit -------------------------------------------------------

fn truth() -> DampedSinusoid {
    DampedSinusoid {
        amplitude: 0.12,
        natural_frequency: TAU * 1.5,
        damping_ratio: 0.04,
        phase: 0.7,
        offset: 0.03,
        start: 0.5,
    }
}

fn samples(model: &DampedSinusoid, rate: f64, seconds: f64) -> (Vec<f64>, Vec<f64>) {
    let t: Vec<f64> = grid(rate, seconds)
        .iter()
        .map(|t| t + model.start)
        .collect();
    let x = t.iter().map(|&t| model.value(t)).collect();
    (t, x)
}

#[test]
fn noise_free_fit_recovers_the_parameters_to_1e_9() -> R {
    let exact = truth();
    let (t, x) = samples(&exact, 100.0, 8.0);
    let fit = fit_damped_sinusoid(&t, &x)?;
    let p = fit.parameters;
    assert!((p.amplitude - exact.amplitude).abs() < 1e-9, "{p:?}");
    assert!(
        (p.natural_frequency - exact.natural_frequency).abs() < 1e-9,
        "{p:?}"
    );
    assert!(
        (p.damping_ratio - exact.damping_ratio).abs() < 1e-9,
        "{p:?}"
    );
    assert!((p.phase - exact.phase).abs() < 1e-9, "{p:?}");
    assert!((p.offset - exact.offset).abs() < 1e-9, "{p:?}");
    assert_eq!(p.start, 0.5);
    assert!(fit.rms_residual < 1e-12, "{}", fit.rms_residual);
    // From a first guess 10 % off, the same answer.
    let guess = DampedSinusoid {
        natural_frequency: 1.1 * exact.natural_frequency,
        damping_ratio: 0.02,
        ..exact
    };
    let again = fit_damped_sinusoid_from(&t, &x, &guess)?.parameters;
    assert!((again.natural_frequency - exact.natural_frequency).abs() < 1e-9);
    assert!((again.damping_ratio - exact.damping_ratio).abs() < 1e-9);
    Ok(())
}

/// The standard errors in the order of the covariance matrix.
fn standard_errors(fit: &resonance::measured::DampedSinusoidFit) -> [f64; 5] {
    let e = fit.standard_errors;
    [
        e.amplitude,
        e.natural_frequency,
        e.damping_ratio,
        e.phase,
        e.offset,
    ]
}

/// The five parameters in the order of the covariance matrix.
fn values(p: &DampedSinusoid) -> [f64; 5] {
    [
        p.amplitude,
        p.natural_frequency,
        p.damping_ratio,
        p.phase,
        p.offset,
    ]
}

#[test]
fn noisy_fit_is_within_three_standard_errors() -> R {
    let exact = truth();
    let (t, mut x) = samples(&exact, 100.0, 8.0);
    Noise::seeded(2024).add_gaussian(&mut x, 0.005)?;
    let fit = fit_damped_sinusoid(&t, &x)?;
    let se = standard_errors(&fit);
    for (k, (got, want)) in values(&fit.parameters)
        .iter()
        .zip(values(&exact))
        .enumerate()
    {
        assert!(
            (got - want).abs() < 3.0 * se[k],
            "parameter {k}: {got} vs {want} ± {}",
            se[k]
        );
        assert!((fit.covariance[(k, k)].sqrt() - se[k]).abs() <= 1e-15 * se[k]);
    }
    // The rms residual estimates the noise.
    assert!(
        (fit.rms_residual - 0.005).abs() < 0.0005,
        "{}",
        fit.rms_residual
    );
    Ok(())
}

/// Over 200 seeds each 1-sigma interval holds the true value in 60 % to 76 % of the fits
/// (68.3 % expected; 200 draws give a standard deviation of 3.3 %).
#[test]
fn one_sigma_coverage_over_200_seeds() -> R {
    let exact = truth();
    let (t, clean) = samples(&exact, 50.0, 6.0);
    let mut inside = [0usize; 5];
    for seed in 0..200 {
        let mut x = clean.clone();
        Noise::seeded(seed).add_gaussian(&mut x, 0.01)?;
        let fit = fit_damped_sinusoid(&t, &x)?;
        let se = standard_errors(&fit);
        for (k, (got, want)) in values(&fit.parameters)
            .iter()
            .zip(values(&exact))
            .enumerate()
        {
            inside[k] += usize::from((got - want).abs() <= se[k]);
        }
    }
    for (k, n) in inside.iter().enumerate() {
        let coverage = *n as f64 / 200.0;
        assert!(
            (0.60..=0.76).contains(&coverage),
            "parameter {k}: {coverage}"
        );
    }
    Ok(())
}

#[test]
fn fit_refusals() {
    let t = grid(100.0, 1.0);
    let flat = vec![1.0; t.len()];
    assert_eq!(
        fit_damped_sinusoid(&t, &flat).unwrap_err().to_string(),
        "the damped-sinusoid fit's first guess needs at least 2 downward crossings of the mean, and the signal has 0; record at least two cycles, or give a first guess with fit_damped_sinusoid_from"
    );
    assert_eq!(
        fit_damped_sinusoid(&t[..4], &flat[..4]).unwrap_err().to_string(),
        "the damped-sinusoid fit needs at least 6 samples, and the signal has 4; give a longer record"
    );
    let mut nan = decay(&t, 0.2);
    nan[7] = f64::NAN;
    assert_eq!(
        fit_damped_sinusoid(&t, &nan).unwrap_err().to_string(),
        "the signal at t = 0.07 s is NaN, but it must be a finite number; check for a division by zero or an overflow"
    );
}

// --- Half-power bandwidth ------------------------------------------------------------

#[test]
fn half_power_damping_ratio_to_1e_9() -> R {
    for zeta in [0.005, 0.05, 0.2, 0.3] {
        let wn = 10.0;
        let sys = msd(1.0, 2.0 * zeta * wn, wn * wn, 0.0, 0.0);
        let w: Vec<f64> = (1..300).map(|i| 0.1 * i as f64).collect();
        let h = sys.half_power_bandwidth(&w)?;
        assert!((h.damping_ratio() - zeta).abs() < 1e-9, "{zeta}: {h:?}");
        assert!(
            (h.natural_frequency() - wn).abs() < 1e-9 * wn,
            "{zeta}: {h:?}"
        );
        // The peak is at wn sqrt(1 - 2 zeta^2) with amplitude 1 / (2 zeta sqrt(1 - zeta^2) k).
        let peak = 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt() * wn * wn);
        assert!((h.peak_amplitude - peak).abs() < 1e-12 * peak);
        assert!((h.peak_frequency - wn * (1.0 - 2.0 * zeta * zeta).sqrt()).abs() < 1e-6);
        // The textbook estimate is good to first order only.
        let approx = h.approximate_damping_ratio();
        assert!(
            (approx - zeta).abs() < 2.0 * zeta * zeta,
            "{zeta}: {approx}"
        );
        assert!((h.bandwidth_hz() - h.bandwidth() / TAU).abs() < 1e-15);
    }
    Ok(())
}

#[test]
fn half_power_refusals() -> R {
    let w: Vec<f64> = (1..100).map(|i| 0.3 * i as f64).collect();
    let overdamped = msd(1.0, 2.0 * 0.8 * 10.0, 100.0, 0.0, 0.0); // zeta = 0.8: no peak
    assert_eq!(
        overdamped.half_power_bandwidth(&w).unwrap_err().to_string(),
        "the frequency response has no lower half-power point: the largest amplitude is at the start of the grid (0.3 rad/s), so the grid holds no peak; extend the grid past it"
    );
    // zeta = 0.5: a peak at 7.07 rad/s, but the static amplitude is above its half power.
    let heavy = msd(1.0, 2.0 * 0.5 * 10.0, 100.0, 0.0, 0.0);
    assert_eq!(
        heavy.half_power_bandwidth(&w).unwrap_err().to_string(),
        "the frequency response has no lower half-power point: the amplitude stays above the peak's over √2 (0.00816496580927726) down to the start of the grid at 0.3 rad/s; extend the grid to lower frequencies (or the damping is too high for a half-power point on that side)"
    );
    let light = msd(1.0, 0.2, 100.0, 0.0, 0.0);
    let narrow: Vec<f64> = (0..20).map(|i| 9.995 + 0.0005 * i as f64).collect();
    assert_eq!(
        light.half_power_bandwidth(&narrow).unwrap_err().to_string(),
        "the frequency response has no lower half-power point: the amplitude stays above the peak's over √2 (0.3535710695887391) down to the start of the grid at 9.995 rad/s; extend the grid to lower frequencies (or the damping is too high for a half-power point on that side)"
    );
    let e = half_power_bandwidth(Ok, &[1.0, 0.5, 2.0]).unwrap_err();
    assert_eq!(e.to_string(), "the argument `frequencies[1]` is 0.5 rad/s, but it must be above the frequency before it (the grid must increase)");
    Ok(())
}

// --- Spectrum --------------------------------------------------------------------------

#[test]
fn spectrum_of_whole_periods_peaks_at_the_right_bin() -> R {
    // 5 Hz, amplitude 0.7, lag 0.4 rad, plus a mean of 0.2, over 2 s at 64 Hz: 10 periods.
    let t: Vec<f64> = (0..128).map(|i| i as f64 / 64.0).collect();
    let x: Vec<f64> = t
        .iter()
        .map(|t| 0.2 + 0.7 * (TAU * 5.0 * t - 0.4).cos())
        .collect();
    let s = Spectrum::of(&t, &x)?;
    assert_eq!(s.len(), 65);
    let (w, a) = s.peak().unwrap();
    assert!(
        (w - TAU * 5.0).abs() < 1e-9 && (a - 0.7).abs() < 1e-9,
        "{w} {a}"
    );
    assert!((s.frequencies_hz()[10] - 5.0).abs() < 1e-12);
    assert!((s.phases[10] - 0.4).abs() < 1e-9, "{}", s.phases[10]);
    assert!((s.amplitudes[0] - 0.2).abs() < 1e-12);
    let leak = (1..65)
        .filter(|&k| k != 10)
        .map(|k| s.amplitudes[k])
        .fold(0.0, f64::max);
    assert!(leak < 1e-12, "{leak}");
    assert!((s.frequencies[64] - PI * 64.0).abs() < 1e-9); // Nyquist, pi / dt
    let mut uneven = t.clone();
    uneven[40] += 0.003;
    assert_eq!(
        Spectrum::of(&uneven, &x).unwrap_err().to_string(),
        "the samples are not evenly spaced: the step before sample 40 is 0.018625000000000003 s, but the mean step is 0.015625 s; the spectrum needs a constant sample rate, so resample the signal (for example with Trajectory::value_at) first"
    );
    Ok(())
}

// --- Fourier coefficients --------------------------------------------------------------

#[test]
fn fourier_coefficients_of_jumps_and_of_harmonics() -> R {
    let w = 3.0;
    // Sawtooth f = t / T - 1/2 on each period: b_n = -1 / (n pi), a_n = 0, mean 0.
    let period = TAU / w;
    let saw = Fourier::of_function(|t| (t / period).rem_euclid(1.0) - 0.5, w, 8)?;
    for n in 1..=8 {
        assert!(
            (saw.b[n - 1] + 1.0 / (n as f64 * PI)).abs() < 1e-9,
            "b{n} {}",
            saw.b[n - 1]
        );
        assert!(saw.a[n - 1].abs() < 1e-9, "a{n} {}", saw.a[n - 1]);
    }
    assert!(saw.a0.abs() < 1e-9);
    // A function made of harmonics gives them back to rounding, and forces the system as
    // the same harmonics given by hand.
    let f = |t: f64| 1.0 + 2.0 * (w * t).cos() - 0.5 * (3.0 * w * t).sin();
    let series = Fourier::of_function(f, w, 3)?;
    assert!((series.a0 - 2.0).abs() < 1e-13 && (series.a[0] - 2.0).abs() < 1e-13);
    assert!((series.b[2] + 0.5).abs() < 1e-13 && series.b[1].abs() < 1e-13);
    assert!((series.value(0.37) - f(0.37)).abs() < 1e-12);
    let mut sys = mass_spring_damper();
    sys.set_constant("damping", 2.0)?;
    let from_closure = sys.periodic_forcing_response(series, 3.0)?;
    let by_hand: [Harmonic; 3] = [
        Harmonic::constant(1.0),
        Cosine {
            amplitude: 2.0,
            frequency: w,
        }
        .into(),
        Sine {
            amplitude: -0.5,
            frequency: 3.0 * w,
        }
        .into(),
    ];
    let exact = sys.harmonic_forcing_response(&by_hand, 3.0)?;
    let diff = resonance_testing::compare::max_diff(
        from_closure.column("position")?,
        exact.column("position")?,
    );
    assert!(diff < 1e-15, "{diff}");
    // Samples of one period.
    let x: Vec<f64> = (0..16).map(|j| f(j as f64 * period / 16.0)).collect();
    let sampled = Fourier::of_samples(&x, w, 3)?;
    assert!((sampled.a[0] - 2.0).abs() < 1e-14 && (sampled.b[2] + 0.5).abs() < 1e-14);
    assert_eq!(
        Fourier::of_samples(&x, w, 8).unwrap_err().to_string(),
        "Fourier coefficients from samples needs at least 17 samples per period (more than twice the number of terms), and the signal has 16; sample the period more finely, or ask for fewer terms"
    );
    assert_eq!(
        Fourier::of_function(f, w, 0).unwrap_err().to_string(),
        "the argument `terms` is 0, but it must be at least 1 (the number of harmonics to compute)"
    );
    Ok(())
}

// --- Noise --------------------------------------------------------------------------

#[test]
fn noise_is_seeded_and_gaussian() -> R {
    let n = 100_000;
    let a = Noise::seeded(11).gaussian(n, 0.5)?;
    assert_eq!(a, Noise::seeded(11).gaussian(n, 0.5)?);
    assert_ne!(a[..10], Noise::seeded(12).gaussian(10, 0.5)?[..]);
    let mean = a.iter().sum::<f64>() / n as f64;
    let sd = (a.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
    assert!(mean.abs() < 4.0 * 0.5 / (n as f64).sqrt(), "{mean}"); // 4 standard errors
    assert!(
        (sd - 0.5).abs() < 4.0 * 0.5 / (2.0 * n as f64).sqrt(),
        "{sd}"
    );
    // The fraction within one standard deviation is 68.27 %.
    let inside = a.iter().filter(|x| x.abs() <= 0.5).count() as f64 / n as f64;
    assert!((inside - 0.6827).abs() < 0.006, "{inside}");
    assert_eq!(
        Noise::seeded(1).gaussian(3, -0.1).unwrap_err().to_string(),
        "the argument `std_dev` is -0.1, but it must be zero or positive (a standard deviation, in the signal's unit)"
    );
    Ok(())
}

// --- CSV ------------------------------------------------------------------------------

#[test]
fn csv_round_trip_is_bit_for_bit() -> R {
    let mut t = Trajectory::new(vec![0.0, 0.1 + 0.2, 1.0 / 3.0, 1e300]);
    t.push_column("x", None, vec![-0.0, 5e-324, f64::MAX, -1.0 / 7.0])?;
    t.push_column(
        "v",
        None,
        vec![f64::MIN_POSITIVE, 1e-300, 2.0f64.sqrt(), PI],
    )?;
    let back = Trajectory::from_csv_str(&t.to_csv_string()?, "time")?;
    assert_eq!(back, t);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(back.time()), bits(t.time()));
    assert_eq!(bits(back.column("x")?), bits(t.column("x")?));
    // A response through a file: values bit for bit; the header carries names only, so
    // the units are set again.
    let mut sys = mass_spring_damper();
    sys.set_constant("damping", 0.7)?;
    sys.set_coordinate("position", 0.1)?;
    let response = sys.free_response(3.0)?;
    let path = std::env::temp_dir().join("resonance-test-round-trip.csv");
    response.write_csv(&path)?;
    let mut read = read_csv(&path)?;
    for c in response.columns() {
        assert_eq!(bits(read.column(&c.name)?), bits(&c.values));
        read.set_unit(&c.name, c.unit.as_deref())?;
    }
    assert_eq!(&read, &*response);
    Ok(())
}

fn csv_error(text: &str) -> String {
    Trajectory::from_csv_str(text, "time")
        .unwrap_err()
        .to_string()
}

#[test]
fn csv_errors_name_the_line_and_column() {
    assert_eq!(
        csv_error("time,x,v\n0,1,2\n0.1,3\n"),
        "line 3 of the CSV text has 2 fields, but the header has 3 (time, x, v); give every row one value per column"
    );
    assert_eq!(
        csv_error("time,x\n0,1\n0.1,1,5\n"),
        "line 3 of the CSV text has 3 fields, but the header has 2 (time, x); give every row one value per column"
    );
    assert_eq!(
        csv_error("time,x [m]\n0,1\n0.1,abc\n"),
        "line 3 of the CSV text, column 'x', holds 'abc', which is not a number; give a plain number in every cell (a decimal point, not a comma, and no unit)"
    );
    assert_eq!(
        csv_error("time,x\n0,\"1,5\"\n"),
        "line 2 of the CSV text, column 'x', holds '1,5', which is not a number; give a plain number in every cell (a decimal point, not a comma, and no unit)"
    );
    assert_eq!(
        csv_error("# logger v2\ntime,x\n0,1\n0.1,NaN\n"),
        "line 4 of the CSV text, column 'x', holds 'NaN', which is not a finite number; remove the row or fill in the measurement"
    );
    assert_eq!(
        csv_error("tiem,x\n0,1\n"),
        "the CSV text has no column 'time' (did you mean 'tiem'?); its columns are: tiem, x; name the time column 'time' in the header, or give its name with read_csv_with_time"
    );
    assert_eq!(
        csv_error("time,x\n0,1\n0.2,1\n0.1,1\n"),
        "the time on line 4 of the CSV text is 0.1 s, which is not after the time before it, 0.2 s; sample times must increase from one sample to the next (sort the rows, or remove the repeated sample)"
    );
    assert_eq!(
        csv_error("time [ms],x\n0,1\n"),
        "the time column of the CSV text is in 'ms', but times are read in seconds; convert the column to seconds and head it `time [s]` (or `time`)"
    );
    assert_eq!(
        csv_error("time,x,x\n0,1,2\n"),
        "the CSV text has two columns named 'x'; give each column its own name in the header"
    );
    assert_eq!(
        csv_error(""),
        "the CSV text is empty: a time series CSV needs a header line (for example `time,x`) and one row of numbers per sample"
    );
    let missing = std::env::temp_dir().join("resonance-no-such-file.csv");
    assert_eq!(
        read_csv(&missing).unwrap_err().to_string(),
        format!("could not read {}: No such file or directory (os error 2); check the path (a relative path starts from the directory the program runs in)", missing.display())
    );
}

#[test]
fn csv_with_units_comments_and_another_time_column() -> R {
    let path = std::env::temp_dir().join("resonance-test-gyro.csv");
    std::fs::write(
        &path,
        "# rate gyro, bicycle wheel on a torsion rod\nt [s], omega [rad/s] , note\n0.00, 0.5, 1\n0.01, 0.48, 2\n",
    )
    .unwrap();
    let data = read_csv_with_time(&path, "T")?;
    assert_eq!(data.time(), &[0.0, 0.01]);
    assert_eq!(data.column_names(), ["omega", "note"]);
    assert_eq!(data.unit("omega")?, Some("rad/s"));
    assert_eq!(data.column("omega")?, &[0.5, 0.48]);
    let e = read_csv(&path).unwrap_err().to_string();
    assert!(
        e.starts_with(&format!(
            "'{}' has no column 'time'; its columns are: t, omega, note",
            path.display()
        )),
        "{e}"
    );
    Ok(())
}

// --- Reading and printing trajectories ------------------------------------------------

#[test]
fn trajectories_answer_value_at_and_max_abs() -> R {
    let mut sys = mass_spring_damper(); // x = 0.1 cos(10 t)
    sys.set_coordinate("position", 0.1)?;
    let t = sys.free_response(2.0)?;
    assert_eq!(t.value_at("position", 0.5)?, t.column("position")?[50]);
    // Linear interpolation is within (dt^2 / 8) max|x''| = 1.25e-5 * 10 of the curve.
    for s in [0.123f64, 0.777, 1.999] {
        let exact = 0.1 * (10.0 * s).cos();
        assert!((t.value_at("position", s)? - exact).abs() < 1.25e-4, "{s}");
    }
    assert_eq!(
        t.value_at("position", 2.5).unwrap_err().to_string(),
        "the time 2.5 s is outside the trajectory, which runs from 0 s to 2 s; pick a time in that span"
    );
    assert_eq!(
        t.value_at("postion", 1.0).unwrap_err().to_string(),
        "the trajectory has no column 'postion' (did you mean 'position'?); its columns are: position, position_acc, velocity"
    );
    // v = -sin(10 t) m/s: the sample of largest |sin(10 t)|, by the closed form.
    let (mut best, mut at) = (0.0, 0.0);
    for &s in t.time() {
        if (10.0 * s).sin().abs() > best {
            (best, at) = ((10.0 * s).sin().abs(), s);
        }
    }
    assert!((t.max_abs("velocity")? - best).abs() < 1e-12);
    assert_eq!(t.time_of_max_abs("velocity")?, at);
    assert_eq!(at, 1.1); // 10 t = 11 is within 0.004 of 7 pi / 2
    assert_eq!(t.max_abs("position")?, 0.1);
    Ok(())
}

#[test]
fn trajectories_print_head_and_tail_with_units() -> R {
    let mut sys = mass_spring_damper();
    sys.set_coordinate("position", 0.1)?;
    let t = sys.free_response(5.0)?;
    let text = t.to_string();
    let lines: Vec<&str> = text.lines().collect();
    // x = 0.1 cos(10 t) m, a = -10 x, v = -sin(10 t) m/s; v(0) = 0 exactly.
    let expected = "\
time [s]  position [m]  position_acc [m/s^2]  velocity [m/s]
    0.00      0.100000              -10.0000               0
    0.01      0.099500               -9.9500       -0.099833
    0.02      0.098007               -9.8007       -0.198669
    0.03      0.095534               -9.5534       -0.295520
    0.04      0.092106               -9.2106       -0.389418
     ...           ...                   ...             ...
    4.96      0.078662               -7.8662        0.617439
    4.97      0.084433               -8.4433        0.535823
    4.98      0.089361               -8.9361        0.448854
    4.99      0.093395               -9.3395        0.357400
    5.00      0.096497               -9.6497        0.262375
[501 rows x 3 columns]
";
    assert_eq!(text, expected);
    assert_eq!(lines.len(), 13);
    let short = t.between(0.0, 0.02)?.to_string();
    assert_eq!(short.lines().count(), 5, "{short}"); // all 3 rows, no ellipsis
    Ok(())
}

// --- Hz and mode tables ------------------------------------------------------------------

#[test]
fn frequencies_in_hz() -> R {
    let mut sys = mass_spring_damper();
    sys.set_constant("damping", 2.0)?;
    assert_eq!(sys.natural_frequency_hz()?, 10.0 / TAU);
    assert_eq!(
        sys.damped_natural_frequency_hz()?,
        sys.damped_natural_frequency()? / TAU
    );
    assert!((sys.damped_natural_frequency_hz()? * sys.period()? - 1.0).abs() < 1e-15);
    let r = sys.frequency_response(&[0.0, TAU, 20.0], 1.0)?;
    assert_eq!(r.frequencies_hz(), vec![0.0, 1.0, 20.0 / TAU]);
    let building = four_story_building();
    let modes = building.damped_modes()?;
    let undamped = building.undamped_modes()?;
    for (j, w) in undamped.frequencies_hz().iter().enumerate() {
        let m = &modes.modes()[2 * j];
        assert!((m.natural_frequency_hz() - w).abs() < 1e-12);
        assert_eq!(m.damped_frequency_hz(), m.damped_frequency() / TAU);
    }
    let receptance = building.receptance(&[TAU, 2.0])?;
    assert_eq!(receptance.frequencies_hz(), vec![1.0, 2.0 / TAU]);
    Ok(())
}

#[test]
fn mode_tables_print_fixed_point_with_zeros() -> R {
    // Three equal masses between two walls: the middle mode (1, 0, -1) has a zero that
    // the eigensolver leaves as rounding noise.
    let mut sys = MultiDoFLinearSystem::new();
    for i in 1..=3 {
        sys.add_coordinate_with_speed(&format!("x{i}"), 0.0, &format!("v{i}"), 0.0)?;
    }
    sys.set_canonical_matrices(by_name([], |[]| {
        let k = dmatrix![2.0, -1.0, 0.0; -1.0, 2.0, -1.0; 0.0, -1.0, 2.0] * 100.0;
        (DMatrix::identity(3, 3), DMatrix::zeros(3, 3), k)
    }))?;
    let modes = sys.undamped_modes()?;
    // w^2 = 100 (2 - sqrt 2), 200, 100 (2 + sqrt 2); shapes (1, sqrt 2, 1) / 2,
    // (1, 0, -1) / sqrt 2, (1, -sqrt 2, 1) / 2 (signed so the largest entry is positive).
    assert_eq!(
        modes.to_string(),
        "\
mode  ω [rad/s]   f [Hz]         x1        x2         x3
   1     7.6537  1.21812   0.500000  0.707107   0.500000
   2    14.1421  2.25079   0.707107         0  -0.707107
   3    18.4776  2.94080  -0.500000  0.707107  -0.500000
"
    );
    assert_eq!(
        modes.table().largest_to_one(true).to_string(),
        "\
mode  ω [rad/s]   f [Hz]        x1       x2        x3
   1     7.6537  1.21812   0.70711  1.00000   0.70711
   2    14.1421  2.25079   1.00000        0  -1.00000
   3    18.4776  2.94080  -0.70711  1.00000  -0.70711
"
    );
    Ok(())
}

// --- Pictures of data -------------------------------------------------------------------

#[cfg(feature = "plot")]
#[test]
fn data_pictures_are_labelled_with_units() -> R {
    use resonance::plot::{BodePlot, FrequencyUnit, XyPlot};
    let mut sys = mass_spring_damper();
    sys.set_constant("damping", 1.0)?;
    sys.set_coordinate("position", 0.1)?;
    let t = sys.free_response(3.0)?;
    let svg = t.phase_portrait("position", "velocity")?.to_svg()?;
    for label in ["position [m]", "velocity [m/s]", "start"] {
        assert!(svg.contains(label), "{label}");
    }
    let fit = fit_damped_sinusoid(t.time(), t.column("position")?)?;
    let svg = fit.plot(t.time(), t.column("position")?).to_svg()?;
    assert!(
        svg.contains("fit: ωₙ = 10 rad/s (1.592 Hz), ζ = 0.05"),
        "legend"
    );
    assert!(svg.contains("measured") && svg.contains("Time [s]"));
    let w: Vec<f64> = (1..300).map(|i| 0.1 * i as f64).collect();
    let h: Vec<nalgebra::Complex<f64>> = w
        .iter()
        .map(|&w| nalgebra::Complex::new(100.0 - w * w, w).inv())
        .collect();
    let svg = BodePlot::new(w, h)?
        .natural_frequencies(vec![10.0])
        .frequency_unit(FrequencyUnit::Hertz)
        .to_svg()?;
    assert!(svg.contains("Frequency, f [Hz]") && svg.contains("fₙ = 1.592 Hz"));
    assert_eq!(
        XyPlot::new().to_svg().unwrap_err().to_string(),
        "cannot draw the x-y plot: it has no series; add one with points(x, y, label) or line(x, y, label)"
    );
    assert_eq!(
        XyPlot::new().points(&[1.0, 2.0], &[1.0], "measured").to_svg().unwrap_err().to_string(),
        "cannot draw the x-y plot: the series 'measured' has 2 x values and 1 y value; give one y for each x, at least one"
    );
    Ok(())
}
