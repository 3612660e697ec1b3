//! The structure family: figures of a general structure model (3-D frames with rigid
//! bodies, rotors and CMGs, `gyrobeam model --example`), computed with `gyrobeam-structure`
//! (finite elements) and `gyrobeam-exact` (dynamic stiffness). Its own catalogue
//! ([`STRUCTURE_CATALOGUE`]) drives `gyrobeam figures --config STRUCTURE_FILE` (or
//! `--example NAME`) and generates the structure index of figures/README.md; the thesis
//! catalogue and its run are untouched by it.
//!
//! ```
//! use gyrobeam_figures::structure::{build_structure, StructureFigureData};
//! use gyrobeam_structure::{examples, StructureModel};
//! let model = StructureModel::from_json_str(examples::l_frame()).unwrap();
//! let mut data = StructureFigureData::new(&model, "l-frame").spins(&[0.0, 250.0, 500.0]);
//! let built = build_structure("structure_orbits", &mut data).unwrap();
//! assert_eq!(built.figure.panels.len(), 3); // two wheels and a CMG
//! ```

use crate::error::FiguresError;
use crate::layout::BuiltFigure;
pub use crate::structure_data::{
    StructureFigureData, STRUCTURE_CAMPBELL_MODES, STRUCTURE_ORBIT_MODES, STRUCTURE_SHAPE_MODES,
    STRUCTURE_SPINS,
};

/// A figure of the structure family.
#[derive(Debug, Clone, Copy)]
pub struct StructureEntry {
    /// File stem, e.g. `"structure_campbell"`.
    pub name: &'static str,
    /// A short title.
    pub title: &'static str,
    /// What it shows (the index's last column).
    pub description: &'static str,
    /// Computes the figure's data and lays it out.
    pub build: fn(&StructureEntry, &mut StructureFigureData) -> Result<BuiltFigure, FiguresError>,
}

/// Every figure of the structure family, in document order.
pub const STRUCTURE_CATALOGUE: &[StructureEntry] = &[
    StructureEntry {
        name: "structure_campbell",
        title: "Campbell diagram of a structure",
        description: "Finite-element Campbell diagram of the structure (every rotor and CMG driven at the same spin, `--spin`), first 10 modes, one panel per spinning part: the same branches, each coloured by its identity (tracked across speeds by shape correlation, labelled with its frequency at the first speed and the part holding most of its kinetic energy), the line pattern giving the whirl about that part's own axis (solid forward or none, dashed backward); the 1X line Ω/2π in thin grey",
        build: |e, d| crate::structure_campbell::campbell(e.name, d),
    },
    StructureEntry {
        name: "structure_modes",
        title: "mode shapes of a structure",
        description: "The first 4 nonzero-frequency modes at the shape spin (`--shape-spin`, default the sweep's last speed), one row each, as three orthographic views (x-z, x-y, y-z): the undeformed frame thin grey, the deformed one in the mode's Campbell colour (Hermite interpolation inside each element, real part at the phase of largest displacement, scaled to 15 % of the structure's size), rotors black dots, rigid bodies hollow circles",
        build: |e, d| crate::structure_shapes::mode_shapes(e.name, d),
    },
    StructureEntry {
        name: "structure_orbits",
        title: "whirl orbits of the rotor axes",
        description: "The ellipse the tip of each rotor's (and CMG's) unit spin axis traces in the first 6 nonzero-frequency modes at the shape spin, one panel per part, seen from the tip of its axis (counter-clockwise = forward), each orbit scaled to unit semi-major axis (the true one at unit modal mass in the legend), arrows along the sense of travel, dashed when backward",
        build: |e, d| crate::structure_orbits::orbits(e.name, d),
    },
    StructureEntry {
        name: "structure_critical_speeds",
        title: "critical speeds of a wheel on a structure",
        description: "Campbell diagram of one wheel swept 1-100 rad/s (`--rotor`, default the first; the other rotors and CMGs at their file speeds) from the damped modal model of `gyrobeam-response` (60 frozen modes, static correction): the first 10 branches coloured by mode, solid forward and dashed backward whirl about the wheel's axis, the order lines hΩ/2π of the imbalance (1X) and the wheel harmonics 2X and 3.4X in thin grey, and every critical speed where a line meets one of these branches (root-found, `gyrobeam critical-speeds`) as a black diamond",
        build: |e, d| crate::structure_response::critical_speeds(e.name, d),
    },
    StructureEntry {
        name: "structure_bode",
        title: "Bode diagram of a structure",
        description: "Transfer functions from the wheel's unit radial torque rotating forward with it to the outputs (the file's lines of sight, else the rotations of the wheel's node across its axis), at the wheel's file speed, 0.1-100 Hz: magnitude log-log and unwrapped phase, modal superposition with the static correction (`gyrobeam frf`), the curves drawn through the peaks of |H| located between the 1000 grid frequencies (the CSV keeps the grid); modal damping 0.005 when the file gives none",
        build: |e, d| crate::structure_response::bode(e.name, d),
    },
    StructureEntry {
        name: "structure_jitter",
        title: "jitter against wheel speed",
        description: "Steady amplitude of each output against the wheel's speed (1-100 rad/s, 1981 speeds) for a Masterson-Miller disturbance (static imbalance 1e-5 kg m, dynamic 1e-6 kg m², order 2 with 1e-7 N and 1e-8 N m per (rad/s)², order 3.4 with 5e-8 and 5e-9), each harmonic and the RMS of their sum, log scale, the curves drawn through their peaks located between the grid speeds (the CSV keeps the grid), the critical speeds of the first 10 branches as black diamonds on the harmonic of their order (its amplitude computed at that speed); in each title the worst RMS and its speed, located, and the RMS over uniform speeds, an integral over the band (`gyrobeam jitter`)",
        build: |e, d| crate::structure_response::jitter(e.name, d),
    },
    StructureEntry {
        name: "structure_waterfall",
        title: "waterfall of the jitter",
        description: "Waterfall of the same sweep: PSD of each output as a colour map (viridis, 6 decades, log scale with its colour bar) against wheel speed and frequency, each harmonic's power A²/2 in the 150 frequency bins at hΩ/2π, 4 speeds averaged per column, blank where no harmonic falls; the Campbell branches in thin grey, so the bright spots sit where an order line meets a mode",
        build: |e, d| crate::structure_response::waterfall(e.name, d),
    },
    StructureEntry {
        name: "structure_convergence",
        title: "FE convergence to the exact method, four examples",
        description: "Relative error of the first 5 nonzero finite-element frequencies of each example model (`gyrobeam model --example`, file spins) against the exact dynamic-stiffness method, against elements per member (2-16; 60 frozen modes, whose truncation error is about 1e-11), log-log, with a slope triangle: order 2 from the linear axial and torsion elements where those modes lead, 4 for pure Hermite bending",
        build: |e, _| crate::structure_convergence::convergence(e.name),
    },
];

/// The file stems of the structure family, in order.
pub fn structure_names() -> Vec<&'static str> {
    STRUCTURE_CATALOGUE.iter().map(|e| e.name).collect()
}

/// The structure figure of that name; unknown names list the known ones.
pub fn structure_entry(name: &str) -> Result<&'static StructureEntry, FiguresError> {
    let name = name.trim();
    STRUCTURE_CATALOGUE
        .iter()
        .find(|e| e.name == name)
        .ok_or_else(|| FiguresError::UnknownFigure {
            name: name.to_string(),
            known: structure_names().join(", "),
        })
}

/// Computes structure figure `name` (with the shared numbers of `data`) and lays it out.
pub fn build_structure(
    name: &str,
    data: &mut StructureFigureData,
) -> Result<BuiltFigure, FiguresError> {
    let e = structure_entry(name)?;
    (e.build)(e, data)
}

/// First line of the generated structure index of figures/README.md.
pub const STRUCTURE_INDEX_BEGIN: &str =
    "<!-- structure figure index: generated by `gyrobeam figures --example l-frame --index` -->";
/// Last line of the generated structure index.
pub const STRUCTURE_INDEX_END: &str = "<!-- end of structure figure index -->";

/// The structure index of figures/README.md, from [`STRUCTURE_INDEX_BEGIN`] to
/// [`STRUCTURE_INDEX_END`] (each on its own line, ending in a newline).
pub fn structure_index_markdown() -> String {
    let n = STRUCTURE_CATALOGUE.len();
    let mut s = format!(
        "{STRUCTURE_INDEX_BEGIN}\n{n} figures of the `l-frame` example; `gyrobeam figures --example l-frame --rotor wheel_tip --data` writes {} files (the SVG, PNG and CSV of each).\n\n| file | what it shows |\n| --- | --- |\n",
        3 * n
    );
    for e in STRUCTURE_CATALOGUE {
        let f = e.name;
        s.push_str(&format!(
            "| [{f}.png]({f}.png) ([svg]({f}.svg), [csv]({f}.csv)) | {} |\n",
            e.description
        ));
    }
    s.push_str(STRUCTURE_INDEX_END);
    s.push('\n');
    s
}

/// One line per structure figure, `name  title`.
pub fn structure_help_list() -> String {
    let width = STRUCTURE_CATALOGUE
        .iter()
        .map(|e| e.name.len())
        .max()
        .unwrap_or(0);
    STRUCTURE_CATALOGUE
        .iter()
        .map(|e| format!("  {:width$}  {}", e.name, e.title))
        .collect::<Vec<_>>()
        .join("\n")
}
