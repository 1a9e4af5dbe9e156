//! [`Phasor`]: a complex number that rotates and grows in time, the picture behind every
//! mode of a linear system (the eigenvalue λ = σ + iω turns a component of its eigenvector
//! at ω rad/s while its length grows as e^(σt)).

use nalgebra::Complex;

/// A phasor: a complex value rotating at `frequency` (rad/s) and growing at `growth_rate`
/// (1/s; decaying when negative), advanced in steps of time, with the traces of its time,
/// real and imaginary parts since it was made or cleared.
///
/// The frequency and growth rate are set by name, so they cannot be swapped:
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::plot::Phasor;
/// use resonance::prelude::*;
///
/// let mut p = Phasor::new(Complex::new(1.0, 1.0))
///     .with_frequency(2.0)
///     .with_growth_rate(-0.5);
/// for _ in 0..10 {
///     p.advance(0.1);
/// }
/// assert!((p.time() - 1.0).abs() < 1e-12);
/// // radius sqrt(2) e^(-0.5), angle pi/4 + 2 rad
/// assert!((p.radius() - 2f64.sqrt() * (-0.5f64).exp()).abs() < 1e-12);
/// assert!((p.angle() - (PI / 4.0 + 2.0)).abs() < 1e-12);
/// assert_eq!(p.trace_t().len(), 10);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Phasor {
    init: Complex<f64>,
    frequency: f64,
    growth_rate: f64,
    t: f64,
    radius: f64,
    angle: f64,
    trace_t: Vec<f64>,
    trace_re: Vec<f64>,
    trace_im: Vec<f64>,
}

impl Phasor {
    /// A phasor starting at `init` (real and imaginary parts), not rotating or growing
    /// until [`with_frequency`](Phasor::with_frequency) and
    /// [`with_growth_rate`](Phasor::with_growth_rate) say so; time 0, empty traces.
    pub fn new(init: Complex<f64>) -> Self {
        Self {
            init,
            frequency: 0.0,
            growth_rate: 0.0,
            t: 0.0,
            radius: init.norm(),
            angle: init.arg(),
            trace_t: Vec::new(),
            trace_re: Vec::new(),
            trace_im: Vec::new(),
        }
    }

    /// The rotation rate in rad/s (counterclockwise when positive).
    pub fn with_frequency(mut self, frequency: f64) -> Self {
        self.frequency = frequency;
        self
    }

    /// The exponential growth rate in 1/s (decay when negative).
    pub fn with_growth_rate(mut self, growth_rate: f64) -> Self {
        self.growth_rate = growth_rate;
        self
    }

    /// The phasor of one eigenvector component and its eigenvalue λ: it starts at the
    /// component, rotates at Im(λ) and grows at Re(λ), so its real part is that
    /// component's share of the mode's motion.
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::plot::Phasor;
    /// use resonance::prelude::*;
    ///
    /// let building = resonance::systems::four_story_building();
    /// let modes = building.damped_modes()?;
    /// let first = &modes.modes()[0];
    /// let p = Phasor::from_eig(first.shape()[3], first.eigenvalue);
    /// assert_eq!(p.frequency(), first.eigenvalue.im);
    /// assert_eq!(p.growth_rate(), first.eigenvalue.re);
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn from_eig(component: Complex<f64>, eigenvalue: Complex<f64>) -> Self {
        Self::new(component)
            .with_frequency(eigenvalue.im)
            .with_growth_rate(eigenvalue.re)
    }

    /// Advances the phasor by `dt` seconds: its radius grows by e^(growth rate · dt), its
    /// angle turns by frequency · dt, and the new time, real and imaginary parts are
    /// appended to the traces.
    pub fn advance(&mut self, dt: f64) {
        self.t += dt;
        self.radius *= (self.growth_rate * dt).exp();
        self.angle += self.frequency * dt;
        self.trace_t.push(self.t);
        self.trace_re.push(self.re());
        self.trace_im.push(self.im());
    }

    /// Back to the initial value at time 0, with empty traces.
    pub fn clear(&mut self) {
        self.t = 0.0;
        self.radius = self.init.norm();
        self.angle = self.init.arg();
        self.trace_t.clear();
        self.trace_re.clear();
        self.trace_im.clear();
    }

    /// The time since the phasor was made or cleared, in seconds.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The current value.
    pub fn value(&self) -> Complex<f64> {
        Complex::from_polar(self.radius, self.angle)
    }

    /// The current real part.
    pub fn re(&self) -> f64 {
        self.radius * self.angle.cos()
    }

    /// The current imaginary part.
    pub fn im(&self) -> f64 {
        self.radius * self.angle.sin()
    }

    /// The current radius (length).
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The current angle in radians, counted on from the initial angle without wrapping.
    pub fn angle(&self) -> f64 {
        self.angle
    }

    /// The initial value.
    pub fn initial(&self) -> Complex<f64> {
        self.init
    }

    /// The rotation rate in rad/s.
    pub fn frequency(&self) -> f64 {
        self.frequency
    }

    /// The growth rate in 1/s.
    pub fn growth_rate(&self) -> f64 {
        self.growth_rate
    }

    /// The times after each advance, in seconds.
    pub fn trace_t(&self) -> &[f64] {
        &self.trace_t
    }

    /// The real parts after each advance.
    pub fn trace_re(&self) -> &[f64] {
        &self.trace_re
    }

    /// The imaginary parts after each advance.
    pub fn trace_im(&self) -> &[f64] {
        &self.trace_im
    }
}
