//! Readers of the files an `imported` structure points at: Matrix Market coordinate
//! matrices (real or integer, symmetric or general) and the `dofs.csv` table
//! (`node,dof,x_m,y_m,z_m`, one row per matrix row), the same formats
//! [`crate::export_files`] writes. Every error names the model key, the file and the line.

use std::collections::HashMap;

use crate::sparse::CsrMatrix;
use crate::spec::Dof;
use crate::StructureError;

/// Relative tolerance of the symmetry check of a `general` matrix: $|a_{ij} - a_{ji}| \le
/// 10^{-10} \max |a|$.
pub const SYMMETRY_TOLERANCE: f64 = 1e-10;

/// One row of `dofs.csv`: the coordinate of one matrix row.
#[derive(Debug, Clone, PartialEq)]
pub struct DofRow {
    /// Node name.
    pub node: String,
    /// Which of the node's six global degrees of freedom.
    pub dof: Dof,
    /// Position of the node \[m\].
    pub position_m: [f64; 3],
    /// Line of the row in the file (1-based).
    pub line: usize,
}

fn bad(field: &str, file: &str, line: usize, reason: impl std::fmt::Display) -> StructureError {
    StructureError::invalid(field, format!("{file} line {line}: {reason}"))
}

/// Reads a symmetric real matrix from Matrix Market coordinate text. `field` is the model
/// key (e.g. `imported.mass_matrix`) and `file` the file name, both for the error line.
/// A `symmetric` file stores one triangle (either; each off-diagonal entry is mirrored); a
/// `general` file must be symmetric within [`SYMMETRY_TOLERANCE`], and the first entry that
/// breaks it is named. Duplicate entries are summed.
///
/// ```
/// use gyrobeam_structure::read_matrix_market;
/// let k = read_matrix_market("%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n1 1 2\n2 1 -1\n2 2 2\n", "K", "K.mtx").unwrap();
/// assert_eq!(k.get(0, 1), -1.0);
/// let e = read_matrix_market("%%MatrixMarket matrix coordinate real general\n2 2 2\n1 2 1\n2 1 3\n", "K", "K.mtx").unwrap_err();
/// assert_eq!(e.to_string(), "K: K.mtx line 3: entry (1, 2) = 1e0 but (2, 1) = 3e0: not symmetric");
/// ```
pub fn read_matrix_market(
    text: &str,
    field: &str,
    file: &str,
) -> Result<CsrMatrix, StructureError> {
    read_matrix_market_sized(text, field, file).map(|(a, _)| a)
}

/// [`read_matrix_market`], also returning the line number of the size line.
pub(crate) fn read_matrix_market_sized(
    text: &str,
    field: &str,
    file: &str,
) -> Result<(CsrMatrix, usize), StructureError> {
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
    let (_, header) = lines.next().ok_or_else(|| {
        bad(
            field,
            file,
            1,
            "empty file (expected a %%MatrixMarket header)",
        )
    })?;
    let words: Vec<String> = header.split_whitespace().map(str::to_lowercase).collect();
    if words.len() != 5 || words[0] != "%%matrixmarket" || words[1] != "matrix" {
        return Err(bad(
            field,
            file,
            1,
            format!("not a Matrix Market matrix header: \"{header}\""),
        ));
    }
    if words[2] != "coordinate" {
        return Err(bad(
            field,
            file,
            1,
            format!("format \"{}\": only coordinate is read", words[2]),
        ));
    }
    if words[3] != "real" && words[3] != "integer" {
        return Err(bad(
            field,
            file,
            1,
            format!("field \"{}\": only real or integer is read", words[3]),
        ));
    }
    let symmetric = match words[4].as_str() {
        "symmetric" => true,
        "general" => false,
        s => {
            return Err(bad(
                field,
                file,
                1,
                format!("symmetry \"{s}\": only symmetric or general is read"),
            ))
        }
    };
    let mut data = lines.filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('%'));
    let (size_line, size) = data
        .next()
        .ok_or_else(|| bad(field, file, 2, "no size line (rows columns entries)"))?;
    let counts: Vec<Option<usize>> = size.split_whitespace().map(|w| w.parse().ok()).collect();
    let (n, m, nnz) = match counts[..] {
        [Some(n), Some(m), Some(nnz)] => (n, m, nnz),
        _ => {
            return Err(bad(
                field,
                file,
                size_line,
                format!("size line \"{size}\" is not three counts"),
            ))
        }
    };
    if n != m {
        return Err(bad(
            field,
            file,
            size_line,
            format!("{n} x {m} is not square"),
        ));
    }
    if n == 0 {
        return Err(bad(field, file, size_line, "the matrix is empty"));
    }
    // The size line is checked against what the file can hold before it sizes anything:
    // an entry line is at least 6 bytes ("1 1 0\n"), a matrix at most n^2 entries (the
    // lower triangle when symmetric), the order at most the mesh limit.
    if n > crate::limits::MAX_DOF {
        return Err(bad(
            field,
            file,
            size_line,
            format!(
                "order {n} exceeds the limit of {} coordinates (README: Input domain)",
                crate::limits::MAX_DOF
            ),
        ));
    }
    let most = if symmetric { n * (n + 1) / 2 } else { n * n };
    if nnz > most {
        return Err(bad(
            field,
            file,
            size_line,
            format!("{nnz} entries declared, more than a {n} x {n} matrix holds ({most})"),
        ));
    }
    if nnz > text.len() / 6 {
        return Err(bad(
            field,
            file,
            size_line,
            format!(
                "{nnz} entries declared, more than the file's {} bytes can hold",
                text.len()
            ),
        ));
    }
    let mut entries: Vec<(usize, usize, f64, usize)> = Vec::with_capacity(nnz);
    for (line, l) in data {
        if entries.len() == nnz {
            return Err(bad(
                field,
                file,
                line,
                format!("more entries than the {nnz} the size line declares"),
            ));
        }
        let w: Vec<&str> = l.split_whitespace().collect();
        if w.len() != 3 {
            return Err(bad(
                field,
                file,
                line,
                format!("\"{}\" is not `row column value`", l.trim()),
            ));
        }
        let index = |s: &str, what: &str| -> Result<usize, StructureError> {
            match s.parse::<usize>() {
                Ok(i) if (1..=n).contains(&i) => Ok(i - 1),
                _ => Err(bad(
                    field,
                    file,
                    line,
                    format!("{what} index \"{s}\" outside 1..={n}"),
                )),
            }
        };
        let (r, c) = (index(w[0], "row")?, index(w[1], "column")?);
        let v: f64 = match w[2].parse::<f64>() {
            Ok(v) if v.is_finite() => v,
            _ => {
                return Err(bad(
                    field,
                    file,
                    line,
                    format!("value \"{}\" is not a finite number", w[2]),
                ))
            }
        };
        entries.push((r, c, v, line));
    }
    if entries.len() < nnz {
        return Err(bad(
            field,
            file,
            text.lines().count(),
            format!("{} entries, the size line declares {nnz}", entries.len()),
        ));
    }
    let mut triplets = Vec::with_capacity(2 * entries.len());
    if symmetric {
        let lower = entries.iter().any(|&(r, c, _, _)| r > c);
        if let Some(&(r, c, _, line)) = entries.iter().find(|&&(r, c, _, _)| lower && r < c) {
            return Err(bad(
                field,
                file,
                line,
                format!("entry ({}, {}) above the diagonal of a symmetric file that also stores entries below it", r + 1, c + 1),
            ));
        }
        for &(r, c, v, _) in &entries {
            triplets.push((r, c, v));
            if r != c {
                triplets.push((c, r, v));
            }
        }
        return Ok((CsrMatrix::from_triplets(n, triplets), size_line));
    }
    let mut sum: HashMap<(usize, usize), (f64, usize)> = HashMap::new();
    let mut scale = 0.0_f64;
    for &(r, c, v, line) in &entries {
        let e = sum.entry((r, c)).or_insert((0.0, line));
        e.0 += v;
        triplets.push((r, c, v));
    }
    for &(v, _) in sum.values() {
        scale = scale.max(v.abs());
    }
    let mut worst: Option<(usize, usize, f64, f64, usize)> = None;
    for (&(r, c), &(v, line)) in &sum {
        let t = sum.get(&(c, r)).map_or(0.0, |x| x.0);
        if (v - t).abs() > SYMMETRY_TOLERANCE * scale && worst.is_none_or(|w| line < w.4) {
            worst = Some((r, c, v, t, line));
        }
    }
    if let Some((r, c, v, t, line)) = worst {
        return Err(bad(
            field,
            file,
            line,
            format!(
                "entry ({}, {}) = {v:e} but ({}, {}) = {t:e}: not symmetric",
                r + 1,
                c + 1,
                c + 1,
                r + 1
            ),
        ));
    }
    Ok((CsrMatrix::from_triplets(n, triplets), size_line))
}

/// Reads `dofs.csv`: the header `node,dof,x_m,y_m,z_m`, then one row per matrix row with a
/// `dof` of `ux uy uz rx ry rz`. Refuses duplicate (node, dof) rows and a node given two
/// positions.
///
/// ```
/// use gyrobeam_structure::read_dof_table;
/// let rows = read_dof_table("node,dof,x_m,y_m,z_m\na,ux,0,0,1\na,rz,0,0,1\n", "dofs", "dofs.csv").unwrap();
/// assert_eq!(rows.len(), 2);
/// let e = read_dof_table("node,dof,x_m,y_m,z_m\na,ux,0,0,1\na,ux,0,0,1\n", "dofs", "dofs.csv").unwrap_err();
/// assert_eq!(e.to_string(), "dofs: dofs.csv line 3: duplicate row (a, ux), first at line 2");
/// ```
pub fn read_dof_table(text: &str, field: &str, file: &str) -> Result<Vec<DofRow>, StructureError> {
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
    match lines.next() {
        Some((_, h)) if h.trim().replace(' ', "") == "node,dof,x_m,y_m,z_m" => {}
        Some((_, h)) => {
            return Err(bad(
                field,
                file,
                1,
                format!("header \"{h}\", expected node,dof,x_m,y_m,z_m"),
            ))
        }
        None => {
            return Err(bad(
                field,
                file,
                1,
                "empty file (expected the header node,dof,x_m,y_m,z_m)",
            ))
        }
    }
    let mut rows = Vec::new();
    let mut seen: HashMap<(String, Dof), usize> = HashMap::new();
    let mut where_: HashMap<String, ([f64; 3], usize)> = HashMap::new();
    for (line, l) in lines {
        if l.trim().is_empty() {
            continue;
        }
        let w: Vec<&str> = l.split(',').map(str::trim).collect();
        if w.len() != 5 {
            return Err(bad(
                field,
                file,
                line,
                format!("{} columns, expected 5", w.len()),
            ));
        }
        if w[0].is_empty() {
            return Err(bad(field, file, line, "empty node name"));
        }
        if w[1] == "gimbal" {
            return Err(bad(
                field,
                file,
                line,
                format!("\"{},gimbal\" is a CMG's gimbal angle, not structure: import the structure-only export (what `gyrobeam matrices` writes with its structure-only option) and attach the CMG under `cmgs`", w[0]),
            ));
        }
        let dof = Dof::parse(w[1]).ok_or_else(|| {
            bad(
                field,
                file,
                line,
                format!("unknown dof \"{}\" (one of ux uy uz rx ry rz)", w[1]),
            )
        })?;
        let mut p = [0.0; 3];
        for k in 0..3 {
            p[k] = match w[2 + k].parse::<f64>() {
                Ok(v) if v.is_finite() => v,
                _ => {
                    return Err(bad(
                        field,
                        file,
                        line,
                        format!(
                            "{} \"{}\" is not a finite number",
                            ["x_m", "y_m", "z_m"][k],
                            w[2 + k]
                        ),
                    ))
                }
            };
        }
        if let Some(first) = seen.insert((w[0].to_string(), dof), line) {
            return Err(bad(
                field,
                file,
                line,
                format!("duplicate row ({}, {}), first at line {first}", w[0], w[1]),
            ));
        }
        match where_.get(w[0]) {
            Some(&(q, first)) if q.iter().zip(&p).any(|(a, b)| (a - b).abs() > 0.0) => {
                return Err(bad(
                    field,
                    file,
                    line,
                    format!("node {} at {p:?}, but at {q:?} on line {first}", w[0]),
                ))
            }
            Some(_) => {}
            None => {
                where_.insert(w[0].to_string(), (p, line));
            }
        }
        rows.push(DofRow {
            node: w[0].to_string(),
            dof,
            position_m: p,
            line,
        });
    }
    if rows.is_empty() {
        return Err(bad(field, file, 1, "no rows after the header"));
    }
    Ok(rows)
}
