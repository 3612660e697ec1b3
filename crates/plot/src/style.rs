//! The one visual style of every figure: palette, line patterns, markers, font sizes.
//!
//! Colours are the Okabe-Ito colour-blind-safe palette (Okabe & Ito, *Color Universal
//! Design*, 2008), without its yellow, which is unreadable on white, followed by three
//! colours of Paul Tol's muted scheme (indigo, wine, olive), so that ten series of a figure
//! never share a colour. The meaning of line patterns and markers (whirl, source of the
//! data) is fixed by `gyrobeam-figures` and stated once in figures/README.md.

/// An sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Colour {
    /// Red 0..=255.
    pub r: u8,
    /// Green 0..=255.
    pub g: u8,
    /// Blue 0..=255.
    pub b: u8,
}

impl Colour {
    /// A colour from its components.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Colour { r, g, b }
    }
}

/// Black.
pub const BLACK: Colour = Colour::rgb(0, 0, 0);
/// Mid grey, for guides and schematic parts.
pub const GREY: Colour = Colour::rgb(120, 120, 120);
/// Light grey, for the grid.
pub const LIGHT_GREY: Colour = Colour::rgb(225, 225, 225);
/// White.
pub const WHITE: Colour = Colour::rgb(255, 255, 255);

/// The Okabe-Ito palette less yellow, then Tol's indigo, wine and olive: ten colours in the
/// order series use them.
pub const PALETTE: [Colour; 10] = [
    Colour::rgb(0, 114, 178),   // blue
    Colour::rgb(213, 94, 0),    // vermillion
    Colour::rgb(0, 158, 115),   // bluish green
    Colour::rgb(204, 121, 167), // reddish purple
    Colour::rgb(230, 159, 0),   // orange
    Colour::rgb(86, 180, 233),  // sky blue
    Colour::rgb(0, 0, 0),       // black
    Colour::rgb(51, 34, 136),   // indigo
    Colour::rgb(136, 34, 85),   // wine
    Colour::rgb(153, 153, 51),  // olive
];

/// The `i`-th palette colour (cycling after [`PALETTE`]'s ten).
pub fn palette(i: usize) -> Colour {
    PALETTE[i % PALETTE.len()]
}

/// The viridis colour map (van der Walt & Smith, matplotlib 2.0, 2015: perceptually
/// uniform, readable in grey and by colour-blind readers) at `t` in `0..=1` (clamped):
/// linear interpolation between its values at 0, 1/8, ..., 1 (matplotlib's table,
/// rounded to 8 bits).
pub fn viridis(t: f64) -> Colour {
    const STOPS: [(u8, u8, u8); 9] = [
        (68, 1, 84),
        (71, 45, 123),
        (59, 82, 139),
        (44, 114, 142),
        (33, 145, 140),
        (40, 174, 128),
        (94, 201, 98),
        (173, 220, 48),
        (253, 231, 37),
    ];
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let x = t * (STOPS.len() - 1) as f64;
    let k = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - k as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    Colour::rgb(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// A line pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    /// Continuous.
    Solid,
    /// Long dashes.
    Dashed,
    /// Dots.
    Dotted,
}

impl Dash {
    /// `(dash, gap)` lengths \[px\] of the pattern, `None` for a solid line.
    pub fn pattern_px(self) -> Option<(u32, u32)> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some((14, 8)),
            Dash::Dotted => Some((3, 6)),
        }
    }
}

/// A point marker.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// Filled circle.
    Circle,
    /// Hollow circle.
    HollowCircle,
    /// Filled triangle, point up.
    Triangle,
    /// Filled square.
    Square,
    /// Filled diamond.
    Diamond,
}

/// Font family name the embedded DejaVu Sans is registered under.
pub const FONT_FAMILY: &str = "sans-serif";
/// Figure title size \[px\].
pub const TITLE_PX: u32 = 28;
/// Panel title size \[px\].
pub const PANEL_TITLE_PX: u32 = 22;
/// Axis title size \[px\].
pub const AXIS_TITLE_PX: u32 = 22;
/// Tick label size \[px\].
pub const TICK_PX: u32 = 18;
/// Legend text size \[px\].
pub const LEGEND_PX: u32 = 18;
/// Annotation text size \[px\].
pub const NOTE_PX: u32 = 18;
/// Marker radius \[px\].
pub const MARKER_PX: u32 = 6;
