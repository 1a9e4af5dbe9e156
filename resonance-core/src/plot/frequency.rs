//! Frequency-response and Bode plots.

use nalgebra::Complex;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{Error, Result};
use crate::linear::{FrequencyResponse, Receptance};
use crate::model::Model;
use crate::plot::axes::{self, title_font, AxisSpec, Curve, VLine, CURVE, CURVE2};
use crate::plot::output::{fail, picture_methods, Draw, DEFAULT_SIZE};

/// The unit of a plot's frequency axis. Frequencies are given in rad/s either way;
/// [`Hertz`](FrequencyUnit::Hertz) draws them divided by 2π and says so on the axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FrequencyUnit {
    /// Angular frequency ω in rad/s (the default, as the original).
    #[default]
    RadiansPerSecond,
    /// Frequency f = ω / 2π in Hz.
    Hertz,
}

impl FrequencyUnit {
    /// The value on the axis of `w` rad/s.
    fn of(self, w: f64) -> f64 {
        match self {
            FrequencyUnit::RadiansPerSecond => w,
            FrequencyUnit::Hertz => w / std::f64::consts::TAU,
        }
    }

    /// The symbol and unit: `ω [rad/s]` or `f [Hz]`.
    fn axis(self) -> &'static str {
        match self {
            FrequencyUnit::RadiansPerSecond => "ω [rad/s]",
            FrequencyUnit::Hertz => "f [Hz]",
        }
    }
}

/// The original's frequency-response plot: the steady-state amplitude (linear or log
/// scale) above the phase lag in degrees, against the forcing frequency in rad/s, with a
/// vertical line at each natural frequency.
///
/// It takes plain data, so it draws any frequency response: computed here for a single
/// degree of freedom ([`SingleDoFLinear::frequency_response_plot`](crate::SingleDoFLinear::frequency_response_plot)), or given.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::plot::FrequencyResponsePlot;
/// let (m, c, k) = (1.0, 2.0, 100.0);
/// let w: Vec<f64> = (0..200).map(|i| 50.0 * i as f64 / 199.0).collect();
/// let amplitude = w.iter().map(|w| 1.0 / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt()).collect();
/// let phase = w.iter().map(|w| (c * w).atan2(k - m * w * w)).collect();
/// FrequencyResponsePlot::new(w, amplitude, phase)?
///     .natural_frequencies(vec![10.0])
///     .log(true)
///     .amplitude_label("Amplitude [m]")
///     .save(std::env::temp_dir().join("resonance-doc-frf.svg"))?;
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct FrequencyResponsePlot {
    frequencies: Vec<f64>,
    amplitude: Vec<f64>,
    phase: Vec<f64>,
    natural: Vec<f64>,
    log: bool,
    amplitude_label: String,
    unit: FrequencyUnit,
    title: Option<String>,
    size: (u32, u32),
}

const FRF: &str = "frequency response plot";

impl FrequencyResponsePlot {
    /// The plot of `amplitude` and `phase` (the phase lag in radians, from 0 to π for a
    /// single degree of freedom) at the forcing `frequencies` in rad/s, which must
    /// increase. Every value must be finite.
    pub fn new(frequencies: Vec<f64>, amplitude: Vec<f64>, phase: Vec<f64>) -> Result<Self> {
        axes::check_lengths(
            FRF,
            &[
                ("frequency", "frequencies", frequencies.len()),
                ("amplitude", "amplitudes", amplitude.len()),
                ("phase", "phases", phase.len()),
            ],
        )?;
        axes::check_frequencies(FRF, &frequencies, false)?;
        let at = |i: usize| frequencies[i];
        axes::check_finite(&amplitude, |i| format!("the amplitude at {} rad/s", at(i)))?;
        axes::check_finite(&phase, |i| format!("the phase at {} rad/s", at(i)))?;
        Ok(Self {
            frequencies,
            amplitude,
            phase,
            natural: Vec::new(),
            log: false,
            amplitude_label: "Coordinate Amplitude".to_string(),
            unit: FrequencyUnit::default(),
            title: None,
            size: DEFAULT_SIZE,
        })
    }

    /// The plot of a computed frequency response (or transmissibility: then label the
    /// amplitude axis with [`amplitude_label`](Self::amplitude_label)).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::plot::FrequencyResponsePlot;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::base_excitation();
    /// sys.set_constant("damping", 4.0)?;
    /// let w: Vec<f64> = (0..200).map(|i| 0.25 * i as f64).collect();
    /// FrequencyResponsePlot::from_response(&sys.displacement_transmissibility(&w)?)?
    ///     .amplitude_label("Transmissibility X/Y")
    ///     .natural_frequencies(vec![sys.natural_frequency()?])
    ///     .save(std::env::temp_dir().join("resonance-doc-transmissibility.png"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn from_response(response: &FrequencyResponse) -> Result<Self> {
        Self::new(
            response.frequencies.clone(),
            response.amplitudes.clone(),
            response.phases.clone(),
        )
    }

    /// Natural frequencies in rad/s, each drawn as a labelled vertical line.
    pub fn natural_frequencies(mut self, frequencies: Vec<f64>) -> Self {
        self.natural = frequencies;
        self
    }

    /// Whether the amplitude axis is logarithmic (default false, as the original).
    pub fn log(mut self, log: bool) -> Self {
        self.log = log;
        self
    }

    /// The amplitude axis label, with its unit (default `Coordinate Amplitude`).
    pub fn amplitude_label(mut self, label: impl Into<String>) -> Self {
        self.amplitude_label = label.into();
        self
    }

    /// The unit of the frequency axis and of the natural-frequency labels (default
    /// rad/s); the data stay in rad/s.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::plot::{FrequencyResponsePlot, FrequencyUnit};
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_constant("damping", 2.0)?;
    /// let w: Vec<f64> = (0..200).map(|i| 0.15 * i as f64).collect();
    /// let svg = FrequencyResponsePlot::from_response(&sys.frequency_response(&w, 1.0)?)?
    ///     .natural_frequencies(vec![sys.natural_frequency()?])
    ///     .frequency_unit(FrequencyUnit::Hertz)
    ///     .to_svg()?;
    /// assert!(svg.contains("Forcing Frequency, f [Hz]") && svg.contains("fₙ = 1.592 Hz"));
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn frequency_unit(mut self, unit: FrequencyUnit) -> Self {
        self.unit = unit;
        self
    }
}

picture_methods!(FrequencyResponsePlot, builder);

fn natural_lines(
    natural: &[f64],
    unit: FrequencyUnit,
    to_axis: impl Fn(f64) -> f64,
    labels: bool,
) -> Vec<VLine> {
    let many = natural.len() > 1;
    let (symbol, suffix) = match unit {
        FrequencyUnit::RadiansPerSecond => ("ω", "rad/s"),
        FrequencyUnit::Hertz => ("f", "Hz"),
    };
    natural
        .iter()
        .enumerate()
        .filter(|(_, w)| w.is_finite() && **w > 0.0)
        .map(|(i, &w)| {
            let value = axes::short_number(unit.of(w));
            VLine {
                x: to_axis(unit.of(w)),
                label: labels.then(|| {
                    if many {
                        format!("{symbol}{} = {value}", subscript(i + 1))
                    } else {
                        format!("{symbol}ₙ = {value} {suffix}")
                    }
                }),
            }
        })
        .collect()
}

fn subscript(n: usize) -> String {
    const DIGITS: [char; 10] = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
    n.to_string()
        .chars()
        .map(|c| DIGITS[c as usize - '0' as usize])
        .collect()
}

fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &Option<String>,
) -> Result<DrawingArea<DB, Shift>> {
    let area = match title {
        Some(t) => root
            .margin(8, 0, 0, 0)
            .titled(t, title_font())
            .map_err(fail)?,
        None => root.clone(),
    };
    Ok(area.margin(5, 5, 10, 10))
}

impl Draw for FrequencyResponsePlot {
    fn pixels(&self) -> (u32, u32) {
        self.size
    }

    fn check(&self) -> Result<()> {
        if self.log
            && let Some(i) = self.amplitude.iter().position(|&a| a <= 0.0)
        {
            return Err(Error::PlotData {
                    what: FRF,
                    why: format!(
                        "its amplitude axis is logarithmic, so every amplitude must be positive, and the one at {} rad/s is {}; use a linear axis (log(false)) or drop that frequency",
                        self.frequencies[i], self.amplitude[i]
                    ),
                });
        }
        Ok(())
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, bitmap: bool) -> Result<()> {
        let area = titled(root, &self.title)?;
        let (_, h) = area.dim_in_pixel();
        let (top, bottom) = area.split_vertically((h as i32 - 60) / 2);
        let unit = self.unit;
        let f: Vec<f64> = self.frequencies.iter().map(|&w| unit.of(w)).collect();
        let x_range = axes::extent(f.iter().copied()).unwrap_or((0.0, 1.0));
        let x = AxisSpec::linear(x_range, Some(format!("Forcing Frequency, {}", unit.axis())));
        let (y, amplitude): (AxisSpec, Vec<f64>) = if self.log {
            let logs: Vec<f64> = self.amplitude.iter().map(|a| a.log10()).collect();
            let e = axes::extent(logs.iter().copied()).unwrap_or((0.0, 1.0));
            (AxisSpec::log10(e, Some(self.amplitude_label.clone())), logs)
        } else {
            let e = axes::extent(self.amplitude.iter().copied()).unwrap_or((0.0, 1.0));
            // Amplitudes start from zero; signed ones keep their padded minimum.
            let (lo, hi) = axes::padded((e.0.min(0.0), e.1), 0.05);
            let lo = if e.0 >= 0.0 { 0.0 } else { lo };
            (
                AxisSpec::linear((lo, hi), Some(self.amplitude_label.clone())),
                self.amplitude.clone(),
            )
        };
        let curve = |ys: &[f64], color| Curve {
            points: f.iter().copied().zip(ys.iter().copied()).collect(),
            color,
            markers: false,
            label: None,
        };
        axes::panel(
            &top,
            &AxisSpec::linear(x_range, None).unlabelled(),
            &y,
            &[curve(&amplitude, CURVE)],
            &natural_lines(&self.natural, unit, |w| w, true),
            None,
            bitmap,
        )?;
        let degrees: Vec<f64> = self.phase.iter().map(|p| p.to_degrees()).collect();
        let e = axes::extent(degrees.iter().copied()).unwrap_or((0.0, 180.0));
        let y = AxisSpec::degrees(axes::padded(e, 0.05), Some("Phase Shift [deg]".to_string()));
        axes::panel(
            &bottom,
            &x,
            &y,
            &[curve(&degrees, CURVE2)],
            &natural_lines(&self.natural, unit, |w| w, false),
            None,
            bitmap,
        )
    }
}

/// A Bode plot of one frequency response function, for example one entry of a many-DoF
/// receptance: the magnitude in dB (`20 log10 |H|`) above the phase angle `−lag` in degrees
/// (unwrapped, so it runs on past ±180°; the axis says `−lag`), on a log frequency axis
/// with decade grids. Its inputs, like every phase in this crate, give the lag of the
/// output behind the input.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use nalgebra::Complex;
/// use resonance::plot::BodePlot;
/// let w: Vec<f64> = (0..300).map(|i| 10f64.powf(-1.0 + 3.0 * i as f64 / 299.0)).collect();
/// // The receptance of m = 1 kg, c = 2 kg/s, k = 100 N/m.
/// let h = w.iter().map(|&w| Complex::new(100.0 - w * w, 2.0 * w).inv()).collect();
/// BodePlot::new(w, h)?
///     .natural_frequencies(vec![10.0])
///     .magnitude_label("|α| [dB re 1 m/N]")
///     .save(std::env::temp_dir().join("resonance-doc-bode.png"))?;
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BodePlot {
    frequencies: Vec<f64>,
    decibels: Vec<f64>,
    phase_degrees: Vec<f64>,
    natural: Vec<f64>,
    magnitude_label: String,
    unit: FrequencyUnit,
    title: Option<String>,
    size: (u32, u32),
}

const BODE: &str = "Bode plot";

/// Removes the 2π jumps of a phase in radians, so that it varies continuously.
fn unwrap(phase: &[f64]) -> Vec<f64> {
    use std::f64::consts::{PI, TAU};
    let mut out = Vec::with_capacity(phase.len());
    let mut offset = 0.0f64;
    for (i, &p) in phase.iter().enumerate() {
        if i > 0 {
            let jump: f64 = p + offset - out[i - 1];
            if jump > PI {
                offset -= TAU * ((jump - PI) / TAU).ceil();
            } else if jump < -PI {
                offset += TAU * ((-jump - PI) / TAU).ceil();
            }
        }
        out.push(p + offset);
    }
    out
}

impl BodePlot {
    /// The Bode plot of the complex response `values` at `frequencies` in rad/s, which
    /// must be positive and increase.
    pub fn new(frequencies: Vec<f64>, values: Vec<Complex<f64>>) -> Result<Self> {
        let magnitude: Vec<f64> = values.iter().map(|h| h.norm()).collect();
        let lag: Vec<f64> = values.iter().map(|h| -h.arg()).collect();
        Self::from_magnitude_phase(frequencies, magnitude, lag)
    }

    /// The Bode plot from the magnitude `|H|` (not in dB) and the lag of the output behind
    /// the input in radians (as [`Receptance::phase`] and
    /// [`FrequencyResponse`](crate::linear::FrequencyResponse) give it) at each frequency.
    pub fn from_magnitude_phase(
        frequencies: Vec<f64>,
        magnitude: Vec<f64>,
        lag: Vec<f64>,
    ) -> Result<Self> {
        let phase: Vec<f64> = lag.iter().map(|l| -l).collect();
        axes::check_lengths(
            BODE,
            &[
                ("frequency", "frequencies", frequencies.len()),
                ("magnitude", "magnitudes", magnitude.len()),
                ("phase", "phases", phase.len()),
            ],
        )?;
        axes::check_frequencies(BODE, &frequencies, true)?;
        let at = |i: usize| frequencies[i];
        axes::check_finite(&magnitude, |i| format!("the magnitude at {} rad/s", at(i)))?;
        axes::check_finite(&phase, |i| format!("the phase at {} rad/s", at(i)))?;
        if let Some(i) = magnitude.iter().position(|&m| m <= 0.0) {
            return Err(Error::PlotData {
                what: BODE,
                why: format!(
                    "the magnitude at {} rad/s is {}, which has no value in dB; every magnitude must be positive",
                    frequencies[i], magnitude[i]
                ),
            });
        }
        Ok(Self {
            decibels: magnitude.iter().map(|m| 20.0 * m.log10()).collect(),
            phase_degrees: unwrap(&phase).iter().map(|p| p.to_degrees()).collect(),
            frequencies,
            natural: Vec::new(),
            magnitude_label: "Magnitude [dB]".to_string(),
            unit: FrequencyUnit::default(),
            title: None,
            size: DEFAULT_SIZE,
        })
    }

    /// The Bode plot of one entry of a receptance: `output`'s displacement per unit force
    /// on `input`, with the magnitude axis labelled by the pair and the unit (dB re
    /// 1 m/N for coordinates in m). Every frequency must be positive.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::plot::BodePlot;
    /// use resonance::prelude::*;
    /// let building = resonance::systems::four_story_building();
    /// let w: Vec<f64> = (0..300).map(|i| 0.1 * 30f64.powf(i as f64 / 299.0)).collect();
    /// let modes = building.undamped_modes()?;
    /// BodePlot::from_receptance(&building.receptance(&w)?, "x1", "x4")?
    ///     .natural_frequencies(modes.frequencies().to_vec())
    ///     .save(std::env::temp_dir().join("resonance-doc-building-bode.svg"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn from_receptance(receptance: &Receptance, output: &str, input: &str) -> Result<Self> {
        let values = receptance.entry(output, input)?;
        let unit = receptance.unit(output, input)?;
        let label = match unit {
            Some(u) => format!("|H {output}, {input}| [dB re 1 {u}]"),
            None => format!("|H {output}, {input}| [dB]"),
        };
        Ok(Self::new(receptance.frequencies().to_vec(), values)?.magnitude_label(label))
    }

    /// Natural frequencies in rad/s, each drawn as a labelled vertical line.
    pub fn natural_frequencies(mut self, frequencies: Vec<f64>) -> Self {
        self.natural = frequencies;
        self
    }

    /// The magnitude axis label (default `Magnitude [dB]`).
    pub fn magnitude_label(mut self, label: impl Into<String>) -> Self {
        self.magnitude_label = label.into();
        self
    }

    /// The unit of the frequency axis and of the natural-frequency labels (default
    /// rad/s); the data stay in rad/s.
    pub fn frequency_unit(mut self, unit: FrequencyUnit) -> Self {
        self.unit = unit;
        self
    }
}

picture_methods!(BodePlot, builder);

impl Draw for BodePlot {
    fn pixels(&self) -> (u32, u32) {
        self.size
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, bitmap: bool) -> Result<()> {
        let area = titled(root, &self.title)?;
        let (_, h) = area.dim_in_pixel();
        let (top, bottom) = area.split_vertically((h as i32 - 60) / 2);
        let unit = self.unit;
        let logf: Vec<f64> = self
            .frequencies
            .iter()
            .map(|&w| unit.of(w).log10())
            .collect();
        let e = axes::extent(logf.iter().copied()).unwrap_or((0.0, 1.0));
        let x = AxisSpec::log10(e, Some(format!("Frequency, {}", unit.axis())));
        let curve = |ys: &[f64], color| Curve {
            points: logf.iter().copied().zip(ys.iter().copied()).collect(),
            color,
            markers: false,
            label: None,
        };
        let db = axes::extent(self.decibels.iter().copied()).unwrap_or((0.0, 1.0));
        let y = AxisSpec::linear(axes::padded(db, 0.05), Some(self.magnitude_label.clone()));
        let x_top = AxisSpec {
            labels: false,
            desc: None,
            ..AxisSpec::log10(e, None)
        };
        axes::panel(
            &top,
            &x_top,
            &y,
            &[curve(&self.decibels, CURVE)],
            &natural_lines(&self.natural, unit, f64::log10, true),
            None,
            bitmap,
        )?;
        let ph = axes::extent(self.phase_degrees.iter().copied()).unwrap_or((0.0, 1.0));
        let y = AxisSpec::degrees(
            axes::padded(ph, 0.05),
            Some("Phase, −lag [deg]".to_string()),
        );
        axes::panel(
            &bottom,
            &x,
            &y,
            &[curve(&self.phase_degrees, CURVE2)],
            &natural_lines(&self.natural, unit, f64::log10, false),
            None,
            bitmap,
        )
    }
}

impl FrequencyResponse {
    /// Plots the amplitudes and phase lags against frequency to `path` (`.png` or `.svg`);
    /// use [`FrequencyResponsePlot::from_response`] to add natural frequencies or labels.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::prelude::*;
    /// let mut sys = resonance::systems::mass_spring_damper();
    /// sys.set_constant("damping", 2.0)?;
    /// let w: Vec<f64> = (1..=100).map(|i| 0.3 * i as f64).collect();
    /// sys.frequency_response(&w, 1.0)?
    ///     .plot(std::env::temp_dir().join("resonance-doc-response.svg"))?;
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn plot(&self, path: impl AsRef<std::path::Path>) -> Result<()> {
        FrequencyResponsePlot::from_response(self)?.save(path)
    }
}

/// Points of [`LinearSystem::bode_plot`](crate::linear::LinearSystem::bode_plot)'s default frequency grid.
const BODE_POINTS: usize = 600;

/// [`LinearSystem::bode_plot`] of a linear model.
pub(crate) fn default_bode_plot(model: &Model, output: &str, input: &str) -> Result<BodePlot> {
    let modes = crate::linear::modal_undamped(model)?;
    let natural = modes.frequencies();
    let (lowest, highest) = (natural[0], natural[natural.len() - 1]);
    if lowest <= 0.0 {
        return Err(Error::Undefined {
            what: "the default frequency grid (ω1/4 to 2 ωn)",
            why: "the lowest natural frequency is 0 (a rigid-body mode), so a log grid has no lower end; give your own frequencies to receptance() and use BodePlot::from_receptance".to_string(),
        });
    }
    let (a, b) = ((lowest / 4.0).ln(), (2.0 * highest).ln());
    let w: Vec<f64> = (0..BODE_POINTS)
        .map(|i| (a + (b - a) * i as f64 / (BODE_POINTS - 1) as f64).exp())
        .collect();
    Ok(
        BodePlot::from_receptance(&Receptance::of_model(model, &w)?, output, input)?
            .natural_frequencies(natural.to_vec()),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linear::LinearSystem;
    use crate::systems::four_story_building;

    fn grid() -> Vec<f64> {
        (0..100)
            .map(|i| 0.1 * 30f64.powf(i as f64 / 99.0))
            .collect()
    }

    #[test]
    fn receptance_bode_equals_the_plain_data_one() {
        let building = four_story_building();
        let w = grid();
        let h = building.receptance(&w).unwrap();
        let plain = BodePlot::new(w.clone(), h.entry("x1", "x4").unwrap())
            .unwrap()
            .magnitude_label("|H x1, x4| [dB re 1 m/N]");
        let from = BodePlot::from_receptance(&h, "x1", "x4").unwrap();
        assert_eq!(from, plain);
        assert_eq!(from.to_svg().unwrap(), plain.to_svg().unwrap());
    }

    #[test]
    fn default_bode_has_the_natural_frequencies_and_the_grid() {
        let building = four_story_building();
        let modes = building.undamped_modes().unwrap();
        let natural = modes.frequencies().to_vec();
        let plot = building.bode_plot("x2", "x3").unwrap();
        let w = plot.frequencies.clone();
        assert_eq!(w.len(), BODE_POINTS);
        assert!((w[0] - natural[0] / 4.0).abs() < 1e-12);
        assert!((w[BODE_POINTS - 1] - 2.0 * natural[3]).abs() < 1e-12);
        let h = building.receptance(&w).unwrap();
        let plain = BodePlot::new(w, h.entry("x2", "x3").unwrap())
            .unwrap()
            .magnitude_label("|H x2, x3| [dB re 1 m/N]")
            .natural_frequencies(natural);
        assert_eq!(plot.to_svg().unwrap(), plain.to_svg().unwrap());
    }

    #[test]
    fn unknown_coordinates_are_typed_errors() {
        let building = four_story_building();
        let h = building.receptance(&grid()).unwrap();
        let e = BodePlot::from_receptance(&h, "x5", "x4").unwrap_err();
        assert_eq!(e.to_string(), "unknown name 'x5' in the receptance (output coordinate) (did you mean 'x1'?); the system has: x1, x2, x3, x4");
        let e = building.bode_plot("x1", "floor").unwrap_err();
        assert_eq!(e.to_string(), "unknown name 'floor' in the receptance (input coordinate); the system has: x1, x2, x3, x4");
        let with_zero = building.receptance(&[0.0, 1.0]).unwrap();
        let e = BodePlot::from_receptance(&with_zero, "x1", "x1").unwrap_err();
        assert_eq!(e.to_string(), "cannot draw the Bode plot: its frequency axis is logarithmic, so every frequency must be positive, and the first is 0 rad/s; start the grid at a small positive frequency");
    }

    #[test]
    fn unwrapping_removes_jumps() {
        let p = [3.0, -3.0, -2.9, 3.1];
        let u = unwrap(&p);
        assert!((u[1] - (-3.0 + std::f64::consts::TAU)).abs() < 1e-12);
        assert!((u[3] - 3.1).abs() < 1e-12, "{u:?}");
        assert!(u
            .windows(2)
            .all(|w| (w[1] - w[0]).abs() < std::f64::consts::PI));
    }
}
