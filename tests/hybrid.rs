//! Hybrid coordinates with assumed modes (appendix D) against the finite-element model
//! built independently in hub-centre coordinates (`gyrobeam_hybrid::lumped`).

use gyrobeam_hybrid::modes::cantilever_root;
use gyrobeam_hybrid::{
    AssumedModesModel, CantileverMode, FeModel, HubAppendage, HybridMatrices, MassModel,
    MatrixErrors, TorqueProfile,
};

fn rate(coarse: f64, fine: f64) -> f64 {
    (coarse / fine).log2()
}

// Index loops mirror the matrix entries.
#[allow(clippy::needless_range_loop)]
#[test]
fn continuum_matrices_match_closed_forms() {
    // References (standard cantilever-mode integrals, Blevins table 8-1 normalisation):
    // int phi_i phi_j dr = l delta_ij, int phi_i'' phi_j'' dr = beta_i^4 l delta_ij,
    // int phi_n dr = 2 sigma_n / beta_n (derived in modes.rs' normalisation by
    // integrating term by term and using sigma (cosh + cos) = sinh - sin at a root).
    let sys = HubAppendage::default_system();
    let (l, m, ei) = (10.0, 15.0, 11820.0);
    let modes = CantileverMode::first(8, l);
    let x = HybridMatrices::assumed_modes(&sys, &modes).unwrap();
    for i in 0..8 {
        let b4 = modes[i].beta().powi(4);
        for j in 0..8 {
            let (w2, w4) = if i == j {
                (m * l, ei * b4 * l)
            } else {
                (0.0, 0.0)
            };
            assert!((x.x2[(i, j)] - w2).abs() < 1e-10 * m * l, "X2 {i}{j}");
            assert!(
                (x.x4[(i, j)] - w4).abs() < 1e-10 * x.x4[(7, 7)],
                "X4 {i}{j}"
            );
        }
        let x1 = 2.0 * m * modes[i].sigma / modes[i].beta();
        assert!((x.x1[i] - x1).abs() < 1e-11 * m * l, "X1 {i}");
        // delta = X1^T R~ - X3^T, planar: -(R X1 + X3), R from the centre of mass.
        let d = -(sys.root_from_centre_m() * x.x1[i] + x.x3[i]);
        assert!((x.delta[i] - d).abs() < 1e-12 * m * l * l);
    }
    // Hub held fixed, the cantilever modes are the exact modes: beta^2 sqrt(EI/m).
    let f = x.clamped_frequencies_hz().unwrap();
    let want = cantilever_root(1).powi(2) / (l * l) * (ei / m).sqrt() / std::f64::consts::TAU;
    assert!((f[0] - want).abs() < 1e-12 * want);
}

/// The appendix' section V claim: the finite-element matrices, projected on the assumed
/// modes, converge to the continuum's as the elements multiply. Measured rates (N = 32
/// -> 64): lumped (trapezoidal point masses) 2.00 for X1, X2, X3, delta, I*; the
/// stiffness X4 4.0 for both mass models (Hermite interpolation is the Ritz projection
/// in 1-D, so the energy error is the squared O(h^2) curvature error); consistent mass
/// 4.0 for X1, X2, X3, delta (cubic interpolation, O(h^4) in the L2 inner products),
/// and M, I* exact (consistent mass integrates the rigid fields exactly).
#[test]
fn finite_element_matrices_converge_to_the_assumed_mode_matrices() {
    let sys = HubAppendage::default_system();
    let modes = CantileverMode::first(4, 10.0);
    let am = HybridMatrices::assumed_modes(&sys, &modes).unwrap();
    let err =
        |n, mm| MatrixErrors::between(&FeModel::new(&sys, n, mm).unwrap().project(&modes), &am);
    let (l32, l64) = (err(32, MassModel::Lumped), err(64, MassModel::Lumped));
    for (name, a, b) in [
        ("X1", l32.x1, l64.x1),
        ("X2", l32.x2, l64.x2),
        ("X3", l32.x3, l64.x3),
        ("delta", l32.delta, l64.delta),
        ("I*", l32.inertia_star, l64.inertia_star),
    ] {
        let r = rate(a, b);
        assert!((r - 2.0).abs() < 0.05, "lumped {name}: rate {r}");
    }
    assert!((rate(l32.x4, l64.x4) - 4.0).abs() < 0.1, "{l32:?} {l64:?}");
    assert!(l64.total_mass < 1e-14 && l64.x2 < 3e-3 && l64.delta < 2e-3);
    let (c32, c64) = (
        err(32, MassModel::Consistent),
        err(64, MassModel::Consistent),
    );
    for (name, a, b) in [
        ("X1", c32.x1, c64.x1),
        ("X2", c32.x2, c64.x2),
        ("X3", c32.x3, c64.x3),
        ("delta", c32.delta, c64.delta),
        ("X4", c32.x4, c64.x4),
    ] {
        let r = rate(a, b);
        assert!((r - 4.0).abs() < 0.35, "consistent {name}: rate {r}");
    }
    assert!(c64.inertia_star < 1e-14 && c64.x2 < 2e-6);
    // The interpolant's strain energy is below the exact (Ritz projection): X4 from below.
    let fe = FeModel::new(&sys, 16, MassModel::Lumped)
        .unwrap()
        .project(&modes);
    for i in 0..4 {
        assert!(fe.x4[(i, i)] < am.x4[(i, i)]);
    }
}

/// Free-free system frequencies: assumed modes (Rayleigh-Ritz on nested spaces, so
/// monotonically decreasing in the mode count) against the consistent FE model (also
/// Ritz, nested under element doubling). Measured relative differences, AM(K) against
/// FE(128): modes 1-3 at K = 8: 2.2e-7, 1.4e-5, 8.1e-5; K = 32: 4.8e-8, 1.1e-8, 4.1e-8.
#[test]
fn free_free_frequencies_agree_with_the_finite_element_model() {
    let sys = HubAppendage::default_system();
    let fe = FeModel::new(&sys, 128, MassModel::Consistent)
        .unwrap()
        .free_free_frequencies_hz()
        .unwrap();
    let mut prev: Option<Vec<f64>> = None;
    for k in [4, 8, 16, 32] {
        let f = HybridMatrices::assumed_modes(&sys, &CantileverMode::first(k, 10.0))
            .unwrap()
            .free_free_frequencies_hz()
            .unwrap();
        if let Some(p) = &prev {
            for i in 0..3 {
                assert!(f[i] <= p[i] * (1.0 + 1e-13), "K {k} mode {i} not monotone");
            }
        }
        prev = Some(f);
    }
    let f = prev.unwrap();
    for i in 0..3 {
        assert!(
            ((f[i] - fe[i]) / fe[i]).abs() < 2e-7,
            "mode {i}: {} vs {}",
            f[i],
            fe[i]
        );
    }
    // The lumped FE frequencies converge too (second order, from below here).
    let lumped = |n| {
        FeModel::new(&sys, n, MassModel::Lumped)
            .unwrap()
            .free_free_frequencies_hz()
            .unwrap()[0]
    };
    let (e32, e64) = ((lumped(32) - fe[0]).abs(), (lumped(64) - fe[0]).abs());
    assert!((rate(e32, e64) - 2.0).abs() < 0.1, "{e32} {e64}");
}

/// Response to a 10 N m, 1 s torque pulse: exact modal solution of the assumed-modes
/// equations (24 modes; against 40 modes it differs by 6.8e-8 m at the tip) against the
/// consistent FE model integrated by implicit midpoint (gyrobeam-fe) at dt = 0.25 ms.
/// Measured max errors over 0..5 s relative to the peaks (hub angle, tip deflection):
/// N = 8: 1.7e-3, 7.1e-3; N = 16: 1.6e-4, 6.2e-4; N = 32: 4.4e-6, 2.4e-5.
#[test]
fn torque_pulse_response_agrees_with_the_integrated_finite_element_model() {
    let sys = HubAppendage::default_system();
    let pulse = TorqueProfile::pulse(10.0, 1.0).unwrap();
    let am = AssumedModesModel::new(&sys, 24).unwrap();
    let (dt, steps) = (2.5e-4, 20_000);
    let mut errors = vec![];
    for n in [8, 16, 32] {
        let h = FeModel::new(&sys, n, MassModel::Consistent)
            .unwrap()
            .integrate_response(&pulse, dt, steps)
            .unwrap();
        let idx: Vec<usize> = (1..=50).map(|k| k * steps / 50).collect();
        let t: Vec<f64> = idx.iter().map(|&i| h.t_s[i]).collect();
        let a = am.histories(&pulse, &t);
        let peak = |v: &[f64]| v.iter().map(|x| x.abs()).fold(0.0, f64::max);
        let e = |fe: &[f64], r: &[f64]| {
            idx.iter()
                .zip(r)
                .map(|(&i, b)| (fe[i] - b).abs())
                .fold(0.0, f64::max)
                / peak(r)
        };
        errors.push([
            e(&h.hub_angle_rad, &a.hub_angle_rad),
            e(&h.tip_deflection_m, &a.tip_deflection_m),
        ]);
        // Angular momentum about O is the impulse (first equation of motion).
        for (j, &tj) in t.iter().enumerate() {
            let want = pulse.impulse_n_m_s(tj);
            assert!((a.angular_momentum_n_m_s[j] - want).abs() < 1e-9 * 10.0);
        }
    }
    for k in 0..2 {
        assert!(errors[0][k] / errors[1][k] > 8.0, "{errors:?}");
        assert!(errors[1][k] / errors[2][k] > 8.0, "{errors:?}");
    }
    assert!(errors[2][0] < 2e-5 && errors[2][1] < 1e-4, "{errors:?}");
}

fn gyrobeam(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(args)
        .output()
        .expect("binary runs")
}

#[test]
fn cli_json_contract_and_bad_input() {
    let o = gyrobeam(&[
        "hybrid",
        "--modes",
        "6",
        "--torque-profile",
        "bang-bang",
        "--torque-n-m",
        "5",
        "--duration-s",
        "2",
        "--t-end-s",
        "6",
        "--samples",
        "7",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["free_free_frequency_hz"].as_array().unwrap().len(), 6);
    assert_eq!(v["system"]["hub"]["inertia_kg_m2"], 50.0);
    let h = &v["histories"];
    // Impulse of the bang-bang profile: 5 * 1 at t = 1, 10 at t = 2, back to 0 from t = 4.
    let hm = h["angular_momentum_n_m_s"].as_array().unwrap();
    for (k, want) in [(1, 5.0), (2, 10.0), (4, 0.0), (6, 0.0)] {
        assert!(
            (hm[k].as_f64().unwrap() - want).abs() < 1e-9,
            "t = {k}: {}",
            hm[k]
        );
    }
    // A config file with a bad field: exit 2, one line naming the flag and the field.
    let dir = std::env::temp_dir().join(format!("gyrobeam-hybrid-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut sys = serde_json::to_value(HubAppendage::default_system()).unwrap();
    sys["appendage"]["ei_n_m2"] = serde_json::json!(0.0);
    let path = dir.join("bad.json");
    std::fs::write(&path, sys.to_string()).unwrap();
    let p = path.to_string_lossy().into_owned();
    for (args, needle) in [
        (
            vec!["hybrid", "--torque-profile", "pulse", "--config", &p],
            "appendage.ei_n_m2",
        ),
        (
            vec!["hybrid", "--torque-profile", "ramp"],
            "--torque-profile",
        ),
        (
            vec!["hybrid", "--torque-profile", "pulse", "--modes", "0"],
            "--modes",
        ),
    ] {
        let o = gyrobeam(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err:?}");
        assert!(err.contains(needle) && o.stdout.is_empty(), "{err:?}");
    }
}
