//! The two outputs: SVG text written by [`super::canvas`], and PNG pixels rasterised from
//! that SVG by resvg (anti-aliased), so both formats show one picture; and writing files.

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::canvas::{SvgCanvas, SvgDoc};
use super::format::Format;
use super::glyphs;
use super::panel::{draw_error, draw_figure};
use super::validate::validate;
use crate::error::PlotError;
use crate::figure::Figure;

/// Renders `figure` as an SVG document: nominal-size `viewBox`, coordinates with their
/// fraction, text as outlines of the embedded DejaVu Sans.
pub fn to_svg(figure: &Figure) -> Result<String, PlotError> {
    let font = glyphs::font()?;
    validate(figure)?;
    let mut doc = SvgDoc::new(figure.width_px, figure.height_px, font);
    {
        let root = SvgCanvas::new(&mut doc).into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(|e| draw_error(figure, e))?;
    }
    Ok(doc.finish())
}

/// Rasterises an SVG document (as [`to_svg`] writes) at its nominal size into an encoded
/// RGBA PNG; `name` names the figure in errors.
pub fn svg_to_png(svg: &str, name: &str) -> Result<Vec<u8>, PlotError> {
    let err = |message: String| PlotError::Draw {
        figure: name.to_string(),
        message,
    };
    let tree = resvg::usvg::Tree::from_str(svg, &resvg::usvg::Options::default())
        .map_err(|e| err(format!("SVG parsing for rasterisation: {e}")))?;
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| err(format!("empty image {}x{}", size.width(), size.height())))?;
    pixmap.fill(resvg::tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::identity(),
        &mut pixmap.as_mut(),
    );
    encode_opaque_png(&pixmap).map_err(|e| err(format!("PNG encoding: {e}")))
}

/// Encodes an opaque pixmap (white ground) as 8-bit RGB: with every alpha 255 the
/// premultiplied pixels are the colours themselves, so they are copied without the
/// division, and the fast deflate keeps the encoding a small part of the time.
fn encode_opaque_png(pixmap: &resvg::tiny_skia::Pixmap) -> Result<Vec<u8>, png::EncodingError> {
    let rgb: Vec<u8> = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    let mut out = Vec::with_capacity(rgb.len() / 8);
    {
        let mut encoder = png::Encoder::new(&mut out, pixmap.width(), pixmap.height());
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Fast);
        encoder.set_filter(png::FilterType::Paeth);
        encoder.set_adaptive_filter(png::AdaptiveFilterType::NonAdaptive);
        let mut writer = encoder.write_header()?;
        writer.write_image_data(&rgb)?;
    }
    Ok(out)
}

/// Renders `figure` as an encoded PNG image of `width_px` x `height_px` pixels, rasterised
/// from its SVG.
pub fn to_png(figure: &Figure) -> Result<Vec<u8>, PlotError> {
    svg_to_png(&to_svg(figure)?, &figure.name)
}

/// Writes `figure` into `dir` as `NAME.svg` and/or `NAME.png` (one drawing for both);
/// returns the paths written.
pub fn write_figure(
    figure: &Figure,
    dir: &Path,
    formats: &[Format],
) -> Result<Vec<PathBuf>, PlotError> {
    let svg = to_svg(figure)?;
    let mut written = Vec::new();
    for &format in formats {
        let path = dir.join(format!("{}.{}", figure.name, format.extension()));
        let bytes = match format {
            Format::Svg => svg.clone().into_bytes(),
            Format::Png => svg_to_png(&svg, &figure.name)?,
        };
        std::fs::write(&path, bytes).map_err(|e| PlotError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        written.push(path);
    }
    Ok(written)
}
