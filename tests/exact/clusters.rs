//! Near-degenerate clusters in the exact isolation: stars of 3-16 identical spokes
//! (tests/structure_stars.rs), exactly symmetric and with one spoke's out-of-plane
//! stiffness changed by $10^{-9}$ to $10^{-2}$. Inside the rounding band of an $m$-fold root
//! the computed count is not monotone; the isolation used to trust that it was, so a free
//! hub with 8 spokes got 6 copies of its 5-fold root and every mode above was listed one
//! index too high. Every listing must now be a partition: consecutive indices, one
//! certificate per cluster with as many roots as its counts differ by, brackets that never
//! overlap, and the symmetric multiplicities at the spokes' own frequencies.

use std::time::Instant;

use gyrobeam_exact::{ExactModel, NaturalFrequency};

use crate::structure_stars::{spoke_rad_s, star_frame, EI_IN, EI_OUT};

/// Checks that `roots` (from index 1) are a certified partition and returns the groups as
/// (first position, multiplicity).
fn check_partition(
    model: &ExactModel,
    roots: &[NaturalFrequency],
    what: &str,
) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut k = 0;
    let mut last_top = 0.0;
    while k < roots.len() {
        let r = roots[k];
        let m = r.multiplicity.max(1);
        assert!(k + m <= roots.len() || roots.len() < k + m, "{what}");
        for (j, x) in roots.iter().enumerate().skip(k).take(m) {
            assert_eq!(x.index, j + 1, "{what}: position {j}: {x:?}");
            assert_eq!(
                (x.omega_rad_s, x.bracket, x.counts, x.multiplicity),
                (r.omega_rad_s, r.bracket, r.counts, r.multiplicity),
                "{what}: a cluster's members differ"
            );
        }
        if r.omega_rad_s > 0.0 {
            assert_eq!(r.counts, (k, k + m), "{what}: root {}: {r:?}", k + 1);
            let (a, b) = r.bracket;
            assert!(a <= r.omega_rad_s && r.omega_rad_s <= b, "{what}: {r:?}");
            assert!(
                a >= last_top,
                "{what}: root {} overlaps the one below: {r:?}",
                k + 1
            );
            last_top = b;
            // The credited counts are the evaluated ones here (the clamp acts only inside a
            // band, and the merged cluster's ends lie outside it).
            assert_eq!(model.evaluate(a).count, k, "{what}: N(a) of {r:?}");
            assert_eq!(model.evaluate(b).count, k + m, "{what}: N(b) of {r:?}");
        }
        out.push((k, m));
        k += m;
    }
    out
}

/// The multiplicity listed at `w` (relative `1e-11`: the rounding floor of these models is
/// $\epsilon EAL^2/EI = 4.4\cdot10^{-12}$), 0 if no root is there.
fn multiplicity_at(roots: &[NaturalFrequency], w: f64) -> usize {
    roots
        .iter()
        .find(|r| ((r.omega_rad_s - w) / w).abs() < 1e-11)
        .map_or(0, |r| r.multiplicity)
}

#[test]
fn stars_of_3_to_16_spokes_list_each_cluster_once_with_its_multiplicity() {
    let t0 = Instant::now();
    let mut checked = 0;
    for clamped in [false, true] {
        let w_out = spoke_rad_s(EI_OUT, clamped);
        let w_in = spoke_rad_s(EI_IN, clamped);
        for n in 3..=16 {
            for p in [0.0, 1e-9, 1e-7, 1e-5, 1e-3, 1e-2] {
                let what = format!("{n} spokes, clamped {clamped}, perturbed {p:e}");
                let model = ExactModel::new(&star_frame(n, clamped, p)).unwrap();
                let roots = model.below(1.05 * w_in).unwrap();
                check_partition(&model, &roots, &what);
                // Module docs of tests/structure_stars.rs: n - 3 copies of each spoke
                // frequency, n - 4 out of the plane once spoke 0 differs there.
                let out = if p == 0.0 { n - 3 } else { n.saturating_sub(4) };
                assert_eq!(
                    multiplicity_at(&roots, w_out),
                    out,
                    "{what}: out of the plane"
                );
                assert_eq!(multiplicity_at(&roots, w_in), n - 3, "{what}: in the plane");
                // The stiffer spoke's own root is distinct and just above (within p: its
                // own frequency rises by p/2; the star's other roots are > 1e-4 away).
                if p > 0.0 && p <= 1e-5 && n >= 4 {
                    let near = roots
                        .iter()
                        .filter(|r| {
                            let d = (r.omega_rad_s - w_out) / w_out;
                            d > 1e-11 && d < p
                        })
                        .count();
                    assert_eq!(near, 1, "{what}: {roots:?}");
                }
                checked += 1;
            }
        }
    }
    eprintln!(
        "{checked} star listings checked in {:.1} s",
        t0.elapsed().as_secs_f64()
    );
}

/// The case: a free hub with 8 identical spokes. The 5-fold root at the spoke's
/// out-of-plane cantilever frequency is listed once, as indices 2-6 (after the 0 Hz
/// nutation entry), and the roots above it keep their indices; with one spoke's EI changed
/// by 1e-6 it is 4-fold and its fifth copy moves just above it.
#[test]
fn a_free_hub_with_8_spokes_has_one_5_fold_root() {
    let w = spoke_rad_s(EI_OUT, false);
    let model = ExactModel::new(&star_frame(8, false, 0.0)).unwrap();
    let roots = model.natural_frequencies(20).unwrap();
    let groups = check_partition(&model, &roots, "8 spokes");
    assert_eq!(groups[0], (0, 1));
    assert_eq!(groups[1], (1, 5));
    assert!(((roots[1].omega_rad_s - w) / w).abs() < 1e-11);
    assert!(roots[6].omega_rad_s > w * (1.0 + 1e-3), "{:?}", roots[6]);
    let model = ExactModel::new(&star_frame(8, false, 1e-6)).unwrap();
    let roots = model.natural_frequencies(20).unwrap();
    let groups = check_partition(&model, &roots, "8 spokes, perturbed");
    assert_eq!(&groups[..3], &[(0, 1), (1, 4), (5, 1)]);
    let d = (roots[5].omega_rad_s - w) / w;
    assert!(d > 1e-11 && d < 1e-6, "{d:e}");
}

/// Many clamped spokes: the hub's six freedoms are the only joint coordinates, and at the
/// spokes' clamped-clamped frequency every member's $J_0$ steps together (by $n$) while
/// $n - 3$ roots sit exactly on that pole. (1000 spokes list their 997-fold root too, in
/// about 30 s: near the pole each member adds an extra coordinate to the dense matrix.)
#[test]
fn a_hub_with_250_clamped_spokes_lists_a_247_fold_root() {
    let t0 = Instant::now();
    let w = spoke_rad_s(EI_OUT, true);
    let model = ExactModel::new(&star_frame(250, true, 0.0)).unwrap();
    let roots = model.below(w * 1.01).unwrap();
    eprintln!(
        "250 clamped spokes: {} roots below 1.01 x the spoke frequency in {:.2} s",
        roots.len(),
        t0.elapsed().as_secs_f64()
    );
    check_partition(&model, &roots, "250 spokes");
    assert_eq!(multiplicity_at(&roots, w), 247);
}
