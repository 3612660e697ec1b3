//! The Campbell diagram of the swept wheel with its excitation order lines and the
//! root-found critical speeds.

use super::*;

/// The order line $f = h\Omega/2\pi$ from the first speed to where it leaves the axis.
pub(super) fn order_line(h: f64, s0: f64, s1: f64, f_top: f64) -> (Vec<f64>, Vec<f64>) {
    let two_pi = std::f64::consts::TAU;
    let end = s1.min(two_pi * f_top / h);
    (vec![s0, end], vec![h * s0 / two_pi, h * end / two_pi])
}

pub(super) fn order_name(h: f64) -> String {
    format!("{h}X")
}

/// The Campbell diagram of the swept wheel with the order lines and critical speeds.
pub fn critical_speeds(
    name: &str,
    data: &mut StructureFigureData,
) -> Result<BuiltFigure, FiguresError> {
    let label = data.label().to_string();
    let r = data.response(name)?;
    let wheel = wheel(r);
    let s = &r.speeds_rad_s;
    let (s0, s1) = (s[0], s[s.len() - 1]);
    let f_top = frequency_top(r);
    let mut series = Vec::new();
    let mut shapes = Vec::new();
    for &h in &RESPONSE_ORDERS {
        let (x, y) = order_line(h, s0, s1, f_top);
        let end = (x[1], y[1]);
        series.push(Series {
            label: None,
            x_data: x,
            y_data: y,
            style: SeriesStyle {
                colour: GREY,
                dash: Some(Dash::Solid),
                width_px: 1,
                marker: None,
            },
        });
        shapes.push(Shape::Label {
            text: order_name(h),
            at: end,
            size_px: style::NOTE_PX,
            colour: GREY,
        });
    }
    let modes = r.branches.iter().map(Vec::len).min().unwrap_or(0);
    for k in 0..modes {
        // Runs of one whirl, each starting at the previous run's last point.
        let mut runs: Vec<(Whirl, Vec<f64>, Vec<f64>)> = Vec::new();
        for (j, b) in r.branches.iter().enumerate() {
            let (f, w) = b[k];
            match runs.last_mut() {
                Some(run) if whirl_dash(run.0) == whirl_dash(w) => {
                    run.1.push(s[j]);
                    run.2.push(f);
                }
                Some(run) => {
                    let (px, py) = (run.1[run.1.len() - 1], run.2[run.2.len() - 1]);
                    runs.push((w, vec![px, s[j]], vec![py, f]));
                }
                None => runs.push((w, vec![s[j]], vec![f])),
            }
        }
        for (i, (w, x, y)) in runs.into_iter().enumerate() {
            series.push(Series {
                label: (i == 0).then(|| format!("mode {}: {:.3} Hz at {s0} rad/s", k + 1, y[0])),
                x_data: x,
                y_data: y,
                style: SeriesStyle::line(mode_colour(k + 1), whirl_dash(w)),
            });
        }
    }
    series.push(Series {
        label: None,
        x_data: r.critical.iter().map(|c| c.speed_rad_s).collect(),
        y_data: r.critical.iter().map(|c| c.frequency_hz).collect(),
        style: SeriesStyle::markers(BLACK, Marker::Diamond),
    });
    series.push(critical_legend());
    series.extend(crate::layout::whirl_legend(true));
    let mut table = Table::new(&[
        "kind",
        "spin_rad_s",
        "mode",
        "order",
        "frequency_hz",
        "whirl",
        "imbalance_share",
        "excited_by_imbalance",
    ]);
    for (j, b) in r.branches.iter().enumerate() {
        for (k, (f, w)) in b.iter().enumerate() {
            table.push(vec![
                "branch".into(),
                num(s[j]),
                (k + 1).to_string(),
                String::new(),
                sci(*f),
                w.to_string(),
                String::new(),
                String::new(),
            ]);
        }
    }
    for c in &r.critical {
        table.push(vec![
            "critical".into(),
            num(c.speed_rad_s),
            c.mode.to_string(),
            num(c.order),
            sci(c.frequency_hz),
            c.whirl.to_string(),
            // The larger share of the rotating force and torque (the excitation measure of
            // `gyrobeam_response::participation`).
            match (c.radial_force_share, c.radial_torque_share) {
                (Some(f), Some(t)) => sci(f.max(t)),
                _ => String::new(),
            },
            c.excited_by_imbalance.to_string(),
        ]);
    }
    let panel = Panel {
        title: format!(
            "whirl about the axis of {wheel}; order lines hΩ/2π, h = {}",
            orders_text()
        ),
        x_axis: Axis::fixed(SPIN_LABEL.replace('Ω', &format!("Ω of {wheel}")), s0, s1),
        y_axis: Axis::fixed("natural frequency [Hz]", 0.0, f_top),
        series,
        shapes,
        equal_aspect: false,
        legend: LegendPosition::Below,
    };
    Ok(crate::layout::single_panel(
        name,
        &format!(
            "Critical speeds of {wheel} on {label}: {} crossings, other spinning parts at their file speeds",
            r.critical.len()
        ),
        (1100, 1150),
        panel,
        table,
    ))
}
