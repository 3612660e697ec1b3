//! `gyrobeam frames`: floating reference frames (thesis chapter 2-3).

use clap::{Args, ValueEnum};
use gyrobeam_frames::hinge::{self, HingeExample};
use gyrobeam_frames::{first_order_rates, frame_history, BodyFile, FirstOrderRates, FrameHistory};
use serde_json::{json, Value};

use crate::cli_args::{finite, positive};
use crate::{emit, Failure, Format, Output};

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub(crate) enum Example {
    /// Two rigid bars and a hinge (thesis section 2.4 and 3.3).
    Hinge,
}

/// Orientation of the five floating frames of a deformable body.
#[derive(Args, Debug)]
pub(crate) struct FramesArgs {
    /// A built-in example.
    #[arg(
        long,
        value_enum,
        required_unless_present = "body",
        conflicts_with = "body"
    )]
    example: Option<Example>,
    /// A body file (JSON): {"elements":[{"x_m","y_m","mass_kg"}...], "attached":[i...],
    /// "path":[{"displacements_m":[[dx,dy]...]}...]}.
    #[arg(long)]
    body: Option<String>,
    /// Hinge angles alpha [rad], comma separated, each in (0, 3] (hinge example only).
    #[arg(long = "alpha-rad", alias = "alpha", value_delimiter = ',', allow_hyphen_values = true, value_parser = parse_alpha)]
    alpha: Option<Vec<f64>>,
    /// Hinge torsion stiffness [N m/rad] for the section 3.3 free-free modes.
    #[arg(long = "hinge-stiffness-n-m-rad", alias = "hinge-stiffness", default_value_t = 1.0, value_parser = positive)]
    hinge_stiffness: f64,
    #[command(flatten)]
    output: Output,
}

fn parse_alpha(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v > 0.0 && v <= 3.0 {
        Ok(v)
    } else {
        Err(format!(
            "alpha must be in (0, 3] rad, got {}",
            gyrobeam::numerics::compact(v)
        ))
    }
}

fn rates_json(r: &FirstOrderRates) -> Value {
    json!({
        "tisserand": r.tisserand, "buckens": r.buckens, "principal_axis": r.principal_axis,
        "locally_attached": r.locally_attached, "rigid_body_mode": r.rigid_body_mode,
    })
}

fn finite_json(h: &FrameHistory, key: &str) -> Value {
    json!({
        key: h.parameter, "tisserand_beta_rad": h.tisserand_beta_rad,
        "buckens_beta_rad": h.buckens_beta_rad,
        "principal_axis_beta_rad": h.principal_axis_beta_rad,
        "locally_attached_beta_rad": h.locally_attached_beta_rad,
        "rigid_body_mode_beta_rad": h.rigid_body_mode_beta_rad,
    })
}

fn table(r: &FirstOrderRates, h: &FrameHistory, label: &str, head: &str) -> String {
    let mut s = format!(
        "first order {head}: tisserand {:.6}  buckens {:.6}  principal_axis {:.6}  locally_attached {:.6}  rigid_body_mode {:.6}\n",
        r.tisserand, r.buckens, r.principal_axis, r.locally_attached, r.rigid_body_mode
    );
    s.push_str(&format!(
        "{label:>10} {:>12} {:>12} {:>12} {:>12} {:>12}\n",
        "tisserand", "buckens", "principal", "attached", "rigid_mode"
    ));
    for k in 0..h.parameter.len() {
        s.push_str(&format!(
            "{:>10.4} {:>12.8} {:>12.8} {:>12.8} {:>12.8} {:>12.8}\n",
            h.parameter[k],
            h.tisserand_beta_rad[k],
            h.buckens_beta_rad[k],
            h.principal_axis_beta_rad[k],
            h.locally_attached_beta_rad[k],
            h.rigid_body_mode_beta_rad[k]
        ));
    }
    s
}

fn csv(h: &FrameHistory, label: &str) -> String {
    let mut s = format!("{label},tisserand_beta_rad,buckens_beta_rad,principal_axis_beta_rad,locally_attached_beta_rad,rigid_body_mode_beta_rad\n");
    for k in 0..h.parameter.len() {
        s.push_str(&format!(
            "{},{:e},{:e},{:e},{:e},{:e}\n",
            h.parameter[k],
            h.tisserand_beta_rad[k],
            h.buckens_beta_rad[k],
            h.principal_axis_beta_rad[k],
            h.locally_attached_beta_rad[k],
            h.rigid_body_mode_beta_rad[k]
        ));
    }
    s
}

/// The thesis' printed values next to the computed ones, with the reason for each
/// disagreement (derivations in `gyrobeam_frames::hinge` and `mode_shape_constraint`).
fn thesis_comparison(r: &FirstOrderRates, modes_coeff: f64) -> Value {
    let item = |q: &str, printed: f64, computed: f64, tol: f64, why: &str| {
        json!({"quantity": q, "thesis": printed, "computed": computed,
               "agrees": (printed - computed).abs() <= tol, "note": why})
    };
    json!([
        item("tisserand beta/alpha (2.31, 2.41)", 0.586, r.tisserand, 5e-4, "agrees: J1/(J1+J2) = 2 - sqrt2"),
        item("buckens beta/alpha (2.36)", 0.586, r.buckens, 5e-4, "agrees"),
        item("principal-axis beta/alpha (2.40)", 0.476, r.principal_axis, 5e-4,
             "thesis slip: its own eq. 2.39 linearises to 0.5856; for collinear stations the principal and Tisserand frames coincide to first order"),
        item("eq. 2.39 linearised (from the printed coefficients)", 0.476, hinge::thesis_eq_2_39_first_order(), 5e-4,
             "the printed eq. 2.39 itself gives 0.5856, not 0.476"),
        item("Tisserand rate at alpha=0 from printed eq. 2.30", 0.586, hinge::thesis_eq_2_30_rate(0.0), 5e-4,
             "printed eq. 2.30 coefficients give 0.627; re-derived: (0.2298 + 0.1036 cos a) da - (0.3619 + 0.2071 cos a) db = 0"),
        item("hinge offset from centre of mass / l (2.25)", 0.25, hinge::KAPPA, 5e-4,
             "total mass is (1 + sqrt2) m l, so the offset is 1/(2(1+sqrt2)) = 0.2071, not 1/4"),
        item("int x phi0 dm / (m l^2) (3.28)", 2.218, modes_coeff, 5e-4,
             "(J1 + J2)/l = (1 + 1/sqrt2)/3 = 0.5690"),
    ])
}

pub(crate) fn run(a: FramesArgs) -> Result<(), Failure> {
    let text = if let Some(path) = &a.body {
        if a.alpha.is_some() {
            return Err(Failure(
                "--alpha-rad applies to --example hinge only".into(),
            ));
        }
        let src =
            std::fs::read_to_string(path).map_err(|e| Failure(format!("--body {path}: {e}")))?;
        let (body, path_obj, attached) =
            BodyFile::parse(&src).map_err(|e| Failure(format!("--body {path}: {e}")))?;
        let at: Vec<f64> = (1..=path_obj_end(&path_obj)).map(|k| k as f64).collect();
        let r = first_order_rates(&body, &path_obj, &attached)
            .map_err(|e| Failure(format!("--body {path}: {e}")))?;
        let h = frame_history(&body, &path_obj, &attached, &at)
            .map_err(|e| Failure(format!("--body {path}: {e}")))?;
        match a.output.format {
            Format::Json => {
                let v = json!({"first_order_beta_per_unit_parameter": rates_json(&r),
                               "finite": finite_json(&h, "parameter")});
                format!("{v}\n")
            }
            Format::Csv => csv(&h, "parameter"),
            Format::Table => table(&r, &h, "state", "dbeta/ds"),
        }
    } else {
        let alpha = a
            .alpha
            .clone()
            .unwrap_or_else(|| (1..=10).map(|i| 0.1 * i as f64).collect());
        let ex = HingeExample::unit();
        let end = alpha.iter().copied().fold(0.0, f64::max);
        let path = ex.path(end);
        let r = first_order_rates(&ex.body(), &path, &ex.body_two())?;
        let h = frame_history(&ex.body(), &path, &ex.body_two(), &alpha)?;
        let modes = ex.free_free_modes(a.hinge_stiffness)?;
        match a.output.format {
            Format::Json => {
                let last = alpha.len() - 1;
                let v = json!({
                    "example": "hinge",
                    "units": "l = 1 m, m = 1 kg/m; angles from axes fixed in body two",
                    "first_order_beta_over_alpha": rates_json(&r),
                    "finite": finite_json(&h, "alpha_rad"),
                    "closed_form": {
                        "tisserand_beta_rad": alpha.iter().map(|&x| ex.tisserand_closed_form(x)).collect::<Vec<_>>(),
                        "buckens_beta_rad": alpha.iter().map(|&x| ex.buckens_closed_form(x)).collect::<Vec<_>>(),
                        "principal_axis_beta_rad": alpha.iter().map(|&x| ex.principal_closed_form(x)).collect::<Vec<_>>(),
                    },
                    "thesis_comparison": thesis_comparison(&r, modes.tisserand_coefficients[1]),
                    "mode_shape_constraint": modes,
                    "figure": ex.figure(&h, last)?,
                    "mode_shapes": ex.mode_shape_figure(&modes, 21),
                });
                format!("{v}\n")
            }
            Format::Csv => csv(&h, "alpha_rad"),
            Format::Table => {
                let mut s = table(&r, &h, "alpha", "beta/alpha");
                s.push_str("\nthesis comparison:\n");
                if let Value::Array(items) = thesis_comparison(&r, modes.tisserand_coefficients[1])
                {
                    for it in items {
                        s.push_str(&format!(
                            "  {}: thesis {} computed {:.4} -> {}\n",
                            it["quantity"].as_str().unwrap_or(""),
                            it["thesis"],
                            it["computed"].as_f64().unwrap_or(f64::NAN),
                            it["note"].as_str().unwrap_or("")
                        ));
                    }
                }
                s.push_str(&format!(
                    "\nsection 3.3 free-free modes (k_h = {} N m/rad): deformational omega = {:.6} rad/s (closed form {:.6}); phi1: y_h = {:.6} l, theta2 = {:.6}, theta1 = {:.6}; constraint coefficients int x phi dm = [{:.3e}, {:.6}, {:.3e}] m l^2\n",
                    modes.hinge_stiffness_n_m_rad, modes.frequency_rad_s[2], modes.frequency_closed_form_rad_s,
                    modes.deformational[0], modes.deformational[1], modes.deformational[2],
                    modes.tisserand_coefficients[0], modes.tisserand_coefficients[1], modes.tisserand_coefficients[2]
                ));
                s
            }
        }
    };
    emit(&a.output.out, &text)
}

fn path_obj_end(p: &gyrobeam_frames::PiecewiseLinearPath) -> usize {
    use gyrobeam_frames::DeformationPath;
    p.end().round() as usize
}
