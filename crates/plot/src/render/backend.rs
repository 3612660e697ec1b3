//! The two backends: SVG text and PNG pixels (encoded with `png`), and writing files.

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::format::Format;
use super::panel::{draw_error, draw_figure};
use super::text::register_fonts;
use super::validate::validate;
use crate::error::PlotError;
use crate::figure::Figure;

/// Renders `figure` as an SVG document.
pub fn to_svg(figure: &Figure) -> Result<String, PlotError> {
    register_fonts()?;
    validate(figure)?;
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (figure.width_px, figure.height_px))
            .into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(|e| draw_error(figure, e))?;
    }
    Ok(text)
}

/// Renders `figure` as an encoded PNG image of `width_px` x `height_px` pixels.
pub fn to_png(figure: &Figure) -> Result<Vec<u8>, PlotError> {
    register_fonts()?;
    validate(figure)?;
    let (w, h) = (figure.width_px, figure.height_px);
    let mut pixels = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(|e| draw_error(figure, e))?;
    }
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let encode = |e: png::EncodingError| PlotError::Draw {
            figure: figure.name.clone(),
            message: format!("PNG encoding: {e}"),
        };
        let mut writer = encoder.write_header().map_err(encode)?;
        writer.write_image_data(&pixels).map_err(encode)?;
    }
    Ok(out)
}

/// Writes `figure` into `dir` as `NAME.svg` and/or `NAME.png`; returns the paths written.
pub fn write_figure(
    figure: &Figure,
    dir: &Path,
    formats: &[Format],
) -> Result<Vec<PathBuf>, PlotError> {
    let mut written = Vec::new();
    for &format in formats {
        let path = dir.join(format!("{}.{}", figure.name, format.extension()));
        let bytes = match format {
            Format::Svg => to_svg(figure)?.into_bytes(),
            Format::Png => to_png(figure)?,
        };
        std::fs::write(&path, bytes).map_err(|e| PlotError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        written.push(path);
    }
    Ok(written)
}
