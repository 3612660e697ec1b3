//! Tables and JSON of the `gyrobeam fe` subcommands.

use gyrobeam::fe::experiment::ExperimentResult;
use gyrobeam::fe::truncation::{Family, ModeRef, TruncationStudy};
use gyrobeam::fe::Discretisation;
use serde::Serialize;

use crate::cli_campbell::{num, unsigned_zero};
use crate::Format;

fn json<T: Serialize>(v: &T) -> String {
    crate::cli_io::json_text(v, false)
}

/// The JSON contract of `gyrobeam fe modes`.
#[derive(Serialize)]
pub(crate) struct ModesOut {
    pub discretisation: Discretisation,
    pub bending_hz: Vec<f64>,
    pub torsion_hz: Vec<f64>,
    pub system_inertia_kg_m2: [f64; 3],
    pub mode_shape_constraint_residual: f64,
}

/// `fe modes` as table, JSON or CSV (`family,mode,frequency_hz`).
pub(crate) fn modes(out: &ModesOut, format: Format) -> String {
    match format {
        Format::Json => json(out),
        Format::Csv => {
            let mut t = String::from("family,mode,frequency_hz\n");
            for (family, list) in [("bending", &out.bending_hz), ("torsion", &out.torsion_hz)] {
                for (k, f) in list.iter().enumerate() {
                    t += &format!("{family},{},{:e}\n", k + 1, unsigned_zero(*f));
                }
            }
            t
        }
        Format::Table => {
            let mut t = format!(
                "{:?}; system inertia I1 I2 I3 = {:.4} {:.4} {:.4} kg m^2\n{:>4} {:>14} {:>14}\n",
                out.discretisation,
                out.system_inertia_kg_m2[0],
                out.system_inertia_kg_m2[1],
                out.system_inertia_kg_m2[2],
                "mode",
                "bending [Hz]",
                "torsion [Hz]"
            );
            for k in 0..out.bending_hz.len().max(out.torsion_hz.len()) {
                let cell = |v: &[f64]| v.get(k).map_or(String::new(), |&x| num(x, 0, 6));
                t += &format!(
                    "{:>4} {:>14} {:>14}\n",
                    k + 1,
                    cell(&out.bending_hz),
                    cell(&out.torsion_hz)
                );
            }
            t
        }
    }
}

/// `fe simulate` as table or JSON.
pub(crate) fn simulate(r: &ExperimentResult, format: Format) -> String {
    if format == Format::Json {
        return json(r);
    }
    let q = &r.quarter_times_s;
    let row = |v: &[f64]| {
        v.iter()
            .map(|&t| num(t, 0, 4))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let energy = if r.options.damping_ratio > 0.0 {
        format!(
            "energy change {:.2e} (dissipated by the modal damping ratio {})",
            r.energy_drift,
            gyrobeam::numerics::compact(r.options.damping_ratio)
        )
    } else {
        format!("energy drift {:.2e}", r.energy_drift)
    };
    format!(
        "closed-form period {} s\nquarter-cycle times [s]\n  closed form: {}\n  bending (floating frame): {}\n  torsion (floating frame): {}\n  bending (inertial): {}\n  torsion (inertial): {}\n{energy}, angular momentum drift {:.2e}\n",
        num(r.closed_form_period_s, 0, 4),
        row(&q.closed_form),
        row(&q.bending),
        row(&q.torsion),
        row(&q.bending_inertial),
        row(&q.torsion_inertial),
        r.momentum_drift
    )
}

fn mode_name(m: &ModeRef) -> String {
    let f = match m.family {
        Family::Bending => 'B',
        Family::Torsion => 'T',
    };
    format!("{f}{}", m.number)
}

/// `fe truncation` as table or JSON.
pub(crate) fn truncation(r: &TruncationStudy, format: Format) -> String {
    if format == Format::Json {
        return json(r);
    }
    let c = &r.coupling;
    let mut t = format!(
        "spin {} rad/s, h = I_S spin = {:.4} kg m^2/s\ncoupling ranking (predicted relative Campbell shift s_i; strongest partner and its epsilon)\n",
        c.spin_rad_s, c.rotor_momentum_kg_m2_s
    );
    for m in c.ranking.iter().take(10) {
        let partner = m.strongest_partner.map_or(String::from("-"), |(p, e)| {
            format!("{} {:+.3e}", mode_name(&p), e)
        });
        t += &format!(
            "  {:>4} {:>10.4} Hz  s = {:+.3e}  rigid {:.3e}  partner {}\n",
            mode_name(&m.mode),
            m.mode.frequency_hz,
            m.predicted_shift,
            m.rigid_frequency_shift,
            partner
        );
    }
    t += &format!(
        "groups (|epsilon| >= {:e} or kappa >= 1), more than one mode:\n",
        r.options.tolerance
    );
    for g in r.groups.iter().filter(|g| g.len() > 1) {
        t += &format!(
            "  {}\n",
            g.iter().map(mode_name).collect::<Vec<_>>().join(" ")
        );
    }
    t += &format!(
        "full-model Campbell frequencies [Hz]: {}\n{:>5} {:>10} {:>12} {:>12} {:>12} {:>12}\n",
        r.reference_frequencies_hz
            .iter()
            .map(|f| format!("{f:.6}"))
            .collect::<Vec<_>>()
            .join(" "),
        "kept",
        "added",
        "max freq err",
        "predicted",
        "u1 err",
        "psi err"
    );
    for row in &r.rows {
        let (u, p) = row
            .response_error
            .map_or((String::from("-"), String::from("-")), |e| {
                (format!("{:.3e}", e[0]), format!("{:.3e}", e[1]))
            });
        t += &format!(
            "{:>5} {:>10} {:>12.3e} {:>12.3e} {:>12} {:>12}\n",
            row.kept,
            row.added
                .iter()
                .map(mode_name)
                .collect::<Vec<_>>()
                .join(","),
            row.max_frequency_error,
            row.predicted_error,
            u,
            p
        );
    }
    t
}
