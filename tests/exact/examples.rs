//! The model-file examples through the exact method: conversion, the thesis beam against
//! its three independent families, and every example against the finite elements.

use gyrobeam_exact::{ExactError, ExactModel, Frame};
use gyrobeam_structure::{examples, FeOptions, StructureAnalysis, StructureModel};

fn exact(name: &str) -> (StructureModel, ExactModel) {
    let model = StructureModel::from_json_str(examples::example(name).unwrap()).unwrap();
    let frame = Frame::from_structure(&model).unwrap();
    (model.clone(), ExactModel::new(&frame).unwrap())
}

#[test]
fn thesis_beam_example_equals_the_three_families_to_round_off() {
    let (model, mut ex) = exact("thesis-beam");
    let ea = model.beams()[0].ea_n;
    for spin in [0.0, 10.0, 3000.0] {
        ex.set_spin(0, spin).unwrap();
        let w: Vec<f64> = ex
            .below(150.0)
            .unwrap()
            .iter()
            .map(|r| r.omega_rad_s)
            .collect();
        let expect = super::thesis_union(spin, ea, 150.0);
        assert_eq!(w.len(), expect.len(), "spin {spin}");
        let err = w
            .iter()
            .zip(&expect)
            .map(|(a, b)| {
                if *b == 0.0 {
                    a.abs()
                } else {
                    ((a - b) / b).abs()
                }
            })
            .fold(0.0, f64::max);
        eprintln!(
            "thesis-beam example at {spin} rad/s: {} roots, max rel error {err:.1e}",
            w.len()
        );
        assert!(err < 1e-12, "spin {spin}: {err}");
    }
}

/// Max relative difference of the first `n` FE frequencies (every beam's `elements` times
/// `refine / 2`) from the exact ones; the zero-listed counts must agree.
fn fe_difference(name: &str, refine: usize, exact_w: &[f64], zero_listed: usize) -> f64 {
    let mut v: serde_json::Value = serde_json::from_str(examples::example(name).unwrap()).unwrap();
    for b in v["beams"].as_array_mut().unwrap() {
        let e = (b["elements"].as_u64().unwrap() as usize * refine / 2).max(1);
        b["elements"] = serde_json::json!(e);
    }
    let model = StructureModel::from_json_str(&v.to_string()).unwrap();
    // 150 frozen modes: the reduced gyroscopic problem's modal truncation error is then
    // below the discretisation error (with the default 60 it is ~1e-5 on the l-frame).
    let fe =
        StructureAnalysis::new(&model, exact_w.len(), &FeOptions::default().keep(150)).unwrap();
    let spectrum = fe.spectrum(&model.file_spins_rad_s());
    assert_eq!(
        spectrum.zero_listed, zero_listed,
        "{name}: zero-listed entries"
    );
    exact_w
        .iter()
        .zip(&spectrum.omega_rad_s)
        .map(|(w, f)| {
            if *w == 0.0 {
                f.abs()
            } else {
                ((f - w) / w).abs()
            }
        })
        .fold(0.0, f64::max)
}

#[test]
fn every_example_is_the_limit_of_its_finite_element_model() {
    for name in examples::NAMES {
        let (_, ex) = exact(name);
        let roots = ex.natural_frequencies(10).unwrap();
        let w: Vec<f64> = roots.iter().map(|r| r.omega_rad_s).collect();
        let z = ex.zero_frequency_rule().listed_zeros;
        let e1 = fe_difference(name, 1, &w, z);
        let e2 = fe_difference(name, 2, &w, z);
        let order = (e1 / e2).log2();
        eprintln!(
            "{name}: first 10 exact vs FE: max rel difference {e1:.1e} at half the example mesh, \
             {e2:.1e} at the example mesh (observed order {order:.2})"
        );
        // FE torsion/axial elements are linear (order 2), bending Hermite (order 4): the
        // difference must fall at least like h^1.8 towards the exact values.
        assert!(e1 < 1e-3, "{name}: {e1}");
        assert!(order > 1.8, "{name}: {e1} -> {e2}");
    }
}

#[test]
fn models_the_exact_method_cannot_take_are_refused_naming_the_field() {
    let damped = examples::l_frame().replace(
        "\"gimbal_damping_n_m_s_rad\": 0.0",
        "\"gimbal_damping_n_m_s_rad\": 2.0",
    );
    let model = StructureModel::from_json_str(&damped).unwrap();
    let err = Frame::from_structure(&model).unwrap_err();
    assert!(matches!(err, ExactError::Unsupported { .. }));
    assert!(
        err.to_string()
            .starts_with("cmgs[0].gimbal_damping_n_m_s_rad: "),
        "{err}"
    );
}

#[test]
fn continuation_gives_the_cold_search_result() {
    let (_, mut ex) = exact("l-frame");
    let mut prev = ex.natural_frequencies(20).unwrap();
    for w in [3.0, 6.0, 900.0] {
        for i in 0..ex.frame().rotors.len() {
            ex.set_spin(i, w).unwrap();
        }
        ex.set_cmg_spin(0, w).unwrap();
        let (cont, _) = ex.natural_frequencies_continued(20, &prev).unwrap();
        let cold = ex.natural_frequencies(20).unwrap();
        for (a, b) in cont.iter().zip(&cold) {
            assert_eq!(a.index, b.index);
            let err = if b.omega_rad_s == 0.0 {
                a.omega_rad_s
            } else {
                ((a.omega_rad_s - b.omega_rad_s) / b.omega_rad_s).abs()
            };
            assert!(err < 1e-13, "{w} rad/s: {a:?} vs {b:?}");
        }
        prev = cont;
    }
}
