//! # gyrobeam-plot: every figure of Canavin (1976), as SVG and PNG
//!
//! Figures are described as plain data ([`Figure`], [`Panel`], [`Series`], [`Shape`]) and
//! drawn by one renderer ([`render`]) into either format; this crate does no numerics of
//! its own. [`thesis`] turns the data types of `gyrobeam-pde` and `gyrobeam-campbell` into
//! the thesis' figures and keeps the catalogue of figure names ([`thesis::FigureId`]);
//! [`chapter6`] lays out the finite-element results (computed by the caller with
//! `gyrobeam-fe`, on which this crate does not depend).
//!
//! Text is drawn with DejaVu Sans embedded in the binary (the `dejavu` crate) through
//! plotters' `ab_glyph` text path, so PNGs render on a machine with no fonts installed.
//! plotters' default features must stay off everywhere in the workspace: its `ttf` feature
//! switches text to fontconfig and silently ignores the registered font.
//!
//! ```
//! use gyrobeam_plot::{render, thesis, FigureId};
//! let model = gyrobeam_pde::Model::thesis();
//! let built = thesis::build(FigureId::Fig5_10, &model).unwrap();
//! let svg = render::to_svg(&built.figure).unwrap();
//! assert!(svg.contains("b2: ψ(L,t) [rad]"));
//! ```
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]

pub mod chapter6;
pub mod figure;
pub mod frames_figures;
pub mod render;
pub mod style;
pub mod thesis;

pub use figure::{Anchor, Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape};
pub use render::Format;
pub use thesis::{BuiltFigure, FigureId};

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
    /// The floating-frame computation of a chapter 2-3 figure failed.
    #[error("figure {figure}: {source}")]
    Frames {
        /// Figure name.
        figure: String,
        /// The frames crate's error.
        source: gyrobeam_frames::FramesError,
    },
    /// A figure name that is not in the catalogue.
    #[error("unknown figure {name:?} (known: {known})")]
    UnknownFigure {
        /// The name given.
        name: String,
        /// Comma-separated known names.
        known: String,
    },
    /// A figure of the catalogue whose data this build cannot produce yet.
    #[error("figure {name} needs {needs}, which this build does not have yet")]
    Unavailable {
        /// The figure.
        name: String,
        /// What it needs.
        needs: &'static str,
    },
    /// An output format other than `svg` or `png`.
    #[error("unknown format {name:?} (svg, png)")]
    UnknownFormat {
        /// The name given.
        name: String,
    },
    /// From the continuum model.
    #[error("figure {figure}: {source}")]
    Pde {
        /// Figure name.
        figure: String,
        /// The model's error.
        source: gyrobeam_pde::PdeError,
    },
    /// From the root finder.
    #[error("figure {figure}: {source}")]
    Campbell {
        /// Figure name.
        figure: String,
        /// The root finder's error.
        source: gyrobeam_campbell::CampbellError,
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
