//! Stars of identical spokes: a hub rigid body with `n` identical beams radiating in a plane,
//! free or clamped at the tips. Cyclic symmetry repeats frequencies many times over (a
//! spoke's cantilever frequency $n - 3$ times), so these models test the finite-element
//! count certificate on repeated frequencies and the two methods against each other.
//!
//! # Multiplicities from the symmetry
//!
//! A mode in which the hub stays at rest moves each spoke as a cantilever (free tips) or a
//! clamped-clamped beam (clamped tips) in one of its own modes, spoke $i$ with amplitude
//! $c_i$; it exists whenever the spokes' end forces on the hub cancel. For bending out of
//! the plane each spoke pushes the hub along $z$ and turns it about the in-plane normal to
//! the spoke, $(-\sin a_i, \cos a_i, 0)$: three conditions $\sum c_i = 0$,
//! $\sum c_i\sin a_i = \sum c_i\cos a_i = 0$, independent for $n \ge 3$ spokes at the angles
//! $a_i = 2\pi i/n$, so the frequency of the spoke's mode is an $(n - 3)$-fold natural
//! frequency of the star. In the plane likewise (force normal to the spoke in the plane,
//! moment about $z$): $n - 3$. With spoke 0 stiffer out of the plane the other $n - 1$
//! spokes still share their unchanged frequency: $n - 4$ copies of it out of the plane,
//! $n - 3$ in the plane.

// Listings are compared index by index.
#![allow(clippy::needless_range_loop)]

use std::time::Instant;

use gyrobeam_exact::{ExactModel, Frame};
use gyrobeam_structure::{campbell, FeOptions, SpinSelection, StructureAnalysis, StructureModel};

/// Spoke length [m], mass per length [kg/m] and the two bending stiffnesses [N m^2]: out
/// of the plane (`ei_y`, local y = global z) and in the plane (`ei_z`).
pub(crate) const L: f64 = 2.0;
pub(crate) const MASS: f64 = 2.0;
pub(crate) const EI_OUT: f64 = 1.0e4;
pub(crate) const EI_IN: f64 = 1.5e4;

/// First root of $\cos x\cosh x = -1$ (cantilever) and of $\cos x\cosh x = 1$
/// (clamped-clamped): Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1,
/// checked by 30-digit roots (as in tests/exact/mod.rs).
pub(crate) const CANTILEVER_X1: f64 = 1.875_104_068_711_961;
pub(crate) const CLAMPED_X1: f64 = 4.730_040_744_862_704;

/// The fundamental frequency of one spoke bending with stiffness `ei`, held at the hub and
/// free (cantilever) or clamped at the tip: $\omega = x_1^2\sqrt{EI/(mL^4)}$.
pub(crate) fn spoke_rad_s(ei: f64, clamped: bool) -> f64 {
    let x = if clamped { CLAMPED_X1 } else { CANTILEVER_X1 };
    x * x * (ei / (MASS * L.powi(4))).sqrt()
}

/// The star as a model file: `n` spokes in the xy-plane at angles $2\pi i/n$, spoke 0 with
/// its out-of-plane stiffness times $1 + $ `perturb`, `elements` FE elements per spoke.
pub(crate) fn star_json(n: usize, clamped: bool, perturb: f64, elements: usize) -> String {
    let mut nodes = vec![r#"{"name": "hub", "position_m": [0.0, 0.0, 0.0]}"#.to_string()];
    let mut beams = Vec::new();
    let mut supports = Vec::new();
    for i in 0..n {
        let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
        nodes.push(format!(
            r#"{{"name": "t{i}", "position_m": [{:?}, {:?}, 0.0]}}"#,
            L * a.cos(),
            L * a.sin()
        ));
        let ei = if i == 0 {
            EI_OUT * (1.0 + perturb)
        } else {
            EI_OUT
        };
        beams.push(format!(
            r#"{{"name": "s{i}", "from": "hub", "to": "t{i}", "mass_per_length_kg_m": {MASS:?},
            "ea_n": 5.0e7, "section_y": [0.0, 0.0, 1.0], "ei_y_n_m2": {ei:?},
            "ei_z_n_m2": {EI_IN:?}, "gj_n_m2": 8.0e3, "polar_inertia_per_length_kg_m": 0.01,
            "elements": {elements}}}"#
        ));
        if clamped {
            supports.push(format!(
                r#"{{"node": "t{i}", "dofs": ["ux", "uy", "uz", "rx", "ry", "rz"]}}"#
            ));
        }
    }
    format!(
        r#"{{"nodes": [{}], "beams": [{}],
        "rigid_bodies": [{{"name": "hub", "node": "hub", "mass_kg": 100.0,
          "inertia_kg_m2": [[40.0, 0.0, 0.0], [0.0, 40.0, 0.0], [0.0, 0.0, 70.0]],
          "offset_m": [0.0, 0.0, 0.0]}}],
        "supports": [{}]}}"#,
        nodes.join(","),
        beams.join(","),
        supports.join(",")
    )
}

/// The star as a structure model.
pub(crate) fn star(n: usize, clamped: bool, perturb: f64, elements: usize) -> StructureModel {
    StructureModel::from_json_str(&star_json(n, clamped, perturb, elements)).unwrap()
}

/// The star as a frame of the exact method.
pub(crate) fn star_frame(n: usize, clamped: bool, perturb: f64) -> Frame {
    Frame::from_structure(&star(n, clamped, perturb, 1)).unwrap()
}

/// Sizes of the groups of `w` (ascending) whose members lie within `rtol` of the group's
/// first.
fn groups(w: &[f64], rtol: f64) -> Vec<usize> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < w.len() {
        let mut j = i + 1;
        while j < w.len() && w[j] - w[i] <= rtol * w[j] {
            j += 1;
        }
        out.push(j - i);
        i = j;
    }
    out
}

/// The finite-element Campbell certificate on a listing that ends inside a cluster: with
/// 12 free spokes the lowest elastic frequency is 9-fold, so 6 modes (0 Hz and five of the
/// nine) leave no gap above the last one listed. The certificate used to compare the count
/// just above that frequency (9) with the number listed (6) and refuse the listing
/// ("6 frequencies listed below ... but the inertia count gives 9"); it now checks the
/// cluster from below (count 0 under it) and from above (at least the listed 5 positive
/// ones). A listing that ends at a gap is certified there, as before.
#[test]
fn fe_certificate_accepts_a_listing_that_ends_inside_a_cluster() {
    for (clamped, modes) in [(false, 6), (false, 12), (false, 30), (true, 8), (true, 30)] {
        let model = star(12, clamped, 0.0, 4);
        let a = StructureAnalysis::new(&model, modes, &FeOptions::default()).unwrap();
        let sel = SpinSelection::new(&a, &[]).unwrap();
        let c = campbell(&a, &sel, &[0.0], modes)
            .unwrap_or_else(|e| panic!("clamped {clamped}, {modes} modes: {e}"));
        let f = &c.frequency_hz[0];
        assert_eq!(f.len(), modes);
        // The cut falls inside the cluster at the spoke's first frequency (a 9-fold one).
        if modes == 6 {
            let w1 = spoke_rad_s(EI_OUT, false) / (2.0 * std::f64::consts::PI);
            for &x in &f[1..] {
                // Four elements per spoke: the FE frequency is within 1e-4 of the spoke's.
                assert!(((x - w1) / w1).abs() < 1e-4, "{x} vs {w1}");
            }
        }
    }
}

/// The first `modes` frequencies [rad/s] of the finite-element Campbell sweep at zero spin
/// (certified by its count) with `keep` frozen modes (`None`: the default) and the time it
/// took.
fn fe_listing(model: &StructureModel, modes: usize, keep: Option<usize>) -> (Vec<f64>, f64) {
    let t0 = Instant::now();
    let options = keep.map_or(FeOptions::default(), |k| FeOptions::default().keep(k));
    let a = StructureAnalysis::new(model, modes, &options).unwrap();
    let sel = SpinSelection::new(&a, &[]).unwrap();
    let fe = campbell(&a, &sel, &[0.0], modes).unwrap();
    let w = fe.frequency_hz[0]
        .iter()
        .map(|f| f * 2.0 * std::f64::consts::PI)
        .collect();
    (w, t0.elapsed().as_secs_f64())
}

/// The exact listing's first `modes` roots [rad/s], their group sizes (the 0 Hz entries as
/// one group of their number, a cluster cut at the top as its listed part) and the time.
fn exact_listing(n: usize, clamped: bool, modes: usize) -> (Vec<f64>, Vec<usize>, f64) {
    let t0 = Instant::now();
    let frame = Frame::from_structure(&star(n, clamped, 0.0, 1)).unwrap();
    let roots = ExactModel::new(&frame)
        .unwrap()
        .natural_frequencies(modes)
        .unwrap();
    let mut g = Vec::new();
    let mut k = 0;
    while k < modes {
        let m = roots[k].multiplicity.max(1);
        g.push(m.min(modes - k));
        k += m;
    }
    let w = roots.iter().map(|r| r.omega_rad_s).collect();
    (w, g, t0.elapsed().as_secs_f64())
}

/// Largest relative difference of `fe` from `exact` (0 Hz entries must be 0 in both).
fn worst_difference(fe: &[f64], exact: &[f64]) -> f64 {
    let mut worst: f64 = 0.0;
    for k in 0..exact.len() {
        if exact[k] == 0.0 {
            assert_eq!(fe[k], 0.0, "mode {}", k + 1);
        } else {
            worst = worst.max(((fe[k] - exact[k]) / exact[k]).abs());
        }
    }
    worst
}

/// Both methods on stars of 12 spokes: the first 30 listed frequencies agree to the
/// finite-element discretisation error, which falls as $h^4$ for cubic elements (each
/// frequency's error at 8 elements per spoke is below a twelfth of that at 4, the nominal
/// factor being 16, and below $10^{-3}$), and the repeated frequencies have the same
/// multiplicities (the FE eigenvalues of a cluster agree to ~$10^{-13}$, its neighbours
/// are $> 10^{-4}$ away).
#[test]
fn both_methods_list_stars_of_12_spokes_alike() {
    let modes = 30;
    for clamped in [false, true] {
        let (w_ex, g_ex, t_exact) = exact_listing(12, clamped, modes);
        let (coarse, t4) = fe_listing(&star(12, clamped, 0.0, 4), modes, None);
        let (fine, t8) = fe_listing(&star(12, clamped, 0.0, 8), modes, None);
        eprintln!(
            "12 spokes (clamped {clamped}): exact {t_exact:.2} s, FE 4 elements per spoke {t4:.2} s, 8 elements {t8:.2} s; worst difference {:.1e} and {:.1e}",
            worst_difference(&coarse, &w_ex),
            worst_difference(&fine, &w_ex)
        );
        for k in 0..modes {
            if w_ex[k] == 0.0 {
                continue;
            }
            let e4 = ((coarse[k] - w_ex[k]) / w_ex[k]).abs();
            let e8 = ((fine[k] - w_ex[k]) / w_ex[k]).abs();
            assert!(
                e8 < 1e-3 && e8 <= e4 / 12.0,
                "clamped {clamped} mode {}: exact {}, FE {} (4 elements), {} (8)",
                k + 1,
                w_ex[k],
                coarse[k],
                fine[k]
            );
        }
        assert_eq!(groups(&fine, 1e-8), g_ex, "clamped {clamped}");
        assert_eq!(groups(&coarse, 1e-8), g_ex, "clamped {clamped}");
        assert_eq!(*g_ex.iter().max().unwrap(), 9, "{g_ex:?}");
    }
}

/// Both methods on stars of 100 spokes, 4 elements per spoke: the first 30 frequencies
/// (the 0 Hz entry and the spokes' 97-fold frequency with free tips; a pair, a single and
/// the 97-fold clamped-clamped frequency with clamped tips) agree within the error of that
/// spoke mesh (below $2\cdot10^{-3}$ for these modes at 12 spokes, the test above) and
/// with the same multiplicities, with the default number of frozen modes. (The
/// single-vector Lanczos of the frozen modes used to hold only 25 of the 97 clamped copies
/// with the default 90 kept, and listed the next frequency in the place of the missing
/// ones; the Sturm count of the frozen modes now finds them.)
#[test]
fn both_methods_list_stars_of_100_spokes_alike() {
    let modes = 30;
    for clamped in [false, true] {
        let (w_ex, g_ex, t_exact) = exact_listing(100, clamped, modes);
        let (fe, t_fe) = fe_listing(&star(100, clamped, 0.0, 4), modes, None);
        let worst = worst_difference(&fe, &w_ex);
        eprintln!(
            "100 spokes (clamped {clamped}): exact {t_exact:.2} s, FE 4 elements per spoke {t_fe:.2} s; worst difference {worst:.1e}"
        );
        assert!(worst < 2e-3, "clamped {clamped}: {worst:e}");
        assert_eq!(groups(&fe, 1e-8), g_ex, "clamped {clamped}");
        assert_eq!(g_ex[g_ex.len() - 1], if clamped { 26 } else { 29 });
    }
}

/// Stars of 1,000 spokes (24,006 freedoms with free tips): the finite-element method with
/// its default frozen modes lists the spokes' 997-fold frequency as often as the listing
/// has room for. With clamped tips it agrees with the exact method (whose dynamic matrix
/// is the hub's 6 freedoms) within the spoke mesh's error and with the same multiplicities
/// (a pair, two singles, then 26 of the 997 copies). With free tips every elastic entry of
/// the first 30 is a copy of the cantilever frequency, within the mesh's error of its
/// closed form ([`spoke_rad_s`]; 4 elements: below $10^{-4}$, as for 12 spokes).
#[test]
fn stars_of_1000_spokes_keep_every_copy() {
    let modes = 30;
    let (w_ex, g_ex, t_exact) = exact_listing(1000, true, modes);
    let (fe, t_fe) = fe_listing(&star(1000, true, 0.0, 4), modes, None);
    let worst = worst_difference(&fe, &w_ex);
    eprintln!(
        "1000 clamped spokes: exact {t_exact:.2} s, FE {t_fe:.2} s; worst difference {worst:.1e}"
    );
    assert!(worst < 2e-3, "{worst:e}");
    assert_eq!(g_ex, vec![1, 2, 1, 26]);
    assert_eq!(groups(&fe, 1e-8), g_ex);
    let (fe, t_fe) = fe_listing(&star(1000, false, 0.0, 4), modes, None);
    let (w_ex, g_ex, t_exact) = exact_listing(1000, false, modes);
    let worst = worst_difference(&fe, &w_ex);
    eprintln!(
        "1000 free spokes: exact {t_exact:.2} s, FE {t_fe:.2} s; worst difference {worst:.1e}"
    );
    let w1 = spoke_rad_s(EI_OUT, false);
    assert_eq!(fe[0], 0.0);
    for &w in &fe[1..] {
        assert!(((w - w1) / w1).abs() < 1e-4, "{w} vs {w1}");
    }
    assert_eq!(groups(&fe[1..], 1e-8), vec![29]);
    // The exact method (node blocks: 6,006 joint freedoms) lists the 0 Hz entry and then
    // the cantilever frequency, 997-fold (1,000 spokes less the 3 hub motions they drive),
    // at its closed form to the root tolerance.
    assert_eq!(g_ex, vec![1, 29]);
    assert_eq!(w_ex[0], 0.0);
    for &w in &w_ex[1..] {
        assert!(((w - w1) / w1).abs() < 1e-12, "{w} vs {w1}");
    }
    assert!(worst < 1e-4, "{worst:e}");
}

/// Both factorisations of the exact method count across the spokes' cantilever frequency
/// $\omega_c$ of stars of 3, 12 and 100 spokes, at $\omega_c(1 \pm \delta)$ for $\delta$ down to
/// $10^{-12}$, as the closed form says: below it the 0 Hz entry of the free star (nothing
/// with the hub clamped), above it $n - 3$ more copies (a free hub is driven by 3 of the $n$
/// spoke motions) or $n$ (clamped hub). Each tip's block is near singular there, and the
/// hub's complement is a difference of terms $\sim 1/\delta$: the node blocks in double
/// precision gave 2 below and 96 above at $\delta = 10^{-9}$ for 100 spokes; carried in
/// double-double they agree with the dense factor and the closed form everywhere.
#[test]
fn node_blocks_count_a_stars_cluster_as_the_dense_factor() {
    use gyrobeam_exact::{Factorisation, Support};
    for (n, hub_fixed) in [
        (3, false),
        (12, false),
        (12, true),
        (100, true),
        (100, false),
    ] {
        let mut frame = star_frame(n, false, 0.0);
        if hub_fixed {
            frame.supports.push(Support {
                joint: 0,
                fixed: [true; 6],
            });
        }
        let blocks = ExactModel::new(&frame)
            .unwrap()
            .with_factorisation(Factorisation::Sparse)
            .unwrap();
        let dense = ExactModel::new(&frame)
            .unwrap()
            .with_factorisation(Factorisation::Dense)
            .unwrap();
        let wc = spoke_rad_s(EI_OUT, false);
        let below = usize::from(!hub_fixed);
        let above = below + if hub_fixed { n } else { n - 3 };
        for d in [1e-3, 1e-6, 1e-9, 1e-12] {
            for (w, expect) in [(wc * (1.0 - d), below), (wc * (1.0 + d), above)] {
                let (a, b) = (dense.evaluate(w).count, blocks.evaluate(w).count);
                assert_eq!(
                    (a, b),
                    (expect, expect),
                    "{n} spokes, hub fixed {hub_fixed}, delta {d:e}: dense {a}, node blocks {b}"
                );
            }
        }
    }
}
