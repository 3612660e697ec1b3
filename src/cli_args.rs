//! Arguments shared by the subcommands: the output format, the `--config/--format/--out`
//! group, and value parsers (clap names the flag in its error line).

use clap::ValueEnum;
use gyrobeam::campbell::SpinSpec;

/// Output format of every subcommand.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub(crate) enum Format {
    /// Human-readable table.
    Table,
    /// One JSON object.
    Json,
    /// Comma-separated values with a header.
    Csv,
}

/// The options every computing subcommand shares.
#[derive(clap::Args, Debug)]
pub(crate) struct Io {
    /// Model file (JSON, see `gyrobeam model --default`); the thesis' model if absent.
    #[arg(long)]
    pub config: Option<String>,
    #[command(flatten)]
    pub output: Output,
}

/// Where and how a subcommand writes its result.
#[derive(clap::Args, Debug)]
pub(crate) struct Output {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write to this file instead of standard output.
    #[arg(long)]
    pub out: Option<String>,
}

/// A spin specification: W, or START:STOP:COUNT.
pub(crate) fn parse_spin(s: &str) -> Result<SpinSpec, String> {
    SpinSpec::parse(s).map_err(|e| e.to_string())
}

/// A finite number.
pub(crate) fn finite(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("{s:?} is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!(
            "must be finite, got {}",
            gyrobeam::numerics::compact(v)
        ))
    }
}

/// A finite number > 0.
pub(crate) fn positive(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!(
            "must be > 0, got {}",
            gyrobeam::numerics::compact(v)
        ))
    }
}

/// A time-history CSV: `header`, then one row per sample with the `plain` columns in
/// shortest round-trip form and the `sci` columns in exponential form (signed zeros printed
/// as 0). Every column has the same length.
pub(crate) fn history_csv(header: &str, plain: &[&[f64]], sci: &[&[f64]]) -> String {
    let z = crate::cli_campbell::unsigned_zero;
    let n = plain.first().or(sci.first()).map_or(0, |c| c.len());
    let mut s = format!("{header}\n");
    for k in 0..n {
        let cells = plain
            .iter()
            .map(|c| format!("{}", z(c[k])))
            .chain(sci.iter().map(|c| format!("{:e}", z(c[k]))));
        s.push_str(&cells.collect::<Vec<_>>().join(","));
        s.push('\n');
    }
    s
}
