//! What every animation is to its writers: a number of same-sized frames rendered on
//! demand, the time each shows, and when each is shown during playback. The frame
//! times of a trajectory resampled at a frame rate, and the GIF delays of a playback, are
//! computed here once for every kind of animation.

use std::path::Path;
use std::time::Duration;

use crate::error::{Error, Result};

/// The most frames an animation may have: at 30 frames per second, five and a half
/// minutes, far more than a vibration needs, and a bound on the memory and the file size.
pub const MAX_FRAMES: usize = 10_000;

/// The fastest frame rate a GIF plays, in frames per second.
pub const GIF_MAX_FPS: f64 = 50.0;

/// When an animation's frames show: the time each shows (in the model's seconds) and the
/// instant it is shown (seconds of playback at normal speed from the first frame; one
/// more instant ends the last frame).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Timing {
    pub times: Vec<f64>,
    pub instants: Vec<f64>,
}

/// Whether an animation starts again after its last frame, and the pause before it does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Looping {
    pub repeat: bool,
    pub delay: Duration,
}

/// What the GIF writer and the HTML player need of an animation. `Sync`, so frames may be
/// rendered on several threads.
pub(crate) trait Frames: Sync {
    /// The frame size in pixels.
    fn pixels(&self) -> (u32, u32);
    /// The times and playback.
    fn timing(&self) -> &Timing;
    /// The RGB pixels of frame `i`, row by row.
    fn rgb(&self, i: usize) -> Result<Vec<u8>>;
    /// What to do when the frames come faster than a GIF can play.
    fn gif_hint(&self) -> String;
    /// The page title of the HTML player.
    fn title(&self) -> String;
}

impl<T: Frames> Frames for &T {
    fn pixels(&self) -> (u32, u32) {
        (*self).pixels()
    }
    fn timing(&self) -> &Timing {
        (*self).timing()
    }
    fn rgb(&self, i: usize) -> Result<Vec<u8>> {
        (*self).rgb(i)
    }
    fn gif_hint(&self) -> String {
        (*self).gif_hint()
    }
    fn title(&self) -> String {
        (*self).title()
    }
}

/// Reports frame `i` of `n` done (from 1 to `n`).
pub(crate) type Progress<'a> = &'a mut dyn FnMut(usize, usize);

/// The frame times of a trajectory from `start` to `end` at `fps` frames per second: one
/// frame every 1/fps from the first time, the last at or before the last time (1 s at
/// 100 Hz gives 31 frames at 30 fps). Each time is `start + k / fps`, so none drifts.
pub(crate) fn frame_times(what: &'static str, start: f64, end: f64, fps: f64) -> Result<Vec<f64>> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(Error::PlotData {
            what,
            why: format!(
                "the frame rate must be a positive number of frames per second, and it is {}; 30 is usual",
                crate::error::num(fps)
            ),
        });
    }
    let span = (end - start) * fps;
    // A span a rounding error short of a whole number of frames still ends on a frame.
    let last = (span + 1e-9 * span.max(1.0)).floor();
    if last + 1.0 > MAX_FRAMES as f64 {
        return Err(Error::PlotData {
            what,
            why: format!(
                "{} s at {} frames per second would be {} frames, and an animation has at most {MAX_FRAMES}; lower the frame rate or animate a part of the trajectory (`trajectory.between(start, end)?`)",
                crate::error::num(end - start),
                crate::error::num(fps),
                last + 1.0
            ),
        });
    }
    Ok((0..=last as usize)
        .map(|k| (start + k as f64 / fps).min(end))
        .collect())
}

/// Checks that sample times are finite and strictly increase, naming the first that is not.
pub(crate) fn check_times(what: &'static str, t: &[f64], of: &str) -> Result<()> {
    if t.is_empty() {
        return Err(Error::PlotData {
            what,
            why: format!("{of} has no times; compute a response first"),
        });
    }
    crate::plot::axes::check_finite(t, |i| format!("time {i} of {of}"))?;
    if let Some(i) = (1..t.len()).find(|&i| t[i] <= t[i - 1]) {
        return Err(Error::PlotData {
            what,
            why: format!(
                "the times of {of} must increase, but time {i} ({} s) is not after time {} ({} s)",
                crate::error::num(t[i]),
                i - 1,
                crate::error::num(t[i - 1])
            ),
        });
    }
    Ok(())
}

/// The GIF delay of each frame, in whole hundredths of a second: frame `k` lasts from
/// hundredth ⌊100 s_k⌋ to ⌊100 s_(k+1)⌋ of its playback instants, so the delays never
/// drift from the true times (30 fps plays 3, 3, 4, 3, 3, 4, ...). The pause before a
/// repeat is added to the last frame. Frames shorter than 1/50 s are refused.
pub(crate) fn gif_delays(frames: &dyn Frames, looping: Looping) -> Result<Vec<u16>> {
    let s = &frames.timing().instants;
    let shortest = s
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    if shortest < (1.0 - 1e-9) / GIF_MAX_FPS {
        return Err(Error::GifFrameRate {
            // Rounded to a thousandth: instants differ from whole rates by rounding errors.
            fps: (1000.0 / shortest).round() / 1000.0,
            hint: frames.gif_hint(),
        });
    }
    let hundredth = |x: f64| (100.0 * x + 1e-6).floor();
    let mut delays: Vec<u16> = s
        .windows(2)
        .map(|w| (hundredth(w[1]) - hundredth(w[0])).min(u16::MAX as f64) as u16)
        .collect();
    if let Some(last) = delays.last_mut() {
        let pause = (looping.delay.as_secs_f64() * 100.0).round();
        *last = (*last as f64 + pause).min(u16::MAX as f64) as u16;
    }
    Ok(delays)
}

/// The formats an animation is written in, chosen by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AnimationFormat {
    /// An animated GIF, `.gif`: plays anywhere an image shows (a README, slides).
    Gif,
    /// A self-contained HTML player, `.html`: play, pause, loop, a time slider, speed.
    Html,
}

impl AnimationFormat {
    /// The format named by the extension of `path` (`.gif`, or `.html` / `.htm`, any case).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::plot::AnimationFormat;
    /// assert_eq!(AnimationFormat::from_path("out/sway.GIF")?, AnimationFormat::Gif);
    /// assert!(AnimationFormat::from_path("sway.mp4").is_err());
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        match crate::plot::output::lowercase_extension(path).as_deref() {
            Some("gif") => Ok(AnimationFormat::Gif),
            Some("html" | "htm") => Ok(AnimationFormat::Html),
            _ => Err(Error::UnknownAnimationFormat {
                path: path.display().to_string(),
            }),
        }
    }
}

/// Renders every frame, in order, handing each to `each` and reporting progress. Frames
/// are rendered on up to as many threads as the machine has cores, a batch at a time, so
/// memory holds at most one frame per thread beyond the one being written.
pub(crate) fn render_each(
    frames: &dyn Frames,
    progress: Progress<'_>,
    mut each: impl FnMut(usize, Vec<u8>) -> Result<()>,
) -> Result<()> {
    let n = frames.timing().times.len();
    let threads = std::thread::available_parallelism()
        .map(|c| c.get())
        .unwrap_or(1)
        .clamp(1, 8)
        .min(n.max(1));
    let mut start = 0;
    while start < n {
        let end = (start + threads).min(n);
        let batch: Vec<Result<Vec<u8>>> = if threads == 1 {
            vec![frames.rgb(start)]
        } else {
            std::thread::scope(|scope| {
                let handles: Vec<_> = (start..end)
                    .map(|i| scope.spawn(move || frames.rgb(i)))
                    .collect();
                handles
                    .into_iter()
                    .map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
                    .collect()
            })
        };
        for (i, rgb) in (start..end).zip(batch) {
            each(i, rgb?)?;
            progress(i + 1, n);
        }
        start = end;
    }
    Ok(())
}

/// Writes an animation to `path` as GIF or HTML by its extension, rendered completely in
/// memory first so that a failure leaves no file behind.
pub(crate) fn save(
    frames: &dyn Frames,
    looping: Looping,
    path: &Path,
    progress: Progress<'_>,
) -> Result<()> {
    let bytes = match AnimationFormat::from_path(path)? {
        AnimationFormat::Gif => super::gif_file::to_gif(frames, looping, progress)?,
        AnimationFormat::Html => super::player::to_html(frames, looping, progress)?.into_bytes(),
    };
    std::fs::write(path, bytes).map_err(|source| Error::Io {
        path: path.display().to_string(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_frame_per_period_from_the_first_time() {
        let t = frame_times("test", 0.0, 1.0, 30.0).unwrap();
        assert_eq!(t.len(), 31);
        assert!(t.iter().enumerate().all(|(k, &x)| x == k as f64 / 30.0));
        // The last frame at or before the last time.
        let t = frame_times("test", 2.0, 3.05, 10.0).unwrap();
        assert_eq!(t.len(), 11);
        assert!((t[10] - 3.0).abs() < 1e-15);
        // 0.1 s * 30 = 3.0000000000000004 frames and 0.3 * 10 = 2.9999999999999996: both end on a frame.
        assert_eq!(frame_times("test", 0.0, 0.3, 10.0).unwrap().len(), 4);
        assert_eq!(frame_times("test", 0.0, 0.1, 30.0).unwrap().len(), 4);
        assert_eq!(frame_times("test", 1.0, 1.0, 30.0).unwrap(), vec![1.0]);
        for fps in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(frame_times("test", 0.0, 1.0, fps).is_err());
        }
        assert_eq!(
            frame_times("configuration animation", 0.0, 1000.0, 30.0).unwrap_err().to_string(),
            "cannot draw the configuration animation: 1000 s at 30 frames per second would be 30001 frames, and an animation has at most 10000; lower the frame rate or animate a part of the trajectory (`trajectory.between(start, end)?`)"
        );
    }
}
