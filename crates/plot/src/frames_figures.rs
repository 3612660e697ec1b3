//! Chapter 2 and 3 figures: the hinged two-bar example with its floating frames (Fig. 2.1
//! style) and the free-free modes of section 3.3 (Fig. 3.2 style), laid out from the plain
//! data types of `gyrobeam-frames`.

use gyrobeam_frames::figure::{HingeFigure, ModeShapeFigure};

use crate::figure::{Anchor, Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape};
use crate::style::{Dash, Marker, BLACK, GREY, PALETTE};
use crate::thesis::BuiltFigure;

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
            at: (
                0.5 * (d.body_one_m[0][0] + d.body_one_m[1][0]),
                0.5 * (d.body_one_m[0][1] + d.body_one_m[1][1]),
            ),
            offset_px: (14, 0),
            anchor: Anchor::Left,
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
    let mut csv = String::from("frame,beta_rad,origin_x_m,origin_y_m,f1_x,f1_y\n");
    let axis_len = 0.55;
    for (k, f) in d.frames.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        let dash = if f.name == "locally_attached" {
            Dash::Dotted
        } else if k % 2 == 0 {
            Dash::Solid
        } else {
            Dash::Dashed
        };
        let (ox, oy) = (f.origin_m[0], f.origin_m[1]);
        series.push(Series {
            label: Some(format!("{}: β = {:.4} rad", label(f.name), f.beta_rad)),
            x_data: vec![ox, ox + axis_len * f.f1[0]],
            y_data: vec![oy, oy + axis_len * f.f1[1]],
            style: SeriesStyle::line(colour, dash),
        });
        csv.push_str(&format!(
            "{},{},{},{},{},{}\n",
            f.name, f.beta_rad, ox, oy, f.f1[0], f.f1[1]
        ));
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
    let panel = Panel {
        title: String::new(),
        x_axis: Axis::auto("x [l]"),
        y_axis: Axis::auto("y [l]"),
        series,
        shapes,
        equal_aspect: true,
        legend: LegendPosition::UpperLeft,
    };
    single_panel(name, title, (1100, 760), panel, csv)
}

/// The three free-free modes of the hinge example (section 3.3, eqs. 3.24-3.29): rigid
/// translation, rigid rotation $\phi^0 = x/l$ and the deformational mode $\phi^1$.
pub fn mode_shape_constraint_figure(name: &str, title: &str, d: &ModeShapeFigure) -> BuiltFigure {
    let rows = [
        ("translation", &d.translation, Dash::Dotted, Marker::Square),
        (
            "rigid rotation φ⁰ = x/l",
            &d.rotation,
            Dash::Dashed,
            Marker::Triangle,
        ),
        (
            "deformational mode φ¹ (α = 1)",
            &d.deformational,
            Dash::Solid,
            Marker::Circle,
        ),
    ];
    let series = rows
        .iter()
        .enumerate()
        .map(|(k, (lab, y, dash, _))| Series {
            label: Some((*lab).into()),
            x_data: d.x_m.clone(),
            y_data: (*y).clone(),
            style: SeriesStyle::line(PALETTE[k], *dash),
        })
        .collect();
    let mut csv = String::from("x_m,translation,rotation,deformational\n");
    for i in 0..d.x_m.len() {
        csv.push_str(&format!(
            "{},{},{},{}\n",
            d.x_m[i], d.translation[i], d.rotation[i], d.deformational[i]
        ));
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
    single_panel(name, title, (1100, 700), panel, csv)
}

fn single_panel(
    name: &str,
    title: &str,
    (width_px, height_px): (u32, u32),
    panel: Panel,
    csv: String,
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
        csv,
    }
}
