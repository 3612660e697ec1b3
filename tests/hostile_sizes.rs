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
