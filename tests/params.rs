//! Request parameters in library errors (issue 22): the library names a typed
//! [`Param`], never a command-line flag; the command line renders it as its flag and the
//! Python package as its argument, and both refuse what the library's requests refuse with
//! the same words.

use std::path::{Path, PathBuf};
use std::process::Command;

use gyrobeam::structure_request::{CampbellRequest, ModesRequest};
use gyrobeam::structure_solver::{choose_for, Method};
use gyrobeam_structure::{self as st, examples, Param, ParamError, StructureModel};

/// The command line's rendering (`src/main.rs`, `flag`): `--` and the name, `-` for `_`.
fn flag(p: &Param) -> String {
    format!("--{}", p.to_string().replace('_', "-"))
}

/// Every `.rs` file under `dir`.
fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The string literals of Rust source `text` with their line numbers (comments, char
/// literals and lifetimes skipped; raw strings read to their terminator).
fn literals(text: &str) -> Vec<(usize, String)> {
    let c: Vec<char> = text.chars().collect();
    let (mut out, mut i, mut line) = (Vec::new(), 0, 1);
    let at = |k: usize| c.get(k).copied().unwrap_or('\0');
    while i < c.len() {
        match c[i] {
            '\n' => line += 1,
            '/' if at(i + 1) == '/' => {
                while i < c.len() && c[i] != '\n' {
                    i += 1;
                }
                continue;
            }
            '\'' if at(i + 1) == '\\' => {
                i += 2;
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
            }
            '\'' if at(i + 2) == '\'' => i += 2,
            'r' if (at(i + 1) == '"' || (at(i + 1) == '#' && at(i + 2) == '"'))
                && !at(i.wrapping_sub(1)).is_alphanumeric() =>
            {
                let hashes = if at(i + 1) == '#' { 1 } else { 0 };
                let start = i + 2 + hashes;
                let mut k = start;
                while k < c.len() && !(c[k] == '"' && (hashes == 0 || at(k + 1) == '#')) {
                    k += 1;
                }
                let lit: String = c[start..k.min(c.len())].iter().collect();
                out.push((line, lit.clone()));
                line += lit.matches('\n').count();
                i = k + 1 + hashes;
                continue;
            }
            '"' => {
                let (start_line, mut lit) = (line, String::new());
                i += 1;
                while i < c.len() && c[i] != '"' {
                    if c[i] == '\\' {
                        i += 1;
                    }
                    if at(i) == '\n' {
                        line += 1;
                    }
                    lit.push(at(i));
                    i += 1;
                }
                out.push((start_line, lit));
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// Whether `s` holds a command-line flag: `--` then a lowercase letter.
fn spells_flag(s: &str) -> bool {
    s.as_bytes()
        .windows(3)
        .any(|w| w[0] == b'-' && w[1] == b'-' && w[2].is_ascii_lowercase())
}

/// No string in the library crates that build errors (and the facade's request and solver
/// modules) spells a command-line flag (`--name`): errors name a [`Param`] and each front end
/// renders it. The figure crates are left out: their catalogue describes the `figures`
/// command's own options.
#[test]
fn no_library_error_spells_a_flag() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for c in [
        "structure",
        "response",
        "exact",
        "campbell",
        "pde",
        "fe",
        "numerics",
        "frames",
        "hybrid",
        "outofplane",
    ] {
        sources(&root.join("crates").join(c).join("src"), &mut files);
    }
    files.push(root.join("src/structure_solver.rs"));
    files.push(root.join("src/structure_request.rs"));
    assert!(files.len() > 100, "{} files", files.len());
    let mut found = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for (line, lit) in literals(&text) {
            if spells_flag(&lit) {
                found.push(format!("{}:{line}: {lit}", f.display()));
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
    // The scan sees a flag where one is written, and only there.
    let probe =
        "let c = '\"'; x(\"--rotor\", y) // \"--not\"\n/// \"--doc\"\nf(r#\"--raw\"#, 'a');";
    let seen: Vec<String> = literals(probe)
        .into_iter()
        .filter(|(_, l)| spells_flag(l))
        .map(|(n, l)| format!("{n}:{l}"))
        .collect();
    assert_eq!(seen, ["1:--rotor", "3:--raw"]);
}

/// Each parameter's library name is the Python argument's; the command line's flag is
/// derived from it; a pair renders part by part and a field as given.
#[test]
fn params_name_python_arguments_and_render_as_flags() {
    for (p, python, cli) in [
        (Param::Spin, "spin", "--spin"),
        (Param::Modes, "modes", "--modes"),
        (Param::Keep, "keep", "--keep"),
        (Param::Rotor, "rotor", "--rotor"),
        (Param::RayleighAlpha, "rayleigh_alpha", "--rayleigh-alpha"),
        (Param::GimbalRate, "gimbal_rate", "--gimbal-rate"),
        (Param::Step, "dt", "--dt"),
        (Param::LineOfSight(2), "los[2]", "--los[2]"),
        (
            Param::both(Param::Spin, Param::Modes),
            "spin/modes",
            "--spin/--modes",
        ),
        (
            Param::Field("beams[0].elements".into()),
            "beams[0].elements",
            "beams[0].elements",
        ),
    ] {
        assert_eq!(p.to_string(), python);
        assert_eq!(p.render(&flag), cli);
    }
    let e = st::StructureError::request(Param::Keep, "must be >= 1");
    assert_eq!(e.to_string(), "keep: must be >= 1");
    assert_eq!(e.render(&flag), "--keep: must be >= 1");
}

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("gyrobeam-params-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The command line's one-line refusal, without its `gyrobeam: ` prefix (None: answered).
fn cli(args: &[String]) -> Option<String> {
    let out = Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(args)
        .output()
        .unwrap();
    if out.status.success() {
        return None;
    }
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    let err = String::from_utf8(out.stderr).unwrap();
    let line = err.lines().last().unwrap_or("");
    Some(line.strip_prefix("gyrobeam: ").unwrap_or(line).to_string())
}

/// The library's refusal of a Campbell request as the command line renders it (None:
/// answered): validated, the solver chosen, its work checked, run.
fn library_campbell(model: &StructureModel, req: &CampbellRequest) -> Option<String> {
    let r = |e: &dyn ParamError| Some(e.render(&flag));
    let valid = match req.validate(model) {
        Ok(v) => v,
        Err(e) => return r(&e),
    };
    let (sel, spins, modes) = (valid.selection(), valid.spins_rad_s(), req.modes);
    match choose_for(model, req.method, req.keep.is_some()) {
        Err(e) => r(&e),
        Ok(Some(e)) => match valid.check_exact(&e) {
            Err(x) => r(&x),
            Ok(()) => e.campbell(sel, spins, modes).err().and_then(|x| r(&x)),
        },
        Ok(None) => match st::StructureAnalysis::new(model, modes, &valid.fe_options()) {
            Err(x) => r(&x),
            Ok(a) => match valid.check_fe(&a) {
                Err(x) => r(&x),
                Ok(()) => st::campbell(&a, sel, spins, modes)
                    .err()
                    .and_then(|x| r(&x)),
            },
        },
    }
}

/// The library's refusal of a modes request as the command line renders it.
fn library_modes(model: &StructureModel, req: &ModesRequest) -> Option<String> {
    let r = |e: &dyn ParamError| Some(e.render(&flag));
    let valid = match req.validate(model) {
        Ok(v) => v,
        Err(e) => return r(&e),
    };
    let (sel, spin, modes) = (valid.selection(), valid.spin_rad_s(), req.modes);
    match choose_for(model, req.method, req.keep.is_some()) {
        Err(e) => r(&e),
        Ok(Some(e)) => match valid.check_exact(&e) {
            Err(x) => r(&x),
            Ok(()) => e
                .modes(sel, spin, modes, req.points)
                .err()
                .and_then(|x| r(&x)),
        },
        Ok(None) => match st::StructureAnalysis::new(model, modes, &valid.fe_options()) {
            Err(x) => r(&x),
            Ok(a) => match valid.check_fe(&a) {
                Err(x) => r(&x),
                Ok(()) => st::modes(&a, sel, spin, modes).err().and_then(|x| r(&x)),
            },
        },
    }
}

fn strings(a: &[&str]) -> Vec<String> {
    a.iter().map(|s| s.to_string()).collect()
}

/// The hostile structure requests of `tests/hostile_release.sh` and `test_hostile.py`
/// (speeds far above the limits, unknown and undriven parts, frozen modes with the exact
/// method, sweeps and mode counts above the work limits): the command line refuses
/// exactly what the library's request refuses, with the library's words.
#[test]
fn the_command_line_refuses_what_the_library_requests_refuse() {
    let d = dir();
    let tripod = examples::example("tripod").unwrap();
    let path = d.join("tripod.json");
    std::fs::write(&path, tripod).unwrap();
    let model = StructureModel::from_json_str(tripod).unwrap();
    let config = path.display().to_string();
    let grid: Vec<f64> = (0..1_000_000).map(|k| k as f64 * 1e-3).collect();
    let wheel = vec!["wheel_a".to_string()];
    let nope = vec!["nope".to_string()];
    type Case = (&'static str, CampbellRequest, Vec<&'static str>);
    let campbell: Vec<Case> = vec![
        (
            "spin 1e25",
            CampbellRequest::new(4).spins(&[1e25]),
            vec!["--spin", "1e25"],
        ),
        (
            "spin -1e300 fe",
            CampbellRequest::new(4)
                .spins(&[-1e300])
                .method(Some(Method::Fe)),
            vec!["--spin=-1e300", "--method", "fe"],
        ),
        (
            "unknown rotor",
            CampbellRequest::new(4).spins(&[1.0]).parts(&nope),
            vec!["--spin", "1", "--rotor", "nope"],
        ),
        (
            "rotor without spin",
            CampbellRequest::new(4).parts(&wheel),
            vec!["--rotor", "wheel_a"],
        ),
        (
            "keep with exact",
            CampbellRequest::new(4)
                .spins(&[0.0])
                .method(Some(Method::Exact))
                .keep(Some(5)),
            vec!["--spin", "0", "--method", "exact", "--keep", "5"],
        ),
        (
            "exact sweep of 1e6 speeds",
            CampbellRequest::new(10)
                .spins(&grid)
                .method(Some(Method::Exact)),
            vec!["--spin", "0:999.999:1000000", "--method", "exact"],
        ),
        (
            "fe sweep of 1e6 speeds",
            CampbellRequest::new(10)
                .spins(&grid)
                .method(Some(Method::Fe)),
            vec!["--spin", "0:999.999:1000000", "--method", "fe"],
        ),
        (
            "fe 100000 modes",
            CampbellRequest::new(100_000)
                .spins(&[0.0])
                .method(Some(Method::Fe)),
            vec!["--spin", "0", "--method", "fe"],
        ),
    ];
    for (what, req, args) in &campbell {
        let mut a = strings(&["campbell", "--config", &config]);
        a.extend(strings(&["--modes", &req.modes.to_string()]));
        a.extend(strings(args));
        let lib = library_campbell(&model, req);
        assert!(lib.is_some(), "{what}: the corpus holds refusals");
        assert_eq!(cli(&a), lib, "{what}");
    }
    type ModesCase = (&'static str, ModesRequest, Vec<&'static str>);
    let modes: Vec<ModesCase> = vec![
        (
            "spin 1e25",
            ModesRequest::new(4).spin(1e25),
            vec!["--spin", "1e25"],
        ),
        (
            "rotor without spin",
            ModesRequest::new(4).parts(&wheel),
            vec!["--rotor", "wheel_a"],
        ),
        (
            "shape samples",
            ModesRequest::new(300).spin(0.0).points(1_000_000),
            vec!["--spin", "0", "--points", "1000000"],
        ),
        (
            "keep with exact",
            ModesRequest::new(2)
                .spin(0.0)
                .method(Some(Method::Exact))
                .keep(Some(5)),
            vec!["--spin", "0", "--method", "exact", "--keep", "5"],
        ),
    ];
    for (what, req, args) in &modes {
        let mut a = strings(&["modes", "--config", &config]);
        a.extend(strings(&["--modes", &req.modes.to_string()]));
        a.extend(strings(args));
        let lib = library_modes(&model, req);
        assert!(lib.is_some(), "{what}: the corpus holds refusals");
        assert_eq!(cli(&a), lib, "{what}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// The exit status, standard output and standard error of the command line.
use crate::common::run_cli as run;

/// `statespace --format csv` printed the table as if csv were written; it is refused as
/// `simulate` refuses it, before any work, and the table and JSON are still written.
#[test]
fn statespace_refuses_the_csv_it_does_not_write() {
    let args = [
        "statespace",
        "--spin",
        "100",
        "--inputs",
        "wheel.radial_force",
        "--outputs",
        "tip.ux",
        "--format",
    ];
    let (code, out, err) = run(&[&args[..], &["csv"]].concat());
    assert_eq!(code, 2, "{out}");
    assert_eq!(
        err.trim(),
        "gyrobeam: --format csv: `statespace` writes table or json"
    );
    assert!(out.is_empty());
    for f in ["table", "json"] {
        let (code, out, err) = run(&[&args[..], &[f]].concat());
        assert_eq!(code, 0, "{f}: {err}");
        assert!(out.contains("tip.ux"), "{f}: {out}");
    }
}
