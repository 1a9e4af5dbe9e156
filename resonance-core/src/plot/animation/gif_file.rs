//! Animated GIF files, with the `gif` encoder of image-rs.
//!
//! The palette keeps lines crisp: pictures drawn by plotters have few colours (the
//! drawing's own, and the greys of anti-aliased text), so the first frame's exact colours
//! are the global palette and every pixel is kept as drawn. A later frame with a colour
//! the global palette lacks gets an exact palette of its own; only a frame of more than
//! 255 colours (a photograph, a colour gradient) is quantized (NeuQuant, through the
//! encoder's `Frame::from_rgb_speed`).
//!
//! Each frame after the first holds only the rectangle that changed, and within it the
//! unchanged pixels are transparent, so a moving block on a still background costs a few
//! kilobytes per frame.

use std::collections::HashMap;

use ::gif::{DisposalMethod, Encoder, Frame, Repeat};

use super::frames::{gif_delays, render_each, Frames, Looping, Progress};
use crate::error::Result;
use crate::plot::output::{check_size, exact_palette, fail};

/// The exact palette of the frames so far: RGB colours and their indices, plus the index
/// that stands for "unchanged" (transparent).
struct Palette {
    colors: Vec<[u8; 3]>,
    index: HashMap<[u8; 3], u8>,
}

impl Palette {
    fn new(colors: Vec<[u8; 3]>) -> Self {
        let index = colors
            .iter()
            .enumerate()
            .map(|(i, c)| (*c, i as u8))
            .collect();
        Self { colors, index }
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

/// The smallest rectangle (left, top, width, height) holding every pixel where `a` and
/// `b` differ; `None` when they are equal.
fn changed(a: &[u8], b: &[u8], (w, h): (usize, usize)) -> Option<(usize, usize, usize, usize)> {
    let row = |y: usize| &a[y * w * 3..(y + 1) * w * 3] != &b[y * w * 3..(y + 1) * w * 3];
    let top = (0..h).find(|&y| row(y))?;
    let bottom = (top..h).rev().find(|&y| row(y)).unwrap_or(top);
    let column =
        |x: usize| (top..=bottom).any(|y| a[(y * w + x) * 3..][..3] != b[(y * w + x) * 3..][..3]);
    let left = (0..w).find(|&x| column(x)).unwrap_or(0);
    let right = (left..w).rev().find(|&x| column(x)).unwrap_or(left);
    Some((left, top, right - left + 1, bottom - top + 1))
}

/// The pixels of the rectangle `(left, top, width, height)` of a `w`-wide RGB image.
fn crop(rgb: &[u8], w: usize, (left, top, rw, rh): (usize, usize, usize, usize)) -> Vec<u8> {
    let mut out = Vec::with_capacity(rw * rh * 3);
    for y in top..top + rh {
        out.extend_from_slice(&rgb[(y * w + left) * 3..(y * w + left + rw) * 3]);
    }
    out
}

/// Indexes the changed pixels of a rectangle through `lookup`, the unchanged ones as
/// `transparent`; `None` as soon as a colour has no index.
fn indexed(
    now: &[u8],
    before: &[u8],
    transparent: u8,
    mut lookup: impl FnMut([u8; 3]) -> Option<u8>,
) -> Option<Vec<u8>> {
    let mut last: Option<([u8; 3], u8)> = None;
    now.chunks_exact(3)
        .zip(before.chunks_exact(3))
        .map(|(p, q)| {
            if p == q {
                return Some(transparent);
            }
            let c = [p[0], p[1], p[2]];
            match last {
                Some((l, i)) if l == c => Some(i),
                _ => {
                    let i = lookup(c)?;
                    last = Some((c, i));
                    Some(i)
                }
            }
        })
        .collect()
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
        let (frame, rect) = if i == 0 {
            let (frame, palette) = match exact_palette(&rgb, 255) {
                Some((colors, indices)) => (
                    Frame::from_indexed_pixels(w as u16, h as u16, indices, None),
                    Some(Palette::new(colors)),
                ),
                None => (Frame::from_rgb_speed(w as u16, h as u16, &rgb, 10), None),
            };
            let table = palette.as_ref().map(Palette::table).unwrap_or_default();
            let mut e = Encoder::new(Vec::new(), w as u16, h as u16, &table).map_err(fail)?;
            if looping.repeat {
                e.set_repeat(Repeat::Infinite).map_err(fail)?;
            }
            encoder = Some(e);
            global = palette;
            (frame, (0, 0, wu, hu))
        } else {
            // A frame like the one before still takes its place in time: one transparent pixel.
            let rect = changed(&rgb, &shown, (wu, hu)).unwrap_or((0, 0, 1, 1));
            let (now, before) = (crop(&rgb, wu, rect), crop(&shown, wu, rect));
            let in_global = global.as_ref().and_then(|g| {
                indexed(&now, &before, g.transparent(), |c| g.index.get(&c).copied())
            });
            let frame = match in_global {
                Some(indices) => Frame::from_indexed_pixels(
                    rect.2 as u16,
                    rect.3 as u16,
                    indices,
                    global.as_ref().map(Palette::transparent),
                ),
                None => local_frame(&now, &before, rect),
            };
            (frame, rect)
        };
        let frame = Frame {
            delay: delays[i],
            dispose: DisposalMethod::Keep,
            left: rect.0 as u16,
            top: rect.1 as u16,
            ..frame
        };
        update_shown(&mut shown, &frame, global.as_ref(), (wu, hu), rect);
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

/// A frame whose colours the global palette lacks: an exact palette of its own when its
/// changed pixels have at most 255 colours, else the whole rectangle quantized.
fn local_frame(now: &[u8], before: &[u8], rect: (usize, usize, usize, usize)) -> Frame<'static> {
    let (rw, rh) = (rect.2 as u16, rect.3 as u16);
    let changed: Vec<u8> = now
        .chunks_exact(3)
        .zip(before.chunks_exact(3))
        .filter(|(p, q)| p != q)
        .flat_map(|(p, _)| p.iter().copied())
        .collect();
    if let Some((colors, _)) = exact_palette(&changed, 255) {
        let palette = Palette::new(colors);
        let indices = indexed(now, before, palette.transparent(), |c| {
            palette.index.get(&c).copied()
        })
        .expect("every changed colour is in its own palette");
        let transparent = Some(palette.transparent());
        return Frame::from_palette_pixels(rw, rh, indices, palette.table(), transparent);
    }
    Frame::from_rgb_speed(rw, rh, now, 10)
}

/// Paints `frame` (at `rect`) over what is shown, as a viewer composites it.
fn update_shown(
    shown: &mut Vec<u8>,
    frame: &Frame<'_>,
    global: Option<&Palette>,
    (w, h): (usize, usize),
    rect: (usize, usize, usize, usize),
) {
    if shown.is_empty() {
        *shown = vec![0; w * h * 3];
    }
    let global_table = global.map(Palette::table);
    let table = frame
        .palette
        .as_deref()
        .or(global_table.as_deref())
        .unwrap_or(&[]);
    for (k, &index) in frame.buffer.iter().enumerate() {
        if Some(index) == frame.transparent {
            continue;
        }
        let (x, y) = (rect.0 + k % rect.2, rect.1 + k / rect.2);
        let at = (y * w + x) * 3;
        shown[at..at + 3].copy_from_slice(&table[index as usize * 3..index as usize * 3 + 3]);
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
}
