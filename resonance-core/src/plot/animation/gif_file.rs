//! Animated GIF files, with the `gif` encoder of image-rs.
//!
//! A GIF frame has at most 256 colours. Pictures drawn by plotters have a few colours of
//! their own (white paper, black lines, the curves' colours, grey grids) and the blends
//! that anti-aliasing leaves along edges and in text, which can pass 256. The palette
//! keeps lines crisp by keeping every frequent colour exact:
//!
//! - a frame of at most 255 colours is kept exactly (one index is left for
//!   "unchanged");
//! - otherwise the palette is its 255 most frequent colours, and each rare colour (an
//!   edge blend) is shown as its nearest palette colour; only when those 255 colours
//!   cover less than 99 % of the pixels (a photograph, a colour gradient) is the palette
//!   chosen by NeuQuant (`color_quant`, image-rs's quantizer) instead.
//!
//! The first frame's palette is the file's global one; a later frame uses it unless it
//! brings a colour far from all of its colours (a trace drawn in a new colour), and then
//! gets a palette of its own. Each frame after the first holds only the rectangle that
//! changed, with the unchanged pixels transparent, so a moving block on a still
//! background costs a few kilobytes per frame.

use std::collections::HashMap;

use ::gif::{DisposalMethod, Encoder, Frame, Repeat};

use super::frames::{gif_delays, render_each, Frames, Looping, Progress};
use crate::error::Result;
use crate::plot::output::{check_size, fail};

/// Colours left for a picture; the 256th index means "unchanged" (transparent).
const COLORS: usize = 255;

/// The palette must be near this share of the pixels, or NeuQuant chooses it.
const COVERAGE: f64 = 0.99;

/// Colours closer than this (squared RGB distance) to a colour already in the palette
/// leave their slot to a colour farther away: anti-aliased text has dozens of greys, and
/// the blends of every other colour need slots too.
const SPREAD: u32 = 12 * 12;

/// The squared RGB distance within which a colour missing from the global palette is
/// shown as its nearest palette colour (an anti-aliasing blend); a colour farther from
/// every palette colour gets the frame a palette of its own.
const NEAR: u32 = 40 * 40;

/// A palette and the index of every colour looked up in it so far.
struct Palette {
    colors: Vec<[u8; 3]>,
    index: HashMap<[u8; 3], (u8, u32)>,
}

impl Palette {
    /// The palette of `pixels` (RGB), as the module documentation says.
    fn of(pixels: &[u8]) -> Self {
        let mut counts: HashMap<[u8; 3], usize> = HashMap::new();
        for px in pixels.chunks_exact(3) {
            *counts.entry([px[0], px[1], px[2]]).or_default() += 1;
        }
        let mut by_count: Vec<([u8; 3], usize)> = counts.into_iter().collect();
        // Most frequent first; ties by colour, so the palette does not depend on hashing.
        by_count.sort_unstable_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
        let colors = if by_count.len() <= COLORS {
            by_count.iter().map(|c| c.0).collect()
        } else {
            spread(&by_count)
        };
        let mut palette = Self::with(colors);
        if by_count.len() > COLORS {
            let total = pixels.len() / 3;
            let near: usize = by_count
                .iter()
                .filter(|(c, _)| palette.nearest(*c).1 <= NEAR)
                .map(|c| c.1)
                .sum();
            if (near as f64) < COVERAGE * total as f64 {
                let rgba: Vec<u8> = pixels
                    .chunks_exact(3)
                    .flat_map(|p| [p[0], p[1], p[2], 255])
                    .collect();
                let quantizer = color_quant::NeuQuant::new(10, COLORS, &rgba);
                let map = quantizer.color_map_rgb();
                palette = Self::with(map.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect());
            }
        }
        palette
    }

    fn with(colors: Vec<[u8; 3]>) -> Self {
        let index = colors
            .iter()
            .enumerate()
            .map(|(i, c)| (*c, (i as u8, 0)))
            .collect();
        Self { colors, index }
    }

    /// The index of the palette colour nearest to `c`, and the squared distance to it.
    fn nearest(&mut self, c: [u8; 3]) -> (u8, u32) {
        let colors = &self.colors;
        *self.index.entry(c).or_insert_with(|| {
            let (i, d) = colors
                .iter()
                .map(|&p| distance(p, c))
                .enumerate()
                .min_by_key(|&(_, d)| d)
                .unwrap_or((0, 0));
            (i as u8, d)
        })
    }

    /// The transparent index: one past the colours.
    fn transparent(&self) -> u8 {
        self.colors.len() as u8
    }

    /// The flat RGB table written to the file, with the transparent entry.
    fn table(&self) -> Vec<u8> {
        let mut t = self.colors.concat();
        t.extend([0, 0, 0]);
        t
    }
}

fn distance(a: [u8; 3], b: [u8; 3]) -> u32 {
    (0..3)
        .map(|k| (a[k] as i32 - b[k] as i32).pow(2) as u32)
        .sum()
}

/// Up to 255 colours from `by_count` (most frequent first): each colour in turn unless one
/// within [`SPREAD`] was taken, then the skipped ones by frequency if slots are left.
fn spread(by_count: &[([u8; 3], usize)]) -> Vec<[u8; 3]> {
    let mut chosen: Vec<[u8; 3]> = Vec::with_capacity(COLORS);
    let mut skipped = Vec::new();
    for &(c, _) in by_count {
        if chosen.len() == COLORS {
            break;
        }
        if chosen.iter().any(|&p| distance(p, c) < SPREAD) {
            skipped.push(c);
        } else {
            chosen.push(c);
        }
    }
    let room = COLORS - chosen.len();
    chosen.extend(skipped.into_iter().take(room));
    chosen
}

/// A rectangle of a frame: left, top, width, height in pixels.
type Rect = (usize, usize, usize, usize);

/// The smallest rectangle holding every pixel where `a` and `b` (RGB, `w` by `h`)
/// differ; `None` when they are equal.
fn changed(a: &[u8], b: &[u8], (w, h): (usize, usize)) -> Option<Rect> {
    let row = |y: usize| a[y * w * 3..(y + 1) * w * 3] != b[y * w * 3..(y + 1) * w * 3];
    let top = (0..h).find(|&y| row(y))?;
    let bottom = (top..h).rev().find(|&y| row(y)).unwrap_or(top);
    let column =
        |x: usize| (top..=bottom).any(|y| a[(y * w + x) * 3..][..3] != b[(y * w + x) * 3..][..3]);
    let left = (0..w).find(|&x| column(x)).unwrap_or(0);
    let right = (left..w).rev().find(|&x| column(x)).unwrap_or(left);
    Some((left, top, right - left + 1, bottom - top + 1))
}

/// The pixels of `rect` of a `w`-wide RGB image.
fn crop(rgb: &[u8], w: usize, (left, top, rw, rh): Rect) -> Vec<u8> {
    let mut out = Vec::with_capacity(rw * rh * 3);
    for y in top..top + rh {
        out.extend_from_slice(&rgb[(y * w + left) * 3..(y * w + left + rw) * 3]);
    }
    out
}

/// Writes `now` (the pixels of `rect`) over `shown`.
fn paint(shown: &mut [u8], w: usize, (left, top, rw, _): Rect, now: &[u8]) {
    for (y, row) in now.chunks_exact(rw * 3).enumerate() {
        let at = ((top + y) * w + left) * 3;
        shown[at..at + rw * 3].copy_from_slice(row);
    }
}

/// Each pixel as its nearest colour in `palette`, and the indices; `None` when `limit`
/// is given and some colour is farther than it from every palette colour.
fn map(palette: &mut Palette, rgb: &[u8], limit: Option<u32>) -> Option<(Vec<u8>, Vec<u8>)> {
    let mut shown = Vec::with_capacity(rgb.len());
    let mut indices = Vec::with_capacity(rgb.len() / 3);
    let mut last: Option<([u8; 3], u8)> = None;
    for px in rgb.chunks_exact(3) {
        let c = [px[0], px[1], px[2]];
        let i = match last {
            Some((l, i)) if l == c => i,
            _ => {
                let (i, d) = palette.nearest(c);
                if limit.is_some_and(|limit| d > limit) {
                    return None;
                }
                last = Some((c, i));
                i
            }
        };
        indices.push(i);
        shown.extend_from_slice(&palette.colors[i as usize]);
    }
    Some((shown, indices))
}

/// `indices` with every pixel where `now` equals `before` made transparent.
fn unchanged_transparent(mut indices: Vec<u8>, now: &[u8], before: &[u8], t: u8) -> Vec<u8> {
    for (i, (p, q)) in indices
        .iter_mut()
        .zip(now.chunks_exact(3).zip(before.chunks_exact(3)))
    {
        if p == q {
            *i = t;
        }
    }
    indices
}

/// Encodes the frames as an animated GIF (see the module documentation).
pub(crate) fn to_gif(
    frames: &dyn Frames,
    looping: Looping,
    progress: Progress<'_>,
) -> Result<Vec<u8>> {
    let delays = gif_delays(frames, looping)?;
    let (w, h) = frames.pixels();
    check_size((w, h))?;
    let (wu, hu) = (w as usize, h as usize);
    let mut encoder: Option<Encoder<Vec<u8>>> = None;
    let mut global: Option<Palette> = None;
    // What a viewer shows after the frames so far.
    let mut shown: Vec<u8> = Vec::new();
    render_each(frames, progress, |i, rgb| {
        let frame = match global.as_mut() {
            None => {
                let mut palette = Palette::of(&rgb);
                let (display, indices) = map(&mut palette, &rgb, None).expect("no limit");
                let mut e =
                    Encoder::new(Vec::new(), w as u16, h as u16, &palette.table()).map_err(fail)?;
                if looping.repeat {
                    e.set_repeat(Repeat::Infinite).map_err(fail)?;
                }
                encoder = Some(e);
                global = Some(palette);
                shown = display;
                Frame::from_indexed_pixels(w as u16, h as u16, indices, None)
            }
            Some(palette) => match map(palette, &rgb, Some(NEAR)) {
                Some((display, indices)) => {
                    // A frame like the one before still takes its place in time: one
                    // transparent pixel.
                    let rect = changed(&display, &shown, (wu, hu)).unwrap_or((0, 0, 1, 1));
                    let (now, before) = (crop(&display, wu, rect), crop(&shown, wu, rect));
                    let t = palette.transparent();
                    let indices = crop_indices(&indices, wu, rect);
                    paint(&mut shown, wu, rect, &now);
                    let indices = unchanged_transparent(indices, &now, &before, t);
                    placed(
                        Frame::from_indexed_pixels(rect.2 as u16, rect.3 as u16, indices, Some(t)),
                        rect,
                    )
                }
                None => {
                    let rect = changed(&rgb, &shown, (wu, hu)).unwrap_or((0, 0, 1, 1));
                    let (now, before) = (crop(&rgb, wu, rect), crop(&shown, wu, rect));
                    let mut local = Palette::of(&now);
                    let (display, indices) = map(&mut local, &now, None).expect("no limit");
                    let t = local.transparent();
                    let indices = unchanged_transparent(indices, &now, &before, t);
                    paint(&mut shown, wu, rect, &display);
                    let (rw, rh) = (rect.2 as u16, rect.3 as u16);
                    placed(
                        Frame::from_palette_pixels(rw, rh, indices, local.table(), Some(t)),
                        rect,
                    )
                }
            },
        };
        let frame = Frame {
            delay: delays[i],
            dispose: DisposalMethod::Keep,
            ..frame
        };
        encoder
            .as_mut()
            .expect("the encoder is made with the first frame")
            .write_frame(&frame)
            .map_err(fail)
    })?;
    encoder
        .expect("an animation has at least one frame")
        .into_inner()
        .map_err(fail)
}

/// The indices of `rect` of a `w`-wide indexed image.
fn crop_indices(indices: &[u8], w: usize, (left, top, rw, rh): Rect) -> Vec<u8> {
    (top..top + rh)
        .flat_map(|y| indices[y * w + left..y * w + left + rw].iter().copied())
        .collect()
}

/// A frame placed at its rectangle.
fn placed(frame: Frame<'static>, (left, top, _, _): Rect) -> Frame<'static> {
    Frame {
        left: left as u16,
        top: top as u16,
        ..frame
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_changed_rectangle_is_tight() {
        let (w, h) = (5, 4);
        let a = vec![255u8; w * h * 3];
        let mut b = a.clone();
        assert_eq!(changed(&a, &b, (w, h)), None);
        b[(w + 3) * 3] = 0; // (3, 1)
        b[(2 * w + 1) * 3 + 2] = 0; // (1, 2)
        assert_eq!(changed(&a, &b, (w, h)), Some((1, 1, 3, 2)));
        assert_eq!(crop(&b, w, (1, 1, 3, 2)).len(), 3 * 2 * 3);
    }

    #[test]
    fn frequent_colours_stay_exact_and_rare_ones_go_to_the_nearest() {
        // White paper, a black line, and 400 rare blends of grey: the frequent colours
        // are kept exactly, each blend is shown as a near grey.
        let mut rgb = Vec::new();
        for _ in 0..10_000 {
            rgb.extend([255, 255, 255]);
        }
        for _ in 0..1_000 {
            rgb.extend([0, 0, 0]);
        }
        for v in 0..400u32 {
            let g = (v * 255 / 400) as u8;
            rgb.extend([g, g, g.saturating_add(1)]);
        }
        let mut p = Palette::of(&rgb);
        assert_eq!(p.colors.len(), COLORS);
        assert_eq!((p.colors[0], p.colors[1]), ([255; 3], [0; 3]));
        let (shown, _) = map(&mut p, &rgb, None).unwrap();
        assert_eq!(&shown[..3], &[255, 255, 255]);
        assert!(shown
            .chunks_exact(3)
            .zip(rgb.chunks_exact(3))
            .all(|(s, c)| (0..3).all(|k| (s[k] as i32 - c[k] as i32).abs() <= 2)));
        // A red never seen is too far from every colour for the global palette.
        assert!(map(&mut p, &[214, 39, 40], Some(NEAR)).is_none());
    }
}
