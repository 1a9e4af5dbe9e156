//! The drawing kit of configuration drawings: shapes in model units, rendered with axes.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::Color as _;

use crate::error::{Error, Result};
use crate::plot::axes::{self, desc_font, label_font, title_font};
use crate::plot::geometry::{centered_rectangle, spring};
use crate::plot::output::{picture_methods, Draw, DEFAULT_SIZE, FONT};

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

    fn rgb(self) -> RGBColor {
        RGBColor(self.0, self.1, self.2)
    }
}

/// A point in model units.
type P = (f64, f64);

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
/// ```
/// use resonance_core::plot::{Canvas, Color};
/// let mut canvas = Canvas::new();
/// canvas.ground((-1.0, -0.5), (3.0, -0.5), 0.1);
/// canvas.spring((-1.0, 0.0), (1.0, 0.0), 0.25, 8);
/// canvas.rectangle((1.5, 0.0), 1.0, 1.0, 0.0).fill(Color::LIGHT_GRAY);
/// canvas.xlim(-1.5, 3.5).ylim(-1.0, 1.5).xlabel("Distance [m]");
/// let path = std::env::temp_dir().join("resonance-doc-canvas.svg");
/// canvas.save(&path)?;
/// # Ok::<(), resonance_core::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Canvas {
    pub(crate) shapes: Vec<Shape>,
    pub(crate) xlim: Option<(f64, f64)>,
    pub(crate) ylim: Option<(f64, f64)>,
    pub(crate) equal: bool,
    title: Option<String>,
    xlabel: Option<String>,
    ylabel: Option<String>,
    size: Option<(u32, u32)>,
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

    /// The picture size in pixels.
    pub fn size(&self) -> (u32, u32) {
        self.size.unwrap_or_else(|| self.fitted_size())
    }

    fn title_height(&self) -> i32 {
        if self.title.is_some() {
            40
        } else {
            0
        }
    }

    fn fitted_size(&self) -> (u32, u32) {
        let ((xa, xb), (ya, yb)) = self.limits();
        let ratio = (xb - xa) / (yb - ya);
        if !(self.equal && ratio.is_finite() && ratio > 0.0) {
            return DEFAULT_SIZE;
        }
        let (max_w, max_h) = (
            DEFAULT_SIZE.0 as f64 - (Y_AREA + 2 * MARGIN) as f64,
            DEFAULT_SIZE.1 as f64 - (X_AREA + 2 * MARGIN + self.title_height()) as f64,
        );
        let (mut bw, mut bh) = (max_w, max_w / ratio);
        if bh > max_h {
            (bw, bh) = (max_h * ratio, max_h);
        }
        (
            (bw.max(200.0) as i32 + Y_AREA + 2 * MARGIN) as u32,
            (bh.max(120.0) as i32 + X_AREA + 2 * MARGIN + self.title_height()) as u32,
        )
    }

    /// The number of shapes drawn so far.
    pub fn len(&self) -> usize {
        self.shapes.len()
    }

    /// Whether nothing was drawn.
    pub fn is_empty(&self) -> bool {
        self.shapes.is_empty()
    }

    fn points(&self) -> impl Iterator<Item = P> + '_ {
        self.shapes.iter().flat_map(|s| match &s.geometry {
            Geometry::Lines { parts, .. } => parts.iter().flatten().copied().collect::<Vec<_>>(),
            Geometry::Text { at, .. } => vec![*at],
        })
    }

    /// The limits drawn: those set, or the shapes' extent with a 5 % margin.
    pub(crate) fn limits(&self) -> ((f64, f64), (f64, f64)) {
        let fit = |coord: fn(&P) -> f64| {
            let e = axes::extent(self.points().map(|p| coord(&p))).unwrap_or((-1.0, 1.0));
            axes::padded(e, 0.05)
        };
        (
            self.xlim.unwrap_or_else(|| fit(|p| p.0)),
            self.ylim.unwrap_or_else(|| fit(|p| p.1)),
        )
    }

    /// Where the plotting box lies in the picture, in pixels: left, top, width, height.
    pub(crate) fn layout(&self) -> (i32, i32, i32, i32) {
        let (w, h) = self.size();
        let (w, h) = (w as i32, h as i32);
        let title = self.title_height();
        let (left, right, top, bottom) = (MARGIN + Y_AREA, MARGIN, MARGIN + title, MARGIN + X_AREA);
        let (mut pw, mut ph) = ((w - left - right).max(10), (h - top - bottom).max(10));
        let (mut x0, mut y0) = (left, top);
        if self.equal {
            let ((xa, xb), (ya, yb)) = self.limits();
            let per_px = ((xb - xa) / pw as f64).max((yb - ya) / ph as f64);
            let (nw, nh) = (
                ((xb - xa) / per_px).round() as i32,
                ((yb - ya) / per_px).round() as i32,
            );
            x0 += (pw - nw) / 2;
            y0 += (ph - nh) / 2;
            (pw, ph) = (nw.max(10), nh.max(10));
        }
        (x0, y0, pw, ph)
    }

    /// The pixel of a model point, as the rendered picture places it.
    pub fn pixel(&self, point: P) -> (i32, i32) {
        let ((xa, xb), (ya, yb)) = self.limits();
        let (x0, y0, pw, ph) = self.layout();
        let px = x0 as f64 + (point.0 - xa) / (xb - xa) * (pw - 1) as f64;
        let py = y0 as f64 + (yb - point.1) / (yb - ya) * (ph - 1) as f64;
        (px.round() as i32, py.round() as i32)
    }
}

picture_methods!(Canvas);

/// Space for the y tick labels and label, and for the x ones, in pixels.
const Y_AREA: i32 = 80;
const X_AREA: i32 = 60;
const MARGIN: i32 = 15;

fn check_limits(which: &str, (a, b): (f64, f64)) -> Result<()> {
    for v in [a, b] {
        crate::error::finite(|| format!("the {which} axis limit of the drawing"), v)?;
    }
    if b <= a {
        return Err(Error::PlotData {
            what: "configuration drawing",
            why: format!(
                "the {which} axis limits ({a}, {b}) must increase; give the smaller first"
            ),
        });
    }
    Ok(())
}

impl Draw for Canvas {
    fn pixels(&self) -> (u32, u32) {
        self.size()
    }

    fn check(&self) -> Result<()> {
        for (i, shape) in self.shapes.iter().enumerate() {
            let bad = match &shape.geometry {
                Geometry::Lines { parts, .. } => parts
                    .iter()
                    .flatten()
                    .flat_map(|p| [p.0, p.1])
                    .find(|v| !v.is_finite()),
                Geometry::Text { at, .. } => [at.0, at.1].into_iter().find(|v| !v.is_finite()),
            };
            if let Some(value) = bad {
                return Err(Error::NonFinite {
                    what: format!(
                        "a coordinate of the {} (shape {} of the configuration drawing)",
                        shape.kind,
                        i + 1
                    ),
                    value,
                });
            }
            crate::error::finite(
                || format!("the line width of the {}", shape.kind),
                shape.width,
            )?;
            let refused = shape.refused.clone().or_else(|| {
                let size = shape.text_size;
                let text = matches!(shape.geometry, Geometry::Text { .. });
                (text && !(size > 0.0 && size <= MAX_TEXT_SIZE)).then(|| {
                    format!(
                        "the text size {size} px, but it must be more than 0 and at most {MAX_TEXT_SIZE} px"
                    )
                })
            });
            if let Some(why) = refused {
                return Err(Error::PlotData {
                    what: "configuration drawing",
                    why: format!(
                        "the {} (shape {} of the drawing) has {why}",
                        shape.kind,
                        i + 1
                    ),
                });
            }
        }
        let (x, y) = self.limits();
        check_limits("x", x)?;
        check_limits("y", y)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, bitmap: bool) -> Result<()> {
        use crate::plot::output::fail;
        let ((xa, xb), (ya, yb)) = self.limits();
        let (x0, y0, pw, ph) = self.layout();
        let (w, h) = self.size();
        let (w, h) = (w as i32, h as i32);
        if let Some(title) = &self.title {
            root.draw(&Text::new(
                title.clone(),
                (w / 2, MARGIN + 8),
                title_font().pos(Pos::new(HPos::Center, VPos::Top)),
            ))
            .map_err(fail)?;
        }
        // The chart area: the plotting box plus the label areas left of and below it.
        let area = root.margin(
            y0,
            (h - y0 - ph - X_AREA).max(0),
            (x0 - Y_AREA).max(0),
            (w - x0 - pw).max(0),
        );
        let (xs, ys) = (
            axes::AxisSpec::linear((xa, xb), None),
            axes::AxisSpec::linear((ya, yb), None),
        );
        let mut chart = ChartBuilder::on(&area)
            .x_label_area_size(X_AREA)
            .y_label_area_size(Y_AREA)
            .build_cartesian_2d(xs.ranged(), ys.ranged())
            .map_err(fail)?;
        let xf = |v: &f64| axes::short_number(*v);
        let yf = |v: &f64| axes::short_number(*v);
        let mut mesh = chart.configure_mesh();
        mesh.bold_line_style(RGBColor(235, 235, 235))
            .label_style(label_font())
            .axis_desc_style(desc_font())
            .x_label_formatter(&xf)
            .y_label_formatter(&yf);
        if let Some(l) = &self.xlabel {
            mesh.x_desc(l.as_str());
        }
        if let Some(l) = &self.ylabel {
            mesh.y_desc(l.as_str());
        }
        mesh.draw().map_err(fail)?;
        let clip = Clip { xa, xb, ya, yb };
        for shape in &self.shapes {
            let color = shape.color.rgb();
            let stroke = color.stroke_width(shape.width.round().max(1.0) as u32);
            match &shape.geometry {
                Geometry::Lines { parts, closed } => {
                    for part in parts {
                        if *closed {
                            let poly = clip.polygon(part);
                            if poly.len() < 2 {
                                continue;
                            }
                            if let Some(fill) = shape.fill {
                                chart
                                    .draw_series(std::iter::once(Polygon::new(
                                        poly.clone(),
                                        fill.rgb().filled(),
                                    )))
                                    .map_err(fail)?;
                            }
                            let mut ring = poly;
                            ring.push(ring[0]);
                            // Edges added by clipping lie on the border; drawing them
                            // there is what matplotlib's clipped patches show too.
                            if bitmap && shape.width > 1.5 {
                                let px: Vec<(i32, i32)> =
                                    ring.iter().map(|p| chart.backend_coord(p)).collect();
                                axes::thick_polyline(root, &px, shape.width, color)?;
                            } else {
                                chart
                                    .draw_series(std::iter::once(PathElement::new(ring, stroke)))
                                    .map_err(fail)?;
                            }
                        } else {
                            for piece in clip.polyline(part) {
                                if bitmap && shape.width > 1.5 {
                                    let px: Vec<(i32, i32)> =
                                        piece.iter().map(|p| chart.backend_coord(p)).collect();
                                    axes::thick_polyline(root, &px, shape.width, color)?;
                                } else {
                                    chart
                                        .draw_series(std::iter::once(PathElement::new(
                                            piece, stroke,
                                        )))
                                        .map_err(fail)?;
                                }
                            }
                        }
                    }
                }
                Geometry::Text { at, text } => {
                    if clip.contains(*at) {
                        let style = (FONT, shape.text_size).into_font().color(&color).pos(
                            if shape.centered {
                                Pos::new(HPos::Center, VPos::Center)
                            } else {
                                Pos::new(HPos::Left, VPos::Bottom)
                            },
                        );
                        chart
                            .draw_series(std::iter::once(Text::new(text.clone(), *at, style)))
                            .map_err(fail)?;
                    }
                }
            }
        }
        Ok(())
    }
}

/// The axis box shapes are clipped to.
struct Clip {
    xa: f64,
    xb: f64,
    ya: f64,
    yb: f64,
}

impl Clip {
    fn contains(&self, p: P) -> bool {
        (self.xa..=self.xb).contains(&p.0) && (self.ya..=self.yb).contains(&p.1)
    }

    /// The part of segment `a`-`b` inside the box (Liang-Barsky), if any.
    fn segment(&self, a: P, b: P) -> Option<(P, P)> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, a.0 - self.xa),
            (dx, self.xb - a.0),
            (-dy, a.1 - self.ya),
            (dy, self.yb - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        // Unclipped ends are kept exactly, so consecutive segments stay joined.
        let at = |t: f64| {
            if t <= 0.0 {
                a
            } else if t >= 1.0 {
                b
            } else {
                (a.0 + t * dx, a.1 + t * dy)
            }
        };
        (t0 <= t1).then(|| (at(t0), at(t1)))
    }

    /// The visible pieces of a polyline.
    fn polyline(&self, points: &[P]) -> Vec<Vec<P>> {
        let mut pieces: Vec<Vec<P>> = Vec::new();
        let mut current: Vec<P> = Vec::new();
        for w in points.windows(2) {
            match self.segment(w[0], w[1]) {
                Some((a, b)) => {
                    if current.last() != Some(&a) {
                        if current.len() > 1 {
                            pieces.push(std::mem::take(&mut current));
                        }
                        current.clear();
                        current.push(a);
                    }
                    current.push(b);
                }
                None => {
                    if current.len() > 1 {
                        pieces.push(std::mem::take(&mut current));
                    }
                    current.clear();
                }
            }
        }
        if current.len() > 1 {
            pieces.push(current);
        }
        pieces
    }

    /// The polygon clipped to the box (Sutherland-Hodgman).
    fn polygon(&self, points: &[P]) -> Vec<P> {
        type Inside = fn(&Clip, P) -> bool;
        type Cut = fn(&Clip, P, P) -> P;
        let edges: [(Inside, Cut); 4] = [
            (|c, p| p.0 >= c.xa, |c, a, b| at_x(a, b, c.xa)),
            (|c, p| p.0 <= c.xb, |c, a, b| at_x(a, b, c.xb)),
            (|c, p| p.1 >= c.ya, |c, a, b| at_y(a, b, c.ya)),
            (|c, p| p.1 <= c.yb, |c, a, b| at_y(a, b, c.yb)),
        ];
        let mut out = points.to_vec();
        for (inside, cut) in edges {
            let input = std::mem::take(&mut out);
            for (i, &p) in input.iter().enumerate() {
                let prev = input[(i + input.len() - 1) % input.len()];
                match (inside(self, prev), inside(self, p)) {
                    (true, true) => out.push(p),
                    (true, false) => out.push(cut(self, prev, p)),
                    (false, true) => {
                        out.push(cut(self, prev, p));
                        out.push(p);
                    }
                    (false, false) => {}
                }
            }
        }
        out
    }
}

fn at_x(a: P, b: P, x: f64) -> P {
    let t = (x - a.0) / (b.0 - a.0);
    (x, a.1 + t * (b.1 - a.1))
}

fn at_y(a: P, b: P, y: f64) -> P {
    let t = (y - a.1) / (b.1 - a.1);
    (a.0 + t * (b.0 - a.0), y)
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

    /// Sizes that cannot be drawn are refused when rendered, naming the shape and limit.
    #[test]
    fn drawing_sizes_are_refused_when_rendered() {
        let path = std::env::temp_dir().join("resonance-test-refused.svg");
        let mut c = Canvas::new();
        c.line((0.0, 0.0), (1.0, 1.0));
        c.spring((0.0, 0.0), (1.0, 0.0), 0.1, usize::MAX);
        assert_eq!(
            c.save(&path).unwrap_err().to_string(),
            format!("cannot draw the configuration drawing: the spring (shape 2 of the drawing) has {} zig-zags, but at most 10000 can be drawn (a spring is usually drawn with 5 to 20)", usize::MAX)
        );
        for size in [f64::NAN, 0.0, -3.0, 1e9] {
            let mut c = Canvas::new();
            c.text((0.0, 0.0), "m").size(size);
            assert_eq!(
                c.save(&path).unwrap_err().to_string(),
                format!("cannot draw the configuration drawing: the text (shape 1 of the drawing) has the text size {size} px, but it must be more than 0 and at most 1000 px")
            );
        }
        let mut c = Canvas::new();
        c.spring((0.0, 0.0), (1.0, 0.0), 0.1, MAX_SPRING_ZIGZAGS);
        c.text((0.0, 0.5), "ok").size(MAX_TEXT_SIZE);
        c.save(&path).unwrap();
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

    #[test]
    fn clipping() {
        let clip = Clip {
            xa: 0.0,
            xb: 1.0,
            ya: 0.0,
            yb: 1.0,
        };
        assert_eq!(
            clip.segment((-1.0, 0.5), (2.0, 0.5)),
            Some(((0.0, 0.5), (1.0, 0.5)))
        );
        assert_eq!(clip.segment((-1.0, 2.0), (2.0, 2.0)), None);
        let pieces = clip.polyline(&[(0.5, 0.5), (0.5, 2.0), (0.7, 2.0), (0.7, 0.5)]);
        assert_eq!(pieces.len(), 2);
        let square = clip.polygon(&[(0.5, 0.5), (1.5, 0.5), (1.5, 1.5), (0.5, 1.5)]);
        assert!(square.iter().all(|p| clip.contains(*p)));
        assert_eq!(square.len(), 4);
        assert!(clip
            .polygon(&[(2.0, 2.0), (3.0, 2.0), (3.0, 3.0)])
            .is_empty());
    }
}
