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
