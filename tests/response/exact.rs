//! The response against independent references: the exact forced continuum and a 3-D
//! structure model's direct solve and fine critical-speed scan.

use super::{names, thesis};
use gyrobeam::pde::Model;
use gyrobeam_response::frf::{direct_solve, log_grid};
use gyrobeam_response::*;
use nalgebra::DMatrix;
use num_complex::Complex64;

#[test]
fn fe_unbalance_response_converges_to_the_exact_forced_continuum() {
    // Synchronous imbalance (omega = |spin|): the dynamic-imbalance torque rotating with the
    // wheel in its plane (T_y = 1, T_z = -i sign(spin): the `wheel.radial_torque` input) plus an
    // axial tip force, undamped, FE direct solve against the closed-form forced solution of
    // the continuum (gyrobeam_response::continuum). Measured: every case converges at order
    // 4.0 (worst, 26 rad/s: 3.8e-2, 2.4e-3, 1.5e-4, 9.5e-6 at 12..96 elements); the slow case
    // (2.5 rad/s) reaches 1.8e-9 at 96 elements.
    use gyrobeam_response::continuum::ContinuumResponse;
    let model = Model::thesis();
    let spins: [f64; 4] = [2.5, 12.0, 26.0, -37.0];
    let elements = [12, 24, 48, 96];
    let mut errs = vec![vec![0.0f64; elements.len()]; spins.len()];
    for (e, &n) in elements.iter().enumerate() {
        let sys = thesis(n, 0.0, Damping::default());
        for (c, &spin) in spins.iter().enumerate() {
            let w = spin.abs();
            let sense = spin.signum();
            let exact = ContinuumResponse::new(
                &model,
                spin,
                w,
                Complex64::new(0.3, 0.0),
                Complex64::new(1.0, 0.0),
                Complex64::new(0.0, -sense),
            )
            .unwrap();
            let tip = exact.at(model.beam().length_m);
            let load = |name: &str| {
                gyrobeam_response::frf::input_load(&sys, "input", name, &[spin]).unwrap()
            };
            let f = load("wheel.radial_torque") + load("tip.fx") * Complex64::new(0.3, 0.0);
            let x = direct_solve(
                &sys,
                &sys.gyroscopic_at(&[spin]),
                w,
                &DMatrix::from_columns(&[f]),
            )
            .unwrap();
            for (k, name) in ["tip.ux", "tip.ry", "tip.rz"].iter().enumerate() {
                let row = &sys.output("o", name).unwrap().row;
                let y: Complex64 = row
                    .iter()
                    .zip(x.column(0).iter())
                    .map(|(a, b)| *b * *a)
                    .sum();
                errs[c][e] = errs[c][e].max((y - tip[k]).norm() / tip[k].norm());
            }
        }
    }
    eprintln!("continuum forced response, relative error per case and mesh: {errs:?}");
    let worst: Vec<f64> = (0..elements.len())
        .map(|e| errs.iter().map(|r| r[e]).fold(0.0, f64::max))
        .collect();
    let orders: Vec<f64> = worst.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    assert!(
        orders.iter().skip(1).all(|&p| p > 3.7),
        "{worst:?} {orders:?}"
    );
    assert!(errs[0][elements.len() - 1] < 1e-8, "{:?}", errs[0]);
}

#[test]
fn structure_model_frf_equals_the_direct_solve_and_its_critical_speeds_the_fine_scan() {
    // The l-frame example (two wheels, a CMG, free-free in 3-D: six rigid motions).
    let text = gyrobeam_structure::examples::example("l-frame").unwrap();
    let model = gyrobeam_structure::StructureModel::from_json_str(text).unwrap();
    let mut sys = structure_system(&model).unwrap();
    assert_eq!(sys.rigid_motions().ncols(), 6);
    sys.damping = Damping::modal(0.005).with_rayleigh(0.0, 1e-5);
    sys.add_line_of_sight(
        "los",
        "los",
        &[
            ("tip.rz".into(), 1.0),
            ("bus.rz".into(), -0.5),
            ("tip.uy".into(), 0.1),
        ],
    )
    .unwrap();
    let modal = ModalModel::new(&sys, None).unwrap();
    assert!(modal.mode_shape_constraint_residual() < 1e-10);
    let spins: Vec<f64> = sys.rotors().iter().map(|r| r.spin_rad_s).collect();
    // From 0.5 Hz: below it the direct solve of this stiff free-free model (axial modes near
    // 1e4 rad/s) loses digits to its conditioning, about lambda_max / w^2 eps (2.7e-7 at
    // 0.05 Hz against the reduced modal solve), and stops being a 1e-6 reference.
    let f = log_grid("freq", "0.5:80:60").unwrap();
    let inputs = names(&[
        "wheel_tip.radial_force",
        "wheel_elbow.radial_torque",
        "wheel_tip.motor_torque",
        "bus.fz",
    ]);
    let outputs = names(&["los", "tip.ux", "elbow.ry", "cmg_bus.gimbal"]);
    let m = frequency_response(&modal, &spins, &inputs, &outputs, &f, FrfMethod::Modal).unwrap();
    let d = frequency_response(&modal, &spins, &inputs, &outputs, &f, FrfMethod::Direct).unwrap();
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
    // Relative to each FRF's peak over the grid (measured worst 1.5e-7). Pointwise, small
    // cross terms (tip.ux from the tip wheel's radial force) differ by up to 2e-4 of their own
    // size: the 3500:1 axial-to-bending stiffness of this frame costs both solves digits there.
    assert!(worst < 1e-6, "{worst:e}");
    // Critical speeds of the tip wheel (others at their file speeds) against a 10x finer scan.
    let rotor = sys.rotor_index("rotor", "wheel_tip").unwrap();
    let coarse: Vec<f64> = (0..=5).map(|k| 60.0 * k as f64).collect();
    let found = modal_critical_speeds(&modal, rotor, &[1.0, 2.0], &coarse, 3).unwrap();
    let fine: Vec<f64> = (0..=50).map(|k| 6.0 * k as f64).collect();
    let branches: Vec<Vec<f64>> = fine
        .iter()
        .map(|&s| {
            let sp = sys.spins_with(Some(rotor), s);
            gyrobeam_response::hermitian::undamped_frequencies(&modal, &sp)
                .unwrap()
                .0
        })
        .collect();
    let mut brute = 0;
    for &h in &[1.0, 2.0] {
        let g: Vec<Vec<f64>> = fine
            .iter()
            .zip(&branches)
            .map(|(&s, w)| (0..3).map(|k| w[k] - h * s).collect())
            .collect();
        for k in 0..3 {
            for i in 0..fine.len() - 1 {
                if (g[i][k] > 0.0) != (g[i + 1][k] > 0.0) {
                    brute += 1;
                    assert!(
                        found.iter().any(|c| c.order == h
                            && c.mode == k + 1
                            && c.speed_rad_s >= fine[i]
                            && c.speed_rad_s <= fine[i + 1]),
                        "h {h} mode {} in [{}, {}]: {found:?}",
                        k + 1,
                        fine[i],
                        fine[i + 1]
                    );
                }
            }
        }
    }
    assert_eq!(brute, found.len(), "{found:?}");
}
