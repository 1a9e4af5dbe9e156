//! The self-contained HTML player: every frame embedded as a PNG data URI (indexed colour,
//! so small), the script and style inline, nothing fetched from the network. Like
//! matplotlib's `to_jshtml`: play, pause, step, loop, a time slider, speed control and the
//! current time.

use std::fmt::Write as _;

use base64::Engine as _;

use super::frames::{render_each, Frames, Looping, Progress};
use crate::error::Result;
use crate::plot::output::{check_size, png_from_rgb};

const SCRIPT: &str = include_str!("player.js");
const STYLE: &str = include_str!("player.css");

/// The speeds the menu offers; 1× is chosen at first.
const SPEEDS: [&str; 6] = ["0.1", "0.25", "0.5", "1", "2", "4"];

/// Text with `&`, `<`, `>` and `"` escaped, for HTML text and attributes.
pub(crate) fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Decimals that tell neighbouring frame times apart (3 at 30 fps, never more than 6).
fn digits(times: &[f64]) -> usize {
    let step = times
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    if step.is_finite() && step > 0.0 {
        ((-step.log10()).ceil().max(0.0) as usize + 1).min(6)
    } else {
        3
    }
}

/// The player as an HTML fragment (a `<div>` with its style and script), to embed in a
/// page or a notebook cell; several players may share a page.
pub(crate) fn to_fragment(
    frames: &dyn Frames,
    looping: Looping,
    progress: Progress<'_>,
) -> Result<String> {
    let (w, h) = frames.pixels();
    check_size((w, h))?;
    let timing = frames.timing();
    let mut uris = Vec::with_capacity(timing.times.len());
    render_each(frames, progress, |_, rgb| {
        let png = png_from_rgb(&rgb, (w, h))?;
        uris.push(format!(
            "\"data:image/png;base64,{}\"",
            base64::engine::general_purpose::STANDARD.encode(png)
        ));
        Ok(())
    })?;
    let ms: Vec<String> = timing
        .instants
        .windows(2)
        .map(|s| format!("{}", 1000.0 * (s[1] - s[0])))
        .collect();
    let times: Vec<String> = timing.times.iter().map(|t| format!("{t}")).collect();
    let n = timing.times.len();
    let title = escape(&frames.title());
    let mut html = String::with_capacity(uris.iter().map(String::len).sum::<usize>() + 8192);
    let _ = write!(
        html,
        r#"<div class="resonance-player" tabindex="0" data-frames="{n}">
<style>{STYLE}</style>
<img class="rp-frame" width="{w}" height="{h}" alt="{title}">
<div class="rp-controls">
<button type="button" class="rp-first" title="First frame" aria-label="First frame">|&#x25C0;</button>
<button type="button" class="rp-prev" title="Previous frame" aria-label="Previous frame">&#x25C0;</button>
<button type="button" class="rp-play" aria-pressed="false">Play</button>
<button type="button" class="rp-next" title="Next frame" aria-label="Next frame">&#x25B6;</button>
<button type="button" class="rp-last" title="Last frame" aria-label="Last frame">&#x25B6;|</button>
<input type="range" class="rp-slider" min="0" max="{max}" step="1" value="0" aria-label="Time">
<span class="rp-time"></span>
<span class="rp-index"></span>
<label>Speed <select class="rp-speed">"#,
        max = n.saturating_sub(1),
    );
    for s in SPEEDS {
        let selected = if s == "1" { " selected" } else { "" };
        let _ = write!(html, r#"<option value="{s}"{selected}>{s}×</option>"#);
    }
    let _ = write!(
        html,
        r#"</select></label>
<label><input type="checkbox" class="rp-loop"> Loop</label>
</div>
<script>
{SCRIPT}(document.currentScript.parentElement, {{"times": [{times}], "delays": [{ms}], "repeatDelay": {delay}, "digits": {digits}, "loop": {repeat},
"frames": [{frames}]}});
</script>
</div>
"#,
        times = times.join(","),
        ms = ms.join(","),
        delay = 1000.0 * looping.delay.as_secs_f64(),
        digits = digits(&timing.times),
        repeat = looping.repeat,
        frames = uris.join(",\n"),
    );
    Ok(html)
}

/// The player as a whole HTML document.
pub(crate) fn to_html(
    frames: &dyn Frames,
    looping: Looping,
    progress: Progress<'_>,
) -> Result<String> {
    let fragment = to_fragment(frames, looping, progress)?;
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n</head>\n<body>\n{fragment}</body>\n</html>\n",
        escape(&frames.title())
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_digits_tell_frames_apart() {
        assert_eq!(digits(&[0.0, 1.0 / 30.0]), 3);
        assert_eq!(digits(&[0.0, 0.5]), 2);
        assert_eq!(digits(&[0.0, 2.0]), 1);
        assert_eq!(digits(&[0.0, 1e-9]), 6);
        assert_eq!(digits(&[1.0]), 3);
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
