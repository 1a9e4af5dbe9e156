//! [`PhasorAnimation`]: phasors turning in the s-plane above, their real parts against
//! time running downwards below, the two real axes lined up.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::frames::{check_times, Frames, Timing, MAX_FRAMES};
use super::{Phasor, Playback};
use crate::error::{Error, Result};
use crate::plot::axes::{self, desc_font, label_font, AxisSpec};
use crate::plot::clip::Clip;
use crate::plot::output::{fail, to_rgb, Draw};

const WHAT: &str = "phasor animation";

/// The phasors' colours in order: matplotlib's Set1 as the original uses it (ten samples
/// of its nine colours, so the grey comes twice), with its yellow darkened to gold, which
/// reads on white.
const SET1: [RGBColor; 10] = [
    RGBColor(228, 26, 28),
    RGBColor(55, 126, 184),
    RGBColor(77, 175, 74),
    RGBColor(152, 78, 163),
    RGBColor(255, 127, 0),
    RGBColor(204, 163, 0),
    RGBColor(166, 86, 40),
    RGBColor(247, 129, 191),
    RGBColor(153, 153, 153),
    RGBColor(153, 153, 153),
];

/// Width of the tick-label area left of both panels, so that their real axes line up.
const Y_AREA: u32 = 100;

/// The animation of rotating phasors, as in the course's phasor demonstrations: above,
/// the s-plane with each phasor as a thick vector, a dot at its tip, a thin line from the
/// tip down to the bottom of the plane and the trace of the tip; below, each real part
/// against time running downwards (the real axes line up), with a dot at the current
/// value, a thin line from the first time to it and its trace.
///
/// Frame `k` shows the phasors at `t[k]`, advanced from their initial values at `t[0]`,
/// and plays for `time_stretch · (t[k+1] − t[k])` seconds (a stretch above 1 slows the
/// animation down without changing the time axis).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::plot::{Phasor, PhasorAnimation};
/// use resonance::prelude::*;
///
/// // A decaying mode: λ = -0.5 ± 2i, its two conjugate phasors and their real sum.
/// let t: Vec<f64> = (0..=150).map(|k| k as f64 * 0.04).collect();
/// let a = Phasor::new(Complex::new(0.5, 0.0)).with_frequency(2.0).with_growth_rate(-0.5);
/// let b = Phasor::new(Complex::new(0.5, 0.0)).with_frequency(-2.0).with_growth_rate(-0.5);
/// let animation = PhasorAnimation::new(&t, &[a, b])?
///     .re_range(-1.0, 1.0)
///     .im_range(-1.0, 1.0)
///     .time_stretch(2.0); // half speed
/// assert_eq!(animation.len(), 151);
/// animation.save(std::env::temp_dir().join("phasors.html"))?;
/// # Ok::<(), resonance::Error>(())
/// ```
pub struct PhasorAnimation {
    t: Vec<f64>,
    phasors: Vec<Phasor>,
    re_range: (f64, f64),
    im_range: (f64, f64),
    time_stretch: f64,
    size: (u32, u32),
    playback: Playback,
}

impl PhasorAnimation {
    /// An animation of `phasors` at the times `t` (in seconds, increasing; one frame per
    /// time), with the original's defaults: both axes from −1 to 1, repeating, no delay
    /// before a repeat, time stretch 1; 640x720 pixels.
    pub fn new(t: &[f64], phasors: &[Phasor]) -> Result<Self> {
        check_times(WHAT, t, "the phasor animation")?;
        if t.len() > MAX_FRAMES {
            return Err(Error::PlotData {
                what: WHAT,
                why: format!(
                    "{} times would be {} frames, and an animation has at most {MAX_FRAMES}; use fewer times",
                    t.len(),
                    t.len()
                ),
            });
        }
        if phasors.is_empty() {
            return Err(Error::PlotData {
                what: WHAT,
                why: "no phasors were given; pass at least one, for example `&[Phasor::new(Complex::new(1.0, 0.0)).with_frequency(2.0)]`".to_string(),
            });
        }
        for (j, p) in phasors.iter().enumerate() {
            for (name, v) in [
                ("initial real part", p.initial().re),
                ("initial imaginary part", p.initial().im),
                ("frequency", p.frequency()),
                ("growth rate", p.growth_rate()),
            ] {
                crate::error::finite(|| format!("the {name} of phasor {j}"), v)?;
            }
        }
        Ok(Self {
            t: t.to_vec(),
            phasors: phasors.to_vec(),
            re_range: (-1.0, 1.0),
            im_range: (-1.0, 1.0),
            time_stretch: 1.0,
            size: (640, 720),
            playback: Playback::default(),
        })
    }

    /// The limits of the real axis (both panels); default (−1, 1).
    pub fn re_range(mut self, low: f64, high: f64) -> Self {
        self.re_range = (low, high);
        self
    }

    /// The limits of the imaginary axis; default (−1, 1).
    pub fn im_range(mut self, low: f64, high: f64) -> Self {
        self.im_range = (low, high);
        self
    }

    /// How many seconds of playback one second of `t` takes (default 1); 2 plays at half
    /// speed. The time axis is unchanged.
    pub fn time_stretch(mut self, stretch: f64) -> Self {
        self.time_stretch = stretch;
        self
    }

    /// The frame size in pixels (width, height), each from 100 to 10000.
    pub fn size(mut self, width: u32, height: u32) -> Self {
        self.size = (width, height);
        self
    }

    /// The number of frames: one per time.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are no frames (never: at least one time is required).
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The time of each frame, in seconds.
    pub fn frame_times(&self) -> &[f64] {
        &self.t
    }

    /// Frame `i` alone, as the bytes of a PNG file.
    pub fn frame_png(&self, i: usize) -> Result<Vec<u8>> {
        let frames = self.prepared()?;
        if i >= self.t.len() {
            return Err(Error::PlotData {
                what: WHAT,
                why: format!(
                    "it has {}, numbered from 0, so there is no frame {i}",
                    crate::error::count(&self.t.len(), "frame", "frames")
                ),
            });
        }
        crate::plot::output::png_from_rgb(&frames.rgb(i)?, self.size)
    }

    /// Checks the options and computes every phasor at every frame time.
    fn prepared(&self) -> Result<PhasorFrames> {
        crate::plot::output::check_size(self.size)?;
        for (name, (a, b)) in [("re_range", self.re_range), ("im_range", self.im_range)] {
            crate::error::finite(|| format!("the lower limit of {name}"), a)?;
            crate::error::finite(|| format!("the upper limit of {name}"), b)?;
            if b <= a {
                return Err(Error::PlotData {
                    what: WHAT,
                    why: format!(
                        "{name}({}, {}) must increase; give the lower limit first",
                        crate::error::num(a),
                        crate::error::num(b)
                    ),
                });
            }
        }
        let s = self.time_stretch;
        if !(s.is_finite() && s > 0.0) {
            return Err(Error::PlotData {
                what: WHAT,
                why: format!(
                    "the time stretch must be a positive number, and it is {}; 1 plays in real time, 2 at half speed",
                    crate::error::num(s)
                ),
            });
        }
        let t = &self.t;
        let states = self
            .phasors
            .iter()
            .enumerate()
            .map(|(j, p)| {
                let mut p = p.clone();
                p.clear();
                let mut path = Vec::with_capacity(t.len());
                for (k, &tk) in t.iter().enumerate() {
                    if k > 0 {
                        p.advance(tk - t[k - 1]);
                    }
                    for v in [p.re(), p.im()] {
                        crate::error::finite(
                            || format!("phasor {j} at t = {} s (it grew without bound; narrow the times or lower its growth rate)", crate::error::num(tk)),
                            v,
                        )?;
                    }
                    path.push((p.re(), p.im()));
                }
                Ok(path)
            })
            .collect::<Result<Vec<_>>>()?;
        let n = t.len();
        let last = if n > 1 { t[n - 1] - t[n - 2] } else { 0.1 };
        let mut instants: Vec<f64> = t.iter().map(|&tk| (tk - t[0]) * s).collect();
        instants.push(instants[n - 1] + last * s);
        Ok(PhasorFrames {
            timing: Timing {
                times: t.clone(),
                instants,
            },
            states,
            re_range: self.re_range,
            im_range: self.im_range,
            size: self.size,
        })
    }
}

super::animation_methods!(PhasorAnimation);

impl std::fmt::Debug for PhasorAnimation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PhasorAnimation")
            .field("frames", &self.t.len())
            .field("phasors", &self.phasors)
            .field("re_range", &self.re_range)
            .field("im_range", &self.im_range)
            .field("time_stretch", &self.time_stretch)
            .field("size", &self.size)
            .field("playback", &self.playback)
            .finish()
    }
}

/// The phasors at every frame time, ready to draw.
struct PhasorFrames {
    timing: Timing,
    /// Per phasor, (re, im) at each frame time.
    states: Vec<Vec<(f64, f64)>>,
    re_range: (f64, f64),
    im_range: (f64, f64),
    size: (u32, u32),
}

/// One frame of a phasor animation, as a picture.
struct PhasorFrame<'a> {
    frames: &'a PhasorFrames,
    i: usize,
}

impl Frames for PhasorFrames {
    fn pixels(&self) -> (u32, u32) {
        self.size
    }

    fn timing(&self) -> &Timing {
        &self.timing
    }

    fn rgb(&self, i: usize) -> Result<Vec<u8>> {
        to_rgb(&PhasorFrame { frames: self, i })
    }

    fn gif_hint(&self) -> String {
        let t = &self.timing.times;
        let dt = t
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        format!(
            "space the times at least 1/50 s apart, or slow the animation down with `.time_stretch({})` (each frame then plays for at least 1/50 s), or write the HTML player, which plays any rate (`.save(\"phasors.html\")`)",
            crate::error::num((0.02 / dt * 1000.0 - 1e-6).ceil() / 1000.0)
        )
    }

    fn title(&self) -> String {
        "Phasor animation".to_string()
    }
}

impl Draw for PhasorFrame<'_> {
    fn pixels(&self) -> (u32, u32) {
        self.frames.size
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, bitmap: bool) -> Result<()> {
        let f = self.frames;
        let i = self.i;
        let t = &f.timing.times;
        let (_, h) = f.size;
        let (top, bottom) = root.split_vertically((h as f64 / 3.0).round() as i32);
        let (re, im) = (f.re_range, f.im_range);
        let span = axes::padded((t[0], t[t.len() - 1]), 0.0);

        // The s-plane.
        let mut chart = ChartBuilder::on(&top)
            .margin_top(12)
            .margin_left(8)
            .margin_right(20)
            .x_label_area_size(8)
            .y_label_area_size(Y_AREA)
            .build_cartesian_2d(
                AxisSpec::linear(re, None).ranged(),
                AxisSpec::linear(im, None).ranged(),
            )
            .map_err(fail)?;
        let number = |v: &f64| axes::short_number(*v);
        let none = |_: &f64| String::new();
        chart
            .configure_mesh()
            .bold_line_style(RGBColor(225, 225, 225))
            .label_style(label_font())
            .axis_desc_style(desc_font())
            .x_label_formatter(&none)
            .y_label_formatter(&number)
            .y_desc("Im")
            .draw()
            .map_err(fail)?;
        let plane = Clip {
            xa: re.0,
            xb: re.1,
            ya: im.0,
            yb: im.1,
        };
        for (j, path) in f.states.iter().enumerate() {
            let color = SET1[j % SET1.len()];
            let (x, y) = path[i];
            lines(&mut chart, &plane, &path[..=i], color, 1.0, bitmap)?;
            lines(&mut chart, &plane, &[(x, y), (x, im.0)], color, 1.0, bitmap)?;
            lines(
                &mut chart,
                &plane,
                &[(0.0, 0.0), (x, y)],
                color,
                3.0,
                bitmap,
            )?;
            dot(&mut chart, &plane, (x, y), color)?;
        }
        let time = format!("t = {:.3} s", t[i]);
        chart
            .draw_series(std::iter::once(
                EmptyElement::at((re.1, im.1))
                    + Text::new(
                        time,
                        (-8, 6),
                        label_font().pos(Pos::new(HPos::Right, VPos::Top)),
                    ),
            ))
            .map_err(fail)?;

        // The real parts against time, running downwards.
        let time_axis = AxisSpec {
            range: (span.1, span.0),
            ..AxisSpec::linear(span, None)
        };
        let mut chart = ChartBuilder::on(&bottom)
            .margin_top(6)
            .margin_left(8)
            .margin_right(20)
            .margin_bottom(6)
            .x_label_area_size(60)
            .y_label_area_size(Y_AREA)
            .build_cartesian_2d(AxisSpec::linear(re, None).ranged(), time_axis.ranged())
            .map_err(fail)?;
        chart
            .configure_mesh()
            .bold_line_style(RGBColor(225, 225, 225))
            .label_style(label_font())
            .axis_desc_style(desc_font())
            .x_label_formatter(&number)
            .y_label_formatter(&number)
            .x_desc("Re")
            .y_desc("Time [s]")
            .draw()
            .map_err(fail)?;
        let history = Clip {
            xa: re.0,
            xb: re.1,
            ya: span.0,
            yb: span.1,
        };
        for (j, path) in f.states.iter().enumerate() {
            let color = SET1[j % SET1.len()];
            let trace: Vec<(f64, f64)> =
                path[..=i].iter().zip(t).map(|(p, &tk)| (p.0, tk)).collect();
            let x = path[i].0;
            lines(&mut chart, &history, &trace, color, 1.0, bitmap)?;
            lines(
                &mut chart,
                &history,
                &[(x, t[0]), (x, t[i])],
                color,
                1.0,
                bitmap,
            )?;
            dot(&mut chart, &history, (x, t[i]), color)?;
        }
        Ok(())
    }
}

type Chart<'a, DB> =
    ChartContext<'a, DB, plotters::coord::cartesian::Cartesian2d<axes::Ticked, axes::Ticked>>;

/// A polyline clipped to the axes.
fn lines<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    clip: &Clip,
    points: &[(f64, f64)],
    color: RGBColor,
    width: f64,
    bitmap: bool,
) -> Result<()> {
    for piece in clip.polyline(points) {
        axes::draw_curve(chart, &piece, color, width, bitmap)?;
    }
    Ok(())
}

/// A dot at a phasor's tip or current value, when it is inside the axes.
fn dot<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    clip: &Clip,
    at: (f64, f64),
    color: RGBColor,
) -> Result<()> {
    if clip.contains(at) {
        chart
            .draw_series(std::iter::once(Circle::new(at, 5, color.filled())))
            .map_err(fail)?;
    }
    Ok(())
}
