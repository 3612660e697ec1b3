//! The error of drawing and writing a figure.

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
    /// The layout, the rasterisation or the PNG encoder failed.
    #[error("figure {figure}: drawing failed: {message}")]
    Draw {
        /// Figure name.
        figure: String,
        /// The backend's description.
        message: String,
    },
    /// The embedded font could not be parsed.
    #[error("embedded font {family} could not be parsed")]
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
