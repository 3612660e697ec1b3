//! # gyrobeam-plot: figures from plain data, as SVG, PNG and CSV
//!
//! A figure is plain data: a [`Figure`] is a grid of [`Panel`]s; a panel has two [`Axis`]
//! (title with unit, fixed or fitted range, linear or logarithmic), [`Series`] (polylines
//! and markers with a [`SeriesStyle`]: colour, line pattern, width, marker), annotation
//! [`Shape`]s (arrows, arrowheads, text, rectangles, polylines, dots) and a legend. The
//! numbers behind a figure are a [`Table`], written as CSV. [`render`] draws a figure into
//! SVG or PNG with one drawing code for both.
//!
//! This crate knows nothing of the physics and depends on no other gyrobeam crate: the
//! figures of the thesis are computed and laid out by `gyrobeam-figures`, which hands the
//! result here to be drawn.
//!
//! Text is drawn with DejaVu Sans embedded in the binary (the `dejavu` crate) through
//! plotters' `ab_glyph` text path, so PNGs render on a machine with no fonts installed.
//! plotters' default features must stay off everywhere in the workspace: its `ttf` feature
//! switches text to fontconfig and silently ignores the registered font.
//!
//! ```
//! use gyrobeam_plot::{render, style, Axis, Figure, LegendPosition, Panel, Series, SeriesStyle};
//! let figure = Figure {
//!     name: "line".into(),
//!     title: "a straight line".into(),
//!     width_px: 400,
//!     height_px: 300,
//!     grid: (1, 1),
//!     panels: vec![Panel {
//!         title: String::new(),
//!         x_axis: Axis::auto("x [m]"),
//!         y_axis: Axis::auto("y [m]"),
//!         series: vec![Series {
//!             label: Some("y = 2x".into()),
//!             x_data: vec![0.0, 1.0],
//!             y_data: vec![0.0, 2.0],
//!             style: SeriesStyle::line(style::palette(0), style::Dash::Solid),
//!         }],
//!         shapes: vec![],
//!         equal_aspect: false,
//!         legend: LegendPosition::UpperLeft,
//!     }],
//! };
//! let svg = render::to_svg(&figure).unwrap();
//! assert!(svg.contains("y = 2x") && svg.contains("x [m]"));
//! ```
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]

pub mod figure;
pub mod render;
pub mod style;
mod table;

pub use figure::{Anchor, Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape};
pub use render::Format;
pub use table::Table;

use std::sync::OnceLock;

/// Errors of figure building and drawing; every variant names the figure or file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// A series has different numbers of x and y values.
    #[error("figure {figure}: series {series:?} has {x_len} x values but {y_len} y values")]
    SeriesLength {
        /// Figure name.
        figure: String,
        /// Series label (empty if unlabelled).
        series: String,
        /// Number of x values.
        x_len: usize,
        /// Number of y values.
        y_len: usize,
    },
    /// A series contains NaN or an infinity.
    #[error("figure {figure}: series {series:?} has a non-finite value at point {index}")]
    NonFinite {
        /// Figure name.
        figure: String,
        /// Series label (empty if unlabelled).
        series: String,
        /// Index of the first bad point.
        index: usize,
    },
    /// The figure's size, grid or an axis range cannot be drawn.
    #[error("figure {figure}: {message}")]
    Layout {
        /// Figure name.
        figure: String,
        /// What is wrong.
        message: String,
    },
    /// plotters or the PNG encoder failed.
    #[error("figure {figure}: drawing failed: {message}")]
    Draw {
        /// Figure name.
        figure: String,
        /// The backend's description.
        message: String,
    },
    /// The embedded font could not be registered.
    #[error("embedded font {family} could not be registered")]
    Font {
        /// Font family name.
        family: &'static str,
    },
    /// A file could not be written.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's description.
        message: String,
    },
    /// An output format other than `svg` or `png`.
    #[error("unknown format {name:?} (svg, png)")]
    UnknownFormat {
        /// The name given.
        name: String,
    },
}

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
