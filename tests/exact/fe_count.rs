//! Random frames written as structure model files: the exact count against the
//! finite-element count in every clear gap below the first 20 modes, and the certificate
//! $N(\omega^-) = k - 1$, $N(\omega^+) = k$ at every reported root of the examples.

use gyrobeam_exact::{ExactModel, Frame};
use gyrobeam_structure::{examples, FeOptions, StructureAnalysis, StructureModel};
use proptest::prelude::*;

/// A random free or clamped frame of 3-4 nodes (a chain, closed into a loop with 4),
/// two rotors on random axes and spins, a CMG and an offset rigid body.
fn arb_model() -> impl Strategy<Value = String> {
    (
        3usize..5,
        prop::collection::vec(-2.0f64..2.0, 12),
        prop::collection::vec(0.5f64..2.0, 30),
        prop::collection::vec(-1.0f64..1.0, 9),
        prop::collection::vec(-400.0f64..400.0, 3),
        any::<bool>(),
    )
        .prop_map(|(nn, pos, p, axes, spins, clamped)| {
            let name = |i: usize| format!("n{i}");
            let nodes: Vec<String> = (0..nn)
                .map(|i| {
                    format!(
                        r#"{{"name": "{}", "position_m": [{}, {}, {}]}}"#,
                        name(i),
                        pos[3 * i],
                        pos[3 * i + 1],
                        pos[3 * i + 2] + 3.0 * i as f64
                    )
                })
                .collect();
            let mut pairs: Vec<(usize, usize)> = (1..nn).map(|i| (i - 1, i)).collect();
            if nn == 4 {
                pairs.push((3, 0));
            }
            let beams: Vec<String> = pairs
                .iter()
                .enumerate()
                .map(|(i, &(a, b))| {
                    let q = &p[5 * i..5 * i + 5];
                    format!(
                        r#"{{"name": "b{i}", "from": "{}", "to": "{}", "mass_per_length_kg_m": {},
                        "ea_n": {}, "section_y": [{}, 1.0, {}], "ei_y_n_m2": {}, "ei_z_n_m2": {},
                        "gj_n_m2": {}, "polar_inertia_per_length_kg_m": {}, "elements": 10}}"#,
                        name(a),
                        name(b),
                        5.0 * q[0],
                        2e6 * q[1],
                        q[2] - 1.2,
                        q[3] - 0.9,
                        1e4 * q[2],
                        1e4 * q[3],
                        8e3 * q[4],
                        0.02 * q[0]
                    )
                })
                .collect();
            let rotors: Vec<String> = (0..2)
                .map(|k| {
                    format!(
                        r#"{{"name": "r{k}", "node": "{}", "axis": [{}, {}, {}], "mass_kg": {},
                        "spin_inertia_kg_m2": {}, "transverse_inertia_kg_m2": {}, "spin_rad_s": {}}}"#,
                        name((k + 1) % nn),
                        axes[3 * k] + 0.05,
                        axes[3 * k + 1],
                        axes[3 * k + 2],
                        3.0 * p[20 + k],
                        0.2 * p[22 + k],
                        0.1 * p[24 + k],
                        spins[k]
                    )
                })
                .collect();
            let supports = if clamped {
                format!(
                    r#"[{{"node": "{}", "dofs": ["ux", "uy", "uz", "rx", "ry", "rz"]}}]"#,
                    name(0)
                )
            } else {
                "[]".to_string()
            };
            format!(
                r#"{{"nodes": [{}], "beams": [{}],
                "rigid_bodies": [{{"name": "body", "node": "{}", "mass_kg": {},
                  "inertia_kg_m2": [[6.0, 0.4, 0.0], [0.4, 5.0, 0.1], [0.0, 0.1, 7.0]],
                  "offset_m": [{}, {}, 0.2]}}],
                "rotors": [{}],
                "cmgs": [{{"name": "cmg", "node": "{}", "gimbal_axis": [0.0, 0.0, 1.0],
                  "spin_axis": [1.0, 0.0, 0.0], "mass_kg": 3.0, "spin_inertia_kg_m2": 0.08,
                  "transverse_inertia_kg_m2": 0.05, "gimbal_inertia_kg_m2": 0.02,
                  "gimbal_stiffness_n_m_rad": {}, "gimbal_damping_n_m_s_rad": 0.0,
                  "spin_rad_s": {}}}],
                "supports": {}}}"#,
                nodes.join(","),
                beams.join(","),
                name(nn - 1),
                40.0 * p[26],
                axes[6],
                axes[7],
                rotors.join(","),
                name(0),
                400.0 * p[27],
                spins[2],
                supports
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 8, ..ProptestConfig::default() })]
    #[test]
    fn exact_count_matches_the_finite_element_count_below_the_first_20_modes(text in arb_model()) {
        let model = StructureModel::from_json_str(&text).unwrap();
        let ex = ExactModel::new(&Frame::from_structure(&model).unwrap()).unwrap();
        let roots = ex.natural_frequencies(21).unwrap();
        let z0 = ex.zero_frequency_rule().listed_zeros;
        let fe = StructureAnalysis::new(&model, 21, &FeOptions::default().keep(90)).unwrap();
        let spins = model.file_spins_rad_s();
        prop_assert_eq!(fe.spectrum(&spins).zero_listed, z0);
        let mut probes = 0;
        let mut last = 0;
        for k in z0.max(1)..20 {
            let (a, b) = (roots[k - 1].omega_rad_s, roots[k].omega_rad_s);
            // A clear gap (5 %): ten elements per member put the FE frequencies within
            // ~1e-3 of the exact ones, so the count at the gap's centre must agree.
            if a > 0.0 && b > 1.05 * a {
                let w = (a * b).sqrt();
                let n = ex.evaluate(w).count;
                prop_assert_eq!(n, k, "exact count at {}", w);
                prop_assert!(n >= last);
                last = n;
                prop_assert_eq!(fe.reduced.count_below(&spins, w) + z0, n, "FE count at {}", w);
                probes += 1;
            }
        }
        prop_assert!(probes >= 3, "only {} clear gaps", probes);
    }
}

#[test]
fn the_count_steps_by_one_at_every_reported_root_of_every_example() {
    for name in examples::NAMES {
        let model = StructureModel::from_json_str(examples::example(name).unwrap()).unwrap();
        let ex = ExactModel::new(&Frame::from_structure(&model).unwrap()).unwrap();
        let roots = ex.natural_frequencies(20).unwrap();
        let mut k = 0;
        while k < roots.len() {
            let r = roots[k];
            let m = r.multiplicity.max(1);
            if r.omega_rad_s > 0.0 {
                // 1e-8 relative: far outside the count's rounding band (spectrum docs,
                // ~1e-11), far inside the closest pair of the examples (4e-3).
                let below = ex.evaluate(r.omega_rad_s * (1.0 - 1e-8)).count;
                let above = ex.evaluate(r.omega_rad_s * (1.0 + 1e-8)).count;
                assert_eq!((below, above), (k, k + m), "{name} root {}: {r:?}", k + 1);
                assert_eq!(r.counts, (k, k + m), "{name} root {}", k + 1);
            }
            k += m;
        }
    }
}
