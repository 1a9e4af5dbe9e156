//! `--animate` and the tour's animations: the configuration drawing over a run, as a GIF
//! or a self-contained HTML player (by the file's extension), with a progress bar on a
//! terminal while the frames are written.

use std::path::Path;
use std::time::{Duration, Instant};

use resonance::prelude::ConfigurationDrawing;
use resonance::systems::BuiltIn;
use resonance::Trajectory;

use crate::failure::Outcome;
use crate::output;

/// Animates `sys`'s configuration drawing over `trajectory` into `path` at `fps`, each
/// frame the drawing's own size or `size` (width, height) in pixels.
pub fn configuration(
    sys: &BuiltIn,
    trajectory: &Trajectory,
    path: &Path,
    fps: u32,
    size: Option<(u32, u32)>,
) -> Outcome {
    let animation = output::busy("drawing the frames", || {
        sys.as_system()
            .animate_configuration(trajectory, f64::from(fps))
    })?;
    let animation = match size {
        Some((width, height)) => animation.size(width, height),
        None => animation,
    };
    animation
        .progress(progress(&format!("writing {}", path.display())))
        .save(path)?;
    Ok(())
}

/// A progress callback `(frame, frames)` that shows a bar on a terminal once the work has
/// taken about a second, and nothing in pipes or CI logs.
fn progress(message: &str) -> impl FnMut(usize, usize) + Send + 'static + use<> {
    let interactive = output::interactive();
    let start = Instant::now();
    let message = message.to_string();
    let mut bar: Option<indicatif::ProgressBar> = None;
    move |i, n| {
        if bar.is_none() && interactive && start.elapsed() > Duration::from_secs(1) {
            let b = indicatif::ProgressBar::new(n as u64).with_message(message.clone());
            bar = Some(b);
        }
        if let Some(b) = &bar {
            b.set_position(i as u64);
            if i == n {
                b.finish_and_clear();
            }
        }
    }
}
