//! The ball in a channel at the end of a pendulum.

use crate::binding::drawing_by_name;
use crate::error::Result;
use crate::plot::canvas::Color;
use crate::plot::drawing::ConfigurationDrawing;
use crate::system::System;

/// The ball's drawn radius (m), as the original's.
const BALL: f64 = 0.02;

/// Attaches the ball-channel pendulum's drawing (the original's): a post up to the pivot
/// at height `l`, the red pendulum down to its bob, the channel of radius `r` turning
/// with `theta`, and the ball in it at `phi`.
pub fn draw_ball_channel_pendulum<S: System>(sys: &mut S) -> Result<()> {
    let names = [
        "l", "r", "theta", "phi", "pend_x", "pend_y", "ball_x", "ball_y", "trough_x", "trough_y",
        "time",
    ];
    sys.set_configuration_drawing(drawing_by_name(
        names,
        |[l, r, theta, phi, px, py, bx, by, tx, ty, t], canvas| {
            canvas.ground((-0.3, 0.0), (0.3, 0.0), 0.02);
            canvas.line((0.0, 0.0), (0.0, *l)).width(4.0);
            canvas
                .line((0.0, *l), (*px, *py))
                .width(3.0)
                .color(Color::RED);
            canvas.circle((*px, *py), 0.05).fill(Color::RED);
            let deg = theta.to_degrees();
            canvas
                .arc((*tx, *ty), r + BALL, 180.0 + deg, 360.0 + deg)
                .width(5.0)
                .color(Color::BLUE);
            // The channel is drawn a ball's radius out, so the ball (its centre r from the
            // channel's centre) rests on it.
            canvas.circle((*bx, *by), BALL).fill(Color::BLACK);
            canvas.circle((0.0, *l), 0.008).fill(Color::BLACK);
            canvas.text(
                (-0.34, l + 2.4 * r),
                format!(
                    "t = {:.2} s, theta = {:.1}°, phi = {:.1}°",
                    *t,
                    deg,
                    phi.to_degrees()
                ),
            );
            canvas
                .xlim(-0.35, 0.35)
                .ylim(-0.08, l + 2.6 * r)
                .xlabel("x [m]")
                .ylabel("y [m]")
                .title("Ball in a channel on a pendulum");
        },
    ))
}
