//! Forced response, complex modes, critical speeds and state-space export
//! (`gyrobeam-response`) on the thesis beam's consistent FE model and on small systems with
//! closed-form answers.
// Index loops mirror the bracket scans (mode k over grid points i).
#![allow(clippy::needless_range_loop)]

use gyrobeam::pde::{Model, Whirl};
use gyrobeam_fe::{consistent_model, FrozenModes, GyroscopicModalModel, Keep};
use gyrobeam_response::frf::{direct_solve, log_grid, power_balance};
use gyrobeam_response::*;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

pub(crate) fn thesis(elements: usize, spin: f64, damping: Damping) -> LinearGyroscopicSystem {
    let mut s = thesis_beam_system(&Model::thesis(), elements, spin).unwrap();
    s.damping = damping;
    s
}

pub(crate) fn names(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

#[test]
fn undamped_complex_modes_equal_the_sturm_count_of_the_same_discretisation() {
    // Second method: gyrobeam_fe's rank-two bordered-matrix count and bisection on the
    // same consistent model (no state-space eigen-solve).
    let model = Model::thesis();
    let fe = consistent_model(&model, 10).unwrap();
    let frozen = FrozenModes::new(&fe).unwrap();
    let gm = GyroscopicModalModel::new(&frozen, model.rotor().spin_inertia_kg_m2, Keep::ALL);
    let modal = ModalModel::new(&thesis(10, 0.0, Damping::default()), None).unwrap();
    assert!(modal.mode_shape_constraint_residual() < 1e-12);
    for spin in [0.0, 1.0, 1000.0, -3000.0] {
        let reference = gm.modes(spin, 8).unwrap();
        let ours = modal_branches(&modal, 0, spin).unwrap();
        for (r, o) in reference.iter().zip(&ours) {
            let tol = 1e-9 * r.omega_rad_s.max(1e-3);
            assert!(
                (r.omega_rad_s - o.0).abs() < tol,
                "spin {spin}: {} vs {}",
                r.omega_rad_s,
                o.0
            );
            assert_eq!(r.whirl, o.1, "spin {spin} mode {}", r.index);
        }
        if spin != 0.0 {
            let (hw, zeros) =
                gyrobeam_response::hermitian::undamped_frequencies(&modal, &[spin]).unwrap();
            assert_eq!(zeros, 1); // the rigid translation
            for (r, w) in reference.iter().zip(&hw) {
                assert!(
                    (r.omega_rad_s - w).abs() < 1e-9 * r.omega_rad_s,
                    "{} vs {w}",
                    r.omega_rad_s
                );
            }
        }
    }
}

#[test]
fn modal_and_rayleigh_damping_give_their_closed_form_ratios_at_rest() {
    // At zero spin the modes decouple: lambda = -zeta w + i w sqrt(1 - zeta^2) with
    // zeta = zeta_m + alpha/(2w) + beta w/2 exactly; rigid modes decay at -alpha.
    let (zm, alpha, beta) = (0.02, 0.01, 1e-4);
    let sys = thesis(8, 0.0, Damping::modal(zm).with_rayleigh(alpha, beta));
    let modal = ModalModel::new(&sys, None).unwrap();
    let cm = StateModel::new(&modal, &[0.0])
        .unwrap()
        .complex_modes(&modal);
    assert_eq!(cm.zero_eigenvalues, 0);
    assert_eq!(cm.real_eigenvalues_per_s.len(), 3);
    for r in &cm.real_eigenvalues_per_s {
        assert!((r + alpha).abs() < 1e-12, "{r}");
    }
    let mut lam = modal.eigenvalues.clone();
    lam.sort_by(f64::total_cmp);
    for (m, l) in cm.modes.iter().zip(&lam) {
        let w = l.sqrt();
        let zeta = zm + alpha / (2.0 * w) + beta * w / 2.0;
        if zeta >= 1.0 {
            break;
        }
        assert!(
            (m.damping_ratio - zeta).abs() < 1e-9 * zeta.max(1.0),
            "{} {}",
            m.damping_ratio,
            zeta
        );
        assert!((m.natural_frequency_hz * std::f64::consts::TAU - w).abs() < 1e-9 * w);
    }
    assert!(!cm.unstable);
}

/// $M = E$, $K = -kE$, $G = g\Omega(e_1e_2^T - e_2e_1^T)$: $\lambda = \frac12(\pm ig\Omega \pm
/// \sqrt{4k - g^2\Omega^2})$, gyroscopically stable iff $g^2\Omega^2 \ge 4k$.
fn negative_spring(k: f64, g: f64) -> LinearGyroscopicSystem {
    let mut gm = DMatrix::zeros(2, 2);
    gm[(0, 1)] = g;
    gm[(1, 0)] = -g;
    LinearGyroscopicSystem::new(
        DMatrix::identity(2, 2),
        DMatrix::identity(2, 2) * -k,
        DMatrix::zeros(2, 0),
        vec![],
        vec![
            DofLabel {
                node: "a".into(),
                kind: "rx".into(),
            },
            DofLabel {
                node: "a".into(),
                kind: "ry".into(),
            },
        ],
        vec![RotorPort {
            name: "w".into(),
            node: "a".into(),
            axis: [0.0, 0.0, 1.0],
            spin_inertia_kg_m2: g,
            spin_rad_s: 0.0,
            gyroscopic_per_unit_speed: gm.into(),
        }],
    )
    .unwrap()
}

#[test]
fn stability_check_finds_the_gyroscopic_stabilisation_speed() {
    let modal = ModalModel::new(&negative_spring(1.0, 1.0), None).unwrap();
    let slow = StateModel::new(&modal, &[1.9])
        .unwrap()
        .complex_modes(&modal);
    assert!(slow.unstable);
    let expected = (4.0f64 - 1.9 * 1.9).sqrt() / 2.0;
    assert!(
        (slow.max_real_per_s - expected).abs() < 1e-10,
        "{}",
        slow.max_real_per_s
    );
    let fast = StateModel::new(&modal, &[2.1])
        .unwrap()
        .complex_modes(&modal);
    assert!(!fast.unstable, "{}", fast.max_real_per_s);
    // Frequencies (g W +- sqrt(g^2 W^2 - 4k))/2.
    let d = (2.1f64 * 2.1 - 4.0).sqrt();
    let f: Vec<f64> = fast.modes.iter().map(|m| m.imag_rad_s).collect();
    assert!((f[0] - (2.1 - d) / 2.0).abs() < 1e-12 && (f[1] - (2.1 + d) / 2.0).abs() < 1e-12);
}

#[test]
fn closed_form_critical_speeds_match_a_ten_times_finer_brute_force_scan() {
    let model = Model::thesis();
    let orders = [0.5, 1.0, 2.0, 3.4];
    let modes = 6;
    let coarse: Vec<f64> = (0..=100).map(|k| 2.0 * k as f64).collect();
    let found = closed_form_critical_speeds(&model, &orders, &coarse, modes).unwrap();
    assert!(found.len() >= 12, "{}", found.len());
    let fine: Vec<f64> = (0..=1000).map(|k| 0.2 * k as f64).collect();
    let branches: Vec<Vec<f64>> = fine
        .iter()
        .map(|&s| {
            gyrobeam::campbell::natural_frequencies(&model, s, modes)
                .unwrap()
                .iter()
                .map(|f| f.omega_rad_s)
                .collect()
        })
        .collect();
    let mut brute = Vec::new();
    for &h in &orders {
        for k in 0..modes {
            for i in 1..fine.len() - 1 {
                let (a, b) = (
                    branches[i][k] - h * fine[i],
                    branches[i + 1][k] - h * fine[i + 1],
                );
                if (a > 0.0) != (b > 0.0) {
                    brute.push((h, k + 1, fine[i], fine[i + 1]));
                }
            }
        }
    }
    assert_eq!(brute.len(), found.len());
    for c in &found {
        assert!(
            brute.iter().any(|&(h, k, a, b)| h == c.order
                && k == c.mode
                && c.speed_rad_s >= a
                && c.speed_rad_s <= b),
            "{c:?}"
        );
        // On the order line and on the branch.
        let w = gyrobeam::campbell::natural_frequencies(&model, c.speed_rad_s, modes).unwrap()
            [c.mode - 1]
            .omega_rad_s;
        assert!((w - c.order * c.speed_rad_s).abs() < 1e-10 * w);
        assert_eq!(
            c.excited_by_imbalance,
            c.order == 1.0 && c.whirl == Whirl::Forward
        );
    }
    assert!(found.iter().any(|c| c.excited_by_imbalance));
}

#[test]
fn fe_critical_speeds_converge_to_the_closed_form() {
    let model = Model::thesis();
    let speeds: Vec<f64> = (0..=20).map(|k| 10.0 * k as f64).collect();
    let exact = closed_form_critical_speeds(&model, &[1.0, 2.0], &speeds, 5).unwrap();
    let mut errors = Vec::new();
    for n in [8, 16] {
        let modal = ModalModel::new(&thesis(n, 0.0, Damping::default()), None).unwrap();
        let fe = modal_critical_speeds(&modal, 0, &[1.0, 2.0], &speeds, 5).unwrap();
        assert_eq!(fe.len(), exact.len());
        let e = fe
            .iter()
            .zip(&exact)
            .map(|(a, b)| {
                assert_eq!((a.mode, a.whirl), (b.mode, b.whirl));
                ((a.speed_rad_s - b.speed_rad_s) / b.speed_rad_s).abs()
            })
            .fold(0.0, f64::max);
        errors.push(e);
    }
    // Hermite elements converge at O(h^4) in frequency (gyrobeam_fe's study); measured here:
    // worst relative speed error (mode 5) 1.74e-3 at 8 and 1.22e-4 at 16 elements, order 3.84.
    let order = (errors[0] / errors[1]).log2();
    assert!(errors[1] < 2e-4 && order > 3.5, "{errors:?} order {order}");
}

fn max_rel(a: &[Complex64], b: &[Complex64]) -> f64 {
    let scale = b.iter().map(|z| z.norm()).fold(0.0, f64::max);
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).norm() / (y.norm() + 1e-6 * scale))
        .fold(0.0, f64::max)
}

#[test]
fn modal_frf_with_all_modes_equals_the_direct_solve_and_power_balances() {
    let spin = 1000.0;
    let sys = thesis(10, spin, Damping::modal(0.01).with_rayleigh(1e-3, 1e-5));
    let modal = ModalModel::new(&sys, None).unwrap();
    let f = log_grid("freq", "0.02:60:300").unwrap();
    let inputs = names(&[
        "wheel.radial_torque",
        "wheel.axial_force",
        "tip.ty",
        "n5.fx",
    ]);
    let outputs = names(&["tip.ux", "tip.ry", "tip.rz", "root.ux", "n3.rz"]);
    let m = frequency_response(&modal, &[spin], &inputs, &outputs, &f, FrfMethod::Modal).unwrap();
    let d = frequency_response(&modal, &[spin], &inputs, &outputs, &f, FrfMethod::Direct).unwrap();
    let mut worst = 0.0f64;
    for i in 0..outputs.len() {
        for j in 0..inputs.len() {
            let peak = d.values[i][j].iter().map(|z| z.norm()).fold(0.0, f64::max);
            let e = m.values[i][j]
                .iter()
                .zip(&d.values[i][j])
                .map(|(a, b)| (a - b).norm() / peak)
                .fold(0.0, f64::max);
            worst = worst.max(e);
        }
    }
    assert!(worst < 1e-6, "{worst:e}");
    // Power: the damping does all the work the load does; the gyroscopic forces none.
    let dmat = modal.physical_damping().unwrap();
    let dg = &dmat + sys.gyroscopic_at(&[spin]);
    let load =
        gyrobeam_response::frf::input_load(&sys, "input", "wheel.radial_torque", &[spin]).unwrap();
    for hz in [0.05, 1.07, 3.0, 20.0] {
        let w = hz * std::f64::consts::TAU;
        let x = direct_solve(
            &sys,
            &dg,
            w,
            &DMatrix::from_columns(std::slice::from_ref(&load)),
        )
        .unwrap();
        let x = x.column(0).into_owned();
        let (pin, pd) = power_balance(&dmat, w, &x, &load);
        assert!(
            pin > 0.0 && (pin - pd).abs() < 1e-10 * pin,
            "{hz}: {pin} {pd}"
        );
    }
}

#[test]
fn a_torsion_family_far_below_the_bending_is_not_taken_for_a_rigid_motion() {
    // GJ 1e-12 N m^2 under EI 11820 N m^2: the torsion modes' eigenvalues (~1e-13 rad^2/s^2)
    // sit inside the rounding of the rigid zeros (~eps ||K||/||M||). Rigid motions dropped by
    // eigenvalue order once swapped a torsion mode for a rigid one and gave |H| = 6.48e7 for
    // tip.fx -> tip.ux at 1 Hz. Reference: the direct solve of the same full FE system.
    let thesis_beam = *Model::thesis().beam();
    let beam = gyrobeam::pde::Beam {
        gj_n_m2: 1e-12,
        ..thesis_beam
    };
    let model = Model::thesis().with_beam(beam).unwrap();
    let sys = thesis_beam_system(&model, 10, 0.0).unwrap();
    let modal = ModalModel::new(&sys, None).unwrap();
    assert!(modal.mode_shape_constraint_residual() < 1e-12);
    let f = [0.3, 1.0, 7.0];
    let (i, o) = (
        names(&["tip.fx", "tip.ty"]),
        names(&["tip.ux", "tip.rz", "tip.ry"]),
    );
    let m = frequency_response(&modal, &[0.0], &i, &o, &f, FrfMethod::Modal).unwrap();
    let d = frequency_response(&modal, &[0.0], &i, &o, &f, FrfMethod::Direct).unwrap();
    // Every mode is kept, so there is no static correction; scale: the largest response of
    // the input over all outputs (tip.fx -> tip.rz is exactly 0 in the direct solve).
    // Tolerance: the eigenvectors separate bending from torsion to eps ||A|| / lambda_1,
    // about 2e-8 on 10 elements (measured 8e-9 for tip.fx -> tip.rz at 1 Hz).
    for b in 0..i.len() {
        let peak = (0..o.len())
            .flat_map(|a| d.values[a][b].iter().map(|z| z.norm()))
            .fold(0.0, f64::max);
        for a in 0..o.len() {
            for (x, y) in m.values[a][b].iter().zip(&d.values[a][b]) {
                assert!(
                    (x - y).norm() <= 1e-7 * peak,
                    "{}->{}: {x} vs {y}",
                    i[b],
                    o[a]
                );
            }
        }
    }
}

#[test]
fn rigid_body_mass_line_is_exact_below_the_first_mode() {
    // Free-free, no spin, no damping: tip force to tip translation tends to the rigid
    // inertance -(1/m + d^2/I_2)/w^2, d the tip's distance from the centre of mass, plus the
    // static elastic flexibility (O(w^0), relative O(w^2 / w_1^2) ~ 1e-8 at 1e-3 rad/s).
    let model = Model::thesis();
    let sys = thesis(8, 0.0, Damping::default());
    let modal = ModalModel::new(&sys, Some(4)).unwrap();
    let fe = consistent_model(&model, 8).unwrap();
    let m = fe.total_mass_kg();
    let d = model.beam().length_m - fe.centre_of_mass_m();
    let i2 = fe.system_inertia_kg_m2()[1];
    let w = 1e-3;
    let r = frequency_response(
        &modal,
        &[0.0],
        &names(&["tip.fx"]),
        &names(&["tip.ux"]),
        &[w / std::f64::consts::TAU],
        FrfMethod::Modal,
    )
    .unwrap();
    let h = r.values[0][0][0];
    let rigid = -(1.0 / m + d * d / i2) / (w * w);
    assert!(
        ((h.re - rigid) / rigid).abs() < 1e-7 && h.im.abs() < 1e-12 * rigid.abs(),
        "{h} vs {rigid}"
    );
}

#[test]
fn static_correction_reduces_the_truncation_error_of_the_frf() {
    let spin = 500.0;
    let sys = thesis(16, spin, Damping::modal(0.02));
    let full = ModalModel::new(&sys, None).unwrap();
    let cut = ModalModel::new(&sys, Some(4)).unwrap();
    let f = log_grid("freq", "0.05:1:20").unwrap();
    let (i, o) = (names(&["tip.ty"]), names(&["tip.ry"]));
    let d = frequency_response(&full, &[spin], &i, &o, &f, FrfMethod::Direct).unwrap();
    let c = frequency_response(&cut, &[spin], &i, &o, &f, FrfMethod::Modal).unwrap();
    let u = frequency_response(&cut, &[spin], &i, &o, &f, FrfMethod::ModalUncorrected).unwrap();
    let (ec, eu) = (
        max_rel(&c.values[0][0], &d.values[0][0]),
        max_rel(&u.values[0][0], &d.values[0][0]),
    );
    assert!(
        ec > 0.0 && ec < 0.1 * eu,
        "corrected {ec:e}, uncorrected {eu:e}"
    );
}

#[test]
fn state_space_export_reproduces_the_modal_frf() {
    let spin = 800.0;
    let sys = thesis(10, spin, Damping::modal(0.01));
    let modal = ModalModel::new(&sys, Some(6)).unwrap();
    let inputs = names(&["wheel.radial_torque", "tip.fx"]);
    let outputs = names(&["tip.rz", "tip.ux"]);
    let ss = state_space(&modal, &[spin], &inputs, &outputs, true).unwrap();
    assert_eq!(
        ss.inputs,
        names(&["wheel.radial_torque.u", "wheel.radial_torque.v", "tip.fx"])
    );
    assert_eq!(
        &ss.states[..3],
        &names(&[
            "rigid.translation_x",
            "rigid.rotation_y",
            "rigid.rotation_z"
        ])[..]
    );
    let f = [0.03, 0.9, 2.5, 11.0];
    let r = frequency_response(&modal, &[spin], &inputs, &outputs, &f, FrfMethod::Modal).unwrap();
    for (k, &hz) in f.iter().enumerate() {
        let t = ss.transfer(hz).unwrap();
        for o in 0..2 {
            // Rotating load u - i v (forward at positive spin).
            let rot = t[(o, 0)] - Complex64::new(0.0, 1.0) * t[(o, 1)];
            let pairs = [(rot, r.values[o][0][k]), (t[(o, 2)], r.values[o][1][k])];
            for (a, b) in pairs {
                assert!(
                    (a - b).norm() < 1e-8 * b.norm(),
                    "{hz} Hz out {o}: {a} vs {b}"
                );
            }
        }
    }
    // The rigid states are physical: a unit rigid rotation_y state is 1 rad of tip slope.
    let c = &ss.c;
    let tip_ry = 0; // tip.rz first output: rotation_z rigid column is 1 rad of twist.
    assert!((c[tip_ry][2] - 1.0).abs() < 1e-12, "{}", c[tip_ry][2]);
}

#[test]
fn npz_archive_is_a_valid_stored_zip_of_npy_arrays() {
    let sys = thesis(4, 100.0, Damping::modal(0.01));
    let modal = ModalModel::new(&sys, Some(2)).unwrap();
    let ss = state_space(
        &modal,
        &[100.0],
        &names(&["tip.fx"]),
        &names(&["tip.ux"]),
        false,
    )
    .unwrap();
    let path = std::env::temp_dir().join(format!("gyrobeam-ss-{}.npz", std::process::id()));
    ss.write_npz(path.to_str().unwrap()).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    std::fs::remove_file(&path).ok();
    // Walk the local headers: name, CRC of the stored data, .npy magic and shape.
    let mut p = 0;
    let mut seen = Vec::new();
    while u32::from_le_bytes(bytes[p..p + 4].try_into().unwrap()) == 0x0403_4b50 {
        let crc = u32::from_le_bytes(bytes[p + 14..p + 18].try_into().unwrap());
        let size = u32::from_le_bytes(bytes[p + 18..p + 22].try_into().unwrap()) as usize;
        let nlen = u16::from_le_bytes(bytes[p + 26..p + 28].try_into().unwrap()) as usize;
        let name = String::from_utf8(bytes[p + 30..p + 30 + nlen].to_vec()).unwrap();
        let data = &bytes[p + 30 + nlen..p + 30 + nlen + size];
        assert_eq!(gyrobeam_response::npz::crc32(data), crc, "{name}");
        assert_eq!(&data[..6], b"\x93NUMPY");
        let hlen = u16::from_le_bytes(data[8..10].try_into().unwrap()) as usize;
        assert_eq!((10 + hlen) % 64, 0);
        let header = std::str::from_utf8(&data[10..10 + hlen]).unwrap();
        if name == "A.npy" {
            let n = ss.states.len();
            assert!(header.contains(&format!("'shape': ({n}, {n})")), "{header}");
            let a01 = f64::from_le_bytes(
                data[10 + hlen + 8 * 3..10 + hlen + 8 * 4]
                    .try_into()
                    .unwrap(),
            );
            assert_eq!(a01, ss.a[0][3]);
        }
        seen.push(name);
        p += 30 + nlen + size;
    }
    assert_eq!(
        seen,
        names(&[
            "A.npy",
            "B.npy",
            "C.npy",
            "D.npy",
            "states.npy",
            "inputs.npy",
            "outputs.npy"
        ])
    );
}

#[test]
fn jitter_amplitude_is_the_frf_times_the_harmonic_coefficient() {
    let sys = thesis(8, 0.0, Damping::modal(0.01));
    let modal = ModalModel::new(&sys, None).unwrap();
    let dist = WheelDisturbance {
        harmonics: vec![WheelHarmonic {
            order: 2.0,
            radial_force_n_s2: 0.0,
            radial_torque_n_m_s2: 3e-7,
            axial_force_n_s2: 1e-7,
        }],
        static_imbalance_kg_m: 0.0,
        dynamic_imbalance_kg_m2: 2e-6,
    };
    let speeds: Vec<f64> = (0..=30).map(|k| 1.0 + k as f64).collect();
    let out = names(&["tip.rz", "tip.ux"]);
    let sweep = jitter_sweep(&modal, 0, &dist, &out, &speeds).unwrap();
    assert_eq!(sweep.orders, vec![1.0, 2.0]);
    for (s, &w) in speeds.iter().enumerate() {
        let f = |h: f64| [h * w / std::f64::consts::TAU];
        let inputs = names(&["wheel.radial_torque", "wheel.axial_force"]);
        let h1 =
            frequency_response(&modal, &[w], &inputs, &out, &f(1.0), FrfMethod::Modal).unwrap();
        let h2 =
            frequency_response(&modal, &[w], &inputs, &out, &f(2.0), FrfMethod::Modal).unwrap();
        for o in 0..2 {
            let a1 = 2e-6 * w * w * h1.values[o][0][0].norm();
            let a2 = w
                * w
                * ((3e-7 * h2.values[o][0][0].norm()).powi(2)
                    + (1e-7 * h2.values[o][1][0].norm()).powi(2))
                .sqrt();
            assert!((sweep.amplitude[o][0][s] - a1).abs() < 1e-8 * a1, "{w}");
            assert!((sweep.amplitude[o][1][s] - a2).abs() < 1e-8 * a2, "{w}");
            let (b1, b2) = (sweep.amplitude[o][0][s], sweep.amplitude[o][1][s]);
            let rms = ((b1 * b1 + b2 * b2) / 2.0).sqrt();
            assert!((sweep.rms[o][s] - rms).abs() < 1e-12 * rms);
        }
    }
    let summary = sweep.summary(None);
    let r = &sweep.rms[0];
    let worst = r.iter().cloned().fold(0.0, f64::max);
    assert_eq!(summary[0].grid_worst_rms, worst);
    // The located worst lies at or above every sample.
    assert!(summary[0].worst_rms >= worst);
    // Uniform distribution on an evenly spaced grid: trapezoidal mean square.
    let n = r.len() - 1;
    let ms = (0.5 * r[0] * r[0] + 0.5 * r[n] * r[n] + r[1..n].iter().map(|v| v * v).sum::<f64>())
        / n as f64;
    assert!((summary[0].grid_rms_over_speeds - ms.sqrt()).abs() < 1e-12 * ms.sqrt());
    // The waterfall puts each harmonic's power A^2/2 in its bin.
    let wf = sweep.waterfall(0, 20.0, 200);
    let total: f64 = wf[5].iter().sum::<f64>() * 0.1;
    assert!((total - r[5] * r[5]).abs() < 1e-12 * r[5] * r[5]);
}

#[test]
fn bad_input_names_the_field() {
    let mut sys = thesis(4, 0.0, Damping::modal(0.01));
    let e = sys
        .add_line_of_sight("lines_of_sight[0]", "los", &[])
        .unwrap_err();
    assert!(e.to_string().starts_with("lines_of_sight[0]:"), "{e}");
    let e = sys
        .add_line_of_sight("lines_of_sight[1]", "los", &[("tip.uy".into(), 1.0)])
        .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("lines_of_sight[1].terms[0]: unknown output `tip.uy`"),
        "{e}"
    );
    sys.add_line_of_sight(
        "los",
        "los",
        &[("tip.ry".into(), 1.0), ("root.ry".into(), -1.0)],
    )
    .unwrap();
    let e = log_grid("--freq", "10:1:100").unwrap_err();
    assert!(e.to_string().starts_with("--freq:"), "{e}");
    let e = critical::check_orders("--orders", &[1.0, -2.0]).unwrap_err();
    assert!(e.to_string().starts_with("--orders[1]:"), "{e}");
    sys.damping = Damping::modal(1.0);
    let e = ModalModel::new(&sys, None).unwrap_err();
    assert!(e.to_string().starts_with("damping.modal:"), "{e}");
    sys.damping = Damping::modal(0.01);
    let modal = ModalModel::new(&sys, None).unwrap();
    let e = frequency_response(
        &modal,
        &[0.0],
        &names(&["wheel.spin"]),
        &names(&["los"]),
        &[1.0],
        FrfMethod::Modal,
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("input: unknown input `wheel.spin`"),
        "{e}"
    );
    // The line of sight is the difference of the two slopes.
    let r = frequency_response(
        &modal,
        &[0.0],
        &names(&["tip.ty"]),
        &names(&["los", "tip.ry", "root.ry"]),
        &[1.0],
        FrfMethod::Modal,
    )
    .unwrap();
    let v = |o: usize| r.values[o][0][0];
    assert!((v(0) - (v(1) - v(2))).norm() < 1e-12 * v(1).norm());
    let _ = DVector::<f64>::zeros(1);
}

use crate::common::run_cli as cli;

#[test]
fn cli_rejects_bad_input_with_one_line_naming_the_flag() {
    let cases: [(&[&str], &str); 6] = [
        (
            &[
                "frf",
                "--spin",
                "1",
                "--input",
                "wheel.spin",
                "--output",
                "tip.ux",
            ],
            "gyrobeam: --input: unknown input",
        ),
        (
            &[
                "frf", "--spin", "1", "--input", "tip.fx", "--output", "tip.uy",
            ],
            "gyrobeam: --output: unknown output",
        ),
        (
            &[
                "frf", "--spin", "1", "--input", "tip.fx", "--output", "tip.ux", "--freq", "5:1:10",
            ],
            "gyrobeam: --freq:",
        ),
        (
            &[
                "frf",
                "--spin",
                "1",
                "--input",
                "tip.fx",
                "--output",
                "tip.ux",
                "--damping",
                "-0.1",
            ],
            "gyrobeam: --damping:",
        ),
        (
            &["critical-speeds", "--spin", "0:10:11", "--orders", "1,-2"],
            "gyrobeam: --orders[1]:",
        ),
        (
            &[
                "frf", "--spin", "1", "--input", "tip.fx", "--output", "los", "--los", "los=",
            ],
            "gyrobeam: --los[0]:",
        ),
    ];
    for (args, start) in cases {
        let (code, _, err) = cli(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(
            err.starts_with(start) && err.trim_end().lines().count() == 1,
            "{args:?}: {err}"
        );
    }
}

#[test]
fn cli_frf_modal_and_direct_agree() {
    let base = [
        "frf",
        "--spin",
        "700",
        "--elements",
        "6",
        "--damping",
        "0.02",
        "--input",
        "wheel.radial_torque",
        "--output",
        "tip.rz",
        "--freq",
        "0.1:10:7",
        "--format",
        "json",
    ];
    let (c1, modal, _) = cli(&base);
    let mut d = base.to_vec();
    d.push("--direct");
    let (c2, direct, _) = cli(&d);
    assert_eq!((c1, c2), (0, 0));
    let a: serde_json::Value = serde_json::from_str(&modal).unwrap();
    let b: serde_json::Value = serde_json::from_str(&direct).unwrap();
    let (ra, rb) = (a["rows"].as_array().unwrap(), b["rows"].as_array().unwrap());
    assert_eq!(ra.len(), 7);
    for (x, y) in ra.iter().zip(rb) {
        let (mx, my) = (
            x["magnitude"].as_f64().unwrap(),
            y["magnitude"].as_f64().unwrap(),
        );
        assert!((mx - my).abs() < 1e-6 * my, "{mx} {my}");
    }
}

mod exact;
mod peaks;
mod schur;
mod structure;
mod tisserand;
