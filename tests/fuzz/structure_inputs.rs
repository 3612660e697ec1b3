//! Hostile structure, imported-matrix, profile and response inputs (issue 21): fixed-seed
//! random mutations of the l-frame example run through the library entry points. Each
//! case is either refused with a one-line error or answered with finite numbers; a panic
//! fails the test with the case's input. The counts are printed (`--nocapture`).

use std::panic::{catch_unwind, AssertUnwindSafe};

use gyrobeam_response::frf::{frequency_response, FrfMethod};
use gyrobeam_response::{Damping, StructureParts};
use gyrobeam_structure::{
    campbell, export_structure_files, simulate, AssembledSystem, FeOptions, SimulationParams,
    SpinProfile, SpinSelection, StructureAnalysis, StructureModel,
};
use serde_json::Value;

/// splitmix64: a fixed sequence, so every run tries the same cases.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn pick<'a>(&mut self, from: &[&'a str]) -> &'a str {
        from[self.below(from.len())]
    }
}

/// Numbers (and non-numbers) put where a number belongs, as JSON text.
const NUMBERS: &[&str] = &[
    "1e309",
    "-1e309",
    "NaN",
    "Infinity",
    "1e-400",
    "-0.0",
    "0",
    "-1",
    "1e300",
    "1e-300",
    "1e15",
    "1e-15",
    "1.7976931348623157e308",
    "5e-324",
    "\"1e5\"",
    "\"NaN\"",
    "null",
    "true",
    "[]",
    "{}",
    "[1e200, 0, 0]",
    "[1e-200, 0, 0]",
    "[0, 0, 0]",
    "32001",
    "5000",
    "1e20",
    "2.5",
];

/// Names put where a name belongs.
const NAMES: &[&str] = &[
    "nowhere",
    "",
    "a b",
    "x/../../ESCAPED",
    "tip",
    "bus",
    "wheel_tip",
    "tip.ux",
    "#1",
    "-x",
    "arm1#2",
    "\u{e9}",
    "cmg_bus",
];

/// Keys added or duplicated.
const KEYS: &[&str] = &[
    "length_m",
    "mass_kg",
    "spin_rad_s",
    "elements",
    "name",
    "node",
    "axis",
    "imported",
    "unknown_key",
    "supports",
    "beams",
];

/// Every path to a leaf (number, string) or container of `v`.
fn paths(v: &Value, here: &mut Vec<Value>, out: &mut Vec<Vec<Value>>) {
    out.push(here.clone());
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                here.push(Value::String(k.clone()));
                paths(x, here, out);
                here.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                here.push(Value::from(i));
                paths(x, here, out);
                here.pop();
            }
        }
        _ => {}
    }
}

fn at<'a>(v: &'a mut Value, path: &[Value]) -> &'a mut Value {
    path.iter().fold(v, |v, p| match p {
        Value::String(k) => &mut v[k.as_str()],
        p => &mut v[p.as_u64().unwrap() as usize],
    })
}

/// One random mutation of the model `v`; raw JSON text to splice in goes through
/// `splices` (a placeholder string replaced after serialising).
fn mutate(rng: &mut Rng, v: &mut Value, splices: &mut Vec<String>) {
    let mut all = Vec::new();
    paths(v, &mut Vec::new(), &mut all);
    let path = all[rng.below(all.len())].clone();
    let target = at(v, &path);
    match rng.below(6) {
        0 | 1 => {
            let token = rng.pick(NUMBERS).to_string();
            *target = Value::String(format!("@@{}@@", splices.len()));
            splices.push(token);
        }
        2 => {
            if let Some(o) = target.as_object_mut() {
                let keys: Vec<String> = o.keys().cloned().collect();
                if !keys.is_empty() {
                    o.remove(&keys[rng.below(keys.len())]);
                }
            } else if let Some(a) = target.as_array_mut() {
                if !a.is_empty() {
                    let i = rng.below(a.len());
                    if rng.below(2) == 0 {
                        a.remove(i);
                    } else {
                        let copy = a[i].clone();
                        a.push(copy); // a duplicated part: duplicate names
                    }
                }
            }
        }
        3 => {
            if target.is_string() || target.is_object() {
                *target = Value::String(rng.pick(NAMES).to_string());
            }
        }
        4 => {
            if let Some(o) = target.as_object_mut() {
                let token = rng.pick(NUMBERS).to_string();
                o.insert(
                    rng.pick(KEYS).to_string(),
                    Value::String(format!("@@{}@@", splices.len())),
                );
                splices.push(token);
            }
        }
        _ => {
            // A key repeated in its object, textually (a JSON value cannot hold it).
            if let Some(o) = target.as_object_mut() {
                if let Some(k) = o.keys().next().cloned() {
                    let token = rng.pick(NUMBERS).to_string();
                    o.insert(format!("@@dup{}@@", splices.len()), Value::Null);
                    splices.push(format!("\"{k}\": {token}"));
                }
            }
        }
    }
}

fn serialise(v: &Value, splices: &[String]) -> String {
    let mut text = v.to_string();
    for (i, s) in splices.iter().enumerate() {
        text = text.replace(&format!("\"@@{i}@@\""), s);
        text = text.replace(&format!("\"@@dup{i}@@\":null"), s);
    }
    text
}

fn small_l_frame() -> Value {
    let mut v: Value = serde_json::from_str(gyrobeam_structure::examples::l_frame()).unwrap();
    for b in v["beams"].as_array_mut().unwrap() {
        b["elements"] = 3.into();
    }
    v
}

#[derive(Default, Debug)]
struct Tally {
    cases: usize,
    refused_reading: usize,
    refused_solving: usize,
    answered: usize,
    read_only: usize,
    non_finite: Vec<String>,
}

impl Tally {
    /// Prints the counts (and the first non-finite answers, if any).
    fn report(&self, what: &str) {
        eprintln!(
            "{what}: {} cases, {} refused when read, {} refused when solved, {} answered, \
             {} read only (too large to solve here), {} non-finite",
            self.cases,
            self.refused_reading,
            self.refused_solving,
            self.answered,
            self.read_only,
            self.non_finite.len()
        );
        for l in self.non_finite.iter().take(5) {
            eprintln!("  non-finite: {}", l.chars().take(300).collect::<String>());
        }
    }
}

/// A refusal: one non-empty line.
fn one_line(e: impl std::fmt::Display, input: &str) {
    let t = e.to_string();
    assert!(!t.is_empty() && !t.contains('\n'), "{input}: {t:?}");
}

/// The FE Campbell diagram at the file speeds and the modal FRF of the first rotor's
/// radial torque at 1 Hz: finite, or refused in one line. Large meshes are only read.
fn solve(m: &StructureModel, input: &str, tally: &mut Tally) {
    if AssembledSystem::new(m).dim() > 1500 {
        tally.read_only += 1;
        return;
    }
    let spins = [0.0, m.first_file_spin_rad_s()];
    let freqs = StructureAnalysis::new(m, 4, &FeOptions::default()).and_then(|a| {
        let sel = SpinSelection::new(&a, &[])?;
        campbell(&a, &sel, &spins, 4)
    });
    let mut refused = false;
    match freqs {
        Ok(c) => {
            for row in &c.frequency_hz {
                assert!(
                    row.iter().all(|f| f.is_finite() && *f >= 0.0),
                    "{input}: {row:?}"
                );
                assert!(row.windows(2).all(|p| p[0] <= p[1]), "{input}: {row:?}");
            }
        }
        Err(e) => {
            one_line(e, input);
            refused = true;
        }
    }
    // The exact method where the model allows it (uniform members, no imported
    // matrices): its refusal of the rest is an error like any other.
    let exact = gyrobeam_exact::ExactStructure::new(m).and_then(|x| {
        let sel = x.selection(&[])?;
        x.frequencies(&sel, &spins, 4)
    });
    match exact {
        Ok(rows) => {
            for row in &rows {
                let f: Vec<f64> = row.iter().map(|f| f.omega_rad_s).collect();
                assert!(
                    f.iter().all(|x| x.is_finite() && *x >= 0.0),
                    "{input}: {f:?}"
                );
                assert!(f.windows(2).all(|p| p[0] <= p[1]), "{input}: {f:?}");
            }
        }
        Err(e) => one_line(e, input),
    }
    if let Some(r) = m.rotors().first() {
        let h = StructureParts::new(m).and_then(|p| {
            let keep = p.modes_to_keep(None)?;
            let modal = p.modal_model(m, keep)?;
            let spins: Vec<f64> = modal.system.rotors().iter().map(|r| r.spin_rad_s).collect();
            frequency_response(
                &modal,
                &spins,
                &[format!("{}.radial_torque", r.name)],
                &[format!("{}.rx", m.nodes()[r.node].name)],
                &[1.0],
                FrfMethod::Modal,
            )
        });
        match h {
            Ok(h) => assert!(
                h.magnitude(0, 0).iter().all(|x| x.is_finite()),
                "{input}: {:?}",
                h.magnitude(0, 0)
            ),
            Err(e) => {
                one_line(e, input);
                refused = true;
            }
        }
    }
    if refused {
        tally.refused_solving += 1;
    } else {
        tally.answered += 1;
    }
}

fn guarded(input: &str, f: impl FnOnce()) {
    if let Err(p) = catch_unwind(AssertUnwindSafe(f)) {
        let msg = p
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        panic!("panic on input {input}: {msg}");
    }
}

/// Mutated model files (1-3 mutations each: hostile numbers or types in any field,
/// keys removed, repeated or added, parts duplicated, names unknown or against the
/// name rule).
#[test]
fn mutated_structure_files_are_answered_or_refused() {
    let mut rng = Rng(0x6779_726f_0021);
    let mut tally = Tally::default();
    for _ in 0..400 {
        let mut v = small_l_frame();
        let mut splices = Vec::new();
        for _ in 0..1 + rng.below(3) {
            mutate(&mut rng, &mut v, &mut splices);
        }
        let text = serialise(&v, &splices);
        tally.cases += 1;
        guarded(&text, || match StructureModel::from_json_str(&text) {
            Err(e) => {
                one_line(e, &text);
                tally.refused_reading += 1;
            }
            Ok(m) => solve(&m, &text, &mut tally),
        });
    }
    tally.report("structure files");
    assert!(
        tally.refused_reading > 100 && tally.answered > 50,
        "{tally:?}"
    );
}

/// One line-level mutation of a Matrix Market or dof-table text.
fn mutate_lines(rng: &mut Rng, text: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let n = lines.len();
    let i = rng.below(n);
    match rng.below(7) {
        0 => {
            lines.remove(i);
        }
        1 => {
            let l = lines[i].clone();
            lines.insert(rng.below(n), l);
        }
        2 => lines.swap(i, rng.below(n)),
        3 | 4 => {
            // A field of the line replaced.
            let sep = if lines[i].contains(',') { ',' } else { ' ' };
            let mut f: Vec<String> = lines[i].split(sep).map(String::from).collect();
            let k = rng.below(f.len());
            f[k] = rng
                .pick(&[
                    "NaN",
                    "inf",
                    "1e309",
                    "-1e300",
                    "1e-320",
                    "0",
                    "-1",
                    "x",
                    "",
                    "7",
                    "1000000000",
                    "246",
                    "ux",
                    "rz",
                    "qq",
                    "tip",
                    "a b",
                    "1e15",
                ])
                .to_string();
            lines[i] = f.join(&sep.to_string());
        }
        5 => lines.truncate(i),
        _ => {
            let cut = lines[i].len() / 2;
            lines[i].truncate(cut);
        }
    }
    lines.join("\n") + "\n"
}

/// The small l-frame's structure-only export with one of its three files mutated.
#[test]
fn mutated_imported_matrices_are_answered_or_refused() {
    let d = std::env::temp_dir().join(format!("gyrobeam-fuzz-import-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let base = StructureModel::from_json_str(&small_l_frame().to_string()).unwrap();
    let files = export_structure_files(&base).unwrap();
    let mut rng = Rng(0x6779_726f_0022);
    let mut tally = Tally::default();
    for _ in 0..200 {
        let k = rng.below(files.len());
        for (j, (name, text)) in files.iter().enumerate() {
            let text = if j == k && name != "model.json" {
                mutate_lines(&mut rng, text)
            } else {
                text.clone()
            };
            std::fs::write(d.join(name), text).unwrap();
        }
        let label = format!("{} mutated (case {})", files[k].0, tally.cases);
        tally.cases += 1;
        guarded(&label, || {
            match StructureModel::from_file(&d.join("model.json")) {
                Err(e) => {
                    one_line(e, &label);
                    tally.refused_reading += 1;
                }
                Ok(m) => solve(&m, &label, &mut tally),
            }
        });
    }
    tally.report("imported matrices");
    std::fs::remove_dir_all(&d).unwrap();
    assert!(
        tally.refused_reading > 20 && tally.answered > 20,
        "{tally:?}"
    );
}

/// Speed-profile specifications and CSV tables (headers, hostile numbers, any order),
/// then two steps of `simulate` on the small l-frame.
#[test]
fn hostile_profiles_are_answered_or_refused() {
    let m = StructureModel::from_json_str(&small_l_frame().to_string()).unwrap();
    let d = std::env::temp_dir().join(format!("gyrobeam-fuzz-profile-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let csv = d.join("p.csv");
    let good = ["0", "1", "-1", "0.5", "2", "1e3", " 3 ", "0.001"];
    let bad = [
        "1e13", "-1e13", "1e308", "1e309", "NaN", "inf", "1e-320", "x", "", "t_s", "1e6x",
    ];
    let mut rng = Rng(0x6779_726f_0023);
    let value = |rng: &mut Rng| {
        if rng.below(5) == 0 {
            rng.pick(&bad)
        } else {
            rng.pick(&good)
        }
    };
    let mut tally = Tally::default();
    for case in 0..300 {
        let spec = if case % 2 == 0 {
            let mut body = String::new();
            for _ in 0..rng.below(5) {
                let sep = rng.pick(&[",", ",", ",", ",", ";", ",,"]);
                let (t, w) = (value(&mut rng), value(&mut rng));
                body.push_str(&format!("{t}{sep}{w}\n"));
            }
            std::fs::write(&csv, &body).unwrap();
            format!("csv:{}", csv.display())
        } else {
            let kind = rng.pick(&["step", "ramp", "sine", "step", "ramp", "spline", ""]);
            let (a, b, c) = (value(&mut rng), value(&mut rng), value(&mut rng));
            format!("{kind}:{a}:{b}:{c}")
        };
        let rotor = rng.pick(&[
            "wheel_tip",
            "wheel_elbow",
            "wheel_tip",
            "cmg_bus",
            "nowhere",
        ]);
        let label = format!(
            "{rotor}={spec} ({})",
            std::fs::read_to_string(&csv).unwrap_or_default()
        );
        tally.cases += 1;
        guarded(&label, || match SpinProfile::parse("--profile", &spec) {
            Err(e) => {
                one_line(e, &label);
                tally.refused_reading += 1;
            }
            Ok(p) => {
                let params = SimulationParams::default()
                    .duration_s(0.002)
                    .step_s(0.001)
                    .profile(rotor, p);
                match simulate(&m, &params) {
                    Err(e) => {
                        one_line(e, &label);
                        tally.refused_solving += 1;
                    }
                    Ok(s) => {
                        assert!(
                            s.angular_momentum_kg_m2_s
                                .iter()
                                .flatten()
                                .chain(s.spin_rad_s.iter().flat_map(|x| &x.1))
                                .all(|x| x.is_finite()),
                            "{label}"
                        );
                        tally.answered += 1;
                    }
                }
            }
        });
    }
    tally.report("profiles");
    std::fs::remove_dir_all(&d).unwrap();
    assert!(
        tally.refused_reading > 50 && tally.answered > 20,
        "{tally:?}"
    );
}

/// Frequency-response requests on the small l-frame: hostile frequencies, speeds,
/// damping and names.
#[test]
fn hostile_response_requests_are_answered_or_refused() {
    let m = StructureModel::from_json_str(&small_l_frame().to_string()).unwrap();
    let parts = StructureParts::new(&m).unwrap();
    let keep = parts.modes_to_keep(None).unwrap();
    let modal = parts.modal_model(&m, keep).unwrap();
    let hostile = [
        0.0,
        -1.0,
        1e-300,
        1e300,
        f64::MAX,
        f64::NAN,
        f64::INFINITY,
        5e-324,
        1e20,
    ];
    let names = [
        "nowhere.fx",
        "tip",
        "",
        "tip.fx.fx",
        "los_y",
        "nowhere.ux",
        "bus",
    ];
    let mut rng = Rng(0x6779_726f_0024);
    let mut tally = Tally::default();
    for _ in 0..300 {
        // An ordinary request (1 Hz, 10 Hz; file speeds; 2 % damping) with at most one
        // hostile part, so that each refusal has one cause.
        let mut f = vec![1.0, 10.0];
        let mut spins: Vec<f64> = modal.system.rotors().iter().map(|r| r.spin_rad_s).collect();
        let (mut z, mut a, mut b) = (0.02, 0.0, 0.0);
        let mut i = rng
            .pick(&[
                "wheel_tip.radial_torque",
                "tip.fx",
                "bus.tz",
                "cmg_bus.radial_torque",
            ])
            .to_string();
        let mut o = rng
            .pick(&["tip.ux", "bus.rz", "elbow.rx", "tip.uz"])
            .to_string();
        let x = hostile[rng.below(hostile.len())];
        match rng.below(9) {
            0 => f[0] = x,
            1 => f = vec![x, x * 2.0],
            2 => {
                let k = rng.below(spins.len());
                spins[k] = x;
            }
            3 => z = [1.0, -0.1, f64::NAN, 0.999_999][rng.below(4)],
            4 => a = x,
            5 => b = x,
            6 => i = rng.pick(&names).to_string(),
            7 => o = rng.pick(&names).to_string(),
            _ => {}
        }
        let label = format!("f {f:?} spins {spins:?} damping {z} {a} {b} {i} -> {o}");
        tally.cases += 1;
        guarded(&label, || {
            let mut sys = modal.system.clone();
            sys.damping = Damping::modal(z).with_rayleigh(a, b);
            let h = sys
                .damping
                .validate("damping")
                .and_then(|()| {
                    for s in &spins {
                        m.check_spin("spin", &[], *s)?;
                    }
                    Ok(())
                })
                .and_then(|()| modal.clone().with_system(&sys))
                .and_then(|md| frequency_response(&md, &spins, &[i], &[o], &f, FrfMethod::Modal));
            match h {
                Err(e) => {
                    one_line(e, &label);
                    tally.refused_solving += 1;
                }
                // The library gives IEEE results at the edges of f64 (|H| of 0 or inf
                // at 1e300 Hz, NaN with a Rayleigh term of 1e308); the front ends refuse
                // them at output (the README's last guard), so they are counted apart.
                Ok(h) if h.magnitude(0, 0).iter().all(|x| x.is_finite()) => {
                    tally.answered += 1;
                }
                Ok(_) => tally.non_finite.push(label.clone()),
            }
        });
    }
    tally.report("response requests");
    assert!(
        tally.refused_solving > 50 && tally.answered > 20,
        "{tally:?}"
    );
}
