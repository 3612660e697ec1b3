//! Layout of the Campbell diagram: closed-form branches (colour = mode, pattern = whirl)
//! with their family labels, excitation-order lines, critical speeds, veerings, the
//! finite-element markers coloured by the branch they match, a second panel magnifying
//! modes 1-2, and a spin scale in rpm along the top.

use gyrobeam_campbell::CriticalSpeed;
use gyrobeam_pde::Whirl;
use gyrobeam_plot::style::{self, Colour, Dash, Marker, BLACK, GREY};
use gyrobeam_plot::{Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Shape, Table};

use crate::campbell::{branch_series, push_branch_rows, FrequencyBranch};
use crate::layout::{
    mode_colour, num, sci, whirl_legend, BuiltFigure, CONSISTENT_MARKER, FREQ_LABEL, LUMPED_MARKER,
    SPIN_LABEL,
};
use crate::matching::MatchedFeModes;

/// rpm per rad/s.
const RPM_PER_RAD_S: f64 = 60.0 / std::f64::consts::TAU;
/// A local minimum of the gap between neighbouring branches below this fraction of their
/// mean frequency, away from the ends of the range, is marked as a veering.
const VEERING_GAP: f64 = 0.05;

/// The data of the Campbell figure.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellData {
    /// Closed-form (continuum) branches.
    pub closed_form: Vec<FrequencyBranch>,
    /// Family label of each closed-form branch ("nutation", "B1", "T1", ...).
    pub families: Vec<String>,
    /// Excitation orders drawn as lines $f = h\Omega/2\pi$ (1 = 1X).
    pub orders: Vec<f64>,
    /// Crossings of the closed-form branches with the excitation lines.
    pub critical: Vec<CriticalSpeed>,
    /// The thesis' 15-body model, matched to the branches (hollow circles).
    pub fe_fifteen_body: Option<MatchedFeModes>,
    /// A converged consistent model, matched to the branches (triangles).
    pub fe_converged: Option<MatchedFeModes>,
}

fn order_label(h: f64) -> String {
    if (h - h.round()).abs() < 1e-12 {
        format!("{}X", h.round())
    } else {
        format!("{h}X")
    }
}

/// Veerings: `(spin, frequency)` midway between branches `k`, `k + 1` where their gap has
/// a local minimum below [`VEERING_GAP`] of their mean.
fn veerings(branches: &[FrequencyBranch]) -> Vec<(usize, f64, f64)> {
    let mut out = Vec::new();
    for k in 1..branches.len() {
        let (a, b) = (&branches[k - 1], &branches[k]);
        let n = a.frequency_hz.len().min(b.frequency_hz.len());
        let gap: Vec<f64> = (0..n)
            .map(|j| {
                let (fa, fb) = (a.frequency_hz[j], b.frequency_hz[j]);
                (fb - fa) / (0.5 * (fa + fb)).max(1e-300)
            })
            .collect();
        for j in 1..n.saturating_sub(1) {
            if gap[j] < VEERING_GAP && gap[j] <= gap[j - 1] && gap[j] < gap[j + 1] {
                let f = 0.5 * (a.frequency_hz[j] + b.frequency_hz[j]);
                out.push((k, a.spin_rad_s[j], f));
            }
        }
    }
    out
}

/// One panel of the diagram over `y_range`, for the branches `shown` (indices).
fn campbell_panel(
    data: &CampbellData,
    shown: &[usize],
    (smax, y_range): (f64, (f64, f64)),
    title: &str,
    with_legend: bool,
) -> Panel {
    let mut series = Vec::new();
    let mut shapes = Vec::new();
    // Excitation lines, thin grey, labelled where they leave the panel.
    for &h in &data.orders {
        let s_top = (y_range.1 * std::f64::consts::TAU / h).min(smax);
        series.push(Series {
            label: None,
            x_data: vec![0.0, s_top],
            y_data: vec![0.0, h * s_top / std::f64::consts::TAU],
            style: SeriesStyle {
                width_px: 1,
                ..SeriesStyle::line(GREY, Dash::Solid)
            },
        });
        // Labelled at the top unless the line is too steep to tell apart there (the
        // magnified panel labels its crossings instead).
        if s_top > 0.05 * smax {
            shapes.push(Shape::Label {
                text: order_label(h),
                at: (s_top, h * s_top / std::f64::consts::TAU),
                size_px: style::NOTE_PX,
                colour: GREY,
            });
        }
    }
    for &k in shown {
        let b = &data.closed_form[k];
        series.extend(branch_series(b, mode_colour(b.mode)));
        if let (Some(&x), Some(&y)) = (b.spin_rad_s.last(), b.frequency_hz.last()) {
            let family = data.families.get(k).map_or("", String::as_str);
            shapes.push(Shape::Label {
                text: format!("{} {family}", b.mode),
                at: (x, y),
                size_px: style::NOTE_PX,
                colour: mode_colour(b.mode),
            });
        }
    }
    let overlays = [
        (&data.fe_fifteen_body, LUMPED_MARKER),
        (&data.fe_converged, CONSISTENT_MARKER),
    ];
    let mut unmatched = false;
    for (overlay, marker) in overlays {
        let Some(fe) = overlay else { continue };
        for (k, b) in fe.branches.iter().enumerate() {
            for j in 0..b.frequency_hz.len() {
                let m = fe.matched.get(k).and_then(|v| v.get(j)).copied().flatten();
                let colour: Colour = match m {
                    Some((c, _)) if shown.contains(&(c - 1)) => mode_colour(c),
                    Some((c, _)) if c <= data.closed_form.len() => continue,
                    _ => {
                        unmatched = true;
                        GREY
                    }
                };
                let f = b.frequency_hz[j];
                if f > y_range.1 {
                    continue;
                }
                series.push(Series {
                    label: None,
                    x_data: vec![b.spin_rad_s[j]],
                    y_data: vec![f],
                    style: SeriesStyle::markers(colour, marker),
                });
            }
        }
    }
    let crit: Vec<&CriticalSpeed> = data
        .critical
        .iter()
        .filter(|c| shown.contains(&(c.mode - 1)) && c.frequency_hz <= y_range.1)
        .collect();
    series.push(Series {
        label: None,
        x_data: crit.iter().map(|c| c.spin_rad_s).collect(),
        y_data: crit.iter().map(|c| c.frequency_hz).collect(),
        style: SeriesStyle::markers(BLACK, Marker::Diamond),
    });
    if shown.len() <= 2 {
        for c in &crit {
            shapes.push(Shape::Label {
                text: format!(
                    "{} crosses mode {} at Ω = {:.2} rad/s ({:.0} rpm)",
                    order_label(c.order),
                    c.mode,
                    c.spin_rad_s,
                    c.spin_rad_s * RPM_PER_RAD_S
                ),
                at: (c.spin_rad_s, c.frequency_hz),
                size_px: style::NOTE_PX,
                colour: BLACK,
            });
        }
    }
    for (k, s, f) in veerings(&data.closed_form) {
        if shown.contains(&k) && f <= y_range.1 {
            shapes.push(Shape::Dot {
                at: (s, f),
                radius_px: 16,
                colour: BLACK,
                filled: false,
            });
            shapes.push(Shape::Label {
                text: "veering".into(),
                at: (s, f),
                size_px: style::NOTE_PX,
                colour: BLACK,
            });
        }
    }
    if with_legend {
        let backward = data
            .closed_form
            .iter()
            .any(|b| b.whirl.contains(&Whirl::Backward));
        series.extend(whirl_legend(backward));
        let key = |label: &str, style: SeriesStyle| Series {
            label: Some(label.to_string()),
            x_data: vec![],
            y_data: vec![],
            style,
        };
        if data.fe_fifteen_body.is_some() {
            series.push(key(
                "15-body lumped FE model",
                SeriesStyle::markers(BLACK, LUMPED_MARKER),
            ));
        }
        if data.fe_converged.is_some() {
            series.push(key(
                "consistent FE model",
                SeriesStyle::markers(BLACK, CONSISTENT_MARKER),
            ));
        }
        if unmatched {
            series.push(key(
                "FE mode matching no drawn branch (shape, whirl)",
                SeriesStyle::markers(GREY, LUMPED_MARKER),
            ));
        }
        series.push(key(
            "excitation hΩ (1X, 2X)",
            SeriesStyle {
                width_px: 1,
                ..SeriesStyle::line(GREY, Dash::Solid)
            },
        ));
        series.push(key(
            "critical speed ω_{k}(Ω) = hΩ",
            SeriesStyle::markers(BLACK, Marker::Diamond),
        ));
    }
    Panel {
        title: title.into(),
        x_axis: Axis::fixed(SPIN_LABEL, 0.0, smax * 1.22)
            .with_secondary("spin rate [rpm]", RPM_PER_RAD_S),
        y_axis: Axis::fixed(FREQ_LABEL, y_range.0, y_range.1),
        series,
        shapes,
        equal_aspect: false,
        legend: if with_legend {
            LegendPosition::UpperRight
        } else {
            LegendPosition::None
        },
    }
}

/// The Campbell diagram: all branches on the left, modes 1-2 magnified on the right;
/// marker colour is the closed-form branch an FE mode matches (grey: none of its whirl).
pub fn campbell_figure(data: &CampbellData) -> BuiltFigure {
    let mut table = Table::new(&[
        "model",
        "spin_rad_s",
        "mode",
        "frequency_hz",
        "whirl",
        "matched_closed_form_mode",
        "shape_correlation",
    ]);
    let mut fmax: f64 = 0.0;
    let mut smax: f64 = 0.0;
    for b in &data.closed_form {
        fmax = b.frequency_hz.iter().copied().fold(fmax, f64::max);
        smax = b.spin_rad_s.iter().copied().fold(smax, f64::max);
        push_branch_rows(&mut table, "closed_form", b);
    }
    for (key, fe) in [
        ("fe_15_body", &data.fe_fifteen_body),
        ("fe_converged", &data.fe_converged),
    ] {
        if let Some(fe) = fe {
            for (k, b) in fe.branches.iter().enumerate() {
                push_branch_rows(&mut table, key, b);
                let start = table.rows.len() - b.frequency_hz.len().min(b.spin_rad_s.len());
                for (j, row) in table.rows[start..].iter_mut().enumerate() {
                    let m = fe.matched.get(k).and_then(|v| v.get(j)).copied().flatten();
                    row[5] = m.map_or(String::new(), |(c, _)| c.to_string());
                    row[6] = m.map_or(String::new(), |(_, r)| format!("{r:.4}"));
                }
            }
        }
    }
    for c in &data.critical {
        table.push(vec![
            format!("critical_{}", order_label(c.order)),
            num(c.spin_rad_s),
            c.mode.to_string(),
            sci(c.frequency_hz),
            c.whirl.to_string(),
            String::new(),
            String::new(),
        ]);
    }
    let smax = if smax > 0.0 { smax } else { 1.0 };
    let all: Vec<usize> = (0..data.closed_form.len()).collect();
    let low: Vec<usize> = all.iter().copied().take(2).collect();
    let low_max = data
        .closed_form
        .iter()
        .take(2)
        .flat_map(|b| b.frequency_hz.iter().copied())
        .fold(0.0, f64::max);
    let panels = vec![
        campbell_panel(
            data,
            &all,
            // A little room below zero, for the labels of the lowest branches.
            (
                smax,
                (-0.03 * (fmax * 1.6).max(1e-3), (fmax * 1.6).max(1e-3)),
            ),
            "all modes",
            true,
        ),
        campbell_panel(
            data,
            &low,
            (smax, (0.0, (low_max * 1.15).max(1e-3))),
            "modes 1-2 magnified",
            false,
        ),
    ];
    BuiltFigure {
        figure: Figure {
            name: "campbell".into(),
            title: format!(
                "Campbell diagram: the first {} modes against spin",
                data.closed_form.len()
            ),
            width_px: 1800,
            height_px: 900,
            grid: (1, 2),
            panels,
        },
        table,
    }
}
