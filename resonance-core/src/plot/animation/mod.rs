//! Animations: a system's configuration drawing over a trajectory, and rotating phasors.
//!
//! - [`Phasor`] (always compiled): a complex number rotating at a frequency and growing
//!   at a rate, with the traces of its time, real and imaginary parts.
//! - With the `plot` feature: [`ConfigurationAnimation`]
//!   ([`ConfigurationDrawing::animate_configuration`](crate::plot::ConfigurationDrawing::animate_configuration))
//!   and [`PhasorAnimation`], each written as an animated GIF or a self-contained HTML
//!   player by the file extension ([`AnimationFormat`]).
//!
//! The pieces: `frames` (what every animation is to its writers, the frame times and the
//! GIF delays), `gif_file` (the GIF encoder and its palettes), `player` (the HTML player,
//! with `player.js` and `player.css`), `configuration` and `phasor_plot` (the two
//! animations), `phasor` (the phasor itself).

mod phasor;

#[cfg(feature = "plot")]
mod configuration;
#[cfg(feature = "plot")]
mod frames;
#[cfg(feature = "plot")]
mod gif_file;
#[cfg(feature = "plot")]
mod phasor_plot;
#[cfg(feature = "plot")]
mod player;

pub use phasor::Phasor;

#[cfg(feature = "plot")]
pub use configuration::ConfigurationAnimation;
#[cfg(feature = "plot")]
pub use frames::{AnimationFormat, GIF_MAX_FPS, MAX_FRAMES};
#[cfg(feature = "plot")]
pub use phasor_plot::PhasorAnimation;

/// The options every animation has: repetition, and the progress callback.
#[cfg(feature = "plot")]
pub(crate) struct Playback {
    pub repeat: bool,
    pub repeat_delay: std::time::Duration,
    #[allow(clippy::type_complexity)]
    pub progress: std::cell::RefCell<Option<Box<dyn FnMut(usize, usize) + Send>>>,
}

#[cfg(feature = "plot")]
impl Default for Playback {
    fn default() -> Self {
        Self {
            repeat: true,
            repeat_delay: std::time::Duration::ZERO,
            progress: std::cell::RefCell::new(None),
        }
    }
}

#[cfg(feature = "plot")]
impl std::fmt::Debug for Playback {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Playback")
            .field("repeat", &self.repeat)
            .field("repeat_delay", &self.repeat_delay)
            .field("progress", &self.progress.borrow().is_some())
            .finish()
    }
}

#[cfg(feature = "plot")]
impl Playback {
    fn looping(&self) -> frames::Looping {
        frames::Looping {
            repeat: self.repeat,
            delay: self.repeat_delay,
        }
    }

    /// Runs `write` with the progress callback, or one that does nothing.
    fn with_progress<T>(&self, write: impl FnOnce(frames::Progress<'_>) -> T) -> T {
        let mut callback = self.progress.borrow_mut();
        match callback.as_mut() {
            Some(f) => write(f.as_mut()),
            None => write(&mut |_, _| {}),
        }
    }
}

/// Adds the options and writers every animation shares to a type with a `playback`
/// field and a `prepared(&self) -> Result<impl Frames>` method.
#[cfg(feature = "plot")]
macro_rules! animation_methods {
    ($t:ty) => {
        impl $t {
            /// Whether the animation starts again after its last frame (default true). A
            /// GIF then loops forever; the HTML player's Loop box starts ticked.
            pub fn repeat(mut self, repeat: bool) -> Self {
                self.playback.repeat = repeat;
                self
            }

            /// The pause after the last frame before the animation starts again (default
            /// none); a GIF keeps it in whole hundredths of a second.
            pub fn repeat_delay(mut self, delay: std::time::Duration) -> Self {
                self.playback.repeat_delay = delay;
                self
            }

            /// Calls `report(i, n)` as frame `i` of `n` (from 1 to `n`) is written, to show
            /// progress; the library shows none itself.
            pub fn progress(mut self, report: impl FnMut(usize, usize) + Send + 'static) -> Self {
                self.playback.progress = std::cell::RefCell::new(Some(Box::new(report)));
                self
            }

            /// Writes the animation to `path`: an animated GIF for `.gif`, the HTML player
            /// for `.html`. It is made completely in memory first, so a failure leaves no
            /// file behind.
            pub fn save(&self, path: impl AsRef<std::path::Path>) -> $crate::Result<()> {
                let frames = self.prepared()?;
                let looping = self.playback.looping();
                self.playback.with_progress(|p| {
                    $crate::plot::animation::frames::save(&frames, looping, path.as_ref(), p)
                })
            }

            /// The animation as the bytes of an animated GIF. Refused above 50 frames per
            /// second ([`GIF_MAX_FPS`](crate::plot::animation::GIF_MAX_FPS)).
            pub fn to_gif(&self) -> $crate::Result<Vec<u8>> {
                let frames = self.prepared()?;
                let looping = self.playback.looping();
                self.playback.with_progress(|p| {
                    $crate::plot::animation::gif_file::to_gif(&frames, looping, p)
                })
            }

            /// The animation as a self-contained HTML page: the player with every frame
            /// embedded, playable offline in any browser.
            pub fn to_html(&self) -> $crate::Result<String> {
                let frames = self.prepared()?;
                let looping = self.playback.looping();
                self.playback.with_progress(|p| {
                    $crate::plot::animation::player::to_html(&frames, looping, p)
                })
            }

            /// The HTML player alone (a `<div>` with its style and script), to embed in
            /// a page of your own; several players may share a page.
            pub fn to_html_fragment(&self) -> $crate::Result<String> {
                let frames = self.prepared()?;
                let looping = self.playback.looping();
                self.playback.with_progress(|p| {
                    $crate::plot::animation::player::to_fragment(&frames, looping, p)
                })
            }

            /// Shows the HTML player inline in a Rust Jupyter kernel (evcxr).
            #[cfg(feature = "evcxr")]
            pub fn evcxr_display(&self) {
                print!("{}", $crate::plot::evcxr::html(self.to_html_fragment()));
            }
        }
    };
}
#[cfg(feature = "plot")]
pub(crate) use animation_methods;
