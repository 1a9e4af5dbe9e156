//! The vehicles: the bicycle's rear and top views, the automobile from above.

use crate::binding::drawing_by_name;
use crate::error::Result;
use crate::plot::canvas::Color;
use crate::plot::drawing::ConfigurationDrawing;
use crate::system::System;

/// Attaches the bicycle's drawing: on the left a rear view, wheel and rider tilted by the
/// roll angle `phi` (positive to the right); on the right a top view, forward up the
/// page, with the front wheel steered by `delta` (positive to the right).
pub fn draw_bicycle<S: System>(sys: &mut S) -> Result<()> {
    let names = ["rR", "rF", "w", "phi", "delta", "time"];
    sys.set_configuration_drawing(drawing_by_name(
        names,
        |[r_rear, r_front, w, phi, delta, t], canvas| {
            let (s, c) = phi.sin_cos();
            let up = |h: f64| (h * s, h * c);
            canvas.ground((-0.8, 0.0), (0.8, 0.0), 0.06);
            canvas
                .rectangle(up(*r_rear), 0.06, 2.0 * r_rear, -phi.to_degrees())
                .fill(Color::GRAY);
            canvas
                .line(up(*r_rear), up(1.1))
                .width(6.0)
                .color(Color::BLUE);
            canvas.line(up(0.95), (up(0.95).0 - 0.25 * c, up(0.95).1 + 0.25 * s));
            canvas.line(up(0.95), (up(0.95).0 + 0.25 * c, up(0.95).1 - 0.25 * s));
            canvas.circle(up(1.25), 0.12).fill(Color::BLUE);
            canvas.text(
                (-0.8, -0.3),
                format!("rear view: roll {:.1}°", phi.to_degrees()),
            );
            // Top view: rear wheel, frame, front wheel and handlebar.
            let x0 = 1.9;
            let rear = (x0, 0.25);
            let front = (x0, 0.25 + w);
            let steer = -delta.to_degrees();
            canvas
                .rectangle(rear, 0.05, 2.0 * r_rear, 0.0)
                .fill(Color::GRAY);
            canvas.line(rear, front).width(5.0).color(Color::BLUE);
            canvas
                .rectangle(front, 0.05, 2.0 * r_front, steer)
                .fill(Color::GRAY);
            let (hs, hc) = (-*delta).sin_cos();
            canvas
                .line(
                    (front.0 - 0.3 * hc, front.1 - 0.3 * hs),
                    (front.0 + 0.3 * hc, front.1 + 0.3 * hs),
                )
                .width(4.0);
            canvas.text(
                (x0 - 0.7, -0.3),
                format!("top view: steer {:.1}°", delta.to_degrees()),
            );
            canvas.text((-0.8, 1.75), format!("t = {:.2} s", *t));
            canvas
                .xlim(-0.9, 2.7)
                .ylim(-0.45, 1.9)
                .xlabel("Sideways [m]")
                .ylabel("Height [m]")
                .title("Bicycle: rear view and top view");
        },
    ))
}

/// Attaches the automobile's drawing (after the original's): the car from above at
/// distance `U t` and lateral position `y`, turned by its heading `psi`, the front wheels
/// steered by `deltaf` and the rear by `deltar`, its mass centre, and the path so far;
/// the view follows the car.
pub fn draw_automobile_lateral<S: System>(sys: &mut S) -> Result<()> {
    let names = [
        "U",
        "a",
        "b",
        "y",
        "psi",
        "deltaf",
        "deltar",
        "y__hist",
        "time",
        "time__hist",
    ];
    sys.set_configuration_drawing(drawing_by_name(
        names,
        |[u, a, b, y, psi, df, dr, yh, t, th], canvas| {
            let com = (u * t, *y);
            let (s, c) = psi.sin_cos();
            let along = |d: f64, side: f64| (com.0 + d * c - side * s, com.1 + d * s + side * c);
            let path = th
                .values()
                .iter()
                .zip(yh.values())
                .map(|(&s, &y)| (u * s, y));
            canvas.polyline(path).color(Color::GRAY).width(2.0);
            let (width, track) = (1.54, 0.66);
            canvas
                .rectangle(
                    along((a.value() - b.value()) / 2.0, 0.0),
                    a + b + 0.8,
                    width,
                    psi.to_degrees(),
                )
                .fill(Color::LIGHT_GRAY);
            for side in [-track, track] {
                canvas
                    .rectangle(along(*a, side), 0.65, 0.22, (psi + df).to_degrees())
                    .fill(Color::RED);
                canvas
                    .rectangle(along(-*b, side), 0.65, 0.22, (psi + dr).to_degrees())
                    .fill(Color::BLUE);
            }
            canvas.circle(com, 0.12).fill(Color::BLACK);
            canvas.text(
                (com.0 - 7.5, com.1 + 4.0),
                format!(
                    "t = {:.2} s, front steer {:.1}°, heading {:.1}°",
                    *t,
                    df.to_degrees(),
                    psi.to_degrees()
                ),
            );
            canvas
                .xlim(com.0 - 8.0, com.0 + 8.0)
                .ylim(com.1 - 5.0, com.1 + 5.0)
                .xlabel("Distance travelled U t [m]")
                .ylabel("Lateral position y [m]")
                .title("Automobile seen from above");
        },
    ))
}
