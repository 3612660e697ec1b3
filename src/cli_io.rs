//! The process's I/O policy, like a Unix tool's: a closed output pipe ends the program
//! quietly with status 141 (128 + SIGPIPE, what a shell reports for a killed writer); any
//! other write error on standard output or an `--out` file prints one line naming it and
//! exits 1 (an `--out` path that cannot be created is a usage error, 2); an unwritable
//! standard error never turns an exit status into a panic. Every
//! numeric flag accepts a negative value (`--spin -5`), the parser deciding whether it is
//! allowed.

use std::io::{ErrorKind, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Mutex;

/// Status of a program whose reader went away.
const CLOSED_PIPE: u8 = 141;

/// Writes one `gyrobeam: MESSAGE` line to standard error, ignoring a failure to do so.
/// A message echoes what the user typed; a word of it longer than [`ECHO_LIMIT`]
/// characters (a 100 kB `--spin` value) is shortened to its start and its length.
pub(crate) fn report(message: &str) {
    let _ = writeln!(std::io::stderr().lock(), "gyrobeam: {}", shorten(message));
}

/// The longest word of a message echoed in full.
const ECHO_LIMIT: usize = 80;

/// `message` with every word (a run without spaces) over [`ECHO_LIMIT`] characters cut
/// to its first 40 and a count of the rest.
fn shorten(message: &str) -> String {
    message
        .split(' ')
        .map(|w| {
            let n = w.chars().count();
            if n > ECHO_LIMIT {
                let head: String = w.chars().take(40).collect();
                format!("{head}...({} more characters)", n - 40)
            } else {
                w.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// Ends the program after a failed write to `target` (`stdout` or `--out PATH`).
pub(crate) fn write_failed(target: &str, e: &std::io::Error) -> ! {
    if e.kind() == ErrorKind::BrokenPipe {
        std::process::exit(i32::from(CLOSED_PIPE));
    }
    report(&format!("{target}: {e}"));
    std::process::exit(1)
}

/// Whether standard output was closed when the program started (`gyrobeam ... >&-`).
/// Rust's runtime reopens a closed descriptor 0-2 on `/dev/null` read-write before `main`,
/// so output would vanish with exit 0; a shell's `>/dev/null` opens it write-only, which
/// tells the two apart (Linux: `/proc/self/fd/1` and the access mode in its fdinfo).
fn stdout_was_closed() -> bool {
    #[cfg(target_os = "linux")]
    {
        let null = std::fs::read_link("/proc/self/fd/1").is_ok_and(|p| p == Path::new("/dev/null"));
        let read_write = std::fs::read_to_string("/proc/self/fdinfo/1").is_ok_and(|t| {
            t.lines()
                .find_map(|l| l.strip_prefix("flags:"))
                .and_then(|f| u32::from_str_radix(f.trim(), 8).ok())
                .is_some_and(|f| f & 0o3 == 0o2)
        });
        null && read_write
    }
    #[cfg(not(target_os = "linux"))]
    {
        false
    }
}

/// Writes `text` to standard output and flushes it, ending the program on failure,
/// including a standard output closed at start ([`stdout_was_closed`]).
pub(crate) fn stdout(text: &str) {
    if stdout_was_closed() {
        report("stdout: closed (nothing can be written; redirect to a file or /dev/null)");
        std::process::exit(1);
    }
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        write_failed("stdout", &e);
    }
}

/// The files this run reads (model files, imported matrices, profiles), canonical: an
/// output that would overwrite one of them is refused.
static INPUTS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Records `path` as an input of this run (see [`INPUTS`]); a path that does not resolve
/// is no file and is skipped.
pub(crate) fn input(path: &Path) {
    if let Ok(p) = path.canonicalize() {
        INPUTS.lock().unwrap_or_else(|p| p.into_inner()).push(p);
    }
}

/// Refuses an output path that resolves to an input of this run.
fn not_an_input(flag: &str, path: &Path) -> Result<(), String> {
    let Ok(p) = path.canonicalize() else {
        return Ok(()); // not there yet: no input
    };
    if INPUTS
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .contains(&p)
    {
        return Err(format!(
            "{flag} {}: is an input of this command; write the output elsewhere",
            path.display()
        ));
    }
    Ok(())
}

/// Syncs a written file: surfaces a full disk that the page cache hid; a pipe or a
/// terminal cannot be synced (EINVAL), which is no failure.
fn synced(f: &std::fs::File) -> std::io::Result<()> {
    match f.sync_data() {
        Err(e) if e.kind() == ErrorKind::InvalidInput => Ok(()),
        other => other,
    }
}

/// A temporary name beside `target` in its own folder (the same file system, so the
/// rename that replaces `target` is atomic).
fn temporary_beside(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    target.with_file_name(format!(".{name}.gyrobeam-{}.tmp", std::process::id()))
}

/// Writes `text` to the file `path` atomically: to a temporary file in the same folder,
/// synced, then renamed over `path`, so a signal, a full disk or a failed write leaves the
/// old content (or no file), never a truncated one. A path that exists and is not a regular
/// file (a pipe, a terminal, `/dev/null`) is written in place. A path that cannot be created
/// or is an input of the command is a bad `--out` value (the message is returned, for the
/// usage exit); a failure while writing ends the program (status 1).
pub(crate) fn file(path: &str, text: &str) -> Result<(), String> {
    if path.is_empty() {
        return Err("--out: the path is empty".into());
    }
    let target = Path::new(path);
    not_an_input("--out", target)?;
    let special = std::fs::metadata(target).is_ok_and(|m| !m.is_file());
    if special {
        let mut f = std::fs::OpenOptions::new()
            .write(true)
            .open(target)
            .map_err(|e| format!("--out {path}: {e}"))?;
        if let Err(e) = f.write_all(text.as_bytes()).and_then(|()| synced(&f)) {
            write_failed(&format!("--out {path}"), &e);
        }
        return Ok(());
    }
    let tmp = temporary_beside(target);
    let mut f = std::fs::File::create(&tmp).map_err(|e| format!("--out {path}: {e}"))?;
    let written = f
        .write_all(text.as_bytes())
        .and_then(|()| synced(&f))
        .and_then(|()| std::fs::rename(&tmp, target));
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        write_failed(&format!("--out {path}"), &e);
    }
    Ok(())
}

/// A set of output files written completely or not at all: each file is written into a
/// hidden staging folder inside the target folder, and [`Staging::commit`] syncs them and
/// renames each into place only when every one is written. An error or a dropped staging
/// removes the staged files and leaves the target folder as it was.
pub(crate) struct Staging {
    target: PathBuf,
    staged: PathBuf,
    flag: &'static str,
}

impl Staging {
    /// A staging folder for outputs into `target` (created if absent); `flag` names the
    /// option in messages.
    pub(crate) fn new(flag: &'static str, target: &Path) -> Result<Self, String> {
        std::fs::create_dir_all(target).map_err(|e| format!("{flag} {}: {e}", target.display()))?;
        let staged = target.join(format!(".gyrobeam-{}.staging", std::process::id()));
        let _ = std::fs::remove_dir_all(&staged);
        std::fs::create_dir(&staged).map_err(|e| format!("{flag} {}: {e}", target.display()))?;
        Ok(Staging {
            target: target.to_path_buf(),
            staged,
            flag,
        })
    }

    /// The folder to write the files into.
    pub(crate) fn dir(&self) -> &Path {
        &self.staged
    }

    /// Where a staged file lands: its name in the target folder.
    pub(crate) fn landed(&self, staged_file: &Path) -> PathBuf {
        match staged_file.file_name() {
            Some(n) => self.target.join(n),
            None => staged_file.to_path_buf(),
        }
    }

    /// Syncs every staged file, refuses the set if one would replace an input of the
    /// command, then renames them all into the target folder.
    pub(crate) fn commit(self) -> Result<(), String> {
        let mut files = Vec::new();
        let entries = std::fs::read_dir(&self.staged)
            .map_err(|e| format!("{} {}: {e}", self.flag, self.target.display()))?;
        for entry in entries {
            let p = entry
                .map_err(|e| format!("{} {}: {e}", self.flag, self.target.display()))?
                .path();
            let dest = self.landed(&p);
            not_an_input(self.flag, &dest)?;
            if dest.is_dir() {
                return Err(format!(
                    "{} {}: is a directory; nothing was written",
                    self.flag,
                    dest.display()
                ));
            }
            if let Err(e) = std::fs::File::open(&p).and_then(|f| f.sync_all()) {
                let _ = std::fs::remove_dir_all(&self.staged);
                write_failed(&format!("{} {}", self.flag, dest.display()), &e);
            }
            files.push((p, dest));
        }
        for (p, dest) in files {
            if let Err(e) = std::fs::rename(&p, &dest) {
                let _ = std::fs::remove_dir_all(&self.staged);
                write_failed(&format!("{} {}", self.flag, dest.display()), &e);
            }
        }
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.staged);
    }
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

/// The path of a non-finite number met by [`json_text`] since the program started: JSON
/// writes NaN and infinity as `null`, which the output guard cannot see in the text.
static NON_FINITE: Mutex<Option<String>> = Mutex::new(None);

/// A report as one line of compact JSON (`pretty`: indented), the command line's one JSON
/// writer. A NaN or infinity in it is recorded, so that [`non_finite_json`] refuses the
/// output as the table and CSV are refused.
pub(crate) fn json_text<T: serde::Serialize + ?Sized>(v: &T, pretty: bool) -> String {
    check_report(v);
    json_unchecked(v, pretty)
}

/// Records the first non-finite number of a typed report (see [`json_text`]). A JSON value
/// assembled with `json!` from typed parts is checked part by part with this, then written
/// by [`json_unchecked`]: inside a `serde_json::Value` an absent `Option` and a NaN are
/// both `Null`, so only the typed parts tell them apart.
pub(crate) fn check_report<T: serde::Serialize + ?Sized>(v: &T) {
    if let Some(path) = gyrobeam::numerics::first_non_finite(v) {
        NON_FINITE
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .get_or_insert(path);
    }
}

/// [`json_text`] without the check, for a value whose typed parts were checked with
/// [`check_report`].
pub(crate) fn json_unchecked<T: serde::Serialize + ?Sized>(v: &T, pretty: bool) -> String {
    let text = if pretty {
        serde_json::to_string_pretty(v)
    } else {
        serde_json::to_string(v)
    };
    text.unwrap_or_default() + "\n"
}

/// The path of the first non-finite number a JSON report held ([`json_text`]), if any.
pub(crate) fn non_finite_json() -> Option<String> {
    NON_FINITE.lock().unwrap_or_else(|p| p.into_inner()).clone()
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
