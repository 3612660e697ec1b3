//! Integration tests of `gyrobeam-fe` against the closed form (`gyrobeam-campbell`, an
//! independent method) and the thesis' Table 6.1.
use gyrobeam::campbell::natural_frequencies;
use gyrobeam::pde::{Model, Whirl};
use gyrobeam_fe::convergence::{study, Family};
use gyrobeam_fe::{
    consistent_model, lumped_model, BandedGyroscopicModel, FrozenModes, GyroscopicModalModel, Keep,
};

fn closed_form(model: &Model, spin: f64, n: usize) -> Vec<(f64, Whirl)> {
    natural_frequencies(model, spin, n)
        .unwrap()
        .iter()
        .map(|f| (f.omega_rad_s, f.whirl))
        .collect()
}

/// 200 elements, first 6 modes, spins 10..3000 rad/s, 1e-4
/// relative against the closed form; whirl labels equal. Both FE solvers (modal with all
/// modes, banded physical) are checked, and they must agree with each other to 1e-6.
#[test]
fn two_hundred_elements_match_the_closed_form_to_1e_4() {
    let model = Model::thesis();
    let s = consistent_model(&model, 200).unwrap();
    let fm = FrozenModes::new(&s).unwrap();
    let modal = GyroscopicModalModel::new(&fm, model.rotor().spin_inertia_kg_m2, Keep::ALL);
    let band = BandedGyroscopicModel::new(&model, 200).unwrap();
    for spin in [10.0, 30.0, 100.0, 300.0, 1000.0, 2000.0, 3000.0] {
        let cf = closed_form(&model, spin, 6);
        let m = modal.modes(spin, 6).unwrap();
        let b = band.frequencies_rad_s(spin, 6).unwrap();
        for k in 0..6 {
            let e = (m[k].omega_rad_s - cf[k].0).abs() / cf[k].0;
            assert!(e < 1e-4, "spin {spin} mode {} modal error {e:e}", k + 1);
            let eb = (b[k] - cf[k].0).abs() / cf[k].0;
            assert!(eb < 1e-4, "spin {spin} mode {} banded error {eb:e}", k + 1);
            assert!((b[k] - m[k].omega_rad_s).abs() < 1e-6 * cf[k].0);
            assert_eq!(m[k].whirl, cf[k].1, "spin {spin} mode {}", k + 1);
        }
    }
}

/// Relative distance of `a` from the line through `b` (least-squares scale).
fn shape_error(a: &[f64], b: &[f64]) -> f64 {
    let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let bb: f64 = b.iter().map(|y| y * y).sum();
    let s = dot / bb;
    let e: f64 = a.iter().zip(b).map(|(x, y)| (x - s * y).powi(2)).sum();
    let aa: f64 = a.iter().map(|x| x * x).sum();
    (e / aa).sqrt()
}

/// Issue: complex modes of the full model. Inverse iteration on the banded H(w) at the
/// certified roots (100 elements) against (a) the closed-form shapes f, g of
/// `gyrobeam-pde` at the nodes (an independent method; measured <= 3.2e-7 at 100 elements,
/// 5e-6 at 50, so discretisation-limited), (b) the modal path's shapes Phi eta (same
/// discretisation, different algebra: rounding only) and whirl labels of both.
#[test]
fn full_model_complex_modes_match_closed_form_and_modal_path() {
    let model = Model::thesis();
    let n = 100;
    let band = BandedGyroscopicModel::new(&model, n).unwrap();
    let s = consistent_model(&model, n).unwrap();
    let fm = FrozenModes::new(&s).unwrap();
    let modal = GyroscopicModalModel::new(&fm, model.rotor().spin_inertia_kg_m2, Keep::ALL);
    for spin in [10.0, 1000.0, 3000.0] {
        let full = band.modes(spin, 6).unwrap();
        let mm = modal.modes(spin, 6).unwrap();
        let cf = closed_form(&model, spin, 6);
        for (k, m) in full.iter().enumerate() {
            assert_eq!(m.whirl, cf[k].1, "spin {spin} mode {}", k + 1);
            assert_eq!(m.whirl, mm[k].whirl);
            assert!(m.residual < 1e-12, "residual {:e}", m.residual);
            assert!(m.quadrature_residue < 1e-12, "{:e}", m.quadrature_residue);
            let shape = gyrobeam::pde::ModeShape::new(&model, spin, cf[k].0).unwrap();
            let mut fe = m.bending_m.clone();
            fe.extend(&m.torsion_rad);
            let mut c: Vec<f64> = m.z_m.iter().map(|&z| shape.bending(z)).collect();
            c.extend(m.z_m.iter().map(|&z| shape.torsion(z)));
            let e = shape_error(&fe, &c);
            assert!(e < 1e-6, "spin {spin} mode {}: closed form {e:e}", k + 1);
            // Modal path: u = Phi_b eta (even rows are u_1), psi = Phi_t zeta (even rows psi).
            let eta = nalgebra::DVector::from_vec(mm[k].bending_coordinates.clone());
            let zeta = nalgebra::DVector::from_vec(mm[k].torsion_coordinates.clone());
            let qb = &fm.bending.shapes * eta;
            let qt = &fm.torsion.shapes * zeta;
            let mut mp: Vec<f64> = (0..=n).map(|i| qb[2 * i]).collect();
            mp.extend((0..=n).map(|i| qt[2 * i]));
            let e = shape_error(&fe, &mp);
            assert!(e < 1e-8, "spin {spin} mode {}: modal path {e:e}", k + 1);
        }
    }
}

/// Negative spin: frequencies even in the spin, whirl labels flipped (closed-form
/// convention, `gyrobeam-campbell` docs).
#[test]
fn negative_spin_flips_whirl_and_keeps_frequencies() {
    let model = Model::thesis();
    let s = consistent_model(&model, 40).unwrap();
    let fm = FrozenModes::new(&s).unwrap();
    let modal = GyroscopicModalModel::new(&fm, model.rotor().spin_inertia_kg_m2, Keep::ALL);
    let p = modal.modes(500.0, 5).unwrap();
    let n = modal.modes(-500.0, 5).unwrap();
    let cf = closed_form(&model, -500.0, 5);
    for k in 0..5 {
        assert!((p[k].omega_rad_s - n[k].omega_rad_s).abs() < 1e-12 * p[k].omega_rad_s);
        assert_eq!(n[k].whirl, cf[k].1);
        assert_ne!(n[k].whirl, p[k].whirl);
    }
}

/// Observed orders. Hermite cubic bending converges at O(h^4) in the
/// eigenvalues (energy error O(h^2), squared), torsion at O(h^6); the closed form is the
/// reference. The lumped chain is at best O(h) here because it moves the rotor to
/// L - dz, and at 512 it is still far worse than 16 consistent elements.
#[test]
fn convergence_orders_against_the_closed_form() {
    let model = Model::thesis();
    let sizes = [4, 8, 16, 32, 64, 128, 256, 512];
    for spin in [10.0, 1000.0, 3000.0] {
        let cf: Vec<f64> = closed_form(&model, spin, 10).iter().map(|x| x.0).collect();
        let rows = study(&model, Family::Consistent, &sizes, spin, &cf).unwrap();
        // On 16 -> 32 -> 64 elements (asymptotic for all ten modes, above rounding), bending-dominated
        // modes show order ~4 or higher: require every mode's order >= 3.5 where measurable.
        for row in &rows[3..5] {
            for (k, p) in row.observed_order.iter().enumerate() {
                if let Some(p) = p {
                    assert!(
                        *p > 3.5,
                        "spin {spin} size {} mode {} order {p}",
                        row.size,
                        k + 1
                    );
                }
            }
        }
        // Beyond ~128 elements rounding dominates: the discrete eigenvalues are only
        // determined to ~eps * lambda_max / lambda, which grows like N^4 (measured: ~1e-8
        // at 200-256 elements, up to 2e-6 at 512). Every mode gets below 1e-7 on some
        // mesh, and 512 elements stay below 1e-5.
        for k in 0..10 {
            let best = rows.iter().map(|r| r.relative_error[k]).fold(1.0, f64::min);
            assert!(best < 1e-7, "spin {spin} mode {} best {best:e}", k + 1);
        }
        let last = rows.last().unwrap();
        assert!(
            last.relative_error.iter().all(|e| *e < 1e-5),
            "{:?}",
            last.relative_error
        );
    }
}

#[test]
fn lumped_chain_converges_slowly() {
    let model = Model::thesis();
    let cf: Vec<f64> = closed_form(&model, 1000.0, 6).iter().map(|x| x.0).collect();
    let lumped = study(&model, Family::Lumped, &[15, 30, 60, 120], 1000.0, &cf).unwrap();
    let consistent = study(&model, Family::Consistent, &[16], 1000.0, &cf).unwrap();
    let worst = |r: &[f64]| r.iter().cloned().fold(0.0, f64::max);
    // Even 120 bodies are worse than 16 elements.
    assert!(worst(&lumped[3].relative_error) > 10.0 * worst(&consistent[0].relative_error));
    // ... and the error does fall, at first order or better for mode 2.
    for w in lumped.windows(2) {
        assert!(w[1].relative_error[1] < w[0].relative_error[1]);
    }
}

/// Thesis Table 6.1: natural frequencies \[Hz\] of the 15-body model.
const TABLE_6_1_TORSION_HZ: [f64; 14] = [
    4.880, 9.718, 14.471, 19.091, 23.527, 27.727, 31.641, 35.218, 38.415, 41.190, 43.511, 45.346,
    46.673, 47.477,
];
const TABLE_6_1_BENDING_HZ: [f64; 14] = [
    0.964, 2.713, 5.427, 9.165, 14.023, 20.138, 27.741, 37.273, 49.649, 66.720, 92.398, 136.712,
    236.365, 723.839,
];

/// Every Table 6.1 frequency to 0.05 % except at most the
/// highest bending mode (723.839 Hz printed, 722.33 here: unexplained, see the
/// `gyrobeam_fe::lumped` docs and the sensitivity test below).
#[test]
fn fifteen_bodies_reproduce_table_6_1() {
    let s = lumped_model(&Model::thesis(), 15).unwrap();
    let fm = FrozenModes::new(&s).unwrap();
    let b = fm.bending.elastic_frequencies_hz();
    let t = fm.torsion.elastic_frequencies_hz();
    assert_eq!(b.len(), 14);
    assert_eq!(t.len(), 14);
    for k in 0..14 {
        let et = (t[k] - TABLE_6_1_TORSION_HZ[k]).abs() / TABLE_6_1_TORSION_HZ[k];
        assert!(
            et < 5e-4,
            "torsion {k}: {} vs {}",
            t[k],
            TABLE_6_1_TORSION_HZ[k]
        );
        let eb = (b[k] - TABLE_6_1_BENDING_HZ[k]).abs() / TABLE_6_1_BENDING_HZ[k];
        if k < 13 {
            assert!(
                eb < 5e-4,
                "bending {k}: {} vs {}",
                b[k],
                TABLE_6_1_BENDING_HZ[k]
            );
        } else {
            assert!(
                eb < 5e-3,
                "highest bending: {} vs {}",
                b[k],
                TABLE_6_1_BENDING_HZ[k]
            );
        }
    }
    // The Mode Shape Constraint (eq. 4.52): elastic modes carry no rigid momentum.
    assert!(fm.mode_shape_constraint_residual(&s) < 1e-10);
}

/// The highest 15-body bending mode is the chain's zig-zag mode, not an I_T mode:
/// Rayleigh's quotient gives d ln f / d ln I_T = -(kinetic-energy share of the I_T
/// rotation) / 2; the share is 6.8 % (measured), so 1 % less I_T must raise it by
/// 0.02-0.05 %, far below the 0.21 % gap to Table 6.1, while mode 13 moves less than
/// the 0.05 % tolerance of the Table test.
#[test]
fn highest_bending_mode_is_insensitive_to_the_rotor_inertia() {
    let base = Model::thesis();
    let f = |m: &Model| {
        FrozenModes::new(&lumped_model(m, 15).unwrap())
            .unwrap()
            .bending
            .elastic_frequencies_hz()
    };
    let low = base
        .with_rotor(gyrobeam::pde::Rotor {
            transverse_inertia_kg_m2: 0.99 * base.rotor().transverse_inertia_kg_m2,
            ..*base.rotor()
        })
        .unwrap();
    let (a, b) = (f(&base), f(&low));
    let top = b[13] / a[13] - 1.0;
    assert!(top > 2e-4 && top < 5e-4, "{top:e}");
    assert!((b[12] / a[12] - 1.0).abs() < 5e-4);
    assert!((723.839 / a[13] - 1.0) > 4.0 * top);
}

/// System inertia: the consistent model integrates the rigid rotation exactly, so it must
/// equal the continuum's $I_2$ from `gyrobeam-pde` (an independent formula), and the
/// lumped chain must equal the hand sum over its bodies.
#[test]
fn system_inertia_matches_independent_sums() {
    let model = Model::thesis();
    let s = consistent_model(&model, 10).unwrap();
    let i = s.system_inertia_kg_m2();
    assert!((i[1] - model.bending_rigid_inertia_kg_m2()).abs() < 1e-9 * i[1]);
    assert!((i[2] - 25.5818).abs() < 1e-12);
    let l = lumped_model(&model, 15).unwrap();
    let il = l.system_inertia_kg_m2();
    let mut masses: Vec<(f64, f64)> = (0..15).map(|k| (10.0, k as f64 * 2.0 / 3.0)).collect();
    masses[14].0 += 5.236;
    let mt: f64 = masses.iter().map(|m| m.0).sum();
    let zc = masses.iter().map(|m| m.0 * m.1).sum::<f64>() / mt;
    let hand = masses.iter().map(|m| m.0 * (m.1 - zc).powi(2)).sum::<f64>();
    assert!((il[1] - (hand + 0.5818)).abs() < 1e-9 * hand);
    assert!((il[0] - (hand + 0.2909)).abs() < 1e-9 * hand);
    assert!((il[2] - (15.0 * 2.5 * 2.0 / 3.0 + 0.5818)).abs() < 1e-12);
    let fm = FrozenModes::new(&l).unwrap();
    assert!(fm.mode_shape_constraint_residual(&l) < 1e-10);
}

mod experiment {
    use super::*;
    use gyrobeam_fe::experiment::{run, ExperimentOptions};
    use gyrobeam_fe::integrate::{integrate, Integrator};
    use gyrobeam_fe::tisserand::TisserandSystem;
    use gyrobeam_fe::FeError;

    /// Table 6.2: closed form 0.27 0.53 0.80 1.06 s; numerical
    /// integration (u_1) 0.26 0.52 0.78 1.04 s. Ours: 15 bodies, theta + first bending +
    /// first torsion, RK4 at 0.01 s over 1.06 s, tip bending relative to the floating frame.
    #[test]
    fn thesis_experiment_reproduces_table_6_2() {
        let s = lumped_model(&Model::thesis(), 15).unwrap();
        let r = run(&s, &ExperimentOptions::thesis()).unwrap();
        let q = &r.quarter_times_s;
        for (t, thesis) in q.closed_form.iter().zip([0.27, 0.53, 0.80, 1.06]) {
            assert!((t - thesis).abs() <= 0.01, "closed form {t} vs {thesis}");
        }
        assert_eq!(q.bending.len(), 4, "{q:?}");
        for (t, thesis) in q.bending.iter().zip([0.26, 0.52, 0.78, 1.04]) {
            assert!((t - thesis).abs() <= 0.01, "bending {t} vs {thesis}");
        }
        // RK4 at 0.01 s on the 4-coordinate set keeps the invariants closely.
        assert!(r.energy_drift < 1e-6, "{}", r.energy_drift);
        assert!(r.momentum_drift < 1e-9, "{}", r.momentum_drift);
        // Amplitude-free ratio of Table 6.1, first bending velocity over first torsion
        // coordinate: thesis -0.072829664 / 4.7711837e-6 = -15264 1/s (the OCR drops the
        // minus sign of the velocity; signs depend on conventions, the ratio's does not).
        let ratio = r.ratio_bending_velocity_to_torsion_coordinate_per_s;
        assert!(
            ratio < 0.0 && (ratio.abs() / 15264.0 - 1.0).abs() < 0.1,
            "{ratio}"
        );
    }

    /// The whole chain (projection, Tisserand equations, signs of G and Delta) checked
    /// against the closed form: on a fine consistent mesh with every mode kept, the
    /// simulated normal mode keeps the closed-form period to 1e-5 s, inertially and in
    /// the floating frame.
    #[test]
    fn consistent_full_set_keeps_the_closed_form_period() {
        let s = consistent_model(&Model::thesis(), 60).unwrap();
        let mut o = ExperimentOptions::thesis();
        o.keep = Keep::ALL;
        o.integrator = Integrator::ImplicitMidpoint;
        o.dt_s = 0.001;
        o.t_end_s = 1.1;
        let r = run(&s, &o).unwrap();
        let q = &r.quarter_times_s;
        for times in [
            &q.bending,
            &q.torsion,
            &q.bending_inertial,
            &q.torsion_inertial,
        ] {
            assert_eq!(times.len(), 4);
            for (t, c) in times.iter().zip(&q.closed_form) {
                assert!((t - c).abs() < 1e-5, "{t} vs {c}");
            }
        }
        assert!(r.energy_drift < 1e-9);
        assert!(r.momentum_drift < 1e-6, "{}", r.momentum_drift);
        // The continuum mode has (nearly) zero rigid rotation rate in the Tisserand frame:
        // |theta_2 rate| = |h psi_R| / I_2 ~ 4e-8 rad/s.
        assert!(r.initial.theta_rate_rad_s[0].abs() < 1e-7);
    }

    /// The full 15-body set at 0.01 s: RK4 is unstable (highest mode 722 Hz, w dt = 45 >
    /// 2 sqrt 2), the implicit midpoint rule is stable and conserves energy; RK4 at
    /// 2.5e-4 s (w dt = 1.1) is stable too and agrees with the midpoint rule on the
    /// quarter times to the midpoint rule's O(dt^2) error.
    #[test]
    fn full_lumped_set_needs_a_stable_integrator() {
        let s = lumped_model(&Model::thesis(), 15).unwrap();
        let mut o = ExperimentOptions::thesis();
        o.keep = Keep::ALL;
        assert!(matches!(run(&s, &o), Err(FeError::Diverged { .. })));
        o.integrator = Integrator::ImplicitMidpoint;
        let mid = run(&s, &o).unwrap();
        assert!(mid.energy_drift < 1e-10, "{}", mid.energy_drift);
        o.integrator = Integrator::Rk4;
        o.dt_s = 2.5e-4;
        let rk = run(&s, &o).unwrap();
        for (a, b) in mid
            .quarter_times_s
            .bending
            .iter()
            .zip(&rk.quarter_times_s.bending)
        {
            assert!((a - b).abs() < 2e-3, "{a} vs {b}");
        }
    }

    /// RK4 on the truncated Tisserand system: halving the step divides the error by ~16.
    /// Reference: RK4 at 1/64 of the coarse step (its error is 16^-4 of the coarsest one).
    #[test]
    fn rk4_error_ratio_is_sixteen_on_the_tisserand_system() {
        let s = lumped_model(&Model::thesis(), 15).unwrap();
        let fm = FrozenModes::new(&s).unwrap();
        let keep = Keep {
            bending: 3,
            torsion: 3,
        };
        let sys = TisserandSystem::new(&s, &fm, 10.0, keep, 0.01);
        let mut y0 = nalgebra::DVector::zeros(2 * sys.coordinates());
        y0[2] = 1e-3;
        y0[sys.coordinates() + sys.twist_index() + 1] = 1e-3;
        let t = 1.0;
        let end = |dt: f64| {
            let n = (t / dt).round() as usize;
            integrate(&sys.state_matrix, &y0, dt, n, Integrator::Rk4).unwrap()[n].clone()
        };
        // Steps in the asymptotic range (w dt <= 0.17 for the fastest kept mode, 34 rad/s;
        // at 0.01 s the ratio is still 18.3 from the next term of the error series).
        let reference = end(0.005 / 64.0);
        let e: Vec<f64> = [0.005, 0.0025, 0.00125]
            .iter()
            .map(|&dt| (end(dt) - &reference).norm())
            .collect();
        for w in e.windows(2) {
            let r = w[0] / w[1];
            assert!((r - 16.0).abs() < 1.5, "ratio {r}, errors {e:?}");
        }
    }
    /// Section 6.3's inertial drift on the 15-body chain is physics, not bookkeeping.
    ///
    /// (1) The Tisserand integration with the frame rotation added back equals an
    /// independent integration of the physical lumped system $M\ddot q + G\dot q + Kq = 0$
    /// from the same state (measured 6e-13 m on a 3.2e-3 m tip signal). (2) It equals the
    /// superposition of the model's own complex modes at 10 rad/s (measured 5e-10 m, the
    /// midpoint rule's phase error on the top modes). (3) The sampled closed form carries
    /// angular momentum on the chain, $\dot\theta_2(0) = -4.958\times10^{-4}$ rad/s, which the
    /// model can only hold in its slow modes: the nutation mode at $h/(2\pi\sqrt{I_2I_3}) =
    /// 0.00249$ Hz (rigid gyrostat) plus the static tilt; over one period that is a uniform
    /// rotation $\theta_2 \approx \dot\theta_2(0)\,t$, $-5.27\times10^{-4}$ rad at $T$: the drift.
    /// (4) The rate is an $O(\Delta z)$ artefact of the chain (rotor at $(n-1)\Delta z$, body
    /// centres at $(i-1)\Delta z$): it halves when the bodies double, and on the consistent
    /// mesh it is the continuum mode's own $3.3\times10^{-8}$ rad/s.
    #[test]
    fn lumped_inertial_drift_is_the_slow_nutation_mode() {
        use gyrobeam_fe::experiment::closed_form_initial_state;
        use nalgebra::{DMatrix, DVector};
        let model = Model::thesis();
        let spin = 10.0;
        let s = lumped_model(&model, 15).unwrap();
        let fr = FrozenModes::new(&s).unwrap();
        let init = closed_form_initial_state(&s, &fr, spin, 2).unwrap();
        let sys = TisserandSystem::new(&s, &fr, spin, Keep::ALL, 0.0);
        let y0 = init.state_of(&sys);
        let n = sys.coordinates();
        let h = sys.rotor_momentum_kg_m2_s;
        let (dt, steps) = (1e-4, 10_630);
        let period = 1.063;
        let ys = integrate(
            &sys.state_matrix,
            &y0,
            dt,
            steps,
            Integrator::ImplicitMidpoint,
        )
        .unwrap();
        let tip = s.stations_m.len() - 1;
        let tip_u = |y: &DVector<f64>| {
            let (qb, qt) = sys.physical(&fr, y, false, true);
            (
                s.displacement_map.row(tip).dot(&qb.transpose()),
                qt[s.tip_twist_dof],
            )
        };

        // (1) Physical coordinates, same initial state (all frozen modes, translation too).
        let (nb, nt) = (s.bending_dofs(), s.torsion_dofs());
        let np = nb + nt;
        let mut m = DMatrix::zeros(np, np);
        let mut k = DMatrix::zeros(np, np);
        m.view_mut((0, 0), (nb, nb)).copy_from(&s.bending.mass);
        m.view_mut((nb, nb), (nt, nt)).copy_from(&s.torsion.mass);
        k.view_mut((0, 0), (nb, nb)).copy_from(&s.bending.stiffness);
        k.view_mut((nb, nb), (nt, nt))
            .copy_from(&s.torsion.stiffness);
        let mut g = DMatrix::zeros(np, np);
        let (et, ep) = (s.tip_slope_dof, nb + s.tip_twist_dof);
        g[(et, ep)] = h;
        g[(ep, et)] = -h;
        let mi = m.try_inverse().unwrap();
        let mut a = DMatrix::zeros(2 * np, 2 * np);
        a.view_mut((0, np), (np, np))
            .copy_from(&DMatrix::identity(np, np));
        a.view_mut((np, 0), (np, np)).copy_from(&(-&mi * &k));
        a.view_mut((np, np), (np, np)).copy_from(&(-&mi * &g));
        let mut p0 = DVector::zeros(2 * np);
        for j in 0..fr.bending.shapes.ncols() {
            let c = fr.bending.shapes.column(j);
            p0.rows_mut(0, nb).axpy(init.bending_coordinate[j], &c, 1.0);
            p0.rows_mut(np, nb).axpy(init.bending_velocity[j], &c, 1.0);
        }
        for j in 0..fr.torsion.shapes.ncols() {
            let c = fr.torsion.shapes.column(j);
            p0.rows_mut(nb, nt)
                .axpy(init.torsion_coordinate[j], &c, 1.0);
            p0.rows_mut(np + nb, nt)
                .axpy(init.torsion_velocity[j], &c, 1.0);
        }
        let ps = integrate(&a, &p0, dt, steps, Integrator::ImplicitMidpoint).unwrap();
        // The Tisserand equations put the centre of mass at rest: remove the translation.
        let phi0 = fr.bending.shapes.column(0).into_owned();
        let mut scale = 0.0_f64;
        let mut worst = 0.0_f64;
        for st in 0..=steps {
            let qb = ps[st].rows(0, nb).into_owned();
            let qb = &qb - &phi0 * phi0.dot(&(&s.bending.mass * &qb));
            let up = s.displacement_map.row(tip).dot(&qb.transpose());
            let psi_p = ps[st][nb + s.tip_twist_dof];
            let (u, psi) = tip_u(&ys[st]);
            scale = scale.max(u.abs());
            worst = worst.max((u - up).abs()).max((psi - psi_p).abs());
        }
        assert!(worst < 1e-9 * scale, "{worst:e} of {scale:e}");

        // (2) Modal superposition on the complex modes: per frequency the two real
        // solutions x = e cos wt + z sin wt and x = e sin wt - z cos wt (bending part e,
        // torsion part z, `SpinningMode`), plus the two static rotations.
        let gm = GyroscopicModalModel::new(&fr, model.rotor().spin_inertia_kg_m2, Keep::ALL);
        let modes = gm.modes(spin, gm.frequency_count()).unwrap();
        let kt = sys.twist_index();
        let mut basis = DMatrix::zeros(2 * n, 2 * n);
        for (c, md) in modes.iter().enumerate() {
            let w = md.omega_rad_s;
            for (i, &j) in sys.bending_modes.iter().enumerate() {
                basis[(i, 2 * c)] = md.bending_coordinates[j];
                basis[(n + i, 2 * c + 1)] = w * md.bending_coordinates[j];
            }
            for (i, &j) in sys.torsion_modes.iter().enumerate() {
                basis[(n + kt + i, 2 * c)] = w * md.torsion_coordinates[j];
                basis[(kt + i, 2 * c + 1)] = -md.torsion_coordinates[j];
            }
        }
        basis[(0, 2 * n - 2)] = 1.0;
        basis[(kt, 2 * n - 1)] = 1.0;
        let coef = basis.clone().lu().solve(&y0).unwrap();
        let predict = |t: f64, first: usize| {
            let mut y = DVector::zeros(2 * n);
            for (c, md) in modes.iter().enumerate().take(first) {
                let (sn, cs) = (md.omega_rad_s * t).sin_cos();
                let (e, z) = (basis.column(2 * c), basis.column(2 * c + 1));
                y += (e * cs - z * sn) * coef[2 * c] + (z * cs + e * sn) * coef[2 * c + 1];
            }
            y + basis.column(2 * n - 2) * coef[2 * n - 2]
                + basis.column(2 * n - 1) * coef[2 * n - 1]
        };
        let mut wp = 0.0_f64;
        for st in (0..=steps).step_by(10) {
            let t = st as f64 * dt;
            wp = wp.max((tip_u(&predict(t, modes.len())).0 - tip_u(&ys[st]).0).abs());
        }
        assert!(wp < 2e-9, "{wp:e}");

        // (3) Mode 1 is the rigid gyrostat's nutation; with the static tilt it carries the
        // frame's uniform rotation, which is the simulated frame rotation.
        let [i2, i3] = sys.inertia_kg_m2;
        let nut = h / (i2 * i3).sqrt();
        assert!(
            (modes[0].omega_rad_s / nut - 1.0).abs() < 1e-3,
            "{}",
            modes[0].omega_rad_s
        );
        let rate0 = sys.frame(&y0)[2];
        assert!((rate0 / -4.958e-4 - 1.0).abs() < 1e-3, "{rate0}");
        let slow = sys.frame(&predict(period, 1))[0];
        let sim = sys.frame(&ys[steps])[0];
        assert!(
            (slow / (rate0 * period) - 1.0).abs() < 1e-3,
            "{slow} {rate0}"
        );
        assert!((sim / slow - 1.0).abs() < 1e-3, "{sim} {slow}");
        // Its tip displacement is the drift: the rest (mode 2 and up) nearly returns to
        // the initial zero after one mode-2 period (1 / 0.9643 Hz), the slow part does not.
        let t2 = std::f64::consts::TAU / modes[1].omega_rad_s;
        let st2 = (t2 / dt).round() as usize;
        let slow_u = tip_u(&predict(st2 as f64 * dt, 1)).0;
        let total_u = tip_u(&ys[st2]).0;
        assert!(slow_u.abs() > 2e-3, "{slow_u}");
        assert!(
            (total_u - slow_u).abs() < 0.02 * slow_u.abs(),
            "{total_u} {slow_u}"
        );

        // (4) The rate converges to zero with the chain and to the continuum's on the mesh.
        let rate = |s: &gyrobeam_fe::StructuralModel| {
            let fr = FrozenModes::new(s).unwrap();
            let init = closed_form_initial_state(s, &fr, spin, 2).unwrap();
            init.bending_velocity[1] / s.system_inertia_kg_m2()[1].sqrt()
        };
        let lumped: Vec<f64> = [15, 30, 60]
            .iter()
            .map(|&b| rate(&lumped_model(&model, b).unwrap()))
            .collect();
        for w in lumped.windows(2) {
            assert!((w[0] / w[1] - 2.0).abs() < 0.05, "{lumped:?}");
        }
        for e in [15, 30, 60] {
            let r = rate(&consistent_model(&model, e).unwrap());
            assert!(r.abs() < 4e-8, "{e}: {r}");
        }
    }
}

mod truncation {
    use super::*;
    use gyrobeam_fe::truncation::{
        frequency_errors, study, CouplingAnalysis, Family, Ordering, ResponseOptions, StudyOptions,
    };

    /// Table 6.1 lists bending 7 at 27.741 Hz and torsion 6 at 27.727 Hz, 0.05 % apart:
    /// the only near-coincident bending/torsion pair below 50 Hz, so at the thesis' spin
    /// it must be the strongest pair (kappa > 1: one complex mode) and the only group.
    #[test]
    fn ranking_and_groups_single_out_the_near_coincident_pair() {
        let s = lumped_model(&Model::thesis(), 15).unwrap();
        let fm = FrozenModes::new(&s).unwrap();
        let c = CouplingAnalysis::new(&s, &fm, 10.0);
        let top = &c.pairs[0];
        assert_eq!((top.bending.number, top.torsion.number), (7, 6));
        assert!(top.participation > 1.0, "{}", top.participation);
        assert!(c.pairs[1].participation < 0.1);
        let names: Vec<_> = c.ranking[..2]
            .iter()
            .map(|m| (m.mode.family, m.mode.number))
            .collect();
        assert!(names.contains(&(Family::Bending, 7)) && names.contains(&(Family::Torsion, 6)));
        let groups = c.groups(1e-4);
        let big: Vec<_> = groups.iter().filter(|g| g.len() > 1).collect();
        assert_eq!(big.len(), 1);
        let mut g: Vec<_> = big[0].iter().map(|m| (m.family, m.number)).collect();
        g.sort();
        assert_eq!(g, vec![(Family::Bending, 7), (Family::Torsion, 6)]);
        // Every elastic mode is in exactly one group.
        assert_eq!(groups.iter().map(Vec::len).sum::<usize>(), 28);
        // A cutoff between T6 (27.727 Hz) and B7 (27.741 Hz) keeps both: groups are kept
        // whole. Below it there are 6 bending and 6 torsion modes (Table 6.1), plus B7.
        let keep = c.keep_set(27.735, 1e-4);
        assert_eq!(keep.len(), 13);
        assert!(keep
            .iter()
            .any(|m| m.family == Family::Bending && m.number == 7));
    }

    /// The second-order prediction s_i (pairs and rigid rotations) against the exact
    /// full-model Campbell frequencies at 10 rad/s, for every weakly coupled mode
    /// (all kappa < 0.1): the neglected terms are O(kappa^2) relative to s_i.
    #[test]
    fn predicted_shifts_match_the_exact_campbell_shifts() {
        let s = lumped_model(&Model::thesis(), 15).unwrap();
        let fm = FrozenModes::new(&s).unwrap();
        let spin = 10.0;
        let c = CouplingAnalysis::new(&s, &fm, spin);
        let full = GyroscopicModalModel::new(&fm, s.model.rotor().spin_inertia_kg_m2, Keep::ALL);
        let roots = full.modes(spin, full.frequency_count()).unwrap();
        let mut checked = 0;
        for m in &c.ranking {
            let weak = c
                .pairs
                .iter()
                .filter(|p| p.bending == m.mode || p.torsion == m.mode)
                .all(|p| p.participation < 0.1);
            if !weak || m.predicted_shift.abs() < 1e-9 {
                continue;
            }
            let f0 = m.mode.frequency_hz;
            let f = roots
                .iter()
                .map(|r| r.frequency_hz)
                .min_by(|a, b| (a - f0).abs().total_cmp(&(b - f0).abs()))
                .unwrap();
            let actual = (f - f0) / f0;
            assert!(
                (actual - m.predicted_shift).abs() < 0.05 * m.predicted_shift.abs(),
                "{:?} {}: actual {actual:e}, predicted {:e}",
                m.mode.family,
                m.mode.number,
                m.predicted_shift
            );
            checked += 1;
        }
        assert!(checked >= 20, "{checked}");
    }

    /// Section 6.3: "partial truncation of strongly coupled modes would introduce
    /// unnecessary truncation errors". Keep every elastic mode below 30 Hz except T6
    /// (B7's partner): the two complex modes near 27.73 Hz are off; adding T6 must cut
    /// their error at least tenfold, adding the non-partner T7 (31.6 Hz) must not.
    #[test]
    fn adding_the_strongly_coupled_partner_removes_the_error() {
        let s = lumped_model(&Model::thesis(), 15).unwrap();
        let fm = FrozenModes::new(&s).unwrap();
        let is = s.model.rotor().spin_inertia_kg_m2;
        let spin = 10.0;
        let full = GyroscopicModalModel::new(&fm, is, Keep::ALL);
        let roots = full.modes(spin, 20).unwrap();
        let target: Vec<f64> = roots
            .iter()
            .map(|r| r.omega_rad_s)
            .filter(|w| (w / std::f64::consts::TAU - 27.73).abs() < 0.2)
            .collect();
        assert_eq!(target.len(), 2, "{target:?}");
        let below = |m: &gyrobeam_fe::RealModes| -> Vec<usize> {
            (m.rigid..m.eigenvalues.len())
                .filter(|&j| m.eigenvalues[j].sqrt() / std::f64::consts::TAU < 30.0)
                .collect()
        };
        let kb = below(&fm.bending);
        let mut kt = below(&fm.torsion);
        let t6 = fm.torsion.rigid + 5;
        let t7 = fm.torsion.rigid + 6;
        kt.retain(|&j| j != t6);
        let err = |extra: Option<usize>| {
            let mut t = kt.clone();
            t.extend(extra);
            let m = GyroscopicModalModel::with_modes(&fm, is, &kb, &t).unwrap();
            frequency_errors(&m, spin, &target)
                .unwrap()
                .into_iter()
                .fold(0.0, f64::max)
        };
        let (without, partner, other) = (err(None), err(Some(t6)), err(Some(t7)));
        assert!(without > 1e-4, "{without:e}");
        assert!(partner < 0.1 * without, "{partner:e} vs {without:e}");
        assert!(other > 0.5 * without, "{other:e} vs {without:e}");
    }

    /// The formal procedure the thesis asks for: the truncation error predicted from
    /// phi^T G phi and Delta alone (second order, nutation term included) against the
    /// exact study, 15 bodies, first 8 Campbell frequencies, once the kept set covers
    /// them (kept >= 8). Measured: within 0.05 % at 10 rad/s (h = 2.9), within 4.8 % at
    /// 100 rad/s (O(kappa^2) terms); at 1000 rad/s, where kappa > 1 for many pairs, the
    /// prediction is up to 2.8 times the actual error (conservative, not asserted).
    #[test]
    fn predicted_truncation_error_matches_the_study_at_low_spin() {
        let s = lumped_model(&Model::thesis(), 15).unwrap();
        for (spin, tol) in [(10.0, 0.005), (100.0, 0.1)] {
            let o = StudyOptions::default()
                .spin_rad_s(spin)
                .target_modes(8)
                .ordering(Ordering::Frequency)
                .tolerance(1e-4)
                .max_kept(27)
                .response(None);
            let r = study(&s, &o).unwrap();
            assert_eq!(r.rows.len(), 27);
            for row in r.rows.iter().filter(|row| row.kept >= 8) {
                let (a, p) = (row.max_frequency_error, row.predicted_error);
                assert!(
                    (a - p).abs() < tol * a,
                    "spin {spin} kept {}: actual {a:e} predicted {p:e}",
                    row.kept
                );
            }
        }
    }

    /// With every mode kept the study must reproduce the full model: the response
    /// against the physical-coordinate integration (no modes involved; the midpoint rule
    /// commutes with the change of coordinates) to rounding, and the modal frequencies
    /// against the banded physical-coordinate count (consistent model).
    #[test]
    fn keeping_every_mode_reproduces_the_full_model() {
        let s = lumped_model(&Model::thesis(), 15).unwrap();
        let o = StudyOptions::default()
            .spin_rad_s(1000.0)
            .target_modes(6)
            .ordering(Ordering::Groups)
            .tolerance(1e-4)
            .max_kept(28)
            .response(Some(
                ResponseOptions::default().mode(2).dt_s(2e-3).t_end_s(1.1),
            ));
        let r = study(&s, &o).unwrap();
        let last = r.rows.last().unwrap();
        assert_eq!(last.kept, 28);
        let e = last.response_error.unwrap();
        assert!(e[0] < 1e-9 && e[1] < 1e-9, "{e:?}");
        // ... and the comparison can fail: at 1000 rad/s the first group holds 27 of the
        // 28 modes (all but B14, 722 Hz), and dropping B14 alone already costs ~4e-6.
        assert_eq!(r.rows[0].kept, 27);
        let first = r.rows[0].response_error.unwrap();
        assert!(first[0] > 1e-7 && first[1] > 1e-7, "{first:?}");

        let model = Model::thesis();
        let c = consistent_model(&model, 30).unwrap();
        let fm = FrozenModes::new(&c).unwrap();
        let all_b: Vec<usize> = (0..fm.bending.eigenvalues.len()).collect();
        let all_t: Vec<usize> = (0..fm.torsion.eigenvalues.len()).collect();
        let m =
            GyroscopicModalModel::with_modes(&fm, model.rotor().spin_inertia_kg_m2, &all_b, &all_t)
                .unwrap();
        let band = BandedGyroscopicModel::new(&model, 30).unwrap();
        let b = band.frequencies_rad_s(1000.0, 8).unwrap();
        let e = frequency_errors(&m, 1000.0, &b).unwrap();
        assert!(e.iter().all(|x| *x < 1e-9), "{e:?}");
    }
}

mod cli {

    use crate::common::run_cli as gyrobeam;

    /// More modes than the model has: a one-line usage error (exit 2) naming `--modes` and
    /// the count, not a failed bracket. 2 bodies: 3 bending + 2 torsion coordinates, 3 rigid
    /// modes, so nutation + 1 bending + 1 torsion = 3 modes.
    #[test]
    fn fe_campbell_too_many_modes_is_a_usage_error() {
        let (code, out, err) = gyrobeam(&[
            "fe", "campbell", "--bodies", "2", "--modes", "50", "--spin", "10",
        ]);
        assert_eq!(code, 2, "{out}{err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains("--modes 50"), "{err}");
        assert!(err.contains("only 3 modes"), "{err}");
        assert!(!err.contains("bracket"), "{err}");
        let (code, _, err) = gyrobeam(&[
            "fe", "campbell", "--bodies", "2", "--modes", "3", "--spin", "10",
        ]);
        assert_eq!(code, 0, "{err}");
    }

    /// `fe modes` JSON contract; values against Table 6.1 (first bending 0.964 Hz, first
    /// torsion 4.880 Hz) and I_3 = I_P L + I_T = 25.5818 kg m^2.
    #[test]
    fn fe_modes_json() {
        let (code, out, _) = gyrobeam(&["fe", "modes", "--bodies", "15", "--format", "json"]);
        assert_eq!(code, 0);
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let b = v["bending_hz"].as_array().unwrap();
        assert_eq!(b.len(), 14);
        assert!((b[0].as_f64().unwrap() - 0.964).abs() < 5e-4);
        assert!((v["torsion_hz"][0].as_f64().unwrap() - 4.880).abs() < 5e-4 * 4.88);
        assert!((v["system_inertia_kg_m2"][2].as_f64().unwrap() - 25.5818).abs() < 1e-9);
    }

    /// `fe truncation` JSON contract: the full-model reference has the requested count,
    /// the last row keeps every mode (28 for 15 bodies) and reproduces the physical
    /// full model's response to rounding.
    #[test]
    fn fe_truncation_json() {
        let (code, out, err) = gyrobeam(&[
            "fe",
            "truncation",
            "--bodies",
            "15",
            "--modes",
            "5",
            "--dt",
            "0.005",
            "--format",
            "json",
        ]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["reference_frequencies_hz"].as_array().unwrap().len(), 5);
        let rows = v["rows"].as_array().unwrap();
        let last = rows.last().unwrap();
        assert_eq!(last["kept"].as_u64(), Some(28));
        assert!(last["response_error"][0].as_f64().unwrap() < 1e-9);
        assert!(rows[0]["predicted_error"].as_f64().unwrap() > 0.0);
        assert!(v["coupling"]["ranking"].as_array().unwrap().len() == 28);
    }

    /// `--damping` reaches the integrator: undamped RK4 on the 4-coordinate set keeps
    /// the energy (test above, < 1e-6); with zeta = 0.01 the first bending mode
    /// (0.964 Hz) loses about 1 - exp(-2 zeta omega t) = 12 % of its energy in 1.06 s.
    #[test]
    fn fe_simulate_damping_dissipates_energy() {
        let (code, out, _) = gyrobeam(&["fe", "simulate", "--damping", "0.01", "--format", "json"]);
        assert_eq!(code, 0);
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let d = v["energy_drift"].as_f64().unwrap();
        assert!(d > 0.05 && d < 0.2, "{d}");
        assert_eq!(v["options"]["damping_ratio"].as_f64(), Some(0.01));
    }

    #[test]
    fn validate_exit_status_follows_the_tolerance() {
        let args = [
            "validate",
            "--elements",
            "50",
            "--spin",
            "1000",
            "--modes",
            "3",
        ];
        let (ok, _, _) = gyrobeam(&[&args[..], &["--tol", "1e-4"]].concat());
        assert_eq!(ok, 0);
        let (fail, _, _) = gyrobeam(&[&args[..], &["--tol", "1e-14"]].concat());
        assert_eq!(fail, 1);
    }

    #[test]
    fn bad_input_names_the_flag_and_exits_2() {
        for (args, flag) in [
            (vec!["fe", "simulate", "--dt", "-1"], "--dt"),
            (vec!["fe", "simulate", "--keep", "3"], "--keep"),
            (
                vec!["validate", "--against", "/nonexistent.csv"],
                "--against",
            ),
            (vec!["fe", "modes", "--bodies", "1"], "--bodies"),
            (vec!["fe", "simulate", "--damping", "-0.1"], "--damping"),
            (vec!["fe", "truncation", "--spin", "0"], "--spin"),
            (
                vec!["fe", "truncation", "--tolerance", "nan"],
                "--tolerance",
            ),
            (vec!["fe", "truncation", "--elements", "0"], "--elements"),
        ] {
            let (code, _, err) = gyrobeam(&args);
            assert_eq!(code, 2, "{args:?}");
            assert!(err.contains(flag), "{args:?}: {err}");
            assert!(!err.contains("panicked"));
        }
    }
}
