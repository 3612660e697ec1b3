//! The plain-data description of a figure: panels of series and shapes in data coordinates.
//!
//! Everything here is owned data (`String`, `Vec<f64>`), so any crate can describe a figure
//! without depending on plotters: the finite-element crate's results (Chapter 6) become
//! [`Series`] of body positions or time histories and are drawn by the same renderer.

use crate::style::{Colour, Dash, Marker};

/// A figure: one or more panels on a grid, rendered to SVG and PNG by [`crate::render`].
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// File stem, e.g. `"fig5_3"` (the files are `fig5_3.svg`, `fig5_3.png`).
    pub name: String,
    /// Title drawn across the top.
    pub title: String,
    /// Width of the image \[px\] (SVG user units and PNG pixels alike).
    pub width_px: u32,
    /// Height of the image \[px\].
    pub height_px: u32,
    /// Panel grid `(rows, columns)`; panels fill it row by row.
    pub grid: (usize, usize),
    /// The panels, at most `rows * columns`.
    pub panels: Vec<Panel>,
}

/// One set of axes with its series, shapes and legend.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Title above the panel (may be empty).
    pub title: String,
    /// Horizontal axis.
    pub x_axis: Axis,
    /// Vertical axis.
    pub y_axis: Axis,
    /// Data series, drawn in order.
    pub series: Vec<Series>,
    /// Annotations (arrows, text, schematic shapes), drawn after the series.
    pub shapes: Vec<Shape>,
    /// Scale both axes equally (one data unit is as long across as up), widening the range
    /// of whichever axis has room to spare. Needed for ellipses and drawings.
    pub equal_aspect: bool,
    /// Where the legend goes; [`LegendPosition::None`] hides it. Only series with a label
    /// appear in it; a labelled series with neither line nor marker is a line of note text.
    pub legend: LegendPosition,
}

/// An axis: its title (with unit) and range.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Axis title including the unit, e.g. `"spin rate Ω [rad/s]"`.
    pub label: String,
    /// Fixed range `(min, max)`; `None` fits the data with a small margin.
    pub range: Option<(f64, f64)>,
    /// Draw tick labels and the axis title (false for schematic panels).
    pub visible: bool,
    /// Logarithmic (base 10) scale: the data stay in their own units (all positive), the
    /// axis spans whole decades and ticks are labelled 1, 10, 100 or 10⁻ⁿ.
    pub log10: bool,
    /// A second scale on the opposite side (top for x), in other units: value =
    /// `factor` x the axis value (linear axes only).
    pub secondary: Option<SecondaryScale>,
}

/// The second scale of an axis, drawn on the opposite side of the plot.
#[derive(Debug, Clone, PartialEq)]
pub struct SecondaryScale {
    /// Title with unit, e.g. `"spin rate [rpm]"`.
    pub label: String,
    /// Secondary value per primary unit, e.g. `60 / 2π` from rad/s to rpm.
    pub factor: f64,
}

impl Axis {
    /// A visible axis fitted to the data.
    pub fn auto(label: impl Into<String>) -> Self {
        Axis {
            label: label.into(),
            range: None,
            visible: true,
            log10: false,
            secondary: None,
        }
    }

    /// The same axis with a second scale `factor` x value, titled `label`, on the
    /// opposite side.
    pub fn with_secondary(self, label: impl Into<String>, factor: f64) -> Self {
        Axis {
            secondary: Some(SecondaryScale {
                label: label.into(),
                factor,
            }),
            ..self
        }
    }

    /// A visible logarithmic axis fitted to the data (widened to whole decades).
    pub fn log(label: impl Into<String>) -> Self {
        Axis {
            log10: true,
            ..Axis::auto(label)
        }
    }

    /// A visible axis with a fixed range.
    pub fn fixed(label: impl Into<String>, min: f64, max: f64) -> Self {
        Axis {
            label: label.into(),
            range: Some((min, max)),
            visible: true,
            log10: false,
            secondary: None,
        }
    }

    /// A hidden axis (no ticks, no title) with a fixed range.
    pub fn hidden(min: f64, max: f64) -> Self {
        Axis {
            label: String::new(),
            range: Some((min, max)),
            visible: false,
            log10: false,
            secondary: None,
        }
    }
}

/// A data series: `x_data[i]`, `y_data[i]` joined in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text; `None` keeps the series out of the legend.
    pub label: Option<String>,
    /// Abscissae.
    pub x_data: Vec<f64>,
    /// Ordinates, as many as `x_data`.
    pub y_data: Vec<f64>,
    /// How it is drawn.
    pub style: SeriesStyle,
}

/// Colour, line and marker of a series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeriesStyle {
    /// Colour.
    pub colour: Colour,
    /// Line pattern; `None` draws markers only.
    pub dash: Option<Dash>,
    /// Line width \[px\].
    pub width_px: u32,
    /// Marker at every point, if any.
    pub marker: Option<Marker>,
}

impl SeriesStyle {
    /// A line of the given colour and pattern, 3 px wide, no markers.
    pub fn line(colour: Colour, dash: Dash) -> Self {
        SeriesStyle {
            colour,
            dash: Some(dash),
            width_px: 3,
            marker: None,
        }
    }

    /// Markers only.
    pub fn markers(colour: Colour, marker: Marker) -> Self {
        SeriesStyle {
            colour,
            dash: None,
            width_px: 2,
            marker: Some(marker),
        }
    }
}

/// Where a panel's legend is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendPosition {
    /// No legend.
    None,
    /// Inside the plot, upper left.
    UpperLeft,
    /// Inside the plot, upper right.
    UpperRight,
    /// Inside the plot, lower left.
    LowerLeft,
    /// Inside the plot, lower right.
    LowerRight,
    /// Under the plot, below the x axis, in room of its own (the plot keeps its data
    /// range free of the box).
    Below,
}

/// Horizontal anchoring of a text shape relative to its position.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    /// Text starts at the position.
    Left,
    /// Text is centred on the position.
    Centre,
    /// Text ends at the position.
    Right,
}

/// An annotation in data coordinates.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A straight arrow from `from` to `to` with a head of fixed pixel size at `to`.
    Arrow {
        /// Tail `(x, y)`.
        from: (f64, f64),
        /// Head `(x, y)`.
        to: (f64, f64),
        /// Colour.
        colour: Colour,
        /// Shaft width \[px\].
        width_px: u32,
    },
    /// An arrowhead only, at `at`, pointing along `direction` (a data-space vector).
    Arrowhead {
        /// Tip of the head `(x, y)`.
        at: (f64, f64),
        /// Direction of travel `(dx, dy)` in data units.
        direction: (f64, f64),
        /// Colour.
        colour: Colour,
        /// Length of the head \[px\].
        size_px: u32,
    },
    /// Text at a point, optionally shifted by a pixel offset.
    Text {
        /// The text.
        text: String,
        /// Anchor point `(x, y)`.
        at: (f64, f64),
        /// Pixel offset `(right, down)` from the anchor.
        offset_px: (i32, i32),
        /// Horizontal anchoring.
        anchor: Anchor,
        /// Font size \[px\].
        size_px: u32,
        /// Colour.
        colour: Colour,
    },
    /// Text naming the point `at` (a curve's end, a crossing), placed by the renderer at
    /// the nearest position around the point where it collides with no curve, marker,
    /// annotation, text, legend or other label and stays inside the plot; a thin grey
    /// leader line joins a label placed far from its point.
    Label {
        /// The text.
        text: String,
        /// The point it names `(x, y)`.
        at: (f64, f64),
        /// Font size \[px\].
        size_px: u32,
        /// Colour.
        colour: Colour,
    },
    /// An axis-aligned rectangle between two corners.
    Rectangle {
        /// One corner `(x, y)`.
        corner_a: (f64, f64),
        /// The opposite corner `(x, y)`.
        corner_b: (f64, f64),
        /// Fill colour, if filled.
        fill: Option<Colour>,
        /// Outline colour.
        outline: Colour,
    },
    /// A polyline (closed if the last point repeats the first).
    Polyline {
        /// Vertices `(x, y)`.
        points: Vec<(f64, f64)>,
        /// Colour.
        colour: Colour,
        /// Pattern.
        dash: Dash,
        /// Width \[px\].
        width_px: u32,
    },
    /// A panel drawn inside this one over the rectangle between two corners (in this
    /// panel's data coordinates), on a white ground: a magnified view.
    Inset {
        /// The inset's own panel (axes, series, shapes, legend).
        panel: Box<Panel>,
        /// One corner `(x, y)` of the inset's frame.
        corner_a: (f64, f64),
        /// The opposite corner `(x, y)`.
        corner_b: (f64, f64),
    },
    /// A colour map over a grid of cells, drawn under everything else of the panel, with
    /// its colour bar to the right of the plot (see [`HeatMap`]).
    HeatMap(Box<HeatMap>),
    /// A circle of fixed pixel radius (a point marker, a node, "out of the page" symbol).
    Dot {
        /// Centre `(x, y)`.
        at: (f64, f64),
        /// Radius \[px\].
        radius_px: u32,
        /// Colour.
        colour: Colour,
        /// Filled or outline only.
        filled: bool,
    },
}

/// A colour map: cell `(i, j)` spans `x_edges[i]..x_edges[i + 1]` by
/// `y_edges[j]..y_edges[j + 1]` (data coordinates) and is filled with the colour of
/// `values[i][j]` on the [`crate::style::viridis`] scale over `range`. Values outside the
/// range take the colour of its nearer end; a non-finite cell (or, on a logarithmic
/// scale, a non-positive one) is left blank.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    /// Cell edges along x, ascending (one more than the cells).
    pub x_edges: Vec<f64>,
    /// Cell edges along y, ascending (one more than the cells).
    pub y_edges: Vec<f64>,
    /// `values[i][j]`: x cell `i`, y cell `j`.
    pub values: Vec<Vec<f64>>,
    /// The values at the two ends of the colour scale `(low, high)`, `low < high` (both
    /// positive on a logarithmic scale).
    pub range: (f64, f64),
    /// Logarithmic colour scale (base 10): decades equally spaced, ticks 10ⁿ.
    pub log10: bool,
    /// Title of the colour bar with its unit, e.g. `"PSD [rad²/Hz]"`.
    pub colour_bar: String,
}

impl HeatMap {
    /// Position `0..=1` of `value` on the colour scale, `None` for a blank cell.
    pub fn scale_position(&self, value: f64) -> Option<f64> {
        let map = |v: f64| if self.log10 { v.log10() } else { v };
        if !value.is_finite() || (self.log10 && value <= 0.0) {
            return None;
        }
        let (lo, hi) = (map(self.range.0), map(self.range.1));
        Some(((map(value) - lo) / (hi - lo)).clamp(0.0, 1.0))
    }
}
