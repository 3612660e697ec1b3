//! The one whirl rule (`gyrobeam_numerics::tilt_ellipse`) and the imbalance excitation
//! measure (`gyrobeam_response::participation`) on the kind of model that showed both
//! wrong: a rigid bus with two booms and a wheel on the bus, anisotropic (the booms bend
//! differently in and out of their plane).
//!
//! The wheel's axis is z, normal to the plane of the booms (along ±y). The mirror z -> -z
//! splits the modes: in-plane ones (ux, uy, rz) never tilt the wheel (its tilt is rx, ry),
//! so they have no whirl, yet the static imbalance (a radial force in the x-y plane) drives
//! those that move the bus along x or y; out-of-plane ones tilt the wheel (a whirl, from the
//! gyroscopic coupling) and the dynamic imbalance (a radial torque) drives them. With
//! equal booms (`bus(5.0)`) the mirror y -> -y also holds, and the in-plane modes that
//! only turn the bus about z are reached by no rotating load at all.

use gyrobeam::pde::Whirl;
use gyrobeam_numerics::{largest_rotation, tilt_ellipse, EllipseSense};
use gyrobeam_response::*;
use gyrobeam_structure::{FeOptions, SpinSelection, StructureAnalysis, StructureModel};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64 as C;

/// The bus with booms of 5 m (+y) and `boom_b_m` (-y), the wheel on the bus.
fn bus(boom_b_m: f64) -> StructureModel {
    let boom = |name: &str, to: &str| {
        format!(
            r#"{{"name": "{name}", "from": "bus", "to": "{to}", "mass_per_length_kg_m": 2.0,
              "ea_n": 1.0e8, "section_y": [1.0, 0.0, 0.0], "ei_y_n_m2": 4000.0,
              "ei_z_n_m2": 2500.0, "gj_n_m2": 3000.0, "polar_inertia_per_length_kg_m": 0.01,
              "elements": 8}}"#
        )
    };
    let text = format!(
        r#"{{
  "nodes": [
    {{"name": "bus", "position_m": [0.0, 0.0, 0.0]}},
    {{"name": "tip_a", "position_m": [0.0, 5.0, 0.0]}},
    {{"name": "tip_b", "position_m": [0.0, {}, 0.0]}}
  ],
  "beams": [{}, {}],
  "rigid_bodies": [
    {{"name": "bus", "node": "bus", "mass_kg": 200.0,
     "inertia_kg_m2": [[80.0, 0.0, 0.0], [0.0, 60.0, 0.0], [0.0, 0.0, 100.0]],
     "offset_m": [0.0, 0.0, 0.0]}}
  ],
  "rotors": [
    {{"name": "wheel", "node": "bus", "axis": [0.0, 0.0, 1.0], "mass_kg": 5.0,
     "spin_inertia_kg_m2": 0.5, "transverse_inertia_kg_m2": 0.3, "spin_rad_s": 100.0}}
  ]
}}"#,
        -boom_b_m,
        boom("boom_a", "tip_a"),
        boom("boom_b", "tip_b")
    );
    StructureModel::from_json_str(&text).unwrap()
}

/// The modal model keeping every elastic mode (no truncation, so the direct solve of the
/// full matrices is the same model).
fn modal_all(model: &StructureModel) -> ModalModel {
    let parts = StructureParts::new(model).unwrap();
    let keep = parts.elastic_modes();
    parts.modal_model(model, keep).unwrap()
}

const BRANCHES: usize = 10;

fn grid(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

#[test]
fn the_rule_is_scale_free_and_states_its_thresholds() {
    let axis = [0.0, 0.0, 1.0];
    // A circular forward tilt: Re((1, -i, 0) e^{iwt}) = (cos wt, sin wt, 0) turns x -> y
    // about +z.
    let th = [C::new(1.0, 0.0), C::new(0.0, -1.0), C::new(0.0, 0.0)];
    for s in [1e-30, 1.0, 1e30] {
        let t = th.map(|v| v * s);
        let e = tilt_ellipse(t, axis, largest_rotation([t]), true);
        assert_eq!(e.sense, EllipseSense::CounterClockwise);
        assert!((e.semi_major_rad / s - 1.0).abs() < 1e-15);
        // The same tilt inside a mode rotating 1e3 (above 1e-4) and 1e5 (below) times more
        // elsewhere.
        let big = [C::new(1e3 * s, 0.0), C::new(0.0, 0.0), C::new(0.0, 0.0)];
        let r = largest_rotation([t, big]);
        assert_eq!(
            tilt_ellipse(t, axis, r, true).sense,
            EllipseSense::CounterClockwise
        );
        let big = [C::new(1e5 * s, 0.0), C::new(0.0, 0.0), C::new(0.0, 0.0)];
        let r = largest_rotation([t, big]);
        assert_eq!(
            tilt_ellipse(t, axis, r, true).sense,
            EllipseSense::Degenerate
        );
        // Nothing spins: no whirl.
        assert_eq!(
            tilt_ellipse(t, axis, s, false).sense,
            EllipseSense::Degenerate
        );
    }
    // A line to the shape's precision: minor axis 2e-8 of the largest rotation whirls,
    // 5e-9 does not; (1, -ib) turns x -> y for b > 0. A flat genuine ellipse (1e-6) keeps
    // its sense.
    for (b, sense) in [
        (2e-8, EllipseSense::CounterClockwise),
        (-2e-8, EllipseSense::Clockwise),
        (1e-6, EllipseSense::CounterClockwise),
        (5e-9, EllipseSense::Degenerate),
    ] {
        let t = [C::new(1.0, 0.0), C::new(0.0, -b), C::new(0.0, 0.0)];
        let e = tilt_ellipse(t, axis, 1.0, true);
        assert_eq!(e.sense, sense, "{b}");
        assert!(
            (e.semi_minor_rad - b.abs()).abs() < 1e-20,
            "{}",
            e.semi_minor_rad
        );
    }
    // The issue's ellipse: 2e-40 x 1e-43 rad in a mode whose booms turn 0.13 rad.
    let t = [C::new(2e-40, 0.0), C::new(0.0, 1e-43), C::new(0.0, 0.0)];
    assert_eq!(
        tilt_ellipse(t, axis, 0.13, true).sense,
        EllipseSense::Degenerate
    );
}

/// Out-of-plane share of a mode's node motion, from the FE shape: |uz, rx, ry| against
/// |ux, uy, rz| (rotations weighted by the 5 m boom length to compare with metres).
fn out_of_plane(m: &gyrobeam_structure::StructureMode) -> f64 {
    let (mut o, mut i) = (0.0, 0.0);
    for n in &m.nodes {
        let (u, r) = (n.displacement_m, n.rotation_rad);
        o += u[2].norm_sqr() + 25.0 * (r[0].norm_sqr() + r[1].norm_sqr());
        i += u[0].norm_sqr() + u[1].norm_sqr() + 25.0 * r[2].norm_sqr();
    }
    o / (o + i)
}

#[test]
fn a_crossing_has_one_whirl_on_every_grid_and_in_every_analysis() {
    for boom_b in [5.0, 3.0] {
        let model = bus(boom_b);
        let modal = modal_all(&model);
        let rows: Vec<Vec<CriticalSpeed>> = [grid(1.0, 100.0, 41), grid(1.0, 100.0, 57), {
            grid(2.0, 90.0, 33)
        }]
        .iter()
        .map(|g| modal_critical_speeds(&modal, 0, &[1.0], g, BRANCHES).unwrap())
        .collect();
        // Same crossings and labels on the three grids.
        for r in &rows[1..] {
            let key = |v: &[CriticalSpeed]| -> Vec<(usize, Whirl)> {
                v.iter()
                    .filter(|c| c.speed_rad_s > 2.0 && c.speed_rad_s < 90.0)
                    .map(|c| (c.mode, c.whirl))
                    .collect()
            };
            assert_eq!(key(r), key(&rows[0]), "boom {boom_b}");
        }
        let fe = StructureAnalysis::new(&model, BRANCHES, &FeOptions::default()).unwrap();
        let sel = SpinSelection::new(&fe, &["wheel".to_string()]).unwrap();
        let exact = gyrobeam_exact::ExactStructure::new(&model).unwrap();
        let esel = exact.selection(&["wheel".to_string()]).unwrap();
        let mut labelled = [0usize; 2];
        for c in &rows[0] {
            let (s, k) = (c.speed_rad_s, c.mode - 1);
            // complex-modes (the modal model's damped-mode listing, undamped here).
            let st = StateModel::undamped(&modal, &modal.system.spins_with(Some(0), s)).unwrap();
            let cm = st.complex_modes(&modal);
            let listed = modal_branches(&modal, 0, s).unwrap();
            let extra = listed.len() - cm.modes.len();
            assert_eq!(cm.modes[k - extra].whirl_by_rotor[0], c.whirl, "{c:?}");
            // modes and campbell, finite elements and exact.
            let m = gyrobeam_structure::modes(&fe, &sel, s, BRANCHES).unwrap();
            assert_eq!(
                m.modes[k].whirl_by_rotor["wheel"], c.whirl,
                "fe modes {c:?}"
            );
            let cf = gyrobeam_structure::campbell(&fe, &sel, &[s], BRANCHES).unwrap();
            assert_eq!(cf.whirl[0][k], c.whirl, "fe campbell {c:?}");
            let em = exact.modes(&esel, s, BRANCHES, 2).unwrap();
            assert_eq!(
                em.report.modes[k].whirl_by_rotor["wheel"], c.whirl,
                "exact {c:?}"
            );
            let ec = exact.campbell(&esel, &[s], BRANCHES).unwrap();
            assert_eq!(ec.whirl[0][k], c.whirl, "exact campbell {c:?}");
            // The physics: in-plane modes never tilt the wheel (mirror z -> -z), nor do
            // the out-of-plane ones that equal booms make symmetric under y -> -y (the bus
            // translates along z without turning): none. The other out-of-plane modes
            // tilt the bus, and at speed the wheel's gyroscopic coupling makes it whirl.
            let oop = out_of_plane(&m.modes[k]);
            assert!(!(1e-12..=1.0 - 1e-12).contains(&oop), "{oop} {c:?}");
            let bus_tilt = {
                let r = m.modes[k].nodes[0].rotation_rad;
                (r[0].norm_sqr() + r[1].norm_sqr()).sqrt()
            };
            let largest = largest_rotation(m.modes[k].nodes.iter().map(|n| n.rotation_rad));
            // (Zero by symmetry is zero to the eigenvectors' rounding, ~1e-12 of the
            // largest rotation; the other modes tilt the bus by at least 6e-3 of it, far
            // from the rule's 1e-4 either way.)
            if oop < 0.5 || bus_tilt < 1e-8 * largest {
                assert_eq!(c.whirl, Whirl::None, "{c:?}");
                labelled[0] += 1;
            } else {
                assert!(bus_tilt > 1e-3 * largest, "{bus_tilt} {largest} {c:?}");
                assert_ne!(c.whirl, Whirl::None, "{c:?}");
                labelled[1] += 1;
            }
        }
        assert!(labelled[0] >= 3 && labelled[1] >= 2, "{labelled:?}");
    }
}

/// $f^H(K - \omega^2M + i\omega G)^{-1}f$ from the system's own matrices (dense).
fn collocated(sys: &LinearGyroscopicSystem, spins: &[f64], f: &DVector<C>, w: f64) -> f64 {
    let (m, k, g) = (
        sys.mass_matrix().to_dense(),
        sys.stiffness_matrix().to_dense(),
        sys.gyroscopic_at(spins),
    );
    let z = DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| {
        C::new(k[(i, j)] - w * w * m[(i, j)], w * g[(i, j)])
    });
    let q = z.lu().solve(f).unwrap();
    f.dotc(&q).re
}

#[test]
fn the_shares_equal_a_direct_solve_of_the_full_matrices() {
    // Independent of the modal machinery: the residue c of mode k in the collocated
    // response H is (H(w(1 - e)) - H(w(1 + e))) e / 2 (the term c w_k/(w_k - w) is +-c/e
    // there), and the share is R/(R + |H(w(1 - d)) - R|), R = c/d, d = 1e-2
    // (gyrobeam_response::participation), all from dense solves of K - w^2 M + i w G.
    // Errors: the background's slope adds O(e^2); the pole w of the reduction (the
    // frequency the crossing reports) lies ~1e-9 relative from the direct one, which
    // shifts the difference by (1e-9/e)^2 = 1e-8 at e = 1e-5 and H at 1 % detuning by
    // 1e-9/d = 1e-7: 1e-5 bounds them.
    let mut checked = 0;
    for boom_b in [5.0, 3.0] {
        let model = bus(boom_b);
        let modal = modal_all(&model);
        let sys = &modal.system;
        let rows = modal_critical_speeds(&modal, 0, &[1.0, 2.0], &grid(1.0, 100.0, 41), 8).unwrap();
        for c in &rows {
            let spins = sys.spins_with(Some(0), c.speed_rad_s);
            let w = c.frequency_hz * std::f64::consts::TAU;
            let r = &sys.rotors()[0];
            let loads = [
                sys.rotating_load("t", &r.node, r.axis, 1.0, false).unwrap(),
                sys.rotating_load("t", &r.node, r.axis, 1.0, true).unwrap(),
                sys.node_load("t", &r.node, r.axis, false).unwrap(),
            ];
            let ours = [
                c.radial_force_share.unwrap(),
                c.radial_torque_share.unwrap(),
                c.axial_force_share.unwrap(),
            ];
            for (f, share) in loads.iter().zip(ours) {
                let e = 1e-5;
                let h = |x: f64| collocated(sys, &spins, f, w * x);
                let residue = (h(1.0 - e) - h(1.0 + e)) * e / 2.0;
                let d = participation::DETUNING;
                let big = residue / d;
                let direct = if residue > 1e-12 * h(1.0 - d).abs().max(big) {
                    big / (big + (h(1.0 - d) - big).abs())
                } else {
                    0.0
                };
                if direct > 1e-6 {
                    assert!(
                        (share - direct).abs() < 1e-5 * direct,
                        "{share} {direct} {c:?}"
                    );
                    checked += 1;
                } else {
                    assert!(share < 1e-6, "{share} {direct} {c:?}");
                }
            }
        }
    }
    assert!(checked >= 20, "{checked}");
}

/// The steady collocated response to the wheel's rotating force (`torque` false: a static
/// imbalance 1e-5 kg m) or torque (a dynamic imbalance 1e-6 kg m^2) at speed `s`, turning
/// forward at frequency s, by a direct solve.
fn imbalance_response(sys: &LinearGyroscopicSystem, s: f64, torque: bool) -> f64 {
    let r = &sys.rotors()[0];
    let u = if torque { 1e-6 } else { 1e-5 };
    let f = sys
        .rotating_load("t", &r.node, r.axis, 1.0, torque)
        .unwrap()
        * C::new(u * s * s, 0.0);
    collocated(sys, &sys.spins_with(Some(0), s), &f, s).abs()
}

#[test]
fn a_crossing_flagged_excited_resonates_and_one_not_flagged_does_not() {
    // The issue's test of resonance: the imbalance response 1e-4 below the critical speed
    // (speed and forcing frequency move together, as the wheel spins up) against its level
    // 2 % below. Before, excited_by_imbalance was "forward whirl at order 1": false at the
    // in-plane modes that the static imbalance drives (whirl none).
    let mut seen = [0usize; 3];
    for boom_b in [5.0, 3.0] {
        let model = bus(boom_b);
        let modal = modal_all(&model);
        let sys = &modal.system;
        for c in modal_critical_speeds(&modal, 0, &[1.0], &grid(1.0, 100.0, 41), 8).unwrap() {
            let shares = [
                c.radial_force_share.unwrap(),
                c.radial_torque_share.unwrap(),
            ];
            assert_eq!(
                c.excited_by_imbalance,
                shares.iter().any(|&x| x >= participation::EXCITED_SHARE),
                "{c:?}"
            );
            for (torque, share) in [(false, shares[0]), (true, shares[1])] {
                let near = imbalance_response(sys, c.speed_rad_s * (1.0 - 1e-4), torque);
                let away = imbalance_response(sys, c.speed_rad_s * (1.0 - 2e-2), torque);
                if share >= participation::EXCITED_SHARE {
                    assert!(near > 8.0 * away, "{near} {away} {torque} {c:?}");
                    seen[0] += 1;
                } else if share < 1e-6 {
                    assert!(near < 1.2 * away, "{near} {away} {torque} {c:?}");
                    seen[1] += 1;
                }
            }
            if c.whirl == Whirl::None && c.excited_by_imbalance {
                seen[2] += 1;
            }
        }
    }
    // Both kinds, and flagged crossings of no whirl (the issue's case).
    assert!(seen[0] >= 6 && seen[1] >= 6 && seen[2] >= 3, "{seen:?}");
}

/// Modes whose joints are at rest: the l-frame with two more copies of its first arm
/// between the same nodes has the arm's clamped-clamped frequencies twice over, the three
/// arms deforming against each other with the bus and the elbow still (the first at
/// $4.730^2\sqrt{EI_z/(mL^4)}$, 8.2234 Hz). The wheels do not tilt in them, so they have no
/// whirl. The exact method's joint amplitudes are then rounding; with them as the rule's
/// scale it called both modes forward (the finite-element method, whose scale takes the
/// arms' mesh points, none). The scale now includes the members' chords and the insides of
/// members at a pole, and both methods call them none; every other mode gets the same
/// label from both (the finite-element method with the model's 20 elements an arm).
#[test]
fn modes_with_the_joints_at_rest_have_no_whirl_by_either_method() {
    let mut v: serde_json::Value =
        serde_json::from_str(gyrobeam_structure::examples::l_frame()).unwrap();
    let b = v["beams"][0].clone();
    for name in ["copy1", "copy2"] {
        let mut c = b.clone();
        c["name"] = name.into();
        v["beams"].as_array_mut().unwrap().push(c);
    }
    let model = StructureModel::from_json_str(&v.to_string()).unwrap();
    let modes = 8;
    let exact = gyrobeam_exact::ExactStructure::new(&model).unwrap();
    let sel = exact.selection(&[]).unwrap();
    let spins = [300.0];
    let ex = exact.campbell(&sel, &spins, modes).unwrap();
    let a = StructureAnalysis::new(&model, modes, &FeOptions::default()).unwrap();
    let fe_sel = SpinSelection::new(&a, &[]).unwrap();
    let fe = gyrobeam_structure::campbell(&a, &fe_sel, &spins, modes).unwrap();
    let clamped_hz = 4.730_040_744_862_704f64.powi(2) * (2e4 / (6.0 * 625.0f64)).sqrt()
        / (2.0 * std::f64::consts::PI);
    let at_rest: Vec<usize> = (0..modes)
        .filter(|&k| ((ex.frequency_hz[0][k] - clamped_hz) / clamped_hz).abs() < 1e-9)
        .collect();
    assert_eq!(at_rest.len(), 2, "{:?}", ex.frequency_hz[0]);
    for k in 0..modes {
        let f = ex.frequency_hz[0][k];
        assert!(
            ((fe.frequency_hz[0][k] - f) / f.max(1e-300)).abs() < 1e-3 || f < 1e-2,
            "mode {}: exact {f} Hz, FE {} Hz",
            k + 1,
            fe.frequency_hz[0][k]
        );
        assert_eq!(ex.whirl[0][k], fe.whirl[0][k], "mode {} at {f} Hz", k + 1);
        if at_rest.contains(&k) {
            assert_eq!(ex.whirl[0][k], Whirl::None, "mode {} at {f} Hz", k + 1);
        }
    }
}
