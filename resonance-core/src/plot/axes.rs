//! Axis helpers shared by the plots: ranges, log decades, label text, decimation.

use plotters::prelude::*;

use crate::error::{count, Error, Result};
use crate::plot::output::FONT;

/// Line colour of data curves (matplotlib's first colour, which course material shows).
pub(crate) const CURVE: RGBColor = RGBColor(31, 119, 180);
/// Colour of the second curve kind (phase), matplotlib's second colour.
pub(crate) const CURVE2: RGBColor = RGBColor(214, 39, 40);

/// Axis description font size in pixels.
pub(crate) const DESC_PX: f64 = 20.0;
/// Tick label font size in pixels.
pub(crate) const LABEL_PX: f64 = 16.0;
/// Caption font size in pixels.
pub(crate) const TITLE_PX: f64 = 22.0;

pub(crate) fn desc_font() -> TextStyle<'static> {
    (FONT, DESC_PX).into_font().color(&BLACK)
}

pub(crate) fn label_font() -> TextStyle<'static> {
    (FONT, LABEL_PX).into_font().color(&BLACK)
}

pub(crate) fn title_font() -> TextStyle<'static> {
    (FONT, TITLE_PX).into_font().color(&BLACK)
}

/// The smallest and largest of `values` (finite values assumed).
pub(crate) fn extent(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values.into_iter().fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
    })
}

/// `(lo, hi)` widened by `fraction` of its span on each side; a zero span gets a width
/// proportional to its value (or 1), so a constant signal still shows.
pub(crate) fn padded((lo, hi): (f64, f64), fraction: f64) -> (f64, f64) {
    let span = hi - lo;
    if span > 0.0 {
        (lo - fraction * span, hi + fraction * span)
    } else {
        let half = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        (lo - half, hi + half)
    }
}

/// Refuses a non-finite value, naming where it is.
pub(crate) fn check_finite(values: &[f64], what: impl Fn(usize) -> String) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(Error::NonFinite {
            what: what(i),
            value: values[i],
        }),
    }
}

/// Refuses data whose lengths differ or that has fewer than two points; each list is
/// named by its `(singular, plural)` noun.
pub(crate) fn check_lengths(what: &'static str, lengths: &[(&str, &str, usize)]) -> Result<()> {
    let (first_one, first, n) = lengths[0];
    for &(one, many, len) in &lengths[1..] {
        if len != n {
            let (verb, many_first) = if n == 1 {
                ("is", first_one)
            } else {
                ("are", first)
            };
            return Err(Error::PlotData {
                what,
                why: format!(
                    "there {verb} {n} {many_first} but {}; give one value for each",
                    count(&len, one, many)
                ),
            });
        }
    }
    if n < 2 {
        return Err(Error::PlotData {
            what,
            why: format!(
                "it needs at least 2 {first} to draw a curve, and there {} {n}",
                if n == 1 { "is" } else { "are" }
            ),
        });
    }
    Ok(())
}

/// Refuses frequencies that do not increase strictly (or are not positive, for log axes).
pub(crate) fn check_frequencies(what: &'static str, f: &[f64], positive: bool) -> Result<()> {
    check_finite(f, |i| format!("frequency {i} of the {what}"))?;
    if let Some(i) = (1..f.len()).find(|&i| f[i] <= f[i - 1]) {
        return Err(Error::PlotData {
            what,
            why: format!(
                "the frequencies must increase, but frequency {i} ({} rad/s) is not above frequency {} ({} rad/s)",
                f[i],
                i - 1,
                f[i - 1]
            ),
        });
    }
    if positive && f[0] <= 0.0 {
        return Err(Error::PlotData {
            what,
            why: format!(
                "its frequency axis is logarithmic, so every frequency must be positive, and the first is {} rad/s; start the grid at a small positive frequency",
                f[0]
            ),
        });
    }
    Ok(())
}

/// The log10 range shown for data whose log10 spans `(lo, hi)`: 5 % of the span (at least
/// a tenth of a decade) added on each side, so that peaks do not touch the frame.
pub(crate) fn log_range((lo, hi): (f64, f64)) -> (f64, f64) {
    let pad = (0.05 * (hi - lo)).max(0.1);
    (lo - pad, hi + pad)
}

/// Ticks of a log axis in log10 units: bold at each decade inside `(a, b)` (and at 2 and
/// 5 times each when fewer than two decades show), light at 1..9 times each decade.
pub(crate) fn decade_ticks((a, b): (f64, f64)) -> (Vec<f64>, Vec<f64>) {
    let inside = |v: &f64| *v >= a - 1e-12 && *v <= b + 1e-12;
    let decades = a.floor() as i64..=b.ceil() as i64;
    let mut bold: Vec<f64> = decades.clone().map(|k| k as f64).filter(inside).collect();
    if bold.len() < 3 {
        bold = decades
            .clone()
            .flat_map(|k| [1.0f64, 2.0, 5.0].map(|m| k as f64 + m.log10()))
            .filter(inside)
            .collect();
    }
    let light = decades
        .flat_map(|k| (1..10).map(move |m| k as f64 + (m as f64).log10()))
        .filter(inside)
        .collect();
    (bold, light)
}

/// A log10 tick value as printed on log axes: `10⁻³`, `10⁰`, `10²`, or `2×10⁻³` between
/// decades.
pub(crate) fn power_of_ten(exponent: f64) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let k = (exponent + 1e-9).floor() as i64;
    let mantissa = 10f64.powf(exponent - k as f64).round() as i64;
    let mut s = if mantissa > 1 && mantissa < 10 {
        format!("{mantissa}×10")
    } else {
        String::from("10")
    };
    if k < 0 {
        s.push('⁻');
    }
    for c in k.unsigned_abs().to_string().chars() {
        s.push(DIGITS[c as usize - '0' as usize]);
    }
    s
}

/// A number for a label: at most 4 significant digits, no trailing zeros.
pub(crate) fn short_number(v: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let magnitude = v.abs().log10().floor();
    if !(-3.0..5.0).contains(&magnitude) {
        return format!("{v:.3e}");
    }
    let decimals = (3.0 - magnitude).max(0.0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// `name [unit]`, or `name` without a unit; powers print as superscripts (`m/s²`).
pub(crate) fn with_unit(name: &str, unit: Option<&str>) -> String {
    match unit {
        Some(u) if !u.is_empty() => {
            let u = u.replace("^-1", "⁻¹").replace("^2", "²").replace("^3", "³");
            format!("{name} [{u}]")
        }
        _ => name.to_string(),
    }
}

/// At most about `2 * buckets` points that keep the visible envelope of a long curve: the
/// first, minimum, maximum and last point of each run of samples, in order.
pub(crate) fn decimate(x: &[f64], y: &[f64], buckets: usize) -> Vec<(f64, f64)> {
    let n = x.len();
    if n <= 4 * buckets.max(1) {
        return x.iter().copied().zip(y.iter().copied()).collect();
    }
    let per = n.div_ceil(buckets);
    let mut out = Vec::with_capacity(4 * buckets + 1);
    for start in (0..n).step_by(per) {
        let end = (start + per).min(n);
        let (mut lo, mut hi) = (start, start);
        for i in start..end {
            if y[i] < y[lo] {
                lo = i;
            }
            if y[i] > y[hi] {
                hi = i;
            }
        }
        let mut idx = [start, lo, hi, end - 1];
        idx.sort_unstable();
        for (j, &i) in idx.iter().enumerate() {
            if j == 0 || i != idx[j - 1] {
                out.push((x[i], y[i]));
            }
        }
    }
    out
}

/// "Nice" ticks (1, 2 or 5 times a power of ten apart) inside `(lo, hi)`, at most `max`.
pub(crate) fn nice_ticks((lo, hi): (f64, f64), max: usize) -> Vec<f64> {
    let span = hi - lo;
    if span.is_nan() || span <= 0.0 || span.is_infinite() {
        return vec![lo];
    }
    let raw = span / max.max(2) as f64;
    let power = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|&s| span / s <= max as f64)
        .unwrap_or(10.0 * power);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            // Print 0.30000000000000004 as 0.3: round to the step's decimals.
            if v.abs() < step * 1e-9 {
                0.0
            } else {
                v
            }
        })
        .collect()
}

/// Ticks for an angle axis in degrees: multiples of 15, 30, 45, 90, 180, ... degrees,
/// the finest step that gives at most 10 (so 0 to 180 is labelled every 30 degrees).
pub(crate) fn degree_ticks((lo, hi): (f64, f64)) -> Vec<f64> {
    let mut step = 15.0;
    for s in [15.0, 30.0, 45.0] {
        step = s;
        if (hi - lo) / s <= 10.0 {
            break;
        }
    }
    while (hi - lo) / step > 10.0 && step < 1e12 {
        step *= 2.0;
    }
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// One axis of a panel: its range, ticks, and whether it is a log10 axis.
pub(crate) struct AxisSpec {
    pub range: (f64, f64),
    pub bold: Vec<f64>,
    pub light: Vec<f64>,
    pub log: bool,
    pub desc: Option<String>,
    pub labels: bool,
}

impl AxisSpec {
    /// A linear axis over `range` (already padded) with nice ticks.
    pub fn linear(range: (f64, f64), desc: Option<String>) -> Self {
        Self {
            range,
            bold: nice_ticks(range, 8),
            light: Vec::new(),
            log: false,
            desc,
            labels: true,
        }
    }

    /// A linear axis of angles in degrees, ticks at multiples of 45 degrees.
    pub fn degrees(range: (f64, f64), desc: Option<String>) -> Self {
        Self {
            bold: degree_ticks(range),
            ..Self::linear(range, desc)
        }
    }

    /// A log axis for data whose log10 spans `log_extent`: decade labels, minor lines.
    pub fn log10(log_extent: (f64, f64), desc: Option<String>) -> Self {
        let range = log_range(log_extent);
        let (bold, light) = decade_ticks(range);
        Self {
            range,
            bold,
            light,
            log: true,
            desc,
            labels: true,
        }
    }

    /// The same axis without tick labels or description (a shared axis of upper panels).
    pub fn unlabelled(mut self) -> Self {
        self.labels = false;
        self.desc = None;
        self
    }

    /// The plotters coordinate of this axis, with its own ticks.
    pub fn ranged(&self) -> Ticked {
        Ticked {
            lo: self.range.0,
            hi: self.range.1,
            bold: self.bold.clone(),
            light: self.light.clone(),
        }
    }

    fn format(&self, v: f64) -> String {
        if !self.labels {
            String::new()
        } else if self.log {
            power_of_ten(v)
        } else {
            short_number(v)
        }
    }
}

/// A linear f64 axis whose ticks we choose (plotters' own `WithKeyPoints` wrapper does
/// not accept custom label formatters on float axes).
#[derive(Clone, Debug)]
pub(crate) struct Ticked {
    lo: f64,
    hi: f64,
    bold: Vec<f64>,
    light: Vec<f64>,
}

impl plotters::coord::ranged1d::Ranged for Ticked {
    type FormatOption = plotters::coord::ranged1d::DefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        // The same mapping as plotters' own f64 axes.
        if self.hi == self.lo {
            return (limit.1 - limit.0) / 2;
        }
        let logic = (v - self.lo) / (self.hi - self.lo);
        let length = limit.1 - limit.0;
        if length == 0 || !logic.is_finite() {
            return if logic > 0.5 { limit.1 } else { limit.0 };
        }
        if length > 0 {
            limit.0 + (length as f64 * logic + 1e-3).floor() as i32
        } else {
            limit.0 + (length as f64 * logic - 1e-3).ceil() as i32
        }
    }

    fn key_points<H: plotters::coord::ranged1d::KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.light.clone()
        } else {
            self.bold.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

/// A thick polyline in pixels as filled quads with round joins: plotters' own thick lines
/// leave gaps in nearly vertical segments of bitmaps.
pub(crate) fn thick_polyline<DB: DrawingBackend>(
    root: &plotters::drawing::DrawingArea<DB, plotters::coord::Shift>,
    points: &[(i32, i32)],
    width: f64,
    color: RGBColor,
) -> Result<()> {
    use crate::plot::output::fail;
    let half = width / 2.0;
    let style = color.filled();
    for w in points.windows(2) {
        let (a, b) = (
            (w[0].0 as f64, w[0].1 as f64),
            (w[1].0 as f64, w[1].1 as f64),
        );
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let d = dx.hypot(dy);
        if d == 0.0 {
            continue;
        }
        let (nx, ny) = (-dy / d * half, dx / d * half);
        let corner =
            |p: (f64, f64), s: f64| ((p.0 + s * nx).round() as i32, (p.1 + s * ny).round() as i32);
        root.draw(&Polygon::new(
            vec![
                corner(a, 1.0),
                corner(b, 1.0),
                corner(b, -1.0),
                corner(a, -1.0),
            ],
            style,
        ))
        .map_err(fail)?;
    }
    let r = half.round().max(1.0) as i32;
    if r >= 2 {
        for &p in points {
            root.draw(&Circle::new(p, r - 1, style)).map_err(fail)?;
        }
    }
    Ok(())
}

/// Draws a curve `width` pixels wide on a chart: as filled quads on bitmaps (see
/// [`thick_polyline`]), as one SVG polyline otherwise.
pub(crate) fn draw_curve<DB: DrawingBackend, X, Y>(
    chart: &mut ChartContext<'_, DB, plotters::coord::cartesian::Cartesian2d<X, Y>>,
    points: &[(f64, f64)],
    color: RGBColor,
    width: f64,
    bitmap: bool,
) -> Result<()>
where
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>,
{
    use crate::plot::output::fail;
    if bitmap && width > 1.5 {
        let area = chart.plotting_area().strip_coord_spec();
        let (bx, by) = area.get_base_pixel();
        let px: Vec<(i32, i32)> = points
            .iter()
            .map(|p| {
                let (x, y) = chart.backend_coord(p);
                (x - bx, y - by)
            })
            .collect();
        thick_polyline(&area, &px, width, color)
    } else {
        chart
            .draw_series(std::iter::once(PathElement::new(
                points.to_vec(),
                color.stroke_width(width.round().max(1.0) as u32),
            )))
            .map(|_| ())
            .map_err(fail)
    }
}

/// A curve in axis units (log10 of the value on log axes).
pub(crate) struct Curve {
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub markers: bool,
    /// Its legend entry; a panel with labelled curves draws a legend.
    pub label: Option<String>,
}

/// The colours of overlaid curves, in order (matplotlib's "tab10", which course material
/// shows).
pub(crate) const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// A vertical line across a panel, with an optional label at its top.
pub(crate) struct VLine {
    pub x: f64,
    pub label: Option<String>,
}

/// Points drawn as markers only (measured data in a scatter plot).
pub(crate) struct Points {
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    /// Its legend entry.
    pub label: Option<String>,
}

/// What a panel draws over its axes, in this order: vertical lines, points, curves.
#[derive(Default)]
pub(crate) struct Layers<'a> {
    pub vlines: &'a [VLine],
    pub curves: &'a [Curve],
    pub points: &'a [Points],
}

/// Draws one chart: axes with their ticks, then the vertical lines, then the curves.
pub(crate) fn panel<DB: DrawingBackend>(
    area: &plotters::drawing::DrawingArea<DB, plotters::coord::Shift>,
    x: &AxisSpec,
    y: &AxisSpec,
    curves: &[Curve],
    vlines: &[VLine],
    caption: Option<&str>,
    bitmap: bool,
) -> Result<()> {
    let layers = Layers {
        vlines,
        curves,
        points: &[],
    };
    panel_of(area, x, y, &layers, caption, bitmap)
}

/// Draws one chart: axes with their ticks, then the layers, then a legend of every
/// labelled curve and set of points.
pub(crate) fn panel_of<DB: DrawingBackend>(
    area: &plotters::drawing::DrawingArea<DB, plotters::coord::Shift>,
    x: &AxisSpec,
    y: &AxisSpec,
    layers: &Layers,
    caption: Option<&str>,
    bitmap: bool,
) -> Result<()> {
    use crate::plot::output::fail;
    let Layers {
        vlines,
        curves,
        points,
    } = *layers;

    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let mut builder = ChartBuilder::on(area);
    builder
        .margin_top(10)
        .margin_right(20)
        .x_label_area_size(if x.labels { 60 } else { 0 })
        .y_label_area_size(if y.labels { 100 } else { 0 });
    if let Some(c) = caption {
        builder.caption(c, desc_font());
    }
    let mut chart = builder
        .build_cartesian_2d(x.ranged(), y.ranged())
        .map_err(fail)?;
    let xf = |v: &f64| x.format(*v);
    let yf = |v: &f64| y.format(*v);
    let mut mesh = chart.configure_mesh();
    mesh.light_line_style(RGBColor(240, 240, 240))
        .bold_line_style(RGBColor(215, 215, 215))
        .label_style(label_font())
        .axis_desc_style(desc_font())
        .x_label_formatter(&xf)
        .y_label_formatter(&yf);
    if let Some(d) = &x.desc {
        mesh.x_desc(d.as_str());
    }
    if let Some(d) = &y.desc {
        mesh.y_desc(d.as_str());
    }
    mesh.draw().map_err(fail)?;
    for (row, line) in vlines.iter().enumerate() {
        if !(x.range.0..=x.range.1).contains(&line.x) {
            continue;
        }
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(line.x, y.range.0), (line.x, y.range.1)],
                BLACK.stroke_width(1),
            )))
            .map_err(fail)?;
        if let Some(label) = &line.label {
            // At the bottom, one row per line: responses peak at the natural frequencies.
            let style = label_font().pos(Pos::new(HPos::Left, VPos::Bottom));
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((line.x, y.range.0))
                        + Text::new(label.clone(), (5, -6 - 22 * row as i32), style),
                ))
                .map_err(fail)?;
        }
    }
    for set in points {
        chart
            .draw_series(
                set.points
                    .iter()
                    .map(|&p| Circle::new(p, 3, set.color.filled())),
            )
            .map_err(fail)?;
        if let Some(label) = &set.label {
            let color = set.color;
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                .map_err(fail)?
                .label(label.clone())
                .legend(move |(x, y)| Circle::new((x + 12, y), 4, color.filled()));
        }
    }
    for curve in curves {
        draw_curve(&mut chart, &curve.points, curve.color, 2.0, bitmap)?;
        if let Some(label) = &curve.label {
            // plotters draws the legend from these after the loop.
            let color = curve.color;
            chart
                .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
                .map_err(fail)?
                .label(label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                });
        }
        if curve.markers {
            chart
                .draw_series(
                    curve
                        .points
                        .iter()
                        .map(|&p| Circle::new(p, 5, curve.color.filled())),
                )
                .map_err(fail)?;
        }
    }
    if curves.iter().any(|c| c.label.is_some()) || points.iter().any(|p| p.label.is_some()) {
        let (width, height) = chart.plotting_area().dim_in_pixel();
        let corner = legend_corner(x.range, y.range, (width, height), layers);
        chart
            .configure_series_labels()
            .position(corner)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(200, 200, 200))
            .label_font(label_font())
            .margin(10)
            .draw()
            .map_err(fail)?;
    }
    Ok(())
}

/// The corner of the plotting area where the legend hides the fewest data points: the
/// upper right unless the data crowd it (a decaying response starts in the upper left, a
/// resonance peak sits in the middle), like matplotlib's `loc="best"` over four corners.
///
/// The legend's size is estimated from its labels in the label font's size (about 10 px a
/// character, 22 px a row), as plotters draws it only after the position is chosen.
fn legend_corner(
    x: (f64, f64),
    y: (f64, f64),
    (width, height): (u32, u32),
    layers: &Layers,
) -> SeriesLabelPosition {
    let labels: Vec<&str> = (layers.curves.iter().filter_map(|c| c.label.as_deref()))
        .chain(layers.points.iter().filter_map(|p| p.label.as_deref()))
        .collect();
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0);
    let box_w = ((longest as f64 * 10.0 + 60.0) / f64::from(width.max(1))).min(1.0);
    let box_h = ((labels.len() as f64 * 22.0 + 30.0) / f64::from(height.max(1))).min(1.0);
    // Each point as a fraction of the area, from the lower left.
    let fraction = |(px, py): (f64, f64)| ((px - x.0) / (x.1 - x.0), (py - y.0) / (y.1 - y.0));
    let all = (layers.curves.iter().flat_map(|c| c.points.iter()))
        .chain(layers.points.iter().flat_map(|p| p.points.iter()))
        .map(|&p| fraction(p));
    // Upper right first: the place readers look, and where plotters put it before.
    let corners = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let mut hidden = [0usize; 4];
    for (fx, fy) in all {
        for (i, &(_, right, upper)) in corners.iter().enumerate() {
            let in_x = if right {
                fx >= 1.0 - box_w
            } else {
                fx <= box_w
            };
            let in_y = if upper {
                fy >= 1.0 - box_h
            } else {
                fy <= box_h
            };
            if in_x && in_y && (0.0..=1.0).contains(&fx) && (0.0..=1.0).contains(&fy) {
                hidden[i] += 1;
            }
        }
    }
    let best = (0..4).min_by_key(|&i| (hidden[i], i)).unwrap_or(0);
    corners[best].0.clone()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_legend_moves_to_the_corner_the_data_leave_free() {
        let curve = |points: Vec<(f64, f64)>| Curve {
            points,
            color: PALETTE[0],
            markers: false,
            label: Some("position, m".to_string()),
        };
        let place = |points: Vec<(f64, f64)>| {
            let curves = [curve(points)];
            let layers = Layers {
                curves: &curves,
                ..Layers::default()
            };
            format!(
                "{:?}",
                legend_corner((0.0, 10.0), (-1.0, 1.0), (800, 400), &layers)
            )
        };
        // A decay from the upper left, through the middle: the upper right is free.
        let decay: Vec<_> = (0..=200)
            .map(|i| {
                let t = i as f64 / 20.0;
                (t, (-0.5 * t).exp() * (3.0 * t).cos())
            })
            .collect();
        assert_eq!(place(decay), "UpperRight");
        // A response growing to the right fills the right: the upper left is free.
        let growth: Vec<_> = (0..=200)
            .map(|i| {
                let t = i as f64 / 20.0;
                (t, 0.1 * t * (3.0 * t).sin())
            })
            .collect();
        assert_eq!(place(growth), "UpperLeft");
        // Data only along the top: a lower corner.
        let top: Vec<_> = (0..=200).map(|i| (i as f64 / 20.0, 0.95)).collect();
        assert_eq!(place(top), "LowerRight");
    }

    #[test]
    fn decades_and_labels() {
        let (a, b) = log_range((-2.0, 0.0));
        assert!((a + 2.1).abs() < 1e-12 && (b - 0.1).abs() < 1e-12);
        let (bold, light) = decade_ticks((-1.0, 1.0));
        assert_eq!(bold, vec![-1.0, 0.0, 1.0]);
        assert_eq!(decade_ticks((-1.2, 0.5)).0.len(), 5);
        assert_eq!(light.len(), 19);
        assert!((light[1] - (-1.0 + 2f64.log10())).abs() < 1e-15);
        // Fewer than three decades: 1, 2 and 5 times each are labelled.
        let (bold, _) = decade_ticks((-0.9, 0.5));
        let labels: Vec<String> = bold.iter().map(|&v| power_of_ten(v)).collect();
        assert_eq!(labels, ["2×10⁻¹", "5×10⁻¹", "10⁰", "2×10⁰"]);
        assert_eq!(power_of_ten(-3.0), "10⁻³");
        assert_eq!(power_of_ten(12.0), "10¹²");
        assert_eq!(short_number(0.38828912943221683), "0.3883");
        assert_eq!(short_number(10.0), "10");
        assert_eq!(short_number(1234.6), "1235");
        assert_eq!(short_number(2.5e-6), "2.500e-6");
        assert_eq!(with_unit("x_acc", Some("m/s^2")), "x_acc [m/s²]");
        assert_eq!(with_unit("KE", None), "KE");
    }

    #[test]
    fn decimation_keeps_extremes_in_order() {
        let x: Vec<f64> = (0..10_000).map(|i| i as f64).collect();
        let mut y = vec![0.0; 10_000];
        y[5_000] = 7.0;
        y[7_321] = -3.0;
        let d = decimate(&x, &y, 100);
        assert!(d.len() <= 400, "{}", d.len());
        assert!(d.windows(2).all(|w| w[0].0 < w[1].0));
        assert!(d.contains(&(5_000.0, 7.0)) && d.contains(&(7_321.0, -3.0)));
        assert_eq!((d[0], d[d.len() - 1]), ((0.0, 0.0), (9_999.0, 0.0)));
    }

    #[test]
    fn nice_tick_steps() {
        assert_eq!(
            nice_ticks((0.0, 50.0), 8),
            vec![0.0, 10.0, 20.0, 30.0, 40.0, 50.0]
        );
        let t = nice_ticks((-0.03, 0.11), 8);
        let expected = [-0.02, 0.0, 0.02, 0.04, 0.06, 0.08, 0.1];
        assert_eq!(t.len(), expected.len());
        assert!(t.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-15));
        assert_eq!(
            degree_ticks((-9.0, 189.0)),
            vec![0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0]
        );
        assert_eq!(
            degree_ticks((-400.0, 10.0)),
            vec![-360.0, -315.0, -270.0, -225.0, -180.0, -135.0, -90.0, -45.0, 0.0]
        );
        assert_eq!(degree_ticks((-95.0, 5.0)).len(), 7); // every 15 degrees
        assert_eq!(
            degree_ticks((-1000.0, 0.0)),
            vec![-900.0, -720.0, -540.0, -360.0, -180.0, 0.0]
        );
        assert_eq!(nice_ticks((0.0, 180.0), 8), vec![0.0, 50.0, 100.0, 150.0]);
        assert_eq!(nice_ticks((1.0, 1.0), 8), vec![1.0]);
    }

    #[test]
    fn padding() {
        assert_eq!(padded((0.0, 10.0), 0.05), (-0.5, 10.5));
        assert_eq!(padded((2.0, 2.0), 0.05), (1.8, 2.2));
        assert_eq!(padded((0.0, 0.0), 0.05), (-1.0, 1.0));
    }
}
