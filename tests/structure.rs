//! General structures (gyrobeam-structure): model validation, assembly, spectra.
// Reference tables and FE results are compared index by index.
#![allow(clippy::needless_range_loop)]

use gyrobeam_structure::{examples, StructureModel};

fn err(text: &str) -> String {
    StructureModel::from_json_str(text).unwrap_err().to_string()
}

fn edit(base: &str, from: &str, to: &str) -> String {
    assert!(base.contains(from), "{from} not in the example");
    base.replacen(from, to, 1)
}

#[test]
fn every_example_validates_and_round_trips() {
    for name in examples::NAMES {
        let text = examples::example(name).unwrap();
        let m = StructureModel::from_json_str(text).unwrap();
        let again = StructureModel::from_json_str(&m.to_json_pretty()).unwrap();
        assert_eq!(m, again, "{name}");
    }
    assert!(examples::example("nope").is_none());
}

#[test]
fn bad_input_names_the_field() {
    let l = examples::l_frame();
    assert_eq!(
        err(&edit(l, "\"from\": \"bus\"", "\"from\": \"nowhere\"")),
        "beams[0].from: unknown node \"nowhere\""
    );
    assert_eq!(
        err(&edit(l, "[0.0, 1.0, 0.0]", "[2.0, 0.0, 0.0]")),
        "beams[0].section_y: parallel to the beam axis"
    );
    assert_eq!(
        err(&edit(l, "[5.0, 4.0, 0.0]", "[5.0, 0.0, 0.0]")),
        "beams[1].to: zero length: nodes \"elbow\" and \"tip\" coincide"
    );
    assert_eq!(
        err(&edit(l, "\"ei_z_n_m2\": 2.0e4", "\"ei_z_n_m2\": -2.0e4")),
        "beams[0].ei_z_n_m2: must be > 0, got -20000"
    );
    assert_eq!(
        err(&edit(
            l,
            "\"axis\": [0.0, 0.0, 1.0]",
            "\"axis\": [0.0, 0.0, 0.0]"
        )),
        "rotors[0].axis: zero vector (an axis needs a direction)"
    );
    assert_eq!(
        err(&edit(l, "\"name\": \"wheel_tip\"", "\"name\": \"cmg_bus\"")),
        "cmgs[0].name: duplicate name \"cmg_bus\" (first used at rotors[1])"
    );
    assert_eq!(
        err(&edit(
            l,
            "\"spin_axis\": [1.0, 0.0, 0.0]",
            "\"spin_axis\": [1.0, 0.0, 0.5]"
        )),
        "cmgs[0].spin_axis: not normal to the gimbal axis (cosine 4.472e-1)"
    );
    assert_eq!(
        err(&edit(l, "\"elements\": 20", "\"elements\": \"many\"")),
        "beams[0].elements: must be a whole number from 1 to 10000000, got \"many\""
    );
    assert_eq!(
        err(&edit(l, "\"ea_n\": 7.0e7,", "")),
        "beams[0].ea_n: missing"
    );
    assert_eq!(
        err(&edit(l, "\"ea_n\": 7.0e7", "\"ea_nn\": 7.0e7")),
        "beams[0].ea_nn: not a known field (expected one of: name, from, to, mass_per_length_kg_m, ea_n, section_y, ei_y_n_m2, ei_z_n_m2, gj_n_m2, polar_inertia_per_length_kg_m, elements)"
    );
    // A node that no beam reaches: the structure is in two pieces.
    let lone = edit(
        l,
        "{\"name\": \"tip\", \"position_m\": [5.0, 4.0, 0.0]}",
        "{\"name\": \"tip\", \"position_m\": [5.0, 4.0, 0.0]}, {\"name\": \"stray\", \"position_m\": [9.0, 9.0, 9.0]}",
    );
    assert_eq!(
        err(&lone),
        "nodes[3]: node \"stray\" is not connected to node \"bus\" by beams (the structure is in several pieces)"
    );
    assert_eq!(
        err(&edit(l, "[80.0, 2.0, 0.0]", "[80.0, 3.0, 0.0]")),
        "rigid_bodies[0].inertia_kg_m2[0][1]: inertia tensor not symmetric (3 vs 2)"
    );
    assert!(err("{\"nodes\": [").starts_with("line 1 column 11"));
}

#[test]
fn non_unit_axes_are_normalised() {
    let t = examples::tripod();
    let m = StructureModel::from_json_str(t).unwrap();
    let a = m.rotors()[1].axis;
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!((a[0] - h).abs() < 1e-15 && (a[1] - h).abs() < 1e-15 && a[2] == 0.0);
}

#[test]
fn file_kind_is_detected() {
    use gyrobeam_structure::{detect_kind, ModelKind};
    let beam = gyrobeam_pde::Model::thesis().to_json_pretty();
    assert_eq!(detect_kind(&beam).unwrap(), ModelKind::Beam);
    assert_eq!(
        detect_kind(examples::thesis_beam()).unwrap(),
        ModelKind::Structure
    );
}

/// The `thesis-beam` example is the section 5.4 model of `gyrobeam_pde::Model::thesis()`.
#[test]
fn thesis_beam_example_is_the_thesis_model() {
    let t = gyrobeam_pde::Model::thesis();
    let m = StructureModel::from_json_str(examples::thesis_beam()).unwrap();
    let b = &m.beams()[0];
    assert_eq!(b.length_m, t.beam().length_m);
    assert_eq!(b.mass_per_length_kg_m, t.beam().mass_per_length_kg_m);
    // Rotor axis x: in-plane bending (deflection along x = local y) uses ei_y.
    assert_eq!(b.axes[1], [1.0, 0.0, 0.0]);
    assert_eq!(b.ei_y_n_m2, t.beam().ei_in_plane_n_m2);
    assert_eq!(b.ei_z_n_m2, t.beam().ei_out_of_plane_n_m2);
    assert_eq!(b.gj_n_m2, t.beam().gj_n_m2);
    assert_eq!(
        b.polar_inertia_per_length_kg_m,
        t.beam().polar_inertia_per_length_kg_m
    );
    let r = &m.rotors()[0];
    assert_eq!(r.node, m.node_index("tip").unwrap());
    assert_eq!(r.axis, [1.0, 0.0, 0.0]);
    assert_eq!(r.mass_kg, t.rotor().mass_kg);
    assert_eq!(r.spin_inertia_kg_m2, t.rotor().spin_inertia_kg_m2);
    assert_eq!(
        r.transverse_inertia_kg_m2,
        t.rotor().transverse_inertia_kg_m2
    );
}

mod reference {
    //! Closed-form references written for these tests (textbook frequency equations).
    use gyrobeam_campbell::zeroin;

    /// Roots of `f` on (0, hi], bracketed by a fine scan and polished by zeroin.
    pub fn roots(f: impl Fn(f64) -> f64, hi: f64, scan: usize) -> Vec<f64> {
        let mut out = Vec::new();
        let mut a = hi / scan as f64 * 1e-3;
        let mut fa = f(a);
        for i in 1..=scan {
            let b = hi * i as f64 / scan as f64;
            let fb = f(b);
            if fa.signum() != fb.signum() {
                let r = zeroin(&f, a, fa, b, fb, 1e-15, 200).unwrap();
                out.push(r.x);
            }
            a = b;
            fa = fb;
        }
        out
    }

    /// Free-free beam $EI w'''' = m\omega^2 w$ on $[0, L]$, free at 0, tip mass $M$ and
    /// rotary inertia $J$ at $L$. With $w = A(\cosh+\cos) + B(\sinh+\sin)$ (the free-end
    /// conditions $w''(0) = w'''(0) = 0$ taken) the tip conditions
    /// $EI w''(L) = J\omega^2 w'(L)$, $EI w'''(L) = -M\omega^2 w(L)$ (variational boundary
    /// terms) give a 2x2 determinant in $u = \beta L$, scaled by $e^{-2u}$. Returns the
    /// elastic circular frequencies [rad/s] below `w_max`.
    pub fn tip_mass_beam(l: f64, m: f64, ei: f64, mass: f64, j: f64, w_max: f64) -> Vec<f64> {
        let det = |u: f64| {
            let b = u / l;
            let (ch, sh, c, s) = (u.cosh(), u.sinh(), u.cos(), u.sin());
            let jb = j * b.powi(3) / m;
            let mb = mass * b / m;
            let a11 = (ch - c) - jb * (sh - s);
            let a12 = (sh - s) - jb * (ch + c);
            let a21 = (sh + s) + mb * (ch + c);
            let a22 = (ch - c) + mb * (sh + s);
            (a11 * a22 - a12 * a21) * (-2.0 * u).exp()
        };
        let u_max = (w_max * w_max * m / ei).sqrt().sqrt() * l;
        roots(det, u_max, 20_000)
            .into_iter()
            .map(|u| (u / l).powi(2) * (ei / m).sqrt())
            .collect()
    }

    /// Free-free rod $EA u'' + m\omega^2 u = 0$, $u'(0) = 0$, $EA u'(L) = M\omega^2 u(L)$:
    /// $\sin x + (M/mL) x\cos x = 0$ with $x = \omega L\sqrt{m/EA}$. Frequencies [rad/s].
    pub fn tip_mass_rod(l: f64, m: f64, ea: f64, mass: f64, w_max: f64) -> Vec<f64> {
        let r = mass / (m * l);
        let c = (ea / m).sqrt();
        let x_max = w_max * l / c;
        roots(|x| x.sin() + r * x * x.cos(), x_max, 20_000)
            .into_iter()
            .map(|x| x * c / l)
            .collect()
    }
}

use gyrobeam_structure::{FeOptions, StructureAnalysis};

fn analysis(text: &str, modes: usize) -> StructureAnalysis {
    let m = StructureModel::from_json_str(text).unwrap();
    StructureAnalysis::new(&m, modes, &FeOptions::default()).unwrap()
}

/// The union of the closed-form in-plane/torsion roots (gyrobeam_campbell on the thesis
/// model), the out-of-plane roots (tip mass 5.236 kg, tip inertia I_S about the rotor axis)
/// and the axial roots (tip mass) at spin 10 rad/s.
fn thesis_union(spin: f64, n: usize, ea: f64) -> Vec<f64> {
    let t = gyrobeam_pde::Model::thesis();
    let b = t.beam();
    let r = t.rotor();
    let mut all: Vec<f64> = gyrobeam_campbell::natural_frequencies(&t, spin, n)
        .unwrap()
        .iter()
        .map(|f| f.omega_rad_s)
        .collect();
    let top = all[n - 1] * 1.5;
    all.extend(reference::tip_mass_beam(
        b.length_m,
        b.mass_per_length_kg_m,
        b.ei_out_of_plane_n_m2,
        r.mass_kg,
        r.spin_inertia_kg_m2,
        top,
    ));
    all.extend(reference::tip_mass_rod(
        b.length_m,
        b.mass_per_length_kg_m,
        ea,
        r.mass_kg,
        top,
    ));
    all.sort_by(f64::total_cmp);
    all.truncate(n);
    all
}

#[test]
fn thesis_beam_equals_the_union_of_closed_forms() {
    let a = analysis(examples::thesis_beam(), 20);
    let s = a.spectrum(&[10.0]);
    let want = thesis_union(10.0, 20, 1.5e6);
    for k in 0..20 {
        let got = s.omega_rad_s[k];
        let rel = (got - want[k]).abs() / want[k];
        println!("{k:>3} fe {got:.9} ref {:.9} rel {rel:.2e}", want[k]);
    }
    for k in 0..20 {
        let rel = (s.omega_rad_s[k] - want[k]).abs() / want[k];
        assert!(
            rel < 1e-3,
            "mode {}: {} vs {}",
            k + 1,
            s.omega_rad_s[k],
            want[k]
        );
    }
}

/// The same union at high spin: the gyroscopic coupling is strong (mode 1 far above its
/// rigid value) and the FE model must still agree root for root.
#[test]
fn thesis_beam_union_holds_at_high_spin() {
    let a = analysis(examples::thesis_beam(), 20);
    for spin in [1000.0, 1e6] {
        let s = a.spectrum(&[spin]);
        let want = thesis_union(spin, 20, 1.5e6);
        for k in 0..20 {
            let rel = (s.omega_rad_s[k] - want[k]).abs() / want[k];
            println!(
                "spin {spin} mode {} fe {} ref {} rel {rel:.2e}",
                k + 1,
                s.omega_rad_s[k],
                want[k]
            );
            assert!(
                rel < 1e-3,
                "spin {spin} mode {}: {} vs {}",
                k + 1,
                s.omega_rad_s[k],
                want[k]
            );
        }
    }
}

fn with_elements(text: &str, factor: usize) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(i) = rest.find("\"elements\": ") {
        let start = i + "\"elements\": ".len();
        out.push_str(&rest[..start]);
        let end = rest[start..].find(|c: char| !c.is_ascii_digit()).unwrap() + start;
        let n: usize = rest[start..end].parse().unwrap();
        out.push_str(&(n * factor).to_string());
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

/// Convergence of the thesis beam against the closed-form union at spin 10 rad/s: errors
/// at 25, 50, 100 elements; the observed order log2(e(h)/e(h/2)) is about 4 for the
/// out-of-plane (pure Hermite bending) family and 2 for the axial (linear elements) family.
#[test]
fn thesis_beam_converges_at_the_element_orders() {
    let t = gyrobeam_pde::Model::thesis();
    let (b, r) = (t.beam(), t.rotor());
    let base = examples::thesis_beam().replace("\"elements\": 200", "\"elements\": 25");
    let spin = 10.0;
    let out_of_plane = reference::tip_mass_beam(
        b.length_m,
        b.mass_per_length_kg_m,
        b.ei_out_of_plane_n_m2,
        r.mass_kg,
        r.spin_inertia_kg_m2,
        300.0,
    );
    let axial =
        reference::tip_mass_rod(b.length_m, b.mass_per_length_kg_m, 1.5e6, r.mass_kg, 300.0);
    let in_plane: Vec<f64> = gyrobeam_campbell::natural_frequencies(&t, spin, 12)
        .unwrap()
        .iter()
        .map(|f| f.omega_rad_s)
        .collect();
    let mut errors: Vec<Vec<(char, f64)>> = Vec::new();
    for factor in [1, 2, 4] {
        let a = analysis(&with_elements(&base, factor), 20);
        let s = a.spectrum(&[spin]);
        // Match every reference root to the nearest FE root.
        let nearest = |w: f64| {
            s.omega_rad_s
                .iter()
                .map(|f| (f - w).abs() / w)
                .fold(f64::INFINITY, f64::min)
        };
        let mut e = Vec::new();
        for &w in out_of_plane.iter().take(5) {
            e.push(('b', nearest(w)));
        }
        for &w in axial.iter().take(2) {
            e.push(('a', nearest(w)));
        }
        for &w in in_plane.iter().skip(1).take(8) {
            e.push(('t', nearest(w)));
        }
        errors.push(e);
    }
    for i in 0..errors[0].len() {
        let (kind, e1) = errors[0][i];
        let (e2, e3) = (errors[1][i].1, errors[2][i].1);
        let p1 = (e1 / e2).log2();
        let p2 = (e2 / e3).log2();
        println!("{kind} errors {e1:.3e} {e2:.3e} {e3:.3e} orders {p1:.2} {p2:.2}");
        assert!(e3 < e2 && e2 < e1, "{kind} #{i} does not converge");
        match kind {
            'b' => assert!((3.6..4.4).contains(&p2), "bending order {p2}"),
            'a' => assert!((1.8..2.2).contains(&p2), "axial order {p2}"),
            _ => assert!(p2 > 1.8, "in-plane/torsion order {p2}"),
        }
    }
}

fn gyrostat(spin: f64, extra: &str) -> String {
    serde_json::json!({
        "nodes": [{"name": "body", "position_m": [1.0, 2.0, 3.0]}],
        "rigid_bodies": [{"name": "hub", "node": "body", "mass_kg": 100.0,
            "inertia_kg_m2": [[30.0, 0.0, 0.0], [0.0, 40.0, 0.0], [0.0, 0.0, 55.0]]}],
        "rotors": [{"name": "wheel", "node": "body", "axis": [1.0, 0.0, 0.0], "mass_kg": 5.0,
            "spin_inertia_kg_m2": 0.3, "transverse_inertia_kg_m2": 0.2, "spin_rad_s": spin}]
    })
    .to_string()
    .replace("]}]}", &format!("]}}]{extra}}}"))
}

/// Rigid gyrostat (one node, no beams): nutation $h/\sqrt{I_a I_b}$ with $h = I_S\Omega$
/// and $I_a$, $I_b$ the system inertias about the two axes normal to the wheel (hub plus
/// the wheel's transverse inertia). At zero spin the branch is listed once at 0 Hz.
#[test]
fn rigid_gyrostat_nutation_is_the_closed_form() {
    for spin in [1e-9, 1.0, 1e3, 1e6] {
        let a = analysis(&gyrostat(spin, ""), 1);
        let s = a.spectrum(&[spin]);
        assert_eq!(s.omega_rad_s.len(), 1);
        let want = 0.3 * spin / ((40.0 + 0.2) * (55.0 + 0.2f64)).sqrt();
        let rel = (s.omega_rad_s[0] - want).abs() / want;
        assert!(
            rel < 1e-12,
            "spin {spin}: {} vs {want} ({rel:e})",
            s.omega_rad_s[0]
        );
    }
    let s = analysis(&gyrostat(0.0, ""), 1).spectrum(&[0.0]);
    assert_eq!(s.omega_rad_s, vec![0.0]);
}

/// At tiny spin the thesis beam's mode 1 is the rigid nutation of the whole beam,
/// `Model::rigid_nutation_rad_s` (closed-form rigid inertias; elastic corrections are
/// $O(\omega^2/\omega_1^2) \sim 10^{-26}$), though the state matrix's norm is $10^{3}$.
#[test]
fn tiny_spin_nutation_is_resolved_and_no_spurious_roots_appear() {
    let t = gyrobeam_pde::Model::thesis();
    let a = analysis(examples::thesis_beam(), 20);
    let s = a.spectrum(&[1e-9]);
    let want = t.rigid_nutation_rad_s(1e-9);
    let rel = (s.omega_rad_s[0] - want).abs() / want;
    assert!(rel < 1e-9, "{} vs {want}", s.omega_rad_s[0]);
    // The second listed root is the first elastic one: nothing spurious in between.
    assert!(s.omega_rad_s[1] > 5.9, "{}", s.omega_rad_s[1]);
    let zero = a.spectrum(&[0.0]);
    assert_eq!(zero.zero_listed, 1);
    assert_eq!(zero.omega_rad_s[0], 0.0);
    assert!(zero.omega_rad_s[1] > 5.9);
    // Listed count n + rank(G_RR)/2 at every speed.
    assert_eq!(s.omega_rad_s.len(), a.frozen.count() + 1);
    assert_eq!(a.spectrum(&[1e6]).omega_rad_s.len(), a.frozen.count() + 1);
}

/// The thesis beam with a tip cage (1 kg, inertia `cage`) carrying either a CMG (gimbal y,
/// spin x, servo `kg`) or a plain rotor.
fn tip_cmg_or_rotor(cmg: Option<f64>, cage: [f64; 3]) -> String {
    let mut v: serde_json::Value = serde_json::from_str(
        &examples::thesis_beam().replace("\"elements\": 200", "\"elements\": 20"),
    )
    .unwrap();
    v["rigid_bodies"] = serde_json::json!([{"name": "cage", "node": "tip", "mass_kg": 1.0,
        "inertia_kg_m2": [[cage[0], 0.0, 0.0], [0.0, cage[1], 0.0], [0.0, 0.0, cage[2]]]}]);
    if let Some(kg) = cmg {
        v.as_object_mut().unwrap().remove("rotors");
        v["cmgs"] = serde_json::json!([{"name": "cmg", "node": "tip", "gimbal_axis": [0.0, 1.0, 0.0],
            "spin_axis": [1.0, 0.0, 0.0], "mass_kg": 5.236, "spin_inertia_kg_m2": 0.2909,
            "transverse_inertia_kg_m2": 0.5818, "gimbal_inertia_kg_m2": 0.03,
            "gimbal_stiffness_n_m_rad": kg, "spin_rad_s": 0.0}]);
    }
    v.to_string()
}

/// Locked-gimbal limit: a CMG with servo stiffness $k_g \to \infty$ is its rotor plus the
/// gimbal frame's rigid inertia $J_g g g^T$ (module docs of the assembly). The difference
/// falls as $1/k_g$ (the gimbal mode at $\sqrt{k_g/(I_T + J_g)}$ leaves the band).
#[test]
fn locked_gimbal_is_a_rotor_plus_the_frame_inertia() {
    // Every frozen mode kept (dense path): the comparison is FE model against FE model,
    // free of truncation.
    let all = |text: &str| {
        let m = StructureModel::from_json_str(text).unwrap();
        StructureAnalysis::new(&m, 12, &FeOptions::default().keep(100_000)).unwrap()
    };
    let rotor = all(&tip_cmg_or_rotor(None, [0.05, 0.05 + 0.03, 0.05]));
    let mut worst = Vec::new();
    for kg in [1e6, 1e7, 1e8] {
        let cmg = all(&tip_cmg_or_rotor(Some(kg), [0.05, 0.05, 0.05]));
        for spin in [10.0, 1000.0] {
            let a = rotor.spectrum(&[spin]);
            let b = cmg.spectrum(&[spin]);
            let d = (0..12)
                .map(|k| ((a.omega_rad_s[k] - b.omega_rad_s[k]) / a.omega_rad_s[k]).abs())
                .fold(0.0, f64::max);
            println!("k_g {kg:e} spin {spin}: max relative difference {d:.3e}");
            worst.push(d);
        }
    }
    // Each decade of k_g divides the difference by ten (first order in 1/k_g); far
    // stiffer servos only add rounding (eps k_g / J in the eigenvalues).
    for (d, e) in [
        (worst[0], worst[2]),
        (worst[2], worst[4]),
        (worst[1], worst[3]),
        (worst[3], worst[5]),
    ] {
        assert!(
            (8.0..12.5).contains(&(d / e)),
            "difference should fall as 1/k_g: {worst:?}"
        );
    }
}

/// Free gimbal ($k_g = 0$) on a rigid body of principal inertias (A, B, C), spin axis
/// $s_0 = x$, gimbal $g = z$ ($c = g\times s_0 = y$). From the mass and gyroscopic blocks
/// of the assembly docs: $C\,\omega_z' = 0$, and with $\nu = \omega_z + \delta'$,
/// $(B + I_T)\omega_y' = -h\nu$, $(I_T + J_g)\nu' = h\omega_y$, so the one nonzero frequency is
/// $h/\sqrt{(B + I_T)(I_T + J_g)}$; the gimbal angle is a rigid coordinate (at zero spin
/// $\lfloor 4/2\rfloor = 2$ entries at 0 Hz).
#[test]
fn free_gimbal_rigid_body_matches_its_closed_form() {
    let text = |spin: f64| {
        serde_json::json!({
            "nodes": [{"name": "body", "position_m": [0.0, 0.0, 0.0]}],
            "rigid_bodies": [{"name": "hub", "node": "body", "mass_kg": 100.0,
                "inertia_kg_m2": [[30.0, 0.0, 0.0], [0.0, 40.0, 0.0], [0.0, 0.0, 55.0]]}],
            "cmgs": [{"name": "cmg", "node": "body", "gimbal_axis": [0.0, 0.0, 1.0], "spin_axis": [1.0, 0.0, 0.0],
                "mass_kg": 5.0, "spin_inertia_kg_m2": 0.3, "transverse_inertia_kg_m2": 0.2,
                "gimbal_inertia_kg_m2": 0.05, "gimbal_stiffness_n_m_rad": 0.0, "spin_rad_s": spin}]
        })
        .to_string()
    };
    for spin in [1e-6, 10.0, 3000.0] {
        let a = analysis(&text(spin), 1);
        assert_eq!(a.rigid.count(), 7);
        let s = a.spectrum(&[spin]);
        assert_eq!(s.omega_rad_s.len(), 1);
        let want = 0.3 * spin / ((40.0 + 0.2) * (0.2 + 0.05f64)).sqrt();
        let rel = (s.omega_rad_s[0] - want).abs() / want;
        assert!(rel < 1e-12, "spin {spin}: {} vs {want}", s.omega_rad_s[0]);
    }
    let s = analysis(&text(0.0), 1).spectrum(&[0.0]);
    assert_eq!(s.omega_rad_s, vec![0.0, 0.0]);
}

/// Every example converges under mesh refinement (elements x1, x2, x4): the first ten
/// frequencies at the file spins approach a limit at an observed order of at least 2 (the
/// linear axial/torsion elements; Hermite bending converges at 4), and the inertia count
/// below a fixed frequency between coarse modes never falls with refinement (modes only
/// arrive from above).
#[test]
fn every_example_converges_under_refinement() {
    for name in ["l-frame", "tripod", "cantilever-rotor"] {
        let base = examples::example(name).unwrap();
        let m = StructureModel::from_json_str(base).unwrap();
        let spins = m.file_spins_rad_s();
        let mut f = Vec::new();
        let mut counts = Vec::new();
        let mut probe = 0.0;
        for factor in [1, 2, 4] {
            let a = analysis(&with_elements(base, factor), 10);
            let s = a.spectrum(&spins);
            if factor == 1 {
                probe = 0.5 * (s.omega_rad_s[8] + s.omega_rad_s[9]);
            }
            counts.push(a.reduced.count_below(&spins, probe));
            f.push(s.omega_rad_s[..10].to_vec());
        }
        for k in 0..10 {
            let (d1, d2) = ((f[0][k] - f[1][k]).abs(), (f[1][k] - f[2][k]).abs());
            let order = (d1 / d2).log2();
            println!(
                "{name} mode {}: {:.9} {:.9} {:.9} rad/s, order {order:.2}",
                k + 1,
                f[0][k],
                f[1][k],
                f[2][k]
            );
            if d1 > 1e-10 * f[0][k] {
                assert!(order > 1.8, "{name} mode {}: order {order}", k + 1);
            }
        }
        assert!(
            counts[1] >= counts[0] && counts[2] >= counts[1],
            "{name}: counts {counts:?}"
        );
    }
}

/// `gyrobeam matrices`: the Matrix Market files hold the assembled matrices entry for
/// entry (symmetric lower triangle for M and K, general for G per unit speed), and
/// dofs.csv has one row per matrix row.
#[test]
fn matrices_export_round_trips_entry_for_entry() {
    use gyrobeam_structure::AssembledSystem;
    let m = StructureModel::from_json_str(examples::l_frame()).unwrap();
    let sys = AssembledSystem::new(&m);
    let files: std::collections::HashMap<String, String> =
        gyrobeam_structure::export_files(&m, &sys)
            .into_iter()
            .collect();
    let read = |text: &str| {
        let mut lines = text.lines();
        let header = lines.next().unwrap().to_string();
        let size: Vec<usize> = lines
            .next()
            .unwrap()
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect();
        let mut e = Vec::new();
        for l in lines {
            let f: Vec<&str> = l.split_whitespace().collect();
            e.push((
                f[0].parse::<usize>().unwrap() - 1,
                f[1].parse::<usize>().unwrap() - 1,
                f[2].parse::<f64>().unwrap(),
            ));
        }
        assert_eq!(size[2], e.len());
        (header, size[0], e)
    };
    for (name, a, symmetric) in [
        ("M.mtx", &sys.mass, true),
        ("K.mtx", &sys.stiffness, true),
        ("G_wheel_tip.mtx", &sys.gyroscopic[1], false),
    ] {
        let (header, n, entries) = read(&files[name]);
        assert!(header.ends_with(if symmetric { "symmetric" } else { "general" }));
        assert_eq!(n, sys.dim());
        let mut seen = 0;
        for (r, c, v) in entries {
            // Shortest round-trip formatting: the parsed value is the stored one.
            assert_eq!(v, a.get(r, c), "{name} ({r}, {c})");
            seen += if symmetric && r != c { 2 } else { 1 };
        }
        let nonzero = a.triplets().filter(|t| t.2 != 0.0).count();
        assert_eq!(seen, nonzero, "{name}");
    }
    let dofs = &files["dofs.csv"];
    assert_eq!(dofs.lines().count(), sys.dim() + 1);
    assert!(dofs.starts_with("node,dof,x_m,y_m,z_m\n"));
}

/// The l-frame example without its CMG at `elements` per member, both wheels at `spin`.
fn l_frame_at(elements: usize, spin: f64) -> StructureModel {
    let m = StructureModel::from_json_str(examples::example("l-frame").unwrap()).unwrap();
    let mut spec = m.spec().clone();
    spec.cmgs.clear();
    for b in &mut spec.beams {
        b.elements = elements;
    }
    for r in &mut spec.rotors {
        r.spin_rad_s = spin;
    }
    StructureModel::new(spec).unwrap()
}

/// Largest relative difference per listed mode between the finite elements at `elements`
/// per member and the exact dynamic-stiffness method (gyrobeam-exact, mesh-free: the
/// reference) over `spins`, first `modes` frequencies (0 Hz entries compared absolutely).
fn l_frame_fe_against_exact(elements: usize, spins: &[f64], modes: usize) -> Vec<f64> {
    let fe =
        StructureAnalysis::new(&l_frame_at(elements, 0.0), modes, &FeOptions::default()).unwrap();
    let mut worst = vec![0.0f64; modes];
    for &w in spins {
        let f = fe.spectrum(&[w, w]).omega_rad_s;
        let frame = gyrobeam_exact::Frame::from_structure(&l_frame_at(elements, w)).unwrap();
        let exact = gyrobeam_exact::ExactModel::new(&frame)
            .unwrap()
            .natural_frequencies(modes)
            .unwrap();
        for k in 0..modes {
            let e = exact[k].omega_rad_s;
            let d = if e > 0.0 {
                (f[k] - e).abs() / e
            } else {
                f[k].abs()
            };
            worst[k] = worst[k].max(d);
        }
    }
    println!("{elements} elements per member: {worst:?}");
    worst
}

/// The l-frame (no CMG) at 750 elements per member, 9,006 dof, where the Lanczos shift
/// must be placed below the wanted eigenvalues and the Rayleigh quotients summed with
/// compensated products: against the exact method at 0, 1500 and 3000 rad/s. Bounds from
/// the measured differences (101 speeds 0..3000 rad/s, `gyrobeam campbell --method fe`
/// against `--method exact`): at most 1.0e-7, the discretisation error of mode 20 (a
/// torsion mode of linear elements, order 2: 9.4e-7 at 250 elements per member, 1.0e-7 at
/// 750), and at most 7.4e-10 on the first ten listed frequencies (bending-dominated,
/// order 4: at rounding). The former fixed shift gave up to 3.1e-5 here, the placed shift with plain
/// (uncompensated) Rayleigh quotients 9.2e-7.
#[test]
fn l_frame_9006_dof_matches_the_exact_method() {
    let worst = l_frame_fe_against_exact(750, &[0.0, 1500.0, 3000.0], 20);
    assert!(worst.iter().all(|&d| d < 3e-7), "{worst:?}");
    assert!(worst[..10].iter().all(|&d| d < 1e-9), "{worst:?}");
}

/// The same at 2500 elements per member, 30,006 dof (the benchmark size; a few seconds in
/// release). Run it with
/// `cargo test --release --test lib structure::l_frame_30006_dof_matches_the_exact_method -- --ignored`.
/// Measured over 101 speeds 0..3000 rad/s: at most 1.2e-8 (mode 20, torsion, order 2:
/// (750/2500)^2 of the 1.0e-7 at 750), at most 3.2e-9 on the first ten listed frequencies
/// (the Lanczos vectors' accuracy through the Rayleigh quotients); the former fixed shift
/// gave up to 3.8e-4 in 110 s, the placed shift with plain Rayleigh quotients 2.7e-5.
#[test]
#[ignore = "30,006 dof: run in release with --ignored"]
fn l_frame_30006_dof_matches_the_exact_method() {
    let spins: Vec<f64> = (0..=10).map(|i| 300.0 * i as f64).collect();
    let worst = l_frame_fe_against_exact(2500, &spins, 20);
    assert!(worst.iter().all(|&d| d < 3e-8), "{worst:?}");
    assert!(worst[..10].iter().all(|&d| d < 1e-8), "{worst:?}");
}
