//! The configuration drawings of the built-in systems: the mass-spring-damper and the
//! building here, the others by kind in the submodules.

use crate::binding::drawing_by_name;
use crate::error::Result;
use crate::plot::canvas::Color;
use crate::plot::drawing::ConfigurationDrawing;
use crate::system::System;

mod ball_channel;
mod base;
mod book_on_cup;
mod pendulums;
mod vehicles;

pub use ball_channel::draw_ball_channel_pendulum;
pub use base::{draw_base_excitation, draw_quarter_car};
pub use book_on_cup::draw_book_on_cup;
pub use pendulums::{
    draw_clock_pendulum, draw_compound_pendulum, draw_simple_pendulum, draw_torsional_pendulum,
};
pub use vehicles::{draw_automobile_lateral, draw_bicycle};

/// Attaches the mass-spring-damper drawing (the original's, repaired): a wall on the left, a
/// spring (10 zig-zags, 0.25 m wide, as the original) above a damper, both to a 1 m block
/// at `position` sliding on hatched ground, labelled m, k and c, and the time.
pub fn draw_mass_spring_damper<S: System>(sys: &mut S) -> Result<()> {
    let names = ["position", "position__hist", "position__futr", "time"];
    sys.set_configuration_drawing(drawing_by_name(names, |[x, past, future, t], canvas| {
        // The whole motion fixes the wall and the limits, so every frame of an animation
        // shares them; a still picture has only the current position.
        let all = past.values().iter().chain(future.values());
        let (lo, hi) = all.fold((0.0f64, 0.0f64), |(lo, hi), &v| (lo.min(v), hi.max(v)));
        let wall = lo - 2.0;
        let left = x - 0.5;
        canvas.ground((wall, 1.0), (wall, -0.5), 0.15);
        canvas.ground((wall, -0.5), (hi + 1.5, -0.5), 0.15);
        canvas.spring((wall, 0.25), (left, 0.25), 0.25, 10);
        canvas.damper((wall, -0.2), (left, -0.2), 0.25);
        canvas
            .rectangle((*x, 0.0), 1.0, 1.0, 0.0)
            .fill(Color::LIGHT_GRAY);
        canvas.text((*x, 0.0), "m").size(24.0).centered();
        canvas
            .text(((wall + left) / 2.0, 0.5), "k")
            .size(20.0)
            .centered();
        let cylinder = wall + 0.525 * (left - wall);
        canvas.text((cylinder, 0.0), "c").size(20.0).centered();
        canvas.text((wall + 0.1, 1.1), format!("Time = {:.3} s", *t));
        canvas
            .xlim(wall - 0.3, hi + 1.5)
            .ylim(-1.0, 1.5)
            .xlabel("Position [m]")
            .title("Mass-spring-damper");
    }))
}

/// Attaches the four-story building drawing (the original's): the floors' lateral motion
/// magnified 20 times, slabs 3 m wide and 0.5 m thick, blue walls, hatched ground that
/// moves with `displacing_function` under ground motion, and the time.
pub fn draw_four_story_building<S: System>(sys: &mut S) -> Result<()> {
    sys.set_configuration_drawing(drawing_by_name(
        ["x1", "x2", "x3", "x4", "displacing_function", "time"],
        |[x1, x2, x3, x4, ground, t], canvas| {
            let scale = 20.0;
            let x = [
                ground * scale,
                x1 * scale,
                x2 * scale,
                x3 * scale,
                x4 * scale,
            ];
            for i in 0..4 {
                let floor = x[i + 1];
                canvas.rectangle((floor, 2.75 + 3.0 * i as f64), 3.0, 0.5, 0.0);
            }
            for side in [-1.5, 1.5] {
                canvas
                    .polyline((0..5).map(|i| (side + x[i], 3.0 * i as f64)))
                    .color(Color::BLUE);
            }
            canvas.ground((x[0] - 3.0, 0.0), (x[0] + 3.0, 0.0), 0.3);
            canvas.text((-4.0, 13.0), format!("Time = {:0.3} s", *t));
            canvas
                .xlim(-5.0, 5.0)
                .ylim(-0.8, 14.0)
                .xlabel("Distance [m]")
                .ylabel("Height [m]")
                .title("Lateral Motion Magnified by 20X");
        },
    ))
}
