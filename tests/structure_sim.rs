//! Time response of structures (gyrobeam_structure::simulate): exact momentum conservation,
//! the rigid spin-up in closed form, order 2, and the free response against the exact
//! linear solution.

use gyrobeam_structure::{
    examples, simulate, AssembledSystem, SimulationParams, SpinProfile, StructureModel,
};
use nalgebra::{DMatrix, DVector};

fn free_free(text: &str) -> StructureModel {
    let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
    v.as_object_mut().unwrap().remove("supports");
    StructureModel::from_json_str(&v.to_string()).unwrap()
}

/// Largest |H(t) - H(0)| over the run, relative to the largest rotor momentum I_S |Omega|.
fn momentum_drift(model: &StructureModel, params: &SimulationParams) -> f64 {
    let sim = simulate(model, params).unwrap();
    let h0 = sim.angular_momentum_kg_m2_s[0];
    let scale = model
        .rotors()
        .iter()
        .zip(&sim.spin_rad_s)
        .map(|(r, (_, w))| r.spin_inertia_kg_m2 * w.iter().fold(0.0f64, |a, x| a.max(x.abs())))
        .chain(
            model
                .cmgs()
                .iter()
                .map(|c| c.spin_inertia_kg_m2 * c.spin_rad_s.abs()),
        )
        .sum::<f64>();
    sim.angular_momentum_kg_m2_s
        .iter()
        .map(|h| ((h[0] - h0[0]).powi(2) + (h[1] - h0[1]).powi(2) + (h[2] - h0[2]).powi(2)).sqrt())
        .fold(0.0, f64::max)
        / scale
}

/// Provenance: the scheme conserves H exactly (module docs of `simulate`); the reference is
/// H(0), the tolerance round-off. The cantilever is run free-free (its support carries
/// the reaction torque otherwise). Every example's first rotor spins up from rest.
#[test]
fn angular_momentum_is_conserved_on_every_example() {
    for name in examples::NAMES {
        let model = free_free(examples::example(name).unwrap());
        let rotor = model.rotors()[0].name.clone();
        let params = SimulationParams::default()
            .duration_s(0.1)
            .step_s(1e-3)
            .profile(rotor, SpinProfile::parse("p", "ramp:0:200:0.05").unwrap());
        let drift = momentum_drift(&model, &params);
        eprintln!("{name}: relative angular momentum drift {drift:.3e}");
        // Measured: thesis-beam 7.2e-15, l-frame 2.3e-15, tripod 7.3e-16, free-free
        // cantilever 1.7e-14 (the stiffness products exclude the rigid motion; see the
        // `simulate` docs, "Round-off").
        assert!(drift < 1e-12, "{name}: {drift}");
    }
}

/// Provenance: as above, over a longer run (2000 steps, the structure turning through a
/// rigid angle 20 times larger), so that a drift that grows with the rigid displacement
/// would show.
#[test]
fn angular_momentum_stays_conserved_over_a_long_spin_up() {
    let model = free_free(examples::thesis_beam());
    let params = SimulationParams::default()
        .duration_s(2.0)
        .step_s(1e-3)
        .every(20)
        .profile("rotor", SpinProfile::parse("p", "ramp:0:200:1").unwrap());
    let drift = momentum_drift(&model, &params);
    eprintln!("thesis-beam, 2000 steps: relative angular momentum drift {drift:.3e}");
    assert!(drift < 1e-12, "{drift}");
}

/// Provenance: the CMG's servo torque is internal (it acts on the gimbal angle only), so
/// the scheme conserves H exactly through a gimbal slew; the reference is H(0), the
/// tolerance round-off. Every example with a CMG slews it (gimbal rate 0.5 sin(2 pi 10 t)
/// rad/s, a gimbal angle of at most 0.016 rad) while its first rotor spins up.
#[test]
fn angular_momentum_is_conserved_through_a_gimbal_slew() {
    let mut tested = 0;
    for name in examples::NAMES {
        let model = free_free(examples::example(name).unwrap());
        let Some(cmg) = model.cmgs().first().map(|c| c.name.clone()) else {
            continue;
        };
        let rotor = model.rotors()[0].name.clone();
        let params = SimulationParams::default()
            .duration_s(0.1)
            .step_s(1e-3)
            .gimbal_rate(&cmg, SpinProfile::parse("g", "sine:0:0.5:10").unwrap())
            .profile(rotor, SpinProfile::parse("p", "ramp:0:200:0.05").unwrap());
        let sim = simulate(&model, &params).unwrap();
        let delta = &sim.gimbal_angle_rad[0].1;
        let peak = delta.iter().fold(0.0f64, |a, d| a.max(d.abs()));
        let drift = momentum_drift(&model, &params);
        eprintln!("{name}: gimbal slew to {peak:.3e} rad, relative drift {drift:.3e}");
        assert!(
            peak > 1e-3,
            "{name}: the command moved the gimbal by {peak}"
        );
        assert!(drift < 1e-12, "{name}: {drift}");
        tested += 1;
    }
    assert!(tested >= 2);
}

/// The rigid gyrostat with a servo-held gimbal, from first principles (independent of the
/// finite-element assembly): total angular momentum
/// $H = J\omega + (I_T + J_g) g\,\delta' + h(s_0 + \theta\times s_0 + \delta c)$ is constant,
/// and the gimbal's Lagrange equation is
/// $(I_T + J_g)(g\cdot\omega' + \delta'') - h\, c\cdot\omega = -k_g(\delta - \delta_{ref}) - c_g(\delta' - \delta_{ref}')$.
/// Integrated by classical RK4; returns the mean-axis rotation
/// $\theta + J^{-1}(I_T + J_g) g\,\delta$ at the times `t`.
#[allow(clippy::too_many_arguments)]
fn rigid_gyrostat(
    j: nalgebra::Matrix3<f64>,
    g: nalgebra::Vector3<f64>,
    s0: nalgebra::Vector3<f64>,
    h: f64,
    ig: f64,
    kg: f64,
    cg: f64,
    command: &SpinProfile,
    t: &[f64],
    dt: f64,
) -> Vec<nalgebra::Vector3<f64>> {
    use nalgebra::{Matrix4, Vector3, Vector4};
    let c = g.cross(&s0);
    let mut a = Matrix4::zeros();
    a.fixed_view_mut::<3, 3>(0, 0).copy_from(&j);
    a.fixed_view_mut::<3, 1>(0, 3).copy_from(&(g * ig));
    a.fixed_view_mut::<1, 3>(3, 0)
        .copy_from(&(g.transpose() * ig));
    a[(3, 3)] = ig;
    let a_inv = a.try_inverse().unwrap();
    // State: theta (3), omega (3), delta, delta'.
    let rhs = |time: f64, x: &[f64; 8]| -> [f64; 8] {
        let om = Vector3::new(x[3], x[4], x[5]);
        let (d, dd) = (x[6], x[7]);
        let b = Vector4::new(0.0, 0.0, 0.0, 0.0);
        let top = -h * (om.cross(&s0) + dd * c);
        let servo =
            h * c.dot(&om) - kg * (d - command.integral(time)) - cg * (dd - command.at(time));
        let acc = a_inv * (b + Vector4::new(top.x, top.y, top.z, servo));
        [x[3], x[4], x[5], acc[0], acc[1], acc[2], dd, acc[3]]
    };
    let mut x = [0.0; 8];
    let mut time = 0.0;
    let mut out = Vec::new();
    let j_inv = j.try_inverse().unwrap();
    for &target in t {
        while time < target - 1e-12 {
            let step = dt.min(target - time);
            let add = |x: &[f64; 8], k: &[f64; 8], f: f64| -> [f64; 8] {
                std::array::from_fn(|i| x[i] + f * k[i])
            };
            let k1 = rhs(time, &x);
            let k2 = rhs(time + step / 2.0, &add(&x, &k1, step / 2.0));
            let k3 = rhs(time + step / 2.0, &add(&x, &k2, step / 2.0));
            let k4 = rhs(time + step, &add(&x, &k3, step));
            x = std::array::from_fn(|i| {
                x[i] + step / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
            time += step;
        }
        out.push(Vector3::new(x[0], x[1], x[2]) + j_inv * g * (ig * x[6]));
    }
    out
}

/// Provenance: the CMG's output torque on a stiff free-free arm against the rigid
/// gyrostat above (an independent model: momentum balance and the gimbal equation, RK4 at
/// 1e-5 s), with the arm's inertia in closed form (uniform rod mu L^3/12 and polar
/// inertia, end masses 2 m (L/2)^2, the CMG's rotor and gimbal inertias at the hub).
#[test]
fn gimbal_slew_output_torque_matches_the_rigid_gyrostat() {
    let (mu, l, m, polar): (f64, f64, f64, f64) = (2.0, 4.0, 10.0, 0.01);
    let (is, it, jg, kg, cg, omega) = (0.1, 0.05, 0.02, 50.0, 5.0, 600.0);
    let beam = |name: &str, from: &str, to: &str| {
        format!(
            r#"{{"name": "{name}", "from": "{from}", "to": "{to}", "mass_per_length_kg_m": {mu},
    "ea_n": 1e12, "section_y": [0.0, 1.0, 0.0], "ei_y_n_m2": 1e11, "ei_z_n_m2": 1e11,
    "gj_n_m2": 1e11, "polar_inertia_per_length_kg_m": {polar}, "elements": 2}}"#
        )
    };
    let text = format!(
        r#"{{"nodes": [
  {{"name": "a", "position_m": [-2.0, 0.0, 0.0]}},
  {{"name": "hub", "position_m": [0.0, 0.0, 0.0]}},
  {{"name": "b", "position_m": [2.0, 0.0, 0.0]}}],
 "beams": [{}, {}],
 "rigid_bodies": [
  {{"name": "ma", "node": "a", "mass_kg": {m}, "inertia_kg_m2": [[0,0,0],[0,0,0],[0,0,0]]}},
  {{"name": "mb", "node": "b", "mass_kg": {m}, "inertia_kg_m2": [[0,0,0],[0,0,0],[0,0,0]]}}],
 "cmgs": [
  {{"name": "cmg", "node": "hub", "gimbal_axis": [0.0, 0.0, 1.0], "spin_axis": [1.0, 0.0, 0.0],
    "mass_kg": 8.0, "spin_inertia_kg_m2": {is}, "transverse_inertia_kg_m2": {it},
    "gimbal_inertia_kg_m2": {jg}, "gimbal_stiffness_n_m_rad": {kg},
    "gimbal_damping_n_m_s_rad": {cg}, "spin_rad_s": {omega}}}]}}"#,
        beam("left", "a", "hub"),
        beam("right", "hub", "b")
    );
    let model = StructureModel::from_json_str(&text).unwrap();
    let command = SpinProfile::parse("g", "sine:0:0.2:1").unwrap();
    let params = SimulationParams::default()
        .duration_s(2.0)
        .step_s(2e-4)
        .every(50)
        .gimbal_rate("cmg", command.clone());
    let sim = simulate(&model, &params).unwrap();
    let bend = mu * l.powi(3) / 12.0 + 2.0 * m * (l / 2.0).powi(2);
    let j = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(
        polar * l + is,
        bend + it,
        bend + it + jg,
    ));
    let reference = rigid_gyrostat(
        j,
        nalgebra::Vector3::z(),
        nalgebra::Vector3::x(),
        is * omega,
        it + jg,
        kg,
        cg,
        &command,
        &sim.t_s,
        1e-5,
    );
    let peak = reference.iter().fold(0.0f64, |a, r| a.max(r.norm()));
    let err = sim
        .frame_rotation_rad
        .iter()
        .zip(&reference)
        .map(|(f, r)| (nalgebra::Vector3::from(*f) - r).norm())
        .fold(0.0, f64::max);
    eprintln!("gimbal slew: frame rotation peak {peak:.4e} rad, largest difference {err:.3e} rad");
    assert!(peak > 1e-4, "{peak}");
    // Measured: 2.6e-10 rad against a peak of 2.5e-2 rad (the arm's flexibility and the
    // midpoint rule's O(h^2) phase error).
    assert!(err < 1e-6 * peak, "{err} vs {peak}");
}

/// Provenance: momentum conservation about the spin axis through the centre of mass of a
/// rigid structure, (J + I_S) omega = -I_S Delta Omega (the thesis' section 5.3 rigid
/// result), with J = mu L^3/12 + 2 m (L/2)^2 for a uniform rod with end masses, and the
/// rotor's own I_S about its axis added by its node inertia.
#[test]
fn rigid_arm_spin_up_matches_momentum_conservation() {
    let (mu, l, m, is): (f64, f64, f64, f64) = (2.0, 4.0, 10.0, 0.5);
    let text = format!(
        r#"{{"nodes": [
  {{"name": "a", "position_m": [-2.0, 0.0, 0.0]}},
  {{"name": "hub", "position_m": [0.0, 0.0, 0.0]}},
  {{"name": "b", "position_m": [2.0, 0.0, 0.0]}}],
 "beams": [
  {{"name": "left", "from": "a", "to": "hub", "mass_per_length_kg_m": {mu}, "ea_n": 1e12,
    "section_y": [0.0, 1.0, 0.0], "ei_y_n_m2": 1e11, "ei_z_n_m2": 1e11, "gj_n_m2": 1e11,
    "polar_inertia_per_length_kg_m": 0.01, "elements": 2}},
  {{"name": "right", "from": "hub", "to": "b", "mass_per_length_kg_m": {mu}, "ea_n": 1e12,
    "section_y": [0.0, 1.0, 0.0], "ei_y_n_m2": 1e11, "ei_z_n_m2": 1e11, "gj_n_m2": 1e11,
    "polar_inertia_per_length_kg_m": 0.01, "elements": 2}}],
 "rigid_bodies": [
  {{"name": "ma", "node": "a", "mass_kg": {m}, "inertia_kg_m2": [[0,0,0],[0,0,0],[0,0,0]], "offset_m": [0,0,0]}},
  {{"name": "mb", "node": "b", "mass_kg": {m}, "inertia_kg_m2": [[0,0,0],[0,0,0],[0,0,0]], "offset_m": [0,0,0]}}],
 "rotors": [
  {{"name": "wheel", "node": "hub", "axis": [0.0, 0.0, 1.0], "mass_kg": 3.0,
    "spin_inertia_kg_m2": {is}, "transverse_inertia_kg_m2": 0.3, "spin_rad_s": 0.0}}]}}"#
    );
    let model = StructureModel::from_json_str(&text).unwrap();
    let dw = 100.0;
    let params = SimulationParams::default()
        .duration_s(3.0)
        .step_s(1e-3)
        .profile(
            "wheel",
            SpinProfile::parse("p", &format!("ramp:0:{dw}:1")).unwrap(),
        );
    let sim = simulate(&model, &params).unwrap();
    let j = mu * l.powi(3) / 12.0 + 2.0 * m * (l / 2.0).powi(2);
    let expected = -is * dw / (j + is);
    // Rate after the ramp, from the frame angle over [2, 3] s.
    let k2 = sim
        .t_s
        .iter()
        .position(|&t| (t - 2.0).abs() < 1e-9)
        .unwrap();
    let k3 = sim.t_s.len() - 1;
    let rate = (sim.frame_rotation_rad[k3][2] - sim.frame_rotation_rad[k2][2])
        / (sim.t_s[k3] - sim.t_s[k2]);
    eprintln!("rigid arm: rate {rate:.12e}, closed form {expected:.12e}");
    approx::assert_relative_eq!(rate, expected, max_relative = 1e-6);
}

fn small_beam(elements: usize, spin: f64) -> StructureModel {
    let t = examples::thesis_beam()
        .replace("\"elements\": 200", &format!("\"elements\": {elements}"))
        .replace("\"spin_rad_s\": 0.0", &format!("\"spin_rad_s\": {spin}"));
    StructureModel::from_json_str(&t).unwrap()
}

/// Provenance: Richardson estimate of the order from steps h, h/2, h/4 (a second-order
/// scheme gives error ratios 4).
#[test]
fn the_integrator_is_second_order() {
    let model = small_beam(6, 0.0);
    let run = |h: f64| {
        let p = SimulationParams::default()
            .duration_s(0.05)
            .step_s(h)
            .profile("rotor", SpinProfile::parse("p", "sine:50:40:5").unwrap());
        let s = simulate(&model, &p).unwrap();
        s.final_state.0
    };
    let (a, b, c) = (run(2e-4), run(1e-4), run(5e-5));
    let d = |x: &[f64], y: &[f64]| {
        x.iter()
            .zip(y)
            .map(|(p, q)| (p - q).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let order = (d(&a, &b) / d(&b, &c)).log2();
    eprintln!("measured order {order:.4}");
    assert!((order - 2.0).abs() < 0.1, "{order}");
}

/// Provenance: at constant speed the system is linear time-invariant, so the exact free
/// response is exp(A t) x0 with the dense state matrix A (nalgebra's Pade exponential),
/// an independent solution of the same equations.
#[test]
fn free_response_at_constant_speed_matches_the_exact_solution() {
    let model = small_beam(3, 60.0);
    let sys = AssembledSystem::new(&model);
    let n = sys.dim();
    let dense = |m: &gyrobeam_structure::CsrMatrix| DMatrix::from_fn(n, n, |i, j| m.get(i, j));
    let (m, k, g) = (
        dense(&sys.mass),
        dense(&sys.stiffness),
        dense(&sys.gyroscopic_at(&[60.0])),
    );
    let minv = m.clone().try_inverse().unwrap();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n))
        .copy_from(&DMatrix::identity(n, n));
    a.view_mut((n, 0), (n, n)).copy_from(&(-&minv * &k));
    a.view_mut((n, n), (n, n)).copy_from(&(-&minv * &g));
    // Initial kick: unit-ish rates on the tip's transverse translations.
    let tip = model.node_index("tip").unwrap();
    let mut v0 = vec![0.0; n];
    v0[sys.index[tip][0].unwrap()] = 0.01;
    v0[sys.index[tip][1].unwrap()] = -0.02;
    let t_end = 0.05;
    let mut x0 = DVector::zeros(2 * n);
    x0.rows_mut(n, n)
        .copy_from(&DVector::from_column_slice(&v0));
    let exact = (a * t_end).exp() * x0;
    let run = |h: f64| {
        let p = SimulationParams::default()
            .duration_s(t_end)
            .step_s(h)
            .initial_state(vec![0.0; n], v0.clone());
        simulate(&model, &p).unwrap().final_state.0
    };
    let err = |q: &[f64]| {
        let num: f64 = (0..n)
            .map(|i| (q[i] - exact[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        num / exact.rows(0, n).norm()
    };
    let (e1, e2) = (err(&run(2e-5)), err(&run(1e-5)));
    eprintln!("free response: relative error {e1:.3e} (h = 2e-5), {e2:.3e} (h = 1e-5)");
    assert!(e2 < 1e-4, "{e2}");
    assert!((e1 / e2 - 4.0).abs() < 0.4, "{}", e1 / e2);
}

/// Provenance: as above (H(0) the reference, round-off the tolerance), on a hub with 5,000
/// one-element spokes (30,006 freedoms) and a tilted wheel on the hub spinning up: the step
/// matrix's LU (sparse, in minimum-degree order) has no fill on a star, where the band LU it
/// replaced asked for 14.4 GB and aborted.
#[test]
fn a_star_of_5000_spokes_simulates_and_conserves_momentum() {
    let mut v: serde_json::Value =
        serde_json::from_str(&crate::structure_stars::star_json(5000, false, 0.0, 1)).unwrap();
    v["rotors"] = serde_json::json!([{"name": "wheel", "node": "hub", "axis": [0.0, 0.6, 0.8],
        "mass_kg": 6.0, "spin_inertia_kg_m2": 0.12, "transverse_inertia_kg_m2": 0.07,
        "spin_rad_s": 0.0}]);
    let model = StructureModel::from_json_str(&v.to_string()).unwrap();
    let params = SimulationParams::default()
        .duration_s(0.02)
        .step_s(1e-3)
        .profile("wheel", SpinProfile::parse("p", "ramp:0:300:0.01").unwrap());
    let drift = momentum_drift(&model, &params);
    eprintln!("5000-spoke star: relative angular momentum drift {drift:.3e}");
    assert!(drift < 1e-12, "{drift}");
}
