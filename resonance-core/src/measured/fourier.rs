//! Fourier coefficients of a periodic function, from a closure or from samples of one
//! period, as the [`Fourier`] series the periodic forcing responses take.

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

use crate::error::{finite, Error, Result};
use crate::linear::{positive_frequency, Fourier};

/// Samples of a closure per period: the midpoint rule on this many points is exact for
/// every harmonic below half of it, and a jump in the function costs coefficient n an
/// error of about n / SAMPLES² times the jump's height.
const SAMPLES: usize = 1 << 16;

impl Fourier {
    /// The first `terms` harmonics of the periodic function `f` of time (seconds) whose
    /// fundamental is `frequency` (rad/s, period `T = 2 π / frequency`):
    /// `a_n = (2/T) ∫ f cos(n ω t) dt`, `b_n = (2/T) ∫ f sin(n ω t) dt` over one period,
    /// and `a0` twice the mean.
    ///
    /// The integrals use the midpoint rule on 65536 points per period (or 8 per
    /// period of the highest harmonic, if more), computed by one FFT: exact to rounding
    /// for a function made of those harmonics; a jump (a square wave, a sawtooth) costs
    /// coefficient n about `n × 1.2e-10` times the jump's height.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// // A square wave of 1 N at 2 rad/s: b_n = 4 / (n π) for odd n.
    /// let w = 2.0;
    /// let square = Fourier::of_function(|t| if (w * t).sin() >= 0.0 { 1.0 } else { -1.0 }, w, 5)?;
    /// assert!((square.b[0] - 4.0 / PI).abs() < 1e-9 && square.b[1].abs() < 1e-9);
    /// assert!((square.b[2] - 4.0 / (3.0 * PI)).abs() < 2e-9); // jumps of 2: 3 × 2.4e-10 × 2
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// let t = sys.periodic_forcing_response(square.clone(), 5.0)?;
    /// // The force is the 5-term series (harmonics 1, 3 and 5): 0.707 N at t = 0.1 s.
    /// assert!((t.column("forcing_function")?[10] - square.value(0.1)).abs() < 1e-12);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn of_function(f: impl Fn(f64) -> f64, frequency: f64, terms: usize) -> Result<Fourier> {
        check(frequency, terms)?;
        let m = SAMPLES.max((8 * terms).next_power_of_two());
        let period = 2.0 * std::f64::consts::PI / frequency;
        let mut values = Vec::with_capacity(m);
        for j in 0..m {
            let t = (j as f64 + 0.5) * period / m as f64;
            values.push(finite(
                || format!("the periodic function at t = {t} s"),
                f(t),
            )?);
        }
        // Midpoints sit half a step after the FFT's sample times: a phase of π n / m.
        Ok(coefficients(&values, frequency, terms, |n| {
            Complex::from_polar(1.0, -std::f64::consts::PI * n as f64 / m as f64)
        }))
    }

    /// The first `terms` harmonics of the periodic function sampled at `samples`: N
    /// values evenly spaced over one period of the fundamental `frequency` (rad/s), the
    /// first at t = 0 and the last one step before the period. N must exceed `2 terms`
    /// (the Nyquist limit); each coefficient is the trapezoidal rule, exact for a
    /// function made of harmonics below N/2.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let n = 64;
    /// let x: Vec<f64> = (0..n).map(|j| {
    ///     let t = j as f64 / n as f64 * 2.0 * PI; // one period of 1 rad/s
    ///     1.0 + 0.5 * t.cos() - 2.0 * (3.0 * t).sin()
    /// }).collect();
    /// let s = Fourier::of_samples(&x, 1.0, 4)?;
    /// assert!((s.a0 - 2.0).abs() < 1e-14 && (s.a[0] - 0.5).abs() < 1e-14);
    /// assert!((s.b[2] + 2.0).abs() < 1e-14 && s.b[1].abs() < 1e-14);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn of_samples(samples: &[f64], frequency: f64, terms: usize) -> Result<Fourier> {
        check(frequency, terms)?;
        if samples.len() <= 2 * terms {
            return Err(Error::TooFewFeatures {
                what: "Fourier coefficients from samples",
                feature: "samples per period (more than twice the number of terms)",
                found: samples.len(),
                needed: 2 * terms + 1,
                hint: "sample the period more finely, or ask for fewer terms",
            });
        }
        for (j, &x) in samples.iter().enumerate() {
            finite(|| format!("sample {j} of the periodic function"), x)?;
        }
        Ok(coefficients(samples, frequency, terms, |_| {
            Complex::new(1.0, 0.0)
        }))
    }

    /// The series' value `a0 / 2 + Σ (a_n cos(n ω t) + b_n sin(n ω t))` at time `t`.
    pub fn value(&self, t: f64) -> f64 {
        let mut sum = self.a0 / 2.0;
        for (n, (a, b)) in self.a.iter().zip(&self.b).enumerate() {
            let (s, c) = ((n + 1) as f64 * self.frequency * t).sin_cos();
            sum += a * c + b * s;
        }
        sum
    }
}

fn check(frequency: f64, terms: usize) -> Result<()> {
    positive_frequency("frequency", frequency)?;
    if terms == 0 {
        return Err(Error::BadCount {
            argument: "terms",
            value: terms,
            requirement: "at least 1 (the number of harmonics to compute)",
        });
    }
    Ok(())
}

/// `a_n = 2 Re(X_n) / N`, `b_n = -2 Im(X_n) / N` of the DFT `X` of `values`, each `X_n`
/// first multiplied by `shift(n)`.
fn coefficients(
    values: &[f64],
    frequency: f64,
    terms: usize,
    shift: impl Fn(usize) -> Complex<f64>,
) -> Fourier {
    let m = values.len();
    let mut buffer: Vec<Complex<f64>> = values.iter().map(|&x| Complex::new(x, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(m).process(&mut buffer);
    let scale = 2.0 / m as f64;
    let (mut a, mut b) = (Vec::with_capacity(terms), Vec::with_capacity(terms));
    for (n, &value) in buffer.iter().enumerate().skip(1).take(terms) {
        let x = value * shift(n);
        a.push(scale * x.re);
        b.push(-scale * x.im);
    }
    Fourier {
        a0: scale * buffer[0].re,
        a,
        b,
        frequency,
    }
}
