//! Rate profiles of `simulate`: a rotor's relative spin or a CMG's commanded gimbal rate as
//! a function of time (step, ramp, sine, or a piecewise linear table read from CSV), with
//! its exact time integral from $t = 0$ (the commanded gimbal angle).

use std::cmp::Ordering;

use crate::error::{Param, StructureError};

/// A rate as a function of time \[rad/s\]: a rotor's relative spin, or a CMG's commanded
/// gimbal rate.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum SpinProfile {
    /// `from_rad_s` before `at_s`, `to_rad_s` from `at_s` on.
    Step {
        /// Speed before.
        from_rad_s: f64,
        /// Speed after.
        to_rad_s: f64,
        /// Time of the step \[s\].
        at_s: f64,
    },
    /// Linear from `from_rad_s` at $t = 0$ to `to_rad_s` at `end_s`, held after.
    Ramp {
        /// Start speed.
        from_rad_s: f64,
        /// End speed.
        to_rad_s: f64,
        /// End of the ramp \[s\] (positive).
        end_s: f64,
    },
    /// $\Omega = \bar\Omega + A\sin(2\pi f t)$.
    Sine {
        /// Mean speed.
        mean_rad_s: f64,
        /// Amplitude.
        amplitude_rad_s: f64,
        /// Frequency \[Hz\].
        frequency_hz: f64,
    },
    /// Piecewise linear through `(t_s, spin_rad_s)` points (increasing times), held
    /// constant outside.
    Table(Vec<(f64, f64)>),
    /// A [`SpinProfile::Table`] read from a CSV file: the same points, with the file and
    /// the 1-based line of each point, so that a refused value is named where it was
    /// written.
    File {
        /// The file as given.
        path: String,
        /// The `(t_s, spin_rad_s)` points.
        points: Vec<(f64, f64)>,
        /// The line of each point in the file.
        lines: Vec<usize>,
    },
}

/// Whether a CSV line is a header: every field starts with an ASCII letter or `_` and none
/// reads as a number (`inf`, `nan` are numbers, not names). A line that looks numeric but
/// does not parse (`0,1e6x`, `0;5`) is an error, never a header.
fn is_header(line: &str) -> bool {
    line.split(',').all(|f| {
        let f = f.trim();
        f.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') && f.parse::<f64>().is_err()
    })
}

fn num(field: &Param, s: &str) -> Result<f64, StructureError> {
    s.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| StructureError::Request {
            param: field.clone(),
            reason: format!("\"{s}\" is not a finite number"),
        })
}

impl SpinProfile {
    /// Parses `step:FROM:TO:AT_S`, `ramp:FROM:TO:END_S`, `sine:MEAN:AMP:FREQ_HZ` or
    /// `csv:PATH` (a file of `t_s,spin_rad_s` lines, blank lines skipped; the first
    /// non-blank line is a header if every field is a name: it starts with an ASCII letter
    /// or `_` and does not read as a number, so `inf` and `nan` are not names; any other
    /// line that does not read as two finite numbers, `0,1e6x` or `0;5`, is refused naming
    /// the file and line). `field` names the parameter in errors.
    pub fn parse(field: impl Into<Param>, text: &str) -> Result<Self, StructureError> {
        let field = &field.into();
        let bad = |reason: String| StructureError::Request {
            param: field.clone(),
            reason,
        };
        if let Some(path) = text.strip_prefix("csv:") {
            return Self::read_csv(field, path);
        }
        let parts: Vec<&str> = text.split(':').collect();
        if parts.len() != 4 {
            return Err(bad(format!(
                "\"{text}\": expected step:FROM:TO:AT_S, ramp:FROM:TO:END_S, sine:MEAN:AMP:FREQ_HZ or csv:PATH"
            )));
        }
        let (a, b, c) = (
            num(field, parts[1])?,
            num(field, parts[2])?,
            num(field, parts[3])?,
        );
        match parts[0] {
            "step" => Ok(SpinProfile::Step {
                from_rad_s: a,
                to_rad_s: b,
                at_s: c,
            }),
            "ramp" if c > 0.0 => Ok(SpinProfile::Ramp {
                from_rad_s: a,
                to_rad_s: b,
                end_s: c,
            }),
            "ramp" => Err(bad("ramp end time must be positive".into())),
            "sine" => Ok(SpinProfile::Sine {
                mean_rad_s: a,
                amplitude_rad_s: b,
                frequency_hz: c,
            }),
            other => Err(bad(format!(
                "unknown profile kind \"{other}\" (step, ramp, sine, csv)"
            ))),
        }
    }

    /// Reads a `csv:` table (at most [`MAX_FILE_BYTES`](crate::limits::MAX_FILE_BYTES)).
    fn read_csv(field: &Param, path: &str) -> Result<Self, StructureError> {
        let bad = |reason: String| StructureError::Request {
            param: field.clone(),
            reason,
        };
        let body = crate::limits::read_text(std::path::Path::new(path)).map_err(|message| {
            StructureError::Io {
                field: field.clone(),
                path: path.into(),
                message,
            }
        })?;
        let (mut points, mut lines) = (Vec::new(), Vec::new());
        let mut first = true;
        for (i, line) in body.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() {
                continue;
            }
            let header = first && is_header(line);
            first = false;
            if header {
                continue;
            }
            let cols: Vec<&str> = line.split(',').collect();
            let parsed = match cols[..] {
                [t, w] => num(field, t).and_then(|t| Ok((t, num(field, w)?))),
                _ => Err(bad(String::new())),
            };
            match parsed {
                Ok(p) => {
                    points.push(p);
                    lines.push(i + 1);
                }
                Err(e) => {
                    let why = match e {
                        StructureError::Request { reason, .. } if !reason.is_empty() => {
                            format!(" ({reason})")
                        }
                        _ => String::new(),
                    };
                    return Err(bad(format!(
                        "{path} line {}: expected t_s,spin_rad_s, two finite numbers{why}",
                        i + 1
                    )));
                }
            }
        }
        if points.is_empty() {
            return Err(bad(format!("{path}: no data lines")));
        }
        if let Some(k) = (1..points.len()).find(|&k| points[k].0 <= points[k - 1].0) {
            return Err(bad(format!(
                "{path} line {}: times must increase",
                lines[k]
            )));
        }
        Ok(SpinProfile::File {
            path: path.into(),
            points,
            lines,
        })
    }

    /// The first speed the profile names whose magnitude exceeds `limit_rad_s`, with where
    /// it was written (`TO = 1e20`, `p.csv line 3`): every speed a profile can reach is
    /// one it names (step FROM and TO, ramp FROM and TO, sine MEAN ± AMP, every table
    /// value), so a profile within the limit at these stays within it at every time.
    pub fn speed_above(&self, limit_rad_s: f64) -> Option<(String, f64)> {
        let named: Vec<(String, f64)> = match self {
            SpinProfile::Step {
                from_rad_s,
                to_rad_s,
                ..
            }
            | SpinProfile::Ramp {
                from_rad_s,
                to_rad_s,
                ..
            } => vec![("FROM".into(), *from_rad_s), ("TO".into(), *to_rad_s)],
            SpinProfile::Sine {
                mean_rad_s,
                amplitude_rad_s,
                ..
            } => vec![(
                "|MEAN| + |AMP|".into(),
                mean_rad_s.abs() + amplitude_rad_s.abs(),
            )],
            SpinProfile::Table(p) => p
                .iter()
                .enumerate()
                .map(|(k, &(t, w))| {
                    (
                        format!("point {} (t = {} s)", k + 1, gyrobeam_numerics::compact(t)),
                        w,
                    )
                })
                .collect(),
            SpinProfile::File {
                path,
                points,
                lines,
            } => points
                .iter()
                .zip(lines)
                .map(|(&(_, w), l)| (format!("{path} line {l}"), w))
                .collect(),
        };
        named
            .into_iter()
            .find(|(_, w)| !w.is_finite() || w.abs() > limit_rad_s)
    }

    /// Why the profile cannot be evaluated, if it cannot: a non-finite number, a ramp
    /// that does not end after $t = 0$, a table without points or with times that do not
    /// increase ([`SpinProfile::parse`] never builds one; a profile built in code may).
    pub fn defect(&self) -> Option<String> {
        let (values, points): (Vec<f64>, &[(f64, f64)]) = match self {
            SpinProfile::Step {
                from_rad_s,
                to_rad_s,
                at_s,
            } => (vec![*from_rad_s, *to_rad_s, *at_s], &[]),
            SpinProfile::Ramp {
                from_rad_s,
                to_rad_s,
                end_s,
            } => {
                if end_s.is_nan() || *end_s <= 0.0 {
                    return Some("ramp end time must be positive".into());
                }
                (vec![*from_rad_s, *to_rad_s, *end_s], &[])
            }
            SpinProfile::Sine {
                mean_rad_s,
                amplitude_rad_s,
                frequency_hz,
            } => (vec![*mean_rad_s, *amplitude_rad_s, *frequency_hz], &[]),
            SpinProfile::Table(p) | SpinProfile::File { points: p, .. } => {
                if p.is_empty() {
                    return Some("a table needs at least one point".into());
                }
                let increasing =
                    |w: &[(f64, f64)]| w[1].0.partial_cmp(&w[0].0) == Some(Ordering::Greater);
                if !p.windows(2).all(increasing) {
                    return Some("table times must increase".into());
                }
                (Vec::new(), p)
            }
        };
        let finite = values
            .iter()
            .chain(points.iter().flat_map(|(t, w)| [t, w]))
            .all(|v| v.is_finite());
        (!finite).then(|| "every number of a profile must be finite".to_string())
    }

    /// The speed at time `t_s`.
    pub fn at(&self, t_s: f64) -> f64 {
        match self {
            SpinProfile::Step {
                from_rad_s,
                to_rad_s,
                at_s,
            } => {
                if t_s < *at_s {
                    *from_rad_s
                } else {
                    *to_rad_s
                }
            }
            SpinProfile::Ramp {
                from_rad_s,
                to_rad_s,
                end_s,
            } => {
                let s = (t_s / end_s).clamp(0.0, 1.0);
                from_rad_s + (to_rad_s - from_rad_s) * s
            }
            SpinProfile::Sine {
                mean_rad_s,
                amplitude_rad_s,
                frequency_hz,
            } => {
                mean_rad_s
                    + amplitude_rad_s * (2.0 * std::f64::consts::PI * frequency_hz * t_s).sin()
            }
            SpinProfile::Table(p) | SpinProfile::File { points: p, .. } => {
                let (first, last) = (p[0], p[p.len() - 1]);
                if t_s <= first.0 {
                    return first.1;
                }
                if t_s >= last.0 {
                    return last.1;
                }
                let k = p.partition_point(|x| x.0 <= t_s);
                let (a, b) = (p[k - 1], p[k]);
                a.1 + (b.1 - a.1) * (t_s - a.0) / (b.0 - a.0)
            }
        }
    }

    /// $\int_0^{t} p(s)\,ds$ in closed form (negative `t_s` integrates backwards): the
    /// commanded gimbal angle of a gimbal-rate profile \[rad\].
    pub fn integral(&self, t_s: f64) -> f64 {
        match self {
            SpinProfile::Step {
                from_rad_s,
                to_rad_s,
                at_s,
            } => {
                // from on (-inf, at), to on [at, inf): the integral of each over [0, t].
                let before = t_s.min(*at_s) - 0.0f64.min(*at_s);
                let after = t_s.max(*at_s) - 0.0f64.max(*at_s);
                from_rad_s * before + to_rad_s * after
            }
            SpinProfile::Ramp {
                from_rad_s,
                to_rad_s,
                end_s,
            } => {
                let slope = (to_rad_s - from_rad_s) / end_s;
                let lin = |t: f64| from_rad_s * t + 0.5 * slope * t * t;
                if t_s <= 0.0 {
                    from_rad_s * t_s
                } else if t_s <= *end_s {
                    lin(t_s)
                } else {
                    lin(*end_s) + to_rad_s * (t_s - end_s)
                }
            }
            SpinProfile::Sine {
                mean_rad_s,
                amplitude_rad_s,
                frequency_hz,
            } => {
                let w = 2.0 * std::f64::consts::PI * frequency_hz;
                let osc = if w == 0.0 {
                    0.0
                } else {
                    // (1 - cos wt) / w = 2 sin^2(wt/2) / w, free of cancellation at small wt.
                    2.0 * (0.5 * w * t_s).sin().powi(2) / w
                };
                mean_rad_s * t_s + amplitude_rad_s * osc
            }
            SpinProfile::Table(p) | SpinProfile::File { points: p, .. } => {
                // Integral from the first point to t of the piecewise linear, held function.
                let from_first = |t: f64| -> f64 {
                    let (first, last) = (p[0], p[p.len() - 1]);
                    if t <= first.0 {
                        return first.1 * (t - first.0);
                    }
                    let mut acc = 0.0;
                    for w in p.windows(2) {
                        let (a, b) = (w[0], w[1]);
                        if t <= a.0 {
                            break;
                        }
                        let e = t.min(b.0);
                        let ve = a.1 + (b.1 - a.1) * (e - a.0) / (b.0 - a.0);
                        acc += 0.5 * (a.1 + ve) * (e - a.0);
                    }
                    if t > last.0 {
                        acc += last.1 * (t - last.0);
                    }
                    acc
                };
                from_first(t_s) - from_first(0.0)
            }
        }
    }
}
