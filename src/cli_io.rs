//! The process's I/O policy, like a Unix tool's: a closed output pipe ends the program
//! quietly with status 141 (128 + SIGPIPE, what a shell reports for a killed writer); any
//! other write error on standard output or an `--out` file prints one line naming it and
//! exits 1 (an `--out` path that cannot be created is a usage error, 2); an unwritable
//! standard error never turns an exit status into a panic. Every
//! numeric flag accepts a negative value (`--spin -5`), the parser deciding whether it is
//! allowed.

use std::io::{ErrorKind, Write};
use std::process::ExitCode;

/// Status of a program whose reader went away.
const CLOSED_PIPE: u8 = 141;

/// Writes one `gyrobeam: MESSAGE` line to standard error, ignoring a failure to do so.
pub(crate) fn report(message: &str) {
    let _ = writeln!(std::io::stderr().lock(), "gyrobeam: {message}");
}

/// Ends the program after a failed write to `target` (`stdout` or `--out PATH`).
pub(crate) fn write_failed(target: &str, e: &std::io::Error) -> ! {
    if e.kind() == ErrorKind::BrokenPipe {
        std::process::exit(i32::from(CLOSED_PIPE));
    }
    report(&format!("{target}: {e}"));
    std::process::exit(1)
}

/// Writes `text` to standard output and flushes it, ending the program on failure.
pub(crate) fn stdout(text: &str) {
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        write_failed("stdout", &e);
    }
}

/// Writes `text` to the file `path`. A file that cannot be created is a bad `--out` value
/// (the message is returned, for the usage exit); a failure while writing it ends the
/// program (status 1).
pub(crate) fn file(path: &str, text: &str) -> Result<(), String> {
    if path.is_empty() {
        return Err("--out: the path is empty".into());
    }
    let mut f = std::fs::File::create(path).map_err(|e| format!("--out {path}: {e}"))?;
    // Syncing surfaces a full disk that the page cache hid; a pipe or a terminal given as
    // the path cannot be synced (EINVAL), which is no failure.
    let synced = |f: &std::fs::File| match f.sync_data() {
        Err(e) if e.kind() == ErrorKind::InvalidInput => Ok(()),
        other => other,
    };
    if let Err(e) = f.write_all(text.as_bytes()).and_then(|()| synced(&f)) {
        write_failed(&format!("--out {path}"), &e);
    }
    Ok(())
}

/// Lets every value-taking argument of `cmd` and its subcommands start with `-` followed
/// by a digit (a negative number), as `--spin -5`.
pub(crate) fn negative_numbers(cmd: clap::Command) -> clap::Command {
    cmd.mut_args(|a| {
        if a.get_action().takes_values() {
            a.allow_negative_numbers(true)
        } else {
            a
        }
    })
    .mut_subcommands(negative_numbers)
}

/// Runs `main`, turning a panic raised by `print!`/`println!` on a failed standard output
/// into the same exits as [`write_failed`]; any other panic keeps Rust's status 101.
pub(crate) fn guarded(main: impl FnOnce() -> ExitCode + std::panic::UnwindSafe) -> ExitCode {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if print_failure(payload_text(info.payload())).is_none() {
            default(info);
        }
    }));
    match std::panic::catch_unwind(main) {
        Ok(code) => code,
        Err(payload) => match print_failure(payload_text(payload.as_ref())) {
            Some(detail) if detail.contains("Broken pipe") => ExitCode::from(CLOSED_PIPE),
            Some(detail) => {
                report(&format!("stdout: {detail}"));
                ExitCode::from(1)
            }
            None => ExitCode::from(101),
        },
    }
}

fn payload_text(p: &(dyn std::any::Any + Send)) -> &str {
    p.downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| p.downcast_ref::<&str>().copied())
        .unwrap_or("")
}

/// The OS error of std's "failed printing to stdout/stderr: ERROR" panic, if it is one.
fn print_failure(message: &str) -> Option<&str> {
    message
        .strip_prefix("failed printing to stdout: ")
        .or_else(|| message.strip_prefix("failed printing to stderr: "))
}

/// The first `NaN` or infinity written as a word of `text` (`NaN`, `inf`, `-inf`,
/// `Infinity`), if any. JSON output cannot contain one (serde writes `null`).
pub(crate) fn non_finite_token(text: &str) -> Option<&str> {
    text.split(|c: char| c.is_whitespace() || matches!(c, ',' | ';' | '(' | ')' | '[' | ']'))
        .find(|t| {
            let w = t.trim_start_matches(['+', '-']);
            w.eq_ignore_ascii_case("nan")
                || w.eq_ignore_ascii_case("inf")
                || w.eq_ignore_ascii_case("infinity")
        })
}
