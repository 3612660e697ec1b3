//! Forced response of structure model files: the sparse reduction (frozen modes with
//! attachment vectors, inertia-relief static correction, Schur sweeps) against dense
//! second methods on the same matrices, and the command line on structure files.

use gyrobeam_response::frf::{direct_solve, input_load};
use gyrobeam_response::*;
use gyrobeam_structure::StructureModel;
use nalgebra::DMatrix;
use num_complex::Complex64;

use super::names;

/// The l-frame example with `elements` per member and extra top-level keys.
fn l_frame(elements: usize, extra: serde_json::Value) -> StructureModel {
    let mut v: serde_json::Value =
        serde_json::from_str(gyrobeam_structure::examples::l_frame()).unwrap();
    for b in v["beams"].as_array_mut().unwrap() {
        b["elements"] = elements.into();
    }
    for (k, x) in extra.as_object().unwrap() {
        v[k] = x.clone();
    }
    StructureModel::from_json_str(&v.to_string()).unwrap()
}

fn rel(a: Complex64, b: Complex64, scale: f64) -> f64 {
    (a - b).norm() / (b.norm() + 1e-9 * scale)
}

#[test]
fn inertia_relief_equals_the_dense_shifted_flexibility() {
    // Second method: the dense Cholesky of K + M R R^T M on the same modes (from_parts).
    let model = l_frame(6, serde_json::json!({}));
    let sparse = structure_modal_model(&model, 12).unwrap();
    let dense = ModalModel::from_parts(
        &sparse.system,
        sparse.rigid_basis.clone(),
        sparse.rigid_scale.clone(),
        sparse.shapes.clone(),
        sparse.eigenvalues.clone(),
    )
    .unwrap();
    let sys = &sparse.system;
    let (k, m, r) = (sys.stiffness(), sys.mass(), &sparse.rigid_basis);
    let phi = &sparse.shapes;
    for name in ["wheel_tip.radial_force", "elbow.tz", "bus.fx"] {
        let f = input_load(sys, "input", name, &[1.0, 1.0, 1.0]).unwrap();
        let a = sparse.residual_response(&f).unwrap();
        let b = dense.residual_response(&f).unwrap();
        let scale = b.iter().map(|z| z.norm()).fold(0.0, f64::max);
        assert!(scale > 0.0);
        // Backward error of the inertia-relief solve: x = F_e g + Phi L^-1 Phi^T f solves
        // K x = g (g = f - M R R^T f) with R^T M x = 0, to rounding.
        let fr = f.map(|z| z.re);
        let g = &fr - m * (r * (r.transpose() * &fr));
        let coef = phi.transpose() * &fr;
        let modal = phi
            * nalgebra::DVector::from_iterator(
                coef.len(),
                coef.iter().zip(&sparse.eigenvalues).map(|(c, l)| c / l),
            );
        let x = a.map(|z| z.re) + modal;
        let backward = (k * &x - &g).norm() / (k.norm() * x.norm() + g.norm());
        assert!(backward < 1e-13, "{name}: backward error {backward:e}");
        assert!((r.transpose() * m * &x).amax() < 1e-12 * x.amax() * m.norm().sqrt());
        // The two methods agree to the forward error cond(K) eps allows (EA/EI ~ 2e3 and
        // 12 elements per 5 m: cond ~ 1e9).
        // The residual is a difference of the full static response and its modal part: its
        // error is relative to the full response x.
        let err = a
            .iter()
            .zip(b.iter())
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max);
        assert!(err < 1e-6 * x.amax(), "{name}: {err:e} vs {:e}", x.amax());
    }
}

#[test]
fn structure_frf_with_all_modes_equals_the_direct_solve_of_the_full_system() {
    // 6 elements per member: 13 points, 79 coordinates, three spinning parts coupling the
    // rigid and elastic motions; uniform modal damping (basis independent) plus Rayleigh.
    let extra = serde_json::json!({"damping": {"modal_ratio": 0.01, "rayleigh_alpha_per_s": 1e-3,
        "rayleigh_beta_s": 1e-5}});
    let model = l_frame(6, extra);
    let all = 79 - 6;
    let sparse = structure_modal_model(&model, all).unwrap();
    assert_eq!(sparse.elastic(), all);
    let dense = ModalModel::new(&sparse.system, None).unwrap();
    let spins = sparse.system.spins_with(Some(1), 350.0);
    let inputs = names(&["wheel_tip.radial_torque", "elbow.fy"]);
    let outputs = names(&["tip.rz", "bus.uy", "elbow.rx"]);
    let f: Vec<f64> = (0..40).map(|k| 0.05 * 1.2f64.powi(k)).collect();
    let m = frequency_response(&sparse, &spins, &inputs, &outputs, &f, FrfMethod::Modal).unwrap();
    let d = frequency_response(&dense, &spins, &inputs, &outputs, &f, FrfMethod::Direct).unwrap();
    for i in 0..outputs.len() {
        for j in 0..inputs.len() {
            let scale = d.values[i][j].iter().map(|z| z.norm()).fold(0.0, f64::max);
            for k in 0..f.len() {
                let e = rel(m.values[i][j][k], d.values[i][j][k], scale);
                assert!(
                    e < 1e-6,
                    "{} / {} at {} Hz: {e:e}",
                    outputs[i],
                    inputs[j],
                    f[k]
                );
            }
        }
    }
}

#[test]
fn truncated_structure_frf_with_static_correction_matches_the_direct_solve_below_the_cut() {
    let model = l_frame(12, serde_json::json!({"damping": {"modal_ratio": 0.02}}));
    let sparse = structure_modal_model(&model, 30).unwrap();
    let dense = ModalModel::new(&sparse.system, None).unwrap();
    // At rest: spinning, the gyroscopic coupling of the truncated modes (which no static
    // correction carries) dominates the truncation error.
    let spins = [0.0; 3];
    let cut_hz = sparse.eigenvalues.last().unwrap().sqrt() / std::f64::consts::TAU;
    let f: Vec<f64> = (1..=20).map(|k| 0.01 * cut_hz * k as f64).collect();
    let (i, o) = (names(&["wheel_elbow.radial_force"]), names(&["tip.uy"]));
    let m = frequency_response(&sparse, &spins, &i, &o, &f, FrfMethod::Modal).unwrap();
    let u = frequency_response(&sparse, &spins, &i, &o, &f, FrfMethod::ModalUncorrected).unwrap();
    let d = frequency_response(&dense, &spins, &i, &o, &f, FrfMethod::Direct).unwrap();
    let scale = d.values[0][0].iter().map(|z| z.norm()).fold(0.0, f64::max);
    let worst = |r: &FrequencyResponse| {
        (0..f.len())
            .map(|k| rel(r.values[0][0][k], d.values[0][0][k], scale))
            .fold(0.0, f64::max)
    };
    // Mode acceleration: what the static correction leaves of the truncated modes'
    // contribution is O((w / w_cut)^2) of it, here at most 0.2^2 (a factor 2 of margin).
    let (wc, wu) = (worst(&m), worst(&u));
    assert!(
        wc < 2.0 * 0.2f64.powi(2) * wu,
        "corrected {wc:e}, uncorrected {wu:e}"
    );
}

#[test]
fn structure_jitter_schur_sweep_equals_a_direct_solve_per_speed() {
    // Second method: the full damped system solved directly at each drive frequency.
    let model = l_frame(6, serde_json::json!({"damping": {"modal_ratio": 0.01}}));
    let modal = structure_modal_model(&model, 73).unwrap();
    let dense = ModalModel::new(&modal.system, None).unwrap();
    let d = dense.physical_damping().unwrap();
    let dist = WheelDisturbance {
        harmonics: vec![WheelHarmonic {
            order: 2.7,
            radial_force_n_s2: 1e-6,
            radial_torque_n_m_s2: 2e-7,
            axial_force_n_s2: 5e-7,
        }],
        static_imbalance_kg_m: 0.0,
        dynamic_imbalance_kg_m2: 0.0,
    };
    let speeds = [-150.0, 40.0, 123.0, 390.0];
    let outputs = names(&["tip.rz", "elbow.ux"]);
    let sweep = jitter_sweep(&modal, 1, &dist, &outputs, &speeds).unwrap();
    let sys = &modal.system;
    for (s, &speed) in speeds.iter().enumerate() {
        let spins = sys.spins_with(Some(1), speed);
        let dg = &d + sys.gyroscopic_at(&spins);
        let w = 2.7 * speed.abs();
        let sense = [speed.signum(); 3];
        let mut ms = [0.0; 2];
        for (kind, c) in [
            ("radial_force", 1e-6),
            ("radial_torque", 2e-7),
            ("axial_force", 5e-7),
        ] {
            let f = input_load(sys, "i", &format!("wheel_tip.{kind}"), &sense).unwrap();
            let x = direct_solve(sys, &dg, w, &DMatrix::from_columns(&[f])).unwrap();
            for (o, name) in outputs.iter().enumerate() {
                let row = &sys.output("o", name).unwrap().row;
                let y: Complex64 = row
                    .iter()
                    .zip(x.column(0).iter())
                    .map(|(a, b)| *b * *a)
                    .sum();
                ms[o] += (y.norm() * c).powi(2);
            }
        }
        for o in 0..2 {
            let expect = speed * speed * ms[o].sqrt();
            let got = sweep.amplitude[o][0][s];
            assert!(
                (got - expect).abs() < 1e-6 * expect,
                "{speed}: {got:e} vs {expect:e}"
            );
        }
    }
}

#[test]
fn model_file_damping_and_line_of_sight_reach_the_system() {
    let extra = serde_json::json!({
        "damping": {"modal_ratios": [0.01, 0.03]},
        "lines_of_sight": [{"name": "los", "terms": [
            {"node": "tip", "dof": "rz", "weight": 2.0}, {"node": "bus", "dof": "rz", "weight": -1.0}]}]
    });
    let sys = structure_system(&l_frame(4, extra)).unwrap();
    assert!((sys.damping.ratio(0) - 0.01).abs() < 1e-15);
    assert!((sys.damping.ratio(5) - 0.03).abs() < 1e-15);
    let los = &sys.output("o", "los").unwrap().row;
    let tip = &sys.output("o", "tip.rz").unwrap().row;
    let bus = &sys.output("o", "bus.rz").unwrap().row;
    assert!((los - (tip * 2.0 - bus)).amax() < 1e-15);
}

#[test]
fn every_dof_table_name_is_a_response_output_of_that_coordinate() {
    // One naming of mesh points (`<member>#<k>` counted per member) in `dofs.csv` and in
    // the response outputs: row i of the table names the output that reads coordinate i.
    let model = l_frame(4, serde_json::json!({}));
    let sys = structure_system(&model).unwrap();
    let table =
        gyrobeam_structure::dof_table(&model, &gyrobeam_structure::AssembledSystem::new(&model));
    let rows: Vec<&str> = table.lines().skip(1).collect();
    assert_eq!(rows.len(), sys.dim());
    assert!(rows.iter().any(|r| r.starts_with("arm2#1,")), "{table}");
    for (i, r) in rows.iter().enumerate() {
        let mut f = r.split(',');
        let name = format!("{}.{}", f.next().unwrap(), f.next().unwrap());
        let row = &sys.output("o", &name).unwrap().row;
        assert_eq!(row[i], 1.0, "{name}");
        assert_eq!(row.iter().map(|v| v.abs()).sum::<f64>(), 1.0, "{name}");
    }
}

use crate::common::run_cli as cli;

fn write_model(tag: &str, extra: serde_json::Value) -> String {
    let mut v: serde_json::Value =
        serde_json::from_str(gyrobeam_structure::examples::l_frame()).unwrap();
    for b in v["beams"].as_array_mut().unwrap() {
        b["elements"] = 4.into();
    }
    for (k, x) in extra.as_object().unwrap() {
        v[k] = x.clone();
    }
    let p = std::env::temp_dir().join(format!(
        "gyrobeam-response-{tag}-{}.json",
        std::process::id()
    ));
    std::fs::write(&p, v.to_string()).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn cli_structure_frf_modal_and_direct_agree_on_a_model_file_line_of_sight() {
    let path = write_model(
        "frf",
        serde_json::json!({"damping": {"modal_ratio": 0.02},
            "lines_of_sight": [{"name": "los", "terms": [{"node": "tip", "dof": "rz", "weight": 1.0},
                {"node": "tip", "dof": "ux", "weight": 0.2}]}]}),
    );
    let base = [
        "frf",
        "--config",
        &path,
        "--rotor",
        "wheel_tip",
        "--spin",
        "300",
        "--modes",
        "43",
        "--input",
        "wheel_tip.radial_torque,bus.fy",
        "--output",
        "los",
        "--freq",
        "0.2:20:9",
        "--format",
        "json",
    ];
    let (c1, modal, e1) = cli(&base);
    let mut d = base.to_vec();
    d.push("--direct");
    let (c2, direct, e2) = cli(&d);
    assert_eq!((c1, c2), (0, 0), "{e1} {e2}");
    let a: serde_json::Value = serde_json::from_str(&modal).unwrap();
    let b: serde_json::Value = serde_json::from_str(&direct).unwrap();
    let (ra, rb) = (a["rows"].as_array().unwrap(), b["rows"].as_array().unwrap());
    assert_eq!(ra.len(), 18);
    for (x, y) in ra.iter().zip(rb) {
        let (mx, my) = (
            x["magnitude"].as_f64().unwrap(),
            y["magnitude"].as_f64().unwrap(),
        );
        assert!((mx - my).abs() < 1e-6 * my, "{mx} {my}");
    }
}

#[test]
fn cli_structure_bad_input_exits_2_naming_the_field() {
    let cases = [
        (
            serde_json::json!({"damping": {"modal_ratio": 1.0}}),
            vec![],
            "damping.modal_ratio",
        ),
        (
            serde_json::json!({"damping": {"rayleigh_beta_s": -1.0}}),
            vec![],
            "damping.rayleigh_beta_s",
        ),
        (
            serde_json::json!({"lines_of_sight": [{"name": "l", "terms": []}]}),
            vec![],
            "lines_of_sight[0].terms",
        ),
        (
            serde_json::json!({"lines_of_sight": [{"name": "l", "terms": [{"node": "nowhere", "dof": "rx", "weight": 1.0}]}]}),
            vec![],
            "lines_of_sight[0].terms[0].node",
        ),
        (serde_json::json!({}), vec!["--rotor", "spinner"], "--rotor"),
        (
            serde_json::json!({}),
            vec!["--output", "nowhere.rz"],
            "--output",
        ),
        (
            serde_json::json!({}),
            vec!["--damping", "-0.1"],
            "--damping",
        ),
        (serde_json::json!({}), vec!["--freq", "10:1:5"], "--freq"),
    ];
    for (k, (extra, flags, field)) in cases.iter().enumerate() {
        let path = write_model(&format!("bad{k}"), extra.clone());
        let mut args = vec![
            "frf", "--config", &path, "--spin", "10", "--input", "bus.fx",
        ];
        if !flags.contains(&"--output") {
            args.extend(["--output", "tip.rz"]);
        }
        args.extend(flags.iter().copied());
        let (code, _, err) = cli(&args);
        assert_eq!(code, 2, "{field}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(field), "{field}: {err}");
    }
}
