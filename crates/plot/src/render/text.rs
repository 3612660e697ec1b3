//! Text: the embedded font at a size, and text annotations anchored in data space.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use std::sync::OnceLock;

use super::chart::{rgb, Chart};
use crate::error::PlotError;
use crate::figure::Anchor;
use crate::style::{self, Colour};

/// Registers the embedded DejaVu Sans (regular) as [`style::FONT_FAMILY`], once per process.
/// Called by every renderer; safe to call repeatedly.
pub fn register_fonts() -> Result<(), PlotError> {
    static DONE: OnceLock<bool> = OnceLock::new();
    let ok = *DONE.get_or_init(|| {
        plotters::style::register_font(
            style::FONT_FAMILY,
            plotters::style::FontStyle::Normal,
            dejavu::sans::regular(),
        )
        .is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(PlotError::Font {
            family: style::FONT_FAMILY,
        })
    }
}

/// The embedded font at `size_px`, black.
pub(super) fn font(size_px: u32) -> TextStyle<'static> {
    (style::FONT_FAMILY, size_px as f64)
        .into_font()
        .color(&BLACK)
}

/// Draws `text` at data point `at`, shifted by `offset_px`, anchored horizontally by
/// `anchor` and centred vertically.
#[allow(clippy::too_many_arguments)]
pub(super) fn draw_text<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    text: &str,
    at: (f64, f64),
    offset_px: (i32, i32),
    anchor: Anchor,
    size_px: u32,
    colour: Colour,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let h = match anchor {
        Anchor::Left => HPos::Left,
        Anchor::Centre => HPos::Center,
        Anchor::Right => HPos::Right,
    };
    let c = rgb(colour);
    let st = font(size_px).color(&c).pos(Pos::new(h, VPos::Center));
    chart.draw_series(std::iter::once(
        EmptyElement::at(at) + Text::new(text.to_string(), offset_px, st),
    ))?;
    Ok(())
}
