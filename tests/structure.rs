//! General structures (gyrobeam-structure): model validation, assembly, spectra.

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
    assert_eq!(b.length_m, t.beam.length_m);
    assert_eq!(b.mass_per_length_kg_m, t.beam.mass_per_length_kg_m);
    // Rotor axis x: in-plane bending (deflection along x = local y) uses ei_y.
    assert_eq!(b.axes[1], [1.0, 0.0, 0.0]);
    assert_eq!(b.ei_y_n_m2, t.beam.ei_in_plane_n_m2);
    assert_eq!(b.ei_z_n_m2, t.beam.ei_out_of_plane_n_m2);
    assert_eq!(b.gj_n_m2, t.beam.gj_n_m2);
    assert_eq!(
        b.polar_inertia_per_length_kg_m,
        t.beam.polar_inertia_per_length_kg_m
    );
    let r = &m.rotors()[0];
    assert_eq!(r.node, m.node_index("tip").unwrap());
    assert_eq!(r.axis, [1.0, 0.0, 0.0]);
    assert_eq!(r.mass_kg, t.rotor.mass_kg);
    assert_eq!(r.spin_inertia_kg_m2, t.rotor.spin_inertia_kg_m2);
    assert_eq!(r.transverse_inertia_kg_m2, t.rotor.transverse_inertia_kg_m2);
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
    let b = t.beam;
    let r = t.rotor;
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
