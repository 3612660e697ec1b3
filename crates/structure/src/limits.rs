//! Request-size limits of the structure solvers, each checked before the work it bounds
//! starts and refused in one line naming the option or field and the limit.
//!
//! Each limit is sized so that a request just inside it finishes within about 10 s in a
//! release build on a 2-core machine (the measurements are in the README, "Input domain").
//! The work of a finite-element analysis is estimated from its sizes: the frozen-mode setup
//! (shift-invert Lanczos with full reorthogonalisation) costs about
//! $n_{dof}\,n_{keep}^2$ and a sweep about $n_{speeds}\,n_r^3$ ($n_r$ reduced coordinates:
//! one dense skew eigenproblem per speed); the exact method costs about
//! $n_{roots}\,n_e^3$ ($n_e$ the order of its dynamic matrix, one dense $LDL^H$ per
//! evaluation and several evaluations per root).

use crate::StructureError;

/// The most finite-element coordinates a structure model may have (6 per mesh node, plus
/// one per CMG gimbal; beams add `elements - 1` interior mesh nodes each). Refused at
/// validation naming the beam with the most `elements`. At 30,006 coordinates (the L-frame
/// at 2,500 elements per member) a 101-speed x 20-mode Campbell took 3.8 s and 221 MB,
/// `frf` 3.5 s, `simulate` 2.7 s, `matrices` 0.2 s (release, idle machine); the setup and
/// sweep limits below bound the modes and speeds asked of such a mesh.
pub const MAX_DOF: usize = 32_000;

/// The most (rotors + CMGs) x coordinates of a structure model: each spinning part's
/// gyroscopic matrix $G_r$ is kept over every coordinate (8 bytes of row pointers a
/// coordinate), so 20,000 CMGs on one node (20,018 coordinates) asked for 3.2 GB before
/// any check. $2\cdot10^7$ is 160 MB: 600 parts on the largest mesh ([`MAX_DOF`]).
/// Refused at validation naming `cmgs` or `rotors`.
pub const MAX_PART_COORDINATES: usize = 20_000_000;

/// The most off-diagonal entries of the sparse factor of a structure's $K + \sigma M$ (its
/// fill from the mesh's connectivity, [`crate::SparseLdlt::factor_size`]): $2\cdot10^7$,
/// 320 MB ($LDL^T$) or 480 MB (the LU of `simulate`). Frames stay far below it (a
/// 5,000-spoke star: 255,015; the 30,006-coordinate L-frame: about 255,000); a mesh whose
/// members couple almost every node to every other would fill the factor and is refused
/// naming `beams` before anything is factored.
pub const MAX_FACTOR_ENTRIES: usize = 20_000_000;

/// The most multiply-adds of one sparse factorisation of a structure's $K + \sigma M$
/// ($\sum_k c_k^2$ over its column counts): $2\cdot10^9$, about a second (the frozen
/// modes factor a few times). A 5,000-spoke star needs about $10^6$, the 30,006-coordinate
/// L-frame about $3\cdot10^6$. Refused naming `beams` with [`MAX_FACTOR_ENTRIES`].
pub const MAX_FACTOR_WORK: f64 = 2e9;

/// The largest frozen-mode setup of one finite-element analysis:
/// coordinates x (kept modes + attachment vectors)^2 (6,007 coordinates with 256 vectors,
/// 3.9e8, took 4.3 s CPU under load; with 310 vectors 6.4 s).
pub const MAX_SETUP_WORK: f64 = 4e8;

/// The largest finite-element sweep: speeds x (reduced coordinates)^3 (3,500 speeds of the
/// 75-coordinate tripod reduction, 1.5e9, took 7.7 s CPU under load).
pub const MAX_SWEEP_WORK: f64 = 1e9;

/// The largest exact-method request: roots x max(one evaluation's work, 40^3), the work the
/// cube of the dense dynamic matrix's order or the node-block factor's equivalent (31,000
/// roots of the tripod, 2e9, took 6.3 s CPU under load).
pub const MAX_EXACT_WORK: f64 = 1.5e9;

/// The largest spinning-part speed relative to the structure, as a ratio: every driven rotor
/// or CMG must keep $I_S|\Omega|/I_T$ (its gyroscopic frequency) within this many times the
/// highest frequency scale of the structure's beams ($\sqrt{EA/m}/L$, $\sqrt{GJ/I_P}/L$,
/// $\sqrt{EI/m}/L^2$). Beyond about $10^{11}$ the gyroscopic terms swamp the stiffness in
/// `f64` (the finite-element nutation root is lost first, the exact frequencies drift next);
/// at this ratio every example model agrees with its $10^{-2}$-smaller-speed frequencies.
pub const MAX_GYROSCOPIC_RATIO: f64 = 1e10;

/// The largest input file read (model files, imported matrices, dof tables, profiles), in
/// bytes: 256 MiB holds a Matrix Market stiffness of a 32,000-coordinate mesh many times
/// over; a larger file, or an endless one (`/dev/zero`), is refused after reading this much.
pub const MAX_FILE_BYTES: u64 = 256 << 20;

/// Reads a text file of at most [`MAX_FILE_BYTES`]; the error is the message to show
/// after the file's name (`No such file or directory (os error 2)`, `larger than ...`).
pub fn read_text(path: &std::path::Path) -> Result<String, String> {
    use std::io::Read;
    let f = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let mut bytes = Vec::new();
    f.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(format!(
            "larger than the limit of {} MiB for an input file (README: Input domain)",
            MAX_FILE_BYTES >> 20
        ));
    }
    String::from_utf8(bytes).map_err(|_| "stream did not contain valid UTF-8".to_string())
}

/// Refuses a work estimate above its limit: `what` says what was counted, `hint` how to
/// reduce it.
pub fn check_work(
    param: impl Into<crate::Param>,
    what: &str,
    work: f64,
    limit: f64,
    hint: &str,
) -> Result<(), StructureError> {
    if work <= limit {
        Ok(())
    } else {
        Err(StructureError::Request {
            param: param.into(),
            reason: format!(
                "{what} = {work:.2e} exceeds the limit of {limit:.1e} ({hint}; README: Input domain)"
            ),
        })
    }
}

/// Refuses a factor of `entries` off-diagonal entries and `work` multiply-adds above
/// [`MAX_FACTOR_ENTRIES`] or [`MAX_FACTOR_WORK`], naming `beams`; `what` says what couples
/// densely ("the mesh", "the nodes") and `about` whether the numbers are estimates.
pub(crate) fn check_factor(
    entries: usize,
    work: f64,
    what: &str,
    about: &str,
) -> Result<(), crate::StructureError> {
    if entries > MAX_FACTOR_ENTRIES || work > MAX_FACTOR_WORK {
        return Err(crate::StructureError::invalid(
            "beams",
            format!(
                "the members couple {what} so densely that the mesh's factor would hold \
                 {about}{entries} entries and take {} multiply-adds, above the limits of \
                 {MAX_FACTOR_ENTRIES} and {} (README: Input domain)",
                gyrobeam_numerics::compact(work),
                gyrobeam_numerics::compact(MAX_FACTOR_WORK)
            ),
        ));
    }
    Ok(())
}

/// How a work message names the passes over the speeds asked for: nothing for one pass,
/// " x 3 (the orders search)" for a critical-speed search's extra evaluations.
fn passes(work: usize) -> String {
    if work > 1 {
        format!(" x {work} (the orders search)")
    } else {
        String::new()
    }
}

/// Refuses an exact-method request above [`MAX_EXACT_WORK`]: roots x max(one evaluation's
/// work, 40^3), `per_evaluation` the exact method's own estimate (`ExactModel::
/// evaluation_work`: the dense matrix's order cubed, its order the free freedoms with one
/// pole coordinate a member, or the node-block factor's operations in the same units);
/// `work` passes over the `speeds` asked for, `modes` roots at each. Refused naming
/// [`Param::Spin`](crate::Param::Spin) and [`Param::Modes`](crate::Param::Modes).
pub fn check_exact_work(
    per_evaluation: f64,
    speeds: usize,
    work: usize,
    modes: usize,
) -> Result<(), StructureError> {
    let per = per_evaluation.max(40f64.powi(3));
    let roots = (work * speeds) as f64 * modes as f64;
    check_work(
        crate::Param::both(crate::Param::Spin, crate::Param::Modes),
        &format!(
            "{speeds} speeds{} x {modes} modes x {per:.3e} (one factorisation of the dynamic matrix with the members' pole coordinates)",
            passes(work),
        ),
        roots * per,
        MAX_EXACT_WORK,
        "ask for fewer speeds or modes, or use the fe method",
    )
}

/// Refuses a finite-element sweep above [`MAX_SWEEP_WORK`]: speeds x (reduced
/// coordinates)^3, `work` passes over the `speeds` asked for. Refused naming
/// [`Param::Spin`](crate::Param::Spin).
pub fn check_sweep_work(
    analysis: &crate::StructureAnalysis,
    speeds: usize,
    work: usize,
) -> Result<(), StructureError> {
    let n = analysis.reduced.basis.ncols();
    check_work(
        crate::Param::Spin,
        &format!(
            "{speeds} speeds{} x {n}^3 (reduced coordinates)",
            passes(work)
        ),
        (work * speeds) as f64 * (n as f64).powi(3),
        MAX_SWEEP_WORK,
        "ask for fewer speeds or modes",
    )
}
