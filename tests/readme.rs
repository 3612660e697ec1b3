//! The examples of README.md and figures/README.md are run, so a stale block fails.
//!
//! * A fenced block line `$ gyrobeam ARGS` (a trailing `# comment` is dropped) is followed
//!   by its expected output up to the next `$` line or the end of the block. The command's
//!   standard output (or standard error, when the expected text starts with
//!   `gyrobeam:`, an error line) must equal it line by line, trailing blanks ignored, with
//!   one normalisation: an expected line that is just `...` stands for one or more output
//!   lines (elision of long tables). Commands run in a scratch directory that holds
//!   `bad.json`, the thesis' model with `beam.gj_n_m2 = -1`, and `<name>.json` for each
//!   structure example of `gyrobeam model --example <name>`.
//! * In `sh` blocks, a line `gyrobeam ARGS` with no output shown is run with `--out`
//!   pointed at a scratch directory and must succeed (`gyrobeam ARGS > FILE` runs without
//!   `--out` and writes FILE there); a synopsis (a line with `[`
//!   options) must name only flags that the subcommand's `--help` lists.

use std::path::{Path, PathBuf};
use std::process::Command;

struct Example {
    file: &'static str,
    line: usize,
    args: Vec<String>,
    expected: Vec<String>,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The fenced blocks of a markdown file: (first line number, info string, lines).
fn blocks(text: &str) -> Vec<(usize, String, Vec<String>)> {
    let mut out = Vec::new();
    let mut current: Option<(usize, String, String, Vec<String>)> = None;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim_start();
        let fence: String = t.chars().take_while(|&c| c == '`').collect();
        match &mut current {
            None if fence.len() >= 3 => {
                current = Some((
                    i + 2,
                    t[fence.len()..].trim().to_string(),
                    fence,
                    Vec::new(),
                ))
            }
            Some((_, _, open, _)) if fence == *open && t.trim() == open.as_str() => {
                let (n, info, _, lines) = current.take().expect("open block");
                out.push((n, info, lines));
            }
            Some((_, _, _, lines)) => lines.push(line.to_string()),
            None => {}
        }
    }
    out
}

fn split_args(command: &str) -> Vec<String> {
    let command = command.split(" #").next().unwrap_or(command);
    command.split_whitespace().map(str::to_string).collect()
}

fn examples(file: &'static str) -> Vec<Example> {
    let text = std::fs::read_to_string(root().join(file)).unwrap();
    let mut out = Vec::new();
    for (first, _, lines) in blocks(&text) {
        let mut current: Option<Example> = None;
        for (k, line) in lines.iter().enumerate() {
            if let Some(cmd) = line.strip_prefix("$ gyrobeam ") {
                out.extend(current.take());
                current = Some(Example {
                    file,
                    line: first + k,
                    args: split_args(cmd),
                    expected: Vec::new(),
                });
            } else if let Some(e) = &mut current {
                e.expected.push(line.trim_end().to_string());
            }
        }
        out.extend(current);
    }
    out
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("gyrobeam-readme-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut bad = serde_json::to_value(gyrobeam::pde::Model::thesis()).unwrap();
    bad["beam"]["gj_n_m2"] = serde_json::json!(-1.0);
    let json = serde_json::to_string_pretty(&bad).unwrap();
    std::fs::write(dir.join("bad.json"), json).unwrap();
    for name in gyrobeam_structure::examples::NAMES {
        let text = gyrobeam_structure::examples::example(name).expect("listed example");
        std::fs::write(dir.join(format!("{name}.json")), text).unwrap();
    }
    dir
}

fn run(args: &[String], dir: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("binary runs")
}

/// Whether `actual` matches `expected`, where a `...` line stands for one or more lines.
fn matches(expected: &[String], actual: &[&str]) -> bool {
    match expected.split_first() {
        None => actual.is_empty(),
        Some((e, rest)) if e.trim() == "..." => {
            (1..=actual.len()).any(|skip| matches(rest, &actual[skip..]))
        }
        Some((e, rest)) => {
            actual.first().is_some_and(|a| a.trim_end() == e.as_str())
                && matches(rest, &actual[1..])
        }
    }
}

fn check(file: &'static str) -> usize {
    let dir = scratch(&file.replace('/', "_"));
    let list = examples(file);
    for ex in &list {
        let o = run(&ex.args, &dir);
        let expected: Vec<String> = ex
            .expected
            .iter()
            .rev()
            .skip_while(|l| l.is_empty())
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .cloned()
            .collect();
        let is_error = expected.first().is_some_and(|l| l.starts_with("gyrobeam:"));
        let stream = if is_error { &o.stderr } else { &o.stdout };
        let text = String::from_utf8_lossy(stream);
        let actual: Vec<&str> = text.lines().collect();
        assert!(
            matches(&expected, &actual),
            "{}:{}: `gyrobeam {}` printed\n{}\ninstead of\n{}",
            ex.file,
            ex.line,
            ex.args.join(" "),
            text,
            expected.join("\n")
        );
        assert_eq!(o.status.success(), !is_error, "{}:{}", ex.file, ex.line);
    }
    list.len()
}

/// The `sh` blocks' bare commands and synopses.
fn check_sh(file: &'static str) -> usize {
    let text = std::fs::read_to_string(root().join(file)).unwrap();
    let dir = scratch(&format!("sh-{}", file.replace('/', "_")));
    let mut n = 0;
    for (first, info, lines) in blocks(&text) {
        if info != "sh" {
            continue;
        }
        for (k, line) in lines.iter().enumerate() {
            let Some(cmd) = line.trim().strip_prefix("gyrobeam ") else {
                continue;
            };
            n += 1;
            let mut args = split_args(cmd);
            if cmd.contains('[') {
                let sub: Vec<String> = args
                    .iter()
                    .take_while(|a| !a.starts_with('[') && !a.starts_with('-'))
                    .cloned()
                    .collect();
                let help = run(&[sub.clone(), vec!["--help".into()]].concat(), &dir);
                let help = String::from_utf8_lossy(&help.stdout).into_owned();
                for flag in cmd
                    .split(|c: char| c.is_whitespace() || "[]|".contains(c))
                    .filter(|w| w.starts_with("--"))
                {
                    assert!(
                        help.contains(flag),
                        "{file}:{}: `gyrobeam {}` has no {flag}",
                        first + k,
                        sub.join(" ")
                    );
                }
                continue;
            }
            // `gyrobeam ARGS > FILE`: standard output into FILE in the scratch directory
            // (the README's own way of writing the example files it then reads).
            if let Some(i) = args.iter().position(|a| a == ">") {
                let target = dir.join(&args[i + 1]);
                let o = run(&args[..i], &dir);
                assert!(
                    o.status.success() && !o.stdout.is_empty(),
                    "{file}:{}: `gyrobeam {cmd}`: {}",
                    first + k,
                    String::from_utf8_lossy(&o.stderr)
                );
                std::fs::write(target, o.stdout).unwrap();
                continue;
            }
            if let Some(i) = args.iter().position(|a| a == "--out") {
                args.remove(i + 1);
                args.remove(i);
            }
            let out = dir.join(format!("out{n}"));
            args.push("--out".into());
            args.push(out.to_string_lossy().into_owned());
            let o = run(&args, &dir);
            assert!(
                o.status.success(),
                "{file}:{}: `gyrobeam {cmd}`: {}",
                first + k,
                String::from_utf8_lossy(&o.stderr)
            );
        }
    }
    n
}

#[test]
fn readme_examples_print_what_they_show() {
    assert!(check("README.md") >= 8);
}

#[test]
fn readme_sh_commands_run_and_synopses_name_real_flags() {
    assert!(check_sh("README.md") >= 2);
}

#[test]
fn figures_readme_commands_run() {
    let examples = check("figures/README.md");
    assert!(examples + check_sh("figures/README.md") >= 1);
}

#[test]
fn elision_matches_one_or_more_lines() {
    let e = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert!(matches(&e(&["a", "...", "d"]), &["a", "b", "c", "d"]));
    assert!(matches(&e(&["a", "...", "d"]), &["a", "b", "d"]));
    assert!(!matches(&e(&["a", "...", "d"]), &["a", "d"]));
    assert!(!matches(&e(&["a", "b"]), &["a", "c"]));
    assert!(!matches(&e(&["a"]), &["a", "b"]));
}
