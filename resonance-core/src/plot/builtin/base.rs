//! Systems on a moving base: the base-excited mass and the quarter car. The base moves
//! with the trajectory's displacing column (0 when it has none).

use crate::binding::drawing_by_name;
use crate::error::Result;
use crate::plot::arg::Arg;
use crate::plot::canvas::Color;
use crate::plot::drawing::ConfigurationDrawing;
use crate::system::System;

/// The largest |value| over the whole motion of the series given (history and future).
fn extent(series: &[Arg<'_>]) -> f64 {
    series
        .iter()
        .flat_map(|s| s.values())
        .fold(0.0f64, |m, v| m.max(v.abs()))
}

/// The magnification (1, 2 or 5 times a power of ten, at least 1) that shows motion of
/// `extent` as about `room` in the drawing; the same for every frame of a motion.
pub(crate) fn magnification(extent: f64, room: f64) -> f64 {
    if extent.is_nan() || extent <= 0.0 || extent >= room {
        return 1.0;
    }
    let raw = room / extent;
    let decade = 10f64.powf(raw.log10().floor());
    let step = [5.0, 2.0, 1.0]
        .into_iter()
        .find(|s| s * decade <= raw)
        .unwrap_or(1.0);
    (step * decade).max(1.0)
}

/// Attaches the base-excitation drawing: a 1 m block on a spring and a damper standing
/// on a hatched base; the base moves with `displacing_function` and the block with
/// `position`, both magnified alike (the axis says how much).
pub fn draw_base_excitation<S: System>(sys: &mut S) -> Result<()> {
    let names = [
        "position",
        "position__hist",
        "position__futr",
        "displacing_function",
        "displacing_function__hist",
        "displacing_function__futr",
        "time",
    ];
    sys.set_configuration_drawing(drawing_by_name(
        names,
        |[x, xh, xf, y, yh, yf, t], canvas| {
            let scale = magnification(extent(&[xh, xf, yh, yf]), 0.5);
            let base = scale * y;
            let block = 2.0 + scale * x;
            canvas.ground((-1.0, base), (1.0, base), 0.12);
            canvas.spring((-0.25, base), (-0.25, block - 0.5), 0.2, 6);
            canvas.damper((0.25, base), (0.25, block - 0.5), 0.2);
            canvas
                .rectangle((0.0, block), 1.0, 1.0, 0.0)
                .fill(Color::LIGHT_GRAY);
            canvas.text((0.0, block), "m").size(24.0).centered();
            canvas
                .text((-0.55, (base + block - 0.5) / 2.0), "k")
                .size(20.0);
            canvas
                .text((0.42, (base + block - 0.5) / 2.0), "c")
                .size(20.0);
            canvas.text((-0.95, 3.45), format!("t = {:.2} s", *t));
            canvas
                .text((0.55, 3.45), format!("y = {:.3} m", *y))
                .size(16.0);
            canvas
                .xlim(-1.3, 1.3)
                .ylim(-1.0, 3.7)
                .ylabel(if scale > 1.0 {
                    format!("Height, motion magnified {scale}× [m]")
                } else {
                    "Height [m]".to_string()
                })
                .title("Base excitation");
        },
    ))
}

/// Attaches the quarter-car drawing (after the original's): the car body on its
/// suspension spring and damper, driven at `travel_speed` along the road whose profile is
/// the `road_height` column (flat before a base-displacing response); the view follows
/// the car. Heights are to scale and in metres, so the axes are not of equal aspect.
pub fn draw_quarter_car<S: System>(sys: &mut S) -> Result<()> {
    let names = [
        "travel_speed",
        "car_vertical_position",
        "road_height",
        "road_height__hist",
        "road_height__futr",
        "time",
        "time__hist",
        "time__futr",
    ];
    sys.set_configuration_drawing(drawing_by_name(
        names,
        |[u, x, road, rh, rf, t, th, tf], canvas| {
            let lat = u * t;
            let profile = |times: Arg<'_>, heights: Arg<'_>| {
                times
                    .values()
                    .iter()
                    .zip(heights.values())
                    .map(|(&s, &h)| (u * s, h))
                    .collect::<Vec<_>>()
            };
            let (past, ahead) = (profile(th, rh), profile(tf, rf));
            if past.len() + ahead.len() > 3 {
                canvas.polyline(past).width(3.0);
                canvas.polyline(ahead).width(3.0).color(Color::GRAY);
            } else {
                canvas
                    .line((lat - 6.5, *road), (lat + 6.5, *road))
                    .width(3.0);
            }
            let body = 0.3 + x;
            canvas
                .line((lat - 0.3, *road), (lat + 0.3, *road))
                .width(6.0);
            canvas.spring((lat - 0.15, *road), (lat - 0.15, body), 0.12, 4);
            canvas.damper((lat + 0.15, *road), (lat + 0.15, body), 0.1);
            canvas
                .rectangle((lat, body + 0.08), 1.0, 0.16, 0.0)
                .fill(Color::BLUE);
            canvas.text(
                (lat - 5.7, 0.52),
                format!(
                    "t = {:.2} s, travel speed {} m/s, road {:.3} m",
                    *t,
                    *u,
                    // Rounded first, so that a tiny negative height does not print -0.000.
                    (road * 1000.0).round() / 1000.0 + 0.0
                ),
            );
            canvas
                .xlim(lat - 6.0, lat + 6.0)
                .ylim(-0.1, 0.6)
                .equal_aspect(false)
                .xlabel("Distance travelled [m]")
                .ylabel("Height [m]")
                .title("Quarter car");
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::magnification;

    #[test]
    fn magnification_is_a_round_number_showing_the_motion() {
        assert_eq!(magnification(0.01, 0.5), 50.0);
        assert_eq!(magnification(0.03, 0.5), 10.0);
        assert_eq!(magnification(0.1, 0.5), 5.0);
        assert_eq!(magnification(1.0, 0.5), 1.0);
        assert_eq!(magnification(0.0, 0.5), 1.0);
    }
}
