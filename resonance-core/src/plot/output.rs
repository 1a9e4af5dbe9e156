//! Rendering a picture into memory and writing it as PNG or SVG.

use std::fmt::Display;
use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{Error, Result};

/// The default picture size in pixels (width, height): readable on a laptop screen.
pub const DEFAULT_SIZE: (u32, u32) = (1000, 700);

/// Smallest and largest accepted side of a picture, in pixels.
pub(crate) const SIDE_RANGE: (u32, u32) = (100, 10_000);

/// The font family every picture uses; the embedded DejaVu Sans is registered under it.
pub(crate) const FONT: &str = "sans-serif";

static FONT_BYTES: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded font once, so that text needs no system font library.
pub(crate) fn ensure_font() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        // The bytes are a valid TrueType file checked in with the sources; the tests draw
        // text, so a broken file would fail them rather than reach a user.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES);
    });
}

/// The extension of `path` in lower case (`"png"` of `fig.PNG`), which picks a format.
pub(crate) fn lowercase_extension(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

/// The picture formats, chosen by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// Portable Network Graphics: a bitmap, `.png`.
    Png,
    /// Scalable Vector Graphics, `.svg`: sharp at any zoom, text rendered by the viewer.
    Svg,
}

impl ImageFormat {
    /// The format named by the extension of `path` (`.png` or `.svg`, any case).
    ///
    /// ```
    /// # extern crate resonance_core as resonance;
    /// use resonance::plot::ImageFormat;
    /// assert_eq!(ImageFormat::from_path("out/fig.SVG")?, ImageFormat::Svg);
    /// assert!(ImageFormat::from_path("fig.jpg").is_err());
    /// # Ok::<(), resonance::Error>(())
    /// ```
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        match lowercase_extension(path).as_deref() {
            Some("png") => Ok(ImageFormat::Png),
            Some("svg") => Ok(ImageFormat::Svg),
            _ => Err(Error::UnknownImageFormat {
                path: path.display().to_string(),
            }),
        }
    }
}

/// Turns a plotters failure into our error.
pub(crate) fn fail(e: impl Display) -> Error {
    Error::Plot {
        reason: e.to_string(),
    }
}

/// Something that can draw itself on a plotters drawing area of its own size.
pub(crate) trait Draw {
    /// The picture size in pixels.
    fn pixels(&self) -> (u32, u32);

    /// Checks the data; called before anything is drawn or written.
    fn check(&self) -> Result<()> {
        Ok(())
    }

    /// Draws on `root`, which is already filled white; `bitmap` tells a pixel backend
    /// (thick lines are then filled as polygons) from SVG.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, bitmap: bool) -> Result<()>;
}

pub(crate) fn check_size((width, height): (u32, u32)) -> Result<()> {
    let (lo, hi) = SIDE_RANGE;
    if !(lo..=hi).contains(&width) || !(lo..=hi).contains(&height) {
        return Err(Error::PictureSize { width, height });
    }
    Ok(())
}

/// The RGB pixels of the picture, row by row.
pub(crate) fn to_rgb<D: Draw>(picture: &D) -> Result<Vec<u8>> {
    let (w, h) = picture.pixels();
    check_size((w, h))?;
    picture.check()?;
    ensure_font();
    let mut buffer = vec![255u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (w, h)).into_drawing_area();
        picture.draw(&root, true)?;
        root.present().map_err(fail)?;
    }
    Ok(buffer)
}

/// The exact palette of RGB pixels and each pixel's index in it, when they have at most
/// `max` colours (at most 256); `None` when there are more.
///
/// Line drawings usually have few colours (anti-aliased text adds some greys), so PNG and
/// GIF files can keep every pixel exactly; colours are numbered in order of appearance.
pub(crate) fn exact_palette(rgb: &[u8], max: usize) -> Option<(Vec<[u8; 3]>, Vec<u8>)> {
    let mut palette: Vec<[u8; 3]> = Vec::new();
    let mut index = std::collections::HashMap::new();
    let mut indices = Vec::with_capacity(rgb.len() / 3);
    // Most pixels repeat their left neighbour (background, fills), so look that up first.
    let mut last: Option<([u8; 3], u8)> = None;
    for px in rgb.chunks_exact(3) {
        let c = [px[0], px[1], px[2]];
        let i = match last {
            Some((l, i)) if l == c => i,
            _ => {
                let i = *index.entry(c).or_insert_with(|| {
                    palette.push(c);
                    palette.len() - 1
                });
                if palette.len() > max.min(256) {
                    return None;
                }
                last = Some((c, i as u8));
                i as u8
            }
        };
        indices.push(i);
    }
    Some((palette, indices))
}

/// RGB pixels (row by row, `size` in pixels) encoded as a PNG file: indexed colour when
/// they have at most 256 colours (line drawings usually do, and are then several times
/// smaller), RGB otherwise.
pub(crate) fn png_from_rgb(rgb: &[u8], (w, h): (u32, u32)) -> Result<Vec<u8>> {
    let indexed = exact_palette(rgb, 256);
    let mut bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut bytes, w, h);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Default);
        let data = match &indexed {
            Some((palette, indices)) => {
                encoder.set_color(png::ColorType::Indexed);
                encoder.set_palette(palette.concat());
                indices
            }
            None => {
                encoder.set_color(png::ColorType::Rgb);
                rgb
            }
        };
        let mut writer = encoder.write_header().map_err(fail)?;
        writer.write_image_data(data).map_err(fail)?;
        writer.finish().map_err(fail)?;
    }
    Ok(bytes)
}

/// The picture encoded as a PNG file (see [`png_from_rgb`]).
pub(crate) fn to_png<D: Draw>(picture: &D) -> Result<Vec<u8>> {
    png_from_rgb(&to_rgb(picture)?, picture.pixels())
}

/// The picture as SVG text.
pub(crate) fn to_svg<D: Draw>(picture: &D) -> Result<String> {
    let (w, h) = picture.pixels();
    check_size((w, h))?;
    picture.check()?;
    ensure_font();
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(fail)?;
        picture.draw(&root, false)?;
        root.present().map_err(fail)?;
    }
    Ok(text)
}

/// Renders the whole picture in memory, then writes it: a failure leaves no file behind.
pub(crate) fn save<D: Draw>(picture: &D, path: &Path) -> Result<()> {
    let bytes = match ImageFormat::from_path(path)? {
        ImageFormat::Png => to_png(picture)?,
        ImageFormat::Svg => to_svg(picture)?.into_bytes(),
    };
    std::fs::write(path, bytes).map_err(|source| Error::Io {
        path: path.display().to_string(),
        source,
    })
}

/// Adds `save`, `to_png` and `to_svg` to a picture type that implements `Draw`.
macro_rules! picture_methods {
    // Plots built by chaining: also the `title` and `size` setters they all share.
    ($t:ty, builder) => {
        impl $t {
            /// A title above the picture.
            pub fn title(mut self, title: impl Into<String>) -> Self {
                self.title = Some(title.into());
                self
            }

            /// Sets the picture size in pixels (width, height), each from 100 to 10000.
            pub fn size(mut self, width: u32, height: u32) -> Self {
                self.size = (width, height);
                self
            }
        }
        $crate::plot::output::picture_methods!($t);
    };
    ($t:ty) => {
        impl $t {
            /// Writes the picture to `path`, as PNG or SVG by its extension. The picture is
            /// rendered completely before the file is created.
            pub fn save(&self, path: impl AsRef<std::path::Path>) -> $crate::Result<()> {
                $crate::plot::output::save(self, path.as_ref())
            }

            /// The picture as the bytes of a PNG file.
            pub fn to_png(&self) -> $crate::Result<Vec<u8>> {
                $crate::plot::output::to_png(self)
            }

            /// The picture as SVG text.
            pub fn to_svg(&self) -> $crate::Result<String> {
                $crate::plot::output::to_svg(self)
            }

            /// Shows the picture inline in a Rust Jupyter kernel (evcxr), as PNG.
            #[cfg(feature = "evcxr")]
            pub fn evcxr_display(&self) {
                print!("{}", $crate::plot::evcxr::png(self.to_png()));
            }
        }
    };
}
pub(crate) use picture_methods;
