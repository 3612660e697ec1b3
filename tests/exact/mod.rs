//! The exact dynamic-stiffness method (gyrobeam-exact) against closed forms, the beam
//! solver and textbook frequency equations.

mod cli;
mod clusters;
mod continuation;
mod examples;
mod fe_count;

use std::f64::consts::PI;

use gyrobeam_exact::{
    Cmg, ExactModel, Factorisation, Frame, Joint, Member, RigidBody, Rotor, Section, Support,
};
use num_complex::Complex64 as C64;

/// Free-free roots of cos x cosh x = 1 (Blevins, Formulas for Natural Frequency and Mode
/// Shape, table 8-1, checked by a 30-digit mpmath root: 10.99560783800167 is the third
/// root, not the often-quoted 10.9956078380668).
const FREE_FREE: [f64; 3] = [
    4.730_040_744_862_704,
    7.853_204_624_095_838,
    10.995_607_838_001_671,
];
/// Cantilever roots of cos x cosh x = -1 (same table, same 30-digit check).
const CANTILEVER: [f64; 3] = [
    1.875_104_068_711_961,
    4.694_091_132_974_175,
    7.854_757_438_237_613,
];

fn section(ei_y: f64, ei_z: f64) -> Section {
    Section {
        ea_n: 4.0e6,
        ei_y_n_m2: ei_y,
        ei_z_n_m2: ei_z,
        gj_n_m2: 2.5e4,
        mass_per_length_kg_m: 15.0,
        polar_inertia_per_length_kg_m: 2.5,
    }
}

/// One member of length `l` along a skew direction (so every rotation is exercised).
fn single_beam(l: f64, s: Section, clamped: bool) -> Frame {
    let d = [3.0 / 13.0, 4.0 / 13.0, 12.0 / 13.0];
    Frame {
        joints: vec![
            Joint {
                position_m: [1.0, -2.0, 0.5],
            },
            Joint {
                position_m: [1.0 + l * d[0], -2.0 + l * d[1], 0.5 + l * d[2]],
            },
        ],
        members: vec![Member {
            from: 0,
            to: 1,
            section_y: [1.0, 0.0, 0.0],
            section: s,
        }],
        supports: if clamped {
            vec![Support {
                joint: 0,
                fixed: [true; 6],
            }]
        } else {
            Vec::new()
        },
        ..Frame::default()
    }
}

/// Union of the classical single-beam families, ascending.
fn classical(
    l: f64,
    s: &Section,
    bending: &[f64],
    rod: impl Fn(usize) -> f64,
    n: usize,
) -> Vec<f64> {
    let mut w = Vec::new();
    for ei in [s.ei_y_n_m2, s.ei_z_n_m2] {
        for x in bending {
            w.push(x * x * (ei / (s.mass_per_length_kg_m * l.powi(4))).sqrt());
        }
    }
    for k in 1..=n {
        w.push(rod(k) / l * (s.ea_n / s.mass_per_length_kg_m).sqrt());
        w.push(rod(k) / l * (s.gj_n_m2 / s.polar_inertia_per_length_kg_m).sqrt());
    }
    w.sort_by(f64::total_cmp);
    w
}

fn max_rel(found: &[f64], expect: &[f64]) -> f64 {
    found
        .iter()
        .zip(expect)
        .map(|(a, b)| ((a - b) / b).abs())
        .fold(0.0, f64::max)
}

#[test]
fn free_free_beam_matches_the_classical_tables() {
    let l = 10.0;
    let s = section(11820.0, 30000.0);
    let model = ExactModel::new(&single_beam(l, s, false)).unwrap();
    // Listing: the nutation branch at 0 Hz (zero spin), then the elastic frequencies.
    let expect = classical(l, &s, &FREE_FREE, |k| k as f64 * PI, 3);
    let cut = expect[5];
    let roots = model.below(cut * 1.0001).unwrap();
    assert_eq!(roots[0].omega_rad_s, 0.0);
    let w: Vec<f64> = roots[1..].iter().map(|r| r.omega_rad_s).collect();
    let err = max_rel(&w, &expect[..6]);
    eprintln!("free-free single beam: max rel error {err:.2e}");
    assert_eq!(w.len(), 6, "{w:?} vs {expect:?}");
    assert!(err < 1e-12, "{err}");
    for (i, r) in roots.iter().enumerate() {
        assert_eq!(r.index, i + 1);
        if r.omega_rad_s > 0.0 {
            assert_eq!(r.counts, (i, i + 1), "{r:?}");
        }
    }
}

#[test]
fn cantilever_matches_the_classical_tables() {
    let l = 7.0;
    let s = section(11820.0, 30000.0);
    let model = ExactModel::new(&single_beam(l, s, true)).unwrap();
    let expect = classical(l, &s, &CANTILEVER, |k| (2 * k - 1) as f64 * PI / 2.0, 3);
    let roots = model.natural_frequencies(6).unwrap();
    let w: Vec<f64> = roots.iter().map(|r| r.omega_rad_s).collect();
    let err = max_rel(&w, &expect[..6]);
    eprintln!("cantilever single beam: max rel error {err:.2e}");
    assert!(err < 1e-12, "{w:?} vs {expect:?}");
}

#[test]
fn equal_bending_planes_give_double_roots_with_multiplicity() {
    let l = 10.0;
    let s = section(11820.0, 11820.0);
    let model = ExactModel::new(&single_beam(l, s, false)).unwrap();
    let roots = model.natural_frequencies(5).unwrap();
    let w1 = FREE_FREE[0].powi(2) * (11820.0 / (15.0 * l.powi(4))).sqrt();
    assert_eq!(roots[0].omega_rad_s, 0.0);
    for r in &roots[1..3] {
        assert_eq!(r.multiplicity, 2, "{r:?}");
        assert!(((r.omega_rad_s - w1) / w1).abs() < 1e-12, "{r:?}");
        assert_eq!(r.counts, (1, 3));
    }
}

/// The thesis' section 5.4 beam as a frame: beam along z from the free end (joint 0) to the
/// rotor (joint 1), local y = global x = the spin axis, so `ei_y` is the in-plane stiffness.
fn thesis_frame(spin_rad_s: f64, ea_n: f64) -> (Frame, gyrobeam_pde::Model) {
    let m = gyrobeam_pde::Model::thesis();
    let b = &m.beam();
    let r = &m.rotor();
    let frame = Frame {
        joints: vec![
            Joint {
                position_m: [0.0, 0.0, 0.0],
            },
            Joint {
                position_m: [0.0, 0.0, b.length_m],
            },
        ],
        members: vec![Member {
            from: 0,
            to: 1,
            section_y: [1.0, 0.0, 0.0],
            section: Section {
                ea_n,
                ei_y_n_m2: b.ei_in_plane_n_m2,
                ei_z_n_m2: b.ei_out_of_plane_n_m2,
                gj_n_m2: b.gj_n_m2,
                mass_per_length_kg_m: b.mass_per_length_kg_m,
                polar_inertia_per_length_kg_m: b.polar_inertia_per_length_kg_m,
            },
        }],
        rotors: vec![Rotor {
            joint: 1,
            axis: [1.0, 0.0, 0.0],
            mass_kg: r.mass_kg,
            spin_inertia_kg_m2: r.spin_inertia_kg_m2,
            transverse_inertia_kg_m2: r.transverse_inertia_kg_m2,
            spin_rad_s,
        }],
        ..Frame::default()
    };
    (frame, m)
}

/// Roots of `f` in `(a, b)` by a fine scan and zeroin (for the textbook frequency equations).
fn scan_roots(f: impl Fn(f64) -> f64, a: f64, b: f64, steps: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let h = (b - a) / steps as f64;
    let mut x0 = a;
    let mut f0 = f(x0);
    for i in 1..=steps {
        let x1 = a + h * i as f64;
        let f1 = f(x1);
        if (f0 > 0.0) != (f1 > 0.0) {
            let r = gyrobeam_campbell::zeroin(&f, x0, f0, x1, f1, 1e-15, 200).unwrap();
            out.push(r.x);
        }
        x0 = x1;
        f0 = f1;
    }
    out
}

/// Out-of-plane family: free beam with tip mass $M_R$ and tip rotary inertia $I_S$ (the
/// spin axis is the out-of-plane bending rotation axis). $f = A\sin + B\cos + C\sinh +
/// D\cosh$ of $\beta z$; rows $f''(0) = 0$, $f'''(0) = 0$, $EI f''(L) - \omega^2 I_S f'(L) = 0$,
/// $EI f'''(L) + \omega^2 M_R f(L) = 0$ (gyrobeam_pde's $u_2$ tip conditions); the 4x4
/// determinant divided by $\cosh x$, as a function of $x = \beta L$.
fn out_of_plane_det(m: &gyrobeam_pde::Model, x: f64) -> f64 {
    let b = &m.beam();
    let l = b.length_m;
    let beta = x / l;
    let w2 = b.ei_out_of_plane_n_m2 * beta.powi(4) / b.mass_per_length_kg_m;
    let (ei, j, mr) = (
        b.ei_out_of_plane_n_m2,
        m.rotor().spin_inertia_kg_m2,
        m.rotor().mass_kg,
    );
    let (s, c, sh, ch) = (x.sin(), x.cos(), x.sinh(), x.cosh());
    let d0 = [s, c, sh, ch];
    let d1 = [c, -s, ch, sh];
    let d2 = [-s, -c, sh, ch];
    let d3 = [-c, s, ch, sh];
    let rows = [
        [0.0, -1.0, 0.0, 1.0],
        [-1.0, 0.0, 1.0, 0.0],
        std::array::from_fn(|k| ei * beta * beta * d2[k] - w2 * j * beta * d1[k]),
        std::array::from_fn::<f64, 4, _>(|k| ei * beta.powi(3) * d3[k] + w2 * mr * d0[k]),
    ];
    let a = nalgebra::Matrix4::from_fn(|i, k| rows[i][k]);
    a.determinant() / ch
}

/// The same determinant expanded along its columns, divided by $EI\,\omega^2 x^4 \cosh x$
/// (cf. gyrobeam_pde::characteristic, $\hat{\mathcal B}$ with $I_S$ for the tip inertia):
/// $m S_1 + (I_S/L^3) S_3 + (M_R/L) S_2 + M_R I_S/(mL^4) S_d$ from the cancellation-free
/// scaled functions, usable at every mode.
fn out_of_plane_expanded(m: &gyrobeam_pde::Model, x: f64) -> f64 {
    let b = &m.beam();
    let l = b.length_m;
    let (mu, j, mr) = (
        b.mass_per_length_kg_m,
        m.rotor().spin_inertia_kg_m2,
        m.rotor().mass_kg,
    );
    let f = gyrobeam_pde::functions::ScaledBeamFunctions::new(x);
    mu * f.one_minus_cc_x4
        + j / l.powi(3) * f.sc_plus_cs_x
        + mr / l * f.sc_minus_cs_x3
        + mr * j / (mu * l.powi(4)) * f.one_plus_cc
}

/// Axial family: free rod with tip mass, $\tan y = -(M_R/mL)\,y$.
fn axial_fn(m: &gyrobeam_pde::Model, y: f64) -> f64 {
    let ratio = m.rotor().mass_kg / m.beam().mass_kg();
    y.sin() + ratio * y * y.cos()
}

/// Union of the three independent families below `w_max`: the beam solver's closed-form
/// in-plane/torsion roots (its mode 1 included), the out-of-plane and the axial roots.
pub(crate) fn thesis_union(spin: f64, ea: f64, w_max: f64) -> Vec<f64> {
    let (_, m) = thesis_frame(spin, ea);
    let b = m.beam();
    let l = b.length_m;
    let mut w: Vec<f64> = gyrobeam_campbell::Spectrum::new(&m, spin)
        .unwrap()
        .below(w_max)
        .unwrap()
        .iter()
        .map(|r| r.omega_rad_s)
        .collect();
    let c = (b.ei_out_of_plane_n_m2 / b.mass_per_length_kg_m).sqrt();
    let x_max = l * (w_max / c).sqrt();
    let oop = scan_roots(|x| out_of_plane_expanded(&m, x), 0.5, x_max * 1.01, 4000);
    // The expansion is the 4x4 determinant (checked where the 4x4 is still accurate).
    let direct = scan_roots(|x| out_of_plane_det(&m, x), 0.5, 12.0, 4000);
    assert!(direct.len() >= 3);
    for (a, b) in direct.iter().zip(&oop) {
        assert!(((a - b) / b).abs() < 1e-12, "{a} vs {b}");
    }
    for x in oop {
        w.push((x / l).powi(2) * c);
    }
    let ka = (b.mass_per_length_kg_m / ea).sqrt() * l;
    for y in scan_roots(|y| axial_fn(&m, y), 0.5, ka * w_max * 1.01, 2000) {
        w.push(y / ka);
    }
    w.retain(|&v| v < w_max);
    w.sort_by(f64::total_cmp);
    w
}

fn thesis_agreement(spin: f64) -> f64 {
    let ea = 4.0e6;
    let w_max = 150.0;
    let (frame, _) = thesis_frame(spin, ea);
    let model = ExactModel::new(&frame).unwrap();
    let exact = model.below(w_max).unwrap();
    let expect = thesis_union(spin, ea, w_max);
    let w: Vec<f64> = exact.iter().map(|r| r.omega_rad_s).collect();
    assert_eq!(w.len(), expect.len(), "spin {spin}: {w:?}\nvs {expect:?}");
    let mut worst: f64 = 0.0;
    for (i, (a, b)) in w.iter().zip(&expect).enumerate() {
        let err = if *b == 0.0 {
            a.abs()
        } else {
            ((a - b) / b).abs()
        };
        assert!(
            err < 1e-12,
            "spin {spin}, root {}: {a} vs {b} ({err:.1e})",
            i + 1
        );
        worst = worst.max(err);
        if exact[i].omega_rad_s > 0.0 {
            assert_eq!(
                exact[i].counts,
                (i, i + exact[i].multiplicity),
                "{:?}",
                exact[i]
            );
        }
    }
    worst
}

#[test]
fn thesis_beam_equals_the_union_of_three_independent_families() {
    for spin in [0.0, 1e-9, 10.0, -250.0, 1e6] {
        let err = thesis_agreement(spin);
        eprintln!("thesis beam at spin {spin} rad/s: max rel error {err:.2e}");
    }
}

/// A rigid gyrostat: one joint, a rigid body with its centre of mass offset from the joint,
/// a massless rotor along z. Nutation $\omega = h/\sqrt{I_aI_b}$ with $I_a$, $I_b$ the
/// transverse principal inertias about the centre of mass (Euler's equations linearised
/// about the spin; e.g. Hughes, Spacecraft Attitude Dynamics, sec. 5.3).
fn gyrostat(spin: f64) -> (Frame, f64, f64) {
    let (ia, ib, ic) = (50.0, 60.0, 40.0);
    let (is, it) = (0.3, 0.2);
    let frame = Frame {
        joints: vec![Joint {
            position_m: [1.0, 2.0, 3.0],
        }],
        rigid_bodies: vec![RigidBody {
            joint: 0,
            mass_kg: 100.0,
            inertia_kg_m2: [[ia, 0.0, 0.0], [0.0, ib, 0.0], [0.0, 0.0, ic]],
            offset_m: [0.3, -0.2, 0.5],
        }],
        rotors: vec![Rotor {
            joint: 0,
            axis: [0.0, 0.0, 2.0],
            mass_kg: 0.0,
            spin_inertia_kg_m2: is,
            transverse_inertia_kg_m2: it,
            spin_rad_s: spin,
        }],
        ..Frame::default()
    };
    let nutation = is * spin.abs() / ((ia + it) * (ib + it)).sqrt();
    (frame, nutation, is * spin)
}

#[test]
fn rigid_gyrostat_nutation_is_h_over_root_ia_ib_at_every_spin() {
    for spin in [1e-9, 1.0, 300.0, -300.0, 1e9] {
        let (frame, nutation, _) = gyrostat(spin);
        let model = ExactModel::new(&frame).unwrap();
        let rule = model.zero_frequency_rule();
        assert_eq!(
            (rule.rigid_motions, rule.negative_at_zero, rule.listed_zeros),
            (6, 5, 0)
        );
        let roots = model.below(1e12).unwrap();
        assert_eq!(roots.len(), 1, "spin {spin}: {roots:?}");
        let err = ((roots[0].omega_rad_s - nutation) / nutation).abs();
        eprintln!("gyrostat at {spin} rad/s: nutation rel error {err:.1e}");
        assert!(
            err < 1e-14,
            "spin {spin}: {} vs {nutation}",
            roots[0].omega_rad_s
        );
        assert_eq!(roots[0].counts, (0, 1));
    }
    // Zero spin: the nutation branch is listed at 0 Hz and nothing else exists.
    let (frame, _, _) = gyrostat(0.0);
    let model = ExactModel::new(&frame).unwrap();
    let rule = model.zero_frequency_rule();
    assert_eq!((rule.negative_at_zero, rule.listed_zeros), (6, 1));
    let roots = model.below(1e12).unwrap();
    assert_eq!(roots.len(), 1);
    assert_eq!(roots[0].omega_rad_s, 0.0);
}

#[test]
fn count_at_zero_plus_comes_from_geometry_not_from_pivots() {
    // Thesis beam at 1e-9 rad/s: the nutation root is ~1.5e-12 rad/s; the count must be 0
    // below it, 1 above it and below the first elastic mode, at any tiny frequency.
    let (frame, m) = thesis_frame(1e-9, 4.0e6);
    let model = ExactModel::new(&frame).unwrap();
    let nut = gyrobeam_campbell::Spectrum::new(&m, 1e-9)
        .unwrap()
        .first(1)
        .unwrap()[0]
        .omega_rad_s;
    for w in [1e-300, 1e-100, 1e-30, nut * 0.999_999] {
        assert_eq!(model.evaluate(w).count, 0, "w = {w}");
    }
    for w in [nut * 1.000_001, 1e-6, 1e-2, 1.0] {
        assert_eq!(model.evaluate(w).count, 1, "w = {w}");
    }
    // Zero spin: mode 1 at 0 Hz counted at every positive frequency below the first elastic.
    let (frame, _) = thesis_frame(0.0, 4.0e6);
    let model = ExactModel::new(&frame).unwrap();
    for w in [1e-300, 1e-30, 1.0] {
        assert_eq!(model.evaluate(w).count, 1, "w = {w}");
    }
}

mod random_frames {
    use super::*;
    use proptest::prelude::*;

    fn arb_frame() -> impl Strategy<Value = Frame> {
        (
            2usize..5,
            prop::collection::vec(-3.0f64..3.0, 12),
            prop::collection::vec(0.5f64..2.0, 24),
            prop::collection::vec(-1.0f64..1.0, 12),
            prop::collection::vec(-500.0f64..500.0, 2),
            0usize..3,
        )
            .prop_map(|(nj, pos, props, axes, spins, support)| {
                let joints: Vec<Joint> = (0..nj)
                    .map(|j| Joint {
                        position_m: [pos[3 * j], pos[3 * j + 1], pos[3 * j + 2] + 4.0 * j as f64],
                    })
                    .collect();
                // A chain plus, with 4 joints, a closing member (a loop).
                let mut pairs: Vec<(usize, usize)> = (1..nj).map(|j| (j - 1, j)).collect();
                if nj == 4 {
                    pairs.push((0, 3));
                }
                let members = pairs
                    .iter()
                    .enumerate()
                    .map(|(i, &(a, b))| Member {
                        from: a,
                        to: b,
                        section_y: [props[i] - 1.0, 1.0, props[i + 6] - 0.7],
                        section: Section {
                            ea_n: 1e6 * props[i],
                            ei_y_n_m2: 1e4 * props[i + 1],
                            ei_z_n_m2: 1e4 * props[i + 2],
                            gj_n_m2: 1e4 * props[i + 3],
                            mass_per_length_kg_m: 10.0 * props[i + 4],
                            polar_inertia_per_length_kg_m: props[i + 5],
                        },
                    })
                    .collect();
                let rotors = (0..2)
                    .map(|k| Rotor {
                        joint: k % nj,
                        axis: [axes[3 * k] + 0.1, axes[3 * k + 1], axes[3 * k + 2]],
                        mass_kg: 3.0 * props[10 + k],
                        spin_inertia_kg_m2: 0.3 * props[12 + k],
                        transverse_inertia_kg_m2: 0.2 * props[14 + k],
                        spin_rad_s: spins[k],
                    })
                    .collect();
                let rigid_bodies = vec![RigidBody {
                    joint: nj - 1,
                    mass_kg: 20.0 * props[16],
                    inertia_kg_m2: [[5.0, 0.5, 0.0], [0.5, 4.0, 0.2], [0.0, 0.2, 6.0]],
                    offset_m: [axes[6], axes[7], axes[8]],
                }];
                let supports = match support {
                    0 => Vec::new(),
                    1 => vec![Support {
                        joint: 0,
                        fixed: [true; 6],
                    }],
                    _ => vec![Support {
                        joint: 0,
                        fixed: [true, true, true, false, false, false],
                    }],
                };
                // A CMG on the last joint, gimbal normal to its spin axis.
                let g = [axes[9], axes[10] + 0.2, axes[11]];
                let cmgs = vec![Cmg {
                    joint: nj - 1,
                    gimbal_axis: g,
                    spin_axis: [g[1], -g[0], 0.0],
                    mass_kg: 2.0,
                    spin_inertia_kg_m2: 0.1 * props[17],
                    transverse_inertia_kg_m2: 0.06,
                    gimbal_inertia_kg_m2: 0.02,
                    gimbal_stiffness_n_m_rad: 300.0 * props[18],
                    spin_rad_s: 400.0 * axes[0],
                }];
                Frame {
                    joints,
                    members,
                    rigid_bodies,
                    rotors,
                    cmgs,
                    supports,
                }
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
        #[test]
        fn count_is_monotone_and_every_root_is_certified(frame in arb_frame()) {
            let model = ExactModel::new(&frame).unwrap();
            let roots = model.natural_frequencies(12).unwrap();
            prop_assert_eq!(roots.len(), 12);
            let mut k = 0;
            while k < roots.len() {
                let r = roots[k];
                prop_assert_eq!(r.index, k + 1);
                if r.omega_rad_s > 0.0 {
                    prop_assert_eq!(r.counts, (k, k + r.multiplicity));
                    // Re-evaluate the certificate at the bracket ends.
                    let (a, b) = r.bracket;
                    prop_assert_eq!(model.evaluate(a).count, k);
                    prop_assert_eq!(model.evaluate(b).count, k + r.multiplicity, "{:?} {:?}", r, model.evaluate(b));
                }
                k += r.multiplicity.max(1);
            }
            let top = roots[11].omega_rad_s * 1.5;
            let mut last = 0;
            for i in 1..=200 {
                let w = top * (i as f64 / 200.0).powi(2);
                let c = model.evaluate(w).count;
                prop_assert!(c >= last, "count fell from {} to {} at {}", last, c, w);
                last = c;
            }
        }

        /// The node-block factorisation (the default above `DENSE_ORDER`) against the dense
        /// one on the same frames: the same count at every sample (member poles, gimbal and
        /// rotor frequencies included), $\ln|\det|$ within $10^{-9}$, the same 12 roots
        /// within $10^{-11}$ relative, and the same mode shape at the first simple root.
        #[test]
        fn node_blocks_and_the_dense_factor_agree(frame in arb_frame()) {
            let dense = ExactModel::new(&frame).unwrap().with_factorisation(Factorisation::Dense).unwrap();
            let blocks = ExactModel::new(&frame).unwrap().with_factorisation(Factorisation::Sparse).unwrap();
            let rd = dense.natural_frequencies(12).unwrap();
            let rb = blocks.natural_frequencies(12).unwrap();
            for (a, b) in rd.iter().zip(&rb) {
                let scale = a.omega_rad_s.max(1e-300);
                prop_assert!((a.omega_rad_s - b.omega_rad_s).abs() <= 1e-11 * scale, "{:?} vs {:?}", a, b);
                prop_assert_eq!(a.multiplicity, b.multiplicity);
            }
            let top = rd[11].omega_rad_s * 1.5;
            for i in 1..=100 {
                let w = top * (i as f64 / 100.0).powi(2);
                let ed = dense.evaluate(w);
                let eb = blocks.evaluate(w);
                prop_assert_eq!(ed.count, eb.count, "at {}", w);
                prop_assert!((ed.ln_abs_scaled_det - eb.ln_abs_scaled_det).abs() < 1e-9 * (1.0 + ed.ln_abs_scaled_det.abs()), "{} vs {} at {}", ed.ln_abs_scaled_det, eb.ln_abs_scaled_det, w);
            }
            // The mode of the first simple elastic root from each factor's inverse
            // iteration: the same joint motion (|MAC| of the joint amplitudes above 1 - 1e-9).
            if let Some(r) = rd.iter().find(|r| r.omega_rad_s > 0.0 && r.multiplicity == 1) {
                let (md, mb) = (dense.mode(r.omega_rad_s).unwrap(), blocks.mode(r.omega_rad_s).unwrap());
                let (mut dot, mut nd, mut nb) = (C64::new(0.0, 0.0), 0.0, 0.0);
                for (a, b) in md.joints.iter().flatten().zip(mb.joints.iter().flatten()) {
                    dot += a.conj() * b;
                    nd += a.norm_sqr();
                    nb += b.norm_sqr();
                }
                let mac = dot.norm_sqr() / (nd * nb);
                prop_assert!(mac > 1.0 - 1e-9, "MAC {}", mac);
            }
        }
    }
}

#[test]
fn a_stiffly_locked_gimbal_is_a_rotor_plus_the_gimbal_inertia() {
    // Thesis beam with its rotor replaced by a CMG (gimbal along y, spin along x); with a
    // servo of 1e13 N m/rad the gimbal is locked, i.e. a rotor plus J_g g g^T (locked-gimbal
    // limit of the CMG equations), up to O(coupling / k_g).
    let spin = 80.0;
    let (mut frame, _) = thesis_frame(spin, 4.0e6);
    let r = frame.rotors.pop().unwrap();
    let jg = 0.05;
    frame.cmgs.push(Cmg {
        joint: 1,
        gimbal_axis: [0.0, 1.0, 0.0],
        spin_axis: r.axis,
        mass_kg: r.mass_kg,
        spin_inertia_kg_m2: r.spin_inertia_kg_m2,
        transverse_inertia_kg_m2: r.transverse_inertia_kg_m2,
        gimbal_inertia_kg_m2: jg,
        gimbal_stiffness_n_m_rad: 1e13,
        spin_rad_s: spin,
    });
    let cmg = ExactModel::new(&frame)
        .unwrap()
        .natural_frequencies(12)
        .unwrap();
    let (mut locked, _) = thesis_frame(spin, 4.0e6);
    locked.rigid_bodies.push(RigidBody {
        joint: 1,
        mass_kg: 0.0,
        inertia_kg_m2: [[0.0; 3], [0.0, jg, 0.0], [0.0; 3]],
        offset_m: [0.0; 3],
    });
    let rotor = ExactModel::new(&locked)
        .unwrap()
        .natural_frequencies(12)
        .unwrap();
    for (a, b) in cmg.iter().zip(&rotor) {
        let err = ((a.omega_rad_s - b.omega_rad_s) / b.omega_rad_s).abs();
        assert!(
            err < 1e-9,
            "{} vs {} ({err:.1e})",
            a.omega_rad_s,
            b.omega_rad_s
        );
    }
}

/// Classical Euler-Bernoulli mode shapes (Blevins table 8-1): cantilever
/// $\cosh\beta\xi - \cos\beta\xi - \sigma(\sinh\beta\xi - \sin\beta\xi)$,
/// $\sigma = (\cosh x + \cos x)/(\sinh x + \sin x)$; free-free
/// $\cosh\beta\xi + \cos\beta\xi - \sigma(\sinh\beta\xi + \sin\beta\xi)$,
/// $\sigma = (\cosh x - \cos x)/(\sinh x - \sin x)$.
fn classical_shape(x: f64, s: f64, clamped: bool) -> f64 {
    let b = x * s;
    if clamped {
        let sigma = (x.cosh() + x.cos()) / (x.sinh() + x.sin());
        b.cosh() - b.cos() - sigma * (b.sinh() - b.sin())
    } else {
        let sigma = (x.cosh() - x.cos()) / (x.sinh() - x.sin());
        b.cosh() + b.cos() - sigma * (b.sinh() + b.sin())
    }
}

#[test]
fn member_interior_shapes_are_the_classical_beam_modes() {
    let l = 10.0;
    let s = section(11820.0, 30000.0);
    for (clamped, x, index) in [(true, CANTILEVER[0], 0usize), (false, FREE_FREE[0], 1)] {
        let frame = single_beam(l, s, clamped);
        let model = ExactModel::new(&frame).unwrap();
        let roots = model.natural_frequencies(index + 1).unwrap();
        let mode = model.mode(roots[index].omega_rad_s).unwrap();
        let (axes, _) = frame.member_axes(0).unwrap();
        // Deflection along local y (the softer plane) at 21 stations, normalised at s = 1.
        let along_y = |s: f64| {
            let p = model.member_point(&mode, 0, s).unwrap();
            p[0] * axes[1][0] + p[1] * axes[1][1] + p[2] * axes[1][2]
        };
        let tip = along_y(1.0);
        let mut worst: f64 = 0.0;
        for i in 0..=20 {
            let t = i as f64 / 20.0;
            let got = along_y(t) / tip;
            let expect = classical_shape(x, t, clamped) / classical_shape(x, 1.0, clamped);
            worst = worst.max((got.re - expect).abs()).max(got.im.abs());
        }
        eprintln!(
            "mode shape ({}) vs classical: max deviation {worst:.1e}",
            if clamped { "cantilever" } else { "free-free" }
        );
        assert!(worst < 1e-9, "clamped = {clamped}: {worst}");
    }
}

#[test]
fn rotor_whirl_matches_the_beam_solver() {
    // Thesis beam at 10 rad/s: the in-plane/torsion modes whirl as the beam solver says
    // (both about +x = +b1, forward = counter-clockwise seen from +b1); out-of-plane and
    // axial modes do not tilt the shaft.
    let spin = 10.0;
    let (frame, m) = thesis_frame(spin, 4.0e6);
    let model = ExactModel::new(&frame).unwrap();
    let ch = gyrobeam_pde::Characteristic::new(&m, spin).unwrap();
    let inplane: Vec<f64> = gyrobeam_campbell::Spectrum::new(&m, spin)
        .unwrap()
        .below(100.0)
        .unwrap()
        .iter()
        .map(|r| r.omega_rad_s)
        .collect();
    let mut checked = 0;
    for r in model.below(100.0).unwrap() {
        let mode = model.mode(r.omega_rad_s).unwrap();
        let e = mode.ellipses[0];
        let is_inplane = inplane
            .iter()
            .any(|w| ((w - r.omega_rad_s) / w).abs() < 1e-12);
        if is_inplane {
            assert_eq!(e.whirl, ch.whirl(r.omega_rad_s), "{} rad/s", r.omega_rad_s);
            checked += 1;
        } else {
            assert!(e.semi_major_rad < 1e-9, "{} rad/s: {e:?}", r.omega_rad_s);
        }
    }
    assert!(checked >= 5);
}
