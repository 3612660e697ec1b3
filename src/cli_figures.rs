//! `gyrobeam figures`: parses the flags, asks `gyrobeam-figures` for each figure of its
//! catalogue, has `gyrobeam-plot` write the files, and prints what was written.

use std::path::Path;
use std::time::Instant;

use gyrobeam_figures::{catalogue, FigureData, FigureId};
use gyrobeam_plot::{render, Format, PlotError};

use super::{load_model, Failure};

#[path = "cli_figures_structure.rs"]
mod structure;

fn only_help() -> String {
    format!(
        "Comma-separated figure names; every figure if absent. The figures:\n{}",
        catalogue::help_list()
    )
}

/// Arguments of `gyrobeam figures`.
#[derive(clap::Args, Debug)]
pub struct FiguresArgs {
    /// Directory to write into (created if absent).
    #[arg(long, default_value = "figures")]
    out: String,
    /// Comma-separated formats: svg, png.
    #[arg(long, default_value = "svg,png")]
    format: String,
    #[arg(long, help = "Comma-separated figure names (e.g. fig5_3,fig5_10,campbell); every figure if absent", long_help = only_help())]
    only: Option<String>,
    /// Model file (JSON); the thesis' model if absent. A structure model file draws the
    /// structure figures instead (structure_campbell, structure_modes, structure_orbits,
    /// structure_critical_speeds, structure_bode, structure_jitter, structure_waterfall,
    /// structure_convergence).
    #[arg(long)]
    config: Option<String>,
    /// Draw the structure figures of a ready structure model (as `gyrobeam model
    /// --example NAME`): thesis-beam, l-frame, tripod, cantilever-rotor.
    #[arg(long, conflicts_with = "config")]
    example: Option<String>,
    /// Structure figures: spin rate(s) of every rotor and CMG for the Campbell diagram
    /// [rad/s], W or START:STOP:COUNT (default 0:1000:101).
    #[arg(long, value_parser = crate::cli_args::parse_spin, allow_hyphen_values = true)]
    spin: Option<gyrobeam::campbell::SpinSpec>,
    /// Structure figures: spin of the mode-shape and orbit figures [rad/s] (default the
    /// last of --spin).
    #[arg(long, value_parser = crate::cli_args::finite, allow_hyphen_values = true)]
    shape_spin: Option<f64>,
    /// Structure figures: the rotor (or CMG) whose speed the critical-speed, Bode, jitter
    /// and waterfall figures sweep (default the first rotor).
    #[arg(long)]
    rotor: Option<String>,
    /// Also write the numbers behind each figure as NAME.csv beside it.
    #[arg(long)]
    data: bool,
    /// Print the figure index of figures/README.md (generated from the catalogue) and exit.
    #[arg(long)]
    index: bool,
    /// Comma-separated excitation orders drawn on the Campbell diagram (1 = 1X).
    #[arg(long, default_value = "1,2")]
    orders: String,
}

/// What writing one figure printed (its line) and how many files, or why it failed.
type Written = Result<(String, usize), Failure>;

fn parse_order(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(h) if h.is_finite() && h > 0.0 && h <= 100.0 => Ok(h),
        _ => Err(format!("{text:?} is not an order in (0, 100]")),
    }
}

fn parse_list<T, E: std::fmt::Display>(
    flag: &str,
    text: &str,
    parse: impl Fn(&str) -> Result<T, E>,
) -> Result<Vec<T>, Failure>
where
    T: PartialEq,
{
    let mut out = Vec::new();
    for item in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let v = parse(item).map_err(|e| Failure(format!("{flag}: {e}")))?;
        if !out.contains(&v) {
            out.push(v);
        }
    }
    if out.is_empty() {
        return Err(Failure(format!("{flag}: empty list")));
    }
    Ok(out)
}

/// Runs `gyrobeam figures`.
pub fn run(args: FiguresArgs) -> Result<(), Failure> {
    if let Some(model) = structure::source(&args)? {
        return structure::run(&args, model);
    }
    if args.spin.is_some() || args.shape_spin.is_some() || args.rotor.is_some() {
        let flag = if args.spin.is_some() {
            "--spin"
        } else if args.shape_spin.is_some() {
            "--shape-spin"
        } else {
            "--rotor"
        };
        return Err(Failure(format!(
            "{flag}: only for structure models (--config STRUCTURE_FILE or --example NAME)"
        )));
    }
    if args.index {
        print!("{}", gyrobeam_figures::index_markdown());
        return Ok(());
    }
    let start = Instant::now();
    let formats = parse_list("--format", &args.format, Format::parse)?;
    let figures = match &args.only {
        None => FigureId::all(),
        Some(list) => parse_list("--only", list, FigureId::parse)?,
    };
    let model = load_model(&args.config)?;
    if args.out.trim().is_empty() {
        return Err(Failure("--out: the directory path is empty".into()));
    }
    // The whole set or nothing: every file staged in the target folder, renamed in when
    // all are written.
    let staging = crate::cli_io::Staging::new("--out", Path::new(&args.out))?;
    let dir = staging.dir();
    let out_err = |e: PlotError| match e {
        PlotError::Io { path, message } => Failure(format!("--out {path}: {message}")),
        other => Failure(other.to_string()),
    };
    // Built in catalogue order on this thread (the figures share computed data) while
    // worker threads draw and write each one as soon as it is ready: rasterising the PNGs
    // is most of the time.
    let orders = parse_list("--orders", &args.orders, parse_order)?;
    let mut data = FigureData::new(&model).with_orders(&orders);
    let write = |id: FigureId, b: &gyrobeam_figures::BuiltFigure| {
        let mut written = render::write_figure(&b.figure, dir, &formats).map_err(out_err)?;
        if args.data {
            let path = dir.join(format!("{}.csv", b.figure.name));
            std::fs::write(&path, b.table.to_csv())
                .map_err(|e| Failure(format!("--out {}: {e}", path.display())))?;
            written.push(path);
        }
        let names: Vec<String> = written
            .iter()
            .map(|p| staging.landed(p).display().to_string())
            .collect();
        Ok::<_, Failure>((format!("{}: {}", id.name(), names.join(" ")), written.len()))
    };
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, 8);
    let (send, receive) =
        std::sync::mpsc::channel::<(usize, FigureId, gyrobeam_figures::BuiltFigure)>();
    let receive = std::sync::Mutex::new(receive);
    let (built, mut results): (Result<(), Failure>, Vec<(usize, Written)>) =
        std::thread::scope(|scope| {
            let handles: Vec<_> = (0..threads)
                .map(|_| {
                    let (receive, write) = (&receive, &write);
                    scope.spawn(move || {
                        let mut done = Vec::new();
                        loop {
                            // The lock is held only to take the next figure.
                            let next = match receive.lock() {
                                Ok(r) => r.recv(),
                                Err(_) => break,
                            };
                            let Ok((i, id, b)) = next else { break };
                            done.push((i, write(id, &b)));
                        }
                        done
                    })
                })
                .collect();
            let mut built = Ok(());
            for (i, id) in figures.iter().enumerate() {
                match gyrobeam_figures::build(*id, &mut data) {
                    Ok(b) => {
                        if send.send((i, *id, b)).is_err() {
                            break;
                        }
                    }
                    Err(e) => {
                        built = Err(Failure::from(e));
                        break;
                    }
                }
            }
            drop(send);
            let results = handles
                .into_iter()
                .flat_map(|h| {
                    h.join().unwrap_or_else(|_| {
                        vec![(usize::MAX, Err(Failure("a figure writer panicked".into())))]
                    })
                })
                .collect();
            (built, results)
        });
    built?;
    results.sort_by_key(|r| r.0);
    let lines = results
        .into_iter()
        .map(|(_, r)| r)
        .collect::<Result<Vec<_>, Failure>>()?;
    staging.commit()?;
    let mut files = 0;
    for (line, n) in lines {
        println!("{line}");
        files += n;
    }
    println!(
        "{} figures, {files} files in {:.2} s",
        figures.len(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
