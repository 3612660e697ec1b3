//! Draws a [`Figure`] with plotters: the same drawing code for SVG and PNG.

use std::path::{Path, PathBuf};

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::figure::{Anchor, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape};
use crate::style::{self, Colour, Dash, Marker};
use crate::PlotError;

/// An output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// Scalable vector graphics (text kept as text).
    Svg,
    /// Portable network graphics, 8-bit RGB.
    Png,
}

impl Format {
    /// Both formats, SVG first.
    pub const ALL: [Format; 2] = [Format::Svg, Format::Png];

    /// The file extension, `"svg"` or `"png"`.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
        }
    }

    /// Parses `"svg"` or `"png"` (case-insensitive).
    pub fn parse(name: &str) -> Result<Self, PlotError> {
        match name.trim().to_ascii_lowercase().as_str() {
            "svg" => Ok(Format::Svg),
            "png" => Ok(Format::Png),
            _ => Err(PlotError::UnknownFormat {
                name: name.to_string(),
            }),
        }
    }
}

/// Renders `figure` as an SVG document.
pub fn to_svg(figure: &Figure) -> Result<String, PlotError> {
    crate::register_fonts()?;
    validate(figure)?;
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (figure.width_px, figure.height_px))
            .into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(|e| draw_error(figure, e))?;
    }
    Ok(text)
}

/// Renders `figure` as an encoded PNG image of `width_px` x `height_px` pixels.
pub fn to_png(figure: &Figure) -> Result<Vec<u8>, PlotError> {
    crate::register_fonts()?;
    validate(figure)?;
    let (w, h) = (figure.width_px, figure.height_px);
    let mut pixels = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(|e| draw_error(figure, e))?;
    }
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let encode = |e: png::EncodingError| PlotError::Draw {
            figure: figure.name.clone(),
            message: format!("PNG encoding: {e}"),
        };
        let mut writer = encoder.write_header().map_err(encode)?;
        writer.write_image_data(&pixels).map_err(encode)?;
    }
    Ok(out)
}

/// Writes `figure` into `dir` as `NAME.svg` and/or `NAME.png`; returns the paths written.
pub fn write_figure(
    figure: &Figure,
    dir: &Path,
    formats: &[Format],
) -> Result<Vec<PathBuf>, PlotError> {
    let mut written = Vec::new();
    for &format in formats {
        let path = dir.join(format!("{}.{}", figure.name, format.extension()));
        let bytes = match format {
            Format::Svg => to_svg(figure)?.into_bytes(),
            Format::Png => to_png(figure)?,
        };
        std::fs::write(&path, bytes).map_err(|e| PlotError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        written.push(path);
    }
    Ok(written)
}

fn draw_error(figure: &Figure, e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        figure: figure.name.clone(),
        message: e.to_string(),
    }
}

fn validate(figure: &Figure) -> Result<(), PlotError> {
    let (rows, cols) = figure.grid;
    if figure.width_px < 100 || figure.height_px < 100 || rows * cols < figure.panels.len() {
        return Err(PlotError::Layout {
            figure: figure.name.clone(),
            message: format!(
                "{} panels on a {rows}x{cols} grid of {}x{} px",
                figure.panels.len(),
                figure.width_px,
                figure.height_px
            ),
        });
    }
    for panel in &figure.panels {
        for s in &panel.series {
            let name = s.label.clone().unwrap_or_default();
            if s.x_data.len() != s.y_data.len() {
                return Err(PlotError::SeriesLength {
                    figure: figure.name.clone(),
                    series: name,
                    x_len: s.x_data.len(),
                    y_len: s.y_data.len(),
                });
            }
            if let Some(index) = s
                .x_data
                .iter()
                .zip(&s.y_data)
                .position(|(x, y)| !(x.is_finite() && y.is_finite()))
            {
                return Err(PlotError::NonFinite {
                    figure: figure.name.clone(),
                    series: name,
                    index,
                });
            }
        }
        for (s, axis, values) in panel
            .series
            .iter()
            .flat_map(|s| [(s, &panel.x_axis, &s.x_data), (s, &panel.y_axis, &s.y_data)])
        {
            if axis.log10 {
                if let Some(index) = values.iter().position(|v| *v <= 0.0) {
                    return Err(PlotError::Layout {
                        figure: figure.name.clone(),
                        message: format!(
                            "series {:?} has a non-positive value at point {index} on the logarithmic axis {:?}",
                            s.label.clone().unwrap_or_default(),
                            axis.label
                        ),
                    });
                }
            }
        }
        for axis in [&panel.x_axis, &panel.y_axis] {
            if let Some((a, b)) = axis.range {
                if !(a.is_finite() && b.is_finite() && a < b && (!axis.log10 || a > 0.0)) {
                    return Err(PlotError::Layout {
                        figure: figure.name.clone(),
                        message: format!("axis {:?} has range {a}..{b}", axis.label),
                    });
                }
            }
        }
    }
    Ok(())
}

fn rgb(c: Colour) -> RGBColor {
    RGBColor(c.r, c.g, c.b)
}

fn font(size_px: u32) -> TextStyle<'static> {
    (style::FONT_FAMILY, size_px as f64)
        .into_font()
        .color(&BLACK)
}

fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
) -> Result<(), PlotError> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| draw_error(figure, e);
    root.fill(&WHITE).map_err(err)?;
    let body = if figure.title.is_empty() {
        root.clone()
    } else {
        let top = root.margin(8, 0, 0, 0);
        top.titled(&figure.title, font(style::TITLE_PX))
            .map_err(err)?
    };
    let cells = body.split_evenly(figure.grid);
    for (panel, cell) in figure.panels.iter().zip(cells) {
        draw_panel(&cell, panel).map_err(|message| PlotError::Draw {
            figure: figure.name.clone(),
            message,
        })?;
    }
    Ok(())
}

/// All data-space points of a panel, for fitting ranges.
fn panel_points(panel: &Panel) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = Vec::new();
    for s in &panel.series {
        pts.extend(s.x_data.iter().copied().zip(s.y_data.iter().copied()));
    }
    for shape in &panel.shapes {
        match shape {
            Shape::Arrow { from, to, .. } => pts.extend([*from, *to]),
            Shape::Arrowhead { at, .. } | Shape::Text { at, .. } | Shape::Dot { at, .. } => {
                pts.push(*at)
            }
            Shape::Rectangle {
                corner_a, corner_b, ..
            } => pts.extend([*corner_a, *corner_b]),
            Shape::Polyline { points, .. } => pts.extend(points.iter().copied()),
        }
    }
    pts
}

fn fit(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let d = 0.1 * lo.abs().max(1.0);
        return (lo - d, hi + d);
    }
    (lo - 0.05 * span, hi + 0.05 * span)
}

/// Decimals for tick labels over a span of `span` data units.
fn decimals(span: f64) -> usize {
    let step = span / 8.0;
    (-(step.log10().floor())).clamp(0.0, 6.0) as usize
}

fn tick_label(v: f64, decimals: usize, span: f64) -> String {
    let v = if v.abs() < 1e-9 * span { 0.0 } else { v };
    format!("{v:.decimals$}")
}

/// Tick label of a logarithmic axis at `v = log10(value)`: 1, 10, 100, 1000, else 10ⁿ;
/// off-decade ticks as three significant digits.
fn log_tick_label(v: f64) -> String {
    let k = v.round();
    if (v - k).abs() > 1e-6 {
        return format!("{:.3}", 10f64.powf(v));
    }
    let k = k as i32;
    if (0..=3).contains(&k) {
        return format!("{}", 10i32.pow(k as u32));
    }
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::from("10");
    if k < 0 {
        s.push('⁻');
    }
    for d in k.unsigned_abs().to_string().chars() {
        s.push(SUP[d.to_digit(10).unwrap_or(0) as usize]);
    }
    s
}

/// The panel with every coordinate on a logarithmic axis replaced by its `log10`.
fn log_space(panel: &Panel) -> Panel {
    let (lx, ly) = (panel.x_axis.log10, panel.y_axis.log10);
    let fx = |v: f64| if lx { v.log10() } else { v };
    let fy = |v: f64| if ly { v.log10() } else { v };
    let p = |(x, y): (f64, f64)| (fx(x), fy(y));
    let mut out = panel.clone();
    for s in &mut out.series {
        s.x_data.iter_mut().for_each(|v| *v = fx(*v));
        s.y_data.iter_mut().for_each(|v| *v = fy(*v));
    }
    out.x_axis.range = panel.x_axis.range.map(|(a, b)| (fx(a), fx(b)));
    out.y_axis.range = panel.y_axis.range.map(|(a, b)| (fy(a), fy(b)));
    for shape in &mut out.shapes {
        match shape {
            Shape::Arrow { from, to, .. } => {
                *from = p(*from);
                *to = p(*to);
            }
            Shape::Arrowhead { at, .. } | Shape::Text { at, .. } | Shape::Dot { at, .. } => {
                *at = p(*at)
            }
            Shape::Rectangle {
                corner_a, corner_b, ..
            } => {
                *corner_a = p(*corner_a);
                *corner_b = p(*corner_b);
            }
            Shape::Polyline { points, .. } => points.iter_mut().for_each(|q| *q = p(*q)),
        }
    }
    out
}

fn draw_panel<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<(), String> {
    let e2s = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let area = if panel.title.is_empty() {
        cell.margin(4, 4, 4, 4)
    } else {
        cell.margin(4, 4, 4, 4)
            .titled(&panel.title, font(style::PANEL_TITLE_PX))
            .map_err(e2s)?
    };
    let transformed;
    let panel = if panel.x_axis.log10 || panel.y_axis.log10 {
        transformed = log_space(panel);
        &transformed
    } else {
        panel
    };
    let pts = panel_points(panel);
    let mut xr = panel
        .x_axis
        .range
        .unwrap_or_else(|| fit(pts.iter().map(|p| p.0)));
    let mut yr = panel
        .y_axis
        .range
        .unwrap_or_else(|| fit(pts.iter().map(|p| p.1)));
    // Logarithmic axes span whole decades (in log space, after `log_space`).
    if panel.x_axis.log10 {
        xr = (xr.0.floor(), xr.1.ceil().max(xr.0.floor() + 1.0));
    }
    if panel.y_axis.log10 {
        yr = (yr.0.floor(), yr.1.ceil().max(yr.0.floor() + 1.0));
    }
    let x_area = if panel.x_axis.visible { 64 } else { 0 };
    let y_area = if panel.y_axis.visible { 96 } else { 0 };
    let builder = |xr: (f64, f64), yr: (f64, f64)| {
        ChartBuilder::on(&area)
            .margin_top(8)
            .margin_bottom(8)
            .margin_left(8)
            .margin_right(24)
            .x_label_area_size(x_area)
            .y_label_area_size(y_area)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(e2s)
    };
    if panel.equal_aspect {
        let probe = builder(xr, yr)?;
        let (w, h) = probe.plotting_area().dim_in_pixel();
        let (w, h) = (w.max(1) as f64, h.max(1) as f64);
        let unit = ((xr.1 - xr.0) / w).max((yr.1 - yr.0) / h);
        let (cx, cy) = (0.5 * (xr.0 + xr.1), 0.5 * (yr.0 + yr.1));
        xr = (cx - 0.5 * unit * w, cx + 0.5 * unit * w);
        yr = (cy - 0.5 * unit * h, cy + 0.5 * unit * h);
    }
    let mut chart = builder(xr, yr)?;
    let (w, h) = chart.plotting_area().dim_in_pixel();
    let px_per_unit = (
        w.max(1) as f64 / (xr.1 - xr.0),
        h.max(1) as f64 / (yr.1 - yr.0),
    );

    if panel.x_axis.visible || panel.y_axis.visible {
        let (xs, ys) = (xr.1 - xr.0, yr.1 - yr.0);
        let (xd, yd) = (decimals(xs), decimals(ys));
        let (xlog, ylog) = (panel.x_axis.log10, panel.y_axis.log10);
        let xf = move |v: &f64| {
            if xlog {
                log_tick_label(*v)
            } else {
                tick_label(*v, xd, xs)
            }
        };
        let yf = move |v: &f64| {
            if ylog {
                log_tick_label(*v)
            } else {
                tick_label(*v, yd, ys)
            }
        };
        // One label per decade on logarithmic axes (at most 12).
        let labels = |log: bool, span: f64| {
            if log {
                (span.round() as usize + 1).clamp(2, 12)
            } else {
                8
            }
        };
        let (xn, yn) = (labels(xlog, xs), labels(ylog, ys));
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(panel.x_axis.label.as_str())
            .y_desc(panel.y_axis.label.as_str())
            .axis_desc_style(font(style::AXIS_TITLE_PX))
            .label_style(font(style::TICK_PX))
            .x_labels(xn)
            .y_labels(yn)
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .bold_line_style(rgb(style::LIGHT_GREY))
            .light_line_style(TRANSPARENT)
            .axis_style(BLACK.stroke_width(1));
        if !panel.x_axis.visible {
            mesh.disable_x_axis().disable_x_mesh();
        }
        if !panel.y_axis.visible {
            mesh.disable_y_axis().disable_y_mesh();
        }
        mesh.draw().map_err(e2s)?;
    }

    let mut labelled = false;
    for s in &panel.series {
        labelled |= draw_series(&mut chart, s).map_err(e2s)?;
    }
    for shape in &panel.shapes {
        draw_shape(&mut chart, shape, px_per_unit).map_err(e2s)?;
    }
    let position = match panel.legend {
        LegendPosition::None => None,
        LegendPosition::UpperLeft => Some(SeriesLabelPosition::UpperLeft),
        LegendPosition::UpperRight => Some(SeriesLabelPosition::UpperRight),
        LegendPosition::LowerLeft => Some(SeriesLabelPosition::LowerLeft),
        LegendPosition::LowerRight => Some(SeriesLabelPosition::LowerRight),
    };
    if let (true, Some(position)) = (labelled, position) {
        chart
            .configure_series_labels()
            .position(position)
            .legend_area_size(48)
            .margin(12)
            .label_font(font(style::LEGEND_PX))
            .background_style(WHITE.mix(0.92))
            .border_style(BLACK.stroke_width(1))
            .draw()
            .map_err(e2s)?;
    }
    Ok(())
}

/// The pieces of a legend glyph: 36 px of the series' line pattern with its marker in the
/// middle. Always five dash segments (unused ones transparent) so the glyph has one type.
#[derive(Clone)]
struct Glyph {
    segments: [(Vec<(i32, i32)>, ShapeStyle); 5],
    fill: (Vec<(i32, i32)>, ShapeStyle),
    outline: (Vec<(i32, i32)>, ShapeStyle),
}

fn glyph(st: SeriesStyle) -> Glyph {
    const LEN: i32 = 36;
    let mut spans: Vec<(i32, i32)> = Vec::new();
    match st.dash {
        Some(Dash::Solid) => spans.push((0, LEN)),
        Some(dash) => {
            let (on, off) = dash.pattern_px().unwrap_or((LEN as u32, 0));
            let mut s = 0;
            while s < LEN && spans.len() < 5 {
                spans.push((s, (s + on as i32).min(LEN)));
                s += (on + off) as i32;
            }
        }
        None => {}
    }
    let line = rgb(st.colour).stroke_width(st.width_px);
    let none = TRANSPARENT.stroke_width(0);
    let seg = |i: usize| match spans.get(i) {
        Some(&(a, b)) => (vec![(a, 0), (b, 0)], line),
        None => (vec![(0, 0), (0, 0)], none),
    };
    let (fill, outline) = match st.marker {
        Some(m) => {
            let (mut f, mut o) = marker_paths(m, style::MARKER_PX as i32);
            for p in f.iter_mut().chain(o.iter_mut()) {
                p.0 += LEN / 2;
            }
            let fs = match m {
                Marker::HollowCircle => WHITE.filled(),
                _ => rgb(st.colour).filled(),
            };
            ((f, fs), (o, rgb(st.colour).stroke_width(2)))
        }
        None => (
            (vec![(0, 0)], TRANSPARENT.filled()),
            (vec![(0, 0), (0, 0)], none),
        ),
    };
    Glyph {
        segments: [seg(0), seg(1), seg(2), seg(3), seg(4)],
        fill,
        outline,
    }
}

/// Builds the legend element of a [`Glyph`] at pixel `(x, y)`.
macro_rules! glyph_element {
    ($g:expr, $x:expr, $y:expr) => {{
        let g = $g.clone();
        let [s0, s1, s2, s3, s4] = g.segments;
        EmptyElement::at(($x, $y))
            + PathElement::new(s0.0, s0.1)
            + PathElement::new(s1.0, s1.1)
            + PathElement::new(s2.0, s2.1)
            + PathElement::new(s3.0, s3.1)
            + PathElement::new(s4.0, s4.1)
            + Polygon::new(g.fill.0, g.fill.1)
            + PathElement::new(g.outline.0, g.outline.1)
    }};
}

type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Draws one series; returns whether it went into the legend.
fn draw_series<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    s: &Series,
) -> Result<bool, DrawingAreaErrorKind<DB::ErrorType>> {
    let st = s.style;
    let colour = rgb(st.colour);
    let pts: Vec<(f64, f64)> = s
        .x_data
        .iter()
        .copied()
        .zip(s.y_data.iter().copied())
        .collect();
    let g = glyph(st);
    let labelled = s.label.is_some() && (st.dash.is_some() || st.marker.is_some());
    // Markers first, labelled only when there is no line to carry the label.
    if let Some(marker) = st.marker {
        let (fill, outline) = marker_paths(marker, style::MARKER_PX as i32);
        let fill_style = match marker {
            Marker::HollowCircle => WHITE.filled(),
            _ => colour.filled(),
        };
        chart.draw_series(
            pts.iter()
                .map(|&p| EmptyElement::at(p) + Polygon::new(fill.clone(), fill_style)),
        )?;
        let anno = chart.draw_series(pts.iter().map(|&p| {
            EmptyElement::at(p) + PathElement::new(outline.clone(), colour.stroke_width(2))
        }))?;
        if st.dash.is_none() {
            if let Some(label) = &s.label {
                let g = g.clone();
                anno.label(label.as_str())
                    .legend(move |(x, y)| glyph_element!(g, x, y));
            }
        }
    }
    let line = colour.stroke_width(st.width_px);
    let anno = match st.dash {
        Some(Dash::Solid) => Some(chart.draw_series(LineSeries::new(pts, line))?),
        Some(dash) => {
            let (on, off) = dash.pattern_px().unwrap_or((10, 0));
            Some(chart.draw_series(DashedLineSeries::new(pts, on as i32, off as i32, line))?)
        }
        None => None,
    };
    if let (Some(anno), Some(label)) = (anno, &s.label) {
        anno.label(label.as_str())
            .legend(move |(x, y)| glyph_element!(g, x, y));
    }
    Ok(labelled)
}

/// Filled polygon and closed outline of a marker, in pixel offsets.
/// Pixel offsets of a path.
type PixelPath = Vec<(i32, i32)>;

fn marker_paths(marker: Marker, r: i32) -> (PixelPath, PixelPath) {
    let polar = |n: usize, r: f64, phase: f64| -> Vec<(i32, i32)> {
        (0..n)
            .map(|k| {
                let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
                ((r * a.cos()).round() as i32, (-r * a.sin()).round() as i32)
            })
            .collect()
    };
    let rf = r as f64;
    let v = match marker {
        Marker::Circle | Marker::HollowCircle => polar(16, rf, 0.0),
        Marker::Triangle => polar(3, rf * 1.3, std::f64::consts::FRAC_PI_2),
        Marker::Square => polar(4, rf * 1.2, std::f64::consts::FRAC_PI_4),
        Marker::Diamond => polar(4, rf * 1.3, 0.0),
    };
    let mut outline = v.clone();
    outline.push(v[0]);
    (v, outline)
}

fn arrowhead_vertices(dir_px: (f64, f64), size: f64) -> Vec<(i32, i32)> {
    let n = (dir_px.0 * dir_px.0 + dir_px.1 * dir_px.1)
        .sqrt()
        .max(1e-300);
    let (ux, uy) = (dir_px.0 / n, dir_px.1 / n);
    let (nx, ny) = (-uy, ux);
    let back = (-size * ux, -size * uy);
    let half = 0.45 * size;
    vec![
        (0, 0),
        (
            (back.0 + half * nx).round() as i32,
            (back.1 + half * ny).round() as i32,
        ),
        ((0.7 * back.0).round() as i32, (0.7 * back.1).round() as i32),
        (
            (back.0 - half * nx).round() as i32,
            (back.1 - half * ny).round() as i32,
        ),
    ]
}

fn draw_shape<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    shape: &Shape,
    px_per_unit: (f64, f64),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    // Data direction to pixel direction (pixel y grows downwards).
    let to_px = |d: (f64, f64)| (d.0 * px_per_unit.0, -d.1 * px_per_unit.1);
    match shape {
        Shape::Arrow {
            from,
            to,
            colour,
            width_px,
        } => {
            let c = rgb(*colour);
            chart.draw_series(std::iter::once(PathElement::new(
                vec![*from, *to],
                c.stroke_width(*width_px),
            )))?;
            let dir = to_px((to.0 - from.0, to.1 - from.1));
            let size = 10.0 + 2.0 * *width_px as f64;
            chart.draw_series(std::iter::once(
                EmptyElement::at(*to) + Polygon::new(arrowhead_vertices(dir, size), c.filled()),
            ))?;
        }
        Shape::Arrowhead {
            at,
            direction,
            colour,
            size_px,
        } => {
            let dir = to_px(*direction);
            chart.draw_series(std::iter::once(
                EmptyElement::at(*at)
                    + Polygon::new(
                        arrowhead_vertices(dir, *size_px as f64),
                        rgb(*colour).filled(),
                    ),
            ))?;
        }
        Shape::Text {
            text,
            at,
            offset_px,
            anchor,
            size_px,
            colour,
        } => {
            let h = match anchor {
                Anchor::Left => HPos::Left,
                Anchor::Centre => HPos::Center,
                Anchor::Right => HPos::Right,
            };
            let c = rgb(*colour);
            let st = font(*size_px).color(&c).pos(Pos::new(h, VPos::Center));
            chart.draw_series(std::iter::once(
                EmptyElement::at(*at) + Text::new(text.clone(), *offset_px, st),
            ))?;
        }
        Shape::Rectangle {
            corner_a,
            corner_b,
            fill,
            outline,
        } => {
            if let Some(f) = fill {
                chart.draw_series(std::iter::once(Rectangle::new(
                    [*corner_a, *corner_b],
                    rgb(*f).filled(),
                )))?;
            }
            chart.draw_series(std::iter::once(Rectangle::new(
                [*corner_a, *corner_b],
                rgb(*outline).stroke_width(2),
            )))?;
        }
        Shape::Polyline {
            points,
            colour,
            dash,
            width_px,
        } => {
            let line = rgb(*colour).stroke_width(*width_px);
            match dash.pattern_px() {
                None => {
                    chart.draw_series(LineSeries::new(points.clone(), line))?;
                }
                Some((on, off)) => {
                    chart.draw_series(DashedLineSeries::new(
                        points.clone(),
                        on as i32,
                        off as i32,
                        line,
                    ))?;
                }
            }
        }
        Shape::Dot {
            at,
            radius_px,
            colour,
            filled,
        } => {
            let c = rgb(*colour);
            let st = if *filled {
                c.filled()
            } else {
                c.stroke_width(2)
            };
            chart.draw_series(std::iter::once(Circle::new(*at, *radius_px as i32, st)))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_decimals_follow_the_span() {
        assert_eq!(decimals(1000.0), 0);
        assert_eq!(decimals(0.2), 2);
        assert_eq!(decimals(10.0), 0);
        assert_eq!(decimals(0.02), 3);
        assert_eq!(tick_label(-1e-17, 2, 1.0), "0.00");
    }

    #[test]
    fn log_ticks_are_decades() {
        assert_eq!(log_tick_label(0.0), "1");
        assert_eq!(log_tick_label(2.0), "100");
        assert_eq!(log_tick_label(-10.0), "10⁻¹⁰");
        assert_eq!(log_tick_label(5.0), "10⁵");
        assert_eq!(log_tick_label(0.5), "3.162");
    }

    #[test]
    fn formats_parse() {
        assert_eq!(Format::parse("SVG").unwrap(), Format::Svg);
        assert!(matches!(
            Format::parse("jpg"),
            Err(PlotError::UnknownFormat { .. })
        ));
    }
}
