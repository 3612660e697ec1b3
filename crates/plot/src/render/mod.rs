//! Draws a [`Figure`](crate::Figure): plotters lays it out at ten times the nominal size,
//! the crate's own SVG backend writes it with sub-pixel coordinates and text as glyph
//! outlines, and the PNG is rasterised from that SVG.
//!
//! One private module per concern: the output formats and backends (SVG, PNG, files), the
//! checks, the panel layout, axes and ticks, series and markers, shapes, colour maps, text.

mod axes;
mod backend;
mod canvas;
mod chart;
mod format;
mod glyphs;
mod heatmap;
mod labels;
mod legend;
mod panel;
mod series;
mod shapes;
mod text;
mod validate;

pub use backend::{svg_to_png, to_png, to_svg, write_figure};
pub use format::Format;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::PlotError;
    use crate::figure::{Anchor, Axis, Series, SeriesStyle, Shape};
    use crate::figure::{Figure, LegendPosition, Panel};
    use crate::style;
    use crate::style::{Dash, Marker, BLACK};

    /// A synthetic two-panel figure using every kind of series and shape.
    fn synthetic() -> Figure {
        let x: Vec<f64> = (1..=20).map(f64::from).collect();
        let line = Panel {
            title: "linear".into(),
            x_axis: Axis::auto("x [m]"),
            y_axis: Axis::fixed("y [m]", -1.5, 1.5),
            series: vec![
                Series {
                    label: Some("sine".into()),
                    x_data: x.clone(),
                    y_data: x.iter().map(|v| (0.3 * v).sin()).collect(),
                    style: SeriesStyle::line(style::palette(0), Dash::Solid),
                },
                Series {
                    label: Some("cosine, dashed".into()),
                    x_data: x.clone(),
                    y_data: x.iter().map(|v| (0.3 * v).cos()).collect(),
                    style: SeriesStyle::line(style::palette(1), Dash::Dashed),
                },
                Series {
                    label: Some("samples".into()),
                    x_data: vec![2.0, 4.0],
                    y_data: vec![0.5, -0.5],
                    style: SeriesStyle::markers(BLACK, Marker::HollowCircle),
                },
            ],
            shapes: vec![
                Shape::Arrow {
                    from: (2.0, 1.0),
                    to: (6.0, 1.2),
                    colour: BLACK,
                    width_px: 2,
                },
                Shape::Text {
                    text: "a note".into(),
                    at: (10.0, 0.0),
                    offset_px: (4, -4),
                    anchor: Anchor::Centre,
                    size_px: 14,
                    colour: BLACK,
                },
                Shape::Rectangle {
                    corner_a: (12.0, -1.0),
                    corner_b: (14.0, -0.5),
                    fill: Some(style::palette(2)),
                    outline: BLACK,
                },
                Shape::Dot {
                    at: (16.0, 0.0),
                    radius_px: 5,
                    colour: BLACK,
                    filled: false,
                },
            ],
            equal_aspect: false,
            legend: LegendPosition::LowerLeft,
        };
        let log = Panel {
            title: "log-log".into(),
            x_axis: Axis::log("n"),
            y_axis: Axis::log("error"),
            series: vec![Series {
                label: Some("n^-2".into()),
                x_data: x.clone(),
                y_data: x.iter().map(|v| v.powi(-2)).collect(),
                style: SeriesStyle::markers(style::palette(3), Marker::Triangle),
            }],
            shapes: vec![],
            equal_aspect: false,
            legend: LegendPosition::UpperRight,
        };
        Figure {
            name: "synthetic".into(),
            title: "a synthetic figure".into(),
            width_px: 900,
            height_px: 500,
            grid: (1, 2),
            panels: vec![line, log],
        }
    }

    #[test]
    fn svg_and_png_carry_the_figure() {
        let f = synthetic();
        let svg = to_svg(&f).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let root = doc.root_element();
        assert_eq!(root.attribute("width"), Some("900"));
        assert_eq!(root.attribute("height"), Some("500"));
        assert_eq!(root.attribute("viewBox"), Some("0 0 900 500"));
        // Text is glyph outlines; each line carries its plain text as its aria-label.
        let texts: Vec<&str> = doc
            .descendants()
            .filter_map(|n| n.attribute("aria-label"))
            .collect();
        for want in [
            "a synthetic figure",
            "x [m]",
            "y [m]",
            "sine",
            "cosine, dashed",
            "samples",
            "a note",
            "n^-2",
            "error",
        ] {
            assert!(texts.iter().any(|t| t.contains(want)), "SVG lacks {want:?}");
        }
        // Log ticks are labelled by decade: the data span 1..20 and 1/400..1.
        assert!(
            texts.contains(&"10") && texts.contains(&"10⁻³"),
            "{texts:?}"
        );
        let png = to_png(&f).unwrap();
        let mut reader = png::Decoder::new(png.as_slice()).read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (900, 500));
        // Opaque: 8-bit RGB, no alpha channel.
        assert_eq!(info.color_type, png::ColorType::Rgb);
        buf.truncate(info.buffer_size());
        // Not blank: the curves and text leave dark pixels on the white background.
        let dark = buf.chunks(3).filter(|p| p.iter().all(|&c| c < 100)).count();
        assert!(dark > 1000, "{dark} dark pixels");
        // Anti-aliased: edges leave intermediate greys, not only the palette's colours.
        let mut levels = std::collections::BTreeSet::new();
        for p in buf.chunks(3) {
            levels.insert((p[0], p[1], p[2]));
        }
        assert!(levels.len() > 200, "{} distinct colours", levels.len());
    }

    #[test]
    fn invalid_data_is_refused_with_its_series() {
        let mut f = synthetic();
        f.panels[0].series[0].y_data.pop();
        assert!(matches!(
            to_svg(&f),
            Err(PlotError::SeriesLength { x_len: 20, y_len: 19, ref series, .. }) if series == "sine"
        ));
        let mut f = synthetic();
        f.panels[0].series[1].y_data[3] = f64::NAN;
        assert!(matches!(
            to_png(&f),
            Err(PlotError::NonFinite { index: 3, .. })
        ));
        let mut f = synthetic();
        f.panels[1].series[0].y_data[0] = 0.0;
        assert!(matches!(to_svg(&f), Err(PlotError::Layout { .. })));
        let mut f = synthetic();
        f.panels[0].y_axis.range = Some((1.0, -1.0));
        assert!(matches!(to_svg(&f), Err(PlotError::Layout { .. })));
        let mut f = synthetic();
        f.grid = (1, 1);
        assert!(matches!(to_svg(&f), Err(PlotError::Layout { .. })));
    }

    /// A 20 x 10 colour map on a logarithmic scale with its colour bar.
    fn heat() -> Figure {
        let x_edges: Vec<f64> = (0..=20).map(f64::from).collect();
        let y_edges: Vec<f64> = (0..=10).map(|j| f64::from(j) * 0.5).collect();
        let values = (0..20)
            .map(|i| {
                (0..10)
                    .map(|j| {
                        if j == 3 {
                            f64::NAN
                        } else {
                            10f64.powi(-(i + j) / 4)
                        }
                    })
                    .collect()
            })
            .collect();
        Figure {
            name: "heat".into(),
            title: "a colour map".into(),
            width_px: 700,
            height_px: 450,
            grid: (1, 1),
            panels: vec![Panel {
                title: String::new(),
                x_axis: Axis::auto("speed [rad/s]"),
                y_axis: Axis::auto("frequency [Hz]"),
                series: vec![],
                shapes: vec![Shape::HeatMap(Box::new(crate::HeatMap {
                    x_edges,
                    y_edges,
                    values,
                    range: (1e-6, 1.0),
                    log10: true,
                    colour_bar: "power [W]".into(),
                }))],
                equal_aspect: false,
                legend: LegendPosition::None,
            }],
        }
    }

    #[test]
    fn a_colour_map_has_its_cells_and_its_bar() {
        let svg = to_svg(&heat()).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let texts: Vec<&str> = doc
            .descendants()
            .filter_map(|n| n.attribute("aria-label"))
            .collect();
        // The bar's title and its decades 10^-6 .. 1.
        for want in ["power [W]", "10⁻⁶", "10⁻³", "1"] {
            assert!(texts.contains(&want), "{want:?} not in {texts:?}");
        }
        // The top of the scale (viridis yellow) and its bottom (dark purple) are drawn.
        assert!(svg.contains("#fde725") && svg.contains("#440154"));
        // Blank cells (NaN) leave the ground: fewer than 20 x 10 cells plus 128 slices.
        let rects = doc.descendants().filter(|n| n.has_tag_name("rect")).count();
        assert!(rects < 20 * 10 + 128 + 10, "{rects} rectangles");
        to_png(&heat()).unwrap();
        let mut f = heat();
        if let Shape::HeatMap(h) = &mut f.panels[0].shapes[0] {
            h.values[4].pop();
        }
        assert!(
            matches!(to_svg(&f), Err(PlotError::Layout { ref message, .. }) if message.contains("20 columns of 10"))
        );
        let mut f = heat();
        if let Shape::HeatMap(h) = &mut f.panels[0].shapes[0] {
            h.range = (0.0, 1.0);
        }
        assert!(matches!(to_svg(&f), Err(PlotError::Layout { .. })));
    }

    #[test]
    fn viridis_runs_from_purple_to_yellow() {
        assert_eq!(style::viridis(0.0), style::Colour::rgb(68, 1, 84));
        assert_eq!(style::viridis(0.5), style::Colour::rgb(33, 145, 140));
        assert_eq!(style::viridis(2.0), style::Colour::rgb(253, 231, 37));
    }
}
