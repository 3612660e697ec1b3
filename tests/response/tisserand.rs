//! The rigid states of a structure's state space are the Tisserand frame coordinates
//! (centre-of-mass translations and frame angles, eq. 4.54) and their rates: their input
//! and gyroscopic blocks against rigid-body mechanics computed here from the model file's
//! masses and positions alone, the exported transfer functions against `frf`, the labels.

use gyrobeam_response::*;
use gyrobeam_structure::{AssembledSystem, MeanAxes, StructureModel};
use nalgebra::{DMatrix, Matrix3, Vector3};
use num_complex::Complex64;

use super::names;

/// The l-frame example (a bus with an offset centre of mass and a product of inertia, two
/// arms, two wheels, a CMG) with `elements` per member, wheel speeds scaled by `spin_scale`
/// and the top-level keys of `extra`.
fn l_frame(elements: usize, spin_scale: f64, extra: serde_json::Value) -> serde_json::Value {
    let mut v: serde_json::Value =
        serde_json::from_str(gyrobeam_structure::examples::l_frame()).unwrap();
    for b in v["beams"].as_array_mut().unwrap() {
        b["elements"] = elements.into();
    }
    for key in ["rotors", "cmgs"] {
        for r in v[key].as_array_mut().unwrap() {
            let w = r["spin_rad_s"].as_f64().unwrap();
            r["spin_rad_s"] = (w * spin_scale).into();
        }
    }
    for (k, x) in extra.as_object().unwrap() {
        v[k] = x.clone();
    }
    v
}

fn model(v: &serde_json::Value) -> StructureModel {
    StructureModel::from_json_str(&v.to_string()).unwrap()
}

fn vec3(v: &serde_json::Value) -> Vector3<f64> {
    Vector3::new(
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    )
}

/// Rigid-body mass properties from the model file alone: total mass, centre of mass and
/// inertia about it (every part's own inertia about its own centre plus the parallel-axis
/// term). Members are slender rods: mass m L at the midpoint, m L^3/12 about any axis normal
/// to the member and I_P L about it (the element's consistent mass integrates a rigid motion
/// exactly and has no section rotary inertia, crates/structure/src/element.rs); a rigid
/// body its mass and inertia at node + offset; a rotor m and I_T (1 - a a^T) + I_S a a^T; a
/// CMG the same about its spin axis plus J_g g g^T (gimbal held, crates/structure/src/
/// assembly.rs).
fn mass_properties(v: &serde_json::Value) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let pos = |name: &str| {
        v["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|n| n["name"] == name)
            .map(|n| vec3(&n["position_m"]))
            .unwrap()
    };
    let eye = Matrix3::identity();
    // (mass, centre, own inertia about that centre)
    let mut parts: Vec<(f64, Vector3<f64>, Matrix3<f64>)> = Vec::new();
    for b in v["beams"].as_array().unwrap() {
        let (p0, p1) = (
            pos(b["from"].as_str().unwrap()),
            pos(b["to"].as_str().unwrap()),
        );
        let l = (p1 - p0).norm();
        let e = (p1 - p0) / l;
        let m = b["mass_per_length_kg_m"].as_f64().unwrap() * l;
        let ip = b["polar_inertia_per_length_kg_m"].as_f64().unwrap() * l;
        let ee = e * e.transpose();
        parts.push((
            (m),
            (p0 + p1) / 2.0,
            (eye - ee) * (m * l * l / 12.0) + ee * ip,
        ));
    }
    for r in v["rigid_bodies"].as_array().into_iter().flatten() {
        let j = &r["inertia_kg_m2"];
        let j = Matrix3::from_fn(|a, b| j[a][b].as_f64().unwrap());
        let at = pos(r["node"].as_str().unwrap()) + vec3(&r["offset_m"]);
        parts.push((r["mass_kg"].as_f64().unwrap(), at, j));
    }
    for (key, axis) in [("rotors", "axis"), ("cmgs", "spin_axis")] {
        for r in v[key].as_array().into_iter().flatten() {
            let a = vec3(&r[axis]);
            let aa = a * a.transpose();
            let mut j = (eye - aa) * r["transverse_inertia_kg_m2"].as_f64().unwrap()
                + aa * r["spin_inertia_kg_m2"].as_f64().unwrap();
            if key == "cmgs" {
                let g = vec3(&r["gimbal_axis"]);
                j += g * g.transpose() * r["gimbal_inertia_kg_m2"].as_f64().unwrap();
            }
            parts.push((
                r["mass_kg"].as_f64().unwrap(),
                pos(r["node"].as_str().unwrap()),
                j,
            ));
        }
    }
    let m: f64 = parts.iter().map(|p| p.0).sum();
    let c = parts.iter().map(|p| p.1 * p.0).sum::<Vector3<f64>>() / m;
    let mut i = Matrix3::zeros();
    for (mi, x, j) in &parts {
        let d = x - c;
        i += j + (eye * d.norm_squared() - d * d.transpose()) * *mi;
    }
    (m, c, i)
}

/// Angular momentum of the spinning parts h = sum I_S Omega a (file speeds).
fn wheel_momentum(v: &serde_json::Value) -> Vector3<f64> {
    let mut h = Vector3::zeros();
    for (key, axis) in [("rotors", "axis"), ("cmgs", "spin_axis")] {
        for r in v[key].as_array().into_iter().flatten() {
            h += vec3(&r[axis])
                * (r["spin_inertia_kg_m2"].as_f64().unwrap() * r["spin_rad_s"].as_f64().unwrap());
        }
    }
    h
}

fn skew(v: Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0)
}

fn index(ss: &StateSpace, label: &str) -> usize {
    ss.states
        .iter()
        .position(|s| s == label)
        .unwrap_or_else(|| panic!("no state {label} in {:?}", &ss.states[..12]))
}

const ANGLES: [&str; 3] = ["theta_x", "theta_y", "theta_z"];
const CM: [&str; 3] = ["x_cm", "y_cm", "z_cm"];

/// The reductions a state space is exported from: the sparse one of the command line and
/// the dense one of the Python package.
fn reductions(v: &serde_json::Value, modes: usize) -> Vec<(&'static str, ModalModel)> {
    let m = model(v);
    let sparse = structure_modal_model(&m, modes).unwrap();
    let dense = ModalModel::new(&structure_system(&m).unwrap(), Some(modes)).unwrap();
    vec![("sparse", sparse), ("dense", dense)]
}

#[test]
fn torque_and_force_rows_are_the_inverse_inertia_and_mass() {
    // Zero wheel speed. Reference: the model file's masses and positions (mass_properties).
    let v = l_frame(4, 0.0, serde_json::json!({}));
    let (m, c, inertia) = mass_properties(&v);
    let iinv = inertia.try_inverse().unwrap();
    let tip = Vector3::new(5.0, 4.0, 0.0); // the tip node of the l-frame file
    let inputs = names(&["bus.tx", "bus.ty", "bus.tz", "tip.fx", "tip.fy", "tip.fz"]);
    for (what, modal) in reductions(&v, 6) {
        let ss = state_space(&modal, &[0.0; 3], &inputs, &names(&["tip.uy"]), false).unwrap();
        let [_, b, _, _] = ss.matrices();
        for (k, angle) in ANGLES.iter().enumerate() {
            let row = index(&ss, &format!("rigid.{angle}.rate"));
            for j in 0..3 {
                // A body torque e_j: theta'' = I^-1 e_j.
                let want = iinv[(k, j)];
                let got = b[(row, j)];
                assert!(
                    (got - want).abs() <= 1e-10 * iinv.amax(),
                    "{what} {angle} torque {j}: {got:e} vs {want:e}"
                );
                // A force e_j at the tip: theta'' = I^-1 ((x_tip - c) x e_j).
                let want = (iinv * (tip - c).cross(&Vector3::ith(j, 1.0)))[k];
                let got = b[(row, 3 + j)];
                assert!(
                    (got - want).abs() <= 1e-10 * iinv.amax() * (tip - c).norm(),
                    "{what} {angle} force {j}: {got:e} vs {want:e}"
                );
            }
        }
        for (k, x) in CM.iter().enumerate() {
            let row = index(&ss, &format!("rigid.{x}.rate"));
            for j in 0..6 {
                // Force e_j moves the centre of mass by e_j / m; a torque does not move it.
                let want = if j == 3 + k { 1.0 / m } else { 0.0 };
                let got = b[(row, j)];
                assert!(
                    (got - want).abs() <= 1e-10 / m,
                    "{what} {x} input {j}: {got:e} vs {want:e}"
                );
            }
        }
        // The frame coordinates are physical: tip.uy of the rigid states is
        // uy = y_cm + (theta x (x_tip - c))_y = y_cm + theta_z (x_tip - c)_x - theta_x (z_tip - c_z).
        let [_, _, cm, _] = ss.matrices();
        let d = tip - c;
        for (label, want) in [
            ("rigid.x_cm", 0.0),
            ("rigid.y_cm", 1.0),
            ("rigid.z_cm", 0.0),
            ("rigid.theta_x", -d[2]),
            ("rigid.theta_y", 0.0),
            ("rigid.theta_z", d[0]),
        ] {
            let got = cm[(0, index(&ss, label))];
            assert!(
                (got - want).abs() < 1e-12 * d.norm(),
                "{what} C {label}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn spinning_wheels_couple_the_frame_angles_by_their_momentum() {
    // Undamped, file speeds (wheel_elbow 300 rad/s about z, wheel_tip 400 about x, the
    // CMG 600 about x). Linearised Euler equations of the frame with the wheels'
    // momentum h = sum I_S Omega a held in the body (eq. 4.54; the assembly's
    // G_r = -I_S [a]x with G q' on the left): I theta'' - h x theta' = tau, so the block
    // of A from the angle rates to their derivatives is I^-1 [h]x, and the centre of mass
    // feels no gyroscopic force. References from the model file (mass_properties,
    // wheel_momentum).
    let v = l_frame(4, 1.0, serde_json::json!({}));
    let (_, _, inertia) = mass_properties(&v);
    let h = wheel_momentum(&v);
    assert!(h.norm() > 50.0, "{h}"); // 0.08*400 + 0.1*600 about x, 0.12*300 about z
    let want = inertia.try_inverse().unwrap() * skew(h);
    let spins = [300.0, 400.0, 600.0];
    for (what, modal) in reductions(&v, 6) {
        let ss = state_space(
            &modal,
            &spins,
            &names(&["bus.tz"]),
            &names(&["tip.rz"]),
            false,
        )
        .unwrap();
        let [a, _, _, _] = ss.matrices();
        for (k, row) in ANGLES.iter().enumerate() {
            let r = index(&ss, &format!("rigid.{row}.rate"));
            for (j, col) in ANGLES.iter().enumerate() {
                let cidx = index(&ss, &format!("rigid.{col}.rate"));
                let got = a[(r, cidx)];
                assert!(
                    (got - want[(k, j)]).abs() <= 1e-10 * want.amax(),
                    "{what} A[{row}', {col}'] = {got:e}, want {:e}",
                    want[(k, j)]
                );
            }
            for col in CM {
                let got = a[(r, index(&ss, &format!("rigid.{col}.rate")))];
                assert!(
                    got.abs() <= 1e-10 * want.amax(),
                    "{what} {row} {col}: {got:e}"
                );
            }
        }
        for row in CM {
            let r = index(&ss, &format!("rigid.{row}.rate"));
            let rigid_rates = (0..6).map(|k| a[(r, 6 + k)].abs()).fold(0.0, f64::max);
            assert!(
                rigid_rates <= 1e-10 * want.amax(),
                "{what} {row}: {rigid_rates:e}"
            );
        }
        // The frame positions integrate their rates.
        for k in 0..6 {
            assert_eq!(a[(k, 6 + k)], 1.0);
        }
    }
}

/// C (sI - A)^-1 B + D by a fully pivoted LU of the complex matrix (not
/// `StateSpace::transfer`).
fn transfer(ss: &StateSpace, hz: f64) -> DMatrix<Complex64> {
    let [a, b, c, d] = ss.matrices().map(|m| m.map(|x| Complex64::new(x, 0.0)));
    let n = a.nrows();
    let s = Complex64::new(0.0, hz * std::f64::consts::TAU);
    let z = DMatrix::<Complex64>::identity(n, n) * s - a;
    c * z.full_piv_lu().solve(&b).unwrap() + d
}

#[test]
fn state_space_transfer_equals_frf() {
    // Reference: `frequency_response` (FrfMethod::Modal, the `gyrobeam frf` path): the same
    // reduction solved in its own M-orthonormal rigid coordinates, so the frame
    // transformation T of the state space does not enter it.
    let v = l_frame(
        4,
        1.0,
        serde_json::json!({"damping": {"modal_ratio": 0.005},
            "lines_of_sight": [{"name": "los_z", "terms": [
                {"node": "tip", "dof": "rz", "weight": 1.0},
                {"node": "bus", "dof": "rz", "weight": -1.0}]}]}),
    );
    let spins = [300.0, 400.0, 600.0];
    let inputs = names(&["wheel_tip.radial_torque", "bus.tz", "elbow.fy"]);
    let outputs = names(&["tip.rz", "bus.ux", "los_z"]);
    let freqs = [0.05, 0.7, 1.5, 9.0];
    for (what, modal) in reductions(&v, 6) {
        let ss = state_space(&modal, &spins, &inputs, &outputs, true).unwrap();
        let r = frequency_response(&modal, &spins, &inputs, &outputs, &freqs, FrfMethod::Modal)
            .unwrap();
        for (k, &hz) in freqs.iter().enumerate() {
            let t = transfer(&ss, hz);
            for o in 0..outputs.len() {
                // The rotating load is u - i v (forward at positive spin).
                let got = [
                    t[(o, 0)] - Complex64::new(0.0, 1.0) * t[(o, 1)],
                    t[(o, 2)],
                    t[(o, 3)],
                ];
                for (j, g) in got.iter().enumerate() {
                    let want = r.values[o][j][k];
                    assert!(
                        (g - want).norm() <= 1e-9 * want.norm(),
                        "{what} {hz} Hz {} / {}: {g} vs {want}",
                        outputs[o],
                        inputs[j]
                    );
                }
            }
        }
    }
}

#[test]
fn state_labels_name_the_frame_coordinates() {
    let v = l_frame(4, 1.0, serde_json::json!({}));
    for (what, modal) in reductions(&v, 3) {
        let ss = state_space(
            &modal,
            &[300.0, 400.0, 600.0],
            &names(&["bus.fx"]),
            &names(&["tip.ux"]),
            false,
        )
        .unwrap();
        let mut want: Vec<String> = CM
            .iter()
            .chain(&ANGLES)
            .map(|l| format!("rigid.{l}"))
            .collect();
        want.extend(CM.iter().chain(&ANGLES).map(|l| format!("rigid.{l}.rate")));
        assert_eq!(&ss.states[..12], &want[..], "{what}");
        let ne = modal.elastic();
        assert_eq!(ss.states.len(), 12 + 2 * ne, "{what}");
        assert_eq!(ss.states[12], "mode1.q");
        assert_eq!(ss.states[12 + ne], "mode1.v");
        assert_eq!(modal.system.rigid_labels()[5], "theta_z");
    }
    // A free gimbal (k_g = 0) is a seventh rigid coordinate, after the frame's six.
    let mut v = l_frame(4, 1.0, serde_json::json!({}));
    v["cmgs"][0]["gimbal_stiffness_n_m_rad"] = 0.0.into();
    let sys = structure_system(&model(&v)).unwrap();
    assert_eq!(
        sys.rigid_labels(),
        &names(&[
            "x_cm",
            "y_cm",
            "z_cm",
            "theta_x",
            "theta_y",
            "theta_z",
            "cmg_bus.gimbal"
        ])[..]
    );
    // The reduction's M-orthonormal basis is R_g T exactly (rigid_scale_of checks the span).
    let modal = structure_modal_model(&model(&v), 3).unwrap();
    assert_eq!(modal.rigid(), 7);
    let back = modal.system.rigid_motions() * &modal.rigid_scale;
    assert!((back - &modal.rigid_basis).amax() < 1e-12 * modal.rigid_basis.amax());
    // Supported: the cantilever example is clamped, no rigid states.
    let cantilever = StructureModel::from_json_str(
        gyrobeam_structure::examples::example("cantilever-rotor").unwrap(),
    )
    .unwrap();
    let modal = structure_modal_model(&cantilever, 3).unwrap();
    assert_eq!(modal.rigid(), 0);
    let ss = state_space(
        &modal,
        &[0.0, 0.0],
        &names(&["tip.fx"]),
        &names(&["tip.ux"]),
        false,
    )
    .unwrap();
    assert_eq!(ss.states[0], "mode1.q");
}

#[test]
fn mean_axes_are_the_centre_of_mass_and_the_elastic_modes_do_not_move_them() {
    // Centre of mass, mass and inertia against the model file (mass_properties); the
    // frame coordinates of a rigid motion R_g a are a, and the elastic modes have none
    // (the mode-shape constraint, eq. 4.52: Phi^T M R_g = 0).
    let v = l_frame(4, 1.0, serde_json::json!({}));
    let (m, c, inertia) = mass_properties(&v);
    let sm = model(&v);
    let sys = AssembledSystem::new(&sm);
    let axes = MeanAxes::new(&sm, &sys).unwrap();
    assert!((axes.mass_kg - m).abs() < 1e-12 * m);
    for k in 0..3 {
        assert!(
            (axes.centre_of_mass_m[k] - c[k]).abs() < 1e-12 * c.norm(),
            "{k}"
        );
        for j in 0..3 {
            let got = axes.inertia_kg_m2[k][j];
            assert!(
                (got - inertia[(k, j)]).abs() < 1e-10 * inertia.amax(),
                "{k}{j}: {got}"
            );
        }
    }
    let a = DMatrix::from_column_slice(6, 1, &[1e-3, -2e-3, 5e-4, 1e-4, -3e-4, 2e-4]);
    let back = axes.coordinates(&sys.mass, &(&axes.motions * &a)).unwrap();
    assert!((back - &a).amax() < 1e-15, "rigid motion round trip");
    let modal = structure_modal_model(&sm, 6).unwrap();
    let frame = axes.coordinates(&sys.mass, &modal.shapes).unwrap();
    // Unit modal mass shapes against unit frame motions: 1e-12 of the shapes' scale.
    assert!(
        frame.amax() < 1e-12 * modal.shapes.amax(),
        "{:e}",
        frame.amax()
    );
}
