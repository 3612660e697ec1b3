//! Text: the embedded font at a size, and text annotations anchored in data space.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::canvas::{px, px_i};
use super::chart::{rgb, Chart};
use crate::figure::Anchor;
use crate::style::{self, Colour};

/// The embedded font at `size_px` nominal pixels, black (the SVG backend draws every text
/// in DejaVu Sans whatever the family name).
pub(super) fn font(size_px: u32) -> TextStyle<'static> {
    (style::FONT_FAMILY, f64::from(px(size_px)))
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
        EmptyElement::at(at)
            + Text::new(text.to_string(), (px_i(offset_px.0), px_i(offset_px.1)), st),
    ))?;
    Ok(())
}
