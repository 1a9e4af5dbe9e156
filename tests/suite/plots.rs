//! Pictures: files are well-formed, primitives land where they should, bad input is
//! refused with messages that say what to do, and no refused picture leaves a file.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use nalgebra::Complex;
use resonance::plot::{BodePlot, FrequencyResponsePlot, ModeShapePlot};
use resonance::prelude::*;

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("resonance-plots-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

/// Decodes a PNG into (width, height, RGB pixels).
fn decode(bytes: &[u8]) -> (u32, u32, Vec<[u8; 3]>) {
    let mut decoder = png::Decoder::new(bytes);
    decoder.set_transformations(png::Transformations::EXPAND);
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    let pixels = buf[..info.buffer_size()]
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    (info.width, info.height, pixels)
}

fn pixel(image: &(u32, u32, Vec<[u8; 3]>), (x, y): (i32, i32)) -> [u8; 3] {
    image.2[(y as u32 * image.0 + x as u32) as usize]
}

fn count(image: &(u32, u32, Vec<[u8; 3]>), color: [u8; 3]) -> usize {
    image.2.iter().filter(|&&p| p == color).count()
}

/// The texts of an SVG document, parsed (so it is well-formed).
fn svg_texts(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).expect("the SVG parses");
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or_default().trim().to_string())
        .collect()
}

fn released_msd() -> SingleDoFLinearSystem {
    let mut sys = resonance::systems::mass_spring_damper();
    sys.set_constant("damping", 1.0).unwrap();
    sys.set_coordinate("position", 0.1).unwrap();
    sys
}

const BLUE: [u8; 3] = [31, 119, 180];
const WHITE: [u8; 3] = [255, 255, 255];

#[test]
fn spring_and_centered_rectangle_match_the_original() {
    use resonance::plot::{centered_rectangle, spring};
    let (x, y) = spring(0.0, 1.0, 0.0, 0.0, 0.1, 2);
    assert_eq!(x, [0.0, 0.125, 0.375, 0.625, 0.875, 1.0]);
    assert_eq!(y, [0.0, -0.05, 0.05, -0.05, 0.05, 0.0]);
    let (x, y) = spring(1.0, 0.0, 1.0, 0.0, 0.1, 1);
    for (got, want) in x
        .iter()
        .chain(&y)
        .zip([0.0, 0.28536, 0.71464, 1.0, 0.0, 0.21464, 0.78536, 1.0])
    {
        assert!((got - want).abs() < 1e-5, "{x:?} {y:?}");
    }
    let r = centered_rectangle((1.0, 2.0), 2.0, 1.0, 30.0);
    assert!((r.lower_left.0 - 0.38397459621556135).abs() < 1e-15);
    assert!((r.lower_left.1 - 1.0669872981077806).abs() < 1e-15);
    assert_eq!(
        centered_rectangle((0.0, 0.0), 2.7, 1.54, 0.0).lower_left,
        (-1.35, -0.77)
    );
}

#[test]
fn time_history_png_has_the_size_asked_and_shows_the_curves() {
    let mut sys = released_msd();
    let t = sys.free_response(2.0).unwrap();
    let png = t
        .time_history(&["position", "velocity"])
        .unwrap()
        .size(500, 360)
        .to_png()
        .unwrap();
    let image = decode(&png);
    assert_eq!((image.0, image.1), (500, 360));
    let white = count(&image, WHITE);
    let curve = count(&image, BLUE);
    // Mostly white paper, but two curves of about 2 px by 400 px at least.
    assert!(white > 500 * 360 / 2, "{white}");
    assert!(curve > 2 * 400, "{curve}");
    // The default size is readable: 1000 wide, 170 px per panel plus the axis.
    let default = decode(&t.time_history(&["position"]).unwrap().to_png().unwrap());
    assert_eq!((default.0, default.1), (1000, 420));
}

#[test]
fn plot_writes_png_or_svg_by_extension_with_every_column_labelled() {
    let mut sys = released_msd();
    let t = sys.free_response(1.0).unwrap();
    let svg_path = temp("all.svg");
    t.plot(&svg_path).unwrap();
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    let texts = svg_texts(&svg);
    for label in [
        "position [m]",
        "position_acc [m/s²]",
        "velocity [m/s]",
        "Time [s]",
    ] {
        assert!(texts.iter().any(|t| t == label), "{label} not in {texts:?}");
    }
    // Only the bottom panel labels the shared time axis.
    assert_eq!(texts.iter().filter(|t| *t == "Time [s]").count(), 1);
    let png_path = temp("x.PNG");
    t.plot_columns(&png_path, &["position"]).unwrap();
    let bytes = std::fs::read(&png_path).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(decode(&bytes).0, 1000);
}

#[test]
fn overlaid_time_histories_share_one_panel_with_a_legend() {
    let mut building = resonance::systems::four_story_building();
    let t = building.free_response(5.0).unwrap();
    let plot = t
        .time_history(&["x1", "x2", "x3", "x4"])
        .unwrap()
        .overlay(true);
    let texts = svg_texts(&plot.to_svg().unwrap());
    for label in ["x1", "x2", "x3", "x4", "x1, x2, x3, x4 [m]", "Time [s]"] {
        assert!(texts.iter().any(|t| t == label), "{label} not in {texts:?}");
    }
    let image = decode(&plot.size(600, 400).to_png().unwrap());
    // Each curve in its own colour: blue, orange, green and red all show.
    for color in [BLUE, [255, 127, 14], [44, 160, 44], [214, 39, 40]] {
        assert!(count(&image, color) > 200, "{color:?}");
    }
    // Columns of different units name their units in the legend instead.
    let texts = svg_texts(
        &t.time_history(&["x1", "v1"])
            .unwrap()
            .overlay(true)
            .to_svg()
            .unwrap(),
    );
    assert!(texts.iter().any(|t| t == "x1 [m]") && texts.iter().any(|t| t == "v1 [m/s]"));
}

#[test]
fn a_single_sample_still_shows() {
    let mut sys = released_msd();
    let t = sys.free_response(Sampling::until(0.0)).unwrap();
    assert_eq!(t.len(), 1);
    let image = decode(
        &t.time_history(&["position"])
            .unwrap()
            .size(300, 200)
            .to_png()
            .unwrap(),
    );
    assert!(
        count(&image, BLUE) > 20,
        "the lone sample is drawn as a dot"
    );
}

#[test]
fn time_history_refusals_leave_no_file() {
    let mut sys = released_msd();
    let t = sys.free_response(1.0).unwrap();
    let path = temp("refused.png");
    let err = |r: Result<(), Error>| r.unwrap_err().to_string();
    assert_eq!(
        err(t.plot_columns(&path, &[])),
        "no columns were given to plot; name at least one, for example `trajectory.plot_columns(\"x.png\", &[\"x\"])`, or call `trajectory.plot(\"all.png\")` to draw every column"
    );
    assert_eq!(
        err(t.plot_columns(&path, &["positon"])),
        "the trajectory has no column 'positon' (did you mean 'position'?); its columns are: position, position_acc, velocity"
    );
    let jpg = temp("x.jpg");
    assert_eq!(
        err(t.plot(&jpg)),
        format!("cannot tell which picture format to write for '{}': the file name must end in .png (a bitmap) or .svg (a vector drawing)", jpg.display())
    );
    assert!(!jpg.exists());
    let mut bad = Trajectory::new(vec![0.0, 0.5, 1.0]);
    bad.push_column("x", Some("m"), vec![0.0, f64::NAN, 1.0])
        .unwrap();
    assert_eq!(
        err(bad.plot(&path)),
        "the value of column 'x' at t = 0.5 s is NaN, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert_eq!(
        t.time_history(&["position"])
            .unwrap()
            .size(50, 300)
            .save(&path)
            .unwrap_err()
            .to_string(),
        "the picture size 50x300 pixels is not allowed: each side must be from 100 to 10000 pixels (the default is 1000x700)"
    );
    assert!(!path.exists(), "a refused picture must not leave a file");
}

#[test]
fn canvas_primitives_land_at_their_pixels() {
    let mut canvas = Canvas::new();
    canvas
        .circle((2.0, 7.0), 0.4)
        .fill(Color::RED)
        .color(Color::RED);
    canvas
        .line((5.0, 1.0), (5.0, 9.0))
        .color(Color::BLUE)
        .width(3.0);
    canvas
        .rectangle((7.5, 7.5), 2.0, 1.0, 90.0)
        .fill(Color::GREEN)
        .color(Color::GREEN);
    canvas.xlim(0.0, 10.0).ylim(0.0, 10.0).set_size(400, 400);
    let image = decode(&canvas.to_png().unwrap());
    assert_eq!((image.0, image.1), (400, 400));
    let red = [214, 39, 40];
    assert_eq!(pixel(&image, canvas.pixel((2.0, 7.0))), red);
    assert_ne!(pixel(&image, canvas.pixel((2.0, 3.0))), red);
    assert_eq!(pixel(&image, canvas.pixel((5.0, 5.0))), BLUE);
    assert_eq!(pixel(&image, canvas.pixel((5.0, 1.2))), BLUE);
    // Rotated by 90 degrees, the 2 x 1 rectangle stands 1 wide and 2 tall.
    let green = [44, 160, 44];
    assert_eq!(pixel(&image, canvas.pixel((7.5, 8.3))), green);
    assert_ne!(pixel(&image, canvas.pixel((8.3, 7.5))), green);
    // Equal aspect: one unit is as many pixels across as up.
    let (a, b, c) = (
        canvas.pixel((0.0, 0.0)),
        canvas.pixel((10.0, 0.0)),
        canvas.pixel((0.0, 10.0)),
    );
    assert!(((b.0 - a.0) - (a.1 - c.1)).abs() <= 1, "{a:?} {b:?} {c:?}");
    // The disc of radius 0.4 spans 0.8 units, plus its 2 px outline, within rounding.
    let per_unit = (b.0 - a.0) as f64 / 10.0;
    let (cx, cy) = canvas.pixel((2.0, 7.0));
    let row: Vec<i32> = (0..400)
        .filter(|&x| pixel(&image, (x, cy)) == red)
        .collect();
    let width = (row[row.len() - 1] - row[0] + 1) as f64;
    let expected = 0.8 * per_unit + 2.0;
    assert!((width - expected).abs() <= 1.5, "{width} vs {expected}");
    assert!((row[0] + row[row.len() - 1]) / 2 - cx <= 1);
}

#[test]
fn canvas_svg_places_shapes_and_labels() {
    let mut canvas = Canvas::new();
    canvas.circle((2.0, 7.0), 0.4).fill(Color::RED);
    canvas.text((1.0, 1.0), "Time = 0.000 s");
    canvas
        .xlim(0.0, 10.0)
        .ylim(0.0, 10.0)
        .set_size(400, 400)
        .xlabel("Distance [m]")
        .ylabel("Height [m]");
    let svg = canvas.to_svg().unwrap();
    let texts = svg_texts(&svg);
    for label in ["Distance [m]", "Height [m]", "Time = 0.000 s", "10", "4"] {
        assert!(texts.iter().any(|t| t == label), "{label} not in {texts:?}");
    }
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let disc = doc
        .descendants()
        .find(|n| n.has_tag_name("polygon") && n.attribute("fill") == Some("#D62728"))
        .expect("the filled circle is a red polygon");
    let points: Vec<(f64, f64)> = disc
        .attribute("points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect();
    let n = points.len() as f64;
    let centre = (
        points.iter().map(|p| p.0).sum::<f64>() / n,
        points.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let expected = canvas.pixel((2.0, 7.0));
    assert!(
        (centre.0 - expected.0 as f64).abs() <= 1.0,
        "{centre:?} {expected:?}"
    );
    assert!(
        (centre.1 - expected.1 as f64).abs() <= 1.0,
        "{centre:?} {expected:?}"
    );
}

#[test]
fn shapes_outside_the_limits_are_clipped() {
    let mut canvas = Canvas::new();
    canvas
        .line((-5.0, 5.0), (15.0, 5.0))
        .color(Color::BLUE)
        .width(1.0);
    canvas.circle((10.0, 10.0), 3.0).fill(Color::RED);
    canvas.xlim(0.0, 10.0).ylim(0.0, 10.0).set_size(300, 300);
    let image = decode(&canvas.to_png().unwrap());
    let (left, _) = canvas.pixel((0.0, 5.0));
    let (right, y) = canvas.pixel((10.0, 5.0));
    let blue: Vec<i32> = (0..300)
        .filter(|&x| pixel(&image, (x, y)) == BLUE)
        .collect();
    assert!(
        blue[0] >= left - 1 && *blue.last().unwrap() <= right + 1,
        "{blue:?}"
    );
    let (top_right_x, top_y) = canvas.pixel((10.0, 10.0));
    let red = [214, 39, 40];
    let outside = image
        .2
        .iter()
        .enumerate()
        .filter(|(i, p)| {
            let (x, y) = ((*i as u32 % 300) as i32, (*i as u32 / 300) as i32);
            **p == red && (x > top_right_x + 1 || y < top_y - 1)
        })
        .count();
    assert_eq!(outside, 0);
    assert!(count(&image, red) > 100);
}

/// What the drawing saw: the position, the history and future lengths, scale, time.
type Seen = (f64, usize, usize, f64, f64);

#[test]
fn configuration_drawing_gets_values_histories_and_futures_by_name() {
    let mut sys = released_msd();
    sys.add_constant("scale", 2.0).unwrap();
    let seen: Arc<Mutex<Vec<Seen>>> = Arc::default();
    let log = Arc::clone(&seen);
    sys.set_configuration_drawing(drawing_by_name(
        [
            "position",
            "position__hist",
            "velocity__futr",
            "scale",
            "time",
        ],
        move |[x, hist, futr, m, t], canvas| {
            log.lock()
                .unwrap()
                .push((*x, hist.values().len(), futr.values().len(), m.value(), *t));
            canvas.rectangle((*x, 0.0), 1.0, 1.0, 0.0);
        },
    ))
    .unwrap();
    assert!(format!("{sys}").contains("Configuration plot function defined: True"));
    // The current state: time 0, the initial position, one-value series.
    let canvas = sys.configuration_drawing().unwrap();
    assert_eq!(canvas.len(), 1);
    assert_eq!(seen.lock().unwrap()[0], (0.1, 1, 1, 2.0, 0.0));
    // A time of the latest response: histories up to and futures from that sample.
    let t = sys
        .free_response(Sampling::until(1.0).at_rate(10.0))
        .unwrap();
    sys.configuration_drawing_at(0.3).unwrap();
    let x3 = t.column("position").unwrap()[3];
    let (x, hist, futr, m, time) = seen.lock().unwrap()[1];
    assert_eq!((x, hist, futr, m), (x3, 4, 8, 2.0));
    assert!((time - 0.3).abs() < 1e-12);
    sys.configuration_drawing_of(&t, 10).unwrap();
    assert_eq!(seen.lock().unwrap()[2].1, 11);
    assert_eq!(seen.lock().unwrap()[2].2, 1);
    assert_eq!(
        sys.configuration_drawing_of(&t, 11).unwrap_err().to_string(),
        "cannot draw the configuration drawing: the trajectory has 11 samples, numbered from 0, so there is no sample 11"
    );
    assert_eq!(
        sys.configuration_drawing_at(2.0).unwrap_err().to_string(),
        "the time 2 s is outside the trajectory, which runs from 0 s to 1 s; pick a time in that span"
    );
    // A name the drawing reads cannot be removed from under it.
    assert_eq!(
        sys.remove("scale").unwrap_err().to_string(),
        "'scale' cannot be removed: the configuration drawing function reads it; remove or replace that first"
    );
}

#[test]
fn configuration_drawing_refusals() {
    let mut sys = SingleDoFLinearSystem::new();
    sys.add_constant("m", 1.0).unwrap();
    sys.add_coordinate_with_speed("theta", 0.0, "omega", 0.0)
        .unwrap();
    assert!(format!("{sys}").contains("Configuration plot function defined: False"));
    let path = temp("nothing.png");
    assert_eq!(
        sys.plot_configuration(&path).unwrap_err().to_string(),
        "no configuration drawing function is set; attach one with set_configuration_drawing (for example `sys.set_configuration_drawing(drawing_by_name([\"x\"], |[x], canvas| { canvas.rectangle((*x, 0.0), 1.0, 1.0, 0.0); }))`)"
    );
    let err = sys
        .set_configuration_drawing(drawing_by_name(["thetta"], |[_x], _canvas| {}))
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "unknown name 'thetta' in the configuration drawing function (did you mean 'theta'?); the system has: m, theta, omega, time"
    );
    let err = sys
        .set_configuration_drawing(drawing_by_name(
            ["m", "omgea__futr"],
            |[_m, _w], _canvas| {},
        ))
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "unknown name 'omgea__futr' in the configuration drawing function (did you mean 'omega__futr'?); the system has: m, theta, omega, time"
    );
    assert!(!sys.model().has_configuration_drawing());
    sys.set_configuration_drawing(drawing_by_name(["theta"], |[x], canvas| {
        canvas.circle((*x, 0.0), 0.0 / *x);
    }))
    .unwrap();
    assert_eq!(
        sys.configuration_drawing_at(0.0).unwrap_err().to_string(),
        "no trajectory has been computed yet, so there is no state at a time to draw; run a response first (for example `sys.free_response(5.0)`), or use plot_configuration to draw the current state"
    );
    // 0/0 is NaN: the drawing is refused before any file is written.
    assert_eq!(
        sys.plot_configuration(&path).unwrap_err().to_string(),
        "a coordinate of the circle (shape 1 of the configuration drawing) is NaN, but it must be a finite number; check for a division by zero or an overflow"
    );
    assert!(!path.exists());
}

#[test]
fn built_in_drawings_render() {
    // The original's mass-spring-damper drawing always failed; ours draws.
    let sys = resonance::systems::mass_spring_damper();
    assert!(format!("{sys}").contains("Configuration plot function defined: True"));
    let path = temp("msd.svg");
    sys.plot_configuration(&path).unwrap();
    let texts = svg_texts(&std::fs::read_to_string(&path).unwrap());
    assert!(texts.iter().any(|t| t == "Time = 0.000 s"), "{texts:?}");
    assert!(texts.iter().any(|t| t == "Position [m]"), "{texts:?}");
    let mut building = resonance::systems::four_story_building();
    building.free_response(2.0).unwrap();
    let canvas = building.configuration_drawing_at(1.0).unwrap();
    // Four slabs, two walls, the ground and the time.
    assert_eq!(canvas.len(), 8);
    let svg = canvas.to_svg().unwrap();
    let texts = svg_texts(&svg);
    for label in [
        "Lateral Motion Magnified by 20X",
        "Time = 1.000 s",
        "Distance [m]",
    ] {
        assert!(texts.iter().any(|t| t == label), "{label} not in {texts:?}");
    }
    let image = decode(&canvas.to_png().unwrap());
    // The top of the left wall: 20 x4 to the right of -1.5 m at 12 m high.
    let x4 = building.result().unwrap().column("x4").unwrap()[100];
    assert_eq!(
        pixel(&image, canvas.pixel((-1.5 + 20.0 * x4, 11.0 + 0.9))),
        BLUE
    );
}

#[test]
fn frequency_response_plot_of_a_single_dof_system() {
    let sys = released_msd();
    let plot = sys.frequency_response_plot(1.0).unwrap();
    // The original's default: 200 frequencies from 0 to 5 wn, a line at wn, amplitudes
    // and phases from the system's own frequency response.
    let grid: Vec<f64> = (0..200).map(|i| 50.0 * i as f64 / 199.0).collect();
    let expected =
        FrequencyResponsePlot::from_response(&sys.frequency_response(&grid, 1.0).unwrap())
            .unwrap()
            .natural_frequencies(vec![10.0])
            .amplitude_label("Coordinate Amplitude [m]");
    assert_eq!(plot, expected);
    let texts = svg_texts(&plot.to_svg().unwrap());
    for label in [
        "Coordinate Amplitude [m]",
        "Phase Shift [deg]",
        "Forcing Frequency, ω [rad/s]",
        "ωₙ = 10 rad/s",
        "180",
        "50",
    ] {
        assert!(texts.iter().any(|t| t == label), "{label} not in {texts:?}");
    }
    let log = decode(&plot.log(true).size(600, 400).to_png().unwrap());
    assert_eq!((log.0, log.1), (600, 400));
    assert!(count(&log, BLUE) > 500);
    // Decade labels on the log axis: the amplitude runs from 1e-2 down past 1e-3.
    let texts = svg_texts(
        &sys.frequency_response_plot(1.0)
            .unwrap()
            .log(true)
            .to_svg()
            .unwrap(),
    );
    assert!(texts.iter().any(|t| t == "10⁻²"), "{texts:?}");
    assert!(texts.iter().any(|t| t == "10⁻³"), "{texts:?}");
}

#[test]
fn frequency_plot_refusals() {
    let e = |r: Result<FrequencyResponsePlot, Error>| r.unwrap_err().to_string();
    assert_eq!(
        e(FrequencyResponsePlot::new(vec![0.0, 1.0], vec![1.0], vec![0.0, 0.1])),
        "cannot draw the frequency response plot: there are 2 frequencies but 1 amplitude; give one value for each"
    );
    assert_eq!(
        e(FrequencyResponsePlot::new(
            vec![0.0, 2.0, 1.0],
            vec![1.0; 3],
            vec![0.0; 3]
        )),
        "cannot draw the frequency response plot: the frequencies must increase, but frequency 2 (1 rad/s) is not above frequency 1 (2 rad/s)"
    );
    assert_eq!(
        e(FrequencyResponsePlot::new(
            vec![0.0, 1.0],
            vec![1.0, f64::INFINITY],
            vec![0.0; 2]
        )),
        "the amplitude at 1 rad/s is inf, but it must be a finite number; check for a division by zero or an overflow"
    );
    let zero = FrequencyResponsePlot::new(vec![0.0, 1.0], vec![0.0, 1.0], vec![0.0; 2]).unwrap();
    assert_eq!(
        zero.log(true).to_png().unwrap_err().to_string(),
        "cannot draw the frequency response plot: its amplitude axis is logarithmic, so every amplitude must be positive, and the one at 0 rad/s is 0; use a linear axis (log(false)) or drop that frequency"
    );
    let mut free = SingleDoFLinearSystem::new();
    free.add_constant("m", 1.0).unwrap();
    free.add_coordinate_with_speed("x", 0.0, "v", 0.0).unwrap();
    free.set_canonical_coefficients(by_name(["m"], |[m]| (m, 0.1, 0.0)))
        .unwrap();
    assert_eq!(
        free.frequency_response_plot(1.0).unwrap_err().to_string(),
        "the default frequency grid (0 to 5 ωn) is undefined: the stiffness is 0, so ωn = 0; give your own frequencies to FrequencyResponsePlot::new"
    );
    assert_eq!(
        BodePlot::new(vec![0.0, 1.0], vec![Complex::new(1.0, 0.0); 2])
            .unwrap_err()
            .to_string(),
        "cannot draw the Bode plot: its frequency axis is logarithmic, so every frequency must be positive, and the first is 0 rad/s; start the grid at a small positive frequency"
    );
    assert_eq!(
        BodePlot::new(vec![1.0, 2.0], vec![Complex::new(1.0, 0.0), Complex::new(0.0, 0.0)])
            .unwrap_err()
            .to_string(),
        "cannot draw the Bode plot: the magnitude at 2 rad/s is 0, which has no value in dB; every magnitude must be positive"
    );
}

#[test]
fn bode_plot_of_a_receptance_entry() {
    // m = 1 kg, c = 0.4 kg/s, k = 100 N/m: |H(wn)| = 1/(c wn) = 0.25 m/N = -12.04 dB.
    let w: Vec<f64> = (0..201).map(|i| 10f64.powf(i as f64 / 100.0)).collect();
    let h: Vec<Complex<f64>> = w
        .iter()
        .map(|&w| Complex::new(100.0 - w * w, 0.4 * w).inv())
        .collect();
    let plot = BodePlot::new(w, h)
        .unwrap()
        .natural_frequencies(vec![10.0])
        .magnitude_label("|α| [dB re 1 m/N]");
    let texts = svg_texts(&plot.to_svg().unwrap());
    for label in [
        "|α| [dB re 1 m/N]",
        "Phase, −lag [deg]",
        "Frequency, ω [rad/s]",
        "10⁰",
        "10¹",
        "10²",
        "-180",
        "ωₙ = 10 rad/s",
    ] {
        assert!(texts.iter().any(|t| t == label), "{label} not in {texts:?}");
    }
    let image = decode(&plot.size(700, 500).to_png().unwrap());
    assert_eq!((image.0, image.1), (700, 500));
    assert!(count(&image, BLUE) > 500 && count(&image, [214, 39, 40]) > 500);
}

#[test]
fn mode_shape_plot() {
    let plot = ModeShapePlot::new(vec![vec![0.5, 1.0], vec![-2.0, 1.0]])
        .unwrap()
        .natural_frequencies(vec![0.765, 1.848])
        .coordinate_names(vec!["x1".into(), "x2".into()])
        .grounded(true);
    let texts = svg_texts(&plot.to_svg().unwrap());
    for label in [
        "Mode 1: 0.765 rad/s (0.1218 Hz)",
        "Mode 2: 1.848 rad/s (0.2941 Hz)",
        "x1",
        "x2",
        "ground",
        "Relative amplitude",
    ] {
        assert!(texts.iter().any(|t| t == label), "{label} not in {texts:?}");
    }
    let image = decode(&plot.to_png().unwrap());
    assert_eq!((image.0, image.1), (640, 600));
    assert!(count(&image, BLUE) > 300);
    assert_eq!(
        ModeShapePlot::new(vec![vec![1.0, 2.0], vec![1.0]])
            .unwrap_err()
            .to_string(),
        "cannot draw the mode shape plot: mode 2 has 1 entry but mode 1 has 2; every mode needs one entry per coordinate"
    );
    assert_eq!(
        ModeShapePlot::new(vec![vec![1.0, 2.0]])
            .unwrap()
            .coordinate_names(vec!["a".into()])
            .to_png()
            .unwrap_err()
            .to_string(),
        "cannot draw the mode shape plot: there is 1 coordinate name for 2 coordinates; give one name per coordinate"
    );
}

/// More stacked panels than fit are refused (they used to be cut silently), with the
/// ways out; the same columns fit once the picture is tall enough.
#[test]
fn too_many_stacked_panels_are_refused() {
    let times: Vec<f64> = (0..10).map(|i| i as f64 * 0.1).collect();
    let mut t = Trajectory::new(times.clone());
    for c in 0..300 {
        t.push_column(
            &format!("c{c}"),
            None,
            times.iter().map(|x| x * c as f64).collect(),
        )
        .unwrap();
    }
    let path = std::env::temp_dir().join("resonance-test-too-many-panels.png");
    assert_eq!(
        t.plot(&path).unwrap_err().to_string(),
        "cannot draw the time history: 300 stacked panels do not fit in a picture 2400 pixels high (each needs at least 20); plot fewer columns with plot_columns, draw them in one panel with overlay(true), or make the picture taller with size(width, height), up to 10000 pixels"
    );
    let names: Vec<String> = (0..300).map(|c| format!("c{c}")).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    t.time_history(&names[..100])
        .unwrap()
        .size(800, 2400)
        .save(&path)
        .unwrap();
}
