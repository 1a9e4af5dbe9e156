//! The display list of configuration drawings: shapes in model units with their styling,
//! limits and labels. Always compiled and free of any rendering library, so built-in
//! systems and drawing functions never depend on the `plot` feature; rendering it is
//! `canvas_render`'s job.

use crate::plot::geometry::{centered_rectangle, spring};

/// A colour, red, green and blue from 0 to 255.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Color(pub u8, pub u8, pub u8);

impl Color {
    /// Black, the default of every shape.
    pub const BLACK: Color = Color(0, 0, 0);
    /// White.
    pub const WHITE: Color = Color(255, 255, 255);
    /// Gray.
    pub const GRAY: Color = Color(128, 128, 128);
    /// Light gray, for fills.
    pub const LIGHT_GRAY: Color = Color(211, 211, 211);
    /// Blue (matplotlib's first colour).
    pub const BLUE: Color = Color(31, 119, 180);
    /// Orange (matplotlib's second colour).
    pub const ORANGE: Color = Color(255, 127, 14);
    /// Green.
    pub const GREEN: Color = Color(44, 160, 44);
    /// Red.
    pub const RED: Color = Color(214, 39, 40);
}

/// A point in model units.
pub(crate) type P = (f64, f64);

#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Geometry {
    /// Polylines, each drawn separately; closed ones are polygons and may be filled.
    Lines { parts: Vec<Vec<P>>, closed: bool },
    /// Text anchored at its lower-left corner.
    Text { at: P, text: String },
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Shape {
    /// What made it ("spring", "circle", ...), for messages.
    pub kind: &'static str,
    pub geometry: Geometry,
    pub color: Color,
    pub width: f64,
    pub fill: Option<Color>,
    pub text_size: f64,
    /// Text anchored at its centre instead of its lower-left corner.
    pub centered: bool,
    /// Why the shape cannot be drawn, found when it was made (reported when rendered).
    pub refused: Option<String>,
}

/// The most zig-zags a spring is drawn with.
pub const MAX_SPRING_ZIGZAGS: usize = 10_000;
/// The largest text size in pixels.
pub const MAX_TEXT_SIZE: f64 = 1000.0;

/// The last shape added to a [`Canvas`], to style it: `canvas.circle((0.0, 0.0), 1.0).fill(Color::RED)`.
pub struct ShapeRef<'a> {
    shape: &'a mut Shape,
}

impl ShapeRef<'_> {
    /// The line (or text) colour.
    pub fn color(self, color: Color) -> Self {
        self.shape.color = color;
        self
    }

    /// The line width in pixels (default 2).
    pub fn width(self, pixels: f64) -> Self {
        self.shape.width = pixels;
        self
    }

    /// Fills a closed shape (rectangle, polygon, circle, wedge) with `color`.
    pub fn fill(self, color: Color) -> Self {
        self.shape.fill = Some(color);
        self
    }

    /// The text size in pixels (default 18; more than 0 and at most [`MAX_TEXT_SIZE`],
    /// checked when the drawing is rendered).
    pub fn size(self, pixels: f64) -> Self {
        self.shape.text_size = pixels;
        self
    }

    /// Anchors a text at its centre instead of its lower-left corner (to label a mass
    /// inside its block, for example).
    pub fn centered(self) -> Self {
        self.shape.centered = true;
        self
    }
}

/// A drawing in model units (metres, radians: whatever the system uses), with axes.
///
/// The kit: [`line`](Canvas::line), [`polyline`](Canvas::polyline),
/// [`polygon`](Canvas::polygon), [`rectangle`](Canvas::rectangle) (centred and rotated, as
/// the original's `centered_rectangle`), [`circle`](Canvas::circle), [`arc`](Canvas::arc),
/// [`wedge`](Canvas::wedge), [`spring`](Canvas::spring) (the original's zig-zag),
/// [`damper`](Canvas::damper), hatched [`ground`](Canvas::ground) and
/// [`text`](Canvas::text); [`xlim`](Canvas::xlim), [`ylim`](Canvas::ylim) and
/// [`equal_aspect`](Canvas::equal_aspect) (on by default, so circles stay round and
/// lengths compare). Shapes are clipped to the limits.
///
/// A canvas only records what to draw; with the `plot` feature (on by default) it renders
/// as PNG or SVG through `save`, `to_png` and `to_svg`.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::plot::{Canvas, Color};
/// let mut canvas = Canvas::new();
/// canvas.ground((-1.0, -0.5), (3.0, -0.5), 0.1);
/// canvas.spring((-1.0, 0.0), (1.0, 0.0), 0.25, 8);
/// canvas.rectangle((1.5, 0.0), 1.0, 1.0, 0.0).fill(Color::LIGHT_GRAY);
/// canvas.xlim(-1.5, 3.5).ylim(-1.0, 1.5).xlabel("Distance [m]");
/// let path = std::env::temp_dir().join("resonance-doc-canvas.svg");
/// # #[cfg(feature = "plot")] // rendering; the drawing itself needs no feature
/// canvas.save(&path)?;
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Canvas {
    pub(crate) shapes: Vec<Shape>,
    pub(crate) xlim: Option<(f64, f64)>,
    pub(crate) ylim: Option<(f64, f64)>,
    pub(crate) equal: bool,
    pub(crate) title: Option<String>,
    pub(crate) xlabel: Option<String>,
    pub(crate) ylabel: Option<String>,
    /// The picture size asked for; without it, rendering fits one to the limits.
    pub(crate) size: Option<(u32, u32)>,
}

impl Default for Canvas {
    fn default() -> Self {
        Self::new()
    }
}

/// Segments used per full turn of a circle.
const TURN_SEGMENTS: f64 = 144.0;

fn arc_points(center: P, radius: f64, start: f64, end: f64) -> Vec<P> {
    let sweep = end - start;
    let steps = ((sweep.abs() / 360.0 * TURN_SEGMENTS).ceil() as usize).clamp(2, 10_000);
    (0..=steps)
        .map(|i| {
            let a = (start + sweep * i as f64 / steps as f64).to_radians();
            (center.0 + radius * a.cos(), center.1 + radius * a.sin())
        })
        .collect()
}

impl Canvas {
    /// An empty canvas: equal aspect, limits fitted to the shapes, size fitted to the limits.
    pub fn new() -> Self {
        Self {
            shapes: Vec::new(),
            xlim: None,
            ylim: None,
            equal: true,
            title: None,
            xlabel: None,
            ylabel: None,
            size: None,
        }
    }

    fn push(&mut self, kind: &'static str, geometry: Geometry) -> ShapeRef<'_> {
        self.shapes.push(Shape {
            kind,
            geometry,
            color: Color::BLACK,
            width: 2.0,
            fill: None,
            text_size: 18.0,
            centered: false,
            refused: None,
        });
        let shape = self.shapes.last_mut().expect("a shape was just pushed");
        ShapeRef { shape }
    }

    fn lines(&mut self, kind: &'static str, parts: Vec<Vec<P>>, closed: bool) -> ShapeRef<'_> {
        self.push(kind, Geometry::Lines { parts, closed })
    }

    /// A straight line from `a` to `b`.
    pub fn line(&mut self, a: P, b: P) -> ShapeRef<'_> {
        self.lines("line", vec![vec![a, b]], false)
    }

    /// A polyline through `points`, for example a trace from `X__hist` values:
    /// `canvas.polyline(t.values().iter().copied().zip(x.values().iter().copied()))`.
    pub fn polyline(&mut self, points: impl IntoIterator<Item = P>) -> ShapeRef<'_> {
        self.lines("polyline", vec![points.into_iter().collect()], false)
    }

    /// A closed polygon through `points`.
    pub fn polygon(&mut self, points: impl IntoIterator<Item = P>) -> ShapeRef<'_> {
        self.lines("polygon", vec![points.into_iter().collect()], true)
    }

    /// A `width` by `height` rectangle centred at `center`, rotated `angle` degrees
    /// counterclockwise about its centre (see [`centered_rectangle`]).
    pub fn rectangle(&mut self, center: P, width: f64, height: f64, angle: f64) -> ShapeRef<'_> {
        let corners = centered_rectangle(center, width, height, angle).corners();
        self.lines("rectangle", vec![corners.to_vec()], true)
    }

    /// A circle.
    pub fn circle(&mut self, center: P, radius: f64) -> ShapeRef<'_> {
        let mut points = arc_points(center, radius, 0.0, 360.0);
        points.pop();
        self.lines("circle", vec![points], true)
    }

    /// An arc of a circle from `start` to `end` degrees, counterclockwise when `end > start`.
    pub fn arc(&mut self, center: P, radius: f64, start: f64, end: f64) -> ShapeRef<'_> {
        self.lines("arc", vec![arc_points(center, radius, start, end)], false)
    }

    /// A wedge (pie slice) from `start` to `end` degrees; fill it to show an angle.
    pub fn wedge(&mut self, center: P, radius: f64, start: f64, end: f64) -> ShapeRef<'_> {
        let mut points = vec![center];
        points.extend(arc_points(center, radius, start, end));
        self.lines("wedge", vec![points], true)
    }

    /// The original's zig-zag spring from `a` to `b`, `width` wide, with `n` zig-zags
    /// (see [`spring`]).
    /// At most [`MAX_SPRING_ZIGZAGS`]; more are refused when the drawing is rendered.
    pub fn spring(&mut self, a: P, b: P, width: f64, n: usize) -> ShapeRef<'_> {
        if n > MAX_SPRING_ZIGZAGS {
            let shape = self.lines("spring", vec![vec![a, b]], false);
            shape.shape.refused = Some(format!(
                "{n} zig-zags, but at most {MAX_SPRING_ZIGZAGS} can be drawn (a spring is usually drawn with 5 to 20)"
            ));
            return shape;
        }
        let (x, y) = spring(a.0, b.0, a.1, b.1, width, n);
        self.lines("spring", vec![x.into_iter().zip(y).collect()], false)
    }

    /// A viscous damper (dashpot) from `a` to `b`, `width` wide: a rod from `a` ending in
    /// a piston inside a cylinder that is open towards `a` and joined to `b`.
    pub fn damper(&mut self, a: P, b: P, width: f64) -> ShapeRef<'_> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let d = dx.hypot(dy);
        let (ux, uy) = if d > 0.0 {
            (dx / d, dy / d)
        } else {
            (1.0, 0.0)
        };
        let at = |s: f64, n: f64| (a.0 + s * d * ux - n * uy, a.1 + s * d * uy + n * ux);
        let h = width / 2.0;
        let parts = vec![
            vec![at(0.0, 0.0), at(0.55, 0.0)],
            vec![at(0.55, -0.75 * h), at(0.55, 0.75 * h)],
            vec![at(0.3, h), at(0.75, h), at(0.75, -h), at(0.3, -h)],
            vec![at(0.75, 0.0), at(1.0, 0.0)],
        ];
        self.lines("damper", parts, false)
    }

    /// Hatched ground: a line from `a` to `b` with 45° hatches `depth` long and apart on
    /// its right-hand side walking from `a` to `b` (below a floor drawn left to right, left
    /// of a wall drawn downwards).
    pub fn ground(&mut self, a: P, b: P, depth: f64) -> ShapeRef<'_> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let d = dx.hypot(dy);
        let mut parts = vec![vec![a, b]];
        if d > 0.0 && depth > 0.0 && depth.is_finite() {
            let (ux, uy) = (dx / d, dy / d);
            // Right-hand normal, then the hatch direction: down-and-back at 45 degrees.
            let (rx, ry) = (uy, -ux);
            let k = std::f64::consts::FRAC_1_SQRT_2 * depth;
            let (hx, hy) = (k * (rx - ux), k * (ry - uy));
            let count = ((d / depth).floor() as usize).min(10_000);
            for i in 1..=count {
                let s = i as f64 * depth;
                let p = (a.0 + s * ux, a.1 + s * uy);
                parts.push(vec![p, (p.0 + hx, p.1 + hy)]);
            }
        }
        self.lines("ground", parts, false)
    }

    /// Text with its lower-left corner at `at` (see [`ShapeRef::centered`]).
    pub fn text(&mut self, at: P, text: impl Into<String>) -> ShapeRef<'_> {
        self.push(
            "text",
            Geometry::Text {
                at,
                text: text.into(),
            },
        )
    }

    /// The x axis limits, in model units.
    pub fn xlim(&mut self, left: f64, right: f64) -> &mut Self {
        self.xlim = Some((left, right));
        self
    }

    /// The y axis limits, in model units.
    pub fn ylim(&mut self, bottom: f64, top: f64) -> &mut Self {
        self.ylim = Some((bottom, top));
        self
    }

    /// Whether one unit is as long on both axes (default true). The limits are kept and
    /// the plotting box shrinks to fit.
    pub fn equal_aspect(&mut self, equal: bool) -> &mut Self {
        self.equal = equal;
        self
    }

    /// The title above the drawing.
    pub fn title(&mut self, title: impl Into<String>) -> &mut Self {
        self.title = Some(title.into());
        self
    }

    /// The x axis label, with its unit: `"Distance [m]"`.
    pub fn xlabel(&mut self, label: impl Into<String>) -> &mut Self {
        self.xlabel = Some(label.into());
        self
    }

    /// The y axis label, with its unit.
    pub fn ylabel(&mut self, label: impl Into<String>) -> &mut Self {
        self.ylabel = Some(label.into());
        self
    }

    /// The picture size in pixels (width, height), each from 100 to 10000. Without it, an
    /// equal-aspect drawing gets a size that its limits fill (at most 1000x700), any other
    /// 1000x700.
    pub fn set_size(&mut self, width: u32, height: u32) -> &mut Self {
        self.size = Some((width, height));
        self
    }

    /// The number of shapes drawn so far.
    pub fn len(&self) -> usize {
        self.shapes.len()
    }

    /// Whether nothing was drawn.
    pub fn is_empty(&self) -> bool {
        self.shapes.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parts(canvas: &Canvas, i: usize) -> &Vec<Vec<P>> {
        match &canvas.shapes[i].geometry {
            Geometry::Lines { parts, .. } => parts,
            Geometry::Text { .. } => panic!("a text"),
        }
    }

    fn near(a: P, b: P) -> bool {
        (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12
    }

    #[test]
    fn ground_hatches_lie_on_the_right_hand_side() {
        let mut c = Canvas::new();
        c.ground((0.0, 0.0), (1.0, 0.0), 0.25);
        let p = parts(&c, 0);
        assert_eq!(p.len(), 5, "the line and one hatch per 0.25");
        let h = std::f64::consts::FRAC_1_SQRT_2 * 0.25;
        for (k, hatch) in p[1..].iter().enumerate() {
            let s = 0.25 * (k + 1) as f64;
            assert!(
                near(hatch[0], (s, 0.0)) && near(hatch[1], (s - h, -h)),
                "{hatch:?}"
            );
        }
        // A wall drawn downwards is hatched on its left.
        c.ground((0.0, 1.0), (0.0, 0.0), 0.5);
        assert!(parts(&c, 1)[1..].iter().all(|h| h[1].0 < 0.0));
    }

    #[test]
    fn arcs_wedges_and_dampers_end_where_asked() {
        let mut c = Canvas::new();
        c.arc((1.0, 1.0), 2.0, 0.0, 90.0);
        let arc = &parts(&c, 0)[0];
        assert!(near(arc[0], (3.0, 1.0)));
        assert!(
            (arc[arc.len() - 1].0 - 1.0).abs() < 1e-12
                && (arc[arc.len() - 1].1 - 3.0).abs() < 1e-12
        );
        assert!(arc
            .iter()
            .all(|p| ((p.0 - 1.0).hypot(p.1 - 1.0) - 2.0).abs() < 1e-12));
        c.wedge((0.0, 0.0), 1.0, 0.0, 45.0);
        assert_eq!(parts(&c, 1)[0][0], (0.0, 0.0));
        c.damper((0.0, 0.0), (0.0, 2.0), 0.4);
        let d = parts(&c, 2);
        assert!(near(d[0][0], (0.0, 0.0)) && near(d[3][1], (0.0, 2.0)));
        // The cylinder walls stand half the width either side of the axis.
        assert!(d[2].iter().all(|p| (p.0.abs() - 0.2).abs() < 1e-12));
        c.circle((0.0, 0.0), 1.0);
        assert_eq!(parts(&c, 3)[0].len(), TURN_SEGMENTS as usize);
    }
}
