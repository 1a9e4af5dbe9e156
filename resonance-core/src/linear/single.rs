//! `SingleDoFLinearSystem`: `m v' + c v + k x = F(t)`, and the `SingleDoFLinear` trait of
//! what only one degree of freedom has.

use std::f64::consts::PI;
use std::sync::Arc;

use super::frequency::{
    sdof_displacement_transmissibility, sdof_force_transmissibility, sdof_frequency_response,
    sdof_rotating_unbalance_response, FrequencyResponse,
};
use super::harmonic::{
    base_response, check_sinusoid, forced, fourier_harmonics, unbalance, Extra, ForcingOptions,
    Fourier, Harmonic,
};
use super::system::LinearSystem;
use crate::error::{finite, Error, Result};
use crate::model::{is_coefficients, CoefficientsFn, COEFFICIENTS};
use crate::model::{Attached, ByName, Model, Role};
#[cfg(feature = "plot")]
use crate::plot::axes;
#[cfg(feature = "plot")]
use crate::plot::FrequencyResponsePlot;
use crate::regime::DampingRegime;
use crate::system::System;
use crate::trajectory::Trajectory;

/// The coefficients `(m, c, k)` of `m v' + c v + k x = F(t)`.
///
/// A coefficients function may return this or a plain tuple `(m, c, k)`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// let c = CanonicalCoefficients::from((1.0, 0.2, 40.0));
/// assert_eq!((c.mass, c.damping, c.stiffness), (1.0, 0.2, 40.0));
/// assert_eq!(c.as_tuple(), (1.0, 0.2, 40.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanonicalCoefficients {
    /// The mass (or moment of inertia) m.
    pub mass: f64,
    /// The damping coefficient c.
    pub damping: f64,
    /// The stiffness k.
    pub stiffness: f64,
}

impl CanonicalCoefficients {
    /// `(m, c, k)`.
    pub fn as_tuple(&self) -> (f64, f64, f64) {
        (self.mass, self.damping, self.stiffness)
    }

    /// Finite, with a positive mass.
    pub(crate) fn checked(self) -> Result<Self> {
        let what = |name: &'static str| {
            move || format!("the {name} computed by the canonical coefficients function")
        };
        finite(what("mass"), self.mass)?;
        finite(what("damping"), self.damping)?;
        finite(what("stiffness"), self.stiffness)?;
        if self.mass <= 0.0 {
            return Err(Error::NonPositiveMass {
                value: self.mass,
                row: None,
            });
        }
        Ok(self)
    }
}

impl From<(f64, f64, f64)> for CanonicalCoefficients {
    fn from((mass, damping, stiffness): (f64, f64, f64)) -> Self {
        Self {
            mass,
            damping,
            stiffness,
        }
    }
}

impl From<CanonicalCoefficients> for (f64, f64, f64) {
    fn from(c: CanonicalCoefficients) -> Self {
        c.as_tuple()
    }
}

/// A linear single degree of freedom system `m v' + c v + k x = F(t)`, with one
/// coordinate `x` and its speed `v = x'`.
///
/// The coefficients come from a function of the constants, so a student can describe the
/// system by whatever parameters the problem gives (here mass, natural frequency and
/// damping ratio, as in the course tutorial):
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
/// use std::f64::consts::PI;
///
/// let mut sys = SingleDoFLinearSystem::new();
/// sys.add_constant("m", 1.0)?;
/// sys.add_constant("fn", 1.0)?;
/// sys.add_constant("zeta", 0.1)?;
/// sys.add_coordinate_with_speed("x", 1.0, "v", 0.0)?;
/// sys.set_canonical_coefficients(by_name(["m", "fn", "zeta"], |[m, fn_, zeta]| {
///     let wn = 2.0 * PI * fn_;
///     (m, zeta * 2.0 * wn * m, m * wn * wn)
/// }))?;
/// assert_eq!(
///     sys.canonical_coefficients()?.as_tuple(),
///     (1.0, 1.2566370614359172, 39.47841760435743)
/// );
/// assert!((sys.period()? - 1.005037815259212).abs() < 1e-15);
/// let trajectory = sys.free_response(5.0)?;
/// assert_eq!(trajectory.len(), 501);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone)]
pub struct SingleDoFLinearSystem {
    model: Model,
}

impl Default for SingleDoFLinearSystem {
    fn default() -> Self {
        Self::new()
    }
}

impl SingleDoFLinearSystem {
    /// An empty system: add constants, a coordinate with its speed, and the coefficients.
    pub fn new() -> Self {
        Self::named("SingleDoFLinearSystem")
    }

    /// An empty system printed under another type name (for built-in systems).
    pub fn named(type_name: &str) -> Self {
        Self {
            model: Model::single_dof_linear(type_name),
        }
    }
}

impl System for SingleDoFLinearSystem {
    fn model(&self) -> &Model {
        &self.model
    }
    fn model_mut(&mut self) -> &mut Model {
        &mut self.model
    }
}

impl LinearSystem for SingleDoFLinearSystem {}
impl SingleDoFLinear for SingleDoFLinearSystem {}

crate::system::printed_as_system!(SingleDoFLinearSystem);

/// What only a linear system of one degree of freedom has: its coefficients, natural and
/// damped frequencies, damping ratio and period, forced responses in closed form and
/// frequency responses (provided in `forced.rs`, `frequency.rs` and the plots).
pub trait SingleDoFLinear: LinearSystem {
    /// Sets the function that computes `(m, c, k)` from the named constants (or
    /// measurements of constants). Names are checked now; a coordinate, speed or `time`
    /// is refused, since a coefficient that varies makes the system nonlinear.
    fn set_canonical_coefficients<const N: usize, F, R>(&mut self, f: ByName<N, F>) -> Result<()>
    where
        Self: Sized,
        F: Fn([f64; N]) -> R + Send + Sync + 'static,
        R: Into<CanonicalCoefficients>,
    {
        let (names, f) = f.into_parts();
        let model = self.model_mut();
        let slots = model.resolve_constants(COEFFICIENTS, &names)?;
        let f: CoefficientsFn =
            Arc::new(move |args: &[f64]| f(crate::parameters::array(args)).into());
        model.attach(Attached::new(Role::Coefficients(f), slots), is_coefficients);
        Ok(())
    }

    /// `(m, c, k)` at the current constants: finite, with a positive mass (from the
    /// coefficients function, or the 1 x 1 matrices function).
    fn canonical_coefficients(&self) -> Result<CanonicalCoefficients> {
        coefficients(self.model())
    }

    /// The damping regime at the current constants.
    fn damping_regime(&self) -> Result<DampingRegime> {
        let c = self.canonical_coefficients()?;
        Ok(DampingRegime::classify(c.mass, c.damping, c.stiffness))
    }

    /// The undamped natural frequency `wn = sqrt(k/m)` in rad/s.
    fn natural_frequency(&self) -> Result<f64> {
        let CanonicalCoefficients {
            mass: m,
            stiffness: k,
            ..
        } = self.canonical_coefficients()?;
        if k < 0.0 {
            return Err(Error::Undefined {
                what: "the natural frequency",
                why: format!("the stiffness k = {k} is negative, so the system diverges instead of oscillating"),
            });
        }
        Ok((k / m).sqrt())
    }

    /// The undamped natural frequency `fn = wn / 2 pi` in Hz.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let sys = resonance::systems::mass_spring_damper(); // 1 kg, 100 N/m: 10 rad/s
    /// assert_eq!(sys.natural_frequency_hz()?, 10.0 / (2.0 * PI));
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn natural_frequency_hz(&self) -> Result<f64> {
        Ok(self.natural_frequency()? / (2.0 * PI))
    }

    /// The damping ratio `zeta = c / (2 sqrt(k m))`.
    fn damping_ratio(&self) -> Result<f64> {
        let (m, c, k) = self.canonical_coefficients()?.as_tuple();
        if k <= 0.0 {
            return Err(Error::Undefined {
                what: "the damping ratio",
                why: format!("zeta = c / (2 sqrt(k m)) needs a positive stiffness, and k = {k}"),
            });
        }
        Ok(c / (2.0 * (k * m).sqrt()))
    }

    /// The damped natural frequency `wd = sqrt(k/m - (c/2m)^2)` in rad/s, whenever the
    /// free response oscillates (also with negative damping).
    fn damped_natural_frequency(&self) -> Result<f64> {
        let (m, c, k) = self.canonical_coefficients()?.as_tuple();
        let d = k / m - (c / (2.0 * m)).powi(2);
        let regime = DampingRegime::classify(m, c, k);
        if d > 0.0 && regime != DampingRegime::CriticallyDamped {
            return Ok(d.sqrt());
        }
        Err(no_period(regime))
    }

    /// The damped natural frequency `fd = wd / 2 pi` in Hz, the reciprocal of the
    /// [`period`](SingleDoFLinear::period).
    fn damped_natural_frequency_hz(&self) -> Result<f64> {
        Ok(self.damped_natural_frequency()? / (2.0 * PI))
    }

    /// The half-power points of the displacement frequency response: the grid
    /// `frequencies` (rad/s) brackets the peak and the edges, which are then located on
    /// the exact response by golden-section search and root finding (see
    /// [`half_power_bandwidth`](crate::measured::half_power_bandwidth)).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper(); // wn = 10 rad/s
    /// sys.set_constant("damping", 1.0)?; // zeta = 0.05
    /// let w: Vec<f64> = (1..100).map(|i| 0.2 * i as f64).collect();
    /// let h = sys.half_power_bandwidth(&w)?;
    /// assert!((h.damping_ratio() - 0.05).abs() < 1e-12);
    /// assert!((h.approximate_damping_ratio() - 0.05).abs() < 1e-3); // (w2 - w1) / 2 wp
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn half_power_bandwidth(&self, frequencies: &[f64]) -> Result<crate::measured::HalfPower> {
        let (m, c, k) = self.canonical_coefficients()?.as_tuple();
        crate::measured::half_power_bandwidth(
            |w| Ok(sdof_frequency_response(m, c, k, &[w], 1.0)?.amplitudes[0]),
            frequencies,
        )
    }

    /// The period `2 pi / wd` of the free oscillation, in seconds.
    fn period(&self) -> Result<f64> {
        Ok(2.0 * PI / self.damped_natural_frequency()?)
    }

    /// The response to one sinusoid, `Cosine { amplitude, frequency }` for the original's
    /// `F(t) = amplitude cos(frequency t)` (amplitude in N or N m, frequency in rad/s; 0 rad/s
    /// is a constant force switched on at t = 0), or a [`Sine`](super::Sine), a
    /// [`Sinusoid`](super::Sinusoid) or a [`Harmonic`].
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// // Inman, Example 2.1.1: m = 10 kg, k = 1000 N/m, x0 = 0, v0 = 0.2 m/s, 23 N at 20 rad/s.
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_constant("mass", 10.0)?;
    /// sys.set_constant("stiffness", 1000.0)?;
    /// sys.set_speed("velocity", 0.2)?;
    /// let t = sys.sinusoidal_forcing_response(Cosine { amplitude: 23.0, frequency: 20.0 }, 5.0)?;
    /// // x = 0.02 sin 10t + (2.3/300)(cos 10t - cos 20t)
    /// let (time, x) = (t.time()[137], t.column("position")?[137]);
    /// let book = 0.02 * (10.0 * time).sin() + 2.3 / 300.0 * ((10.0 * time).cos() - (20.0 * time).cos());
    /// assert!((x - book).abs() < 1e-15);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn sinusoidal_forcing_response(
        &mut self,
        input: impl Into<Harmonic>,
        options: impl Into<ForcingOptions>,
    ) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        let h = input.into();
        check_sinusoid(&h, false)?;
        self.harmonic_forcing_response_on(&[h], options.into())
    }

    /// The response to the [`Fourier`] series
    /// `F(t) = a0 / 2 + sum_n (a[n-1] cos(n w t) + b[n-1] sin(n w t))`, n = 1..N, with `a0`
    /// twice the mean force and the fundamental `frequency` w in rad/s.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_constant("damping", 2.0)?;
    /// let periodic = sys.periodic_forcing_response(
    ///     Fourier { a0: 0.0, a: vec![5.0], b: vec![0.0], frequency: 3.0 },
    ///     2.0,
    /// )?;
    /// let sinusoidal = sys.sinusoidal_forcing_response(Cosine { amplitude: 5.0, frequency: 3.0 }, 2.0)?;
    /// assert_eq!(periodic, sinusoidal);
    /// // a0 = 2: a mean force of 1 N settles at 1/k = 0.01 m.
    /// let t = sys.periodic_forcing_response(
    ///     Fourier { a0: 2.0, a: vec![0.0, 0.0], b: vec![0.0, 0.0], frequency: 3.0 },
    ///     20.0,
    /// )?;
    /// assert!((t.column("position")?[2000] - 0.01).abs() < 1e-9);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn periodic_forcing_response(
        &mut self,
        series: Fourier,
        options: impl Into<ForcingOptions>,
    ) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        let harmonics = fourier_harmonics(&series)?;
        self.harmonic_forcing_response_on(&harmonics, options.into())
    }

    /// The response to any sum of sinusoids, at any frequencies (a constant is a
    /// [`Harmonic`] at 0 rad/s).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::linear::Harmonic;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// let two_tones: [Harmonic; 2] = [Cosine { amplitude: 1.0, frequency: 9.0 }.into(), Cosine { amplitude: 1.0, frequency: 11.0 }.into()];
    /// let t = sys.harmonic_forcing_response(&two_tones, 10.0)?;
    /// assert_eq!(t.column("forcing_function")?[0], 2.0);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn harmonic_forcing_response(
        &mut self,
        harmonics: &[Harmonic],
        options: impl Into<ForcingOptions>,
    ) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        self.harmonic_forcing_response_on(harmonics, options.into())
    }

    /// [`harmonic_forcing_response`](SingleDoFLinear::harmonic_forcing_response) with
    /// [`ForcingOptions`], callable on a `dyn SingleDoFLinear`: every forced response of
    /// one degree of freedom (sinusoidal, periodic, unbalance) is one of these.
    fn harmonic_forcing_response_on(
        &mut self,
        harmonics: &[Harmonic],
        options: ForcingOptions,
    ) -> Result<Arc<Trajectory>> {
        forced(self.model_mut(), harmonics, Extra::Force, options)
    }

    /// The response to a rotating unbalance: a mass `unbalance_mass` (kg) at radius
    /// `eccentricity` (m) spinning at `frequency` (rad/s) forces the system with
    /// `m0 e w^2 cos(w t)`. The system's mass is the total mass, the unbalance included.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_constant("damping", 4.0)?;
    /// let t = sys.rotating_unbalance_response(0.01, 0.02, 30.0, 5.0)?;
    /// assert!((t.column("forcing_function")?[0] - 0.01 * 0.02 * 900.0).abs() < 1e-15);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn rotating_unbalance_response(
        &mut self,
        unbalance_mass: f64,
        eccentricity: f64,
        frequency: f64,
        options: impl Into<ForcingOptions>,
    ) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        let h = unbalance(unbalance_mass, eccentricity, frequency)?;
        self.harmonic_forcing_response_on(&[h], options.into())
    }

    /// The response to the base motion `Sine { amplitude, frequency }`, the original's
    /// `y(t) = amplitude sin(frequency t)` (amplitude in the coordinate's unit, frequency in
    /// rad/s; any one sinusoid is accepted), through the system's spring and damper:
    /// `m x'' + c (x' - y') + k (x - y) = 0`, with x the absolute position of the mass.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::base_excitation();
    /// sys.set_constant("damping", 2.0)?;
    /// let t = sys.sinusoidal_base_displacing_response(Sine { amplitude: 0.01, frequency: 5.0 }, 3.0)?;
    /// assert_eq!(
    ///     t.column_names(),
    ///     ["position", "position_acc", "velocity", "forcing_function", "displacing_function"]
    /// );
    /// let p = sys.periodic_base_displacing_response(
    ///     Fourier { a0: 0.0, a: vec![0.0], b: vec![0.01], frequency: 5.0 },
    ///     3.0,
    /// )?;
    /// assert_eq!(t, p);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn sinusoidal_base_displacing_response(
        &mut self,
        input: impl Into<Harmonic>,
        options: impl Into<ForcingOptions>,
    ) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        let h = input.into();
        check_sinusoid(&h, true)?;
        self.base_displacing_response_on(&[h], options.into())
    }

    /// The response to the base motion given as a [`Fourier`] series
    /// `y(t) = a0 / 2 + sum_n (a[n-1] cos(n w t) + b[n-1] sin(n w t))` (the coordinate's
    /// unit) through the system's spring and damper; the forcing column holds the
    /// equivalent force `c y' + k y`.
    fn periodic_base_displacing_response(
        &mut self,
        series: Fourier,
        options: impl Into<ForcingOptions>,
    ) -> Result<Arc<Trajectory>>
    where
        Self: Sized,
    {
        let base = fourier_harmonics(&series)?;
        self.base_displacing_response_on(&base, options.into())
    }

    /// The response to the base motion `base` (a sum of harmonics in the coordinate's
    /// unit), callable on a `dyn SingleDoFLinear`.
    fn base_displacing_response_on(
        &mut self,
        base: &[Harmonic],
        options: ForcingOptions,
    ) -> Result<Arc<Trajectory>> {
        base_response(self.model_mut(), base, options)
    }

    /// The steady-state amplitude (the coordinate's unit) and phase lag (radians, 0 to pi)
    /// of the response to `amplitude cos(w t)` at each frequency w in rad/s.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let sys = resonance::systems::mass_spring_damper(); // undamped, wn = 10
    /// let error = sys.frequency_response(&[5.0, 10.0], 1.0).unwrap_err();
    /// assert!(error.to_string().starts_with("the steady-state amplitude at 10 rad/s is unbounded"));
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn frequency_response(&self, frequencies: &[f64], amplitude: f64) -> Result<FrequencyResponse> {
        let (m, c, k) = self.canonical_coefficients()?.as_tuple();
        sdof_frequency_response(m, c, k, frequencies, amplitude)
    }

    /// The displacement transmissibility `X / Y` of the system's base excitation and the
    /// lag of the mass behind the base, at each frequency (rad/s).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// use resonance::linear::frequency::displacement_transmissibility;
    /// let mut sys = resonance::systems::base_excitation(); // m = 1, k = 100
    /// sys.set_constant("damping", 4.0)?; // zeta = 0.2
    /// let t = sys.displacement_transmissibility(&[15.0])?;
    /// let by_ratio = displacement_transmissibility(1.5, 0.2)?;
    /// assert!((t.amplitudes[0] - by_ratio.amplitude).abs() < 1e-15);
    /// assert!((t.phases[0] - by_ratio.phase).abs() < 1e-15);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    fn displacement_transmissibility(&self, frequencies: &[f64]) -> Result<FrequencyResponse> {
        let (m, c, k) = self.canonical_coefficients()?.as_tuple();
        sdof_displacement_transmissibility(m, c, k, frequencies)
    }

    /// The force transmissibility `F_T / (k Y)` of the system's base excitation and its lag
    /// behind the base, at each frequency (rad/s).
    fn force_transmissibility(&self, frequencies: &[f64]) -> Result<FrequencyResponse> {
        let (m, c, k) = self.canonical_coefficients()?.as_tuple();
        sdof_force_transmissibility(m, c, k, frequencies)
    }

    /// The steady-state amplitude (the coordinate's unit) and lag of the response to a
    /// rotating unbalance `unbalance_mass` (kg) at `eccentricity` (m), at each spin
    /// frequency (rad/s). The system's mass is the total mass.
    fn rotating_unbalance_frequency_response(
        &self,
        frequencies: &[f64],
        unbalance_mass: f64,
        eccentricity: f64,
    ) -> Result<FrequencyResponse> {
        let (m, c, k) = self.canonical_coefficients()?.as_tuple();
        sdof_rotating_unbalance_response(m, c, k, frequencies, unbalance_mass, eccentricity)
    }

    /// The frequency of the largest steady-state displacement under a force of constant
    /// amplitude, `wn sqrt(1 - 2 zeta^2)` in rad/s; it exists for `zeta < 1 / sqrt(2)`.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_constant("damping", 2.0).unwrap(); // zeta = 0.1
    /// assert!((sys.resonant_frequency().unwrap() - 10.0 * 0.98_f64.sqrt()).abs() < 1e-14);
    /// ```
    fn resonant_frequency(&self) -> Result<f64> {
        let (m, c, k) = self.canonical_coefficients()?.as_tuple();
        let why = if k <= 0.0 {
            format!("without a positive stiffness (k = {k}) the amplitude has no peak")
        } else if c < 0.0 {
            format!("with negative damping (c = {c}) there is no steady state")
        } else {
            // wn^2 (1 - 2 zeta^2) = k/m - c^2 / (2 m^2)
            let square = k / m - c * c / (2.0 * m * m);
            if square > 0.0 {
                return Ok(square.sqrt());
            }
            format!("the damping ratio is {} >= 1/sqrt(2), so the amplitude falls from its static value at 0 rad/s without a peak", c / (2.0 * (k * m).sqrt()))
        };
        Err(Error::Undefined {
            what: "the resonant frequency",
            why,
        })
    }

    /// The original's `frequency_response_plot(amplitude)`: the response to a force of
    /// amplitude `amplitude` (N, or the coordinate's force unit) on the default grid of 200
    /// frequencies from 0 to 5 ωn, with a line at ωn. Style it, then save it:
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let sys = resonance::systems::mass_spring_damper();
    /// sys.frequency_response_plot(1.0)?
    ///     .log(true)
    ///     .save(std::env::temp_dir().join("resonance-doc-msd-frf.png"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    ///
    /// Without damping the amplitude is infinite at ωn itself; the default grid does not
    /// hit ωn exactly, so the peak is tall but finite.
    #[cfg(feature = "plot")]
    fn frequency_response_plot(&self, amplitude: f64) -> Result<FrequencyResponsePlot> {
        crate::error::finite(|| "the forcing amplitude".to_string(), amplitude)?;
        let wn = self.natural_frequency()?;
        if wn == 0.0 {
            return Err(Error::Undefined {
                what: "the default frequency grid (0 to 5 ωn)",
                why: "the stiffness is 0, so ωn = 0; give your own frequencies to FrequencyResponsePlot::new".to_string(),
            });
        }
        let n = 200;
        let w: Vec<f64> = (0..n)
            .map(|i| 5.0 * wn * i as f64 / (n - 1) as f64)
            .collect();
        let response = self.frequency_response(&w, amplitude)?;
        let p = self.model().parameters();
        let coordinate = p.names(crate::parameters::Group::Coordinate).next();
        let unit = coordinate.and_then(|c| p.unit(c).ok().flatten());
        Ok(FrequencyResponsePlot::from_response(&response)?
            .natural_frequencies(vec![wn])
            .amplitude_label(axes::with_unit("Coordinate Amplitude", unit.as_deref())))
    }
}

/// The coefficients of a one-DoF model (see [`SingleDoFLinear::canonical_coefficients`]).
pub(crate) fn coefficients(model: &Model) -> Result<CanonicalCoefficients> {
    let f = model
        .find(is_coefficients)
        .ok_or(Error::MissingCoefficients)?;
    let n = model
        .parameters()
        .count(crate::parameters::Group::Coordinate);
    if let Role::Coefficients(c) = &f.role {
        if n > 1 {
            // Coefficients describe one coordinate; a model with more needs matrices.
            return Err(Error::Shape {
                matrix: "mass",
                rows: 1,
                cols: 1,
                n,
            });
        }
        return c(&model.parameters().constant_arguments(&f.slots)).checked();
    }
    let m = model.canonical_matrices()?;
    if m.dof() != 1 {
        return Err(Error::Shape {
            matrix: "mass",
            rows: m.dof(),
            cols: m.dof(),
            n: 1,
        });
    }
    Ok(CanonicalCoefficients {
        mass: m.mass[(0, 0)],
        damping: m.damping[(0, 0)],
        stiffness: m.stiffness[(0, 0)],
    })
}

fn no_period(regime: DampingRegime) -> Error {
    let hint = match regime {
        DampingRegime::CriticallyDamped | DampingRegime::Overdamped => {
            "; it returns to rest without oscillating (lower the damping below critical to see oscillation)"
        }
        DampingRegime::NoStiffness => "; without stiffness there is no restoring force",
        _ => "; it diverges without oscillating",
    };
    Error::NoPeriod { regime, hint }
}
