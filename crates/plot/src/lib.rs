//! # gyrobeam-plot: figures from plain data, as SVG, PNG and CSV
//!
//! A figure is plain data: a [`Figure`] is a grid of [`Panel`]s; a panel has two [`Axis`]
//! (title with unit, fixed or fitted range, linear or logarithmic), [`Series`] (polylines
//! and markers with a [`SeriesStyle`]: colour, line pattern, width, marker), annotation
//! [`Shape`]s (arrows, arrowheads, text, rectangles, polylines, dots, colour maps with
//! their colour bar: [`HeatMap`]) and a legend. The
//! numbers behind a figure are a [`Table`], written as CSV. [`render`] draws a figure into
//! SVG or PNG with one drawing code for both.
//!
//! This crate knows nothing of the physics and depends on no other gyrobeam crate: the
//! figures of the thesis are computed and laid out by `gyrobeam-figures`, which hands the
//! result here to be drawn.
//!
//! plotters only lays a figure out (ranges, ticks, label areas), at ten times the nominal
//! size; the crate's own SVG backend writes each primitive in nominal units with its
//! fraction kept and each line of text as outlines of DejaVu Sans embedded in the binary
//! (the `dejavu` crate, read with `ttf-parser`), so the SVG needs no font. Text may mark
//! superscripts `^{...}` and subscripts `_{...}`. The PNG is rasterised from the SVG by
//! resvg (anti-aliased), so both formats show one picture. plotters' default features must
//! stay off everywhere in the workspace (its `ttf` feature needs fontconfig).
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

mod error;
pub mod figure;
pub mod render;
pub mod style;
mod table;

pub use error::PlotError;
pub use figure::{
    Anchor, Axis, Figure, HeatMap, LegendPosition, Panel, SecondaryScale, Series, SeriesStyle,
    Shape,
};
pub use render::Format;
pub use table::Table;
