//! The chart type every drawing module draws on, and the colour conversion.

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::style::Colour;

/// A chart with linear coordinates (logarithmic axes are drawn in log space).
pub(super) type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A palette colour as plotters' colour.
pub(super) fn rgb(c: Colour) -> RGBColor {
    RGBColor(c.r, c.g, c.b)
}
