//! `--animate` and the tour's animations: the configuration drawing over a run, as a GIF
//! or a self-contained HTML player.

use std::path::Path;

use resonance::systems::BuiltIn;
use resonance::Trajectory;

use crate::failure::{Failure, Outcome};

/// Animates `sys`'s configuration drawing over `trajectory` into `path` at `fps`.
pub fn configuration(_sys: &BuiltIn, _trajectory: &Trajectory, path: &Path, _fps: u32) -> Outcome {
    Err(Failure::new(
        format!(
            "cannot write {}: animations are not available in this build of resonance",
            path.display()
        ),
        "leave out --animate, and plot the run with --plot instead",
    ))
}
