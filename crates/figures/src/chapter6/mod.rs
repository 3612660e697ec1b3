//! Chapter 6 figures, finite elements: the frozen-rotor modes of the 15-body model (Figs.
//! 6.2-6.3), the section 6.3 experiment against the closed form (Figs. 6.4-6.9), computed
//! with `gyrobeam-fe` and laid out by [`layout`]; the drawing of the model (Fig. 6.1) in
//! [`lumped_model`].

pub mod layout;
pub mod lumped_model;

use gyrobeam_fe::experiment;

use crate::chapter5::{TipOverlay, TipPathData};
use crate::data::{FigureData, BODIES};
use crate::error::FiguresError;
use crate::layout::{BuiltFigure, BENDING, LUMPED_MARKER, RIGID, TORSION};
use layout::{
    beam_profiles_figure, body_modes_figure, fe_tip_path_figure, BeamProfile, BodyModeShape,
    BodyModesData, ProfilePoints,
};

/// Display units of the Chapter 6 experiment (its amplitudes are of order 1e-4 m, 1e-5 rad).
const MM: f64 = 1e3;
const MICRORAD: f64 = 1e6;

/// Thesis Figs. 6.2 (`bending`) and 6.3 (torsion): the first three nonzero-frequency
/// frozen-rotor modes of the [`BODIES`]-body model, mass-normalised; `thesis` names the
/// printed figure.
pub fn body_modes(
    name: &str,
    thesis: &str,
    fd: &mut FigureData,
    bending: bool,
) -> Result<BuiltFigure, FiguresError> {
    let model = fd.model();
    let (s, f) = fd.lumped(name)?;
    let (modes, map, label, what) = if bending {
        (
            &f.bending,
            &s.displacement_map,
            "u_{1} [kg^{−1/2}]",
            "in-plane bending",
        )
    } else {
        (&f.torsion, &s.twist_map, "ψ [kg^{−1/2} m^{−1}]", "torsion")
    };
    let hz = modes.elastic_frequencies_hz();
    let shapes = (0..3)
        .filter(|k| modes.rigid + k < modes.shapes.ncols())
        .map(|k| {
            let phi = modes.shapes.column(modes.rigid + k);
            BodyModeShape {
                number: k + 1,
                frequency_hz: hz[k],
                z_m: s.stations_m.clone(),
                values: (map * phi).iter().copied().collect(),
            }
        })
        .collect();
    Ok(body_modes_figure(
        name,
        &format!(
            "{thesis}: {what} mode shapes of the {BODIES}-body model (rotor frozen, mass-normalised)"
        ),
        &BodyModesData {
            value_label: label.into(),
            beam_length_m: model.beam().length_m,
            modes: shapes,
            colour: if bending { BENDING } else { TORSION },
        },
    ))
}

/// Thesis Figs. 6.4 (`n` = 4, the initial conditions) to 6.8 (`n` = 8, one period): the
/// section 6.3 experiment's profiles along the beam at the quarter-period points against
/// the closed form, inertial.
pub fn profiles(
    name: &str,
    thesis: &str,
    fd: &mut FigureData,
    n: u8,
) -> Result<BuiltFigure, FiguresError> {
    let model = fd.model();
    let l = model.beam().length_m;
    let (r, shape) = fd.experiment(name)?;
    let dense: Vec<f64> = (0..=200).map(|i| l * i as f64 / 200.0).collect();
    let at = |t: f64, q: usize| -> Vec<f64> {
        dense
            .iter()
            .map(|&z| experiment::reference_motion(shape, r.amplitude, t, z)[q])
            .collect()
    };
    let scaled = |v: &[f64], k: f64| v.iter().map(|x| x * k).collect::<Vec<f64>>();
    let label = format!(
        "{BODIES}-body model: {} bending + {} torsion mode(s)",
        r.options.keep.bending, r.options.keep.torsion
    );
    let snap = &r.snapshots[(n - 4) as usize];
    let whirl = shape.whirl();
    if n == 4 {
        let z = &snap.z_m;
        let sample = |q: usize, k: f64| -> Vec<f64> {
            z.iter()
                .map(|&z| k * experiment::reference_motion(shape, r.amplitude, 0.0, z)[q])
                .collect()
        };
        let points = |v: Vec<f64>, colour| {
            vec![ProfilePoints {
                label: format!("sampled on the {BODIES} bodies"),
                z_m: z.clone(),
                values: v,
                colour,
                marker: LUMPED_MARKER,
            }]
        };
        Ok(beam_profiles_figure(
            name,
            &format!(
                "{thesis}: initial conditions, closed-form mode {} at Ω = {:.0} rad/s (period {:.3} s)",
                r.options.mode, r.options.spin_rad_s, r.closed_form_period_s
            ),
            &[
                BeamProfile {
                    title: "in-plane bending velocity ∂u_{1}/∂t (z, 0) (displacement u_{1}(z, 0) = 0)"
                        .into(),
                    value_label: "∂u_{1}/∂t [mm/s]".into(),
                    key: "bending_rate_mm_s".into(),
                    closed_form_z_m: dense.clone(),
                    closed_form: scaled(&at(0.0, 1), MM),
                    points: points(sample(1, MM), BENDING),
                    colour: BENDING,
                    whirl,
                    rigid: None,
                    notes: vec![
                        format!(
                            "initial frame rate dθ_{{2}}/dt = {:.4e} rad/s; Table 6.1 prints",
                            r.initial.theta_rate_rad_s[0]
                        ),
                        "-1.7337e-4 rad/s (the difference: figures/README.md)".into(),
                    ],
                    limit: 0.0,
                },
                BeamProfile {
                    title: "torsion ψ(z, 0) (at rest)".into(),
                    value_label: "ψ [µrad]".into(),
                    key: "torsion_urad".into(),
                    closed_form_z_m: dense.clone(),
                    closed_form: scaled(&at(0.0, 2), MICRORAD),
                    points: points(sample(2, MICRORAD), TORSION),
                    colour: TORSION,
                    whirl,
                    rigid: None,
                    notes: vec![format!(
                        "initial θ_{{3}} = {:.5e} rad (thesis: -1.7515e-5)",
                        r.initial.theta_rad[1]
                    )],
                    limit: 0.0,
                },
            ],
            1,
        ))
    } else {
        let k = (n - 5) as usize;
        let which = ["quarter", "half", "three-quarter", "one"][k];
        // Table 6.2 of the thesis: times of the quarter-cycle points [s], closed form, u1
        // and β3 of its integration (the last β3 entry is printed as "> 1.06").
        const TABLE_6_2_CLOSED: [f64; 4] = [0.27, 0.53, 0.80, 1.06];
        const TABLE_6_2_U1: [f64; 4] = [0.26, 0.52, 0.78, 1.04];
        const TABLE_6_2_BETA3: [&str; 4] = ["0.27", "0.50", "0.72", "> 1.06"];
        let qt = &r.quarter_times_s;
        // A quarter time, or "not reached" when the signal does not pass it within the run.
        let q = |v: &Vec<f64>| match v.get(k) {
            Some(t) if t.is_finite() => format!("{t:.2} s"),
            _ => "not reached".to_string(),
        };
        let z = &snap.z_m;
        // Rigid part of the discrete values: the least-squares line through the (equal)
        // bodies for u1, their mean for ψ; what remains is the deformation, the thesis'
        // own measure in its floating frame (to first order the Tisserand frame).
        let line_fit = |v: &[f64]| -> (f64, f64) {
            let n = v.len().max(1) as f64;
            let zm = z.iter().sum::<f64>() / n;
            let vm = v.iter().sum::<f64>() / n;
            let szz: f64 = z.iter().map(|x| (x - zm) * (x - zm)).sum();
            let szv: f64 = z.iter().zip(v).map(|(x, y)| (x - zm) * (y - vm)).sum();
            let b = if szz > 0.0 { szv / szz } else { 0.0 };
            (vm - b * zm, b)
        };
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
        let fe_u = scaled(&snap.bending_m, MM);
        let fe_psi = scaled(&snap.torsion_rad, MICRORAD);
        let cf_u_at = scaled(&snap.closed_form_bending_m, MM);
        let cf_psi_at = scaled(&snap.closed_form_torsion_rad, MICRORAD);
        let (a, b) = line_fit(&fe_u);
        let (ca, cb) = line_fit(&cf_u_at);
        let (pm, cpm) = (mean(&fe_psi), mean(&cf_psi_at));
        let cf_u = scaled(&at(snap.t_s, 0), MM);
        let cf_psi = scaled(&at(snap.t_s, 2), MICRORAD);
        let fe_points = |values: Vec<f64>, colour| {
            vec![ProfilePoints {
                label: label.clone(),
                z_m: z.clone(),
                values,
                colour,
                marker: LUMPED_MARKER,
            }]
        };
        let ends = vec![0.0, l];
        let profile = |title: &str,
                       value_label: &str,
                       key: &str,
                       closed_form: Vec<f64>,
                       points,
                       limit,
                       colour,
                       rigid,
                       notes| BeamProfile {
            title: title.into(),
            value_label: value_label.into(),
            key: key.into(),
            closed_form_z_m: dense.clone(),
            closed_form,
            points,
            limit,
            colour,
            whirl,
            rigid,
            notes,
        };
        let tilt_note = vec![
            format!(
                "rigid tilt {:.2e} rad ({:.2} mm at the rotor): the chain's slow",
                b * 1e-3,
                a + b * l
            ),
            "nutation mode (0.0025 Hz) holds the momentum the sampled mode".into(),
            "carries; physics, not integration error (figures/README.md)".into(),
        ];
        let u_note = vec![
            format!(
                "rotor quarter point {} (floating frame), {} (inertial)",
                q(&qt.bending),
                q(&qt.bending_inertial)
            ),
            format!(
                "Table 6.2: {:.2} s (u_{{1}}); closed form {:.2} s",
                TABLE_6_2_U1[k], TABLE_6_2_CLOSED[k]
            ),
        ];
        let psi_note = vec![format!(
            "rotor quarter point {} (floating frame); Table 6.2: {} s (β_{{3}})",
            q(&qt.torsion),
            TABLE_6_2_BETA3[k]
        )];
        let rigid_u = ProfilePoints {
            label: "rigid part of the 15 bodies (least squares)".into(),
            z_m: ends.clone(),
            values: vec![a, a + b * l],
            colour: RIGID,
            marker: LUMPED_MARKER,
        };
        let rigid_psi = ProfilePoints {
            label: "rigid part (mean twist of the bodies)".into(),
            z_m: ends.clone(),
            values: vec![pm, pm],
            colour: RIGID,
            marker: LUMPED_MARKER,
        };
        let minus_line = |v: &[f64], a: f64, b: f64, zs: &[f64]| -> Vec<f64> {
            v.iter().zip(zs).map(|(y, x)| y - a - b * x).collect()
        };
        let minus = |v: &[f64], m: f64| -> Vec<f64> { v.iter().map(|y| y - m).collect() };
        Ok(beam_profiles_figure(
            name,
            &format!(
                "{thesis}: numerical results at the {which}-period point, t = {:.2} s (T = {:.3} s): inertial (left), deformation in the floating frame (right)",
                snap.t_s, r.closed_form_period_s
            ),
            &[
                profile(
                    "in-plane bending u_{1}(z, t), inertial",
                    "u_{1} [mm]",
                    "bending_mm",
                    cf_u.clone(),
                    fe_points(fe_u.clone(), BENDING),
                    0.0,
                    BENDING,
                    Some(rigid_u),
                    tilt_note,
                ),
                profile(
                    "in-plane bending deformation (rigid part removed from each)",
                    "u_{1} − rigid part [mm]",
                    "bending_deformation_mm",
                    minus_line(&cf_u, ca, cb, &dense),
                    fe_points(minus_line(&fe_u, a, b, z), BENDING),
                    0.0,
                    BENDING,
                    None,
                    u_note,
                ),
                profile(
                    "torsion ψ(z, t), inertial",
                    "ψ [µrad]",
                    "torsion_urad",
                    cf_psi.clone(),
                    fe_points(fe_psi.clone(), TORSION),
                    0.0,
                    TORSION,
                    Some(rigid_psi),
                    vec![],
                ),
                profile(
                    "torsion deformation (mean twist removed from each)",
                    "ψ − mean [µrad]",
                    "torsion_deformation_urad",
                    minus(&cf_psi, cpm),
                    fe_points(minus(&fe_psi, pm), TORSION),
                    0.0,
                    TORSION,
                    None,
                    psi_note,
                ),
            ],
            2,
        ))
    }
}

/// Thesis Fig. 6.9: the rotor-shaft tip over one period, the experiment against the closed
/// form.
pub fn tip_path(
    name: &str,
    thesis: &str,
    fd: &mut FigureData,
) -> Result<BuiltFigure, FiguresError> {
    let (r, shape) = fd.experiment(name)?;
    let col = |j: usize, k: f64| r.tip_path.iter().map(|row| k * row[j]).collect::<Vec<_>>();
    let data = TipPathData {
        mode: r.options.mode,
        spin_rad_s: r.options.spin_rad_s,
        frequency_hz: r.closed_form_frequency_hz,
        whirl: shape.whirl(),
        t_s: col(0, 1.0),
        b2_rad: col(3, MICRORAD),
        b3_rad: col(4, MICRORAD),
        overlay: Some(TipOverlay {
            label: format!(
                "{BODIES}-body model: {} bending + {} torsion mode(s)",
                r.options.keep.bending, r.options.keep.torsion
            ),
            b2_rad: col(1, MICRORAD),
            b3_rad: col(2, MICRORAD),
        }),
    };
    let mut built = fe_tip_path_figure(
        name,
        &format!("{thesis}: motion of the tip of the rotor shaft (unit shaft length)"),
        &data,
        "µrad",
    );
    if let Some(panel) = built.figure.panels.first_mut() {
        for line in [
            "the 15-body path leaves the ellipse: the chain's slow nutation mode",
            "(0.0025 Hz) tilts it as a whole (figures/README.md); the thesis says",
            "the path follows the ellipse \"with only a small imprecision\"",
        ] {
            panel.series.push(gyrobeam_plot::Series {
                label: Some(line.into()),
                x_data: vec![],
                y_data: vec![],
                style: gyrobeam_plot::SeriesStyle {
                    dash: None,
                    marker: None,
                    ..gyrobeam_plot::SeriesStyle::line(
                        gyrobeam_plot::style::BLACK,
                        gyrobeam_plot::style::Dash::Solid,
                    )
                },
            });
        }
    }
    Ok(built)
}
