//! The pendulums: the clock's rod and disc bob, the simple pendulum's rod and bob, the
//! compound pendulum's rod with its mass centre, the torsional pendulum's disc from above.

use crate::binding::drawing_by_name;
use crate::error::Result;
use crate::plot::canvas::{Canvas, Color};
use crate::plot::drawing::ConfigurationDrawing;
use crate::system::System;

/// The ceiling and pivot of a pendulum at the origin, with the time and the angle.
fn pivot(canvas: &mut Canvas, reach: f64, time: f64, angle: f64) {
    let half = 0.25 * reach;
    canvas.ground((half, 0.0), (-half, 0.0), 0.06 * reach);
    canvas.circle((0.0, 0.0), 0.02 * reach).fill(Color::BLACK);
    canvas.text(
        (-reach, 0.12 * reach),
        format!("t = {time:.2} s, angle = {:.1}°", angle.to_degrees()),
    );
}

/// Limits, labels and title of a pendulum reaching `reach` below its pivot.
fn frame(canvas: &mut Canvas, reach: f64, title: &str) {
    canvas
        .xlim(-1.1 * reach, 1.1 * reach)
        .ylim(-1.15 * reach, 0.25 * reach)
        .xlabel("x [m]")
        .ylabel("y [m]")
        .title(title);
}

/// Attaches the clock pendulum's drawing (the original's): a rod from the pivot to the
/// red disc bob of `bob_radius`, at `angle` from the vertical.
pub fn draw_clock_pendulum<S: System>(sys: &mut S) -> Result<()> {
    let names = ["rod_length", "bob_radius", "angle", "time"];
    sys.set_configuration_drawing(drawing_by_name(names, |[l, r, a, t], canvas| {
        let bob = (l * a.sin(), -l * a.cos());
        let reach = l + r;
        pivot(canvas, reach, *t, *a);
        canvas.line((0.0, 0.0), bob).width(6.0);
        canvas.circle(bob, *r).fill(Color::RED);
        frame(canvas, reach, "Clock pendulum");
    }))
}

/// Attaches the simple pendulum's drawing: a thin rod of `pendulum_length` and a bob.
pub fn draw_simple_pendulum<S: System>(sys: &mut S) -> Result<()> {
    let names = ["pendulum_length", "angle", "time"];
    sys.set_configuration_drawing(drawing_by_name(names, |[l, a, t], canvas| {
        let bob = (l * a.sin(), -l * a.cos());
        let reach = 1.1 * l;
        pivot(canvas, reach, *t, *a);
        canvas.line((0.0, 0.0), bob).width(2.0);
        canvas.circle(bob, 0.06 * l).fill(Color::BLUE);
        canvas.text((bob.0 + 0.08 * l, bob.1), "m").size(20.0);
        frame(canvas, reach, "Simple pendulum");
    }))
}

/// Attaches the compound pendulum's drawing: a uniform rod twice `joint_to_mass_center`
/// long pivoted at one end, with its mass centre marked.
pub fn draw_compound_pendulum<S: System>(sys: &mut S) -> Result<()> {
    let names = ["joint_to_mass_center", "angle", "time"];
    sys.set_configuration_drawing(drawing_by_name(names, |[l, a, t], canvas| {
        let (s, c) = a.sin_cos();
        let length = 2.0 * l;
        let reach = 1.05 * length;
        pivot(canvas, reach, *t, *a);
        let centre = (l * s, -l * c);
        canvas
            .rectangle(centre, 0.08 * length, length, a.to_degrees())
            .fill(Color::LIGHT_GRAY);
        canvas.circle(centre, 0.035 * length).fill(Color::WHITE);
        canvas
            .wedge(centre, 0.035 * length, 0.0, 90.0)
            .fill(Color::BLACK);
        canvas
            .wedge(centre, 0.035 * length, 180.0, 270.0)
            .fill(Color::BLACK);
        canvas
            .text((centre.0 + 0.08 * length, centre.1), "mass centre")
            .size(16.0);
        canvas.circle((0.0, 0.0), 0.02 * reach).fill(Color::BLACK);
        frame(canvas, reach, "Compound pendulum");
    }))
}

/// Attaches the torsional pendulum's drawing: the disc seen from above, the wire at its
/// centre, a radial mark at `torsion_angle` and the rest position dashed.
pub fn draw_torsional_pendulum<S: System>(sys: &mut S) -> Result<()> {
    let names = ["torsion_angle", "time"];
    sys.set_configuration_drawing(drawing_by_name(names, |[a, t], canvas| {
        canvas.circle((0.0, 0.0), 1.0).fill(Color::LIGHT_GRAY);
        for k in 0..8 {
            // The rest position, dashed.
            let (r0, r1) = (k as f64 / 8.0, (k as f64 + 0.5) / 8.0);
            canvas.line((r0, 0.0), (r1, 0.0)).color(Color::GRAY);
        }
        let (s, c) = a.sin_cos();
        canvas.line((0.0, 0.0), (c, s)).width(5.0).color(Color::RED);
        let sweep = a.to_degrees();
        canvas.arc((0.0, 0.0), 0.45, sweep.min(0.0), sweep.max(0.0));
        canvas.circle((0.0, 0.0), 0.06).fill(Color::BLACK);
        canvas.text((0.1, -0.2), "wire").size(16.0);
        canvas.text(
            (-1.25, 1.15),
            format!("t = {:.2} s, torsion angle = {:.1}°", *t, sweep),
        );
        canvas
            .xlim(-1.3, 1.3)
            .ylim(-1.3, 1.35)
            .xlabel("x [disc radii]")
            .ylabel("y [disc radii]")
            .title("Torsional pendulum, seen from above");
    }))
}
