//! The Campbell diagram of a structure: the finite-element sweep of `gyrobeam-structure`
//! (every rotor and CMG at the same spin), one panel per spinning part so that each shows
//! the whirl about that part's own axis.

use std::collections::BTreeMap;

use gyrobeam_pde::Whirl;
use gyrobeam_plot::style::{self, Dash, GREY};
use gyrobeam_plot::{Axis, Figure, LegendPosition, Panel, Series, SeriesStyle, Table};
use gyrobeam_structure::{SpinSelection, StructureCampbell};

use crate::error::FiguresError;
use crate::layout::{mode_colour, num, sci, whirl_dash, whirl_legend, BuiltFigure};
use crate::structure_data::{structure_err, StructureFigureData, STRUCTURE_CAMPBELL_MODES};

/// Points of one tracked branch: `(speed index, frequency [Hz], whirl per part)`.
type BranchPoints = Vec<(usize, f64, Vec<Whirl>)>;

/// The branches of a sweep by identity, in order of first appearance.
fn branches(c: &StructureCampbell, parts: &[String]) -> BTreeMap<usize, BranchPoints> {
    let mut out: BTreeMap<usize, BranchPoints> = BTreeMap::new();
    for (j, row) in c.branch.iter().enumerate() {
        for (k, &id) in row.iter().enumerate() {
            let whirls = parts
                .iter()
                .map(|p| c.whirl_by_rotor.get(p).map_or(Whirl::None, |w| w[j][k]))
                .collect();
            out.entry(id)
                .or_default()
                .push((j, c.frequency_hz[j][k], whirls));
        }
    }
    out
}

/// The polylines of a branch for part `p`: runs of consecutive speeds with one whirl, each
/// run starting at the previous run's last point so that the branch stays connected.
fn runs(c: &StructureCampbell, pts: &BranchPoints, p: usize) -> Vec<(Whirl, Vec<f64>, Vec<f64>)> {
    let mut out: Vec<(Whirl, Vec<f64>, Vec<f64>)> = Vec::new();
    let mut prev: Option<usize> = None;
    for (i, (j, f, w)) in pts.iter().enumerate() {
        let whirl = w.get(p).copied().unwrap_or(Whirl::None);
        let dash = whirl_dash(whirl);
        let contiguous = prev.is_some_and(|q| q + 1 == *j);
        let same = out.last().is_some_and(|r| whirl_dash(r.0) == dash);
        if contiguous && same {
            let r = out.last_mut().expect("a run");
            r.1.push(c.spin_rad_s[*j]);
            r.2.push(*f);
        } else if contiguous {
            let (pj, pf, _) = &pts[i - 1];
            out.push((
                whirl,
                vec![c.spin_rad_s[*pj], c.spin_rad_s[*j]],
                vec![*pf, *f],
            ));
        } else {
            out.push((whirl, vec![c.spin_rad_s[*j]], vec![*f]));
        }
        prev = Some(*j);
    }
    out
}

/// The part holding the largest kinetic-energy share of each mode at the sweep's first
/// speed, `None` where it cannot be computed.
fn dominant_parts(
    figure: &str,
    data: &mut StructureFigureData,
) -> Result<Vec<Option<(String, f64)>>, FiguresError> {
    let first = data.sweep().first().copied().unwrap_or(0.0);
    let a = data.analysis(figure)?;
    let sel = SpinSelection::new(a, &[]).map_err(structure_err(figure))?;
    let Ok(m) = gyrobeam_structure::modes(a, &sel, first, STRUCTURE_CAMPBELL_MODES) else {
        return Ok(vec![None; STRUCTURE_CAMPBELL_MODES]);
    };
    Ok(m.modes
        .iter()
        .map(|mode| {
            let ke = &mode.kinetic_energy_share;
            ke.by_member
                .iter()
                .chain(&ke.by_rigid_body)
                .chain(&ke.by_rotor)
                .max_by(|a, b| a.1.total_cmp(b.1))
                .filter(|(_, v)| v.is_finite())
                .map(|(k, v)| (k.clone(), *v))
        })
        .collect())
}

/// The structure Campbell diagram.
pub fn campbell(name: &str, data: &mut StructureFigureData) -> Result<BuiltFigure, FiguresError> {
    let dominant = dominant_parts(name, data)?;
    let label = data.label().to_string();
    let parts: Vec<String> = data
        .model()
        .spinner_names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let axes: Vec<[f64; 3]> = data
        .model()
        .rotors()
        .iter()
        .map(|r| r.axis)
        .chain(data.model().cmgs().iter().map(|c| c.spin_axis))
        .collect();
    let c = data.campbell(name)?.clone();
    let by_branch = branches(&c, &parts);
    let (s0, s1) = (
        c.spin_rad_s.first().copied().unwrap_or(0.0),
        c.spin_rad_s.last().copied().unwrap_or(1.0),
    );
    let fmax = c
        .frequency_hz
        .iter()
        .flatten()
        .fold(0.0f64, |m, f| m.max(*f));
    // Headroom for the legend of the first panel above the branches.
    let y_range = (0.0, 2.5 * fmax.max(1e-12));
    let has_backward = by_branch
        .values()
        .flatten()
        .any(|(_, _, w)| w.contains(&Whirl::Backward));
    let panel_count = parts.len().max(1);
    let mut panels = Vec::new();
    for p in 0..panel_count {
        let mut series = Vec::new();
        // The 1X excitation line f = Ω/2π, up to the top of the frequency axis.
        let two_pi = std::f64::consts::TAU;
        let top = s1.min(two_pi * y_range.1);
        if top > s0 && s0 >= 0.0 {
            series.push(Series {
                label: (p == 0).then(|| "1X: Ω/2π".to_string()),
                x_data: vec![s0, top],
                y_data: vec![s0 / two_pi, top / two_pi],
                style: SeriesStyle {
                    colour: GREY,
                    dash: Some(Dash::Solid),
                    width_px: 1,
                    marker: None,
                },
            });
        }
        for (id, pts) in &by_branch {
            let colour = mode_colour(id + 1);
            let mut first = true;
            for (whirl, x, y) in runs(&c, pts, p) {
                let label = (p == 0 && first).then(|| {
                    let f0 = pts[0].1;
                    // At the first speed the identities are the mode numbers.
                    let part = (pts[0].0 == 0)
                        .then(|| dominant.get(*id).cloned().flatten())
                        .flatten();
                    let at = if pts[0].0 == 0 {
                        String::new()
                    } else {
                        format!(" from {:.0} rad/s", c.spin_rad_s[pts[0].0])
                    };
                    match part {
                        Some((part, share)) => {
                            format!("{f0:.3} Hz{at}, {part} {:.0} %", 100.0 * share)
                        }
                        None => format!("{f0:.3} Hz{at}"),
                    }
                });
                first = false;
                let single = x.len() == 1;
                series.push(Series {
                    label,
                    x_data: x,
                    y_data: y,
                    style: SeriesStyle {
                        colour,
                        dash: (!single).then_some(whirl_dash(whirl)),
                        width_px: 3,
                        marker: single.then_some(style::Marker::Circle),
                    },
                });
            }
        }
        if p == 0 {
            series.extend(whirl_legend(has_backward));
        }
        let title = match (parts.get(p), axes.get(p)) {
            (Some(part), Some(a)) => format!(
                "whirl about the axis of {part} ({:.2}, {:.2}, {:.2})",
                a[0], a[1], a[2]
            ),
            _ => "no spinning parts".to_string(),
        };
        panels.push(Panel {
            title,
            x_axis: Axis::fixed("spin rate Ω [rad/s]", s0, s1),
            y_axis: Axis {
                range: Some(y_range),
                ..Axis::auto("natural frequency [Hz]")
            },
            series,
            shapes: vec![],
            equal_aspect: false,
            legend: if p == 0 {
                LegendPosition::UpperLeft
            } else {
                LegendPosition::None
            },
        });
    }
    let mut header = vec!["spin_rad_s", "mode", "branch", "frequency_hz"];
    let whirl_cols: Vec<String> = parts.iter().map(|p| format!("whirl_{p}")).collect();
    header.extend(whirl_cols.iter().map(String::as_str));
    let mut table = Table::new(&header);
    for (j, spin) in c.spin_rad_s.iter().enumerate() {
        for k in 0..c.frequency_hz[j].len() {
            let mut row = vec![
                num(*spin),
                (k + 1).to_string(),
                c.branch[j][k].to_string(),
                sci(c.frequency_hz[j][k]),
            ];
            for p in &parts {
                row.push(
                    c.whirl_by_rotor
                        .get(p)
                        .map_or("none".into(), |w| w[j][k].to_string()),
                );
            }
            table.push(row);
        }
    }
    let cols = panel_count.min(3);
    let rows = panel_count.div_ceil(cols);
    Ok(BuiltFigure {
        figure: Figure {
            name: name.into(),
            title: format!(
                "Campbell diagram of {label}: first {STRUCTURE_CAMPBELL_MODES} modes, {} driven at Ω (finite elements)",
                c.driven.join(", ")
            ),
            width_px: 620 * cols as u32,
            height_px: 60 + 700 * rows as u32,
            grid: (rows, cols),
            panels,
        },
        table,
    })
}
