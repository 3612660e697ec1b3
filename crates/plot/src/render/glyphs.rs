//! The embedded DejaVu Sans: advance widths, the layout of a line of text with sub- and
//! superscripts, and glyph outlines as SVG path data.
//!
//! Text markup: `^{...}` is a superscript and `_{...}` a subscript (no nesting); any
//! other `^` or `_` is literal. Glyphs are placed by their advance widths (no kerning),
//! the same widths the layout of the axes measures text with.

use std::fmt::Write as _;
use std::sync::OnceLock;

use ttf_parser::{Face, GlyphId, OutlineBuilder};

use crate::error::PlotError;
use crate::style;

/// Size of sub- and superscripts relative to the text.
const SCRIPT_SCALE: f64 = 0.7;
/// Baseline raise of a superscript \[em\].
const SUPER_RAISE_EM: f64 = 0.38;
/// Baseline drop of a subscript \[em\].
const SUB_DROP_EM: f64 = 0.16;

/// The parsed embedded font.
pub(crate) struct Font {
    face: Face<'static>,
    units_per_em: f64,
    /// Each glyph's outline as SVG path data, converted on first use.
    outlines: Vec<OnceLock<String>>,
}

/// One glyph of a laid-out line, in font units from the start of the baseline (y up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PlacedGlyph {
    /// Glyph index in the font.
    pub glyph: u16,
    /// Pen position \[font units\].
    pub x: f64,
    /// Baseline offset, positive up \[font units\].
    pub y: f64,
    /// Scale (1 for body text, [`SCRIPT_SCALE`] for scripts).
    pub scale: f64,
}

/// The embedded DejaVu Sans, parsed once per process.
pub(crate) fn font() -> Result<&'static Font, PlotError> {
    static FONT: OnceLock<Option<Font>> = OnceLock::new();
    FONT.get_or_init(|| {
        let face = Face::parse(dejavu::sans::regular(), 0).ok()?;
        let units_per_em = f64::from(face.units_per_em());
        let outlines = (0..face.number_of_glyphs())
            .map(|_| OnceLock::new())
            .collect();
        Some(Font {
            face,
            units_per_em,
            outlines,
        })
    })
    .as_ref()
    .ok_or(PlotError::Font {
        family: style::FONT_FAMILY,
    })
}

/// The text with its markup removed (what a reader or a search finds).
pub(crate) fn plain(text: &str) -> String {
    runs(text).into_iter().map(|(s, _)| s).collect()
}

/// Script level of a run of text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Level {
    Body,
    Super,
    Sub,
}

/// Splits markup into runs of one level.
fn runs(text: &str) -> Vec<(String, Level)> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut rest = text;
    while let Some(c) = rest.chars().next() {
        let level = match c {
            '^' => Level::Super,
            '_' => Level::Sub,
            _ => Level::Body,
        };
        if level != Level::Body && rest[1..].starts_with('{') {
            if let Some(end) = rest[2..].find('}') {
                if !cur.is_empty() {
                    out.push((std::mem::take(&mut cur), Level::Body));
                }
                out.push((rest[2..2 + end].to_string(), level));
                rest = &rest[3 + end..];
                continue;
            }
        }
        cur.push(c);
        rest = &rest[c.len_utf8()..];
    }
    if !cur.is_empty() {
        out.push((cur, Level::Body));
    }
    out
}

impl Font {
    /// Font units per em.
    pub fn units_per_em(&self) -> f64 {
        self.units_per_em
    }

    /// Ascender above the baseline \[em\].
    pub fn ascender_em(&self) -> f64 {
        f64::from(self.face.ascender()) / self.units_per_em
    }

    /// Descender below the baseline, positive \[em\].
    pub fn descender_em(&self) -> f64 {
        -f64::from(self.face.descender()) / self.units_per_em
    }

    fn glyph(&self, c: char) -> GlyphId {
        self.face
            .glyph_index(c)
            .or_else(|| self.face.glyph_index('?'))
            .unwrap_or(GlyphId(0))
    }

    /// Advance width of a glyph \[font units\].
    pub fn advance(&self, glyph: u16) -> f64 {
        f64::from(self.face.glyph_hor_advance(GlyphId(glyph)).unwrap_or(0))
    }

    /// Lays out one line of (marked-up) text; returns the glyphs and the advance width
    /// \[em\].
    pub fn layout(&self, text: &str) -> (Vec<PlacedGlyph>, f64) {
        let mut glyphs = Vec::new();
        let mut x = 0.0;
        for (run, level) in runs(text) {
            let (scale, y) = match level {
                Level::Body => (1.0, 0.0),
                Level::Super => (SCRIPT_SCALE, SUPER_RAISE_EM * self.units_per_em),
                Level::Sub => (SCRIPT_SCALE, -SUB_DROP_EM * self.units_per_em),
            };
            for c in run.chars() {
                let g = self.glyph(c);
                glyphs.push(PlacedGlyph {
                    glyph: g.0,
                    x,
                    y,
                    scale,
                });
                x += scale * self.advance(g.0);
            }
        }
        (glyphs, x / self.units_per_em)
    }

    /// SVG path data of a glyph's outline in font units, y up; empty for a blank glyph
    /// (converted once per process, then cached).
    pub fn outline(&self, glyph: u16) -> &str {
        let convert = || {
            let mut b = PathData(String::new());
            self.face.outline_glyph(GlyphId(glyph), &mut b);
            b.0
        };
        match self.outlines.get(usize::from(glyph)) {
            Some(cell) => cell.get_or_init(convert),
            None => "",
        }
    }
}

/// Path data written by the outline builder.
struct PathData(String);

impl OutlineBuilder for PathData {
    fn move_to(&mut self, x: f32, y: f32) {
        let _ = write!(self.0, "M{x} {y}");
    }
    fn line_to(&mut self, x: f32, y: f32) {
        let _ = write!(self.0, "L{x} {y}");
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let _ = write!(self.0, "Q{x1} {y1} {x} {y}");
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let _ = write!(self.0, "C{x1} {y1} {x2} {y2} {x} {y}");
    }
    fn close(&mut self) {
        self.0.push('Z');
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markup_makes_scripts_and_keeps_literals() {
        assert_eq!(plain("kg^{-1/2} m_{1}"), "kg-1/2 m1");
        assert_eq!(plain("a^b_c x_{"), "a^b_c x_{");
        let f = font().unwrap();
        let (g, w) = f.layout("m^{2}");
        assert_eq!(g.len(), 2);
        assert!(g[1].y > 0.0 && (g[1].scale - SCRIPT_SCALE).abs() < 1e-12);
        // The superscript is narrower than the same digit at body size.
        let (_, w2) = f.layout("m2");
        assert!(w < w2 && w > 0.5 * w2, "{w} {w2}");
    }

    #[test]
    fn dejavu_metrics() {
        // DejaVu Sans: 2048 units per em, ascender 1901, descender -483 (its hhea table).
        let f = font().unwrap();
        assert!((f.units_per_em() - 2048.0).abs() < 1e-12);
        assert!((f.ascender_em() - 1901.0 / 2048.0).abs() < 1e-12);
        assert!((f.descender_em() - 483.0 / 2048.0).abs() < 1e-12);
        assert!(f.outline(f.glyph('A').0).starts_with('M'));
        assert!(f.outline(f.glyph(' ').0).is_empty());
    }
}
