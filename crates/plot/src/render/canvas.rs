//! The SVG backend: plotters draws at [`SCALE`] times the nominal size in integer units,
//! and this backend writes every primitive in nominal units with the fraction kept
//! (`151.3`, not `151`), and text as the embedded font's glyph outlines, so the SVG shows
//! the same letters everywhere and the PNG rasterised from it matches.
//!
//! Each glyph used is defined once (`<path id="gN">`, font units, y up) and placed by
//! `<use>`; each line of text is a group `<g class="text" aria-label="...">` carrying its
//! plain text, transformed from font units to the page.

use std::collections::BTreeSet;
use std::convert::Infallible;
use std::fmt::Write as _;

use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontTransform,
};

use super::glyphs::{self, Font};

/// Font family name under which label text reaches this backend, which marks it as
/// `class="text label"` (the same DejaVu Sans outlines).
pub(super) const LABEL_FAMILY: &str = "gyrobeam-label";

/// Integer units per nominal pixel in which plotters lays the figure out.
pub(crate) const SCALE: u32 = 10;

/// A length of `v` nominal pixels in plotters' units.
pub(crate) fn px(v: u32) -> u32 {
    v * SCALE
}

/// A signed length of `v` nominal pixels in plotters' units.
pub(crate) fn px_i(v: i32) -> i32 {
    v * SCALE as i32
}

/// The SVG document being written.
pub(crate) struct SvgDoc {
    width_px: u32,
    height_px: u32,
    body: String,
    glyphs: BTreeSet<u16>,
    font: &'static Font,
}

impl SvgDoc {
    /// An empty document of the nominal size.
    pub fn new(width_px: u32, height_px: u32, font: &'static Font) -> Self {
        SvgDoc {
            width_px,
            height_px,
            body: String::new(),
            glyphs: BTreeSet::new(),
            font,
        }
    }

    /// The finished SVG text.
    pub fn finish(self) -> String {
        let (w, h) = (self.width_px, self.height_px);
        let mut s = String::with_capacity(self.body.len() + 64 * self.glyphs.len() + 512);
        let _ = write!(
            s,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" \
             width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n<defs>\n"
        );
        for g in &self.glyphs {
            let d = self.font.outline(*g);
            let _ = writeln!(s, "<path id=\"g{g}\" d=\"{d}\"/>");
        }
        s.push_str("</defs>\n");
        s.push_str(&self.body);
        s.push_str("</svg>\n");
        s
    }
}

/// The plotters backend writing into an [`SvgDoc`].
pub(crate) struct SvgCanvas<'d> {
    doc: &'d mut SvgDoc,
}

impl<'d> SvgCanvas<'d> {
    /// A backend drawing into `doc`.
    pub fn new(doc: &'d mut SvgDoc) -> Self {
        SvgCanvas { doc }
    }
}

/// A coordinate in nominal pixels, with at most one decimal.
fn c(v: i32) -> String {
    let q = f64::from(v) / f64::from(SCALE);
    let s = format!("{q:.1}");
    match s.strip_suffix(".0") {
        Some("-0") => "0".to_string(),
        Some(int) => int.to_string(),
        None => s,
    }
}

/// A length (width, radius) in nominal pixels.
fn len(v: f64) -> String {
    let q = v / f64::from(SCALE);
    let s = format!("{q:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn hex(colour: BackendColor) -> String {
    let (r, g, b) = colour.rgb;
    format!("#{r:02x}{g:02x}{b:02x}")
}

fn paint(attr: &str, colour: BackendColor) -> String {
    if colour.alpha >= 1.0 {
        format!("{attr}=\"{}\"", hex(colour))
    } else {
        format!(
            "{attr}=\"{}\" {attr}-opacity=\"{:.3}\"",
            hex(colour),
            colour.alpha
        )
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn points(path: impl IntoIterator<Item = BackendCoord>) -> String {
    let mut s = String::new();
    for (x, y) in path {
        if !s.is_empty() {
            s.push(' ');
        }
        let _ = write!(s, "{},{}", c(x), c(y));
    }
    s
}

impl DrawingBackend for SvgCanvas<'_> {
    type ErrorType = Infallible;

    fn get_size(&self) -> (u32, u32) {
        (px(self.doc.width_px), px(self.doc.height_px))
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Infallible>> {
        Ok(())
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<Infallible>> {
        Ok(())
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        colour: BackendColor,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        if colour.alpha > 0.0 {
            let _ = writeln!(
                self.doc.body,
                "<rect x=\"{}\" y=\"{}\" width=\"0.1\" height=\"0.1\" {}/>",
                c(point.0),
                c(point.1),
                paint("fill", colour)
            );
        }
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        let colour = style.color();
        if colour.alpha > 0.0 && style.stroke_width() > 0 {
            let _ = writeln!(
                self.doc.body,
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {} stroke-width=\"{}\"/>",
                c(from.0),
                c(from.1),
                c(to.0),
                c(to.1),
                paint("stroke", colour),
                len(f64::from(style.stroke_width()))
            );
        }
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        let colour = style.color();
        if colour.alpha <= 0.0 {
            return Ok(());
        }
        let (x0, x1) = (
            upper_left.0.min(bottom_right.0),
            upper_left.0.max(bottom_right.0),
        );
        let (y0, y1) = (
            upper_left.1.min(bottom_right.1),
            upper_left.1.max(bottom_right.1),
        );
        let paint = if fill {
            format!("{} stroke=\"none\"", paint("fill", colour))
        } else {
            format!(
                "fill=\"none\" {} stroke-width=\"{}\"",
                paint("stroke", colour),
                len(f64::from(style.stroke_width().max(1)))
            )
        };
        let _ = writeln!(
            self.doc.body,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {paint}/>",
            c(x0),
            c(y0),
            c(x1 - x0),
            c(y1 - y0)
        );
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        let colour = style.color();
        if colour.alpha <= 0.0 || style.stroke_width() == 0 {
            return Ok(());
        }
        let pts = points(path);
        if pts.is_empty() {
            return Ok(());
        }
        let _ = writeln!(
            self.doc.body,
            "<polyline fill=\"none\" {} stroke-width=\"{}\" stroke-linejoin=\"round\" \
             stroke-linecap=\"round\" points=\"{pts}\"/>",
            paint("stroke", colour),
            len(f64::from(style.stroke_width()))
        );
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        let colour = style.color();
        if colour.alpha <= 0.0 {
            return Ok(());
        }
        let paint = if fill {
            paint("fill", colour)
        } else {
            format!(
                "fill=\"none\" {} stroke-width=\"{}\"",
                paint("stroke", colour),
                len(f64::from(style.stroke_width().max(1)))
            )
        };
        let _ = writeln!(
            self.doc.body,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {paint}/>",
            c(center.0),
            c(center.1),
            len(f64::from(radius))
        );
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        let colour = style.color();
        if colour.alpha <= 0.0 {
            return Ok(());
        }
        let _ = writeln!(
            self.doc.body,
            "<polygon {} points=\"{}\"/>",
            paint("fill", colour),
            points(vert)
        );
        Ok(())
    }

    fn draw_text<T: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &T,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        let colour = style.color();
        if colour.alpha <= 0.0 || text.is_empty() {
            return Ok(());
        }
        let font = self.doc.font;
        let size = style.size();
        let (placed, width_em) = font.layout(text);
        let (asc, desc) = (font.ascender_em(), font.descender_em());
        let width = width_em * size;
        let height = (asc + desc) * size;
        let anchor = style.anchor();
        let dx = match anchor.h_pos {
            HPos::Left => 0.0,
            HPos::Center => -0.5 * width,
            HPos::Right => -width,
        };
        let top = match anchor.v_pos {
            VPos::Top => 0.0,
            VPos::Center => -0.5 * height,
            VPos::Bottom => -height,
        };
        let rotate = match style.transform() {
            FontTransform::None => "",
            FontTransform::Rotate90 => " rotate(90)",
            FontTransform::Rotate180 => " rotate(180)",
            FontTransform::Rotate270 => " rotate(-90)",
        };
        let s = f64::from(SCALE);
        let k = size / font.units_per_em() / s;
        // Placed labels are marked, so a reader of the SVG can check what they avoid.
        let class = if style.family().as_str() == LABEL_FAMILY {
            "text label"
        } else {
            "text"
        };
        let _ = write!(
            self.doc.body,
            "<g class=\"{class}\" aria-label=\"{}\" {} transform=\"translate({} {}){rotate} \
             translate({:.2} {:.2}) scale({:.6} {:.6})\">",
            escape(&glyphs::plain(text)),
            paint("fill", colour),
            c(pos.0),
            c(pos.1),
            dx / s,
            (top + asc * size) / s,
            k,
            -k
        );
        for g in placed {
            if font.outline(g.glyph).is_empty() {
                continue;
            }
            self.doc.glyphs.insert(g.glyph);
            // Exactly 1.0 for body text: f64 equality is what is meant here.
            if (g.scale - 1.0).abs() < 1e-12 && g.y.abs() < 1e-12 {
                let _ = write!(
                    self.doc.body,
                    "<use xlink:href=\"#g{}\" x=\"{:.1}\"/>",
                    g.glyph, g.x
                );
            } else {
                let _ = write!(
                    self.doc.body,
                    "<use xlink:href=\"#g{}\" transform=\"matrix({} 0 0 {} {:.1} {:.1})\"/>",
                    g.glyph, g.scale, g.scale, g.x, g.y
                );
            }
        }
        self.doc.body.push_str("</g>\n");
        Ok(())
    }

    fn estimate_text_size<T: BackendTextStyle>(
        &self,
        text: &str,
        style: &T,
    ) -> Result<(u32, u32), DrawingErrorKind<Infallible>> {
        let font = self.doc.font;
        let size = style.size();
        let (_, width_em) = font.layout(text);
        let height = (font.ascender_em() + font.descender_em()) * size;
        Ok(((width_em * size).ceil() as u32, height.ceil() as u32))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_keep_one_decimal() {
        assert_eq!(c(1513), "151.3");
        assert_eq!(c(1510), "151");
        assert_eq!(c(-3), "-0.3");
        assert_eq!(c(-1), "-0.1");
        assert_eq!(c(0), "0");
        assert_eq!(len(15.0), "1.5");
        assert_eq!(len(30.0), "3");
    }
}
