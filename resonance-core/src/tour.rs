//! The tour: every built-in system drawn at an instructive state, with the time history
//! of an instructive run, written into one folder (`cargo run --release --example tour`).
//!
//! The runs, one per system of [`crate::systems::list`]:
//!
//! | system | run | drawn at |
//! |---|---|---|
//! | `book-on-cup` | released from 0.1 rad, 3 s | 0 s |
//! | `torsional-pendulum` | released from 0.5 rad (I = 2, C = 1, K = 8), 8 s | 0 s |
//! | `compound-pendulum` | released from 0.2 rad, 5 s | 0 s |
//! | `simple-pendulum` | released from 0.3 rad, 6 s | 0 s |
//! | `clock-pendulum` | released from 10° with 0.2 N s/m damping, 5 s | 0 s |
//! | `clock-pendulum-nonlinear` | released from 60° with joint friction 0.1, 5 s | 0 s |
//! | `mass-spring-damper` | a push: 1 m/s with 2 kg/s damping, 3 s | 0.15 s |
//! | `base-excitation` | base moving 0.1 sin(8 t) m from rest, with 2 kg/s damping, 5 s | 4.3 s |
//! | `quarter-car` | a road of 0.05 m bumps every 10 m at 7.5 m/s, from −0.05 m, 6 s | 4 s |
//! | `ball-channel-pendulum` | linearized, from θ = 10°, φ = −10°, 5 s | 0 s |
//! | `ball-channel-pendulum-nonlinear` | from θ = 30°, φ = −30°, 5 s | 0 s |
//! | `four-story-building` | from rest, the ground moving 0.01 sin(1.1 t) m, 60 s | 57 s |
//! | `bicycle` | at 4.6 m/s, pushed to 0.5 rad/s roll rate, 5 s | 0.5 s |
//! | `automobile-lateral` | its own steering input, 8° at π/8 rad/s, 10 s | 2 s |

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::error::{Error, Result};
use crate::linear::{ForcingOptions, GroundMotion, Harmonic, Sine};
use crate::plot::ConfigurationDrawing;
use crate::sampling::Sampling;
use crate::systems::{self, BuiltIn};
use crate::trajectory::Trajectory;

/// What the tour wrote for one system.
#[derive(Clone, Debug)]
pub struct TourStop {
    /// The system's registry name.
    pub system: &'static str,
    /// What was run, in words ("released from 0.1 rad, 3 s").
    pub run: &'static str,
    /// The configuration drawing, `<dir>/<system>.png`.
    pub drawing: PathBuf,
    /// The time history of the run, `<dir>/<system>-time-history.png`.
    pub time_history: PathBuf,
}

/// Every file the tour wrote, system by system in the registry's order.
#[derive(Clone, Debug)]
pub struct TourReport {
    /// One stop per built-in system.
    pub stops: Vec<TourStop>,
}

impl TourReport {
    /// Every file written, drawings and time histories.
    pub fn files(&self) -> impl Iterator<Item = &Path> {
        self.stops
            .iter()
            .flat_map(|s| [s.drawing.as_path(), s.time_history.as_path()])
    }
}

/// One system's instructive run: how to set it up and run it, which columns to plot and
/// when to draw it.
struct Run {
    system: &'static str,
    what: &'static str,
    run: fn(&mut BuiltIn) -> Result<Arc<Trajectory>>,
    columns: &'static [&'static str],
    draw_at: f64,
}

/// The free response from 0 to `seconds` at 100 Hz.
fn free(sys: &mut BuiltIn, seconds: f64) -> Result<Arc<Trajectory>> {
    sys.as_system_mut()
        .free_response_on(Sampling::until(seconds))
}

/// A released angle: `coordinate` set to `angle` (rad), then the free response.
fn released(
    sys: &mut BuiltIn,
    coordinate: &str,
    angle: f64,
    seconds: f64,
) -> Result<Arc<Trajectory>> {
    sys.as_system_mut().set_coordinate(coordinate, angle)?;
    free(sys, seconds)
}

const RUNS: &[Run] = &[
    Run {
        system: "book-on-cup",
        what: "released from 0.1 rad, 3 s",
        run: |sys| released(sys, "book_angle", 0.1, 3.0),
        columns: &["book_angle", "book_angle_vel"],
        draw_at: 0.0,
    },
    Run {
        system: "torsional-pendulum",
        what: "released from 0.5 rad (I = 2, C = 1, K = 8), 8 s",
        run: |sys| released(sys, "torsion_angle", 0.5, 8.0),
        columns: &["torsion_angle", "torsion_angle_vel"],
        draw_at: 0.0,
    },
    Run {
        system: "compound-pendulum",
        what: "released from 0.2 rad, 5 s",
        run: |sys| released(sys, "angle", 0.2, 5.0),
        columns: &["angle", "angle_vel"],
        draw_at: 0.0,
    },
    Run {
        system: "simple-pendulum",
        what: "released from 0.3 rad, 6 s",
        run: |sys| released(sys, "angle", 0.3, 6.0),
        columns: &["angle", "angle_vel"],
        draw_at: 0.0,
    },
    Run {
        system: "clock-pendulum",
        what: "released from 10° with 0.2 N s/m damping, 5 s",
        run: |sys| {
            sys.as_system_mut().set_constant("viscous_damping", 0.2)?;
            released(sys, "angle", 10f64.to_radians(), 5.0)
        },
        columns: &["angle", "bob_sway"],
        draw_at: 0.0,
    },
    Run {
        system: "clock-pendulum-nonlinear",
        what: "released from 60° with joint friction 0.1, 5 s",
        run: |sys| {
            let s = sys.as_system_mut();
            s.set_coordinate("angle", 60f64.to_radians())?;
            s.set_constant("coeff_of_friction", 0.1)?;
            free(sys, 5.0)
        },
        columns: &["angle", "angle_vel", "total_energy"],
        draw_at: 0.0,
    },
    Run {
        system: "mass-spring-damper",
        what: "a push: 1 m/s with 2 kg/s damping, 3 s",
        run: |sys| {
            let s = sys.as_system_mut();
            s.set_speed("velocity", 1.0)?;
            s.set_constant("damping", 2.0)?;
            free(sys, 3.0)
        },
        columns: &["position", "velocity"],
        draw_at: 0.15,
    },
    Run {
        system: "base-excitation",
        what: "base moving 0.1 sin(8 t) m from rest, with 2 kg/s damping, 5 s",
        run: |sys| {
            sys.as_system_mut().set_constant("damping", 2.0)?;
            let BuiltIn::SingleDoF(s) = sys else {
                unreachable!("one degree of freedom")
            };
            let base = Harmonic::from(Sine {
                amplitude: 0.1,
                frequency: 8.0,
            });
            s.base_displacing_response_on(&[base], ForcingOptions::new(5.0))
        },
        columns: &["position", "displacing_function"],
        draw_at: 4.3,
    },
    Run {
        system: "quarter-car",
        what: "a road of 0.05 m bumps every 10 m at 7.5 m/s, from −0.05 m, 6 s",
        run: |sys| {
            let BuiltIn::SingleDoF(s) = sys else {
                unreachable!("one degree of freedom")
            };
            let speed = s.constant("travel_speed")?;
            let road = Harmonic::from(Sine {
                amplitude: 0.05,
                frequency: 2.0 * std::f64::consts::PI * speed / 10.0,
            });
            s.base_displacing_response_on(&[road], ForcingOptions::new(6.0))
        },
        columns: &["car_vertical_position", "road_height"],
        draw_at: 4.0,
    },
    Run {
        system: "ball-channel-pendulum",
        what: "linearized, from θ = 10°, φ = −10°, 5 s",
        run: |sys| free(sys, 5.0),
        columns: &["theta", "phi"],
        draw_at: 0.0,
    },
    Run {
        system: "ball-channel-pendulum-nonlinear",
        what: "from θ = 30°, φ = −30°, 5 s",
        run: |sys| {
            let s = sys.as_system_mut();
            s.set_coordinate("theta", 30f64.to_radians())?;
            s.set_coordinate("phi", -30f64.to_radians())?;
            free(sys, 5.0)
        },
        columns: &["theta", "phi"],
        draw_at: 0.0,
    },
    Run {
        system: "four-story-building",
        what: "from rest, the ground moving 0.01 sin(1.1 t) m, 60 s",
        run: |sys| {
            let BuiltIn::ManyDoF(s) = sys else {
                unreachable!("many degrees of freedom")
            };
            s.set_at_rest();
            let ground = GroundMotion::new(
                Sine {
                    amplitude: 0.01,
                    frequency: 1.1,
                }
                .into(),
            );
            s.ground_excitation_response_on(&ground, Sampling::until(60.0).at_rate(20.0))
        },
        columns: &["x1", "x2", "x3", "x4", "displacing_function"],
        draw_at: 57.0,
    },
    Run {
        system: "bicycle",
        what: "at 4.6 m/s, pushed to 0.5 rad/s roll rate, 5 s",
        run: |sys| free(sys, 5.0),
        columns: &["phi", "delta"],
        draw_at: 0.5,
    },
    Run {
        system: "automobile-lateral",
        what: "its own steering input, 8° at π/8 rad/s, 10 s",
        run: |sys| sys.own_input_response(10.0),
        columns: &["y", "psi", "deltaf"],
        draw_at: 2.0,
    },
];

/// Draws every built-in system at an instructive state and plots the time history of an
/// instructive run (listed in the [module docs](self)), writing `<system>.png` and
/// `<system>-time-history.png` for each into `dir` (created if missing).
///
/// ```no_run
/// # extern crate resonance_core as resonance;
/// let report = resonance::tour::write("target/tour")?;
/// for stop in &report.stops {
///     println!("{}: {}", stop.system, stop.run);
/// }
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn write(dir: impl AsRef<Path>) -> Result<TourReport> {
    write_with(dir, |_, _, _| Ok(()))
}

/// [`write()`], calling `each(system, trajectory, stop)` after each stop is drawn with the
/// system as its run set it up and the run's trajectory, so that a tool adds files of its
/// own (the command line's animations) without running anything twice.
///
/// ```no_run
/// # extern crate resonance_core as resonance;
/// let mut samples = 0;
/// resonance::tour::write_with("target/tour", |_system, trajectory, _stop| {
///     samples += trajectory.len();
///     Ok(())
/// })?;
/// # Ok::<(), resonance::Error>(())
/// ```
pub fn write_with(
    dir: impl AsRef<Path>,
    mut each: impl FnMut(&BuiltIn, &Trajectory, &TourStop) -> Result<()>,
) -> Result<TourReport> {
    let dir = dir.as_ref();
    std::fs::create_dir_all(dir).map_err(|source| Error::Io {
        path: dir.display().to_string(),
        source,
    })?;
    let mut stops = Vec::new();
    for entry in systems::list() {
        let Some(run) = RUNS.iter().find(|r| r.system == entry.name) else {
            unreachable!("the tour has a run for every built-in system")
        };
        let mut sys = entry.build();
        let trajectory = (run.run)(&mut sys)?;
        let drawing = dir.join(format!("{}.png", entry.name));
        let time_history = dir.join(format!("{}-time-history.png", entry.name));
        let system = sys.as_system();
        let index = nearest(&trajectory, run.draw_at);
        system
            .configuration_drawing_of(&trajectory, index)?
            .save(&drawing)?;
        trajectory
            .time_history(run.columns)?
            .title(format!("{}: {}", entry.name, run.what))
            .save(&time_history)?;
        let stop = TourStop {
            system: entry.name,
            run: run.what,
            drawing,
            time_history,
        };
        each(&sys, &trajectory, &stop)?;
        stops.push(stop);
    }
    Ok(TourReport { stops })
}

/// The sample of `trajectory` nearest to `time`.
fn nearest(trajectory: &Trajectory, time: f64) -> usize {
    let t = trajectory.time();
    let after = t
        .partition_point(|&s| s < time)
        .min(t.len().saturating_sub(1));
    if after > 0 && time - t[after - 1] <= t[after] - time {
        after - 1
    } else {
        after
    }
}
