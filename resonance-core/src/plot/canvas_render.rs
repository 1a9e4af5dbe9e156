//! Rendering the display list: the picture's size and layout in pixels, the checks made
//! before anything is drawn, and the shapes drawn with plotters inside clipped axes.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::Color as _;

use crate::error::{Error, Result};
use crate::plot::axes::{self, desc_font, label_font, title_font};
use crate::plot::canvas::{Canvas, Color, Geometry, MAX_TEXT_SIZE, P};
use crate::plot::clip::Clip;
use crate::plot::output::{picture_methods, Draw, DEFAULT_SIZE, FONT};

impl From<Color> for RGBColor {
    fn from(Color(r, g, b): Color) -> Self {
        RGBColor(r, g, b)
    }
}

impl Canvas {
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

    /// Every point of every shape (a text's anchor), for the fitted limits.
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
            let color = RGBColor::from(shape.color);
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
                                        RGBColor::from(fill).filled(),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::canvas::MAX_SPRING_ZIGZAGS;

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
}
