//! Animations: frame counts and times from the resampling rule, the values each frame is
//! drawn from, GIFs read back with a decoder (frame count, delays, looping, every pixel),
//! the HTML player's embedded frames, phasors against the original's numbers, and the
//! player driven in headless Chromium.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use base64::Engine as _;
use resonance::plot::{Phasor, PhasorAnimation};
use resonance::prelude::*;

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("resonance-animation-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

fn released_msd() -> SingleDoFLinearSystem {
    let mut sys = resonance::systems::mass_spring_damper();
    sys.set_constant("damping", 1.0).unwrap();
    sys.set_coordinate("position", 0.1).unwrap();
    sys
}

/// A GIF read back: size, looping, and per frame its delay and the picture a viewer shows
/// after it (frames composited over the ones before, as their disposal says).
struct Gif {
    size: (u16, u16),
    repeat: gif::Repeat,
    delays: Vec<u16>,
    shown: Vec<Vec<[u8; 3]>>,
}

fn read_gif(bytes: &[u8]) -> Gif {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(bytes).expect("a GIF header");
    let (w, h) = (decoder.width(), decoder.height());
    let mut canvas = vec![[0u8; 3]; w as usize * h as usize];
    let (mut delays, mut shown) = (Vec::new(), Vec::new());
    while let Some(frame) = decoder.read_next_frame().expect("a frame") {
        assert_eq!(frame.dispose, gif::DisposalMethod::Keep);
        for (k, px) in frame.buffer.chunks_exact(4).enumerate() {
            if px[3] == 0 {
                continue; // transparent: what was there stays
            }
            let (x, y) = (
                frame.left as usize + k % frame.width as usize,
                frame.top as usize + k / frame.width as usize,
            );
            canvas[y * w as usize + x] = [px[0], px[1], px[2]];
        }
        delays.push(frame.delay);
        shown.push(canvas.clone());
    }
    Gif {
        size: (w, h),
        repeat: decoder.repeat(),
        delays,
        shown,
    }
}

/// The RGB pixels of a PNG file.
fn png_pixels(bytes: &[u8]) -> (u32, u32, Vec<[u8; 3]>) {
    let mut decoder = png::Decoder::new(bytes);
    decoder.set_transformations(png::Transformations::EXPAND);
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let pixels = buf[..info.buffer_size()]
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    (info.width, info.height, pixels)
}

/// The frames an HTML player embeds, decoded from their data URIs.
fn html_frames(html: &str) -> Vec<Vec<u8>> {
    html.split("\"data:image/png;base64,")
        .skip(1)
        .map(|s| {
            let end = s.find('"').unwrap();
            base64::engine::general_purpose::STANDARD
                .decode(&s[..end])
                .unwrap()
        })
        .collect()
}

#[test]
fn frames_are_one_per_period_from_the_first_time_up_to_the_last() {
    let mut sys = released_msd();
    let t = sys.free_response(1.0).unwrap();
    assert_eq!(t.len(), 101);
    let a = sys.animate_configuration(&t, 30.0).unwrap();
    // The original resampled this to 39 frames, with duplicates where times coincide.
    assert_eq!(a.len(), 31);
    for (k, &time) in a.frame_times().iter().enumerate() {
        assert!((time - k as f64 / 30.0).abs() < 1e-15, "frame {k}: {time}");
    }
    assert!(a.frame_times().windows(2).all(|w| w[1] > w[0]));
    assert_eq!(sys.animate_configuration(&t, 100.0).unwrap().len(), 101);
    assert_eq!(sys.animate_configuration(&t, 24.0).unwrap().len(), 25);
    assert_eq!(sys.animate_configuration(&t, 7.0).unwrap().len(), 8);
    // A grid that starts later and ends between frames: 0.5 .. 1.23 s at 10 fps.
    let t = sys
        .free_response(Sampling::until(1.23).starting_at(0.5).at_rate(100.0))
        .unwrap();
    let a = sys.animate_configuration(&t, 10.0).unwrap();
    assert_eq!(a.len(), 8);
    assert!((a.frame_times()[7] - 1.2).abs() < 1e-12);
    assert!(a.frame_times()[7] <= t.time()[t.len() - 1]);
}

#[test]
fn each_frame_is_drawn_from_values_interpolated_at_its_time_and_full_rate_series() {
    #[derive(Debug, Clone, Copy)]
    struct Seen {
        time: f64,
        x: f64,
        hist_len: usize,
        hist_last: f64,
        futr_len: usize,
        futr_first: f64,
        times_last: f64,
    }
    let seen: Arc<Mutex<Vec<Seen>>> = Arc::default();
    let record = seen.clone();
    let mut sys = released_msd();
    sys.set_configuration_drawing(drawing_by_name(
        [
            "position",
            "position__hist",
            "position__futr",
            "time",
            "time__hist",
        ],
        move |[x, hist, futr, t, times], canvas| {
            record.lock().unwrap().push(Seen {
                time: *t,
                x: *x,
                hist_len: hist.values().len(),
                hist_last: *hist.values().last().unwrap(),
                futr_len: futr.values().len(),
                futr_first: futr.values()[0],
                times_last: *times.values().last().unwrap(),
            });
            canvas.rectangle((*x, 0.0), 0.2, 0.2, 0.0);
            canvas.xlim(-0.2, 0.2).ylim(-0.2, 0.2);
        },
    ))
    .unwrap();
    let trajectory = sys.free_response(1.0).unwrap();
    let samples = trajectory.column("position").unwrap().to_vec();
    seen.lock().unwrap().clear();
    let a = sys.animate_configuration(&trajectory, 30.0).unwrap();
    let seen = seen.lock().unwrap().clone();
    assert_eq!(seen.len(), a.len(), "one drawing per frame");
    // The closed form of the underdamped release: wn = 10, zeta = 0.05.
    let (wn, zeta) = (10.0f64, 0.05f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let exact =
        |t: f64| 0.1 * (-zeta * wn * t).exp() * ((wd * t).cos() + zeta * wn / wd * (wd * t).sin());
    for (k, s) in seen.iter().enumerate() {
        let time = k as f64 / 30.0;
        assert!((s.time - time).abs() < 1e-15);
        // The sample before the frame time (or at it) and the weight of the next one.
        let j = (time * 100.0 + 1e-9).floor() as usize;
        let w = time * 100.0 - j as f64;
        let on_sample = w.abs() < 1e-9;
        let interpolated = if on_sample {
            samples[j]
        } else {
            samples[j] + w * (samples[j + 1] - samples[j])
        };
        assert!((s.x - interpolated).abs() < 1e-15, "frame {k}");
        // Linear interpolation is within h^2/8 max|x''| = 1e-4/8 * 0.1 * 100 of the motion.
        assert!(
            (s.x - exact(time)).abs() < 1.3e-4,
            "frame {k}: {} vs {}",
            s.x,
            exact(time)
        );
        // The history: every sample before the time, then the current value; the future
        // the current value and every sample after.
        let before = if on_sample { j } else { j + 1 };
        assert_eq!(s.hist_len, before + 1, "frame {k}");
        assert_eq!((s.hist_last, s.futr_first), (s.x, s.x));
        assert_eq!(
            s.futr_len,
            101 - before - usize::from(on_sample) + 1,
            "frame {k}"
        );
        assert!((s.times_last - time).abs() < 1e-15);
    }
}

#[test]
fn a_gif_has_one_frame_per_time_with_whole_hundredth_delays_and_exact_pixels() {
    let mut sys = released_msd();
    let t = sys.free_response(1.0).unwrap();
    let calls: Arc<Mutex<Vec<(usize, usize)>>> = Arc::default();
    let record = calls.clone();
    let a = sys
        .animate_configuration(&t, 30.0)
        .unwrap()
        .size(400, 300)
        .progress(move |i, n| record.lock().unwrap().push((i, n)));
    let gif = read_gif(&a.to_gif().unwrap());
    assert_eq!(gif.size, (400, 300));
    assert_eq!(gif.shown.len(), 31);
    // 30 fps in whole hundredths: 3, 3, 4, 3, 3, 4, ..., 1 s for every 30 frames.
    let expected: Vec<u16> = (0..31).map(|k| if k % 3 == 2 { 4 } else { 3 }).collect();
    assert_eq!(gif.delays, expected);
    assert_eq!(gif.delays[..30].iter().sum::<u16>(), 100);
    assert_eq!(gif.repeat, gif::Repeat::Infinite);
    // Every frame shows exactly the pixels of its drawing: the palette loses nothing.
    for k in [0, 1, 2, 15, 30] {
        let png = a.frame(k).unwrap().to_png().unwrap();
        let (w, h, pixels) = png_pixels(&png);
        assert_eq!((w, h), (400, 300));
        assert!(gif.shown[k] == pixels, "frame {k} differs from its drawing");
    }
    // The block moves, so frames differ.
    assert!(gif.shown[0] != gif.shown[10]);
    let calls = calls.lock().unwrap().clone();
    assert_eq!(calls, (1..=31).map(|i| (i, 31)).collect::<Vec<_>>());

    // 25 and 50 fps are whole hundredths; 20 fps plays 5 each.
    for (fps, delay) in [(25.0, 4), (50.0, 2), (20.0, 5)] {
        let gif = read_gif(
            &sys.animate_configuration(&t, fps)
                .unwrap()
                .size(200, 150)
                .to_gif()
                .unwrap(),
        );
        assert!(
            gif.delays.iter().all(|&d| d == delay),
            "{fps} fps: {:?}",
            gif.delays
        );
    }
}

#[test]
fn looping_and_the_pause_before_a_repeat_are_in_the_gif() {
    let mut sys = released_msd();
    let t = sys.free_response(0.5).unwrap();
    let once = sys
        .animate_configuration(&t, 10.0)
        .unwrap()
        .size(200, 150)
        .repeat(false);
    let gif = read_gif(&once.to_gif().unwrap());
    assert_eq!(gif.repeat, gif::Repeat::Finite(0));
    assert_eq!(gif.delays, vec![10; 6]);
    let paused = sys
        .animate_configuration(&t, 10.0)
        .unwrap()
        .size(200, 150)
        .repeat_delay(Duration::from_millis(1500));
    let gif = read_gif(&paused.to_gif().unwrap());
    assert_eq!(gif.delays, vec![10, 10, 10, 10, 10, 160]);
}

#[test]
fn gifs_faster_than_50_fps_are_refused_and_the_html_player_plays_them() {
    let mut sys = released_msd();
    let t = sys.free_response(0.2).unwrap();
    let a = sys.animate_configuration(&t, 60.0).unwrap().size(200, 150);
    let path = temp("fast.gif");
    let e = a.save(&path).unwrap_err();
    assert!(matches!(e, resonance::Error::GifFrameRate { .. }));
    assert_eq!(
        e.to_string(),
        "a GIF cannot play 60 frames per second: its delays are whole hundredths of a second and browsers slow down delays shorter than 2/100 s, so a GIF plays at most 50 frames per second; animate at 50 frames per second or fewer (`sys.animate_configuration(&trajectory, 30.0)`), or write the HTML player, which plays any rate (`.save(\"animation.html\")`)"
    );
    assert!(!path.exists(), "a refused animation leaves no file");
    let html = a.to_html().unwrap();
    assert_eq!(html_frames(&html).len(), 13);
}

#[test]
fn the_html_player_embeds_every_frame_and_needs_no_network() {
    let mut sys = released_msd();
    let t = sys.free_response(1.0).unwrap();
    let a = sys.animate_configuration(&t, 30.0).unwrap().size(320, 240);
    let path = temp("msd.html");
    a.save(&path).unwrap();
    let html = std::fs::read_to_string(&path).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    let frames = html_frames(&html);
    assert_eq!(frames.len(), 31);
    for (k, png) in frames.iter().enumerate() {
        assert_eq!(png, &a.frame(k).unwrap().to_png().unwrap(), "frame {k}");
    }
    // Everything is inline: no address to fetch, no external script, style or image.
    for fetch in ["://", "<link", " src=\"", "import(", "fetch("] {
        assert!(!html.contains(fetch), "{fetch} in the player");
    }
    for control in ["rp-play", "rp-slider", "rp-speed", "rp-loop", "rp-time"] {
        assert!(html.contains(control), "{control}");
    }
    assert!(html.contains("\"times\": [0,0.03333333333333333,0.06666666666666667,0.1,"));
    // 30 fps: each frame waits 1000/30 ms.
    assert!(html.contains("\"delays\": [33.33333333333333"), "delays");
}

#[test]
fn animations_refuse_what_cannot_be_drawn() {
    let mut sys = released_msd();
    let t = sys.free_response(1.0).unwrap();
    for fps in [0.0, -30.0, f64::NAN] {
        let e = sys.animate_configuration(&t, fps).unwrap_err().to_string();
        assert!(
            e.contains("the frame rate must be a positive number of frames per second"),
            "{e}"
        );
    }
    let a = sys.animate_configuration(&t, 10.0).unwrap().size(200, 150);
    let path = temp("msd.mp4");
    assert_eq!(
        a.save(&path).unwrap_err().to_string(),
        format!("cannot tell which animation format to write for '{}': the file name must end in .gif (an image that plays anywhere) or .html (a player with play, pause, a time slider and speed control)", path.display())
    );
    assert!(!path.exists());
    assert!(matches!(
        a.size(50, 50).to_gif().unwrap_err(),
        resonance::Error::PictureSize { .. }
    ));
    // No drawing: the usual message.
    let mut bare = SingleDoFLinearSystem::new();
    bare.add_constant("m", 1.0).unwrap();
    bare.add_constant("k", 1.0).unwrap();
    bare.add_coordinate_with_speed("x", 1.0, "v", 0.0).unwrap();
    bare.set_canonical_coefficients(by_name(["m", "k"], |[m, k]| (m, 0.0, k)))
        .unwrap();
    let t = bare.free_response(1.0).unwrap();
    assert!(matches!(
        bare.animate_configuration(&t, 30.0).unwrap_err(),
        resonance::Error::NoConfigurationDrawing
    ));
    // A drawing that fails for one state names the frame and its time.
    // x = cos t falls below 0.7 after 0.7954 s, where the drawing takes a square root of
    // a negative number: frame 24 (0.8 s) is the first that cannot be drawn.
    bare.set_configuration_drawing(drawing_by_name(["x"], |[x], canvas| {
        canvas.line((0.0, 0.0), ((x - 0.7).sqrt(), 0.0));
    }))
    .unwrap();
    let e = bare
        .animate_configuration(&t, 30.0)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("(frame 24, at t = 0.8 s; check the drawing function for that state)"),
        "{e}"
    );
    // A trajectory of another system lacks the drawing's columns.
    let other = resonance::systems::four_story_building()
        .free_response(1.0)
        .unwrap();
    let e = sys
        .animate_configuration(&other, 30.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("position"), "{e}");
}

#[test]
fn a_phasor_advances_as_the_original_does() {
    // The example of the original's documentation: Phasor(1+1j, 2.0, -0.5), 10 steps of 0.1.
    let mut p = Phasor::new(Complex::new(1.0, 1.0))
        .with_frequency(2.0)
        .with_growth_rate(-0.5);
    assert_eq!(p.time(), 0.0);
    assert!((p.radius() - 2f64.sqrt()).abs() < 1e-15);
    assert!((p.angle() - PI / 4.0).abs() < 1e-15);
    assert!(p.trace_t().is_empty() && p.trace_re().is_empty() && p.trace_im().is_empty());
    for _ in 0..10 {
        p.advance(0.1);
    }
    assert!((p.time() - 1.0).abs() < 1e-12);
    assert!((p.radius() - 0.857763884960707).abs() < 1e-14);
    assert!((p.angle() - 2.7853981633974487).abs() < 1e-14);
    assert!((p.re() - -0.8039225834758448).abs() < 1e-14);
    assert!((p.im() - 0.29911095285931677).abs() < 1e-14);
    assert!((p.value() - Complex::new(p.re(), p.im())).norm() < 1e-15);
    assert_eq!(p.trace_t().len(), 10);
    assert_eq!(p.trace_re().last(), Some(&p.re()));
    assert_eq!(p.trace_im().last(), Some(&p.im()));
    assert!((p.trace_t()[4] - 0.5).abs() < 1e-15);
    // Independently: the closed form (1 + i) e^((-0.5 + 2i) t) at every step.
    for (k, (&re, &im)) in p.trace_re().iter().zip(p.trace_im()).enumerate() {
        let t = 0.1 * (k + 1) as f64;
        let z = Complex::new(1.0, 1.0) * (Complex::new(-0.5, 2.0) * t).exp();
        assert!(
            (re - z.re).abs() < 1e-14 && (im - z.im).abs() < 1e-14,
            "step {k}"
        );
    }
    p.clear();
    assert_eq!(p.time(), 0.0);
    assert!((p.value() - Complex::new(1.0, 1.0)).norm() < 1e-15);
    assert!(p.trace_t().is_empty());
    // From an eigenpair: frequency Im(lambda), growth rate Re(lambda).
    let q = Phasor::from_eig(Complex::new(0.3, -0.4), Complex::new(-0.2, 5.0));
    assert_eq!((q.frequency(), q.growth_rate()), (5.0, -0.2));
    assert_eq!(q.value(), Complex::new(0.3, -0.4));
}

#[test]
fn a_phasor_animation_plays_at_its_times_stretched() {
    let t: Vec<f64> = (0..=50).map(|k| k as f64 * 0.04).collect();
    let p = Phasor::new(Complex::new(0.8, 0.0))
        .with_frequency(PI)
        .with_growth_rate(-0.3);
    let q = Phasor::new(Complex::new(0.0, 0.5)).with_frequency(-2.0 * PI);
    let a = PhasorAnimation::new(&t, &[p.clone(), q.clone()])
        .unwrap()
        .size(300, 360);
    assert_eq!(a.len(), 51);
    let gif = read_gif(&a.to_gif().unwrap());
    assert_eq!(gif.shown.len(), 51);
    // The original waited time_stretch/dt ms (25 ms here); the frames are 0.04 s apart.
    assert!(gif.delays.iter().all(|&d| d == 4), "{:?}", gif.delays);
    let slow = PhasorAnimation::new(&t, std::slice::from_ref(&p))
        .unwrap()
        .size(300, 360)
        .time_stretch(2.5);
    assert!(read_gif(&slow.to_gif().unwrap())
        .delays
        .iter()
        .all(|&d| d == 10));
    let once = PhasorAnimation::new(&t, std::slice::from_ref(&p))
        .unwrap()
        .size(300, 360)
        .repeat(false)
        .repeat_delay(Duration::from_millis(200));
    let gif = read_gif(&once.to_gif().unwrap());
    assert_eq!(gif.repeat, gif::Repeat::Finite(0));
    assert_eq!(gif.delays[50], 24);
    // Too fast for a GIF: 0.04 s frames stretched by 0.25 are 100 per second.
    let e = PhasorAnimation::new(&t, std::slice::from_ref(&p))
        .unwrap()
        .time_stretch(0.25)
        .to_gif()
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("a GIF cannot play 100 frames per second") && e.contains(".time_stretch(0.5)"),
        "{e}"
    );
    // The HTML player plays it, with the frame times shown.
    let html = PhasorAnimation::new(&t, std::slice::from_ref(&p))
        .unwrap()
        .size(300, 360)
        .time_stretch(0.25)
        .to_html()
        .unwrap();
    assert_eq!(html_frames(&html).len(), 51);
    assert!(html.contains("\"times\": [0,0.04,0.08,"));
    assert!(
        html.contains("\"delays\": [10,10,"),
        "0.04 s at stretch 0.25 is 10 ms"
    );
    // The first frame shows the phasors where they start: the GIF frame is the PNG.
    let first = png_pixels(&a.frame_png(0).unwrap());
    assert!(gif_frame_is(&read_gif(&a.to_gif().unwrap()), 0, &first.2));
}

fn gif_frame_is(gif: &Gif, k: usize, pixels: &[[u8; 3]]) -> bool {
    gif.shown[k] == pixels
}

#[test]
fn phasor_animations_refuse_what_cannot_be_drawn() {
    let p = Phasor::new(Complex::new(1.0, 0.0)).with_frequency(1.0);
    let t = [0.0, 0.1, 0.1];
    assert_eq!(
        PhasorAnimation::new(&t, std::slice::from_ref(&p)).err().unwrap().to_string(),
        "cannot draw the phasor animation: the times of the phasor animation must increase, but time 2 (0.1 s) is not after time 1 (0.1 s)"
    );
    assert!(PhasorAnimation::new(&[0.0, 1.0], &[])
        .err()
        .unwrap()
        .to_string()
        .contains("no phasors were given"));
    let nan = Phasor::new(Complex::new(f64::NAN, 0.0));
    assert!(PhasorAnimation::new(&[0.0, 1.0], &[nan])
        .err()
        .unwrap()
        .to_string()
        .contains("initial real part of phasor 0"));
    let a = PhasorAnimation::new(&[0.0, 1.0], std::slice::from_ref(&p))
        .unwrap()
        .re_range(1.0, -1.0);
    assert_eq!(
        a.to_gif().unwrap_err().to_string(),
        "cannot draw the phasor animation: re_range(1, -1) must increase; give the lower limit first"
    );
    let e = PhasorAnimation::new(&[0.0, 1.0], std::slice::from_ref(&p))
        .unwrap()
        .time_stretch(0.0)
        .to_html()
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("the time stretch must be a positive number, and it is 0"),
        "{e}"
    );
    let blows_up = Phasor::new(Complex::new(1.0, 0.0)).with_growth_rate(800.0);
    let e = PhasorAnimation::new(&[0.0, 1.0, 2.0], &[blows_up])
        .unwrap()
        .to_gif()
        .unwrap_err()
        .to_string();
    assert!(e.contains("phasor 0 at t = 1 s"), "{e}");
}

/// The Chromium to drive: `RESONANCE_CHROMIUM`, or `chromium` / `chromium-browser` on PATH.
fn chromium() -> Option<PathBuf> {
    if let Some(path) = std::env::var_os("RESONANCE_CHROMIUM") {
        return Some(PathBuf::from(path));
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .flat_map(|dir| ["chromium", "chromium-browser"].map(|name| dir.join(name)))
        .find(|p| p.is_file())
}

/// The test page: the player embedded, then a script that moves the slider, reads what
/// the player shows, plays for 500 ms and pauses, and writes it all into `#result`.
const TEST_SCRIPT: &str = r#"<pre id="result">not run</pre>
<script>
window.addEventListener("load", function () {
  var root = document.querySelector(".resonance-player");
  var q = function (c) { return root.querySelector("." + c); };
  var read = function () {
    var src = q("rp-frame").src;
    return root.getAttribute("data-frame") + "|" + q("rp-time").textContent + "|" +
      q("rp-index").textContent + "|" + src.length + "|" + src.slice(-24) + "|" + q("rp-play").textContent;
  };
  var out = ["start " + read()];
  var slider = q("rp-slider");
  slider.value = "7";
  slider.dispatchEvent(new Event("input"));
  out.push("slider " + read());
  q("rp-play").click();
  out.push("playing " + read());
  setTimeout(function () {
    q("rp-play").click();
    out.push("paused " + read());
    document.getElementById("result").textContent = out.join("\n");
    console.log("resonance player test done");
  }, 500);
});
</script>
"#;

#[test]
fn the_html_player_moves_its_slider_and_plays_in_headless_chromium() {
    let mandatory = std::env::var("RESONANCE_BROWSER_TESTS").as_deref() == Ok("1");
    let Some(browser) = chromium() else {
        assert!(
            !mandatory,
            "RESONANCE_BROWSER_TESTS=1 but no chromium on PATH (install it, e.g. apt-get install -y chromium, or set RESONANCE_CHROMIUM)"
        );
        eprintln!("skipped: the HTML player's browser test needs chromium on PATH (or RESONANCE_CHROMIUM); set RESONANCE_BROWSER_TESTS=1 to make it mandatory");
        return;
    };
    let mut sys = released_msd();
    let t = sys.free_response(1.0).unwrap();
    let a = sys.animate_configuration(&t, 30.0).unwrap().size(200, 150);
    let fragment = a.to_html_fragment().unwrap();
    let frames = html_frames(&fragment);
    let page = temp("player-test.html");
    std::fs::write(
        &page,
        format!("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>player test</title></head><body>\n{fragment}{TEST_SCRIPT}</body></html>\n"),
    )
    .unwrap();
    let profile = temp("chromium-profile");
    std::fs::create_dir_all(&profile).unwrap();
    let output = std::process::Command::new(&browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args([
            "--enable-logging=stderr",
            "--v=0",
            "--virtual-time-budget=10000",
            "--dump-dom",
        ])
        .arg(format!("file://{}", page.display()))
        .output()
        .expect("chromium runs");
    let dom = String::from_utf8_lossy(&output.stdout);
    let log = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "chromium failed: {log}");
    let result = dom
        .split("<pre id=\"result\">")
        .nth(1)
        .and_then(|s| s.split("</pre>").next())
        .unwrap_or_else(|| panic!("no #result in the DOM: {dom}"));
    let lines: Vec<Vec<&str>> = result.lines().map(|l| l.split('|').collect()).collect();
    assert_eq!(lines.len(), 4, "{result}\n{log}");
    // The data URI shown ends like frame k's.
    let uri_end = |k: usize| {
        let uri = format!(
            "data:image/png;base64,{}",
            base64::engine::general_purpose::STANDARD.encode(&frames[k])
        );
        (uri.len().to_string(), uri[uri.len() - 24..].to_string())
    };
    let check = |line: &[&str], label: &str, k: usize, play: &str| {
        assert_eq!(line[0], format!("{label} {k}"), "{result}");
        assert_eq!(line[1], format!("t = {:.3} s", k as f64 / 30.0), "{result}");
        assert_eq!(line[2], format!("frame {} of 31", k + 1), "{result}");
        assert_eq!(
            (line[3].to_string(), line[4].to_string()),
            uri_end(k),
            "{result}"
        );
        assert_eq!(line[5], play, "{result}");
    };
    check(&lines[0], "start", 0, "Play");
    check(&lines[1], "slider", 7, "Play");
    check(&lines[2], "playing", 7, "Pause");
    // 500 ms at 30 fps moves about 15 frames on from frame 7.
    let k: usize = lines[3][0].trim_start_matches("paused ").parse().unwrap();
    assert!((18..=25).contains(&k), "{result}");
    check(&lines[3], "paused", k, "Play");
    assert!(
        log.contains("resonance player test done"),
        "the console is read: {log}"
    );
    for line in log.lines() {
        assert!(
            !(line.contains("CONSOLE") && (line.contains("Error") || line.contains("Uncaught"))),
            "a console error: {line}"
        );
    }
}
