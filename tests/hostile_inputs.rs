//! Hostile inputs, round 2 (issue 21, classes 4 and 5): `simulate` speed profiles (the
//! header rule, the file-speed limit), the beam's spin limit in the library (Python's
//! `Model.statespace` goes through it), imported matrices with model-file nodes and beams
//! around them, lines of sight on imported nodes, axis vectors of any magnitude and
//! positions far from the origin.

use std::path::PathBuf;

use gyrobeam_structure::{
    campbell, examples, export_structure_files, simulate, FeOptions, SimulationParams, SpinProfile,
    SpinSelection, StructureAnalysis, StructureError, StructureModel,
};

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gyrobeam-inputs-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn l_frame() -> serde_json::Value {
    serde_json::from_str(examples::l_frame()).unwrap()
}

fn model(v: &serde_json::Value) -> Result<StructureModel, StructureError> {
    StructureModel::from_json_str(&v.to_string())
}

/// The refusal's text of `SpinProfile::parse("--profile", "csv:FILE")` for `body`, or the
/// points read.
fn csv(d: &std::path::Path, name: &str, body: &str) -> Result<Vec<(f64, f64)>, String> {
    let p = d.join(name);
    std::fs::write(&p, body).unwrap();
    match SpinProfile::parse("--profile", &format!("csv:{}", p.display())) {
        Ok(prof) => Ok([0.0, 1.0, 2.0].map(|t| (t, prof.at(t))).to_vec()),
        Err(e) => Err(e.to_string()),
    }
}

/// A first line was dropped as a header whenever it did not parse (`0,1e6x`: the profile
/// silently started at the second point). Now a header is a line of names only.
#[test]
fn a_profile_header_is_a_line_of_names() {
    let d = dir("header");
    // Header of names: the table is the two points after it (linear between, held after).
    let ok = csv(&d, "h.csv", "t_s,spin_rad_s\n0,0\n1,200\n").unwrap();
    assert_eq!(ok, vec![(0.0, 0.0), (1.0, 200.0), (2.0, 200.0)]);
    // Blank lines before the header are skipped, and the header is still the first line.
    let ok = csv(&d, "b.csv", "\n time , speed \n0,10\n").unwrap();
    assert_eq!(ok[0], (0.0, 10.0));
    for (name, body, line) in [
        ("typo.csv", "0,1e6x\n1,0\n", "line 1"),
        ("semi.csv", "0;5\n1,0\n", "line 1"),
        ("nan.csv", "nan,1\n1,0\n", "line 1"),
        ("inf.csv", "t_s,spin_rad_s\n0,inf\n", "line 2"),
        ("late.csv", "t_s,w\n0,1\ntime,w\n", "line 3"),
        ("order.csv", "0,1\n2,1\n2,3\n", "line 3"),
        ("three.csv", "0,1,2\n", "line 1"),
    ] {
        let e = csv(&d, name, body).unwrap_err();
        assert!(
            e.starts_with("--profile: ") && e.contains(&format!("{name} {line}")),
            "{name}: {e}"
        );
    }
    let e = csv(&d, "empty.csv", "t_s,spin_rad_s\n\n").unwrap_err();
    assert!(e.contains("no data lines"), "{e}");
    std::fs::remove_dir_all(&d).unwrap();
}

fn short_run() -> SimulationParams {
    SimulationParams::default().duration_s(0.004).step_s(0.002)
}

/// A file speed above its rotor's limit was refused, a profile to the same speed ran (to
/// angular momenta of 1e81 on the l-frame). Provenance of the limit: the model's own
/// `spin_limit_rad_s`, the one the file-speed check uses; both sides of it are probed.
#[test]
fn profiles_obey_the_file_speed_limit() {
    let l = model(&l_frame()).unwrap();
    let limit = l.spin_limit_rad_s(1); // wheel_tip
    assert!(limit.is_finite() && limit > 1e12, "{limit}");
    let mut v = l_frame();
    v["rotors"][1]["spin_rad_s"] = (2.0 * limit).into();
    let e = model(&v).unwrap_err().to_string();
    assert!(e.starts_with("rotors[1].spin_rad_s: "), "{e}");

    let d = dir("limit");
    let too_fast = format!("{:e}", 2.0 * limit);
    std::fs::write(d.join("p.csv"), format!("t_s,w\n0,0\n0.001,{too_fast}\n")).unwrap();
    let file = format!("csv:{}", d.join("p.csv").display());
    for (spec, place) in [
        (format!("step:0:{too_fast}:0.001"), "TO".to_string()),
        (format!("ramp:{too_fast}:0:1"), "FROM".to_string()),
        (format!("sine:{too_fast}:1:1"), "|MEAN| + |AMP|".to_string()),
        (file, format!("{} line 3", d.join("p.csv").display())),
    ] {
        let p = SpinProfile::parse("--profile", &spec).unwrap();
        let e = simulate(&l, &short_run().profile("wheel_tip", p)).unwrap_err();
        let text = e.to_string();
        assert!(
            text.starts_with(&format!("profile: wheel_tip: {place}: "))
                && text.contains("exceeds the limit"),
            "{spec}: {text}"
        );
    }
    // Just inside the limit the profile runs, finite, and reaches its speed.
    let inside = format!("{:e}", 0.99 * limit);
    let p = SpinProfile::parse("--profile", &format!("step:0:{inside}:0.001")).unwrap();
    let sim = simulate(&l, &short_run().profile("wheel_tip", p)).unwrap();
    let w = &sim
        .spin_rad_s
        .iter()
        .find(|s| s.0 == "wheel_tip")
        .unwrap()
        .1;
    assert_eq!(*w.last().unwrap(), 0.99 * limit);
    assert!(sim
        .angular_momentum_kg_m2_s
        .iter()
        .all(|h| h.iter().all(|x| x.is_finite())));
    // A table built in code is checked too (no panic on an empty or unordered one).
    for bad in [vec![], vec![(1.0, 0.0), (1.0, 2.0)]] {
        let prof = SpinProfile::Table(bad);
        let e = simulate(&l, &short_run().profile("wheel_tip", prof)).unwrap_err();
        assert!(e.to_string().starts_with("profile: wheel_tip: "), "{e}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// Python's `Model.statespace` built the beam's system without the command line's spin
/// check. The check is now in `thesis_beam_system` itself. Provenance of the limit: the
/// thesis beam's momentum scale min(L sqrt(EI m), sqrt(GJ I_P)) = min(10 sqrt(11820 x 15),
/// sqrt(25000 x 2.5)) = 250 kg m^2/s, times 1e4, over I_S = 0.2909 kg m^2.
#[test]
fn the_beam_spin_limit_is_the_library_s() {
    let thesis = gyrobeam::pde::Model::thesis();
    let limit = gyrobeam::beam_spin_limit_rad_s(&thesis);
    approx::assert_relative_eq!(limit, 1e4 * 250.0 / 0.2909, max_relative = 1e-12);
    for spin in [1.01 * limit, -1.01 * limit, 1e300] {
        let e = gyrobeam_response::thesis_beam_system(&thesis, 4, spin).unwrap_err();
        assert!(
            e.to_string().starts_with("spin: ") && e.to_string().contains("exceeds the limit"),
            "{e}"
        );
    }
    assert!(gyrobeam_response::thesis_beam_system(&thesis, 4, 0.99 * limit).is_ok());
    let e = gyrobeam::check_beam_spin(&thesis, "--spin", 1e300).unwrap_err();
    assert!(e.to_string().starts_with("--spin: |1e300| rad/s"), "{e}");
}

fn frequencies(model: &StructureModel, spins: &[f64], modes: usize) -> Vec<Vec<f64>> {
    let a = StructureAnalysis::new(model, modes, &FeOptions::default()).unwrap();
    let sel = SpinSelection::new(&a, &[]).unwrap();
    campbell(&a, &sel, spins, modes).unwrap().frequency_hz
}

/// The l-frame split in two: `arm1` (nodes `bus`, `elbow`) exported as matrices, `arm2`
/// and the node `tip` added in the model file around it, every attachment named again.
/// Every such model failed (`node "tip" is not connected`: the model file's nodes were
/// indexed over the imported ones). Provenance: the same mesh assembled from the model
/// file, so the Campbell diagrams agree to the eigensolver's round-off.
#[test]
fn imported_matrices_take_model_file_beams_around_them() {
    let whole = l_frame();
    let mut half = whole.clone();
    let o = half.as_object_mut().unwrap();
    o["nodes"].as_array_mut().unwrap().pop(); // tip
    o["beams"].as_array_mut().unwrap().pop(); // arm2
    for key in [
        "rotors",
        "cmgs",
        "rigid_bodies",
        "supports",
        "lines_of_sight",
    ] {
        o.remove(key);
    }
    let d = dir("split");
    for (name, text) in export_structure_files(&model(&half).unwrap()).unwrap() {
        std::fs::write(d.join(name), text).unwrap();
    }
    let mut split = whole.clone();
    split["imported"] = serde_json::json!({"mass_matrix": "M.mtx",
        "stiffness_matrix": "K.mtx", "dofs": "dofs.csv"});
    split["nodes"] = serde_json::json!([whole["nodes"][2]]);
    split["beams"] = serde_json::json!([whole["beams"][1]]);
    split["lines_of_sight"] = serde_json::json!([{"name": "los",
        "terms": [{"node": "elbow", "dof": "rz", "weight": 1.0},
                  {"node": "tip", "dof": "rz", "weight": -0.5}]}]);
    let again = StructureModel::from_json_str_in(&split.to_string(), &d).unwrap();
    assert!(again.imported().is_some() && again.beams().len() == 1);
    let spins = [0.0, 300.0, 700.0];
    let original = model(&whole).unwrap();
    let (a, b) = (
        frequencies(&original, &spins, 8),
        frequencies(&again, &spins, 8),
    );
    for (ra, rb) in a.iter().zip(&b) {
        for (x, y) in ra.iter().zip(rb) {
            assert!((x - y).abs() <= 1e-9 * x.abs().max(1e-3), "{x} {y}");
        }
    }
    // The line of sight on an imported node (`elbow`) and a model-file node (`tip`) is
    // their weighted sum.
    let sys = gyrobeam_response::structure_system(&again).unwrap();
    let los = sys.output("o", "los").unwrap().row;
    let sum =
        sys.output("o", "elbow.rz").unwrap().row - sys.output("o", "tip.rz").unwrap().row * 0.5;
    assert_eq!(los, sum);
    std::fs::remove_dir_all(&d).unwrap();
}

/// A translations-only imported structure (a solid element's grid): a pin-jointed
/// tetrahedron, bars of $EA = 10^6$ N, 1 kg at each corner. Its stiffness is the sum of
/// $\frac{EA}{L} e e^T$ blocks ($e$ the bar's unit vector), so the six rigid motions built
/// from the positions leave it unstrained, and nothing else does.
fn tetrahedron(d: &std::path::Path) {
    let x = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    let mut k = [[0.0f64; 12]; 12];
    for i in 0..4 {
        for j in i + 1..4 {
            let e: Vec<f64> = (0..3).map(|c| x[j][c] - x[i][c]).collect();
            let l = e.iter().map(|v| v * v).sum::<f64>().sqrt();
            for a in 0..3 {
                for b in 0..3 {
                    let v = 1e6 / l * e[a] * e[b] / (l * l);
                    k[3 * i + a][3 * i + b] += v;
                    k[3 * j + a][3 * j + b] += v;
                    k[3 * i + a][3 * j + b] -= v;
                    k[3 * j + a][3 * i + b] -= v;
                }
            }
        }
    }
    let mut kt = String::new();
    let mut count = 0;
    for (r, row) in k.iter().enumerate() {
        for (c, v) in row.iter().enumerate().take(r + 1) {
            if *v != 0.0 {
                kt.push_str(&format!("{} {} {v:e}\n", r + 1, c + 1));
                count += 1;
            }
        }
    }
    let head = "%%MatrixMarket matrix coordinate real symmetric\n";
    std::fs::write(d.join("K.mtx"), format!("{head}12 12 {count}\n{kt}")).unwrap();
    let mt: String = (1..=12).map(|i| format!("{i} {i} 1\n")).collect();
    std::fs::write(d.join("M.mtx"), format!("{head}12 12 12\n{mt}")).unwrap();
    let mut dofs = String::from("node,dof,x_m,y_m,z_m\n");
    for (i, p) in x.iter().enumerate() {
        for dof in ["ux", "uy", "uz"] {
            dofs.push_str(&format!("n{i},{dof},{},{},{}\n", p[0], p[1], p[2]));
        }
    }
    std::fs::write(d.join("dofs.csv"), dofs).unwrap();
}

/// A line of sight on an imported node was "unknown node"; now it resolves, and a term on
/// a dof the node's rows lack is refused when the model is read, naming the term.
#[test]
fn lines_of_sight_on_imported_nodes() {
    let d = dir("tetra");
    tetrahedron(&d);
    let mut v = serde_json::json!({
        "imported": {"mass_matrix": "M.mtx", "stiffness_matrix": "K.mtx", "dofs": "dofs.csv"},
        "lines_of_sight": [{"name": "los", "terms": [{"node": "n3", "dof": "ux", "weight": 2.0}]}]
    });
    let m = StructureModel::from_json_str_in(&v.to_string(), &d).unwrap();
    let sys = gyrobeam_response::structure_system(&m).unwrap();
    let row = sys.output("o", "los").unwrap().row;
    assert_eq!(row, sys.output("o", "n3.ux").unwrap().row * 2.0);
    v["lines_of_sight"][0]["terms"][0]["dof"] = "rx".into();
    let e = StructureModel::from_json_str_in(&v.to_string(), &d).unwrap_err();
    assert_eq!(
        e.to_string(),
        "lines_of_sight[0].terms[0].dof: imported node \"n3\" has no rx row in the dof table"
    );
    v["lines_of_sight"][0]["terms"][0]["node"] = "nowhere".into();
    let e = StructureModel::from_json_str_in(&v.to_string(), &d).unwrap_err();
    assert_eq!(
        e.to_string(),
        "lines_of_sight[0].terms[0].node: unknown node \"nowhere\""
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// Axis vectors of magnitude 1e200 or 1e-200 were "zero vector" (their norm overflowed or
/// underflowed). Scaled by the largest component first, they are the same axes: the model
/// equals the unit-axis one exactly (the division by a power of ten and the norm of a
/// unit-sized vector round alike for these axes, [1, 0, 0] and [0, 0, 1]).
#[test]
fn axes_of_any_magnitude_are_directions() {
    let base = model(&l_frame()).unwrap();
    for s in [1e200, 1e-200, 1e-310, f64::MAX] {
        let mut v = l_frame();
        v["rotors"][1]["axis"] = serde_json::json!([s, 0.0, 0.0]);
        v["cmgs"][0]["gimbal_axis"] = serde_json::json!([0.0, 0.0, s]);
        v["cmgs"][0]["spin_axis"] = serde_json::json!([s, 0.0, 0.0]);
        v["beams"][0]["section_y"] = serde_json::json!([0.0, s, 0.0]);
        let m = model(&v).unwrap_or_else(|e| panic!("{s:e}: {e}"));
        assert_eq!(m.rotors(), base.rotors(), "{s:e}");
        assert_eq!(m.cmgs(), base.cmgs(), "{s:e}");
        assert_eq!(m.beams(), base.beams(), "{s:e}");
    }
    let mut v = l_frame();
    v["rotors"][1]["axis"] = serde_json::json!([0.0, 0.0, 0.0]);
    let e = model(&v).unwrap_err().to_string();
    assert_eq!(e, "rotors[1].axis: zero vector (an axis needs a direction)");
}

/// The l-frame moved by `offset` metres along every axis (its positions stay exact in
/// binary up to 1e15: integers below 2^53).
fn moved(offset: f64) -> serde_json::Value {
    let mut v = l_frame();
    for n in v["nodes"].as_array_mut().unwrap() {
        let p: Vec<f64> = n["position_m"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap() + offset)
            .collect();
        n["position_m"] = serde_json::json!(p);
    }
    v
}

/// Positions offset by 1e15 were refused as "zero length: nodes coincide". The rule is the
/// resolution of a member's length by its end coordinates
/// (`MIN_LENGTH_TO_POSITION_RATIO`): inside it the frequencies are the unmoved ones, outside
/// it the coordinate is named with the reason.
#[test]
fn far_positions_are_answered_or_refused_for_their_precision() {
    assert_eq!(gyrobeam_structure::MIN_LENGTH_TO_POSITION_RATIO, 1e-10);
    let spins = [300.0];
    let base = frequencies(&model(&l_frame()).unwrap(), &spins, 6);
    // 1e8 m: max |x| / L = 1e8 / 4 = 2.5e7, well inside; measured agreement 4.4e-11.
    let far = frequencies(&model(&moved(1e8)).unwrap(), &spins, 6);
    for (x, y) in base[0].iter().zip(&far[0]) {
        assert!((x - y).abs() <= 1e-9 * x.abs().max(1e-3), "{x} {y}");
    }
    for offset in [1e11, 1e15] {
        let e = model(&moved(offset)).unwrap_err().to_string();
        assert!(
            e.starts_with("nodes[1].position_m[0]: ")
                && e.contains("1e10 times the length of beams[0] (5 m)")
                && e.contains("rounding"),
            "{offset:e}: {e}"
        );
    }
    // Coincident nodes keep their own message.
    let mut v = l_frame();
    v["nodes"][2]["position_m"] = v["nodes"][1]["position_m"].clone();
    let e = model(&v).unwrap_err().to_string();
    assert_eq!(
        e,
        "beams[1].to: zero length: nodes \"elbow\" and \"tip\" coincide"
    );
}

/// A servo stiff enough to swamp the structure (k_g = 1e80 gave 3077 Hz for the l-frame's
/// 1.14 Hz mode; `f64::MAX` panicked in the frozen-mode solve) is refused by its frequency
/// $\sqrt{k_g/(J_g + I_T)}$ against 1e10 rad/s; just inside, the model is read. Provenance:
/// the l-frame's CMG has $J_g + I_T = 0.02 + 0.06 = 0.08$ kg m^2, so the limit is
/// $k_g = 0.08 \times 10^{20}$ N m/rad.
#[test]
fn a_servo_stiffer_than_the_frequency_range_is_refused() {
    for (k, ok) in [(0.99 * 8e18, true), (1.01 * 8e18, false), (f64::MAX, false)] {
        let mut v = l_frame();
        v["cmgs"][0]["gimbal_stiffness_n_m_rad"] = k.into();
        match model(&v) {
            Ok(_) => assert!(ok, "{k:e} accepted"),
            Err(e) => {
                assert!(!ok, "{k:e}: {e}");
                assert!(
                    e.to_string()
                        .starts_with("cmgs[0].gimbal_stiffness_n_m_rad: the servo frequency"),
                    "{e}"
                );
            }
        }
    }
}

/// Python's `Structure.campbell` at 1e300 rad/s answered 5.5 Hz (the exact frequencies
/// drift beyond 1e16 rad/s, README "Structure speeds"): the limit was checked by the
/// command line only. The analyses now check their driven speeds themselves.
/// Provenance: the limit is the model's `spin_limit_rad_s` of the first driven part.
#[test]
fn analyses_refuse_driven_speeds_above_the_limit() {
    let m = model(&l_frame()).unwrap();
    let names: Vec<String> = vec!["wheel_elbow".into()];
    let over = 1.01 * m.spin_limit_rad_s(0);
    let a = StructureAnalysis::new(&m, 3, &FeOptions::default()).unwrap();
    let sel = SpinSelection::new(&a, &names).unwrap();
    let fe = campbell(&a, &sel, &[0.0, over], 3).unwrap_err().to_string();
    let fe_modes = gyrobeam_structure::modes(&a, &sel, -over, 3)
        .unwrap_err()
        .to_string();
    let x = gyrobeam_exact::ExactStructure::new(&m).unwrap();
    let xsel = x.selection(&names).unwrap();
    let exact = x.frequencies(&xsel, &[over], 3).unwrap_err().to_string();
    let exact_modes = x.modes(&xsel, over, 3, 5).unwrap_err().to_string();
    for e in [fe, fe_modes, exact, exact_modes] {
        assert!(
            e.starts_with("spin: |")
                && e.contains("exceeds the limit")
                && e.contains("wheel_elbow"),
            "{e}"
        );
    }
    // Inside it, and at the file speeds (no part driven), both answer.
    assert!(campbell(&a, &sel, &[0.99 * m.spin_limit_rad_s(0)], 3).is_ok());
    assert!(x.frequencies(&xsel, &[1000.0], 3).is_ok());
}

/// Gimbal-rate commands had no limit: a step to 1e300 rad/s on the l-frame's CMG gave
/// outputs of 1e290. They obey MAX_GYROSCOPIC_RATIO times the structure's frequency scale
/// (provenance: the model's own `frequency_scale_rad_s`), probed on both sides.
#[test]
fn gimbal_rate_commands_obey_the_rate_limit() {
    let l = model(&l_frame()).unwrap();
    let limit =
        gyrobeam_structure::limits::MAX_GYROSCOPIC_RATIO * l.frequency_scale_rad_s().unwrap();
    let cmg = l.cmgs()[0].name.clone();
    let run = |rate: f64| {
        let p = SpinProfile::parse("--gimbal-rate", &format!("step:0:{rate:e}:0.002")).unwrap();
        simulate(&l, &short_run().gimbal_rate(cmg.clone(), p))
    };
    // The library names the parameter (`gimbal_rate`); the command line renders it
    // `--gimbal-rate`.
    let e = run(2.0 * limit).unwrap_err().to_string();
    assert!(
        e.contains("gimbal_rate") && e.contains("TO:") && e.contains(&cmg),
        "{e}"
    );
    assert!(run(0.1).is_ok());
    let e = run(1e300).unwrap_err().to_string();
    assert!(e.contains("exceeds the limit"), "{e}");
}
