//! [`ConfigurationAnimation`]: a system's configuration drawing over a trajectory in hand,
//! one frame every 1/fps.

use super::frames::{check_times, frame_times, Frames, Timing};
use super::Playback;
use crate::error::{Error, Result};
use crate::model::Model;
use crate::plot::canvas::Canvas;
use crate::plot::drawing::{draw, Source};
use crate::plot::output::{to_rgb, Draw};
use crate::trajectory::Trajectory;

const WHAT: &str = "configuration animation";

/// The configuration drawing of a system over a trajectory, as an animated GIF or a
/// self-contained HTML player. Made by
/// [`ConfigurationDrawing::animate_configuration`](crate::plot::ConfigurationDrawing::animate_configuration).
///
/// The trajectory is resampled to exactly one frame every 1/fps from its first time, the
/// last at or before its last time (1 s at 100 Hz gives 31 frames at 30 fps). The values
/// at a frame time are interpolated linearly between samples; `X__hist` and `X__futr`
/// arguments get the full-rate samples before and after it, so trails stay smooth. Each
/// frame is drawn once, when the animation is made, by the system's one drawing function;
/// axis limits the drawing leaves open are fixed to what every frame needs, so the axes
/// hold still, and every frame has the first frame's size (or the one given with
/// [`size`](ConfigurationAnimation::size)).
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::prelude::*;
///
/// let mut sys = resonance::systems::mass_spring_damper();
/// sys.set_constant("damping", 1.0)?;
/// sys.set_coordinate("position", 0.1)?;
/// let trajectory = sys.free_response(1.0)?; // 101 samples at 100 Hz
/// let animation = sys.animate_configuration(&trajectory, 30.0)?;
/// assert_eq!(animation.len(), 31);
/// assert_eq!(animation.frame_times()[3], 0.1);
/// # #[cfg(not(miri))] {
/// let out = std::env::temp_dir();
/// animation
///     .size(320, 240)
///     .progress(|i, n| if i == n { println!("wrote {n} frames") })
///     .save(out.join("msd.gif"))?; // or "msd.html": a player with a time slider
/// # }
/// # Ok::<(), resonance::Error>(())
/// ```
pub struct ConfigurationAnimation {
    frames: ConfigurationFrames,
    playback: Playback,
}

/// The part of the animation its writers share between threads.
struct ConfigurationFrames {
    canvases: Vec<Canvas>,
    timing: Timing,
    fps: f64,
}

/// Adds where a frame's drawing failed to its error.
fn in_frame(e: Error, i: usize, time: f64) -> Error {
    let at = format!(
        " (frame {i}, at t = {} s; check the drawing function for that state)",
        crate::error::num(time)
    );
    match e {
        Error::NonFinite { what, value } => Error::NonFinite {
            what: format!("{what}{at}"),
            value,
        },
        Error::PlotData { what, why } => Error::PlotData {
            what,
            why: format!("{why}{at}"),
        },
        other => other,
    }
}

impl ConfigurationAnimation {
    /// Draws every frame of `model`'s drawing over `trajectory` at `fps`.
    pub(crate) fn new(model: &Model, trajectory: &Trajectory, fps: f64) -> Result<Self> {
        if !model.has_configuration_drawing() {
            return Err(Error::NoConfigurationDrawing);
        }
        let t = trajectory.time();
        check_times(WHAT, t, "the trajectory")?;
        let times = frame_times(WHAT, t[0], t[t.len() - 1], fps)?;
        let mut canvases = times
            .iter()
            .enumerate()
            .map(|(i, &time)| {
                draw(model, Source::At(trajectory, time)).map_err(|e| in_frame(e, i, time))
            })
            .collect::<Result<Vec<_>>>()?;
        fix_limits(&mut canvases);
        let size = canvases[0].size();
        for (i, c) in canvases.iter_mut().enumerate() {
            c.set_size(size.0, size.1);
            c.check().map_err(|e| in_frame(e, i, times[i]))?;
        }
        let n = times.len();
        let instants = (0..=n).map(|k| k as f64 / fps).collect();
        Ok(Self {
            frames: ConfigurationFrames {
                canvases,
                timing: Timing { times, instants },
                fps,
            },
            playback: Playback::default(),
        })
    }

    /// The frame times in seconds: one every 1/fps from the trajectory's first time.
    pub fn frame_times(&self) -> &[f64] {
        &self.frames.timing.times
    }

    /// The number of frames.
    pub fn len(&self) -> usize {
        self.frames.canvases.len()
    }

    /// Whether there are no frames (never: a trajectory has at least one time).
    pub fn is_empty(&self) -> bool {
        self.frames.canvases.is_empty()
    }

    /// The frames per second asked for.
    pub fn fps(&self) -> f64 {
        self.frames.fps
    }

    /// The drawing of frame `i` (to check one, or save it as a still picture).
    pub fn frame(&self, i: usize) -> Option<&Canvas> {
        self.frames.canvases.get(i)
    }

    /// Sets the frame size in pixels (width, height), each from 100 to 10000; without it,
    /// every frame has the first frame's size (the drawing's own, or one fitted to its
    /// limits).
    pub fn size(mut self, width: u32, height: u32) -> Self {
        for c in &mut self.frames.canvases {
            c.set_size(width, height);
        }
        self
    }

    fn prepared(&self) -> Result<&ConfigurationFrames> {
        Ok(&self.frames)
    }
}

super::animation_methods!(ConfigurationAnimation);

impl std::fmt::Debug for ConfigurationAnimation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let t = &self.frames.timing.times;
        f.debug_struct("ConfigurationAnimation")
            .field("frames", &t.len())
            .field("fps", &self.frames.fps)
            .field("from", &t[0])
            .field("to", &t[t.len() - 1])
            .field("size", &self.frames.canvases[0].size())
            .field("playback", &self.playback)
            .finish()
    }
}

/// Fixes the axis limits a drawing leaves open to the extent of every frame, so the axes
/// do not jump from frame to frame.
fn fix_limits(canvases: &mut [Canvas]) {
    let union = |a: (f64, f64), b: (f64, f64)| (a.0.min(b.0), a.1.max(b.1));
    let mut x: Option<(f64, f64)> = None;
    let mut y: Option<(f64, f64)> = None;
    for c in canvases.iter() {
        let (cx, cy) = c.limits();
        if c.xlim.is_none() {
            x = Some(x.map_or(cx, |x| union(x, cx)));
        }
        if c.ylim.is_none() {
            y = Some(y.map_or(cy, |y| union(y, cy)));
        }
    }
    for c in canvases.iter_mut() {
        if let (None, Some((a, b))) = (c.xlim, x) {
            c.xlim(a, b);
        }
        if let (None, Some((a, b))) = (c.ylim, y) {
            c.ylim(a, b);
        }
    }
}

impl Frames for ConfigurationFrames {
    fn pixels(&self) -> (u32, u32) {
        self.canvases[0].size()
    }

    fn timing(&self) -> &Timing {
        &self.timing
    }

    fn rgb(&self, i: usize) -> Result<Vec<u8>> {
        to_rgb(&self.canvases[i]).map_err(|e| in_frame(e, i, self.timing.times[i]))
    }

    fn gif_hint(&self) -> String {
        "animate at 50 frames per second or fewer (`sys.animate_configuration(&trajectory, 30.0)`), or write the HTML player, which plays any rate (`.save(\"animation.html\")`)".to_string()
    }

    fn title(&self) -> String {
        self.canvases[0]
            .title
            .clone()
            .unwrap_or_else(|| "Configuration animation".to_string())
    }
}
