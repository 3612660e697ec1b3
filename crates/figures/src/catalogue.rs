//! The catalogue: every figure listed once, with its file name, title, the thesis figure
//! it reproduces, what it shows and the function that builds it. It drives `gyrobeam
//! figures` (and the names its `--help` lists) and generates the index of figures/README.md.

use crate::campbell;
use crate::chapter5;
use crate::chapter6;
use crate::convergence;
use crate::data::FigureData;
use crate::error::FiguresError;
use crate::frames;
use crate::layout::BuiltFigure;

/// A figure of the catalogue.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum FigureId {
    /// `fig2_1`: Thesis Figure 2.1 (style): floating frames of the hinged two-bar body.
    Fig2_1,
    /// `fig3_2`: Thesis Figure 3.2 (style): free-free modes of the section 3.3 example.
    Fig3_2,
    /// `fig5_3`: Thesis Figure 5.3: first natural frequency (nutation branch) against spin.
    Fig5_3,
    /// `fig5_4`: Thesis Figure 5.4: second natural frequency against spin.
    Fig5_4,
    /// `fig5_5`: Thesis Figure 5.5: first mode shape at 1000 rad/s.
    Fig5_5,
    /// `fig5_6`: Thesis Figure 5.6: second mode shape at 1000 rad/s.
    Fig5_6,
    /// `fig5_7`: Thesis Figure 5.7: third mode shape at 1000 rad/s.
    Fig5_7,
    /// `fig5_8`: Thesis Figure 5.8: fourth mode shape at 1000 rad/s.
    Fig5_8,
    /// `fig5_9`: Thesis Figure 5.9: fifth mode shape at 1000 rad/s.
    Fig5_9,
    /// `fig5_10`: Thesis Figure 5.10: rotor-shaft tip paths, modes 1-5 at 1000 rad/s.
    Fig5_10,
    /// `fig6_1`: Thesis Figure 6.1: the 15-body lumped model.
    Fig6_1,
    /// `fig6_2`: Thesis Figure 6.2: bending modes of the 15-body model, rotor frozen.
    Fig6_2,
    /// `fig6_3`: Thesis Figure 6.3: torsion modes of the 15-body model, rotor frozen.
    Fig6_3,
    /// `fig6_4`: Thesis Figure 6.4: initial conditions of the section 6.3 experiment.
    Fig6_4,
    /// `fig6_5`: Thesis Figure 6.5: experiment at the quarter-period point.
    Fig6_5,
    /// `fig6_6`: Thesis Figure 6.6: experiment at the half-period point.
    Fig6_6,
    /// `fig6_7`: Thesis Figure 6.7: experiment at the three-quarter-period point.
    Fig6_7,
    /// `fig6_8`: Thesis Figure 6.8: experiment at the one-period point.
    Fig6_8,
    /// `fig6_9`: Thesis Figure 6.9: rotor-shaft tip path of the experiment.
    Fig6_9,
    /// `campbell`: Campbell diagram, closed form and FE (beyond the thesis).
    Campbell,
    /// `convergence`: FE convergence to the closed form (beyond the thesis).
    Convergence,
}

/// The catalogue's line for one figure.
#[derive(Debug, Clone, Copy)]
pub struct Entry {
    /// The figure.
    pub id: FigureId,
    /// File stem, e.g. `"fig5_3"` (`fig5_3.svg`, `fig5_3.png`, `fig5_3.csv`).
    pub name: &'static str,
    /// A short title, as listed by `gyrobeam figures --help`.
    pub title: &'static str,
    /// The thesis figure it reproduces, e.g. `"Figure 5.3"`; `None` beyond the thesis.
    pub thesis_figure: Option<&'static str>,
    /// Whether it reproduces the thesis figure's content in a drawing of its own (the
    /// schematic figures of Chapters 2-3) rather than the plotted figure.
    pub in_style: bool,
    /// What it shows (the index's last column).
    pub description: &'static str,
    /// Computes the figure's data and lays it out.
    pub build: fn(&Entry, &mut FigureData) -> Result<BuiltFigure, FiguresError>,
}

/// Every figure, in document order.
pub const CATALOGUE: &[Entry] = &[
    Entry {
        id: FigureId::Fig2_1,
        name: "fig2_1",
        title: "floating frames of the hinged two-bar body",
        thesis_figure: Some("Figure 2.1"),
        in_style: true,
        description: "The hinged two-bar body of section 2.4 at alpha = 1 rad with the f1 axis of each floating frame (Tisserand 0.5913 rad, Buckens and rigid-body mode 0.5935, principal axis 0.6006, locally attached 0); the first four nearly coincide",
        build: |e, _| frames::fig2_1(e.name, e.thesis()),
    },
    Entry {
        id: FigureId::Fig3_2,
        name: "fig3_2",
        title: "free-free modes of the section 3.3 example",
        thesis_figure: Some("Figure 3.2"),
        in_style: true,
        description: "The free-free modes of the section 3.3 example: translation, rigid rotation x/l and the deformational mode, the basis of the Mode Shape Constraint",
        build: |e, _| frames::fig3_2(e.name, e.thesis()),
    },
    Entry {
        id: FigureId::Fig5_3,
        name: "fig5_3",
        title: "first natural frequency (nutation branch) against spin",
        thesis_figure: Some("Figure 5.3"),
        in_style: false,
        description: "First natural frequency (the nutation branch, forward whirl) against spin 0-1000 rad/s: 0 Hz at rest, 0.174 Hz at 1000 rad/s",
        build: |e, fd| chapter5::frequency_against_spin(e.name, e.thesis(), fd.model(), 1),
    },
    Entry {
        id: FigureId::Fig5_4,
        name: "fig5_4",
        title: "second natural frequency against spin",
        thesis_figure: Some("Figure 5.4"),
        in_style: false,
        description: "Second natural frequency against spin: 0.941 Hz at rest rising to 1.071 Hz at 1000 rad/s, forward whirl",
        build: |e, fd| chapter5::frequency_against_spin(e.name, e.thesis(), fd.model(), 2),
    },
    Entry {
        id: FigureId::Fig5_5,
        name: "fig5_5",
        title: "first mode shape at 1000 rad/s",
        thesis_figure: Some("Figure 5.5"),
        in_style: false,
        description: "First mode at 1000 rad/s (0.174 Hz, forward): bending f(z) and torsion g(z) (h = -i g); almost a rigid rotation, much more rotation than bending",
        build: |e, fd| chapter5::mode_shape(e.name, e.thesis(), fd.model(), 1),
    },
    Entry {
        id: FigureId::Fig5_6,
        name: "fig5_6",
        title: "second mode shape at 1000 rad/s",
        thesis_figure: Some("Figure 5.6"),
        in_style: false,
        description: "Second mode at 1000 rad/s (1.071 Hz, forward): first free-free bending shape with nearly uniform twist",
        build: |e, fd| chapter5::mode_shape(e.name, e.thesis(), fd.model(), 2),
    },
    Entry {
        id: FigureId::Fig5_7,
        name: "fig5_7",
        title: "third mode shape at 1000 rad/s",
        thesis_figure: Some("Figure 5.7"),
        in_style: false,
        description: "Third mode at 1000 rad/s (2.580 Hz, backward): bending with three nodes (the second free-free bending shape), twist vanishing near the tip",
        build: |e, fd| chapter5::mode_shape(e.name, e.thesis(), fd.model(), 3),
    },
    Entry {
        id: FigureId::Fig5_8,
        name: "fig5_8",
        title: "fourth mode shape at 1000 rad/s",
        thesis_figure: Some("Figure 5.8"),
        in_style: false,
        description: "Fourth mode at 1000 rad/s (3.928 Hz, backward): bending with three nodes strongly coupled with the first torsion shape (one node in g)",
        build: |e, fd| chapter5::mode_shape(e.name, e.thesis(), fd.model(), 4),
    },
    Entry {
        id: FigureId::Fig5_9,
        name: "fig5_9",
        title: "fifth mode shape at 1000 rad/s",
        thesis_figure: Some("Figure 5.9"),
        in_style: false,
        description: "Fifth mode at 1000 rad/s (5.715 Hz, forward): bending with four nodes, torsion with one node",
        build: |e, fd| chapter5::mode_shape(e.name, e.thesis(), fd.model(), 5),
    },
    Entry {
        id: FigureId::Fig5_10,
        name: "fig5_10",
        title: "rotor-shaft tip paths, modes 1-5 at 1000 rad/s",
        thesis_figure: Some("Figure 5.10"),
        in_style: false,
        description: "Path of the rotor-shaft tip (b2, b3) = (g(L) sin wt, -f'(L) cos wt) over one period for modes 1-5 at 1000 rad/s, seen from +b1, arrows along the sense of travel; forward modes counter-clockwise like the spin",
        build: |e, fd| chapter5::tip_paths(e.name, e.thesis(), fd.model()),
    },
    Entry {
        id: FigureId::Fig6_1,
        name: "fig6_1",
        title: "the 15-body lumped model",
        thesis_figure: Some("Figure 6.1"),
        in_style: false,
        description: "The 15-body lumped model: 10 kg rigid bodies 2/3 m apart joined by massless beams, rotor on body 15 at z = 9.333 m, body axes b1 (spin), b2, b3 (beam)",
        build: |e, fd| chapter6::lumped_model::fig6_1(e.name, e.thesis(), fd),
    },
    Entry {
        id: FigureId::Fig6_2,
        name: "fig6_2",
        title: "bending modes of the 15-body model, rotor frozen",
        thesis_figure: Some("Figure 6.2"),
        in_style: false,
        description: "First three nonzero-frequency in-plane bending modes of the 15-body model, rotor frozen, mass-normalised: 0.964, 2.713, 5.427 Hz (Table 6.1)",
        build: |e, fd| chapter6::body_modes(e.name, e.thesis(), fd, true),
    },
    Entry {
        id: FigureId::Fig6_3,
        name: "fig6_3",
        title: "torsion modes of the 15-body model, rotor frozen",
        thesis_figure: Some("Figure 6.3"),
        in_style: false,
        description: "First three nonzero-frequency torsion modes of the 15-body model: 4.880, 9.718, 14.471 Hz (Table 6.1)",
        build: |e, fd| chapter6::body_modes(e.name, e.thesis(), fd, false),
    },
    Entry {
        id: FigureId::Fig6_4,
        name: "fig6_4",
        title: "initial conditions of the section 6.3 experiment",
        thesis_figure: Some("Figure 6.4"),
        in_style: false,
        description: "Initial conditions: the closed-form normal mode (mode 2, period 1.063 s at 10 rad/s) as bending velocity and twist (bending displacement and twist rate are zero), sampled on the 15 bodies",
        build: |e, fd| chapter6::profiles(e.name, e.thesis(), fd, 4),
    },
    Entry {
        id: FigureId::Fig6_5,
        name: "fig6_5",
        title: "experiment at the quarter-period point",
        thesis_figure: Some("Figure 6.5"),
        in_style: false,
        description: "Quarter-period point (t = 0.27 s): 15-body integration (markers) against the closed form (lines), in-plane bending u1 and torsion ψ along the beam, inertial (left, with the bodies' rigid part as its own green line) and as deformation with the rigid part removed, the thesis' floating-frame measure (right), where they agree; the growing rigid tilt is the 15-body state's slow nutation mode, not an integration error (see below); quarter times against Table 6.2 on the figure",
        build: |e, fd| chapter6::profiles(e.name, e.thesis(), fd, 5),
    },
    Entry {
        id: FigureId::Fig6_6,
        name: "fig6_6",
        title: "experiment at the half-period point",
        thesis_figure: Some("Figure 6.6"),
        in_style: false,
        description: "Half-period point (t = 0.53 s), as Fig. 6.5, rigid tilt 2.6e-4 rad from the slow nutation mode",
        build: |e, fd| chapter6::profiles(e.name, e.thesis(), fd, 6),
    },
    Entry {
        id: FigureId::Fig6_7,
        name: "fig6_7",
        title: "experiment at the three-quarter-period point",
        thesis_figure: Some("Figure 6.7"),
        in_style: false,
        description: "Three-quarter-period point (t = 0.80 s), as Fig. 6.5, rigid tilt 4.0e-4 rad from the slow nutation mode",
        build: |e, fd| chapter6::profiles(e.name, e.thesis(), fd, 7),
    },
    Entry {
        id: FigureId::Fig6_8,
        name: "fig6_8",
        title: "experiment at the one-period point",
        thesis_figure: Some("Figure 6.8"),
        in_style: false,
        description: "One-period point (t = 1.06 s), as Fig. 6.5; the FE bodies carry a rigid tilt (5.3e-4 rad) and twist the closed form does not, both the slow nutation mode the chain's initial state excites (see below)",
        build: |e, fd| chapter6::profiles(e.name, e.thesis(), fd, 8),
    },
    Entry {
        id: FigureId::Fig6_9,
        name: "fig6_9",
        title: "rotor-shaft tip path of the experiment",
        thesis_figure: Some("Figure 6.9"),
        in_style: false,
        description: "Motion of the tip of the rotor shaft (ψ_R, -θ_R) over one period, 15-body integration (markers, every third step) against the closed-form ellipse; axes scaled separately (twist is ~50x smaller than slope); the path leaves the ellipse because the 15-body state also excites the 0.0025 Hz nutation mode (see below)",
        build: |e, fd| chapter6::tip_path(e.name, e.thesis(), fd),
    },
    Entry {
        id: FigureId::Campbell,
        name: "campbell",
        title: "Campbell diagram, closed form and FE",
        thesis_figure: None,
        in_style: false,
        description: "Campbell diagram: the first 10 closed-form modes against spin 0-1000 rad/s with their families (nutation, B1, T1, ...), the 1X and 2X excitation lines (`--orders`) and the critical speeds where they cross (root-found), the 15-body model (hollow circles) and a 100-element consistent model (triangles) every 50 rad/s coloured by the branch they match in shape and whirl (grey: none), modes 1-2 magnified, spin also in rpm",
        build: |e, fd| campbell::campbell(e.name, fd),
    },
    Entry {
        id: FigureId::Convergence,
        name: "convergence",
        title: "FE convergence to the closed form",
        thesis_figure: None,
        in_style: false,
        description: "Relative frequency error against mesh size at 1000 rad/s, modes 1-5, log-log: consistent Hermite elements (order ~4, down to rounding ~1e-9) and the thesis' lumped chain (order ~1: its rotor sits at L - Δz)",
        build: |e, fd| convergence::convergence(e.name, fd.model()),
    },
];

impl Entry {
    /// The thesis figure, e.g. `"Figure 5.3"`, or `""` beyond the thesis.
    pub fn thesis(&self) -> &'static str {
        self.thesis_figure.unwrap_or_default()
    }

    /// The index's "reproduces" column: `thesis Figure 2.1 (style)`, `beyond the thesis`.
    pub fn reproduces(&self) -> String {
        match self.thesis_figure {
            Some(f) if self.in_style => format!("thesis {f} (style)"),
            Some(f) => format!("thesis {f}"),
            None => "beyond the thesis".into(),
        }
    }
}

impl FigureId {
    /// Every figure of the catalogue, in document order.
    pub fn all() -> Vec<FigureId> {
        CATALOGUE.iter().map(|e| e.id).collect()
    }

    /// The figure's line of the catalogue.
    pub fn entry(self) -> &'static Entry {
        CATALOGUE
            .iter()
            .find(|e| e.id == self)
            .expect("every FigureId is in the catalogue")
    }

    /// The file stem, e.g. `"fig5_3"`.
    pub fn name(self) -> &'static str {
        self.entry().name
    }

    /// Parses a file stem; unknown names list the known ones.
    pub fn parse(name: &str) -> Result<FigureId, FiguresError> {
        let name = name.trim();
        CATALOGUE
            .iter()
            .find(|e| e.name == name)
            .map(|e| e.id)
            .ok_or_else(|| FiguresError::UnknownFigure {
                name: name.to_string(),
                known: names().join(", "),
            })
    }
}

/// The file stems of the catalogue, in order.
pub fn names() -> Vec<&'static str> {
    CATALOGUE.iter().map(|e| e.name).collect()
}

/// Computes figure `id` (with the shared numbers of `data`) and lays it out.
pub fn build(id: FigureId, data: &mut FigureData) -> Result<BuiltFigure, FiguresError> {
    let entry = id.entry();
    (entry.build)(entry, data)
}

/// One line per figure, `name  title`, for `gyrobeam figures --help`.
pub fn help_list() -> String {
    let width = CATALOGUE.iter().map(|e| e.name.len()).max().unwrap_or(0);
    CATALOGUE
        .iter()
        .map(|e| {
            let what = match e.thesis_figure {
                Some(f) => format!("{f}: {}", e.title),
                None => e.title.to_string(),
            };
            format!("  {:width$}  {what}", e.name)
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// First line of the generated index block of figures/README.md.
pub const INDEX_BEGIN: &str =
    "<!-- figure index: generated by `gyrobeam figures --index` from the catalogue -->";
/// Last line of the generated index block.
pub const INDEX_END: &str = "<!-- end of figure index -->";

/// The figure index of figures/README.md, from [`INDEX_BEGIN`] to [`INDEX_END`] (each on
/// its own line, the block ending in a newline): the counts and one table row per figure.
pub fn index_markdown() -> String {
    let n = CATALOGUE.len();
    let mut s = format!(
        "{INDEX_BEGIN}\n{n} figures; `gyrobeam figures --data` writes {} files (the SVG, PNG and CSV of each).\n\n| file | reproduces | what it shows |\n| --- | --- | --- |\n",
        3 * n
    );
    for e in CATALOGUE {
        let f = e.name;
        s.push_str(&format!(
            "| [{f}.png]({f}.png) ([svg]({f}.svg), [csv]({f}.csv)) | {} | {} |\n",
            e.reproduces(),
            e.description
        ));
    }
    s.push_str(INDEX_END);
    s.push('\n');
    s
}
