//! Out-of-plane bending under rotor acceleration (thesis section 5.3).

use gyrobeam_numerics::integrate_gauss as integrate;
use gyrobeam_outofplane::correction::{Correction, ShapeKind};
use gyrobeam_outofplane::profile::SpinProfile;
use gyrobeam_outofplane::response::{ModelKind, OutOfPlane};
use gyrobeam_outofplane::study::epsilon_study;
use gyrobeam_outofplane::tip_beam::TipLoadedBeam;
use gyrobeam_pde::{Model, FREE_FREE_BETA_L_1};
use proptest::prelude::*;

fn unit_beam(mu: f64, j: f64) -> TipLoadedBeam {
    TipLoadedBeam {
        length_m: 1.0,
        mass_per_length_kg_m: 1.0,
        ei_n_m2: 1.0,
        tip_mass_kg: mu,
        tip_inertia_kg_m2: j,
    }
}

#[test]
fn bare_beam_roots_are_the_free_free_roots() {
    // References: beta_1 L = 4.730040744862704 (gyrobeam-pde, tabulated), beta_2 L =
    // 7.853204624095838 (Abramowitz & Stegun / Blevins tables).
    let m = unit_beam(0.0, 0.0).modes(2).unwrap();
    assert!((m[2].beta_l - FREE_FREE_BETA_L_1).abs() < 1e-12);
    assert!((m[3].beta_l - 7.853_204_624_095_838).abs() < 1e-12);
}

#[test]
fn huge_tip_mass_and_inertia_clamp_the_tip() {
    // Reference: cantilever beta_1 L = 1.875104068711961 (tables); the tip becomes a
    // clamp as M_R, I_S -> infinity, with an O(1/M_R) shift.
    let m = unit_beam(1e8, 1e8).modes(1).unwrap();
    assert!((m[2].beta_l - 1.875_104_068_711_961).abs() < 1e-6);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Orthonormality in the boundary-inertia inner product, and the Rayleigh quotient
    /// $\int EI g''^2 / \langle g, g\rangle = \omega^2$ (an energy identity that holds only
    /// if the tip conditions are satisfied with the right signs).
    #[test]
    fn modes_orthonormal_with_boundary_inertia(mu in 0.0..2.0f64, j in 0.0..0.2f64) {
        let b = unit_beam(mu, j);
        let modes = b.modes(6).unwrap();
        for a in 0..modes.len() {
            for c in 0..modes.len() {
                let v = b.inner(&modes[a], &modes[c], 80);
                let want = if a == c { 1.0 } else { 0.0 };
                prop_assert!((v - want).abs() < 1e-10, "<g{a}, g{c}> = {v}");
            }
            if a >= 2 {
                let g = modes[a];
                let strain = integrate(|z| b.ei_n_m2 * g.eval(z)[2].powi(2), 0.0, 1.0, 80);
                let w2 = g.omega_rad_s.powi(2);
                prop_assert!((strain - w2).abs() < 1e-9 * w2);
            }
        }
    }

    /// Angular momentum about the spin axis is conserved for any ramp, both models.
    #[test]
    fn angular_momentum_is_conserved(w0 in -50.0..50.0f64, w1 in -50.0..50.0f64,
                                     dur in 0.1..5.0f64, full in any::<bool>()) {
        let kind = if full { ModelKind::Full } else { ModelKind::Simplified };
        let p = OutOfPlane::new(&Model::thesis(), kind, 12, None).unwrap();
        let spin = SpinProfile::ramp(w0, w1, dur).unwrap();
        let t: Vec<f64> = (0..=20).map(|k| 0.5 * k as f64).collect();
        let h = p.histories(&spin, &t);
        let scale = 0.2909 * (w1 - w0).abs().max(1.0);
        for v in &h.angular_momentum_kg_m2_s {
            prop_assert!((v - 0.2909 * w0).abs() < 1e-10 * scale);
        }
    }
}

#[test]
fn structure_turns_at_minus_is_domega_over_j_plus_is() {
    // Reference: theta_dot = -I_S dOmega/(J + I_S) with J = mL^3/12 + mL(L/2 - z_c)^2 +
    // M_R(L - z_c)^2 about the system centre of mass (closed form), derived in lib.rs.
    let model = Model::thesis();
    let p = OutOfPlane::new(&model, ModelKind::Full, 8, None).unwrap();
    let (m, l, mr, is): (f64, f64, f64, f64) = (15.0, 10.0, 5.236, 0.2909);
    let zc = (m * l * l / 2.0 + mr * l) / (m * l + mr);
    let j = m * l.powi(3) / 12.0 + m * l * (l / 2.0 - zc).powi(2) + mr * (l - zc).powi(2);
    let spin = SpinProfile::ramp(10.0, 110.0, 3.0).unwrap();
    let h = p.histories(&spin, &[3.0, 7.5, 20.0]);
    let want = -is * 100.0 / (j + is);
    for v in &h.structure_rate_rad_s {
        assert!((v - want).abs() < 1e-12 * want.abs(), "{v} vs {want}");
    }
    // Simplified model: uniform beam of mass m + M_R/L, no I_S in the inertia.
    let s = OutOfPlane::new(&model, ModelKind::Simplified, 8, None).unwrap();
    let js = (m + mr / l) * l.powi(3) / 12.0;
    let hs = s.histories(&spin, &[20.0]);
    assert!((hs.structure_rate_rad_s[0] + is * 100.0 / js).abs() < 1e-12 * is * 100.0 / js);
}

#[test]
fn simplified_model_is_the_limit_of_the_full_model() {
    // Scale the tip mass and tip inertia by lambda -> 0 with the forcing I_S kept: the
    // full-model response tends to the simplified (bare beam) one, linearly in lambda.
    // The limit is not uniform in the mode number: the tip inertia enters the tip row as
    // j (beta L)^3, so mode n feels it until j x_n^3 << 1. With 15 modes (x = 50) the
    // decade ratios were measured 9.5 then 5.8; with 6 modes (x = 20.4, j x^3 = 85 lambda)
    // every mode is in the linear regime and the test asserts that.
    let base = unit_beam(0.0, 0.0);
    let spin = SpinProfile::ramp(0.0, 1.0, 0.5).unwrap();
    let times: Vec<f64> = (1..=8).map(|k| 0.25 * k as f64).collect();
    let simple = OutOfPlane::with_beam(base, 0.01, ModelKind::Simplified, 6, None).unwrap();
    let hs = simple.histories(&spin, &times);
    let mut diffs = vec![];
    for lambda in [1e-2, 1e-3, 1e-4] {
        let b = unit_beam(0.2 * lambda, 0.01 * lambda);
        let full = OutOfPlane::with_beam(b, 0.01, ModelKind::Full, 6, None).unwrap();
        let hf = full.histories(&spin, &times);
        let d = hf
            .tip_deflection_m
            .iter()
            .zip(&hs.tip_deflection_m)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        diffs.push(d);
    }
    let peak = hs
        .tip_deflection_m
        .iter()
        .map(|v| v.abs())
        .fold(0.0, f64::max);
    // Measured sensitivity: max |u_full - u_simple| / (lambda peak) = 1.05, 1.21, 1.22 for
    // lambda = 1e-2, 1e-3, 1e-4 -> a constant: first-order convergence.
    let sens: Vec<f64> = diffs
        .iter()
        .zip([1e-2, 1e-3, 1e-4])
        .map(|(d, l)| d / (l * peak))
        .collect();
    assert!((sens[2] - sens[1]).abs() < 0.02 * sens[2], "{sens:?}");
    assert!(
        diffs[0] / diffs[1] > 8.0 && diffs[1] / diffs[2] > 8.0,
        "{diffs:?}"
    );
}

#[test]
fn epsilon_study_findings() {
    // The exact solution is independent of S (correction.rs). Measured (thesis model,
    // step 10 rad/s^2, t = 3 s): the thesis' discontinuous S makes the tip rotation
    // diverge with the mode count at small epsilon, continuous S converge, and the
    // smoothstep over the whole beam (mode acceleration) beats the plain modal sum.
    let model = Model::thesis();
    let (rows, reference) = epsilon_study(&model, 10.0, 3.0, &[10, 40], &[0.01, 1.0], 400).unwrap();
    let find = |shape: Option<ShapeKind>, e: f64, n: usize| {
        rows.iter()
            .find(|r| r.shape == shape && (r.epsilon_over_l - e).abs() < 1e-12 && r.modes == n)
            .unwrap()
            .clone()
    };
    let plain40 = find(None, 0.0, 40);
    let ma40 = find(Some(ShapeKind::Smoothstep), 1.0, 40);
    assert!(ma40.rotation_error < 0.1 * plain40.rotation_error);
    assert!(ma40.deflection_error < 0.1 * plain40.deflection_error);
    let th10 = find(Some(ShapeKind::Thesis), 0.01, 10);
    let th40 = find(Some(ShapeKind::Thesis), 0.01, 40);
    assert!(th40.rotation_error > th10.rotation_error && th40.rotation_error > 1.0);
    // The reference does not favour its own method: the plain sum with 400 modes agrees.
    let p = OutOfPlane::new(&model, ModelKind::Simplified, 400, None).unwrap();
    let u = p.deflection(&SpinProfile::step(0.0, 10.0).unwrap(), 10.0, 3.0);
    assert!((u[0] - reference[0]).abs() < 1e-5 * reference[0].abs());
    assert!((-u[1] - reference[1]).abs() < 1e-2 * reference[1].abs());
}

#[test]
fn correction_satisfies_eq_5_32() {
    // S''(L) = 1/EI and S'''(L) = 0 by central differences of the S' returned.
    let (l, ei) = (10.0, 11820.0);
    for kind in [
        ShapeKind::Thesis,
        ShapeKind::Quadratic,
        ShapeKind::Smoothstep,
    ] {
        let c = Correction::new(kind, 2.0, l).unwrap();
        let h = 1e-4;
        let d2 = |z: f64| (c.eval(z + h, ei, l)[1] - c.eval(z - h, ei, l)[1]) / (2.0 * h);
        assert!((d2(l - h) * ei - 1.0).abs() < 1e-3, "{kind:?}");
        assert!(c.eval(1.0, ei, l)[0].abs() < 1e-300);
    }
    assert!(Correction::new(ShapeKind::Thesis, 10.0, l).is_err());
}

#[test]
fn profiles() {
    let r = SpinProfile::ramp(10.0, 30.0, 2.0).unwrap();
    assert!((r.rate(1.0) - 20.0).abs() < 1e-12 && (r.rate(5.0) - 30.0).abs() < 1e-12);
    let c = SpinProfile::from_csv("t_s,spin_rad_s\n0,0\n1,10\n3,10\n").unwrap();
    assert!((c.rate(0.5) - 5.0).abs() < 1e-12 && (c.rate(9.0) - 10.0).abs() < 1e-12);
    assert!((c.acceleration(0.5) - 10.0).abs() < 1e-12 && c.acceleration(2.0).abs() < 1e-12);
    let e = SpinProfile::from_csv("0,0\n1,x\n").unwrap_err();
    assert_eq!(
        e.to_string(),
        "line 2: expected `t_s,spin_rad_s`, got \"1,x\""
    );
    let s = SpinProfile::sine(5.0, 1.0, 2.0, 1.0, 64).unwrap();
    assert!((s.rate(0.125) - 6.0).abs() < 1e-12);
}

/// Issue 5: the full model must agree with a time integration of the FE crate's model
/// under the same tip moment. The FE model (`gyrobeam_fe::out_of_plane`: Hermite elements,
/// EI_2, M_R on u_2(L), I_S on u_2'(L), moment I_S dOmega/dt) is integrated by implicit
/// midpoint at dt = 50 us (dt-converged: at N = 16, dt = 200, 100, 50 us give tip-rotation
/// errors 8.77e-3, 9.11e-3, 9.17e-3, i.e. the spatial error dominates). The reference is
/// the exact modal solution with 60 modes (40 modes differ from it by 1.5e-8 rad).
/// Ramp 0 -> 100 rad/s in 2 s, thesis model, t in (0, 3] s. Measured max errors relative
/// to the peaks (tip deflection, tip rotation, structure rotation):
/// N = 8: 9.0e-4, 1.8e-2, 1.2e-12; N = 16: 1.7e-4, 9.2e-3, 1.3e-10; N = 32: 2.6e-5,
/// 2.7e-3, 6.1e-9. The tip rotation converges slowly: the I_S tip moment excites modes
/// up to beta L ~ 37 (where I_S (beta L)^3 / (m L^3) ~ 1), which few elements resolve.
/// The structure rotation is the rigid mode, integrated exactly (round-off only).
#[test]
fn full_model_agrees_with_the_integrated_fe_model() {
    use gyrobeam_fe::out_of_plane::OutOfPlaneModel;
    let model = Model::thesis();
    let spin = SpinProfile::ramp(0.0, 100.0, 2.0).unwrap();
    let exact = OutOfPlane::new(&model, ModelKind::Full, 60, None).unwrap();
    let (dt, steps) = (5e-5, 60_000);
    let mut errors = vec![];
    for ne in [8, 16, 32] {
        let fe = OutOfPlaneModel::new(&model, ne).unwrap();
        let h = fe
            .response(&spin.jump_times_s, &spin.jumps_rad_s2, dt, steps)
            .unwrap();
        let idx: Vec<usize> = (1..=24).map(|k| k * steps / 24).collect();
        let t: Vec<f64> = idx.iter().map(|&i| h.t_s[i]).collect();
        let r = exact.histories(&spin, &t);
        let e = |a: &[f64], b: &[f64]| {
            let peak = b.iter().map(|x| x.abs()).fold(0.0, f64::max);
            idx.iter()
                .zip(b)
                .map(|(&i, y)| (a[i] - y).abs())
                .fold(0.0, f64::max)
                / peak
        };
        errors.push([
            e(&h.tip_deflection_m, &r.tip_deflection_m),
            e(&h.tip_rotation_rad, &r.tip_rotation_rad),
            e(&h.structure_rotation_rad, &r.structure_rotation_rad),
        ]);
    }
    for k in 0..2 {
        assert!(errors[1][k] < 0.6 * errors[0][k], "{errors:?}");
        assert!(errors[2][k] < 0.6 * errors[1][k], "{errors:?}");
    }
    let last = errors[2];
    assert!(
        last[0] < 5e-5 && last[1] < 4e-3 && last[2] < 1e-7,
        "{errors:?}"
    );
}
