//! Layout pieces shared by the figure families: the built figure, labels, text, the whirl
//! line code, guide lines, number formats of the tables.

use gyrobeam_pde::Whirl;
use gyrobeam_plot::style::{self, Colour, Dash, Marker, BLACK, GREY};
use gyrobeam_plot::{Anchor, Figure, Panel, Series, SeriesStyle, Shape, Table};

/// A figure with the numbers behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct BuiltFigure {
    /// What to draw.
    pub figure: Figure,
    /// The numbers behind the figure (written as `NAME.csv`).
    pub table: Table,
}

/// Title of every spin axis.
pub(crate) const SPIN_LABEL: &str = "spin rate Ω [rad/s]";
/// Title of every frequency axis.
pub(crate) const FREQ_LABEL: &str = "natural frequency [Hz]";
/// Title of the beam-position axis of the mode-shape and Chapter 6 profile figures.
pub const Z_LABEL: &str = "position along the beam z [m]";

/// A table cell in Rust's shortest round-trip notation (`1000`, `0.6666666666666666`).
pub(crate) fn num(v: f64) -> String {
    format!("{v}")
}

/// A table cell in scientific notation (`1.7394e-1`).
pub(crate) fn sci(v: f64) -> String {
    format!("{v:e}")
}

/// Note-size black text at a data point, shifted by a pixel offset.
pub(crate) fn text(
    s: impl Into<String>,
    at: (f64, f64),
    offset_px: (i32, i32),
    anchor: Anchor,
) -> Shape {
    Shape::Text {
        text: s.into(),
        at,
        offset_px,
        anchor,
        size_px: style::NOTE_PX,
        colour: BLACK,
    }
}

/// Line pattern that marks the whirl direction in every figure: solid forward (or no
/// whirl), dashed backward. No line of any figure is dashed for another reason.
pub fn whirl_dash(whirl: Whirl) -> Dash {
    match whirl {
        Whirl::Backward => Dash::Dashed,
        _ => Dash::Solid,
    }
}

/// Colour of in-plane bending ($u_1$, $f(z)$) in every profile figure.
pub const BENDING: Colour = style::PALETTE[0];
/// Colour of torsion ($\psi$, $g(z)$) in every profile figure.
pub const TORSION: Colour = style::PALETTE[1];
/// Colour of the rigid part of a motion (the tilt of the bodies as one piece).
pub const RIGID: Colour = style::PALETTE[2];
/// Marker of the thesis' lumped chain of rigid bodies (the 15-body model).
pub const LUMPED_MARKER: Marker = Marker::HollowCircle;
/// Marker of the consistent (Hermite) finite-element model.
pub const CONSISTENT_MARKER: Marker = Marker::Triangle;

/// Colour of closed-form mode `mode` (1-based) wherever modes are told apart by colour
/// (Campbell diagram, tip paths): the same mode has the same colour in every figure.
pub fn mode_colour(mode: usize) -> Colour {
    style::palette(mode.saturating_sub(1))
}

/// Legend entries (no data) explaining the whirl line code.
pub(crate) fn whirl_legend(with_backward: bool) -> Vec<Series> {
    let mut v = vec![Series {
        label: Some("forward whirl".into()),
        x_data: vec![],
        y_data: vec![],
        style: SeriesStyle::line(BLACK, Dash::Solid),
    }];
    if with_backward {
        v.push(Series {
            label: Some("backward whirl".into()),
            x_data: vec![],
            y_data: vec![],
            style: SeriesStyle::line(BLACK, Dash::Dashed),
        });
    }
    v
}

/// A thin grey line along $y = 0$ from `x0` to `x1`.
pub(crate) fn zero_line(x0: f64, x1: f64) -> Series {
    Series {
        label: None,
        x_data: vec![x0, x1],
        y_data: vec![0.0, 0.0],
        style: SeriesStyle {
            colour: GREY,
            dash: Some(Dash::Solid),
            width_px: 1,
            marker: None,
        },
    }
}

/// Symmetric range `±1.15 max|v|` (at least a tiny span), for values of either sign.
pub(crate) fn symmetric(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let m = values.fold(0.0f64, |a, v| a.max(v.abs())).max(1e-300);
    (-1.15 * m, 1.15 * m)
}

/// A one-panel figure.
pub(crate) fn single_panel(
    name: &str,
    title: &str,
    (width_px, height_px): (u32, u32),
    panel: Panel,
    table: Table,
) -> BuiltFigure {
    BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: title.into(),
            width_px,
            height_px,
            grid: (1, 1),
            panels: vec![panel],
        },
        table,
    }
}
