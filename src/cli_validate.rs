//! `gyrobeam validate`: FE natural frequencies against the closed form (the beam) or the
//! exact dynamic-stiffness method (a structure file).

use clap::Args;
use gyrobeam::campbell::SpinSpec;
use gyrobeam::fe::validation::{
    read_fe_frequencies_csv, validate_discretisation, validate_frequencies, Validation,
};
use gyrobeam::fe::{consistent_model, FeError};
use gyrobeam_exact::{validate_mesh, ExactError, MeshValidation};
use gyrobeam_structure as st;

use crate::cli_args::parse_spin;
use crate::cli_campbell::unsigned_zero;
use crate::cli_fe::fe_failure;
use crate::{emit, load_model, Failure, Format, Io};

/// Arguments of `gyrobeam validate`.
#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// Consistent elements of the built-in FE model (ignored with --against); for a
    /// structure file (--config), the elements of every beam.
    #[arg(long, default_value_t = 200, value_parser = clap::value_parser!(u32).range(1..=gyrobeam::fe::MAX_ELEMENTS as i64))]
    elements: u32,
    /// Spin rate(s) [rad/s]: W, or START:STOP:COUNT (ignored with --against).
    #[arg(long, default_value = "10:3000:5", value_parser = parse_spin, allow_hyphen_values = true)]
    spin: SpinSpec,
    /// Number of modes (ignored with --against).
    #[arg(long, default_value_t = 6, value_parser = clap::value_parser!(u32).range(1..=gyrobeam::fe::validation::MAX_VALIDATE_MODES as i64))]
    modes: u32,
    /// Check these FE results instead: CSV `spin_rad_s,mode,frequency_hz` with header.
    #[arg(long)]
    against: Option<String>,
    /// Exit with status 1 if any relative error exceeds this.
    #[arg(long)]
    tol: Option<f64>,
    #[command(flatten)]
    io: Io,
}

/// One compared frequency: spin [rad/s], mode, FE [Hz], reference [Hz], relative error.
type Row = (f64, usize, f64, f64, f64);

/// The CSV or table of a comparison against a reference method; `reference` is its CSV
/// column and table header, `heading` a first table line (may be empty).
fn comparison_text(
    rows: &[Row],
    reference: (&str, &str),
    heading: &str,
    max_rel_error: f64,
    tol: Option<f64>,
    pass: bool,
    csv: bool,
) -> String {
    if csv {
        let mut t = format!("spin_rad_s,mode,fe_hz,{},rel_error\n", reference.0);
        for &(spin, mode, fe, r, e) in rows {
            t += &format!("{},{mode},{fe:e},{r:e},{e:e}\n", unsigned_zero(spin));
        }
        return t;
    }
    let mut t = format!(
        "{heading}{:>12} {:>5} {:>16} {:>16} {:>10}\n",
        "spin [rad/s]", "mode", "FE [Hz]", reference.1, "rel error"
    );
    for &(spin, mode, fe, r, e) in rows {
        t += &format!(
            "{:>12.4} {mode:>5} {fe:>16.9} {r:>16.9} {e:>10.2e}\n",
            unsigned_zero(spin)
        );
    }
    t += &format!(
        "max relative error {max_rel_error:.3e}{}\n",
        match tol {
            Some(tol) => format!(" (tol {tol:e}: {})", if pass { "pass" } else { "FAIL" }),
            None => String::new(),
        }
    );
    t
}

fn text(v: &Validation, format: Format) -> String {
    if format == Format::Json {
        return crate::cli_io::json_text(v, false);
    }
    let rows: Vec<Row> = v
        .rows
        .iter()
        .map(|r| (r.spin_rad_s, r.mode, r.fe_hz, r.closed_form_hz, r.rel_error))
        .collect();
    let reference = ("closed_form_hz", "closed [Hz]");
    let csv = format == Format::Csv;
    comparison_text(&rows, reference, "", v.max_rel_error, v.tol, v.pass, csv)
}

fn structure_text(v: &MeshValidation, format: Format) -> String {
    if format == Format::Json {
        return crate::cli_io::json_text(v, false);
    }
    let rows: Vec<Row> = v
        .rows
        .iter()
        .map(|r| (r.spin_rad_s, r.mode, r.fe_hz, r.exact_hz, r.rel_error))
        .collect();
    let heading = format!(
        "FE with {} elements per beam ({} frozen modes) against the exact method\n",
        v.elements, v.frozen_modes
    );
    let csv = format == Format::Csv;
    let reference = ("exact_hz", "exact [Hz]");
    comparison_text(
        &rows,
        reference,
        &heading,
        v.max_rel_error,
        v.tol,
        v.pass,
        csv,
    )
}

/// `gyrobeam validate --config STRUCTURE`: the FE mesh against the exact frequencies.
fn run_structure(a: &ValidateArgs, model: &st::StructureModel) -> Result<bool, Failure> {
    if a.against.is_some() {
        return Err(Failure(
            "--against: only for the beam model (a structure is checked against the exact method)"
                .into(),
        ));
    }
    let v = validate_mesh(
        model,
        a.elements as usize,
        a.spin.values(),
        a.modes as usize,
        &st::FeOptions::default(),
        a.tol,
    )
    .map_err(|e| match e {
        ExactError::Unsupported { .. } => Failure(format!("--config: {e}")),
        other => Failure(other.to_string()),
    })?;
    crate::cli_structure::say_read(model);
    emit(&a.io.output.out, &structure_text(&v, a.io.output.format))?;
    Ok(v.pass)
}

/// Runs `gyrobeam validate`; returns whether the tolerance (if any) held.
pub fn run(a: ValidateArgs) -> Result<bool, Failure> {
    if let Some(m) = crate::cli_structure::structure_config(&a.io.config)? {
        return run_structure(&a, &m);
    }
    let model = load_model(&a.io.config)?;
    let v = match &a.against {
        Some(path) => {
            let csv = std::fs::read_to_string(path)
                .map_err(|e| Failure(format!("--against {path}: {e}")))?;
            let data = read_fe_frequencies_csv(&csv).map_err(|e| match e {
                FeError::Csv { line: 0, .. } => Failure(format!("--against {path}: {e}")),
                other => Failure(format!("--against {path} {other}")),
            })?;
            validate_frequencies(&model, &data, a.tol)
        }
        None => {
            let s = consistent_model(&model, a.elements as usize).map_err(fe_failure)?;
            validate_discretisation(&s, a.spin.values(), a.modes as usize, a.tol)
        }
    }
    .map_err(fe_failure)?;
    emit(&a.io.output.out, &text(&v, a.io.output.format))?;
    Ok(v.pass)
}
