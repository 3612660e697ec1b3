//! Chapter 2 and 3 figures: the hinged two-bar example with its floating frames (Fig. 2.1
//! style) and the free-free modes of section 3.3 (Fig. 3.2 style), computed with
//! `gyrobeam-frames` and laid out from its plain data types.

use gyrobeam_frames::figure::{HingeFigure, ModeShapeFigure};
use gyrobeam_frames::hinge::HingeExample;
use gyrobeam_plot::style::{Dash, Marker, BLACK, GREY, PALETTE};
use gyrobeam_plot::{Anchor, Axis, LegendPosition, Panel, Series, SeriesStyle, Shape, Table};

use crate::error::{self, FiguresError};
use crate::layout::{num, single_panel, BuiltFigure};

/// Markers at the tips of the frame axes of Fig. 2.1, one per frame.
const FRAME_MARKERS: [Marker; 5] = [
    Marker::Circle,
    Marker::Square,
    Marker::Triangle,
    Marker::Diamond,
    Marker::HollowCircle,
];

/// Hinge angle of the Fig. 2.1-style drawing \[rad\].
pub const HINGE_FIGURE_ALPHA_RAD: f64 = 1.0;

/// Thesis Fig. 2.1 (style): the unit hinge example at [`HINGE_FIGURE_ALPHA_RAD`] with the
/// $\hat f_1$ axis of each floating frame; `thesis` names the printed figure.
pub fn fig2_1(name: &str, thesis: &str) -> Result<BuiltFigure, FiguresError> {
    let ex = HingeExample::unit();
    let alpha = HINGE_FIGURE_ALPHA_RAD;
    let h = gyrobeam_frames::frame_history(&ex.body(), &ex.path(alpha), &ex.body_two(), &[alpha])
        .map_err(error::frames(name))?;
    let mut built = hinge_frames_figure(
        name,
        &format!("{thesis} (style): floating frames of the hinged two-bar body, α = {alpha} rad"),
        &ex.figure(&h, 0).map_err(error::frames(name))?,
    );
    note_hinge_offset(&mut built);
    Ok(built)
}

/// Thesis Fig. 3.2 (style): the free-free modes of the section 3.3 example.
pub fn fig3_2(name: &str, thesis: &str) -> Result<BuiltFigure, FiguresError> {
    let ex = HingeExample::unit();
    let modes = ex.free_free_modes(1.0).map_err(error::frames(name))?;
    let mut built = mode_shape_constraint_figure(
        name,
        &format!("{thesis} (style): free-free modes of the section 3.3 example"),
        &ex.mode_shape_figure(&modes, 41),
    );
    note_hinge_offset(&mut built);
    Ok(built)
}

/// The note on the hinge examples' departure from the printed value.
fn note_hinge_offset(built: &mut BuiltFigure) {
    if let Some(panel) = built.figure.panels.first_mut() {
        panel.series.push(Series {
            label: Some("hinge offset from the centre of mass κ = 0.2071 l".into()),
            x_data: vec![],
            y_data: vec![],
            style: NOTE_STYLE,
        });
        panel.series.push(Series {
            label: Some("(corrected: the thesis' eq. 2.25 prints l/4)".into()),
            x_data: vec![],
            y_data: vec![],
            style: NOTE_STYLE,
        });
    }
}

/// A legend line of note text (no line, no marker).
const NOTE_STYLE: SeriesStyle = SeriesStyle {
    colour: BLACK,
    dash: None,
    width_px: 1,
    marker: None,
};

fn label(name: &str) -> &'static str {
    match name {
        "tisserand" => "Tisserand",
        "buckens" => "Buckens (first-order Tisserand)",
        "principal_axis" => "principal axis",
        "rigid_body_mode" => "rigid-body mode",
        "locally_attached" => "locally attached (body 2)",
        _ => "frame",
    }
}

/// The two hinged bars deformed by $\alpha$, the centre of mass, and the $\hat f_1$ axis of
/// every floating frame (angle $\beta$ from the body-two axes), with the angles in the legend.
pub fn hinge_frames_figure(name: &str, title: &str, d: &HingeFigure) -> BuiltFigure {
    let mut shapes = vec![
        Shape::Polyline {
            points: d.body_one_m.iter().map(|p| (p[0], p[1])).collect(),
            colour: BLACK,
            dash: Dash::Solid,
            width_px: 6,
        },
        Shape::Polyline {
            points: d.body_two_m.iter().map(|p| (p[0], p[1])).collect(),
            colour: BLACK,
            dash: Dash::Solid,
            width_px: 9,
        },
        Shape::Text {
            text: "body 1 (m per length, length l)".into(),
            at: (d.body_one_m[1][0], d.body_one_m[1][1]),
            offset_px: (-16, 0),
            anchor: Anchor::Right,
            size_px: 15,
            colour: BLACK,
        },
        Shape::Text {
            text: "body 2 (2m per length, l/√2)".into(),
            at: (d.body_two_m[1][0], d.body_two_m[1][1]),
            offset_px: (0, 22),
            anchor: Anchor::Left,
            size_px: 15,
            colour: BLACK,
        },
        Shape::Text {
            text: format!("hinge, α = {:.2} rad", d.alpha_rad),
            at: (0.0, 0.0),
            offset_px: (8, 20),
            anchor: Anchor::Left,
            size_px: 15,
            colour: BLACK,
        },
    ];
    let mut series = Vec::new();
    let mut table = Table::new(&[
        "frame",
        "beta_rad",
        "origin_x_m",
        "origin_y_m",
        "f1_x",
        "f1_y",
    ]);
    let axis_len = 0.55;
    for (k, f) in d.frames.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        let (ox, oy) = (f.origin_m[0], f.origin_m[1]);
        // Solid lines (dashes mean backward whirl elsewhere); a marker at the tip of each
        // axis tells the frames apart where their lines nearly coincide.
        series.push(Series {
            label: Some(format!("{}: β = {:.4} rad", label(f.name), f.beta_rad)),
            x_data: vec![ox, ox + axis_len * f.f1[0]],
            y_data: vec![oy, oy + axis_len * f.f1[1]],
            style: SeriesStyle {
                marker: Some(FRAME_MARKERS[k % FRAME_MARKERS.len()]),
                ..SeriesStyle::line(colour, Dash::Solid)
            },
        });
        table.push(vec![
            f.name.to_string(),
            num(f.beta_rad),
            num(ox),
            num(oy),
            num(f.f1[0]),
            num(f.f1[1]),
        ]);
    }
    series.push(Series {
        label: Some("centre of mass".into()),
        x_data: vec![d.centre_of_mass_m[0]],
        y_data: vec![d.centre_of_mass_m[1]],
        style: SeriesStyle::markers(GREY, Marker::Square),
    });
    shapes.push(Shape::Arrow {
        from: (-0.75, -0.3),
        to: (-0.45, -0.3),
        colour: GREY,
        width_px: 2,
    });
    shapes.push(Shape::Text {
        text: "b1 (body-two axes)".into(),
        at: (-0.45, -0.3),
        offset_px: (6, 0),
        anchor: Anchor::Left,
        size_px: 14,
        colour: GREY,
    });
    // The four nearly coincident axes magnified near their tips (the outer 15 %).
    let mut zoom = Vec::new();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (k, f) in d.frames.iter().enumerate() {
        if f.name == "locally_attached" {
            continue;
        }
        let (ox, oy) = (f.origin_m[0], f.origin_m[1]);
        let at = |t: f64| (ox + t * axis_len * f.f1[0], oy + t * axis_len * f.f1[1]);
        let (a, b) = (at(0.85), at(1.0));
        for p in [a, b] {
            x0 = x0.min(p.0);
            x1 = x1.max(p.0);
            y0 = y0.min(p.1);
            y1 = y1.max(p.1);
        }
        zoom.push(Series {
            label: None,
            x_data: vec![a.0, b.0],
            y_data: vec![a.1, b.1],
            style: SeriesStyle {
                marker: Some(FRAME_MARKERS[k % FRAME_MARKERS.len()]),
                ..SeriesStyle::line(PALETTE[k % PALETTE.len()], Dash::Solid)
            },
        });
    }
    if !zoom.is_empty() {
        let pad = 0.15 * (x1 - x0).max(y1 - y0);
        shapes.push(Shape::Inset {
            panel: Box::new(Panel {
                title: "near the tips, magnified".into(),
                x_axis: Axis::fixed("x [l]", x0 - pad, x1 + pad),
                y_axis: Axis::fixed("y [l]", y0 - pad, y1 + pad),
                series: zoom,
                shapes: vec![],
                equal_aspect: true,
                legend: LegendPosition::None,
            }),
            corner_a: (-1.02, 0.05),
            corner_b: (-0.28, 0.56),
        });
    }
    let panel = Panel {
        title: String::new(),
        x_axis: Axis::auto("x [l]"),
        y_axis: Axis::auto("y [l]"),
        series,
        shapes,
        equal_aspect: true,
        legend: LegendPosition::UpperLeft,
    };
    single_panel(name, title, (1100, 900), panel, table)
}

/// The three free-free modes of the hinge example (section 3.3, eqs. 3.24-3.29): rigid
/// translation, rigid rotation $\phi^0 = x/l$ and the deformational mode $\phi^1$.
pub fn mode_shape_constraint_figure(name: &str, title: &str, d: &ModeShapeFigure) -> BuiltFigure {
    let rows = [
        ("translation", &d.translation, Marker::Square),
        ("rigid rotation φ⁰ = x/l", &d.rotation, Marker::Triangle),
        (
            "deformational mode φ¹ (α = 1)",
            &d.deformational,
            Marker::Circle,
        ),
    ];
    // Solid lines told apart by colour and by a marker at every tenth station.
    let mut series: Vec<Series> = rows
        .iter()
        .enumerate()
        .map(|(k, (_, y, _))| Series {
            label: None,
            x_data: d.x_m.clone(),
            y_data: (*y).clone(),
            style: SeriesStyle::line(PALETTE[k], Dash::Solid),
        })
        .collect();
    let stride = (d.x_m.len() / 10).max(1);
    for (k, (lab, y, marker)) in rows.iter().enumerate() {
        series.push(Series {
            label: Some((*lab).into()),
            x_data: d.x_m.iter().step_by(stride).copied().collect(),
            y_data: y.iter().step_by(stride).copied().collect(),
            style: SeriesStyle {
                marker: Some(*marker),
                ..SeriesStyle::line(PALETTE[k], Dash::Solid)
            },
        });
    }
    let mut table = Table::new(&["x_m", "translation", "rotation", "deformational"]);
    for i in 0..d.x_m.len() {
        table.push(vec![
            num(d.x_m[i]),
            num(d.translation[i]),
            num(d.rotation[i]),
            num(d.deformational[i]),
        ]);
    }
    let panel = Panel {
        title: String::new(),
        x_axis: Axis::auto("position along the bars x [l] (hinge at 0)"),
        y_axis: Axis::auto("transverse mode shape φ(x) [l]"),
        series,
        shapes: vec![Shape::Polyline {
            points: vec![
                (*d.x_m.first().unwrap_or(&0.0), 0.0),
                (*d.x_m.last().unwrap_or(&0.0), 0.0),
            ],
            colour: GREY,
            dash: Dash::Solid,
            width_px: 1,
        }],
        equal_aspect: false,
        legend: LegendPosition::UpperLeft,
    };
    single_panel(name, title, (1100, 700), panel, table)
}
