//! The animations of the README and the guide: the four-story building swaying in its
//! free response, the mass-spring-damper (a GIF and the HTML player), and the phasors of
//! the building's first damped mode.
//!
//! Run with `cargo run --release --example animations` (writes into `docs/animations/`),
//! or give another folder: `cargo run --release --example animations -- /tmp/animations`.

use resonance::plot::{Phasor, PhasorAnimation};
use resonance::prelude::*;

fn main() -> Result<(), resonance::Error> {
    let out = std::path::PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/animations".to_string()),
    );
    std::fs::create_dir_all(&out).map_err(|source| resonance::Error::Io {
        path: out.display().to_string(),
        source,
    })?;
    let report = |name: &'static str| {
        move |i: usize, n: usize| {
            if i == n {
                println!("{name}: {n} frames");
            }
        }
    };

    // 1. The building released from its default displacements: one period of its first
    //    mode (16.2 s), drawn 20 times magnified, at 15 frames per second.
    let mut building = resonance::systems::four_story_building();
    let period = 2.0 * PI / building.undamped_modes()?.frequencies()[0];
    let sway = building.free_response(period)?;
    let animation = building
        .animate_configuration(&sway, 15.0)?
        .size(420, 520)
        .progress(report("building"));
    animation.save(out.join("building.gif"))?;

    // 2. The mass-spring-damper released from 0.1 m, lightly damped, at 30 frames per second.
    let mut msd = resonance::systems::mass_spring_damper();
    msd.set_constant("damping", 1.0)?;
    msd.set_coordinate("position", 0.1)?;
    let release = msd.free_response(3.0)?;
    let animation = msd
        .animate_configuration(&release, 30.0)?
        .size(640, 400)
        .progress(report("mass-spring-damper"));
    animation.save(out.join("mass_spring_damper.gif"))?;
    animation.save(out.join("mass_spring_damper.html"))?;

    // 3. The roof in the building's first mode, with 4 % stiffness-proportional damping:
    //    the mode's two conjugate phasors, whose sum is the roof's real motion.
    let m = building.canonical_matrices()?;
    let w1 = building.undamped_modes()?.frequencies()[0];
    let damping = 0.04 / w1 * &m.stiffness;
    let mut damped = building.clone();
    damped.set_canonical_matrices(by_name([], move |_: [f64; 0]| {
        (m.mass.clone(), damping.clone(), m.stiffness.clone())
    }))?;
    let modes = damped.damped_modes()?;
    let first = modes
        .modes()
        .iter()
        .find(|mode| mode.eigenvalue.im > 0.0)
        .expect("an oscillating mode");
    let roof = first.shape()[3] / 2.0;
    let t: Vec<f64> = (0..=300).map(|k| k as f64 * period / 150.0).collect();
    let phasors = [
        Phasor::from_eig(roof, first.eigenvalue),
        Phasor::from_eig(roof.conj(), first.eigenvalue.conj()),
    ];
    PhasorAnimation::new(&t, &phasors)?
        .re_range(-1.1, 1.1)
        .im_range(-1.1, 1.1)
        .time_stretch(0.25)
        .progress(report("phasors"))
        .save(out.join("phasors.gif"))?;

    println!("wrote the animations into {}", out.display());
    Ok(())
}
