//! The model type: validation, the model-file contract, the stiffness helpers (eq. 5.69-5.70).

use approx::assert_relative_eq;
use gyrobeam::campbell::natural_frequencies;
use gyrobeam::pde::{
    flexural_rigidity_for_frequency, torsional_stiffness_for_frequency, Beam, FreeFreeCoefficient,
    Model, PdeError, Rotor, FREE_FREE_BETA_L_1,
};

use crate::common::{bisect, rel};

#[test]
fn thesis_model_is_section_5_4() {
    // Values from the text after eq. (5.70).
    let m = Model::thesis();
    assert_relative_eq!(m.beam().mass_kg(), 150.0, max_relative = 1e-15);
    assert_relative_eq!(m.beam().ei_in_plane_n_m2, 11820.0);
    assert_relative_eq!(m.beam().gj_n_m2, 25000.0);
    assert_relative_eq!(m.rotor().spin_inertia_kg_m2, 0.2909);
    assert_eq!(Model::default(), m);
}

#[test]
fn json_round_trip_and_contract_keys() {
    let m = Model::thesis();
    let text = m.to_json_pretty();
    for key in [
        "beam",
        "length_m",
        "mass_per_length_kg_m",
        "ei_in_plane_n_m2",
        "ei_out_of_plane_n_m2",
        "gj_n_m2",
        "polar_inertia_per_length_kg_m",
        "rotor",
        "mass_kg",
        "spin_inertia_kg_m2",
        "transverse_inertia_kg_m2",
    ] {
        assert!(text.contains(&format!("\"{key}\"")), "missing {key}");
    }
    assert_eq!(Model::from_json_str(&text).unwrap(), m);
}

fn with_beam_field(field: &str, value: &str) -> String {
    let mut v: serde_json::Value = serde_json::from_str(&Model::thesis().to_json_pretty()).unwrap();
    v["beam"][field] = serde_json::from_str(value).unwrap();
    v.to_string()
}

#[test]
fn invalid_values_name_their_field() {
    let err = Model::from_json_str(&with_beam_field("gj_n_m2", "-1")).unwrap_err();
    assert_eq!(err.to_string(), "beam.gj_n_m2 must be > 0, got -1");
    let err = Model::from_json_str(&with_beam_field("length_m", "0")).unwrap_err();
    assert_eq!(err.to_string(), "beam.length_m must be > 0, got 0");
    let err = Model::from_json_str(&with_beam_field("length_m", "\"ten\"")).unwrap_err();
    assert_eq!(
        err.to_string(),
        "beam.length_m must be a number, got \"ten\""
    );
    let mut v: serde_json::Value = serde_json::from_str(&Model::thesis().to_json_pretty()).unwrap();
    v["rotor"]["mass_kg"] = serde_json::json!(-2.0);
    let err = Model::from_json_str(&v.to_string()).unwrap_err();
    assert_eq!(err.to_string(), "rotor.mass_kg must be >= 0, got -2");
    v["rotor"].as_object_mut().unwrap().remove("mass_kg");
    let err = Model::from_json_str(&v.to_string()).unwrap_err();
    assert_eq!(err.to_string(), "rotor.mass_kg is missing");
    v["rotor"]["mass_kgg"] = serde_json::json!(1.0);
    let err = Model::from_json_str(&v.to_string()).unwrap_err();
    assert!(matches!(err, PdeError::UnknownField { ref field, .. } if field == "rotor.mass_kgg"));
}

#[test]
fn non_finite_values_are_rejected_when_built_in_code() {
    let mut beam = *Model::thesis().beam();
    beam.ei_in_plane_n_m2 = f64::NAN;
    let err = Model::new(beam, Rotor::none()).unwrap_err();
    assert!(err
        .to_string()
        .starts_with("beam.ei_in_plane_n_m2 must be > 0"));
    beam.ei_in_plane_n_m2 = f64::INFINITY;
    assert!(Model::new(beam, Rotor::none()).is_err());
}

#[test]
fn malformed_json_reports_line_and_column() {
    let err = Model::from_json_str("{\n  \"beam\": {,\n}").unwrap_err();
    match err {
        PdeError::Json { line, column, .. } => assert_eq!((line, column), (2, 12)),
        other => panic!("{other:?}"),
    }
}

#[test]
fn free_free_constant_is_the_root_of_cos_cosh_equal_one() {
    // Independent: plain bisection on the textbook equation cos x cosh x = 1.
    let x = bisect(|x: f64| x.cos() * x.cosh() - 1.0, 4.5, 5.0);
    assert!(rel(x, FREE_FREE_BETA_L_1) < 1e-15, "{x}");
}

#[test]
fn stiffness_from_frequencies_eq_5_69() {
    // Thesis' coefficient reproduces its rounded EI = 11820 (eq. 5.70) to its 4 figures.
    let ei = flexural_rigidity_for_frequency(1.0, 10.0, 15.0, FreeFreeCoefficient::Thesis);
    assert!((ei - 11820.0).abs() < 5.0, "{ei}");
    assert_eq!(torsional_stiffness_for_frequency(5.0, 10.0, 2.5), 25000.0);
    // The exact coefficient gives a bare beam whose first bending and torsion frequencies,
    // found by the root finder (an independent route), are exactly the targets.
    let ei = flexural_rigidity_for_frequency(1.0, 10.0, 15.0, FreeFreeCoefficient::Exact);
    let beam = Beam {
        ei_in_plane_n_m2: ei,
        ei_out_of_plane_n_m2: ei,
        ..*Model::thesis().beam()
    };
    let bare = Model::new(beam, Rotor::none()).unwrap();
    let f = natural_frequencies(&bare, 0.0, 4).unwrap();
    // Mode 1: the 0 Hz rigid rotation; 2: first bending (1 Hz); 3: second bending
    // ((7.8532/4.7300)^2 = 2.756 Hz); 4: first torsion (5 Hz).
    assert!(rel(f[1].frequency_hz, 1.0) < 1e-13, "{:?}", f[1]);
    assert!(rel(f[3].frequency_hz, 5.0) < 1e-13, "{:?}", f[3]);
    // The thesis' beam (EI = 11820) therefore has f_B = sqrt(11820/ei) Hz, not 1 Hz.
    let thesis_fb = (11820.0_f64 / ei).sqrt();
    assert!((thesis_fb - 0.99956).abs() < 1e-5, "{thesis_fb}");
}
