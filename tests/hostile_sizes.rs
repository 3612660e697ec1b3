//! Hostile sizes (issue 21, class 2): models inside the mesh limit whose parts, members or
//! freedoms would size an allocation or a loop beyond reason are refused before it, in the
//! user's terms; what the sparse factors made cheap is answered.

use std::time::Instant;

use gyrobeam_exact::{ExactModel, Factorisation, Frame};
use gyrobeam_structure::{examples, StructureError, StructureModel};

fn l_frame() -> serde_json::Value {
    serde_json::from_str(examples::l_frame()).unwrap()
}

/// The l-frame with its CMG copied `n` times onto the same node.
fn cmgs(n: usize) -> serde_json::Value {
    let mut v = l_frame();
    let c = v["cmgs"][0].clone();
    v["cmgs"] = (0..n)
        .map(|i| {
            let mut c = c.clone();
            c["name"] = format!("c{i}").into();
            c
        })
        .collect();
    v
}

/// 20,000 CMGs on one node (20,246 coordinates): each part's gyroscopic matrix spans every
/// coordinate, and the assembly asked for 3.2 GB before any check (the exact method's
/// dense arrays aborted on a 3.2 GB allocation). Refused when the model is read, naming
/// `cmgs` and the limit, in well under a second.
#[test]
fn twenty_thousand_cmgs_are_refused_when_read() {
    let text = cmgs(20_000).to_string();
    let t0 = Instant::now();
    let e = StructureModel::from_json_str(&text).unwrap_err();
    let s = e.to_string();
    assert!(
        s.starts_with("cmgs:") && s.contains("exceeds the limit of 20000000"),
        "{s}"
    );
    assert!(matches!(e, StructureError::Invalid { .. }), "{e:?}");
    eprintln!("refused in {:.3} s", t0.elapsed().as_secs_f64());
}

/// 2,400 CMGs on one node (2,406 joint freedoms: more than the dense factorisation takes,
/// `MAX_DENSE_ORDER`, which refused them before the node blocks): the exact method answers
/// with its node-block factorisation. The reference is a second model: with every CMG
/// alike, a gimbal motion $\sum_i \delta_i = 0$ leaves the node free of gimbal loads, so
/// it is an eigenvector at $\omega_g = \sqrt{k_g/(I_T + J_g)}$ with the node at rest
/// ($N - 1$ of them), and the common motion $\delta_i = \delta$ is that of one CMG with
/// every mass, inertia, stiffness and hence momentum $N$ times as large. The spectrum is
/// the union of that one-CMG model's (dense, 6 freedoms a node) and $\omega_g$ $(N-1)$-fold.
#[test]
fn the_exact_method_answers_2400_cmgs_on_one_node() {
    let n = 2_400;
    let model = StructureModel::from_json_str(&cmgs(n).to_string()).unwrap();
    let t0 = Instant::now();
    let many = ExactModel::new(&Frame::from_structure(&model).unwrap()).unwrap();
    assert_eq!(many.factorisation(), Factorisation::Sparse);
    let mut one = l_frame();
    let c = &mut one["cmgs"][0];
    let (it, jg, kg) = (
        c["transverse_inertia_kg_m2"].as_f64().unwrap(),
        c["gimbal_inertia_kg_m2"].as_f64().unwrap(),
        c["gimbal_stiffness_n_m_rad"].as_f64().unwrap(),
    );
    for key in [
        "mass_kg",
        "spin_inertia_kg_m2",
        "transverse_inertia_kg_m2",
        "gimbal_inertia_kg_m2",
        "gimbal_stiffness_n_m_rad",
    ] {
        c[key] = (c[key].as_f64().unwrap() * n as f64).into();
    }
    let one = StructureModel::from_json_str(&one.to_string()).unwrap();
    let one = ExactModel::new(&Frame::from_structure(&one).unwrap()).unwrap();
    assert_eq!(one.factorisation(), Factorisation::Dense);
    let wg = (kg / (it + jg)).sqrt();
    let reference = one.natural_frequencies(12).unwrap();
    let below = reference.iter().filter(|r| r.omega_rad_s < wg).count();
    assert!(
        below < 10,
        "the gimbal frequency lies inside the first 12 roots"
    );
    let modes = below + 3;
    let roots = many.natural_frequencies(modes).unwrap();
    eprintln!(
        "2,400 CMGs: {modes} roots in {:.2} s, the gimbal frequency {wg} rad/s {}-fold",
        t0.elapsed().as_secs_f64(),
        roots[below].multiplicity
    );
    for k in 0..modes {
        let expect = if k < below {
            reference[k].omega_rad_s
        } else {
            wg
        };
        let w = roots[k].omega_rad_s;
        assert!(
            ((w - expect) / expect).abs() < 1e-10,
            "root {}: {w} vs {expect}",
            k + 1
        );
    }
    assert_eq!(roots[below].multiplicity, n - 1);
}

/// A model whose members couple every node to every other (the complete graph of 400
/// nodes, 79,800 members, 2,400 coordinates: a dense factor of about $2.4^3/3\cdot10^9$
/// multiply-adds times the blocks' 216): refused when read, naming `beams`, before the
/// mesh is assembled (the complete graph of 700 nodes took 20.8 s and 2.6 GB to assemble
/// and factor symbolically before the same refusal; now 5.3 s, the parse of its 56 MB).
#[test]
fn a_densely_coupled_mesh_is_refused_before_assembly() {
    let n = 400;
    let nodes: Vec<String> = (0..n)
        .map(|i| {
            let a = i as f64 * 2.4;
            format!(
                r#"{{"name": "n{i}", "position_m": [{:?}, {:?}, {:?}]}}"#,
                a.cos() * (1.0 + 0.01 * i as f64),
                a.sin() * (1.0 + 0.01 * i as f64),
                0.05 * i as f64
            )
        })
        .collect();
    let mut beams = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            beams.push(format!(
                r#"{{"name": "b{i}_{j}", "from": "n{i}", "to": "n{j}", "mass_per_length_kg_m": 1.0, "ea_n": 1e7, "section_y": [1.0, 0.0, 0.0], "ei_y_n_m2": 1e3, "ei_z_n_m2": 1e3, "gj_n_m2": 1e3, "polar_inertia_per_length_kg_m": 0.01, "elements": 1}}"#
            ));
        }
    }
    let text = format!(
        r#"{{"nodes": [{}], "beams": [{}]}}"#,
        nodes.join(","),
        beams.join(",")
    );
    let e = StructureModel::from_json_str(&text)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("beams:") && e.contains("so densely"), "{e}");
}

/// The l-frame with its first beam copied `n` times between the same two nodes.
pub(crate) fn parallel(n: usize) -> serde_json::Value {
    let mut v = l_frame();
    let b = v["beams"][0].clone();
    let extra: Vec<serde_json::Value> = (0..n)
        .map(|i| {
            let mut b = b.clone();
            b["name"] = format!("p{i}").into();
            // One element each keeps the mesh (which the model file also describes) inside
            // the coordinate limit; the exact method does not read it.
            b["elements"] = 1.into();
            b
        })
        .collect();
    v["beams"].as_array_mut().unwrap().extend(extra);
    v
}

/// 1,001 identical members between the l-frame's bus and elbow (the dense factorisation
/// took 18.6 s for 10 modes: each member's pole blocks add coordinates near its clamped
/// frequencies): answered on node blocks, every member's poles at once. Reference, a
/// second model: a motion in which the members deform alike is that of one member with
/// every section property 1,001 times as large; one in which they differ with the ends at
/// rest is a clamped-clamped mode of the member, 1,000-fold, at the closed forms
/// $x^2\sqrt{EI/(mL^4)}$ ($x = 4.730\,040\,744\,862\,704$, $7.853\,204\,624\,095\,838$:
/// $\cos x\cosh x = 1$, Blevins table 8-1) for each bending plane. So the count below any
/// $\omega$ (away from a root) is the one-member model's plus 1,000 per clamped frequency
/// below it, checked at 400 frequencies and at $10^{-9}$ either side of each clamped one.
#[test]
fn the_exact_method_answers_1001_parallel_members() {
    let n = 1000;
    let t0 = Instant::now();
    let many = StructureModel::from_json_str(&parallel(n).to_string()).unwrap();
    let many = ExactModel::new(&Frame::from_structure(&many).unwrap()).unwrap();
    assert_eq!(many.factorisation(), Factorisation::Sparse);
    let mut one = l_frame();
    let b = &mut one["beams"][0];
    // arm1 runs from the bus at the origin to the elbow at x = 5 m.
    let (l, m, eiy, eiz): (f64, f64, f64, f64) = (
        5.0,
        b["mass_per_length_kg_m"].as_f64().unwrap(),
        b["ei_y_n_m2"].as_f64().unwrap(),
        b["ei_z_n_m2"].as_f64().unwrap(),
    );
    for key in [
        "mass_per_length_kg_m",
        "ea_n",
        "ei_y_n_m2",
        "ei_z_n_m2",
        "gj_n_m2",
        "polar_inertia_per_length_kg_m",
    ] {
        b[key] = (b[key].as_f64().unwrap() * (n + 1) as f64).into();
    }
    let one = StructureModel::from_json_str(&one.to_string()).unwrap();
    let one = ExactModel::new(&Frame::from_structure(&one).unwrap()).unwrap();
    let top = 200.0;
    let mut clamped = Vec::new();
    for x in [4.730_040_744_862_704f64, 7.853_204_624_095_838] {
        for ei in [eiy, eiz] {
            let w = x * x * (ei / (m * l.powi(4))).sqrt();
            if w < top {
                clamped.push(w);
            }
        }
    }
    assert_eq!(clamped.len(), 4, "{clamped:?}");
    let expect = |w: f64| one.evaluate(w).count + n * clamped.iter().filter(|&&c| c < w).count();
    let mut points: Vec<f64> = (1..=400).map(|i| top * i as f64 / 400.0).collect();
    for &c in &clamped {
        points.extend([c * (1.0 - 1e-9), c * (1.0 + 1e-9)]);
    }
    for w in points {
        assert_eq!(many.evaluate(w).count, expect(w), "at {w} rad/s");
    }
    let counted = t0.elapsed().as_secs_f64();
    // The listing up to two copies of the first clamped frequency: the one-member model's
    // roots below it, then that frequency 1,000-fold.
    let first = clamped.iter().copied().fold(f64::INFINITY, f64::min);
    let reference = one.natural_frequencies(40).unwrap();
    let below = reference.iter().filter(|r| r.omega_rad_s < first).count();
    let roots = many.natural_frequencies(below + 2).unwrap();
    for (k, r) in roots.iter().enumerate() {
        let w = if k < below {
            reference[k].omega_rad_s
        } else {
            first
        };
        assert!(
            (r.omega_rad_s - w).abs() <= 1e-10 * w.max(1e-300),
            "root {}: {} vs {w}",
            k + 1,
            r.omega_rad_s
        );
    }
    assert_eq!(roots[below].multiplicity, n);
    eprintln!(
        "1,001 parallel members: 408 counts in {counted:.2} s, {} roots in {:.2} s more",
        below + 2,
        t0.elapsed().as_secs_f64() - counted
    );
}
