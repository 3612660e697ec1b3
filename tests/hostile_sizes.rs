//! Hostile sizes (issue 21, class 2): models inside the mesh limit whose parts, members or
//! freedoms would size an allocation or a loop beyond reason are refused before it, in the
//! user's terms; what the sparse factors made cheap is answered.

use std::time::Instant;

use gyrobeam_exact::{ExactError, ExactModel, Frame};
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

/// 2,400 CMGs (2,646 coordinates, under the parts limit): more free joint freedoms than the
/// exact method's dense matrix takes (`MAX_DENSE_ORDER`); it refuses before allocating, as
/// an unsupported model (so that without `--method` the finite elements answer).
#[test]
fn the_exact_method_refuses_more_freedoms_than_its_dense_matrix_takes() {
    let model = StructureModel::from_json_str(&cmgs(2_400).to_string()).unwrap();
    let frame = Frame::from_structure(&model).unwrap();
    let e = ExactModel::new(&frame).unwrap_err();
    assert!(matches!(e, ExactError::Unsupported { .. }), "{e:?}");
    assert!(e.to_string().contains("exceed the 2000"), "{e}");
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
