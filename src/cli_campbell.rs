//! Printing Campbell diagrams (closed form and FE share one report type and one printer)
//! and mode shapes.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};

use gyrobeam::campbell::CampbellReport;
use gyrobeam::pde::{Model, Whirl};
use gyrobeam::ModesReport;

use crate::{Failure, Format};

/// The closed-form sweep, with a progress line on a terminal for long sweeps.
pub(crate) fn closed_form(
    model: &Model,
    spins: &[f64],
    modes: usize,
) -> Result<CampbellReport, Failure> {
    let show = std::io::stderr().is_terminal() && spins.len() >= 200;
    let done = AtomicUsize::new(0);
    let total = spins.len();
    let progress = |n: usize| {
        if show {
            let d = done.fetch_add(n, Ordering::Relaxed) + n;
            if d % (total / 20).max(1) == 0 || d == total {
                eprint!("\rcampbell: {d}/{total} spins");
                if d == total {
                    eprintln!();
                }
            }
        }
    };
    Ok(gyrobeam::campbell::campbell_report_with_progress(
        model, spins, modes, &progress,
    )?)
}

/// One line per close approach or crossing of neighbouring branches, for the tables.
pub(crate) fn event_lines(events: &[gyrobeam::campbell::BranchEvent]) -> String {
    events
        .iter()
        .map(|e| {
            format!(
                "{:?} of modes {} and {} near spin {} rad/s: gap {:.4e} Hz ({:.2e} relative)\n",
                e.kind,
                e.lower,
                e.lower + 1,
                e.spin_rad_s,
                e.gap_hz,
                e.relative_gap
            )
        })
        .collect()
}

/// `v` without the sign of a negative zero (so no `-0.000000e0` is printed).
pub(crate) fn unsigned_zero(v: f64) -> f64 {
    if v == 0.0 {
        0.0
    } else {
        v
    }
}

/// A number for a terminal table: fixed point in the ordinary range, exponential outside it
/// (so 1e-300 does not print as 0.0000 and 1e300 not as 300 digits).
pub(crate) fn num(v: f64, width: usize, decimals: usize) -> String {
    let v = unsigned_zero(v);
    let a = v.abs();
    if v == 0.0 || (1e-3..1e7).contains(&a) {
        format!("{v:>width$.decimals$}")
    } else {
        format!("{v:>width$.prec$e}", prec = decimals.clamp(3, 6))
    }
}

/// Refuses `--orders` that are not finite and positive, with a CSV table (one table per
/// file), or with a spin grid that does not ascend.
pub(crate) fn check_orders(orders: &[f64], spins: &[f64], format: Format) -> Result<(), Failure> {
    if orders.is_empty() {
        return Ok(());
    }
    gyrobeam_response::critical::check_orders("--orders", orders)?;
    if format == Format::Csv {
        return Err(Failure(
            "--orders: not with --format csv (use --format json, or `gyrobeam critical-speeds --format csv`)".into(),
        ));
    }
    if spins.len() < 2 || spins.windows(2).any(|w| w[1] <= w[0]) {
        return Err(Failure(
            "--orders: needs an ascending --spin grid START:STOP:COUNT with START < STOP and COUNT >= 2".into(),
        ));
    }
    Ok(())
}

/// A Campbell `text` (table or JSON) with the critical speeds `rows` added: a
/// `critical_speeds` key in JSON, a second table below the first otherwise.
pub(crate) fn with_critical_speeds(
    text: String,
    rows: &[gyrobeam_response::CriticalSpeed],
    format: Format,
) -> String {
    match format {
        Format::Json => {
            let mut v: serde_json::Value = serde_json::from_str(&text).expect("own JSON parses");
            // The report's text was checked when written; the rows are checked as typed
            // values (inside a Value an absent share and a NaN are both null).
            crate::cli_io::check_report(rows);
            v["critical_speeds"] = serde_json::to_value(rows).expect("rows serialise");
            crate::cli_io::json_unchecked(&v, false)
        }
        _ => format!(
            "{text}\ncritical speeds (a listed mode on an order line h x spin):\n{}",
            crate::cli_response::critical_table(rows, " ")
        ),
    }
}

fn json<T: serde::Serialize>(v: &T) -> String {
    crate::cli_io::json_text(v, false)
}

/// A Campbell report as table, JSON or CSV.
pub(crate) fn campbell_text(r: &CampbellReport, format: Format) -> String {
    let modes = r.modes();
    let mut s = String::new();
    match format {
        Format::Json => s = json(r),
        Format::Csv => {
            s.push_str("spin_rad_s,mode,frequency_hz,whirl\n");
            for (j, spin) in r.spin_rad_s.iter().enumerate() {
                for k in 0..modes {
                    s.push_str(&format!(
                        "{},{},{:e},{}\n",
                        unsigned_zero(*spin),
                        k + 1,
                        unsigned_zero(r.frequency_hz[j][k]),
                        r.whirl[j][k]
                    ));
                }
            }
        }
        Format::Table => {
            s.push_str(&format!("{:>12}", "spin [rad/s]"));
            for k in 1..=modes {
                s.push_str(&format!(" {:>13}", format!("mode {k} [Hz]")));
            }
            s.push('\n');
            for (j, spin) in r.spin_rad_s.iter().enumerate() {
                s.push_str(&num(*spin, 12, 4));
                for k in 0..modes {
                    let mark = match r.whirl[j][k] {
                        Whirl::Forward => 'F',
                        Whirl::Backward => 'B',
                        Whirl::None => ' ',
                    };
                    s.push_str(&format!(" {} {mark}", num(r.frequency_hz[j][k], 11, 6)));
                }
                s.push('\n');
            }
            s.push_str("F/B = forward/backward whirl: the shaft tip travels counter-clockwise/clockwise about +b1 (the sense of a positive spin)\n");
            s.push_str(&crate::cli_campbell::event_lines(&r.events));
        }
    }
    s
}

/// A modes report as table, JSON or CSV.
pub(crate) fn modes_text(r: &ModesReport, format: Format) -> String {
    let z = unsigned_zero;
    let mut s = String::new();
    match format {
        Format::Json => s = json(r),
        Format::Csv => {
            s.push_str("mode,frequency_hz,whirl,z_m,bending_m,torsion_rad\n");
            for m in &r.modes {
                for i in 0..m.z_m.len() {
                    s.push_str(&format!(
                        "{},{:e},{},{},{:e},{:e}\n",
                        m.index,
                        z(m.frequency_hz),
                        m.whirl,
                        z(m.z_m[i]),
                        z(m.bending[i]),
                        z(m.torsion[i])
                    ));
                }
            }
        }
        Format::Table => {
            s.push_str(&format!(
                "spin {} rad/s; shapes: {}\n",
                gyrobeam::numerics::compact(r.spin_rad_s),
                r.normalisation
            ));
            s.push_str(&format!(
                "{:>4} {:>14} {:>10} {:>8} {:>14} {:>14}\n",
                "mode", "frequency [Hz]", "period [s]", "whirl", "tip slope", "tip twist"
            ));
            for m in &r.modes {
                s.push_str(&format!(
                    "{:>4} {:>14.6} {:>10} {:>8} {:>14.6e} {:>14.6e}\n",
                    m.index,
                    m.frequency_hz,
                    // The 0 Hz rigid mode has no period: a dash, not "inf".
                    if m.period_s.is_finite() {
                        format!("{:.4}", m.period_s)
                    } else {
                        "-".to_string()
                    },
                    m.whirl,
                    z(m.tip.slope),
                    z(m.tip.twist)
                ));
            }
            s.push_str(&format!("\n{:>8}", "z [m]"));
            for m in &r.modes {
                s.push_str(&format!(
                    " {:>12} {:>12}",
                    format!("f{} [m]", m.index),
                    format!("g{} [rad]", m.index)
                ));
            }
            s.push('\n');
            if let Some(first) = r.modes.first() {
                for i in 0..first.z_m.len() {
                    s.push_str(&format!("{:>8.4}", first.z_m[i]));
                    for m in &r.modes {
                        s.push_str(&format!(
                            " {:>12.4e} {:>12.4e}",
                            z(m.bending[i]),
                            z(m.torsion[i])
                        ));
                    }
                    s.push('\n');
                }
            }
        }
    }
    s
}
