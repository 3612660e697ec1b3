//! Mode shapes of a structure as orthographic projections: three views (x-z, x-y, y-z) of
//! the undeformed frame (thin grey) and the deformed one, several modes per figure.

use gyrobeam_plot::style::{Dash, Marker, BLACK, GREY};
use gyrobeam_plot::{Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape, Table};
use gyrobeam_structure::{Complex64, StructureAnalysis};
use nalgebra::{DVector, Vector3};

use crate::error::FiguresError;
use crate::layout::{mode_colour, num, sci, BuiltFigure};
use crate::structure_data::{StructureFigureData, STRUCTURE_SHAPE_MODES};

/// Points drawn inside each element (Hermite interpolation).
const SUBDIVISIONS: usize = 6;
/// Largest drawn displacement as a fraction of the structure's largest extent.
const DEFORMATION_FRACTION: f64 = 0.15;
/// The three orthographic views: name, horizontal and vertical global axis.
const VIEWS: [(&str, usize, usize); 3] = [("x-z", 0, 2), ("x-y", 0, 1), ("y-z", 1, 2)];
const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

/// One member drawn: the deformed and the undeformed polyline.
pub(crate) type MemberLine = (Vec<Vector3<f64>>, Vec<Vector3<f64>>);

/// The real displacement and rotation of every mesh point of a complex shape at the phase
/// where the displacements are largest (least squares over the points).
pub(crate) fn real_motion(
    a: &StructureAnalysis,
    full: &DVector<Complex64>,
) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
    let n = a.system.points.len();
    let u: Vec<[Complex64; 3]> = (0..n).map(|i| a.point_displacement(full, i)).collect();
    let r: Vec<[Complex64; 3]> = (0..n).map(|i| a.node_rotation(full, i)).collect();
    let (mut aa, mut bb, mut cc) = (0.0, 0.0, 0.0);
    for v in u.iter().flatten() {
        aa += v.re * v.re;
        bb += v.im * v.im;
        cc += v.re * v.im;
    }
    // |Re(u e^{iφ})|² = (A+B)/2 + (A-B)/2 cos 2φ - C sin 2φ, largest at 2φ = atan2(-C, (A-B)/2).
    let phi = 0.5 * (-cc).atan2(0.5 * (aa - bb));
    let rot = Complex64::from_polar(1.0, phi);
    let re = |v: &[Complex64; 3]| Vector3::new((v[0] * rot).re, (v[1] * rot).re, (v[2] * rot).re);
    (u.iter().map(re).collect(), r.iter().map(re).collect())
}

/// The deformed (scaled by `scale`) and undeformed polylines of every member, element by
/// element joined where they chain: axial motion linear, transverse motion the cubic
/// Hermite interpolant of the end displacements and slopes $\theta \times e$.
pub(crate) fn member_lines(
    a: &StructureAnalysis,
    u: &[Vector3<f64>],
    r: &[Vector3<f64>],
    scale: f64,
) -> Vec<MemberLine> {
    let pos = |i: usize| Vector3::from(a.system.points[i].position_m);
    let mut lines: Vec<MemberLine> = Vec::new();
    let mut last: Option<(usize, usize)> = None; // (beam, end point) of the previous element
    for el in &a.system.elements {
        let [pa, pb] = el.points;
        let (xa, xb) = (pos(pa), pos(pb));
        let l = el.length_m;
        let e = (xb - xa) / l;
        let (ua, ub) = (u[pa], u[pb]);
        let (ta, tb) = (ua - e * ua.dot(&e), ub - e * ub.dot(&e));
        let (sa, sb) = (r[pa].cross(&e), r[pb].cross(&e));
        let mut def = Vec::with_capacity(SUBDIVISIONS + 1);
        let mut und = Vec::with_capacity(SUBDIVISIONS + 1);
        for i in 0..=SUBDIVISIONS {
            let s = i as f64 / SUBDIVISIONS as f64;
            let (s2, s3) = (s * s, s * s * s);
            let h1 = 1.0 - 3.0 * s2 + 2.0 * s3;
            let h2 = l * (s - 2.0 * s2 + s3);
            let h3 = 3.0 * s2 - 2.0 * s3;
            let h4 = l * (s3 - s2);
            let axial = e * ((1.0 - s) * ua.dot(&e) + s * ub.dot(&e));
            let w = axial + ta * h1 + sa * h2 + tb * h3 + sb * h4;
            let x = xa + (xb - xa) * s;
            und.push(x);
            def.push(x + w * scale);
        }
        match (last, lines.last_mut()) {
            (Some((beam, end)), Some(line)) if beam == el.beam && end == pa => {
                line.0.extend(def.into_iter().skip(1));
                line.1.extend(und.into_iter().skip(1));
            }
            _ => lines.push((def, und)),
        }
        last = Some((el.beam, pb));
    }
    lines
}

/// Centre and half-width of a cube holding every point, 10 % margin.
fn bounding_cube<'a>(points: impl Iterator<Item = &'a Vector3<f64>>) -> (Vector3<f64>, f64) {
    let mut lo = Vector3::repeat(f64::INFINITY);
    let mut hi = Vector3::repeat(f64::NEG_INFINITY);
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    if !lo.iter().all(|v| v.is_finite()) {
        return (Vector3::zeros(), 1.0);
    }
    let half = 0.5 * (hi - lo).max();
    (0.5 * (lo + hi), 1.1 * half.max(1e-9))
}

/// The structure's largest extent \[m\] (at least a tiny length).
pub(crate) fn structure_size(a: &StructureAnalysis) -> f64 {
    let pts: Vec<Vector3<f64>> = a
        .system
        .points
        .iter()
        .map(|p| Vector3::from(p.position_m))
        .collect();
    2.0 * bounding_cube(pts.iter()).1 / 1.1
}

/// The mode-shape figure.
pub fn mode_shapes(
    name: &str,
    data: &mut StructureFigureData,
) -> Result<BuiltFigure, FiguresError> {
    let spin = data.spin_of_shapes();
    let label = data.label().to_string();
    let s = data.shapes(name)?.clone();
    let chosen: Vec<usize> = (0..s.omega_rad_s.len())
        .filter(|&k| k >= s.zero_listed && s.omega_rad_s[k] > 0.0)
        .take(STRUCTURE_SHAPE_MODES)
        .collect();
    if chosen.is_empty() {
        return Err(FiguresError::Data {
            figure: name.into(),
            message: "no nonzero-frequency mode to draw".into(),
        });
    }
    let mut colours = Vec::new();
    for &k in &chosen {
        colours.push(data.colour_index(name, k)?);
    }
    let a = data.analysis(name)?;
    let size = structure_size(a);
    let rotor_nodes: Vec<usize> = a.spinner_axes().iter().map(|(n, _)| *n).collect();
    let body_nodes: Vec<usize> = a.model.rigid_bodies().iter().map(|b| b.node).collect();
    let mut table = Table::new(&[
        "mode",
        "frequency_hz",
        "point",
        "x_m",
        "y_m",
        "z_m",
        "ux_m",
        "uy_m",
        "uz_m",
        "drawn_scale",
    ]);
    let mut rows = Vec::new();
    for (row, &k) in chosen.iter().enumerate() {
        let full = a.full_shape(&s.shapes[k]);
        let (u, r) = real_motion(a, &full);
        let umax = u.iter().fold(0.0f64, |m, v| m.max(v.norm()));
        let scale = if umax > 0.0 {
            DEFORMATION_FRACTION * size / umax
        } else {
            1.0
        };
        let lines = member_lines(a, &u, &r, scale);
        let f_hz = s.omega_rad_s[k] / std::f64::consts::TAU;
        for (i, p) in a.system.points.iter().enumerate() {
            let x = p.position_m;
            table.push(vec![
                (k + 1).to_string(),
                sci(f_hz),
                i.to_string(),
                num(x[0]),
                num(x[1]),
                num(x[2]),
                sci(u[i][0]),
                sci(u[i][1]),
                sci(u[i][2]),
                sci(scale),
            ]);
        }
        rows.push((k, f_hz, colours[row], lines, scale));
    }
    // One cube for every view and mode: the same scale everywhere.
    let (centre, half) = bounding_cube(
        rows.iter()
            .flat_map(|r| r.3.iter())
            .flat_map(|(d, und)| d.iter().chain(und.iter())),
    );
    let mut panels = Vec::new();
    for (k, f_hz, colour_id, lines, scale) in &rows {
        let full = a.full_shape(&s.shapes[*k]);
        let (u, _) = real_motion(a, &full);
        for (vi, (view, h, v)) in VIEWS.iter().enumerate() {
            let mut series = Vec::new();
            let mut shapes = Vec::new();
            for (def, und) in lines {
                shapes.push(Shape::Polyline {
                    points: und.iter().map(|p| (p[*h], p[*v])).collect(),
                    colour: GREY,
                    dash: Dash::Solid,
                    width_px: 1,
                });
                series.push(Series {
                    label: None,
                    x_data: def.iter().map(|p| p[*h]).collect(),
                    y_data: def.iter().map(|p| p[*v]).collect(),
                    style: SeriesStyle::line(mode_colour(colour_id + 1), Dash::Solid),
                });
            }
            let at = |n: usize| {
                let p = Vector3::from(a.system.points[n].position_m) + u[n] * *scale;
                (p[*h], p[*v])
            };
            for &n in &body_nodes {
                shapes.push(Shape::Dot {
                    at: at(n),
                    radius_px: 8,
                    colour: BLACK,
                    filled: false,
                });
            }
            for &n in &rotor_nodes {
                shapes.push(Shape::Dot {
                    at: at(n),
                    radius_px: 5,
                    colour: BLACK,
                    filled: true,
                });
            }
            let title = if vi == 0 {
                format!("mode {}, {f_hz:.3} Hz: {view}", k + 1)
            } else {
                format!("{view} view")
            };
            let range = |i: usize| (centre[i] - half, centre[i] + half);
            let (h0, h1) = range(*h);
            let (v0, v1) = range(*v);
            panels.push(Panel {
                title,
                x_axis: Axis::fixed(format!("{} [m]", AXIS_NAMES[*h]), h0, h1),
                y_axis: Axis::fixed(format!("{} [m]", AXIS_NAMES[*v]), v0, v1),
                series,
                shapes,
                equal_aspect: true,
                legend: LegendPosition::None,
            });
        }
    }
    // A legend of the drawing code in the first panel.
    if let Some(p) = panels.first_mut() {
        p.series.push(Series {
            label: Some("undeformed".into()),
            x_data: vec![],
            y_data: vec![],
            style: SeriesStyle {
                colour: GREY,
                dash: Some(Dash::Solid),
                width_px: 1,
                marker: None,
            },
        });
        p.series.push(Series {
            label: Some("rotor or CMG".into()),
            x_data: vec![],
            y_data: vec![],
            style: SeriesStyle::markers(BLACK, Marker::Circle),
        });
        if !body_nodes.is_empty() {
            p.series.push(Series {
                label: Some("rigid body".into()),
                x_data: vec![],
                y_data: vec![],
                style: SeriesStyle::markers(BLACK, Marker::HollowCircle),
            });
        }
        p.legend = LegendPosition::UpperRight;
    }
    let n = rows.len() as u32;
    Ok(BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: format!(
                "Mode shapes of {label} at Ω = {spin:.0} rad/s (all rotors and CMGs): three orthographic views, largest displacement drawn as {:.0} % of the size",
                100.0 * DEFORMATION_FRACTION
            ),
            width_px: 1260,
            height_px: 70 + 400 * n,
            grid: (rows.len(), 3),
            panels,
        },
        table,
    })
}
