//! Finite-element natural frequencies against the closed form of `gyrobeam_campbell`:
//! a built-in discretisation swept over spins, or frequencies computed elsewhere and read
//! from a CSV file (`spin_rad_s,mode,frequency_hz` with a header, columns in any order).

use gyrobeam_pde::Model;

use crate::{FeError, StructuralModel};

/// One natural frequency of an FE model, as read from a results file.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FeFrequency {
    /// Spin rate \[rad/s\].
    pub spin_rad_s: f64,
    /// Mode number, 1-based (1 = nutation branch).
    pub mode: usize,
    /// Frequency \[Hz\].
    pub frequency_hz: f64,
}

/// One compared frequency.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ValidationRow {
    /// Spin rate \[rad/s\].
    pub spin_rad_s: f64,
    /// Mode number.
    pub mode: usize,
    /// FE frequency \[Hz\].
    pub fe_hz: f64,
    /// Closed-form frequency \[Hz\].
    pub closed_form_hz: f64,
    /// $|f_{FE} - f|/f$, or $|f_{FE}|$ \[Hz\] where the closed form is 0 Hz.
    pub rel_error: f64,
}

/// The comparison, in the JSON contract of `gyrobeam validate --format json`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Validation {
    /// Every compared frequency.
    pub rows: Vec<ValidationRow>,
    /// The largest relative error.
    pub max_rel_error: f64,
    /// The tolerance checked, if any.
    pub tol: Option<f64>,
    /// Whether `max_rel_error <= tol` (true without a tolerance).
    pub pass: bool,
}

/// The most modes one validation against the closed form compares (`gyrobeam validate
/// --modes`, `Model.validate` in Python).
pub const MAX_VALIDATE_MODES: usize = 1000;

/// Largest mode number accepted in a results file.
pub const MAX_MODE: usize = 100_000;

/// Reads FE results: a header naming `spin_rad_s`, `mode` and `frequency_hz` (any order,
/// other columns ignored), then one frequency per line; blank lines and `#` comments
/// (anywhere) are skipped, and a file with no data line is refused. Errors name the line,
/// counted from the first line of the text.
pub fn read_fe_frequencies_csv(text: &str) -> Result<Vec<FeFrequency>, FeError> {
    let err = |line: usize, message: String| FeError::Csv { line, message };
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (header_index, header) = lines
        .next()
        .ok_or_else(|| err(0, "empty file".to_string()))?;
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    let find = |name: &str| {
        cols.iter()
            .position(|c| *c == name)
            .ok_or_else(|| err(header_index + 1, format!("header lacks column {name}")))
    };
    let (cs, cm, cf) = (find("spin_rad_s")?, find("mode")?, find("frequency_hz")?);
    let mut out = Vec::new();
    for (i, line) in lines {
        let n = i + 1;
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        let get = |c: usize, name: &str| {
            f.get(c)
                .copied()
                .ok_or_else(|| err(n, format!("missing {name}")))
        };
        let spin_rad_s = get(cs, "spin_rad_s")?
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| err(n, "bad spin_rad_s".to_string()))?;
        let mode = get(cm, "mode")?
            .parse()
            .ok()
            .filter(|m| (1..=MAX_MODE).contains(m))
            .ok_or_else(|| err(n, "bad mode".to_string()))?;
        let frequency_hz = get(cf, "frequency_hz")?
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| err(n, "bad frequency_hz".to_string()))?;
        out.push(FeFrequency {
            spin_rad_s,
            mode,
            frequency_hz,
        });
    }
    if out.is_empty() {
        return Err(err(0, "no data lines after the header".to_string()));
    }
    Ok(out)
}

fn check_tol(tol: Option<f64>) -> Result<(), FeError> {
    match tol {
        Some(t) if !(t.is_finite() && t >= 0.0) => Err(FeError::InvalidArgument {
            name: "tol",
            value: t,
            requirement: "finite and >= 0",
        }),
        _ => Ok(()),
    }
}

fn rel(fe: f64, cf: f64) -> f64 {
    if cf > 0.0 {
        (fe - cf).abs() / cf
    } else {
        fe.abs()
    }
}

fn finish(rows: Vec<ValidationRow>, tol: Option<f64>) -> Validation {
    let max = rows.iter().map(|r| r.rel_error).fold(0.0, f64::max);
    Validation {
        rows,
        max_rel_error: max,
        tol,
        pass: tol.is_none_or(|t| max <= t),
    }
}

/// Compares FE results `data` with the closed form of `model`, spin by spin (ascending).
pub fn validate_frequencies(
    model: &Model,
    data: &[FeFrequency],
    tol: Option<f64>,
) -> Result<Validation, FeError> {
    check_tol(tol)?;
    let mut order: Vec<usize> = (0..data.len()).collect();
    order.sort_by(|&a, &b| data[a].spin_rad_s.total_cmp(&data[b].spin_rad_s));
    let mut rows = Vec::with_capacity(data.len());
    let mut start = 0;
    while start < order.len() {
        let spin = data[order[start]].spin_rad_s;
        let end = start
            + order[start..]
                .iter()
                .take_while(|&&i| data[i].spin_rad_s.total_cmp(&spin).is_eq())
                .count();
        let group = &order[start..end];
        let nmax = group.iter().map(|&i| data[i].mode).max().unwrap_or(1);
        let cf = gyrobeam_campbell::natural_frequencies(model, spin, nmax)?;
        for &i in group {
            let d = data[i];
            let c = cf[d.mode - 1].frequency_hz;
            rows.push(ValidationRow {
                spin_rad_s: spin,
                mode: d.mode,
                fe_hz: d.frequency_hz,
                closed_form_hz: c,
                rel_error: rel(d.frequency_hz, c),
            });
        }
        start = end;
    }
    Ok(finish(rows, tol))
}

/// Compares the first `modes` frequencies of the discretisation `s` with the closed form
/// of its model at each of `spins_rad_s`.
pub fn validate_discretisation(
    s: &StructuralModel,
    spins_rad_s: &[f64],
    modes: usize,
    tol: Option<f64>,
) -> Result<Validation, FeError> {
    check_tol(tol)?;
    let fe = crate::campbell(s, spins_rad_s, modes)?;
    let mut rows = Vec::with_capacity(spins_rad_s.len() * modes);
    for (j, &spin) in spins_rad_s.iter().enumerate() {
        let cf = gyrobeam_campbell::natural_frequencies(&s.model, spin, modes)?;
        for k in 0..modes {
            rows.push(ValidationRow {
                spin_rad_s: spin,
                mode: k + 1,
                fe_hz: fe.frequency_hz[j][k],
                closed_form_hz: cf[k].frequency_hz,
                rel_error: rel(fe.frequency_hz[j][k], cf[k].frequency_hz),
            });
        }
    }
    Ok(finish(rows, tol))
}
